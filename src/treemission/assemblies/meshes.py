"""Mesh files for problem files: reading, unit scaling, what kind of mesh they hold,
mass properties.

Shared by the TOML reader and the OMPL.app reader. A file is taken as users have it:
a triangle soup is merged by position, several geometries are one mesh, zero-area
triangles are kept, and open surfaces and overlapping closed shells are accepted
(:class:`~treemission.geometry.solids.MeshSolid` says which is which: a closed solid is
solid, an open surface is a surface). Refused, in one line naming the file, is only what
cannot be used: a missing or unreadable file, an unsupported format, no triangles,
coordinates that are not finite or are absurdly large. Lengths are mm once read.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from ..errors import InputError
from ..geometry import rotations
from ..geometry.solids import MeshSolid
from ..model.assembly import MassProperties

UNITS = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "inch": 25.4}
"""Millimetres per unit of a problem file."""

MESH_SUFFIXES = (".stl", ".obj", ".ply", ".glb")
"""Mesh formats a TOML problem file may name."""

KG_MM2_TO_KG_M2 = 1e-6
"""kg mm^2 -> kg m^2."""

MM3_PER_M3 = 1e9
"""mm^3 in one m^3."""


def one_line(exc: BaseException) -> str:
    """An exception's message on one line, for an error that wraps it."""
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= 200 else text[:197] + "..."


def unit_scale(unit: object, where: str) -> float:
    """mm per ``unit`` (a name from :data:`UNITS`); raises :class:`InputError` naming ``where``."""
    if not isinstance(unit, str) or unit not in UNITS:
        raise InputError(f"{where}: unknown unit {unit!r}; units: {', '.join(UNITS)}")
    return UNITS[unit]


def read_mesh(path: Path, scale: float = 1.0) -> trimesh.Trimesh:
    """The triangles of a mesh file (STL, OBJ, PLY, GLB; a scene's meshes are
    concatenated with their placements applied), scaled by ``scale`` (mm per file unit),
    with vertices merged by position and checked usable (:func:`usable`). Nothing is
    repaired."""
    if not path.is_file():
        raise InputError(f"{path}: no such mesh file")
    if path.suffix.lower() not in MESH_SUFFIXES:
        raise InputError(f"{path}: unsupported mesh format {path.suffix!r}; formats: "
                         f"{', '.join(s[1:].upper() for s in MESH_SUFFIXES)}")
    try:
        loaded = trimesh.load(str(path), force="mesh", process=False)  # raw: a NaN is refused, not dropped
    except Exception as exc:  # trimesh raises many types for a malformed file
        raise InputError(f"{path}: cannot read the mesh ({one_line(exc)})") from exc
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise InputError(f"{path}: the file holds no triangles")
    return usable(from_triangles(np.asarray(loaded.vertices) * scale, np.asarray(loaded.faces)), path)


