"""Geometry: watertight meshes, bounds from the reference, conservative tessellation."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from treemission.assemblies.sm465.geometry import Transmission, TransmissionSpec
from treemission.assemblies.sm465.geometry.polygons import circumscribed_polygon, inscribed_polygon


@pytest.fixture(scope="module")
def tr() -> Transmission:
    return Transmission()


@pytest.mark.parametrize("name", ["case", "mainshaft", "countershaft", "mainshaft_detailed", "countershaft_detailed"])
def test_meshes_are_watertight_volumes(tr: Transmission, name: str) -> None:
    mesh = getattr(tr, name)
    assert mesh.is_watertight and mesh.is_volume and mesh.volume > 0


def test_case_bounds_match_reference(tr: Transmission) -> None:
    np.testing.assert_allclose(tr.case.bounds, [[-165, -105, 0.0], [165, 105, 325.0]], atol=1e-9)


def test_case_volume_is_plates_minus_holes_and_windows(tr: Transmission) -> None:
    plates = 280 * 210 * 25 + 2 * 25 * 210 * 325 + 2 * 280 * 25 * 300
    n = tr.spec.tessellation.hole_segments
    hole_area = 0.5 * n * 40**2 * np.sin(2 * np.pi / n)  # inscribed n-gon
    holes = 2 * 2 * 25 * hole_area
    windows = 2 * 98 * 135 * 25
    assert tr.case.volume == pytest.approx(plates - holes - windows, rel=1e-9)


def test_case_has_open_top_holes_and_windows(tr: Transmission) -> None:
    inside = tr.case.contains(np.array([
        [150.0, 0.0, 312.5],  # end wall +x above the main bearing
        [0.0, 90.0, 262.5],  # side wall +y above the PTO window
        [0.0, 0.0, 12.5],  # base plate
    ]))
    assert inside.all()
    outside = tr.case.contains(np.array([
        [150.0, 0.0, 240.0],  # main bearing hole, +x wall
        [-150.0, 0.0, 125.0],  # countershaft bearing hole, -x wall
        [-70.0, 92.0, 112.5],  # PTO window, +y wall
        [-70.0, -92.0, 112.5],  # PTO window, -y wall
        [0.0, 0.0, 212.5],  # interior
        [0.0, 0.0, 332.5],  # above the open top
    ]))
    assert not outside.any()


@pytest.mark.parametrize("shaft", ["mainshaft", "countershaft"])
def test_shaft_bounds_match_parts(tr: Transmission, shaft: str) -> None:
    spec = getattr(tr.spec, shaft)
    mesh = getattr(tr, shaft)
    lo, hi = mesh.bounds
    assert lo[2] == pytest.approx(-165) and hi[2] == pytest.approx(165)
    r_vertex = spec.max_radius / np.cos(np.pi / tr.spec.tessellation.shaft_segments)
    assert spec.max_radius - 1e-9 <= hi[0] <= r_vertex + 1e-9


def test_every_true_circle_point_lies_inside_the_planning_shaft(tr: Transmission) -> None:
    """The planning mesh encloses the true cylinders (circumscribed polygons)."""
    spec = tr.spec.mainshaft
    ang = np.linspace(0, 2 * np.pi, 128, endpoint=False)  # includes the polygons' edge midpoints
    pts = []
    for part in spec.parts:
        for s in (part.start + 0.01, part.end - 0.01):
            r = part.radius * (1 - 1e-6)
            pts.append(np.column_stack([r * np.cos(ang), r * np.sin(ang), np.full_like(ang, s - 165)]))
    pts = np.vstack(pts)
    assert tr.mainshaft.contains(pts).all()


def test_circle_outside_points_are_outside_the_planning_shaft(tr: Transmission) -> None:
    """Not over-conservative: just beyond the polygon's corner radius is outside."""
    part = tr.spec.mainshaft.parts[-1]  # 1st gear, r 65
    corner = part.radius / np.cos(np.pi / tr.spec.tessellation.shaft_segments)
    ang = np.linspace(0, 2 * np.pi, 90, endpoint=False)
    z = (part.start + part.end) / 2 - 165
    pts = np.column_stack([(corner + 0.01) * np.cos(ang), (corner + 0.01) * np.sin(ang), np.full_like(ang, z)])
    assert not tr.mainshaft.contains(pts).any()


def test_detailed_shaft_lies_inside_the_planning_shaft(tr: Transmission) -> None:
    """The promise: a path free for the cylinders is free for the real part."""
    spec = tr.spec.mainshaft
    verts = tr.mainshaft_detailed.vertices
    s = verts[:, 2] + spec.half_length
    radius = np.hypot(verts[:, 0], verts[:, 1])
    allowed = np.where((s >= -1e-9) & (s <= spec.length + 1e-9), spec.core_radius, -1.0)
    for part in spec.parts:
        inside = (s >= part.start - 1e-9) & (s <= part.end + 1e-9)
        allowed = np.where(inside, np.maximum(allowed, part.radius), allowed)
    assert np.all(radius <= allowed + 1e-6)  # within the true cylinders, which the mesh encloses
    assert tr.mainshaft_detailed.volume < tr.mainshaft.volume


