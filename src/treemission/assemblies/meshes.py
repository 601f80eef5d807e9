"""Mesh files for problem files: reading, unit scaling, what kind of mesh they hold,
mass properties.

Shared by the TOML reader and the OMPL.app reader. Every file a problem's readers read
goes through :func:`read_input`, which hashes the bytes it reads into the
:class:`InputFiles` of the problem being read (:func:`recording`): the identity of every
file a problem reads, which a path file records and a later reading must match.

A file is taken as users have it:
a triangle soup is merged by position, several geometries are one mesh, zero-area
triangles are kept, and open surfaces and overlapping closed shells are accepted
(:class:`~treemission.geometry.solids.MeshSolid` says which is which: a closed solid is
solid, an open surface is a surface). Refused, in one line naming the file, is only what
cannot be used: a missing or unreadable file, an unsupported format, no triangles,
coordinates that are not finite or lie beyond :data:`~treemission.limits.MAX_COORDINATE_MM`
once in mm, more than :data:`~treemission.limits.MAX_TRIANGLES` triangles. Lengths are mm
once read.
"""

from __future__ import annotations

import contextlib
import contextvars
import hashlib
import io
import os
import stat
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh

from ..errors import InputError
from ..files import shown
from ..geometry import rotations
from ..geometry.pieces import hull_of
from ..geometry.solids import MeshSolid
from ..limits import (
    MAX_COORDINATE_MM,
    MAX_MASS_KG,
    MAX_MESH_FILE_BYTES,
    MAX_TRIANGLES,
    MIN_INERTIA_KG_M2,
    MIN_MASS_KG,
)
from ..model.assembly import MassProperties

UNITS = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "inch": 25.4}
"""Millimetres per unit of a problem file."""

MESH_SUFFIXES = (".stl", ".obj", ".ply", ".glb")
"""Mesh formats a TOML problem file may name."""

KG_MM2_TO_KG_M2 = 1e-6
"""kg mm^2 -> kg m^2."""

MM3_PER_M3 = 1e9
"""mm^3 in one m^3."""


@dataclass
class InputFiles:
    """The files a problem file makes its readers read (meshes, pieces, visuals), each by
    its name relative to the problem file's folder with the SHA-256 of the bytes read.

    ``expected`` (the names and hashes a path file recorded, or None) makes every read
    check its bytes: a file whose bytes differ, or one not recorded, is refused at once
    (:class:`InputError` naming it), before the reader does anything with it; :meth:`check`
    refuses a recorded file that was not read."""

    folder: Path
    expected: Mapping[str, str] | None = None
    read: dict[str, str] = field(default_factory=dict)

    def name(self, path: Path) -> str:
        """``path`` as it is recorded: relative to :attr:`folder` (``/``-separated)."""
        return Path(os.path.relpath(Path(path).absolute(), Path(self.folder).absolute())).as_posix()

    def record(self, path: Path, data: bytes) -> None:
        """Note that ``data`` was read from ``path``; refuse it when it is not what was recorded."""
        name, digest = self.name(path), hashlib.sha256(data).hexdigest()
        if self.expected is not None:
            if name not in self.expected:
                raise InputError(f"{path}: the problem now reads this file, which it did not read when the path "
                                 "was planned")
            if self.expected[name] != digest:
                raise InputError(f"{path} has changed since the path was planned (SHA-256 differs)")
        self.read[name] = digest

    def check(self) -> None:
        """Refuse a recorded file the reading did not read (once the reading is done)."""
        if self.expected is None:
            return
        missed = sorted(set(self.expected) - set(self.read))
        if missed:
            raise InputError(f"the problem no longer reads {missed[0]}, which it read when the path was planned")

    def items(self) -> tuple[tuple[str, str], ...]:
        """(name, SHA-256) of every file read, sorted by name."""
        return tuple(sorted(self.read.items()))


_RECORDING: contextvars.ContextVar[InputFiles | None] = contextvars.ContextVar("treemission_input_files",
                                                                             default=None)


