"""Display meshes of an assembly, built once per set of figures.

Each static part is drawn from its visual mesh (or its collision mesh, see
:attr:`FigureSettings.mesh`) at its placement, in its own colour, with the creases of
its collision mesh as its outline (drawn in 3-D for see-through parts, in the flat
projections for all); the moving part's mesh is kept
in its own frame and placed at states through the space (:meth:`MotionSpace.rotations`).
The view box follows from the assembly: the static parts' bounding box, cut to where
the moving part can be (the working volume grown by the part's reach), so a large
environment mesh does not shrink the scene to a speck.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from numpy.typing import NDArray

from ...model.assembly import Assembly, MovingPart, StaticPart
from ...spaces import MotionSpace
from ...spaces.base import Array
from .scene import RGBA, feature_edges, mesh_triangles, place, reduce_faces
from .settings import FigureSettings


@dataclass(frozen=True)
class ShownPart:
    """A static part as drawn: world ``triangles`` (n, 3, 3), the creases of its
    collision mesh as ``edges`` (m, 2, 3) (world, mm) and its ``rgba``."""

    name: str
    triangles: Array
    edges: Array
    rgba: RGBA

    @property
    def see_through(self) -> bool:
        """True when the part's own colour is not opaque."""
        return self.rgba[3] < 1.0


@dataclass(frozen=True)
class DisplayModels:
    """The static parts as drawn, the moving part's triangles (n, 3, 3) in its own frame,
    and ``view``: corners (2, 3) of the box every scene shows at least (mm)."""

    static: tuple[ShownPart, ...]
    moving: Array
    moving_name: str
    moving_rgba: RGBA
    view: Array

    @property
    def bounds(self) -> Array:
        """Corners (2, 3) of the view box, mm."""
        return self.view


def shown_mesh(part: StaticPart | MovingPart, settings: FigureSettings, budget: int | None = None) -> trimesh.Trimesh:
    """The mesh of ``part`` the figures draw: its visual mesh (its collision mesh when it
    has none, or when ``settings.mesh`` says so), at most ``budget`` (default
    ``settings.max_faces``) triangles."""
    mesh = part.visual if settings.mesh == "visual" and part.visual is not None else part.collision
    return reduce_faces(mesh, settings.max_faces if budget is None else budget)


def reachable_box(assembly: Assembly, reach: float) -> Array:
    """Corners (2, 3): where any point of the moving part can be, its frame origin staying
    in the working volume and no point farther than ``reach`` from it."""
    box: Array = np.stack([np.asarray(assembly.volume.lower) - reach, np.asarray(assembly.volume.upper) + reach])
    return box


def _inside(triangles: Array, box: Array) -> NDArray[np.bool_]:
    """Mask (n,) of the triangles (or segments) whose bounding box meets ``box`` (2, 3)."""
    if triangles.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    mask: NDArray[np.bool_] = (np.all(triangles.min(axis=1) <= box[1], axis=1)
                               & np.all(triangles.max(axis=1) >= box[0], axis=1))
    return mask


def _static(part: StaticPart, settings: FigureSettings, box: Array) -> ShownPart:
    rot, pos = part.placement.rotation(), np.asarray(part.placement.position, dtype=np.float64)
    tris = place(mesh_triangles(shown_mesh(part, settings)), rot, pos)
    outline = reduce_faces(part.collision, settings.max_faces)
    edges = place(feature_edges(outline, settings.crease_deg), rot, pos)
    edges = edges[_inside(edges, box)]
    return ShownPart(part.name, tris[_inside(tris, box)], edges, part.rgba)


def display_models(assembly: Assembly, settings: FigureSettings) -> DisplayModels:
    """The assembly's meshes as drawn (see the module docstring)."""
    moving = mesh_triangles(shown_mesh(assembly.moving, settings))
    reach = max(assembly.moving.reach, float(np.linalg.norm(moving.reshape(-1, 3), axis=1).max(initial=0.0)))
    box = reachable_box(assembly, reach)
    static = tuple(_static(p, settings, box) for p in assembly.static)
    pts = [p.triangles.reshape(-1, 3) for p in static if p.triangles.size]
    if pts:
        allpts = np.concatenate(pts)
        view = np.stack([np.maximum(allpts.min(axis=0), box[0]), np.minimum(allpts.max(axis=0), box[1])])
    else:
        view = np.stack([np.asarray(assembly.volume.lower, float), np.asarray(assembly.volume.upper, float)])
    return DisplayModels(static=static, moving=moving, moving_name=assembly.moving.name,
                         moving_rgba=assembly.moving.rgba, view=view)


def parts_at(models: DisplayModels, space: MotionSpace, states: Array) -> list[Array]:
    """The moving part's triangles (n, 3, 3), world mm, at each of ``states`` (k, dim)."""
    q = np.atleast_2d(np.asarray(states, dtype=np.float64))
    rots = space.rotations(q)
    return [place(models.moving, r, p) for r, p in zip(rots, q[:, :3], strict=True)]


def part_at(models: DisplayModels, space: MotionSpace, state: Array) -> Array:
    """The moving part's triangles (n, 3, 3), world mm, at one state (dim,)."""
    return parts_at(models, space, np.asarray(state, dtype=np.float64)[None, :])[0]