# manifold3d leaves a few zero-area slivers in the detailed mesh (still watertight); trimesh's
# ray test warns when a ray meets one.
@pytest.mark.filterwarnings("ignore:divide by zero:RuntimeWarning", "ignore:invalid value:RuntimeWarning")
def test_detailed_shaft_has_teeth_and_bores(tr: Transmission) -> None:
    det = tr.mainshaft_detailed
    # a centre bore in each end face
    assert not det.contains(np.array([[0, 0, -165 + 10.0], [0, 0, 165 - 10.0]])).any()
    assert det.contains(np.array([[0, 0, 0.0]])).all()
    # 1st gear: tooth tips at r and roots at 0.9 r at the same height
    z = (187 + 212) / 2 - 165
    ang = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    ring = np.column_stack([62.0 * np.cos(ang), 62.0 * np.sin(ang), np.full_like(ang, z)])
    frac = det.contains(ring).mean()
    assert 0.2 < frac < 0.8  # some points in teeth, some in gaps


def test_hole_polygon_is_inscribed_and_shaft_polygon_circumscribed() -> None:
    ins = inscribed_polygon(40.0, 64)
    assert np.allclose(np.linalg.norm(ins, axis=1), 40.0)
    circ = circumscribed_polygon(18.0, 64)
    # every edge's midpoint touches the circle: the polygon's inradius is the radius
    mid = (circ + np.roll(circ, -1, axis=0)) / 2
    assert np.allclose(np.linalg.norm(mid, axis=1), 18.0)


def test_case_pieces_cover_the_case(tr: Transmission) -> None:
    """A point is in the case exactly when it is in some piece (pieces overlap; the exact
    volumes are compared in test_case_pieces)."""
    pieces = tr.case_pieces
    assert all(p.mesh.is_convex and p.mesh.is_volume for p in pieces)
    assert sum(p.mesh.volume for p in pieces) >= tr.case.volume * (1 - 1e-9)
    rng = np.random.default_rng(0)
    pts = rng.uniform([-170, -110, -2.5], [170, 110, 327.5], size=(4000, 3))
    in_case = tr.case.contains(pts)
    counts = sum(trimesh.Trimesh(p.mesh.vertices, p.mesh.faces).contains(pts).astype(int) for p in pieces)
    assert np.array_equal(counts > 0, in_case)


def test_spec_is_parametric() -> None:
    from dataclasses import replace

    spec = TransmissionSpec()
    wide = Transmission(replace(spec, case=replace(spec.case, width=250.0)))
    assert wide.case.bounds[1][1] == pytest.approx(125.0)


def _variant(**case: object) -> Transmission:
    from dataclasses import replace

    spec = TransmissionSpec()
    return Transmission(replace(spec, case=replace(spec.case, **case)))  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def lidded() -> Transmission:
    return _variant(lid=True, lid_thickness=25.0, lid_opening=(200.0, 150.0))


def test_no_lid_by_default(tr: Transmission) -> None:
    from treemission.assemblies.sm465.geometry import plate_boxes

    assert "lid" not in plate_boxes(tr.spec.case) and tr.spec.case.lid_top == tr.spec.case.top
    assert not any(p.name.startswith("lid") for p in tr.case_pieces)


def test_lid_volume_is_the_plate_minus_its_opening(tr: Transmission, lidded: Transmission) -> None:
    case = lidded.case
    assert case.is_watertight and case.is_volume
    np.testing.assert_allclose(case.bounds, [[-165, -105, 0.0], [165, 105, 350.0]], atol=1e-9)
    lid = 330 * 210 * 25 - 200 * 150 * 25
    assert case.volume == pytest.approx(tr.case.volume + lid, rel=1e-9)


def test_lid_pieces_cover_the_case(lidded: Transmission) -> None:
    pieces = lidded.case_pieces
    assert sorted(p.name for p in pieces if p.name.startswith("lid")) == ["lid_nx", "lid_ny", "lid_px", "lid_py"]
    assert all(p.mesh.is_convex and p.mesh.is_volume for p in pieces)
    rng = np.random.default_rng(2)
    pts = rng.uniform([-170, -110, 292.5], [170, 110, 357.5], size=(3000, 3))
    counts = sum(trimesh.Trimesh(p.mesh.vertices, p.mesh.faces).contains(pts).astype(int) for p in pieces)
    assert np.array_equal(counts > 0, lidded.case.contains(pts))


def test_an_opening_wider_than_the_interior_leaves_the_walls_whole() -> None:
    wide = _variant(lid=True, lid_thickness=10.0, lid_opening=(300.0, 190.0)).case
    assert wide.contains(np.array([[150.0, 0.0, 322.5], [0.0, 90.0, 322.5]])).all()  # wall tops under the opening
    assert not wide.contains(np.array([[150.0, 0.0, 327.5], [0.0, 90.0, 327.5]])).any()  # the opening above them
    assert wide.contains(np.array([[160.0, 0.0, 327.5], [0.0, 100.0, 327.5]])).all()  # the rim


def test_an_opening_outside_the_lid_is_refused() -> None:
    from treemission.assemblies.sm465.geometry import lid_opening
    from treemission.errors import InputError

    with pytest.raises(InputError, match="must fit inside the 330 x 210 mm lid"):
        lid_opening(_variant(lid=True, lid_opening=(200.0, 210.0)).spec.case)


@pytest.mark.parametrize("radius", [22.0, 30.0])
def test_bearing_holes_follow_the_radius(radius: float) -> None:
    case = _variant(bearing_radius=radius).case
    n = TransmissionSpec().tessellation.hole_segments
    inradius = radius * np.cos(np.pi / n)
    ang = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    for zc in (240.0, 125.0):
        def ring(r: float, zc: float = zc) -> np.ndarray:
            return np.column_stack([np.full_like(ang, 152.5), r * np.cos(ang), zc + r * np.sin(ang)])
        assert not case.contains(ring(inradius - 0.01)).any()
        assert case.contains(ring(radius + 0.01)).all()
