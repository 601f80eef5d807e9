"""The case's boxes: their union is exactly the planning mesh's solid, for the reference
case and for variants, and each box is exported as the MuJoCo box it is."""

from __future__ import annotations

from dataclasses import replace

import manifold3d as mf
import mujoco
import numpy as np
import pytest
import trimesh

from treemission.assemblies.sm465.geometry import Transmission, TransmissionSpec
from treemission.assemblies.sm465.geometry.case import case_pieces, ring_boxes
from treemission.assemblies.sm465.geometry.polygons import inscribed_polygon
from treemission.errors import InputError
from treemission.sim.mjcf.spec import box_frame


def _variant(**case: object) -> Transmission:
    spec = TransmissionSpec()
    return Transmission(replace(spec, case=replace(spec.case, **case)))  # type: ignore[arg-type]


def _manifold(mesh: trimesh.Trimesh) -> mf.Manifold:
    return mf.Manifold(mf.Mesh(vert_properties=np.asarray(mesh.vertices, dtype=np.float32),
                               tri_verts=np.asarray(mesh.faces, dtype=np.uint32)))


def _exact_cover(tr: Transmission) -> None:
    pieces = tr.case_pieces
    union = mf.Manifold.batch_boolean([mf.Manifold.hull_points(np.asarray(p.mesh.vertices)) for p in pieces],
                                      mf.OpType.Add)
    case = _manifold(tr.case)
    volume = float(tr.case.volume)
    assert union.volume() == pytest.approx(volume, rel=1e-6)
    assert (union - case).volume() < 1e-6 * volume  # no piece leaves the case
    assert (case - union).volume() < 1e-6 * volume  # the pieces leave no part of it out


@pytest.mark.parametrize("case", [{}, {"bearing_radius": 22.0}, {"bearing_radius": 55.0}, {"bearing_radius": 57.0},
                                  {"lid": True, "lid_thickness": 25.0, "lid_opening": (200.0, 150.0)}],
                         ids=["reference", "r22", "r55", "r57", "lid"])
def test_the_boxes_cover_the_case_exactly(case: dict[str, object]) -> None:
    _exact_cover(_variant(**case))


def test_the_reference_case_is_83_boxes() -> None:
    tr = Transmission()
    pieces = tr.case_pieces
    n = tr.spec.tessellation.hole_segments
    # 16 per hole (one per side, the fewest an exact cover allows), 5 + 5 around the
    # holes, the base plate and 4 + 4 around the PTO windows.
    assert len(pieces) == 4 * n + 19 == 83
    assert all(p.is_box and len(p.mesh.vertices) == 8 and p.mesh.is_convex for p in pieces)
    rings = [p for p in pieces if "_counter_" in p.name or "_main_" in p.name]
    assert len(rings) == 4 * n


def test_a_narrow_wall_splits_a_ring_box_and_a_too_narrow_one_is_refused() -> None:
    # At 55 mm the boxes on the sides facing the other hole would reach into it: their
    # wedges are halved (8 more boxes), and the cover stays exact (test above).
    assert len(_variant(bearing_radius=55.0).case_pieces) > 83
    with pytest.raises(InputError, match="bearing holes"):  # 2 x 58 > the 115 mm between the holes
        case_pieces(replace(TransmissionSpec().case, bearing_radius=58.0), TransmissionSpec().tessellation)


def test_ring_boxes_never_enter_the_hole() -> None:
    poly = inscribed_polygon(40.0, 16)
    boxes = ring_boxes(poly, np.zeros(2), 40.0)
    hole = mf.Manifold.extrude(mf.CrossSection([poly]), 1.0)
    for b in boxes:
        corners = b.corners()
        ring = mf.Manifold.extrude(mf.CrossSection.hull_points(corners), 1.0)
        assert (ring ^ hole).volume() < 1e-6  # mm^3, of boxes of about 150 mm^3
        # its inner face is the line of one side: two polygon vertices lie on it
        on_line = np.abs((poly - np.asarray(b.centre)) @ np.asarray(b.normal) - b.inner) < 1e-9
        assert on_line.sum() == 2


def test_a_turned_box_comes_back_as_a_mujoco_box() -> None:
    tr = Transmission()
    turned = next(p for p in tr.case_pieces if p.name == "end_px_main_00")  # normal at 22.5 deg
    pos, size, quat = box_frame(turned.mesh)
    assert not np.allclose(quat, (1.0, 0.0, 0.0, 0.0))
    rotation = np.zeros(9)
    mujoco.mju_quat2Mat(rotation, quat)
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=np.float64)
    corners = pos + (signs * size) @ rotation.reshape(3, 3).T
    mesh_vertices = np.asarray(turned.mesh.vertices)
    for corner in corners:
        assert np.min(np.linalg.norm(mesh_vertices - corner, axis=1)) < 1e-9
    axis_aligned = next(p for p in tr.case_pieces if p.name == "base")
    pos, size, quat = box_frame(axis_aligned.mesh)
    np.testing.assert_allclose(quat, (1.0, 0.0, 0.0, 0.0))
    np.testing.assert_allclose(size, (140.0, 105.0, 12.5))
    np.testing.assert_allclose(pos, (0.0, 0.0, 12.5))


def test_a_mesh_that_is_not_a_box_is_refused() -> None:
    with pytest.raises(InputError, match="not one"):
        box_frame(trimesh.creation.cylinder(radius=10.0, height=5.0, sections=16))
