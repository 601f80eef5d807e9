"""Closed solids and open surfaces of triangle soups, point-in-solid by winding number, nesting."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from treemission.errors import InputError
from treemission.geometry.solids import (
    _BIN_BUDGET,
    _DIRECTIONS,
    COORDINATE_LIMIT,
    TRIANGLE_LIMIT,
    MeshSolid,
    Nesting,
    _Rays,
)

Triangles = np.ndarray
"""Triangles as corner coordinates (t, 3, 3): a soup, no vertex shared."""

QUADS = [(0, 2, 6, 4), (1, 3, 7, 5), (0, 1, 5, 4), (2, 3, 7, 6), (0, 1, 3, 2), (4, 5, 7, 6)]
"""The six faces of a box as corner numbers (bit 0: x, bit 1: y, bit 2: z at the upper bound)."""


def box(lo: tuple[float, float, float], hi: tuple[float, float, float], *, other_diagonal: bool = False,
        rotation: np.ndarray | None = None) -> Triangles:
    """A box as 12 outward triangles; ``other_diagonal`` splits every face along its other
    diagonal; ``rotation`` (3, 3) turns it about its centre."""
    lo_a, hi_a = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    corners = np.array([[(hi_a if (i >> a) & 1 else lo_a)[a] for a in range(3)] for i in range(8)])
    centre = corners.mean(axis=0)
    triangles = []
    for quad in QUADS:
        a, b, c, d = quad[1:] + quad[:1] if other_diagonal else quad
        for t in ((a, b, c), (a, c, d)):
            p = corners[list(t)]
            outward = np.cross(p[1] - p[0], p[2] - p[0]) @ (p.mean(axis=0) - centre) > 0
            triangles.append(t if outward else t[::-1])
    tri = corners[np.array(triangles)]
    if rotation is not None:
        tri = (tri - centre) @ rotation.T + centre
    return tri


def quad(corners: list[tuple[float, float, float]]) -> Triangles:
    """A flat four-sided sheet as two triangles."""
    p = np.asarray(corners, dtype=float)
    return p[[[0, 1, 2], [0, 2, 3]]]


def soup(*parts: Triangles) -> MeshSolid:
    """The solid of the triangles of ``parts``, each corner given as its own vertex."""
    tri = np.concatenate(parts)
    return MeshSolid(tri.reshape(-1, 3), np.arange(3 * len(tri)).reshape(-1, 3))


def flipped(tri: Triangles, rng: np.random.Generator) -> Triangles:
    """``tri`` with about half the triangles' windings reversed at random."""
    out = tri.copy()
    flip = rng.random(len(tri)) < 0.5
    out[flip] = out[flip][:, ::-1]
    return out


def turn(axis: tuple[float, float, float], degrees: float) -> np.ndarray:
    return np.asarray(trimesh.transformations.rotation_matrix(np.radians(degrees), axis)[:3, :3])


def edge_uses(solid: MeshSolid) -> np.ndarray:
    """How many kept triangles use each edge."""
    f = solid.faces
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    return np.unique(edges, axis=0, return_counts=True)[1]


# ------------------------------------------------------------------ classification


def test_a_cube_soup_is_one_closed_solid() -> None:
    solid = soup(box((0, 0, 0), (1, 1, 1)))
    assert len(solid.vertices) == 8
    assert solid.solid_count == 1 and solid.surface_count == 0
    assert solid.describe() == "1 closed solid (12 triangles), 0 open surfaces (0 triangles)"
    assert solid.volumes == pytest.approx([1.0])
    assert solid.contains(np.array([[0.5, 0.5, 0.5], [1.5, 0.5, 0.5], [0.5, -0.2, 0.5]])).tolist() == [
        True, False, False]


def test_closed_faces_are_turned_outwards() -> None:
    solid = soup(flipped(box((0, 0, 0), (2, 1, 1)), np.random.default_rng(3)))
    tri = solid.vertices[solid.closed_faces]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(np.einsum("ij,ij->i", normal, tri.mean(axis=1) - (1.0, 0.5, 0.5)) > 0)


