"""Point-in-solid tests and nesting of solids whose surfaces do not cross."""

from __future__ import annotations

import fcl
import numpy as np
import pytest
import trimesh

from treemission.geometry.containment import NestingTest, Solid, SolidInterior, may_contain, summarise
from treemission.model.assembly import Assembly


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> trimesh.Trimesh:
    lo_a, hi_a = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    centre = trimesh.transformations.translation_matrix((lo_a + hi_a) / 2)
    return trimesh.creation.box(extents=hi_a - lo_a, transform=centre)


def _bvh(mesh: trimesh.Trimesh) -> fcl.CollisionObject:
    m = fcl.BVHModel()
    m.beginModel(len(mesh.vertices), len(mesh.faces))
    m.addSubModel(np.asarray(mesh.vertices, dtype=float), np.asarray(mesh.faces, dtype=np.int32))
    m.endModel()
    return fcl.CollisionObject(m, fcl.Transform())


def _fcl_crosses(a: trimesh.Trimesh, b: trimesh.Trimesh) -> bool:
    return bool(fcl.collide(_bvh(a), _bvh(b), fcl.CollisionRequest(), fcl.CollisionResult()))


def _mesh(assembly: Assembly, which: str) -> trimesh.Trimesh:
    """The collision mesh (part frame) of the assembly's part named ``which``."""
    if which == assembly.moving.name:
        return assembly.moving.collision
    return next(p.collision for p in assembly.static if p.name == which)


@pytest.mark.parametrize("which", ["case", "mainshaft", "countershaft"])
def test_point_in_solid_agrees_with_trimesh(sm465: Assembly, which: str) -> None:
    mesh = _mesh(sm465, which)
    inside = SolidInterior(mesh)
    rng = np.random.default_rng(7)
    lo, hi = mesh.bounds
    pts = lo - 5 + (hi - lo + 10) * rng.random((3000, 3))
    ours = np.array([inside.contains(p) for p in pts])
    again = np.array([inside.contains(p) for p in pts])  # now partly answered from the grid
    expected = mesh.contains(pts)
    assert np.array_equal(ours, expected)
    assert np.array_equal(again, expected)
    assert 0.1 < ours.mean() < 0.9


def test_points_on_axis_aligned_faces_and_edges() -> None:
    """Rays from points level with a box's edges graze them; the answer stays right."""
    inside = SolidInterior(_box((0, 0, 0), (10, 10, 10)))
    assert inside.contains(np.array([5.0, 5.0, 5.0]))
    assert inside.contains(np.array([5.0, 0.0, 5.0]))  # on a face: counts as inside
    assert inside.contains(np.array([10.0, 10.0, 10.0]))  # a corner
    assert not inside.contains(np.array([-1.0, 10.0, 10.0]))  # level with an edge, outside
    assert not inside.contains(np.array([11.0, 5.0, 5.0]))


def test_a_thin_plate_inside_a_grown_shaft_is_nested(sm465: Assembly) -> None:
    """A 2 mm plate in the 18 mm margin of a grown shaft: no surfaces cross, yet the
    solids overlap."""
    assert sm465.moving.grow is not None
    grown = sm465.moving.grow(18.0)
    plate = _box((-5, 20, -150), (5, 22, -140))  # beside the bare core (r 18), under the margin (r 36)
    assert not _fcl_crosses(grown, plate)
    test = NestingTest(Solid(grown), Solid(plate))
    assert test.nested(np.eye(3), np.zeros(3))
    assert not test.nested(np.eye(3), np.array([0.0, 200.0, 0.0]))  # moved away: apart


def test_a_shaft_inside_a_thick_block_is_nested(sm465: Assembly) -> None:
    shaft = sm465.moving.collision
    block = _box((-500, -500, -500), (500, 500, 500))
    test = NestingTest(Solid(shaft), Solid(block))
    assert not _fcl_crosses(shaft, block)
    assert test.nested(np.eye(3), np.zeros(3))
    turned = trimesh.transformations.rotation_matrix(1.0, (1, 1, 0))[:3, :3]
    assert test.nested(turned, np.array([100.0, -50.0, 30.0]))
    assert not test.nested(np.eye(3), np.array([2000.0, 0.0, 0.0]))


def test_impossible_nestings_are_skipped() -> None:
    small, big = summarise(_box((0, 0, 0), (1, 1, 1))), summarise(_box((0, 0, 0), (100, 100, 100)))
    assert may_contain(big, small) and not may_contain(small, big)
    test = NestingTest(Solid(_box((0, 0, 0), (1, 1, 1))), Solid(_box((0, 0, 0), (100, 100, 100))))
    assert test.possible
    assert test.nested(np.eye(3), np.array([50.0, 50.0, 50.0]))


def test_every_piece_of_a_split_mesh_is_tested() -> None:
    """Two disjoint plates as one mesh; only the second lies inside the block."""
    plates = trimesh.util.concatenate([_box((100, 0, 0), (101, 1, 1)), _box((0, 0, 0), (1, 1, 1))])
    block = _box((-10, -10, -10), (10, 10, 10))
    test = NestingTest(Solid(plates), Solid(block))
    assert test.nested(np.eye(3), np.zeros(3))