@contextlib.contextmanager
def recording(files: InputFiles) -> Iterator[InputFiles]:
    """Within the block every :func:`read_input` records into ``files``."""
    token = _RECORDING.set(files)
    try:
        yield files
    finally:
        _RECORDING.reset(token)


def resolved(path: Path) -> Path:
    """``path`` made absolute with the symbolic links that resolve followed (a loop or a
    broken link stays as it is, for :func:`read_input` to name); :class:`InputError` for a
    name no file can have (a NUL character)."""
    try:
        return Path(os.path.realpath(path))
    except (ValueError, OSError) as exc:
        raise InputError(f"{shown(path)}: not a file name ({exc})") from None


def read_input(path: Path, what: str = "mesh file", limit: int = MAX_MESH_FILE_BYTES, record: bool = True) -> bytes:
    """The bytes of an input file of a problem (at most ``limit``), recorded with their
    hash in the :class:`InputFiles` being recorded (:func:`recording`; not with
    ``record=False``); one-line :class:`InputError` naming the file when it is missing,
    not a regular file, too large or unreadable."""
    path = Path(path)
    try:
        info = os.stat(path)
        if not stat.S_ISREG(info.st_mode):
            raise InputError(f"{shown(path)}: not a regular file, so no {what}")
        with path.open("rb") as fh:
            data = fh.read(limit + 1)
    except FileNotFoundError:
        link = " (a symbolic link to nothing)" if os.path.islink(path) else ""
        raise InputError(f"{shown(path)}: no such {what}{link}") from None
    except (OSError, ValueError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        raise InputError(f"{shown(path)}: cannot read the {what} ({reason})") from None
    if len(data) > limit:
        raise InputError(f"{shown(path)}: larger than {limit // 2**20} MiB, more than a {what} may be")
    files = _RECORDING.get()
    if files is not None and record:
        files.record(path, data)
    return data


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
    if path.suffix.lower() not in MESH_SUFFIXES:
        raise InputError(f"{path}: unsupported mesh format {path.suffix!r}; formats: "
                         f"{', '.join(s[1:].upper() for s in MESH_SUFFIXES)}")
    data = read_input(path)  # the bytes recorded are the bytes read: no other file (an OBJ's materials) is
    try:
        with np.errstate(all="ignore"):  # a huge or NaN coordinate is refused below, not warned about
            loaded = trimesh.load(file_obj=io.BytesIO(data), file_type=path.suffix.lower()[1:], force="mesh",
                                  process=False)  # raw: a NaN is refused, not dropped
    except Exception as exc:  # trimesh raises many types for a malformed file
        raise InputError(f"{path}: cannot read the mesh ({one_line(exc)})") from exc
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise InputError(f"{path}: the file holds no triangles")
    try:
        return usable(from_triangles(np.asarray(loaded.vertices) * scale, np.asarray(loaded.faces)), path)
    except InputError as exc:
        if str(exc).startswith(str(path)):
            raise
        raise InputError(f"{path}: {exc}") from None


def from_triangles(vertices: np.ndarray, faces: np.ndarray) -> trimesh.Trimesh:
    """A mesh of vertices (n, 3) and faces (m, 3) with vertices merged by position (a
    triangle soup becomes one connected mesh), a face given twice (in either winding) kept
    once and unused vertices gone. Zero-area triangles are kept: they can close a shell
    (:class:`MeshSolid` sorts them)."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if v.ndim != 2 or v.shape[1:] != (3,) or f.ndim != 2 or f.shape[1:] != (3,):
        raise InputError(f"a mesh needs vertices (n, 3) and faces (m, 3), got {v.shape} and {f.shape}")
    check_coordinates(v, f)
    mesh = trimesh.Trimesh(v, f, process=False)
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    mesh.update_faces(mesh.unique_faces())
    mesh.remove_unreferenced_vertices()
    return mesh


def check_coordinates(vertices: np.ndarray, faces: np.ndarray) -> None:
    """:class:`InputError` unless ``faces`` (m, 3) are at least one and at most
    :data:`~treemission.limits.MAX_TRIANGLES` triangles over ``vertices`` (n, 3, mm) whose
    every used coordinate is finite and within :data:`~treemission.limits.MAX_COORDINATE_MM`:
    checked before any arithmetic on them."""
    if len(faces) == 0:
        raise InputError("the mesh holds no triangles")
    if len(faces) > MAX_TRIANGLES:
        raise InputError(f"the mesh has {len(faces)} triangles, more than the limit of {MAX_TRIANGLES}")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise InputError(f"the mesh's faces refer to vertex {int(faces.max())}, but it has {len(vertices)}")
    used = vertices[np.unique(faces)]
    if not np.isfinite(used).all():
        raise InputError("the mesh has a vertex with a NaN or infinite coordinate")
    largest = float(np.abs(used).max())
    if largest > MAX_COORDINATE_MM:
        raise InputError(f"the mesh has a coordinate of {largest:.3g} mm, beyond the limit of "
                         f"{MAX_COORDINATE_MM:g} mm")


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
    hull = hull_of(mesh.vertices)
    return mesh if hull is None else hull  # None: flat, no volume (mass_properties says so)


def mass_properties(mesh: trimesh.Trimesh, *, density: float | None = None, mass: float | None = None
                    ) -> MassProperties:
    """Mass properties of a mesh (mm; its closed solids, :func:`massive`) of uniform
    ``density`` (kg/m^3) or total ``mass`` (kg): centre of mass (mm), principal moments
    (kg m^2) about it and the principal axes' orientation in the mesh frame."""
    if (density is None) == (mass is None):
        raise ValueError("give exactly one of density and mass")
    with np.errstate(divide="ignore", invalid="ignore"):  # a flat mesh: no volume to divide by
        mesh = massive(mesh)
        volume = float(mesh.volume)  # mm^3
    if not volume > 0:
        raise InputError("the part encloses no volume to give it a mass")
    total = float(mass) if mass is not None else float(density) * volume / MM3_PER_M3  # type: ignore[arg-type]
    if not (MIN_MASS_KG <= total <= MAX_MASS_KG):
        made = "" if mass is not None else f" (its density {density:g} kg/m^3 times its {volume:.4g} mm^3)"
        raise InputError(f"the part's mass of {total:.3g} kg{made} is outside {MIN_MASS_KG:g} .. {MAX_MASS_KG:g} kg")
    per_mm3 = total / volume
    tensor = np.asarray(mesh.moment_inertia, dtype=np.float64) / float(mesh.density) * per_mm3 * KG_MM2_TO_KG_M2
    if not np.isfinite(tensor).all():
        raise InputError("the part's moments of inertia are not finite numbers")
    moments, axes = np.linalg.eigh((tensor + tensor.T) / 2.0)
    if np.linalg.det(axes) < 0.0:
        axes[:, 2] = -axes[:, 2]
    if float(moments.min()) < MIN_INERTIA_KG_M2:
        raise InputError(f"the part's smallest principal moment of inertia, {float(moments.min()):.3g} kg m^2, is "
                         f"below {MIN_INERTIA_KG_M2:g} kg m^2 (what a physics engine can move); give it more mass")
    # Any body's moments satisfy A + B >= C (equal for a flat one); rounding may break that
    # by an ulp, and MuJoCo refuses it then.
    moments[2] = min(float(moments[2]), float(moments[0] + moments[1]))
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


__all__ = ["MESH_SUFFIXES", "SYMMETRY_TURNS", "UNITS", "InputFiles", "check_coordinates", "closed", "from_triangles",
           "kinds", "mass_properties", "massive", "one_line", "read_input", "read_mesh", "recording", "resolved",
           "symmetry_error", "transformed", "unit_scale", "usable"]