@pytest.mark.parametrize("seed", range(4))
def test_random_winding_flips_give_the_same_answers(seed: int) -> None:
    rng = np.random.default_rng(seed)
    ball = trimesh.creation.icosphere(subdivisions=2)
    scene = np.concatenate([box((0, 0, 0), (2, 2, 2)), box((1, 1, 1), (3, 3, 3), rotation=turn((1, 2, 3), 30)),
                            np.asarray(ball.vertices)[ball.faces] * 0.8 + (4.0, 1.0, 1.0)])
    points = rng.uniform(-1.0, 5.0, size=(3000, 3))
    plain, mixed = soup(scene), soup(flipped(scene, rng))
    assert mixed.describe() == plain.describe()
    assert np.allclose(np.sort(mixed.volumes), np.sort(plain.volumes))
    assert np.array_equal(mixed.contains(points), plain.contains(points))


def test_overlapping_boxes_are_one_solid_which_the_parity_test_got_wrong() -> None:
    a, b = box((0, 0, 0), (2, 2, 2)), box((1, 1, 1), (3, 3, 3))
    solid = soup(a, b)
    overlap, only_a, only_b = (1.5, 1.5, 1.5), (0.5, 0.5, 0.5), (2.5, 2.5, 2.5)
    outside = [(2.5, 0.5, 0.5), (0.5, 2.5, 2.5), (3.5, 3.5, 3.5), (-0.5, 1.0, 1.0)]
    assert solid.solid_count == 2
    assert solid.contains(np.array([overlap, only_a, only_b])).all()
    assert not solid.contains(np.array(outside)).any()
    # Ray parity (the test treemission had before) got the overlap wrong: a ray from it along
    # +x leaves box a at x = 2 and box b at x = 3, two crossings, even, so "outside"; the
    # signed crossings add up to a winding number of 2, so "inside".
    exits = [hi for lo, hi in ((0.0, 2.0), (1.0, 3.0)) if lo < overlap[0] < hi]
    assert len(exits) % 2 == 0


@pytest.mark.parametrize("other_diagonal", [False, True], ids=["same-diagonal", "crossed-diagonals"])
def test_boxes_sharing_a_whole_face(other_diagonal: bool) -> None:
    solid = soup(box((0, 0, 0), (1, 1, 1)), box((1, 0, 0), (2, 1, 1), other_diagonal=other_diagonal))
    assert solid.solid_count == 2 and solid.surface_count == 0
    # Given by both boxes, the shared face is one triangle pair kept once, or two pairs.
    assert solid.repeated_count == (0 if other_diagonal else 2)
    assert edge_uses(solid).max() >= 3
    assert solid.contains(np.array([[0.5, 0.5, 0.5], [1.5, 0.5, 0.5], [1.0, 0.3, 0.6]])).all()
    assert not solid.contains(np.array([[2.5, 0.5, 0.5], [1.0, 1.5, 0.5], [-0.1, 0.5, 0.5]])).any()


def test_boxes_sharing_only_an_edge() -> None:
    solid = soup(box((0, 0, 0), (1, 1, 1)), box((1, 1, 0), (2, 2, 1)))
    assert edge_uses(solid).max() == 4
    assert solid.solid_count == 2 and solid.surface_count == 0 and len(solid.closed_faces) == 24
    assert solid.contains(np.array([[0.5, 0.5, 0.5], [1.5, 1.5, 0.5]])).all()
    assert not solid.contains(np.array([[1.5, 0.5, 0.5], [0.5, 1.5, 0.5]])).any()


def test_boxes_sharing_only_a_vertex() -> None:
    solid = soup(box((0, 0, 0), (1, 1, 1)), box((1, 1, 1), (2, 2, 2)))
    assert len(solid.vertices) == 15
    assert solid.solid_count == 2
    assert solid.contains(np.array([[0.5, 0.5, 0.5], [1.5, 1.5, 1.5]])).all()
    assert not solid.contains(np.array([[1.5, 0.5, 0.5], [1.5, 1.5, 0.5]])).any()


