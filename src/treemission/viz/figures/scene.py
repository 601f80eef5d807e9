"""Meshes as shaded polygons in matplotlib 3-D axes.

Everything is in world mm. A :class:`Layer` is a set of triangles (n, 3, 3) with one
RGBA colour, :class:`Lines` a set of segments (m, 2, 3). :func:`draw_layers` puts all
of an axes' layers and lines into *one* ``Poly3DCollection`` (segments as degenerate
triangles with only an edge), so that mplot3d's painter sort orders the faces and
creases of different bodies against each other; faces are shaded by a two-sided
Lambert term from their normals.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import trimesh
from mpl_toolkits.mplot3d import Axes3D
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from ...spaces.base import Array

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class Layer:
    """Triangles (n, 3, 3) in world mm drawn in one RGBA colour."""

    triangles: Array
    rgba: RGBA


@dataclass(frozen=True)
class Lines:
    """Line segments (m, 2, 3) in world mm drawn in one RGBA colour; ``width``
    (points) counts only for overlays (see :func:`draw_overlay`)."""

    segments: Array
    rgba: RGBA
    width: float = 1.0


def place(triangles: Array, rotation: Array, position: Array) -> Array:
    """Part-frame triangles (n, 3, 3) at a placement: ``v @ R.T + p``; returns (n, 3, 3)."""
    return triangles @ np.asarray(rotation).T + np.asarray(position)


def mesh_triangles(mesh: trimesh.Trimesh) -> Array:
    """The triangles of a mesh as (n, 3, 3) vertex coordinates."""
    triangles: Array = np.asarray(mesh.vertices, dtype=np.float64)[np.asarray(mesh.faces)]
    return triangles


def reduce_faces(mesh: trimesh.Trimesh, max_faces: int) -> trimesh.Trimesh:
    """``mesh`` itself when it has at most ``max_faces`` triangles, else a coarser copy
    for drawing: vertices merged by clustering on a grid (each cell's vertices become
    their mean), triangles that collapse or repeat dropped, the cell grown until the
    count fits. Keeps the outline of the shape within about one cell."""
    faces = np.asarray(mesh.faces, dtype=np.int64)
    if len(faces) <= max_faces:
        return mesh
    verts = np.asarray(mesh.vertices, dtype=np.float64)
    lo = verts.min(axis=0)
    cell = max(float(np.ptp(verts, axis=0).max()), 1e-9) / 512.0
    while True:
        key = np.floor((verts - lo) / cell).astype(np.int64)
        _, inverse = np.unique(key, axis=0, return_inverse=True)
        inverse = inverse.reshape(-1)
        counts = np.bincount(inverse)
        centres = np.zeros((counts.size, 3))
        np.add.at(centres, inverse, verts)
        centres /= counts[:, None]
        f = inverse[faces]
        f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
        f = f[np.unique(np.sort(f, axis=1), axis=0, return_index=True)[1]] if len(f) else f
        if len(f) <= max_faces:
            return trimesh.Trimesh(centres, f, process=False)
        cell *= 1.25


def feature_edges(mesh: trimesh.Trimesh, min_angle_deg: float = 30.0) -> Array:
    """Edges (m, 2, 3) where the faces meet at more than ``min_angle_deg``: the creases
    that outline a mesh (plate edges, hole rims), not the tessellation."""
    sharp = mesh.face_adjacency_angles > np.radians(min_angle_deg)
    edges: Array = np.asarray(mesh.vertices, dtype=np.float64)[mesh.face_adjacency_edges[sharp]]
    return edges


def view_direction(elev_deg: float, azim_deg: float) -> Array:
    """Unit vector (3,) from the scene towards an mplot3d camera at (elev, azim)."""
    e, a = np.radians(elev_deg), np.radians(azim_deg)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def lambert(triangles: Array, light: Array, ambient: float) -> Array:
    """Two-sided Lambert brightness in [ambient, 1] per triangle; (n,).

    ``light`` (3,) is the unit direction towards the light.
    """
    n = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    norm = np.linalg.norm(n, axis=1)
    cos = np.abs(n @ light) / np.where(norm > 0, norm, 1.0)
    return ambient + (1.0 - ambient) * cos


def draw_layers(ax: Axes3D, layers: Sequence[Layer], light: Array, ambient: float,
                lines: Sequence[Lines] = (), linewidth: float = 0.4) -> Poly3DCollection:
    """Add all layers and lines to ``ax`` as one shaded, depth-sorted collection.

    Opaque faces get an edge in their own colour (it closes antialiasing seams),
    see-through faces none (a doubled edge would show as a dark line). ``linewidth``
    (points) is shared by those edges and the lines: mplot3d cannot sort widths.
    """
    faces = np.concatenate([np.empty((0, 3, 3)), *(lay.triangles for lay in layers)], axis=0)
    face_rgba = np.concatenate([np.empty((0, 4)), *(_shaded(lay, light, ambient) for lay in layers)], axis=0)
    edge_rgba = face_rgba.copy()
    edge_rgba[edge_rgba[:, 3] < 1.0, 3] = 0.0
    if lines:
        segs = np.concatenate([ln.segments for ln in lines], axis=0)
        faces = np.concatenate([faces, segs[:, [0, 1, 1]]], axis=0)
        seg_rgba = np.concatenate([np.tile(ln.rgba, (ln.segments.shape[0], 1)) for ln in lines])
        face_rgba = np.concatenate([face_rgba, np.zeros_like(seg_rgba)])
        edge_rgba = np.concatenate([edge_rgba, seg_rgba])
    coll = Poly3DCollection(faces, facecolors=face_rgba, edgecolors=edge_rgba, linewidths=linewidth)
    ax.add_collection3d(coll)
    return coll


def _shaded(layer: Layer, light: Array, ambient: float) -> Array:
    """Per-triangle RGBA (n, 4): the layer colour scaled by its Lambert brightness."""
    k = lambert(layer.triangles, light, ambient)
    rgb = np.clip(np.asarray(layer.rgba[:3])[None, :] * k[:, None], 0.0, 1.0)
    return np.column_stack([rgb, np.full(k.shape[0], layer.rgba[3])])


def draw_overlay(ax: Axes3D, lines: Sequence[Lines]) -> None:
    """Draw ``lines`` over everything else in ``ax``, in order (diagram lines such as
    paths and trees, which should stay visible behind bodies)."""
    ax.computed_zorder = False
    for k, ln in enumerate(lines):
        if ln.segments.shape[0] == 0:
            continue
        ax.add_collection3d(Line3DCollection(ln.segments, colors=[ln.rgba], linewidths=ln.width,
                                             zorder=3 + k))


def frame_axes(ax: Axes3D, points: Array, pad: float = 0.04, zoom: float = 1.0) -> None:
    """Limits around ``points`` (n, 3) with equal scale on all three axes; ``zoom``
    enlarges the box within the axes."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    span = np.maximum(hi - lo, 1.0)
    lo, hi = lo - pad * span, hi + pad * span
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo), zoom=zoom)
