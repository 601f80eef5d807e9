"""Closed solids and open surfaces in a triangle soup, and which points lie inside the solids.

Mesh files hold triangle soups: corners repeated instead of shared, several bodies that
touch or overlap, zero-area triangles, walls given as single sheets, any winding.
:class:`MeshSolid` merges the corners by position and sorts the triangles into

* **closed solids**: oriented sets of triangles that use every edge as often in one
  direction as in the other (2-cycles), each oriented outwards (positive volume). Bodies
  that share a face, an edge or a corner, nested and overlapping bodies all qualify,
  whatever the input winding. A part wholly inside one collides.
* **open surfaces**: every other triangle (free edges, fins, non-orientable pieces, a
  double-sided flat sheet). Crossing one collides; it has no inside.

A point lies inside when some closed solid winds around it: its winding number, counted
exactly as the signed number of times a ray from the point crosses the solid's triangles,
is not zero. Overlapping solids are thus one solid, and cavities are filled (a cavity is
enclosed by a closed solid of its own). :class:`Nesting` answers, for a moving and a
static mesh whose surfaces do not cross, whether a piece of one lies inside the other's
solids.

Lengths are in the mesh's units (mm in treemission). One tolerance, :data:`MERGE_TOLERANCE`
times the diagonal of the mesh's bounding box, is the rounding level of everything here.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction
from typing import Any, TypeVar

import numpy as np
import numpy.typing as npt
import trimesh
from numpy.typing import NDArray
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from ..errors import InputError
from ..limits import MAX_TRIANGLES

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]
_A = TypeVar("_A", bound=NDArray[Any])

COORDINATE_LIMIT = 1e9
"""Largest coordinate magnitude accepted (mm): 1000 km, far beyond any assembly."""

TRIANGLE_LIMIT = MAX_TRIANGLES
"""Most triangles accepted, to bound memory: building peaks at roughly 1.5 KB a triangle
(:data:`treemission.limits.MAX_TRIANGLES`)."""

MERGE_TOLERANCE = 1e-9
"""Corners closer than this times the bounding-box diagonal are one vertex; a triangle
thinner than it has zero area; a point nearer a triangle than it lies on the surface."""

_BIN_BUDGET = 8
"""Ray bins hold at most this many entries per triangle (plus one per bin)."""

_PAIR_CHUNK = 1 << 20
"""Point-triangle pairs tested at once by a vectorised ray query."""

_DIRECTIONS = np.array([
    [1.0, 0.0137249, 0.0087553],
    [0.0119842, 1.0, 0.0211378],
    [0.0093718, 0.0158291, 1.0],
])
"""Ray directions, tried in order: near but not on the axes, so that rays from
axis-aligned geometry rarely graze an edge (each is normalised before use)."""

_UNKNOWN, _OUTSIDE, _INSIDE, _MIXED = 0, 1, 2, 3

_FEW = 8
"""Queries of at most this many points look the grid up in plain Python."""


# --------------------------------------------------------------------------- input


def _checked(vertices: npt.ArrayLike, faces: npt.ArrayLike) -> tuple[FloatArray, IntArray]:
    """The input as arrays, refused with a one-line :class:`InputError` only when unusable."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3:
        raise InputError(f"mesh vertices must be an (n, 3) array, not shape {v.shape}")
    if f.size == 0:
        raise InputError("the mesh holds no triangles")
    if f.ndim != 2 or f.shape[1] != 3 or not np.issubdtype(f.dtype, np.integer):
        raise InputError(f"mesh faces must be an (m, 3) integer array, not {f.dtype} of shape {f.shape}")
    if len(f) > TRIANGLE_LIMIT:
        raise InputError(f"the mesh has {len(f)} triangles, more than the limit of {TRIANGLE_LIMIT}")
    f = f.astype(np.int64)
    if f.min() < 0 or f.max() >= len(v):
        bad = int(f.max()) if f.max() >= len(v) else int(f.min())
        raise InputError(f"mesh faces refer to vertex {bad}, but there are {len(v)} vertices")
    used = v[_referenced(f, len(v))]
    if not np.isfinite(used).all():
        raise InputError("the mesh has a vertex with a NaN or infinite coordinate")
    if np.abs(used).max() > COORDINATE_LIMIT:
        raise InputError(f"the mesh has a coordinate of magnitude {np.abs(used).max():.3g}, "
                         f"beyond the limit of {COORDINATE_LIMIT:.0e}")
    return v, f


def _referenced(faces: IntArray, n: int) -> BoolArray:
    """Per vertex (n,): whether a face uses it."""
    used = np.zeros(n, dtype=bool)
    used[faces.reshape(-1)] = True
    return used


def _row_groups(a: NDArray[Any]) -> tuple[IntArray, IntArray]:
    """Equal rows of ``a`` (n, c): each row's group (numbered in sorted order) and each
    group's first row."""
    order = np.lexsort(a.T[::-1])
    ordered = a[order]
    new = np.r_[True, np.any(ordered[1:] != ordered[:-1], axis=1)][:len(a)]
    group = np.empty(len(a), dtype=np.int64)
    group[order] = np.cumsum(new) - 1
    first: IntArray = order[new]
    return group, first


def _merged(vertices: FloatArray, faces: IntArray, tolerance: float) -> tuple[FloatArray, IntArray]:
    """Vertices merged by position, first exact duplicates, then (transitively) any two
    within ``tolerance``; each merged vertex sits where its lowest-numbered member was.
    Unreferenced vertices are dropped."""
    used = np.flatnonzero(_referenced(faces, len(vertices)))
    renumber = np.zeros(len(vertices), dtype=np.int64)
    renumber[used] = np.arange(len(used))
    group, first = _row_groups(vertices[used])
    unique, f = vertices[used[first]], group[renumber[faces]]
    if tolerance > 0.0 and len(unique) > 1:
        pairs = cKDTree(unique).query_pairs(tolerance, output_type="ndarray")
        if len(pairs):
            n = len(unique)
            graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
            _, label = connected_components(graph, directed=False)
            _, first = np.unique(label, return_index=True)
            unique, f = unique[first], label[f]
    return np.ascontiguousarray(unique), f.astype(np.int64)


def _zero_area(tri: FloatArray, tolerance: float) -> BoolArray:
    """Triangles (m, 3, 3) whose height over their longest side is at most ``tolerance``."""
    sides = np.linalg.norm(tri[:, [1, 2, 0]] - tri, axis=2).max(axis=1)
    twice_area = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    thin: BoolArray = (sides == 0.0) | (twice_area <= tolerance * sides)
    return thin


# ------------------------------------------------------------------------ topology