def test_a_box_inside_a_box_sharing_a_face_is_two_solids() -> None:
    solid = soup(box((0, 0, 0), (2, 1, 1)), box((0, 0, 0), (1, 1, 1)))
    assert solid.solid_count == 2
    assert sorted(solid.volumes) == pytest.approx([1.0, 2.0])
    assert solid.contains(np.array([[0.5, 0.5, 0.5], [1.5, 0.5, 0.5]])).all()


def test_a_row_of_boxes_sharing_faces_is_one_solid_per_box() -> None:
    """Twelve boxes in a row, each given whole: every shared face is kept once and bounds
    the boxes on both sides of it."""
    solid = soup(*(box((i, 0, 0), (i + 1, 1, 1)) for i in range(12)))
    assert solid.repeated_count == 22
    assert solid.solid_count == 12 and solid.surface_count == 0
    assert solid.volumes == pytest.approx([1.0] * 12)
    assert solid.contains(np.array([[i + 0.5, 0.5, 0.5] for i in range(12)])).all()
    assert not solid.contains(np.array([[12.5, 0.5, 0.5], [6.0, 1.5, 0.5], [-0.5, 0.5, 0.5]])).any()


def test_boxes_flush_with_partly_overlapping_faces() -> None:
    """Coinciding faces that only partly overlap, at shared edges: a box on two others, one
    of which shares a whole face with a third."""
    parts = [box((0, 2, 0), (2, 3, 2)), box((0, 2, 0), (2, 4, 1)), box((0, 1, 0), (2, 2, 2))]
    solid = soup(*(flipped(p, np.random.default_rng(k)) for k, p in enumerate(parts)))
    assert solid.surface_count == 0
    assert solid.contains(np.array([[0.5, 2.5, 1.5], [1.5, 2.5, 0.5], [0.5, 3.5, 0.5], [1.5, 1.5, 1.5]])).all()
    assert not solid.contains(np.array([[0.5, 3.5, 1.5], [2.5, 2.5, 0.5], [0.5, 0.5, 0.5]])).any()
    taller = soup(box((0, 0, 0), (1, 1, 1)), box((1, 0, 0), (2, 1, 2)))  # a shared edge, a face in part
    assert taller.solid_count == 2
    assert taller.contains(np.array([[0.5, 0.5, 0.5], [1.5, 0.5, 1.5]])).all()
    assert not taller.contains(np.array([[0.5, 0.5, 1.5]])).any()


def test_a_box_with_a_fin_is_a_solid_and_a_surface() -> None:
    fin = quad([(1, 0, 0), (2, 0, 0), (2, 0, 1), (1, 0, 1)])  # along the box's edge x = 1, y = 0
    solid = soup(box((0, 0, 0), (1, 1, 1)), fin)
    assert solid.describe() == "1 closed solid (12 triangles), 1 open surface (2 triangles)"
    assert solid.contains(np.array([[0.5, 0.5, 0.5]])).all()
    assert not solid.contains(np.array([[1.5, 0.5, 0.5], [1.5, -0.5, 0.5]])).any()


def test_a_cavity_is_filled() -> None:
    """A box with a box-shaped cavity (its shell given inward): each shell is a solid of
    its own, oriented outward, so the cavity counts as inside."""
    outer, cavity = box((0, 0, 0), (3, 3, 3)), box((1, 1, 1), (2, 2, 2))[:, ::-1]
    solid = soup(outer, cavity)
    assert solid.solid_count == 2
    assert sorted(solid.volumes) == pytest.approx([1.0, 27.0])
    assert solid.contains(np.array([[1.5, 1.5, 1.5], [0.5, 0.5, 0.5]])).all()
    assert not solid.contains(np.array([[3.5, 1.5, 1.5]])).any()


