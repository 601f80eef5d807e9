"""Proved fidelity of convex pieces: exactness by manifold booleans, and certified
Hausdorff bounds checked against values known in closed form or densely sampled."""

from __future__ import annotations

import math
from pathlib import Path

import manifold3d as mf
import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from treemission.errors import InputError
from treemission.geometry.fidelity import (
    ErrorBound,
    hausdorff_bound,
    merge_cost,
    merged_error_bound,
    merged_error_lower,
    prove_exact,
)

PROBLEMS = Path(__file__).parents[1] / "problems"


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> trimesh.Trimesh:
    return trimesh.creation.box(bounds=(lo, hi))


def _prism(sides: int, radius: float, height: float, turn: float = 0.0) -> np.ndarray:
    """The corners (2 sides, 3) of a regular polygon's prism about the z axis."""
    a = turn + 2 * np.pi * np.arange(sides) / sides
    ring = np.column_stack([radius * np.cos(a), radius * np.sin(a)])
    return np.vstack([np.column_stack([ring, np.full(sides, z)]) for z in (-height / 2, height / 2)])


def _hull(points: np.ndarray) -> trimesh.Trimesh:
    mesh: trimesh.Trimesh = trimesh.convex.convex_hull(points)
    return mesh


def _from_manifold(solid: mf.Manifold) -> trimesh.Trimesh:
    m = solid.to_mesh64()
    return trimesh.Trimesh(np.asarray(m.vert_properties)[:, :3], np.asarray(m.tri_verts), process=True)