def _signed_double_cover(n: int, a: IntArray, b: IntArray, same: BoolArray) -> tuple[IntArray, IntArray, BoolArray]:
    """Join items ``a`` and ``b`` (pairs) keeping (``same``) or reversing their relative
    orientation. Returns per item its group label, its orientation (+1/-1) within the
    group, and whether the group's constraints contradict (a non-orientable group)."""
    rows = np.concatenate([a, a + n])
    cols = np.concatenate([np.where(same, b, b + n), np.where(same, b + n, b)])
    label = _components_of(2 * n, rows, cols)
    plus, minus = label[:n], label[n:]
    group = np.minimum(plus, minus).astype(np.int64)
    sign = np.where(plus <= minus, 1, -1).astype(np.int64)
    return group, sign, plus == minus


def _components_of(n: int, a: IntArray, b: IntArray) -> IntArray:
    """Connected-component label (n,) of each of ``n`` nodes joined by the pairs ``a``, ``b``."""
    graph = coo_matrix((np.ones(len(a), dtype=np.int8), (a, b)), shape=(n, n))
    label: IntArray = connected_components(graph, directed=False)[1].astype(np.int64)
    return label


class _Patches:
    """Faces joined into patches across the edges that exactly two faces use.

    Two faces sharing such an edge lie in one 2-cycle with opposite directions along it, or
    in none, so a patch is decided whole: ``patch`` (m,) numbers each face's patch and
    ``orient`` (m,) is +1 where the face keeps its winding in the patch's orientation, -1
    where it is reversed; ``nonorientable`` (p,) marks patches that cannot be oriented.
    The other edges are junctions (one face: a free edge; three or more: faces meeting);
    per use of a junction edge: ``edge`` (its number), ``face``, the edge's vertices ``lo``
    < ``hi``, the face's ``third`` vertex, and ``traversal`` (+1 when the oriented face runs
    from ``lo`` to ``hi``)."""

    def __init__(self, faces: IntArray, n_vertices: int) -> None:
        m = len(faces)
        start, end = faces.reshape(-1), faces[:, [1, 2, 0]].reshape(-1)
        key = np.minimum(start, end) * n_vertices + np.maximum(start, end)
        direction = np.where(start < end, 1, -1).astype(np.int64)
        face = np.repeat(np.arange(m, dtype=np.int64), 3)
        order = np.argsort(key, kind="stable")
        sorted_key = key[order]
        first = np.flatnonzero(np.r_[True, sorted_key[1:] != sorted_key[:-1]])
        count = np.diff(np.r_[first, len(key)])
        pair = first[count == 2]
        u1, u2 = order[pair], order[pair + 1]
        group, self.orient, contradiction = _signed_double_cover(m, face[u1], face[u2],
                                                                 direction[u1] != direction[u2])
        labels, patch = np.unique(group, return_inverse=True)
        self.patch = patch.reshape(-1).astype(np.int64)
        self.count = len(labels)
        self.nonorientable = np.zeros(self.count, dtype=bool)
        self.nonorientable[self.patch[contradiction]] = True
        junction = np.repeat(count != 2, count)  # per position in sorted order
        use = order[junction]
        self.edge = np.repeat(np.cumsum(count != 2) - 1, count)[junction].astype(np.int64)
        self.face = face[use]
        self.lo, self.hi = np.minimum(start[use], end[use]), np.maximum(start[use], end[use])
        self.third = faces[self.face].sum(axis=1) - start[use] - end[use]
        self.traversal = self.orient[self.face] * direction[use]


_TIE = 1e-9
"""Faces around a junction edge whose angles differ by at most this (rad) coincide."""


def _wedges(rel: FloatArray, patches: _Patches) -> tuple[IntArray, IntArray, IntArray]:
    """Pairs of patch sides that face one wedge of space around a junction edge, and the
    patches with a face that coincides with another's at a junction edge.

    Side ``p`` of patch p is the one its normal points to, side ``p + count`` the other. The
    faces around each junction edge are sorted by angle about it; consecutive ones (the
    last and the first too) bound one wedge: the first's side facing up the angle and the
    next one's side facing down it. Coinciding faces (two copies of one surface, in different
    bodies) are stacked in patch order along a normal chosen the same way at every edge, so
    their copies bound consistent thin cells. A free edge's only face faces itself: both
    its sides are in one wedge."""
    lo, hi, third, edge, traversal, patch = (patches.lo, patches.hi, patches.third, patches.edge, patches.traversal,
                                            patches.patch[patches.face])
    if len(edge) == 0:
        return edge, edge, edge
    along = rel[hi] - rel[lo]
    along /= np.linalg.norm(along, axis=1, keepdims=True)
    helper = np.eye(3)[np.argmin(np.abs(along), axis=1)]
    x = np.cross(along, helper)
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    y = np.cross(along, x)
    wing = rel[third] - rel[lo]
    angle = np.arctan2(np.einsum("ij,ij->i", wing, y), np.einsum("ij,ij->i", wing, x))
    angle = np.where(angle > np.pi - _TIE, angle - 2.0 * np.pi, angle)  # no tie across the cut at +-pi
    turning = np.cross(along, wing)  # the way the angle grows, normal to the face
    canonical = np.sign(turning[np.arange(len(turning)), np.argmax(np.abs(turning), axis=1)])
    order = np.lexsort((angle, edge))
    e, a = edge[order], angle[order]
    fresh = np.r_[True, (e[1:] != e[:-1]) | (a[1:] - a[:-1] > _TIE)]
    tied = np.unique(patch[order][~fresh | ~np.r_[fresh[1:], True]])
    order = order[np.lexsort(((patch * canonical)[order], np.cumsum(fresh)))]
    e = edge[order]
    starts = np.flatnonzero(np.r_[True, e[1:] != e[:-1]])
    size = np.diff(np.r_[starts, len(e)])
    position = np.arange(len(e))
    begin = np.repeat(starts, size)
    following = np.where(position + 1 == begin + np.repeat(size, size), begin, position + 1)
    i, j = order, order[following]
    n = patches.count
    up = patch[i] + np.where(traversal[i] > 0, 0, n)
    down = patch[j] + np.where(traversal[j] < 0, 0, n)
    return up, down, tied


def _nets(patches: _Patches) -> tuple[IntArray, IntArray, IntArray]:
    """How often each patch uses each junction edge forwards minus backwards, where not
    zero: rows (edge, patch, net)."""
    key = patches.edge * patches.count + patches.patch[patches.face]
    keys, slot = np.unique(key, return_inverse=True)
    net = np.bincount(slot.reshape(-1), weights=patches.traversal, minlength=len(keys)).astype(np.int64)
    nonzero = net != 0
    return keys[nonzero] // patches.count, keys[nonzero] % patches.count, net[nonzero]