def t_junction_box(sliver: bool) -> Triangles:
    """A unit cube whose front face (y = 0) has an extra vertex m in the middle of its top
    edge, which the top face does not share; optionally with the zero-area triangle
    (top edge's ends and m) that closes the gap."""
    cube = box((0, 0, 0), (1, 1, 1))
    front = np.all(np.isclose(cube[:, :, 1], 0.0), axis=1)
    m, p00, p10, p01, p11 = (0.5, 0, 1), (0, 0, 0), (1, 0, 0), (0, 0, 1), (1, 0, 1)
    fan = np.array([[p00, p10, m], [p00, m, p01], [p10, p11, m]], dtype=float)  # outward: normal -y
    parts = [cube[~front], fan]
    if sliver:
        parts.append(np.array([[p01, m, p11]], dtype=float))
    return np.concatenate(parts)


def test_a_sliver_triangle_closes_a_t_junction() -> None:
    closed = soup(t_junction_box(sliver=True))
    assert closed.zero_area_count == 1
    assert closed.solid_count == 1 and closed.surface_count == 0
    assert closed.describe() == "1 closed solid (14 triangles), 0 open surfaces (0 triangles), 1 zero-area triangle"
    assert closed.volumes == pytest.approx([1.0])
    assert closed.contains(np.array([[0.5, 0.5, 0.5], [0.5, 0.5, 0.999]])).all()
    assert not closed.contains(np.array([[0.5, 0.5, 1.001], [0.5, -0.001, 0.5]])).any()
    # Without the sliver the T-junction leaves the shell open: it is not repaired.
    gap = soup(t_junction_box(sliver=False))
    assert gap.solid_count == 0 and gap.surface_count == 1
    assert not gap.contains(np.array([[0.5, 0.5, 0.5]])).any()


def test_degenerate_triangles_anywhere_do_not_break_anything() -> None:
    cube = box((0, 0, 0), (1, 1, 1))
    stray = np.array([[[0, 0, 0], [0, 0, 0], [0, 0, 0]],  # a point
                      [[0, 0, 0], [1, 0, 0], [0.5, 0, 0]],  # three points on an edge
                      [[5, 5, 5], [6, 6, 6], [7, 7, 7]]], dtype=float)  # a segment, away
    solid = soup(cube, stray)
    assert solid.zero_area_count == 3
    assert solid.solid_count == 1
    assert solid.contains(np.array([[0.5, 0.5, 0.5]])).all()
    assert not solid.contains(np.array([[6.0, 6.0, 6.0], [1.5, 0.5, 0.5]])).any()


def test_closed_boxes_and_open_quads_together() -> None:
    walls = [quad([(5, 0, 0), (6, 0, 0), (6, 0, 1), (5, 0, 1)]), quad([(5, 2, 0), (6, 2, 0), (6, 2, 1), (5, 2, 1)])]
    solid = soup(box((0, 0, 0), (1, 1, 1)), box((2, 0, 0), (3, 1, 1)), *walls)
    assert solid.describe() == "2 closed solids (24 triangles), 2 open surfaces (4 triangles)"
    assert len(solid.open_faces) == 4 and len(solid.closed_faces) == 24
    assert solid.contains(np.array([[0.5, 0.5, 0.5], [2.5, 0.5, 0.5]])).all()
    assert not solid.contains(np.array([[5.5, 1.0, 0.5], [5.5, 0.0, 0.5], [1.5, 0.5, 0.5]])).any()
    assert "closed solid is solid" in solid.guarantee and "crossing it collides" in solid.guarantee


def test_a_single_quad_contains_nothing() -> None:
    solid = soup(quad([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]))
    assert solid.solid_count == 0 and solid.surface_count == 1
    grid = np.stack(np.meshgrid(*[np.linspace(-0.5, 1.5, 9)] * 3), axis=-1).reshape(-1, 3)
    assert not solid.contains(grid).any()  # points on the quad included
    assert solid.guarantee.startswith("an open surface is a surface only")


def test_an_open_box_is_an_open_surface() -> None:
    five_sides = box((0, 0, 0), (1, 1, 1))[2:]
    solid = soup(five_sides)
    assert solid.describe() == "0 closed solids (0 triangles), 1 open surface (10 triangles)"
    assert not solid.contains(np.array([[0.5, 0.5, 0.5]])).any()