def _box_distance(points: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Exact distance from points to the solid box [lo, hi] (0 inside)."""
    return np.linalg.norm(np.maximum(np.maximum(lo - points, points - hi), 0.0), axis=1)


def _assert_certified(b: ErrorBound, true: float, tolerance: float) -> None:
    assert b.converged
    assert b.lower <= true + 1e-9
    assert b.upper >= true
    assert b.upper - b.lower <= tolerance + 2 * b.slack


# --- the defects -------------------------------------------------------------------------


def _plate_with_uncovered_square() -> tuple[trimesh.Trimesh, list[trimesh.Trimesh]]:
    """A solid 300 x 300 x 2 mm plate and four boxes round a pinwheel that leave the
    square |x|, |y| < 2 of it uncovered."""
    plate = _box((-150, -150, 0), (150, 150, 2))
    pieces = [_box((-150, -150, 0), (2, -2, 2)), _box((2, -150, 0), (150, 2, 2)),
              _box((-2, 2, 0), (150, 150, 2)), _box((-150, -2, 0), (-2, 150, 2))]
    return plate, pieces


def test_a_plate_with_an_uncovered_square_is_not_exact() -> None:
    plate, pieces = _plate_with_uncovered_square()
    proof = prove_exact(plate, pieces)
    assert not proof.exact
    assert proof.volume == pytest.approx(180_000.0, rel=1e-12)
    assert proof.missing == pytest.approx(32.0, rel=1e-9)  # 4 x 4 x 2 mm
    assert proof.excess == pytest.approx(0.0, abs=1e-9)
    assert "32 mm^3" in proof.reason


def test_the_uncovered_square_is_bounded_from_above_and_found() -> None:
    # On the top face the square's centre is 2 mm from each of the four boxes (their inner
    # faces are the lines x = 2, y = 2, x = -2, y = -2), and no point of the square is
    # farther from them; the boxes lie inside the plate (their side counts 0).
    plate, pieces = _plate_with_uncovered_square()
    b = hausdorff_bound(plate, pieces, tolerance=0.01)
    _assert_certified(b, 2.0, 0.01)
    assert b.mesh_side.lower == pytest.approx(2.0, abs=0.01)
    assert b.pieces_side.lower == 0.0


def test_a_work_cap_leaves_the_bound_rigorous() -> None:
    plate, pieces = _plate_with_uncovered_square()
    b = hausdorff_bound(plate, pieces, tolerance=1e-7, max_triangles=4000)
    assert not b.converged
    assert b.evaluated <= 4000
    assert b.upper >= 2.0


def _hollow_block() -> tuple[trimesh.Trimesh, list[trimesh.Trimesh]]:
    """A solid 60 mm block and six 5 mm wall slabs: a hollow box."""
    block = _box((0, 0, 0), (60, 60, 60))
    slabs = [_box((0, 0, 0), (60, 60, 5)), _box((0, 0, 55), (60, 60, 60)),
             _box((0, 0, 5), (60, 5, 55)), _box((0, 55, 5), (60, 60, 55)),
             _box((0, 5, 5), (5, 55, 55)), _box((55, 5, 5), (60, 55, 55))]
    return block, slabs


def test_a_hollow_block_is_not_exact() -> None:
    block, slabs = _hollow_block()
    proof = prove_exact(block, slabs)
    assert not proof.exact
    assert proof.missing == pytest.approx(50.0**3, rel=1e-9)  # the cavity
    assert proof.excess == pytest.approx(0.0, abs=1e-9)


def test_the_surface_distance_does_not_see_a_missing_inside() -> None:
    # Why exactness is proved by volume: every surface point of the block is in a slab and
    # every slab is in the block, so the surface Hausdorff distance is 0 (certified).
    block, slabs = _hollow_block()
    b = hausdorff_bound(block, slabs, tolerance=0.01)
    assert b.converged
    assert b.upper <= 0.01 + 2 * b.slack


# --- exact covers ----------------------------------------------------------------------------


def _grid(lo: np.ndarray, hi: np.ndarray, cuts: int) -> list[trimesh.Trimesh]:
    """The box [lo, hi] cut into cuts^3 equal boxes."""
    edges = [np.linspace(lo[k], hi[k], cuts + 1) for k in range(3)]
    return [_box((edges[0][i], edges[1][j], edges[2][k]), (edges[0][i + 1], edges[1][j + 1], edges[2][k + 1]))
            for i in range(cuts) for j in range(cuts) for k in range(cuts)]


def _ell() -> trimesh.Trimesh:
    return _from_manifold(mf.Manifold.cube((60, 10, 10)) + mf.Manifold.cube((10, 60, 10)))


COVERS = {
    "box in 2": (_box((0, 0, 0), (40, 20, 10)), [_box((0, 0, 0), (17, 20, 10)), _box((17, 0, 0), (40, 20, 10))]),
    "box in 8": (_box((-5, -5, -5), (35, 15, 5)), _grid(np.array([-5, -5, -5]), np.array([35, 15, 5]), 2)),
    "ell in 2": (_ell(), [_box((0, 0, 0), (60, 10, 10)), _box((0, 10, 0), (10, 60, 10))]),
    "ell overlapping": (_ell(), [_box((0, 0, 0), (60, 10, 10)), _box((0, 0, 0), (10, 60, 10))]),
}


@pytest.mark.parametrize("name", list(COVERS))
def test_exact_covers_are_proved_exact(name: str) -> None:
    mesh, pieces = COVERS[name]
    proof = prove_exact(mesh, pieces)
    assert proof.exact, proof.reason
    assert proof.excess <= 1e-9 * proof.volume
    assert proof.missing <= 1e-9 * proof.volume


@pytest.mark.parametrize("name", list(COVERS))
def test_exact_covers_are_within_the_tolerance_of_their_mesh(name: str) -> None:
    mesh, pieces = COVERS[name]
    b = hausdorff_bound(mesh, pieces, tolerance=0.01)
    assert b.converged
    assert b.lower <= 1e-9
    assert b.upper <= 0.01 + 2 * b.slack


def test_one_box_missing_from_a_cover_is_found() -> None:
    mesh, pieces = COVERS["box in 8"]
    proof = prove_exact(mesh, pieces[1:])
    assert not proof.exact
    assert proof.missing == pytest.approx(20 * 10 * 5, rel=1e-9)
    # the far corner of the missing 20 x 10 x 5 box is 5 mm from the other boxes
    _assert_certified(hausdorff_bound(mesh, pieces[1:], tolerance=0.01), 5.0, 0.01)


def test_a_piece_reaching_out_is_excess() -> None:
    mesh, pieces = COVERS["box in 2"]
    grown = [pieces[0], _box((17, 0, 0), (43, 20, 10))]
    proof = prove_exact(mesh, grown)
    assert not proof.exact
    assert proof.excess == pytest.approx(3 * 20 * 10, rel=1e-9)
    _assert_certified(hausdorff_bound(mesh, grown, tolerance=0.01), 3.0, 0.01)


@pytest.mark.parametrize("path, part", [("ring_on_hook/ring_on_hook.toml", "hook"),
                                        ("ring_on_hook/ring_on_hook.toml", "ring"),
                                        ("peg_in_hole/peg.toml", "block")])
def test_the_problems_pieces_are_exact(path: str, part: str) -> None:
    from treemission.assemblies.toml_problem import read_toml_problem

    assembly = read_toml_problem(PROBLEMS / path)
    found = next(p for p in [*assembly.static, assembly.moving] if p.name == part)
    assert found.pieces is not None
    proof = prove_exact(found.collision, [p.mesh for p in found.pieces.pieces])
    assert proof.exact, proof.reason


@pytest.mark.slow
def test_the_sm465_pieces_are_exact(sm465) -> None:  # type: ignore[no-untyped-def]
    parts = [*sm465.static, sm465.moving]
    assert {p.name for p in parts} >= {"case", "countershaft", "mainshaft"}
    for part in parts:
        proof = prove_exact(part.collision, [p.mesh for p in part.pieces.pieces])
        assert proof.exact, f"{part.name}: {proof.reason}"


@pytest.mark.slow
def test_the_sm465_case_pieces_are_within_the_tolerance(sm465) -> None:  # type: ignore[no-untyped-def]
    case = next(p for p in sm465.static if p.name == "case")
    b = hausdorff_bound(case.collision, [p.mesh for p in case.pieces.pieces], tolerance=0.01)
    assert b.converged
    assert b.upper <= 0.01 + 2 * b.slack


# --- bounds against values known in closed form -----------------------------------------------


R, H = 50.0, 40.0


def test_an_inscribed_prism_bounds_the_cylinder() -> None:
    # The mesh: a 64-gon prism; the pieces: the 8-gon prism on every 8th of its corners,
    # in two halves. The mesh's corner midway between two of the 8-gon's lies
    # R (1 - cos(pi / 8)) outside it; the 8-gon is inside the 64-gon.
    mesh = _hull(_prism(64, R, H))
    octagon = _prism(8, R, H)
    halves = [octagon[octagon[:, 0] <= 1e-9], octagon[octagon[:, 0] >= -1e-9]]
    b = hausdorff_bound(mesh, halves, tolerance=0.005)
    _assert_certified(b, R * (1 - math.cos(math.pi / 8)), 0.005)
    assert b.pieces_side.lower == 0.0


def test_a_circumscribed_prism_bounds_the_cylinder() -> None:
    # The 8-gon's faces touch the 64-gon at its corners; its corners, R / cos(pi / 8) from
    # the axis, face corners of the 64-gon at R: R (1 / cos(pi / 8) - 1) outside it.
    mesh = _hull(_prism(64, R, H))
    piece = _prism(8, R / math.cos(math.pi / 8), H, turn=math.pi / 8)
    b = hausdorff_bound(mesh, [piece], tolerance=0.005)
    _assert_certified(b, R * (1 / math.cos(math.pi / 8) - 1), 0.005)
    assert b.mesh_side.lower == 0.0
    assert not prove_exact(mesh, [piece]).exact


def test_an_icosphere_in_octants_bounds_a_finer_one() -> None:
    # The mesh: the icosphere of 2 subdivisions; the pieces: the one of 1 subdivision cut
    # into its 8 octants. The coarse one is inside the fine one, and the distance from the
    # fine surface to the coarse solid is convex on each fine face: largest at a fine corner.
    fine = trimesh.creation.icosphere(subdivisions=2, radius=R)
    coarse = trimesh.creation.icosphere(subdivisions=1, radius=R)
    solid = mf.Manifold.hull_points(np.asarray(coarse.vertices, dtype=np.float64))
    octants = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                part = solid.trim_by_plane((sx, 0, 0), 0.0).trim_by_plane((0, sy, 0), 0.0)
                part = part.trim_by_plane((0, 0, sz), 0.0)
                octants.append(np.asarray(part.to_mesh64().vert_properties)[:, :3])
    assert prove_exact(_hull(np.asarray(coarse.vertices)), octants).exact
    _, dist, _ = trimesh.proximity.closest_point(_hull(np.asarray(coarse.vertices)), np.asarray(fine.vertices))
    true = float(np.max(dist))
    assert true > 2.0
    b = hausdorff_bound(fine, octants, tolerance=0.005)
    _assert_certified(b, true, 0.005)


def _sampled(mesh: trimesh.Trimesh, pieces: list[np.ndarray], count: int) -> float:
    """A dense sampled estimate (from below) of the two-sided distance: points of the
    pieces' surfaces outside the mesh, to the mesh's surface, and points of the mesh's
    surface outside every piece, to the nearest piece's surface."""
    hulls = [_hull(v) for v in pieces]
    worst = 0.0
    for h in hulls:  # the pieces' side
        points = np.vstack([trimesh.sample.sample_surface(h, count // len(hulls) + 1, seed=5)[0], h.vertices])
        points = points[~mesh.contains(points)]
        if len(points):
            worst = max(worst, float(trimesh.proximity.closest_point(mesh, points)[1].max()))
    points = np.vstack([trimesh.sample.sample_surface(mesh, count, seed=3)[0], mesh.vertices])
    outside = np.ones(len(points), dtype=bool)
    for h in hulls:
        outside &= ~h.contains(points)
    if outside.any():  # the mesh's side
        near = np.min([trimesh.proximity.closest_point(h, points[outside])[1] for h in hulls], axis=0)
        worst = max(worst, float(near.max()))
    return worst


def test_coacd_pieces_of_a_torus_are_bounded() -> None:
    import coacd

    torus = trimesh.creation.torus(major_radius=20, minor_radius=6, major_sections=20, minor_sections=10)
    coacd.set_log_level("error")
    parts = coacd.run_coacd(coacd.Mesh(np.asarray(torus.vertices), np.asarray(torus.faces)), threshold=0.1, seed=0)
    pieces = [np.asarray(v, dtype=np.float64) for v, _ in parts]
    estimate = _sampled(torus, pieces, 20_000)
    b = hausdorff_bound(torus, pieces, tolerance=0.02)
    assert b.converged
    assert estimate > 0.5
    assert b.upper >= estimate
    assert b.upper - b.lower <= 0.02 + 2 * b.slack


boxes = st.lists(
    st.tuples(st.integers(0, 8), st.integers(0, 8), st.integers(0, 8), st.integers(2, 6), st.integers(2, 6),
              st.integers(2, 6)), min_size=1, max_size=3)
moves = st.lists(st.floats(-1.5, 1.5, allow_nan=False), min_size=6, max_size=6)


@settings(max_examples=12, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(boxes, st.lists(moves, min_size=3, max_size=3), st.booleans())
def test_random_box_pieces_are_never_bounded_below_a_dense_sample(spec: list[tuple[int, ...]],
                                                                  shifts: list[list[float]], drop: bool) -> None:
    # The mesh: a union of boxes; the pieces: the same boxes with faces moved (and one left
    # out). Distances to unions of boxes are exact in closed form at dense samples.
    lo = np.array([s[:3] for s in spec], dtype=np.float64)
    hi = lo + np.array([s[3:] for s in spec], dtype=np.float64)
    cubes = [mf.Manifold.cube(tuple(h - lw)).translate(tuple(lw)) for lw, h in zip(lo, hi, strict=True)]
    union = mf.Manifold.batch_boolean(cubes, mf.OpType.Add).to_mesh64()
    mesh = trimesh.Trimesh(np.asarray(union.vert_properties)[:, :3], np.asarray(union.tri_verts), process=False)
    inside = None
    if not _from_manifold(mf.Manifold.batch_boolean(cubes, mf.OpType.Add)).is_watertight:
        # boxes touching along an edge: no 2-manifold once its corners are joined, so no
        # pseudonormals; the union's own inside test instead
        def inside(points: np.ndarray) -> np.ndarray:
            return np.any([np.all((points > a) & (points < c), axis=1) for a, c in zip(lo, hi, strict=True)], axis=0)
    plo = lo + np.array([m[:3] for m in shifts[:len(spec)]])
    phi = np.maximum(hi + np.array([m[3:] for m in shifts[:len(spec)]]), plo + 0.5)
    if drop and len(spec) > 1:
        plo, phi = plo[1:], phi[1:]
    pieces = [_box(tuple(a), tuple(c)) for a, c in zip(plo, phi, strict=True)]
    b = hausdorff_bound(mesh, pieces, tolerance=0.05, inside=inside)
    rng = np.random.default_rng(0)
    on_mesh = np.vstack([trimesh.sample.sample_surface(mesh, 20_000, seed=1)[0], mesh.vertices])
    mesh_side = np.min([_box_distance(on_mesh, a, c) for a, c in zip(plo, phi, strict=True)], axis=0).max()
    on_pieces = np.vstack([np.vstack([trimesh.sample.sample_surface(p, 5_000, seed=int(rng.integers(1 << 30)))[0],
                                      p.vertices]) for p in pieces])
    pieces_side = np.min([_box_distance(on_pieces, a, c) for a, c in zip(lo, hi, strict=True)], axis=0).max()
    sampled = max(float(mesh_side), float(pieces_side))
    assert b.upper >= sampled
    assert b.mesh_side.upper >= mesh_side
    assert b.pieces_side.upper >= pieces_side
    assert b.lower <= b.upper


# --- merged hulls --------------------------------------------------------------------------------


def test_the_hull_of_two_far_apart_cubes_is_half_their_gap_off() -> None:
    # Cubes [0, 10]^3 and [30, 40] x [0, 10]^2: their hull's faces cross the 20 mm gap, and
    # the middle of the gap is 10 mm from both. Every corner of the hull is a cube's corner.
    a = _box((0, 0, 0), (10, 10, 10)).vertices
    c = _box((30, 0, 0), (40, 10, 10)).vertices
    merged = np.vstack([a, c])
    b = merged_error_bound([a, c], merged, tolerance=0.001)
    assert b.converged
    assert b.lower == pytest.approx(10.0, abs=0.001)
    assert 10.0 <= b.upper <= 10.0 + 0.001 + 1e-6
    hull_corners = _hull(merged).vertices
    corner_distance = np.min([_box_distance(hull_corners, np.array(lo), np.array(hi))
                              for lo, hi in [((0, 0, 0), (10, 10, 10)), ((30, 0, 0), (40, 10, 10))]], axis=0)
    assert np.max(corner_distance) == 0.0  # what a bound "at the corners" would say
    assert 0.0 < merged_error_lower([a, c], merged) <= b.upper
    assert merge_cost([a, c], a, c, tolerance=0.001).upper == pytest.approx(b.upper)


def test_an_ell_merged_into_its_hull_is_the_wedge_off() -> None:
    # Bars [0, 60] x [0, 10] and [0, 10] x [0, 60] (10 mm thick): their hull adds the
    # triangle (10, 10), (60, 10), (10, 60), whose point (35, 35) is 25 mm from both bars.
    bar_x = _box((0, 0, 0), (60, 10, 10)).vertices
    bar_y = _box((0, 0, 0), (10, 60, 10)).vertices
    b = merged_error_bound([bar_x, bar_y], np.vstack([bar_x, bar_y]), tolerance=0.001)
    assert b.converged
    assert b.lower == pytest.approx(25.0, abs=0.001)
    assert 25.0 <= b.upper <= 25.0 + 0.001 + 1e-6


def test_a_merge_inside_the_originals_costs_nothing() -> None:
    left, right = _box((0, 0, 0), (10, 10, 10)).vertices, _box((10, 0, 0), (20, 10, 10)).vertices
    b = merge_cost([left, right], left, right, tolerance=0.001)
    assert b.converged
    assert b.upper <= 0.001 + 1e-6


# --- inputs ---------------------------------------------------------------------------------------


def test_an_open_mesh_is_not_exact_and_says_why() -> None:
    box = _box((0, 0, 0), (10, 10, 10))
    open_box = trimesh.Trimesh(box.vertices, box.faces[:-1], process=False)
    proof = prove_exact(open_box, [box])
    assert not proof.exact
    assert "not a closed" in proof.reason
    with pytest.raises(InputError, match="not closed"):
        hausdorff_bound(open_box, [box], tolerance=0.1)


def test_an_inside_test_can_be_given() -> None:
    # the pieces side asks which side of the surface a point is on: by the angle-weighted
    # pseudonormals of a closed mesh, or by a test given (here: the box's own inequalities)
    box = _box((0, 0, 0), (10, 10, 10))
    bigger = _box((0, 0, 0), (12, 10, 10))
    calls = []

    def inside(points: np.ndarray) -> np.ndarray:
        calls.append(len(points))
        return np.all((points > 0) & (points < 10), axis=1)

    given_test = hausdorff_bound(box, [bigger], tolerance=0.01, inside=inside)
    _assert_certified(given_test, 2.0, 0.01)
    assert calls
    _assert_certified(hausdorff_bound(box, [bigger], tolerance=0.01), 2.0, 0.01)


def test_flat_pieces_and_bad_tolerances_are_refused() -> None:
    box = _box((0, 0, 0), (10, 10, 10))
    flat = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=np.float64)
    proof = prove_exact(box, [box, flat])
    assert not proof.exact
    assert "piece 1" in proof.reason
    with pytest.raises(InputError, match="piece 1"):
        hausdorff_bound(box, [box, flat], tolerance=0.1)
    with pytest.raises(InputError, match="tolerance"):
        hausdorff_bound(box, [box], tolerance=0.0)
    with pytest.raises(InputError, match="at least one"):
        hausdorff_bound(box, [], tolerance=0.1)
    assert not prove_exact(box, []).exact


def test_the_decomposition_error_of_a_problem_adds_the_moving_parts_to_the_largest_static_one() -> None:
    """Both parts' pieces may reach towards each other: MuJoCo's distance between them may
    be short of the meshes' by the sum of their errors, not the larger one alone."""
    import trimesh

    from treemission.geometry.pieces import decomposition_error
    from treemission.model.assembly import (
        Assembly,
        Box,
        ConvexPiece,
        Decomposition,
        MassProperties,
        MovingPart,
        Placement,
        StaticPart,
    )

    def part_box(size: float) -> trimesh.Trimesh:
        return trimesh.creation.box(extents=(size, size, size))

    def pieces(error: float) -> Decomposition:
        return Decomposition((ConvexPiece("p", part_box(1.0)),), exact=False, error_mm=error)

    statics = (StaticPart("a", part_box(1.0), Placement((10.0, 0.0, 0.0)), pieces=pieces(0.3)),
               StaticPart("b", part_box(1.0), Placement((-10.0, 0.0, 0.0)), pieces=pieces(0.7)))
    moving = MovingPart("m", part_box(1.0), MassProperties(1.0, (0.0, 0.0, 0.0), (1e-3, 1e-3, 1e-3)),
                        pieces=pieces(0.2))
    assembly = Assembly("x", statics, moving, Placement((0.0, 0.0, 0.0)), Placement((0.0, 0.0, 5.0)),
                        Box((-20.0, -20.0, -20.0), (20.0, 20.0, 20.0)))
    assert decomposition_error(assembly) == pytest.approx(0.9)