def _cells(patches: _Patches, up: IntArray, down: IntArray) -> tuple[IntArray, IntArray, IntArray, IntArray, IntArray]:
    """The cells of space the wedges make, as boundary rows (cell, patch, sign: +1 where
    the cell is behind the patch), and the connected group of patches each cell and each
    patch is in."""
    n = patches.count
    twisted = np.flatnonzero(patches.nonorientable)
    cell = _components_of(2 * n, np.concatenate([up, twisted]), np.concatenate([down, twisted + n]))
    linked = np.arange(n)
    group = _components_of(2 * n, np.concatenate([up, linked]), np.concatenate([down, linked + n]))[:n]
    bounding = np.flatnonzero(cell[:n] != cell[n:])
    row_cell = np.concatenate([cell[n:][bounding], cell[:n][bounding]])
    row_patch = np.concatenate([bounding, bounding])
    cell_group = np.full(int(cell.max()) + 1, -1, dtype=np.int64)
    cell_group[row_cell] = group[row_patch]
    return row_cell, row_patch, np.repeat(np.array([1, -1], dtype=np.int64), len(bounding)), cell_group, group


def _junction_cycles(patches: _Patches, suspect: BoolArray, known: tuple[IntArray, IntArray, IntArray]
                     ) -> list[IntArray]:
    """2-cycles the cells missed where faces coincide.

    Where faces of two bodies coincide but only partly overlap (a box flush inside another),
    the stacking of coinciding faces can be wrong and merge cells. So in each group of
    unbalanced patches linked by junction edges that holds a ``suspect`` patch (and at most
    :data:`_JUNCTION_LIMIT` patches), the 2-cycles are also found by linear algebra:
    integer vectors, a coefficient per patch, balancing every edge. Returns those that
    extend the span of the ``known`` cycles (rows cycle, patch, sign), as vectors (n,)."""
    edge, patch, net = _nets(patches)
    n = patches.count
    if len(edge) == 0 or not suspect.any():
        return []
    edges = int(edge.max()) + 1
    group = _components_of(edges + n, edge, edges + patch)[edges + patch]
    pick = np.isin(group, group[suspect[patch]])
    if not pick.any():
        return []
    edge, patch, net, group = edge[pick], patch[pick], net[pick], group[pick]
    order = np.argsort(group, kind="stable")
    edge, patch, net, group = edge[order], patch[order], net[order], group[order]
    bounds = np.flatnonzero(np.r_[True, group[1:] != group[:-1], True])
    patch_group = np.full(n, -1, dtype=np.int64)
    patch_group[patch] = group
    known_cycle, known_patch, known_sign = known
    known_group = patch_group[known_patch]
    by_group = np.argsort(known_group, kind="stable")
    known_group = known_group[by_group]
    found: list[IntArray] = []
    for lo, hi in itertools.pairwise(bounds.tolist()):
        members = np.unique(patch[lo:hi])
        if len(members) > _JUNCTION_LIMIT:
            continue
        rows, row = np.unique(edge[lo:hi], return_inverse=True)
        matrix = np.zeros((len(rows), len(members)), dtype=np.int64)
        matrix[row.reshape(-1), np.searchsorted(members, patch[lo:hi])] = net[lo:hi]
        at = by_group[np.searchsorted(known_group, group[lo]):np.searchsorted(known_group, group[lo], side="right")]
        cycles, which = np.unique(known_cycle[at], return_inverse=True)
        seen = np.zeros((len(cycles), len(members)), dtype=np.int64)
        seen[which.reshape(-1), np.searchsorted(members, known_patch[at])] = known_sign[at]
        spanned = _independent(list(seen))
        for vector in _kernel(matrix):
            if _extends(spanned, vector):
                spanned.append(vector)
                full = np.zeros(n, dtype=np.int64)
                full[members] = vector
                found.append(full)
    return found


_JUNCTION_LIMIT = 64
"""Most patches in a junction whose 2-cycles are also found by linear algebra."""


def _kernel(matrix: IntArray) -> list[IntArray]:
    """Integer vectors spanning the null space of a small integer ``matrix`` (r, n): read
    from its reduced row echelon form, computed in floating point, as fractions of small
    denominator, and each checked exactly (one that fails is left out)."""
    a = matrix.astype(np.float64)
    pivots: list[int] = []
    for column in range(a.shape[1]):
        r = len(pivots)
        if r == a.shape[0]:
            break
        k = r + int(np.argmax(np.abs(a[r:, column])))
        if abs(a[k, column]) < 1e-9:
            continue
        a[[r, k]] = a[[k, r]]
        a[r] /= a[r, column]
        other = np.arange(a.shape[0]) != r
        a[other] -= np.outer(a[other, column], a[r])
        pivots.append(column)
    vectors: list[IntArray] = []
    for free in sorted(set(range(a.shape[1])) - set(pivots)):
        coefficient = [Fraction(0)] * a.shape[1]
        coefficient[free] = Fraction(1)
        for i, column in enumerate(pivots):
            coefficient[column] = -Fraction(float(a[i, free])).limit_denominator(1000)
        scale = math.lcm(*(c.denominator for c in coefficient))
        vector = np.array([int(c * scale) for c in coefficient], dtype=np.int64)
        if not np.any(matrix @ vector):
            vectors.append(vector)
    return vectors


def _independent(vectors: list[IntArray]) -> list[IntArray]:
    """A maximal linearly independent subset of ``vectors``, chosen greedily in order."""
    chosen: list[IntArray] = []
    for vector in vectors:
        if _extends(chosen, vector):
            chosen.append(vector)
    return chosen


def _extends(independent: list[IntArray], vector: IntArray) -> bool:
    """Whether ``vector`` lies outside the span of the ``independent`` vectors."""
    return int(np.linalg.matrix_rank(np.array([*independent, vector], dtype=np.float64))) > len(independent)


def _balanced(patches: _Patches) -> BoolArray:
    """Per patch: whether it is orientable and uses every junction edge as often in each direction."""
    balanced = ~patches.nonorientable
    balanced[_nets(patches)[1]] = False
    return balanced