def test_a_double_sided_sheet_is_an_open_surface() -> None:
    sheet = quad([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)])
    crossed = quad([(1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 0)])  # the other diagonal, other side
    once = soup(sheet, sheet[:, ::-1])
    assert once.repeated_count == 2 and once.solid_count == 0 and once.surface_count == 1
    twice = soup(sheet, crossed[:, ::-1])  # closed as a 2-cycle, but it encloses nothing
    assert twice.solid_count == 0 and len(twice.open_faces) == 4


def test_a_moebius_strip_is_an_open_surface() -> None:
    n, rows = 16, []
    for i in range(n + 1):
        a = 2 * np.pi * i / n
        across = 0.3 * np.array([np.cos(a) * np.cos(a / 2), np.sin(a) * np.cos(a / 2), np.sin(a / 2)])
        centre = np.array([np.cos(a), np.sin(a), 0.0])
        rows.append((centre - across, centre + across))
    tri = []
    for i in range(n):
        (a0, a1), (b0, b1) = rows[i], rows[i + 1]
        tri += [[a0, b0, b1], [a0, b1, a1]]
    solid = soup(np.array(tri))
    assert len(solid.vertices) == 2 * n
    assert solid.solid_count == 0 and solid.surface_count == 1


def test_a_shell_given_twice_is_one_solid() -> None:
    cube = box((0, 0, 0), (1, 1, 1))
    solid = soup(cube, cube[:, ::-1])
    assert solid.repeated_count == 12 and solid.solid_count == 1
    assert solid.contains(np.array([[0.5, 0.5, 0.5]])).all()


@pytest.mark.parametrize(("noise", "closed"), [(1e-12, True), (1e-6, False)])
def test_vertices_merge_within_the_tolerance_only(noise: float, closed: bool) -> None:
    """Corners a billionth of the mesh's size apart are one vertex; a millionth, not."""
    rng = np.random.default_rng(5)
    cube = box((0, 0, 0), (10, 10, 10))
    solid = soup(cube + rng.uniform(-noise, noise, size=cube.shape) * 10)
    assert (solid.solid_count == 1) is closed
    assert (len(solid.vertices) == 8) is closed


# ------------------------------------------------------------------- containment


def test_points_on_the_surface_count_as_inside() -> None:
    solid = soup(box((0, 0, 0), (1, 1, 1), rotation=turn((1, 1, 0), 20)))
    tri = solid.vertices[solid.closed_faces]
    on = np.concatenate([tri.mean(axis=1), (tri[:, 0] + tri[:, 1]) / 2, tri[:, 0]])
    assert solid.contains(on).all()


def test_a_solid_that_winds_twice_is_inside_there() -> None:
    """The winding number, not its parity: one solid whose triangles wind twice around a
    region (as a self-overlapping shell does) holds that region."""
    tri = np.concatenate([box((0, 0, 0), (2, 2, 2)), box((1, 1, 1), (3, 3, 3))])
    rays = _Rays(tri, np.zeros(len(tri), dtype=np.int64), _DIRECTIONS[0], 1e-9)
    inside, ambiguous = rays.winding(np.array([[1.5, 1.5, 1.5], [0.5, 0.5, 0.5], [2.5, 0.5, 0.5]]))
    assert inside.tolist() == [True, True, False] and not ambiguous.any()


def test_the_grid_settles_clean_regions_when_built() -> None:
    solid = soup(box((0, 0, 0), (4, 4, 4)), box((6, 0, 0), (7, 1, 1)))
    status = solid._status
    assert {1, 2, 3} <= set(np.unique(status).tolist())  # outside, inside, mixed cells
    assert not (status == 0).any()  # none left unknown


def test_answers_do_not_depend_on_the_order_of_queries() -> None:
    rng = np.random.default_rng(2)
    scene = np.concatenate([box((0, 0, 0), (2, 2, 2)), box((1, 1, 1), (3, 3, 3), rotation=turn((0, 1, 1), 40))])
    points = rng.uniform(-0.5, 3.5, size=(1500, 3))
    together = soup(scene).contains(points)
    one_by_one = soup(scene)
    backwards = np.array([one_by_one.contains(p[None])[0] for p in points[::-1]])[::-1]
    again = one_by_one.contains(points)
    assert np.array_equal(together, backwards) and np.array_equal(together, again)