def from_triangles(vertices: np.ndarray, faces: np.ndarray) -> trimesh.Trimesh:
    """A mesh of vertices (n, 3) and faces (m, 3) with vertices merged by position (a
    triangle soup becomes one connected mesh), a face given twice (in either winding) kept
    once and unused vertices gone. Zero-area triangles are kept: they can close a shell
    (:class:`MeshSolid` sorts them)."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if v.ndim != 2 or v.shape[1:] != (3,) or f.ndim != 2 or f.shape[1:] != (3,):
        raise InputError(f"a mesh needs vertices (n, 3) and faces (m, 3), got {v.shape} and {f.shape}")
    mesh = trimesh.Trimesh(v, f, process=False)
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    mesh.update_faces(mesh.unique_faces())
    mesh.remove_unreferenced_vertices()
    return mesh


def usable(mesh: trimesh.Trimesh, path: Path) -> trimesh.Trimesh:
    """``mesh`` when a collision check can use it: its closed solids and open surfaces
    sorted (:class:`~treemission.geometry.solids.MeshSolid`) without an error; else
    :class:`InputError` naming ``path``. Solids of a closed mesh are turned outward."""
    solid = kinds(mesh, path)
    if solid.solid_count and not len(solid.open_faces) and mesh.is_watertight:
        trimesh.repair.fix_normals(mesh)
    return mesh


def kinds(mesh: trimesh.Trimesh, path: Path | str) -> MeshSolid:
    """What kinds of mesh ``mesh`` holds (:class:`MeshSolid`); :class:`InputError` naming
    ``path`` when it cannot be used."""
    try:
        return MeshSolid.from_mesh(mesh)
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None


def closed(mesh: trimesh.Trimesh, path: Path) -> trimesh.Trimesh:
    """``mesh`` checked to enclose one solid or several (a convex piece, a moving part's
    body), its faces turned outwards; raises :class:`InputError` naming ``path`` when it
    has open surfaces."""
    solid = kinds(mesh, path)
    if solid.solid_count == 0 or len(solid.open_faces):
        raise InputError(f"{path}: the mesh is not closed ({solid.describe()}); a convex piece must enclose a solid")
    if mesh.is_watertight:
        trimesh.repair.fix_normals(mesh)
    return mesh


def massive(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """The body whose mass stands for ``mesh``'s: the mesh itself when it is one closed
    shell, else its closed solids' triangles (turned outwards; overlaps count twice),
    else, for a mesh of open surfaces only, its convex hull."""
    if mesh.is_watertight and mesh.is_winding_consistent and float(mesh.volume) > 0:
        return mesh
    solid = MeshSolid.from_mesh(mesh)
    if solid.solid_count and float(solid.volumes.sum()) > 0:
        return trimesh.Trimesh(solid.vertices, solid.closed_faces, process=False)
    hull: trimesh.Trimesh = mesh.convex_hull
    return hull


def mass_properties(mesh: trimesh.Trimesh, *, density: float | None = None, mass: float | None = None
                    ) -> MassProperties:
    """Mass properties of a mesh (mm; its closed solids, :func:`massive`) of uniform
    ``density`` (kg/m^3) or total ``mass`` (kg): centre of mass (mm), principal moments
    (kg m^2) about it and the principal axes' orientation in the mesh frame."""
    if (density is None) == (mass is None):
        raise ValueError("give exactly one of density and mass")
    mesh = massive(mesh)
    volume = float(mesh.volume)  # mm^3
    if not volume > 0:
        raise InputError("the part encloses no volume to give it a mass")
    total = float(mass) if mass is not None else float(density) * volume / MM3_PER_M3  # type: ignore[arg-type]
    per_mm3 = total / volume
    tensor = np.asarray(mesh.moment_inertia, dtype=np.float64) / float(mesh.density) * per_mm3 * KG_MM2_TO_KG_M2
    moments, axes = np.linalg.eigh((tensor + tensor.T) / 2.0)
    if np.linalg.det(axes) < 0.0:
        axes[:, 2] = -axes[:, 2]
    quat = rotations.from_matrix(axes)
    com = np.asarray(mesh.center_mass, dtype=np.float64)
    return MassProperties(
        mass=total,
        com=(float(com[0]), float(com[1]), float(com[2])),
        inertia=(float(moments[0]), float(moments[1]), float(moments[2])),
        frame=(float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3])),
    )


def transformed(mesh: trimesh.Trimesh, rotation: np.ndarray, translation: np.ndarray | None = None
                ) -> trimesh.Trimesh:
    """A copy of ``mesh`` turned by ``rotation`` (3, 3) and then shifted by ``translation``."""
    tf = np.eye(4)
    tf[:3, :3] = rotation
    if translation is not None:
        tf[:3, 3] = translation
    moved: trimesh.Trimesh = mesh.copy().apply_transform(tf)
    return moved


SYMMETRY_TURNS = (37.0, 90.0, 143.0, 180.0)
"""Degrees by which a part is turned about its declared axis to test the symmetry."""


def symmetry_error(mesh: trimesh.Trimesh, samples: int = 2000) -> float:
    """How far (mm) the surface of ``mesh`` moves when turned about its +z axis through
    the origin: the largest distance from a turned vertex (up to ``samples`` of them)
    to the unturned surface, over the turns in :data:`SYMMETRY_TURNS`. About zero for a
    part symmetric about +z (the tessellation's sag for a faceted one)."""
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    step = max(1, len(vertices) // samples)
    points = vertices[::step]
    worst = 0.0
    for degrees in SYMMETRY_TURNS:
        a = np.radians(degrees)
        c, s = np.cos(a), np.sin(a)
        turned = points @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]).T
        _, distance, _ = trimesh.proximity.closest_point(mesh, turned)
        worst = max(worst, float(np.max(distance)))
    return worst


__all__ = ["MESH_SUFFIXES", "SYMMETRY_TURNS", "UNITS", "closed", "from_triangles", "kinds", "mass_properties",
           "massive", "one_line", "read_mesh", "symmetry_error", "transformed", "unit_scale", "usable"]