def _solids(rel: FloatArray, faces: IntArray, tolerance: float) -> tuple[IntArray, IntArray, IntArray, FloatArray]:
    """The closed solids of the triangles ``faces`` (m, 3) of ``rel`` (n, 3).

    Three sources of 2-cycles, each a set of patches with signs that balances every edge:

    * cells: patch sides facing one wedge are in one cell of space; a patch with both sides
      in one cell (a free surface, a fin, a non-orientable piece) bounds nothing. Each
      cell's boundary, its patches turned to face out of it, is a 2-cycle. The boundaries
      of a connected group's cells sum to zero, so the unbounded cell's (the one of most
      negative volume: it faces into the solids) is left out. A cavity is a cell too: it
      is filled.
    * each patch balanced by itself at its junction edges (a body touching others only at
      edges and corners), unless a cell is already just that patch;
    * cycles of junctions found by linear algebra (:func:`_junction_cycles`).

    Why a point inside is never missed: the boundary of a region of space that whole
    patches enclose is a 2-cycle, a combination of these; at a point p in the region its
    winding number, 1, is the same combination of theirs, so one of them winds around p.

    A cycle whose triangles all lie in one plane (two copies of a flat surface: a winding
    number of zero off it) is dropped. Every other cycle is a closed solid, oriented to
    positive volume (one of volume zero that is not flat is kept: where copies of surfaces
    were stacked wrongly it may wind +1 here and -1 there). Returns rows (face, sign,
    solid) and each solid's volume (mm^3)."""
    patches = _Patches(faces, len(rel))
    n = patches.count
    tri = rel[faces]
    face_volume = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2]))  # six times, about the centre
    six_volume = _sums(patches.patch, patches.orient * face_volume, n)
    size = np.bincount(patches.patch, minlength=n)
    up, down, tied = _wedges(rel, patches)
    cycle, patch, sign, cell_group, patch_group = _cells(patches, up, down)
    volume = _sums(cycle, sign * six_volume[patch], len(cell_group))  # six times
    candidates = np.flatnonzero(cell_group >= 0)
    by_volume = candidates[np.lexsort((volume[candidates], cell_group[candidates]))]
    first = np.r_[True, cell_group[by_volume][1:] != cell_group[by_volume][:-1]]
    unbounded = np.zeros(len(cell_group), dtype=bool)
    unbounded[by_volume[first & (volume[by_volume] < 0.0)]] = True
    keep = ~unbounded[cycle]
    cycle, patch, sign = cycle[keep], patch[keep], sign[keep]
    lone = np.setdiff1d(np.flatnonzero(_balanced(patches)), patch[np.bincount(cycle, minlength=len(cell_group))[
        cycle] == 1])
    count = len(cell_group)
    cycle = np.concatenate([cycle, count + np.arange(len(lone))])
    patch, sign = np.concatenate([patch, lone]), np.concatenate([sign, np.ones(len(lone), dtype=np.int64)])
    count += len(lone)
    suspect = np.isin(patch_group, patch_group[tied])  # where coinciding faces were stacked
    for vector in _junction_cycles(patches, suspect, (cycle, patch, sign)):
        chosen = np.flatnonzero(vector)
        cycle = np.concatenate([cycle, np.full(len(chosen), count)])
        patch, sign = np.concatenate([patch, chosen]), np.concatenate([sign, vector[chosen]])
        count += 1
    # (cycle, patch, sign) rows -> (cycle, face, sign) rows
    per_row = size[patch]
    within = np.arange(int(per_row.sum())) - np.repeat(np.cumsum(per_row) - per_row, per_row)
    face = np.argsort(patches.patch, kind="stable")[np.repeat((np.cumsum(size) - size)[patch], per_row) + within]
    cycle, sign = np.repeat(cycle, per_row), np.repeat(sign, per_row) * patches.orient[face]
    volume = _sums(cycle, sign * face_volume[face], count) / 6.0
    solid = (np.bincount(cycle, minlength=count) > 0) & ~_flat(tri[face], cycle, count, tolerance)
    number = np.cumsum(solid) - 1
    rows = solid[cycle]
    return (face[rows], (sign * np.where(volume < 0.0, -1, 1)[cycle])[rows], number[cycle[rows]],
            np.abs(volume[solid]))


def _flat(tri: FloatArray, cycle: IntArray, count: int, tolerance: float) -> BoolArray:
    """Per cycle (count,): whether all its triangles ``tri`` (r, 3, 3, one row per face of
    ``cycle``) lie in one plane, within ``tolerance``: two copies of one flat surface,
    whose winding number is zero off it."""
    if len(cycle) == 0:
        return np.zeros(count, dtype=bool)
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    size = np.linalg.norm(normal, axis=1)
    order = np.lexsort((-size, cycle))
    first = order[np.flatnonzero(np.r_[True, cycle[order][1:] != cycle[order][:-1]])]
    largest = np.full(count, -1, dtype=np.int64)
    largest[cycle[first]] = first  # each cycle's largest triangle
    unit = normal / np.maximum(size, 1e-300)[:, None]
    pick = largest[cycle]
    off = np.abs(np.einsum("ijk,ik->ij", tri - tri[pick, 0][:, None, :], unit[pick])).max(axis=1)
    worst = np.zeros(count)
    np.maximum.at(worst, cycle, off)
    flat: BoolArray = (largest >= 0) & (worst <= tolerance)
    return flat


# ---------------------------------------------------------------------------- rays