def test_contains_refuses_malformed_points() -> None:
    solid = soup(box((0, 0, 0), (1, 1, 1)))
    with pytest.raises(ValueError, match=r"\(k, 3\)"):
        solid.contains(np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        solid.contains(np.array([[np.nan, 0.0, 0.0]]))
    assert solid.contains(np.zeros((0, 3))).shape == (0,)


def test_arrays_handed_out_are_read_only() -> None:
    solid = soup(box((0, 0, 0), (1, 1, 1)), quad([(3, 0, 0), (4, 0, 0), (4, 1, 0), (3, 1, 0)]))
    for array in (solid.vertices, solid.faces, solid.closed_faces, solid.open_faces, solid.volumes,
                  solid.component_points, solid.component_reach):
        with pytest.raises(ValueError, match="read-only"):
            array[...] = 0


Box = tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float, float] | None]

coordinate = st.floats(-4.0, 4.0, allow_nan=False)
half_side = st.floats(0.2, 2.5, allow_nan=False)
quaternion = st.tuples(*[st.floats(-1.0, 1.0, allow_nan=False)] * 4).filter(lambda q: sum(x * x for x in q) > 0.05)
boxes = st.tuples(st.tuples(coordinate, coordinate, coordinate), st.tuples(half_side, half_side, half_side),
                  st.none() | quaternion)


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene=st.lists(boxes, min_size=1, max_size=5), seed=st.integers(0, 2**32 - 1))
def test_contains_is_inside_any_box(scene: list[Box], seed: int) -> None:
    """Random axis-aligned and turned boxes, overlapping or not, each a soup with random
    winding: for points farther than a margin from every box surface, ``contains`` is
    "inside some box"."""
    rng = np.random.default_rng(seed)
    points = rng.uniform(-7.0, 7.0, size=(600, 3))
    parts, inside, clear = [], np.zeros(len(points), dtype=bool), np.ones(len(points), dtype=bool)
    for centre, half, q in scene:
        c, h = np.asarray(centre), np.asarray(half)
        r = np.eye(3) if q is None else trimesh.transformations.quaternion_matrix(np.asarray(q) / np.linalg.norm(q))[
            :3, :3]
        parts.append(flipped(box(tuple(c - h), tuple(c + h), rotation=r), rng))
        local = np.abs((points - c) @ r)  # coordinates in the box's frame
        outside_by = np.linalg.norm(np.maximum(local - h, 0.0), axis=1)
        inside_by = np.min(h - local, axis=1)
        inside |= inside_by > 0
        clear &= np.where(inside_by > 0, inside_by, outside_by) > 1e-3
    solid = soup(*parts)
    assert np.array_equal(solid.contains(points[clear]), inside[clear])