class _Rays:
    """Closed solids' triangles binned by their shadow along one ray direction.

    The shadow plane is spanned by ``e1``, ``e2`` (with ``e1 x e2 = d``). A triangle's
    shadow is tested by the signed distances of the point's shadow to its three edges:
    inside when all exceed the tolerance, missed when one is below minus the tolerance,
    else the ray grazes an edge or a vertex (ambiguous). A nearly edge-on triangle (shadow
    width at most the tolerance, or seen at an angle below 1e-6 rad) counts only as
    ambiguous when the ray passes within the tolerance of it.
    """

    def __init__(self, tri: FloatArray, solid: IntArray, direction: FloatArray, tolerance: float) -> None:
        d = direction / np.linalg.norm(direction)
        helper = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        e1 = np.cross(d, helper)
        e1 /= np.linalg.norm(e1)
        self.frame = np.stack([e1, np.cross(d, e1)], axis=1)  # (3, 2)
        self.tol = tolerance
        self.solid = solid.astype(np.int32)
        self.solids = int(solid.max()) + 1
        self.corner = tri @ self.frame  # (t, 3, 2) shadow corners
        self.side = self.corner[:, [1, 2, 0]] - self.corner  # (t, 3, 2) shadow edges
        normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        self.normal = normal
        self.offset = np.einsum("ij,ij->i", normal, tri[:, 0])
        self.nd = normal @ d  # twice the signed shadow area
        length = np.linalg.norm(self.side, axis=2)
        longest = length.max(axis=1)
        width = np.divide(np.abs(self.nd), longest, out=np.zeros_like(longest), where=longest > 0.0)
        self.flat = (width <= tolerance) | (np.abs(self.nd) <= 1e-6 * np.linalg.norm(normal, axis=1))
        self.inv_length = np.divide(np.sign(self.nd)[:, None], length, out=np.zeros_like(length),
                                    where=~self.flat[:, None])
        lo, hi = self.corner.min(axis=1) - tolerance, self.corner.max(axis=1) + tolerance
        self.origin = lo.min(axis=0)
        span = np.maximum(hi.max(axis=0) - self.origin, 1e-300)
        self.cells = _bin_resolution(lo - self.origin, hi - self.origin, span)
        self.cell = span / self.cells
        i0, i1 = self._index(lo), self._index(hi)
        self.start, self.members = _bin_members(i0, i1, self.cells)

    @property
    def nbytes(self) -> int:
        return sum(a.nbytes for a in (self.solid, self.corner, self.side, self.normal, self.offset, self.nd,
                                       self.flat, self.inv_length, self.start, self.members))

    def _index(self, uv: FloatArray) -> IntArray:
        idx = np.floor((uv - self.origin) / self.cell).astype(np.int64)
        clipped: IntArray = np.clip(idx, 0, self.cells - 1)
        return clipped

    def winding(self, q: FloatArray) -> tuple[BoolArray, BoolArray]:
        """Per point (k, 3): whether some solid's winding number is not zero, and whether
        the ray from it was ambiguous (then the first answer means nothing)."""
        uv = q @ self.frame
        g = (uv - self.origin) / self.cell
        idx = np.flatnonzero((g.min(axis=1) >= 0.0) & (g.max(axis=1) <= self.cells))  # else the ray meets nothing
        cell = np.minimum(g[idx].astype(np.int64), self.cells - 1)
        flat_cell = cell[:, 0] * self.cells + cell[:, 1]
        first = self.start[flat_cell]
        count = self.start[flat_cell + 1] - first
        if int(count.sum()) <= _PAIR_CHUNK:
            inside, ambiguous = np.zeros(len(q), dtype=bool), np.zeros(len(q), dtype=bool)
            inside[idx], ambiguous[idx] = self._pairs(q[idx], uv[idx], first, count)
            return inside, ambiguous
        inside, ambiguous = np.zeros(len(q), dtype=bool), np.zeros(len(q), dtype=bool)
        total = np.cumsum(count)
        lo = 0
        while lo < len(idx):
            hi = max(lo + 1, int(np.searchsorted(total, (total[lo - 1] if lo else 0) + _PAIR_CHUNK, side="right")))
            part = idx[lo:hi]
            inside[part], ambiguous[part] = self._pairs(q[part], uv[part], first[lo:hi], count[lo:hi])
            lo = hi
        return inside, ambiguous

    def _pairs(self, q: FloatArray, uv: FloatArray, first: IntArray, count: IntArray) -> tuple[BoolArray, BoolArray]:
        """:meth:`winding` for points (k, 3) whose shadows ``uv`` (k, 2) lie in bins holding
        ``count`` triangles from ``first`` on."""
        k = len(q)
        point = np.repeat(np.arange(k), count)
        tri = self.members[np.arange(len(point)) + np.repeat(first - (np.cumsum(count) - count), count)]
        w = uv[point][:, None, :] - self.corner[tri]  # (p, 3, 2) from each shadow corner
        side = self.side[tri]
        dist = (side[..., 0] * w[..., 1] - side[..., 1] * w[..., 0]) * self.inv_length[tri]
        flat = self.flat[tri]
        hit = ~flat & (dist.min(axis=1) > self.tol)
        near = ~flat & ~hit & (dist.min(axis=1) >= -self.tol)
        if flat.any():
            near[flat] = _segment_distance(w[flat], side[flat]) <= self.tol
        hit_at = np.flatnonzero(hit)
        ht = tri[hit_at]
        depth = (self.offset[ht] - np.einsum("ij,ij->i", self.normal[ht], q[point[hit_at]])) / self.nd[ht]
        near[hit_at[np.abs(depth) <= self.tol]] = True
        ambiguous = np.zeros(k, dtype=bool)
        ambiguous[point[near]] = True
        ahead = depth > self.tol
        crossing_point, crossing_tri = point[hit_at[ahead]], ht[ahead]
        step = np.sign(self.nd[crossing_tri])
        if self.solids == 1:
            return np.abs(np.bincount(crossing_point, weights=step, minlength=k)) > 0.5, ambiguous
        keys, slot = np.unique(crossing_point * self.solids + self.solid[crossing_tri], return_inverse=True)
        winding = np.bincount(slot.reshape(-1), weights=step, minlength=len(keys))
        inside = np.zeros(k, dtype=bool)
        inside[keys[np.abs(winding) > 0.5] // self.solids] = True
        return inside, ambiguous


def _segment_distance(w: FloatArray, side: FloatArray) -> FloatArray:
    """Least distance (p,) from a point to the three edges of a shadow triangle, given the
    point relative to each corner ``w`` (p, 3, 2) and the edges ``side`` (p, 3, 2)."""
    ll = np.einsum("pij,pij->pi", side, side)
    t = np.clip(np.divide(np.einsum("pij,pij->pi", w, side), ll, out=np.zeros_like(ll), where=ll > 0.0), 0.0, 1.0)
    gap: FloatArray = np.linalg.norm(w - t[..., None] * side, axis=2).min(axis=1)
    return gap


def _bin_resolution(lo: FloatArray, hi: FloatArray, span: FloatArray) -> int:
    """Bins along each side of the shadow: the most, up to the square root of the
    triangle count, whose total entries stay within :data:`_BIN_BUDGET` per triangle."""
    t = len(lo)

    def entries(r: int) -> int:
        cell = span / r
        i0 = np.clip(np.floor(lo / cell), 0, r - 1)
        i1 = np.clip(np.floor(hi / cell), 0, r - 1)
        return int(np.prod(i1 - i0 + 1, axis=1).sum())

    best, top = 1, max(1, math.ceil(math.sqrt(t)))
    while best < top:
        mid = (best + top + 1) // 2
        if entries(mid) <= _BIN_BUDGET * t:
            best = mid
        else:
            top = mid - 1
    return best


def _bin_members(i0: IntArray, i1: IntArray, cells: int) -> tuple[IntArray, NDArray[np.int32]]:
    """Bins (CSR: ``start`` (cells^2 + 1,), ``members``) of triangles covering the index
    rectangles ``i0``..``i1`` (t, 2)."""
    width = i1 - i0 + 1
    n = width[:, 0] * width[:, 1]
    tri = np.repeat(np.arange(len(n)), n)
    k = np.arange(len(tri)) - np.repeat(np.cumsum(n) - n, n)
    i = i0[tri, 0] + k // width[tri, 1]
    j = i0[tri, 1] + k % width[tri, 1]
    cell = i * cells + j
    order = np.argsort(cell, kind="stable")
    start = np.zeros(cells * cells + 1, dtype=np.int64)
    start[1:] = np.cumsum(np.bincount(cell, minlength=cells * cells))
    return start, tri[order].astype(np.int32)


# --------------------------------------------------------------------------- solid


class MeshSolid:
    """The closed solids and open surfaces of a triangle soup, with a point-in-solid test.

    ``vertices`` (n, 3) in mm and ``faces`` (m, 3) vertex numbers. Vertices are merged by
    position: exact duplicates, then transitively any two closer than
    :data:`MERGE_TOLERANCE` times the bounding-box diagonal (so float noise in an export
    still closes a shell). After merging, a triangle with a repeated corner is dropped, and
    a triangle given more than once (either winding) is kept once. A triangle thinner than
    the tolerance counts as zero-area but is kept: it counts for closedness (a sliver can
    close a T-junction) and adds nothing to a winding number. T-junctions without such a
    sliver are not repaired: the faces around them are open.

    Closedness: a closed solid is a set of triangles with orientations that uses every
    edge as often in one direction as in the other (a 2-cycle), found as :func:`_solids`
    says, oriented to positive volume. Every other triangle is an open surface.

    :meth:`contains` uses an occupancy grid over the solids' bounding box: a cell that no
    triangle's bounding box touches holds no surface, so one exact answer holds for all of
    it; only exact answers are cached, so a result never depends on the order of queries.
    The object does not change after construction except for these caches and the ray
    bins of the second and third direction, built on first need.
    """

    def __init__(self, vertices: npt.ArrayLike, faces: npt.ArrayLike) -> None:
        v, f = _checked(vertices, faces)
        used = v[_referenced(f, len(v))]
        diagonal = float(np.linalg.norm(used.max(axis=0) - used.min(axis=0)))
        self._tol = MERGE_TOLERANCE * diagonal
        v, f = _merged(v, f, self._tol)
        self._centre = (v.max(axis=0) + v.min(axis=0)) / 2.0
        rel = v - self._centre
        self._zero_area = int(_zero_area(rel[f], self._tol).sum())
        keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])
        f = f[keep]
        once = _row_groups(np.sort(f, axis=1))[1]
        self._repeated = len(f) - len(once)
        f = f[np.sort(once)]
        self._vertices: FloatArray = _readonly(v)
        self._faces: IntArray = _readonly(f)
        if len(f):
            solid_face, solid_sign, solid_id, volume = _solids(rel, f, self._tol)
        else:
            solid_face = solid_sign = solid_id = np.zeros(0, dtype=np.int64)
            volume = np.zeros(0)
        self._volumes: FloatArray = _readonly(volume)
        self._solid_count = len(volume)
        closed = np.zeros(len(f), dtype=bool)
        closed[solid_face] = True
        oriented = _oriented(f[solid_face], solid_sign)
        self._closed_faces: IntArray = _readonly(oriented[np.unique(solid_face, return_index=True)[1]])
        self._open_faces: IntArray = _readonly(f[~closed])
        self._surface_count = _vertex_components(self._open_faces, len(v))[0]
        self._points, self._reach = _components(rel, f)
        self._points = _readonly(self._points + self._centre)
        self._tri = rel[oriented]  # (t, 3, 3) the solids' triangles, relative to the centre
        self._solid = solid_id
        self._solid_rows: IntArray = _readonly(oriented)
        self._rays: list[_Rays] = []
        self._grid_setup()
        self._centre_t = tuple(float(x) for x in self._centre)
        self._lower_t = tuple(float(x) for x in self._lower)
        self._upper_t = tuple(float(x) for x in self._upper)
        self._top_t = tuple(int(n) - 1 for n in self._status.shape)
        self._top_a = np.asarray(self._top_t, dtype=np.int64)

    @classmethod
    def from_mesh(cls, mesh: trimesh.Trimesh) -> MeshSolid:
        """The solid of a trimesh mesh's triangles (its own processing plays no part)."""
        return cls(np.asarray(mesh.vertices), np.asarray(mesh.faces))

    # -- point in solid

    def _grid_setup(self) -> None:
        """The occupancy grid (64 to 128 cells a side) over the solids' bounding box.

        Cells that no triangle's box touches (grown by the tolerance) hold no surface, nor
        does any face-connected region of them, so one exact answer settles each region:
        its first cell's centre is tested now. A region whose test was ambiguous along
        every ray stays unknown; its cells learn their answers one by one on first query."""
        if len(self._tri) == 0:
            self._lower = self._upper = np.zeros(3)
            self._cell = 1.0
            self._status = np.full((1, 1, 1), _OUTSIDE, dtype=np.int8)
            return
        corners = self._tri.reshape(-1, 3)
        self._lower, self._upper = corners.min(axis=0), corners.max(axis=0)
        extent = np.maximum(self._upper - self._lower, max(self._tol, 1e-300))
        longest = int(np.clip(math.ceil(4.0 * len(self._tri) ** (1.0 / 3.0)), 64, 128))
        self._cell = float(extent.max()) / longest
        shape = tuple(int(n) for n in np.clip(np.ceil(extent / self._cell), 1, longest))
        top = np.asarray(shape)
        lo = np.clip(np.floor((self._tri.min(axis=1) - self._tol - self._lower) / self._cell), 0, top - 1)
        hi = np.clip(np.floor((self._tri.max(axis=1) + self._tol - self._lower) / self._cell), 0, top - 1) + 1
        # Mark every cell a triangle's box touches: +-1 at the box's corners, then sums.
        padded = tuple(int(n) for n in top + 1)
        at, weight = [], []
        for corner in range(8):
            pick = [(corner >> axis) & 1 for axis in range(3)]
            index = tuple((hi[:, axis] if pick[axis] else lo[:, axis]).astype(np.int64) for axis in range(3))
            at.append(np.ravel_multi_index(index, padded))
            weight.append(np.full(len(lo), -1.0 if sum(pick) % 2 else 1.0))
        cover = np.bincount(np.concatenate(at), weights=np.concatenate(weight), minlength=math.prod(padded))
        cover = cover.reshape(padded).cumsum(axis=0).cumsum(axis=1).cumsum(axis=2)
        mixed = cover[:shape[0], :shape[1], :shape[2]] > 0.5
        self._status = np.where(mixed, _MIXED, _UNKNOWN).astype(np.int8)
        region, count = ndimage.label(~mixed)
        if count == 0:
            return
        cells = np.flatnonzero(region)
        some = np.zeros(count + 1, dtype=np.int64)
        some[region.reshape(-1)[cells]] = cells  # some cell of each region
        centres = self._lower + (np.stack(np.unravel_index(some[1:], shape), axis=1) + 0.5) * self._cell
        inside, exact = self._exact(centres)
        value = np.zeros(count + 1, dtype=np.int8)
        value[1:] = np.where(exact, np.where(inside, _INSIDE, _OUTSIDE), _UNKNOWN)
        clean = ~mixed
        self._status[clean] = value[region[clean]]

    def _direction(self, k: int) -> _Rays:
        while len(self._rays) <= k:
            self._rays.append(_Rays(self._tri, self._solid, _DIRECTIONS[len(self._rays)], self._tol))
        return self._rays[k]

    def _exact(self, q: FloatArray) -> tuple[BoolArray, BoolArray]:
        """Per point (k, 3) relative to the centre: inside, and whether that is exact (False
        when every ray was ambiguous: the point is on or within rounding of the surface,
        and counts as inside)."""
        inside = np.ones(len(q), dtype=bool)
        exact = np.zeros(len(q), dtype=bool)
        pending = np.arange(len(q))
        for k in range(len(_DIRECTIONS)):
            if pending.size == 0:
                break
            answer, ambiguous = self._direction(k).winding(q[pending])
            settled = pending[~ambiguous]
            inside[settled], exact[settled] = answer[~ambiguous], True
            pending = pending[ambiguous]
        return inside, exact

    def contains(self, points: npt.ArrayLike) -> BoolArray:
        """Per point (k, 3) mm: True when it lies inside the union of the closed solids.

        A point on a solid's surface or within the tolerance of it answers True, and so does
        one for which every ray direction is ambiguous (the safe answer for a collision
        check); every other answer is exact. Open surfaces contain nothing."""
        q = np.asarray(points, dtype=np.float64)
        if q.ndim != 2 or q.shape[1] != 3:
            raise ValueError(f"points must be a (k, 3) array, not shape {q.shape}")
        if len(q) <= _FEW:
            return self._contains_few(q)
        if not np.isfinite(q).all():
            raise ValueError("points must be finite")
        result = np.zeros(len(q), dtype=bool)
        if self._solid_count == 0:
            return result
        rel = q - self._centre
        at = np.flatnonzero(np.all((rel >= self._lower) & (rel <= self._upper), axis=1))
        cell = np.minimum(((rel[at] - self._lower) / self._cell).astype(np.int64), self._top_a)
        status = self._status[cell[:, 0], cell[:, 1], cell[:, 2]]
        result[at[status == _INSIDE]] = True
        ask = (status == _UNKNOWN) | (status == _MIXED)
        if ask.any():
            result[at[ask]] = self._settle(rel[at[ask]], cell[ask], status[ask] == _UNKNOWN)
        return result

    def _contains_few(self, q: FloatArray) -> BoolArray:
        """:meth:`contains` for a few points: the grid looked up in plain Python, faster than
        array operations on tiny arrays."""
        centre, lower, upper, top, size, status = (self._centre_t, self._lower_t, self._upper_t, self._top_t,
                                                   self._cell, self._status)
        result = [False] * len(q)
        ask: list[int] = []
        cells: list[tuple[int, int, int]] = []
        for i, p in enumerate(q.tolist()):
            if not all(map(math.isfinite, p)):
                raise ValueError("points must be finite")
            if self._solid_count == 0:
                continue
            r = [x - c for x, c in zip(p, centre, strict=True)]
            if not all(lo <= x <= hi for lo, x, hi in zip(lower, r, upper, strict=True)):
                continue
            cell = (min(int((r[0] - lower[0]) / size), top[0]), min(int((r[1] - lower[1]) / size), top[1]),
                    min(int((r[2] - lower[2]) / size), top[2]))
            known = status[cell]
            if known == _INSIDE:
                result[i] = True
            elif known != _OUTSIDE:
                ask.append(i)
                cells.append(cell)
        out = np.array(result, dtype=bool)
        if ask:
            cell_array = np.array(cells, dtype=np.int64)
            unknown = status[cell_array[:, 0], cell_array[:, 1], cell_array[:, 2]] == _UNKNOWN
            out[ask] = self._settle(q[ask] - self._centre, cell_array, unknown)
        return out

    def _settle(self, rel: FloatArray, cell: IntArray, unknown: BoolArray) -> BoolArray:
        """Exact answers for points ``rel`` (k, 3) relative to the centre, in grid cells
        ``cell`` (k, 3); cached for the cells still ``unknown`` when the answer is exact."""
        inside, exact = self._exact(rel)
        learn = exact & unknown
        c = cell[learn]
        self._status[c[:, 0], c[:, 1], c[:, 2]] = np.where(inside[learn], _INSIDE, _OUTSIDE)
        return inside

    # -- what it is

    @property
    def vertices(self) -> FloatArray:
        """The merged vertices (n, 3) mm that every face array here refers to."""
        return self._vertices

    @property
    def faces(self) -> IntArray:
        """Every kept triangle (m, 3): repeated-corner and repeated triangles dropped."""
        return self._faces

    @property
    def closed_faces(self) -> IntArray:
        """The triangles (c, 3) of the closed solids, each once, outward for the first
        solid it bounds (a face between two solids bounds both)."""
        return self._closed_faces

    @property
    def open_faces(self) -> IntArray:
        """The triangles (o, 3) of the open surfaces."""
        return self._open_faces

    @property
    def solid_count(self) -> int:
        """How many closed solids (2-cycles) there are."""
        return self._solid_count

    @property
    def surface_count(self) -> int:
        """How many open surfaces (pieces of open triangles sharing vertices) there are."""
        return int(self._surface_count)

    @property
    def zero_area_count(self) -> int:
        """How many input triangles have zero area (within the tolerance), dropped or kept."""
        return self._zero_area

    @property
    def repeated_count(self) -> int:
        """How many triangles repeated another (either winding) and were dropped."""
        return self._repeated

    @property
    def volumes(self) -> FloatArray:
        """Each closed solid's volume (solid_count,) mm^3 (overlaps counted in each)."""
        return self._volumes

    @property
    def tolerance(self) -> float:
        """The rounding level (mm): :data:`MERGE_TOLERANCE` times the bounding-box diagonal."""
        return self._tol

    def solid_faces(self, k: int) -> IntArray:
        """The triangles (t, 3) of closed solid ``k`` (0 .. solid_count - 1), turned
        outward, as vertex numbers of :attr:`vertices` (a triangle may belong to several
        solids)."""
        if not 0 <= k < self._solid_count:
            raise ValueError(f"no solid {k}: there are {self._solid_count}")
        faces: IntArray = self._solid_rows[self._solid == k]
        return faces

    @property
    def component_points(self) -> FloatArray:
        """One vertex (p, 3) mm of each connected piece (triangles sharing vertices), open
        or closed."""
        return self._points

    @property
    def component_reach(self) -> FloatArray:
        """A lower bound (p,) mm on each connected piece's diameter."""
        return self._reach

    @property
    def solid_reach(self) -> float:
        """An upper bound (mm) on the diameter of the union of the closed solids: the
        diagonal of their bounding box (0 when there are none)."""
        return float(np.linalg.norm(self._upper - self._lower)) if self._solid_count else 0.0

    @property
    def guarantee(self) -> str:
        """What a collision check can rely on, in words."""
        parts = []
        if self._solid_count:
            parts.append("a closed solid is solid: a part wholly inside it collides")
        if len(self._open_faces):
            parts.append("an open surface is a surface only: crossing it collides, lying beside or behind it does not")
        return "; ".join(parts) or "no triangles with area: nothing collides"

    @property
    def nbytes(self) -> int:
        """Bytes held in arrays (the ray bins built so far included)."""
        held = (self._vertices, self._faces, self._closed_faces, self._open_faces, self._volumes, self._points,
                self._reach, self._tri, self._solid, self._status)
        return sum(a.nbytes for a in held) + sum(r.nbytes for r in self._rays)

    def describe(self) -> str:
        """One line, e.g. ``3 closed solids (36 triangles), 2 open surfaces (8 triangles),
        1 zero-area triangle``."""
        text = (f"{_plural(self._solid_count, 'closed solid')} ({_plural(len(self._closed_faces), 'triangle')}), "
                f"{_plural(self.surface_count, 'open surface')} ({_plural(len(self._open_faces), 'triangle')})")
        if self._zero_area:
            text += f", {_plural(self._zero_area, 'zero-area triangle')}"
        if self._repeated:
            text += f", {_plural(self._repeated, 'repeated triangle')} dropped"
        return text

    def __repr__(self) -> str:
        return f"MeshSolid({self.describe()})"


def _sums(label: IntArray, weight: npt.ArrayLike, n: int) -> FloatArray:
    """The sum (n,) of ``weight`` per ``label`` in 0..n-1."""
    total: FloatArray = np.bincount(label, weights=np.asarray(weight, dtype=np.float64), minlength=n).astype(np.float64)
    return total


def _plural(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _readonly(a: _A) -> _A:
    """``a`` (any array) made read-only, so that a property can hand it out."""
    a.flags.writeable = False
    return a


def _oriented(faces: IntArray, sign: IntArray) -> IntArray:
    """``faces`` (k, 3), reversed where ``sign`` is -1."""
    out = faces.copy()
    flip = sign < 0
    out[flip] = out[flip][:, [0, 2, 1]]
    return out


def _vertex_components(faces: IntArray, n: int) -> tuple[int, IntArray]:
    """Connected pieces of triangles sharing vertices: their number and each vertex's
    piece (-1 for a vertex no triangle uses)."""
    if len(faces) == 0:
        return 0, np.full(n, -1, dtype=np.int64)
    a, b = faces.reshape(-1), faces[:, [1, 2, 0]].reshape(-1)
    _, label = connected_components(coo_matrix((np.ones(len(a)), (a, b)), shape=(n, n)), directed=False)
    used = np.zeros(n, dtype=bool)
    used[a] = True
    kept, piece = np.unique(label[used], return_inverse=True)
    out = np.full(n, -1, dtype=np.int64)
    out[used] = piece.reshape(-1)
    return len(kept), out


def _components(rel: FloatArray, faces: IntArray) -> tuple[FloatArray, FloatArray]:
    """One vertex (p, 3) of each connected piece and a lower bound (p,) on its diameter:
    the larger of its bounding box's longest side and its greatest distance from that vertex."""
    count, piece = _vertex_components(faces, len(rel))
    if count == 0:
        return np.zeros((0, 3)), np.zeros(0)
    used = np.flatnonzero(piece >= 0)
    order = used[np.argsort(piece[used], kind="stable")]
    starts = np.flatnonzero(np.r_[True, piece[order][1:] != piece[order][:-1]])
    points = rel[order[starts]]
    side = (np.maximum.reduceat(rel[order], starts, axis=0) - np.minimum.reduceat(rel[order], starts, axis=0)).max(1)
    far = np.maximum.reduceat(np.linalg.norm(rel[order] - np.repeat(points, np.diff(np.r_[starts, len(order)]),
                                                                           axis=0), axis=1), starts)
    return points, _readonly(np.maximum(side, far))


# ------------------------------------------------------------------------- nesting


class Nesting:
    """Does one mesh lie inside the other's solid, given that their surfaces do not cross?

    ``moving`` is in its own frame, placed by a rotation and translation (mm); ``static``
    is in the world frame. Built once per pair. FCL's collide reports crossing surfaces
    only; when none cross, each connected piece (triangles sharing vertices, open or
    closed) of either mesh lies wholly in one region of the other's complement, where the
    other's winding numbers do not change (a winding number is constant on a connected set
    that does not meet its shell). So one vertex per piece decides: the piece lies inside
    the other's solid exactly when that vertex does. A piece longer than the diagonal of the
    other's solids' bounding box can never fit inside them and is not tested; neither is
    anything against a mesh without closed solids. (No volume bound: a self-intersecting
    shell's volume does not bound the space it encloses.)
    """

    def __init__(self, moving: MeshSolid, static: MeshSolid) -> None:
        self._moving, self._static = moving, static
        self._moving_points = _fitting(moving, static)
        self._static_points = _fitting(static, moving)

    @property
    def possible(self) -> bool:
        """False when neither mesh can ever lie inside the other's solid."""
        return len(self._moving_points) > 0 or len(self._static_points) > 0

    def nested(self, rotation: npt.ArrayLike, translation: npt.ArrayLike) -> bool:
        """True when, with ``moving`` placed at (rotation (3, 3), translation (3,) mm), a
        connected piece of either mesh lies inside the other's closed solids."""
        r = np.asarray(rotation, dtype=np.float64)
        t = np.asarray(translation, dtype=np.float64)
        if len(self._moving_points) and self._static.contains(self._moving_points @ r.T + t).any():
            return True
        return bool(len(self._static_points) and self._moving.contains((self._static_points - t) @ r).any())


def _fitting(inner: MeshSolid, outer: MeshSolid) -> FloatArray:
    """The representative points (p, 3) of the pieces of ``inner`` short enough to fit in
    ``outer``'s solids."""
    if outer.solid_count == 0:
        return np.zeros((0, 3))
    bound = outer.solid_reach * (1.0 + 1e-9) + 2.0 * (outer.tolerance + inner.tolerance)
    points: FloatArray = inner.component_points[inner.component_reach <= bound]
    return points


__all__ = ["COORDINATE_LIMIT", "MERGE_TOLERANCE", "TRIANGLE_LIMIT", "MeshSolid", "Nesting"]