corner = st.tuples(*[st.integers(0, 3)] * 3)
side = st.tuples(*[st.integers(1, 2)] * 3)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene=st.lists(st.tuples(corner, side), min_size=2, max_size=14), seed=st.integers(0, 2**32 - 1))
def test_contains_is_inside_any_box_on_a_grid(scene: list[tuple[tuple[int, int, int], tuple[int, int, int]]],
                                              seed: int) -> None:
    """Boxes with whole-number corners: they share faces, edges and corners and have
    coinciding, partly overlapping faces. At points off the grid planes, ``contains`` is
    "inside some box", or a cell that the boxes enclose (cavities are filled)."""
    rng = np.random.default_rng(seed)
    lo = np.array([c for c, _ in scene])
    hi = lo + np.array([s for _, s in scene])
    solid = soup(*(flipped(box(tuple(a), tuple(b)), rng) for a, b in zip(lo, hi, strict=True)))
    cells = np.stack(np.meshgrid(*[np.arange(-1, 7)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    full = np.zeros((8, 8, 8), dtype=bool)  # unit cells, from -1 on
    for a, b in zip(lo, hi, strict=True):
        full[a[0] + 1:b[0] + 1, a[1] + 1:b[1] + 1, a[2] + 1:b[2] + 1] = True
    outside = _reached_from_outside(~full)
    points = cells + rng.uniform(0.02, 0.98, size=cells.shape)
    expected = ~outside[tuple((cells + 1).T)]
    assert np.array_equal(solid.contains(points), expected)


def _reached_from_outside(empty: np.ndarray) -> np.ndarray:
    """Empty unit cells connected through faces to the grid's border."""
    from scipy import ndimage

    label, _ = ndimage.label(empty)
    border = np.unique(np.concatenate([label[[0, -1]].ravel(), label[:, [0, -1]].ravel(),
                                       label[:, :, [0, -1]].ravel()]))
    return np.isin(label, border[border > 0])


@pytest.mark.parametrize("scale", [1e-2, 1e4])
def test_the_answers_do_not_depend_on_the_scale(scale: float) -> None:
    ball = trimesh.creation.icosphere(subdivisions=3)
    away = np.array([100.0, -50.0, 20.0])
    scene = np.concatenate([box((0, 0, 0), (2, 2, 2)), box((1, 1, 1), (3, 3, 3), rotation=turn((1, 0, 2), 25)),
                            np.asarray(ball.vertices)[ball.faces] + np.array([5.0, 1.0, 1.0]),
                            quad([(0, 4, 0), (3, 4, 0), (3, 4, 3), (0, 4, 3)])]) + away
    points = np.random.default_rng(4).uniform(-1.0, 7.0, size=(5000, 3)) + away
    plain, scaled = soup(scene), soup(scene * scale)
    assert scaled.describe() == plain.describe()
    assert np.allclose(scaled.volumes, plain.volumes * scale**3)
    assert np.array_equal(scaled.contains(points * scale), plain.contains(points))


@pytest.mark.slow
def test_a_fine_sphere_builds_in_linear_memory() -> None:
    """327 680 triangles (40 962 vertices: a vertex-by-vertex distance matrix would need
    13 GB): the build's peak and what the object keeps stay within a fixed size per
    triangle, and the ray bins within their budget."""
    ball = trimesh.creation.icosphere(subdivisions=7, radius=50.0)
    triangles = len(ball.faces)
    tracemalloc.start()
    try:
        solid = MeshSolid.from_mesh(ball)
        answers = solid.contains(np.array([[0.0, 0.0, 0.0], [0.0, 49.0, 0.0], [0.0, 0.0, -51.0], [60.0, 0.0, 0.0]]))
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert answers.tolist() == [True, True, False, False]
    assert solid.describe() == f"1 closed solid ({triangles} triangles), 0 open surfaces (0 triangles)"
    assert peak < 3000 * triangles
    assert solid.nbytes < 1000 * triangles
    rays = solid._direction(0)
    assert len(rays.members) <= _BIN_BUDGET * triangles
    assert solid._status.size <= 128**3


# ----------------------------------------------------------------------- nesting


def test_a_cube_inside_a_cube_is_nested_either_way() -> None:
    small, big = soup(box((-1, -1, -1), (1, 1, 1))), soup(box((-10, -10, -10), (10, 10, 10)))
    eye, turned = np.eye(3), turn((1, 2, 3), 50)
    inside_big = Nesting(small, big)
    assert inside_big.possible
    assert inside_big.nested(eye, np.zeros(3)) and inside_big.nested(turned, np.array([5.0, -5.0, 5.0]))
    assert not inside_big.nested(eye, np.array([30.0, 0.0, 0.0]))
    swallows = Nesting(big, small)  # the moving part swallows the static one
    assert swallows.nested(turned, np.array([3.0, 0.0, 0.0]))
    assert not swallows.nested(eye, np.array([0.0, 40.0, 0.0]))


def test_an_open_quad_inside_a_closed_box_is_nested() -> None:
    sheet = soup(quad([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]))
    shell = soup(box((-5, -5, -5), (5, 5, 5)))
    test = Nesting(sheet, shell)
    assert test.nested(np.eye(3), np.zeros(3)) and test.nested(turn((1, 0, 0), 90), np.array([2.0, 2.0, 2.0]))
    assert not test.nested(np.eye(3), np.array([0.0, 0.0, 20.0]))
    assert Nesting(shell, sheet).nested(np.eye(3), np.zeros(3))  # the moving box swallows the sheet


def test_what_can_never_nest_is_not_tested() -> None:
    long_sheet = soup(quad([(0, 0, 0), (50, 0, 0), (50, 1, 0), (0, 1, 0)]))
    small_box = soup(box((0, 0, 0), (5, 5, 5)))
    assert not Nesting(long_sheet, small_box).possible  # too long to fit; a sheet holds nothing
    assert not Nesting(long_sheet, long_sheet).possible
    assert not Nesting(small_box, long_sheet).possible
    assert Nesting(small_box, soup(box((0, 0, 0), (1, 1, 1)))).possible  # the small box fits in the other


# ------------------------------------------------------------------------ errors


@pytest.mark.parametrize(("vertices", "faces", "message"), [
    (np.zeros((0, 3)), np.zeros((0, 3), dtype=int), "no triangles"),
    (np.array([[0.0, 0.0, 0.0], [1.0, np.nan, 0.0], [0.0, 1.0, 0.0]]), np.array([[0, 1, 2]]), "NaN or infinite"),
    (np.array([[0.0, 0.0, 0.0], [np.inf, 0.0, 0.0], [0.0, 1.0, 0.0]]), np.array([[0, 1, 2]]), "NaN or infinite"),
    (np.array([[0.0, 0.0, 0.0], [2e9, 0.0, 0.0], [0.0, 1.0, 0.0]]), np.array([[0, 1, 2]]), "limit of 1e\\+09"),
    (np.zeros((3, 3)), np.array([[0, 1, 3]]), "refer to vertex 3"),
    (np.zeros((3, 2)), np.array([[0, 1, 2]]), "vertices must be an \\(n, 3\\) array"),
    (np.zeros((3, 3)), np.array([[0.0, 1.0, 2.0]]), "integer array"),
])
def test_unusable_input_is_refused_in_one_line(vertices: np.ndarray, faces: np.ndarray, message: str) -> None:
    with pytest.raises(InputError, match=message) as caught:
        MeshSolid(vertices, faces)
    assert "\n" not in str(caught.value)


def test_too_many_triangles_are_refused() -> None:
    with pytest.raises(InputError, match=f"limit of {TRIANGLE_LIMIT}") as caught:
        MeshSolid(np.zeros((3, 3)), np.zeros((TRIANGLE_LIMIT + 1, 3), dtype=np.int64))
    assert "\n" not in str(caught.value)
    assert COORDINATE_LIMIT == 1e9


def test_a_nan_vertex_no_face_uses_is_ignored() -> None:
    cube = box((0, 0, 0), (1, 1, 1))
    vertices = np.concatenate([cube.reshape(-1, 3), [[np.nan, np.nan, np.nan]]])
    solid = MeshSolid(vertices, np.arange(36).reshape(-1, 3))
    assert solid.solid_count == 1 and len(solid.vertices) == 8


def test_only_zero_area_triangles_give_an_empty_solid() -> None:
    solid = MeshSolid(np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]), np.array([[0, 1, 2], [0, 0, 1]]))
    assert solid.describe() == "0 closed solids (0 triangles), 1 open surface (1 triangle), 2 zero-area triangles"
    assert not solid.contains(np.array([[1.0, 0.0, 0.0]])).any()
    point = MeshSolid(np.ones((3, 3)), np.array([[0, 1, 2]]))  # one corner three times: nothing is left
    assert point.describe() == "0 closed solids (0 triangles), 0 open surfaces (0 triangles), 1 zero-area triangle"
    assert len(point.faces) == 0 and not Nesting(point, point).possible
