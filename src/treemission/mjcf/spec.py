"""An assembly as a :class:`mujoco.MjSpec` (what ``{assembly.name}.xml`` holds).

Layout follows the MuJoCo Menagerie: compiler (meshdir ``assets``), default classes
``visual`` and ``collision``, assets, worldbody, keyframes. SI units: every length is
converted from the assembly's mm with :mod:`treemission.units`.

Bodies (names other modules rely on):

- one static body per :class:`~treemission.assembly.record.StaticPart`, named as the
  part, a child of the world without joints, at the part's placement;
- the moving part's body, named ``assembly.moving.name``, with a free joint named
  ``f"{moving.name}_free"`` and the part's mass properties as an explicit inertial,
  placed at the assembly's start (so qpos0 is the start).

Every body frame is its part's frame. Each part has one visual geom
``{part.name}_visual`` (class ``visual``, group 2, no contacts, no mass; the part's
visual mesh, or its collision mesh) and one collision geom per convex piece of its
decomposition (class ``collision``, group 3), named as the piece: a box geom for an
axis-aligned box piece, a mesh geom otherwise. Parts that bring no pieces are
decomposed here (:func:`treemission.assembly.decompose.part_pieces`). The floor is not
part of this file: the scene adds it (:mod:`.scene`).

Keyframes are passed in by name (``{"start": assembly.start, "goal": ...}``), each a
placement of the moving part. Mesh geometry is carried in ``spec.assets`` (file name ->
binary STL bytes), so the spec compiles in memory and :mod:`.export` writes the same
bytes.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import mujoco
import numpy as np
import trimesh

from ..assembly.decompose import part_pieces
from ..assembly.record import Assembly, ConvexPiece, MovingPart, Placement, StaticPart
from ..errors import InputError
from ..limits import OFFSCREEN_HEIGHT, OFFSCREEN_WIDTH
from ..units import mm_to_m
from .meshes import stl_bytes

MESHDIR = "assets"
VISUAL_CLASS = "visual"
COLLISION_CLASS = "collision"
VISUAL_GROUP = 2
COLLISION_GROUP = 3
VISUAL_SUFFIX = "_visual"
FREE_JOINT_SUFFIX = "_free"
FLOOR_GEOM = "floor"
"""The scene's floor plane (in ``scene.xml``, not in the model file)."""
FLOOR_MATERIAL = "groundplane"
"""The floor's material and texture, Menagerie's name."""
COLLISION_RGBA = (0.3, 0.8, 0.35, 0.5)
"""Green, for when group 3 is switched on."""

NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")
"""What a model, body, geom or mesh name may be: it also names a file."""

REFERENCE_GRID_MM = 0.1
"""Mesh files are written relative to a reference point on this grid (mm), near the
mesh's centre: the geom's ``pos`` then prints exactly in the XML, and MuJoCo's own
recentring of the mesh adds no rounding noise to the written model."""


def free_joint_name(assembly: Assembly) -> str:
    """The moving body's free joint: ``f"{assembly.moving.name}_free"``."""
    return f"{assembly.moving.name}{FREE_JOINT_SUFFIX}"


@dataclass(frozen=True)
class _Classes:
    """The two default classes, for adding geoms to them."""

    visual: mujoco.MjsDefault
    collision: mujoco.MjsDefault


def _defaults(spec: mujoco.MjSpec) -> _Classes:
    """Classes ``visual`` (no contacts, no mass, group 2) and ``collision`` (group 3)."""
    visual = spec.add_default(VISUAL_CLASS, spec.default)
    visual.geom.contype = 0
    visual.geom.conaffinity = 0
    visual.geom.group = VISUAL_GROUP
    visual.geom.density = 0.0
    collision = spec.add_default(COLLISION_CLASS, spec.default)
    collision.geom.group = COLLISION_GROUP
    collision.geom.margin = 0.0
    collision.geom.gap = 0.0
    collision.geom.density = 0.0
    collision.geom.rgba = COLLISION_RGBA
    return _Classes(visual, collision)


def _reference_point(mesh_mm: trimesh.Trimesh) -> np.ndarray:
    """Bounding-box centre of a mesh rounded to REFERENCE_GRID_MM; (3,) mm."""
    centre = mesh_mm.bounds.mean(axis=0)
    point: np.ndarray = np.round(centre / REFERENCE_GRID_MM) * REFERENCE_GRID_MM + 0.0
    return point


def _mesh_geom(spec: mujoco.MjSpec, body: mujoco.MjsBody, cls: mujoco.MjsDefault, name: str,
               mesh_mm: trimesh.Trimesh, **kwargs: object) -> None:
    """Add mesh asset ``name`` (STL bytes in ``spec.assets``, vertices relative to the
    reference point) and a geom of the same name placed at the reference point.

    ``mesh_mm`` is in the body frame, mm. A mesh that is not closed (a visual mesh may
    be open) gets shell inertia, which MuJoCo can compute for any surface.
    """
    ref = _reference_point(mesh_mm)
    local = trimesh.Trimesh(vertices=mesh_mm.vertices - ref, faces=mesh_mm.faces, process=False)
    file = f"{name}.stl"
    mesh = spec.add_mesh(name=name, file=file)
    if not mesh_mm.is_watertight:
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
    spec.assets = {**spec.assets, file: stl_bytes(local)}
    body.add_geom(cls, name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                  pos=mm_to_m(ref), **kwargs)


def _piece_geom(spec: mujoco.MjSpec, body: mujoco.MjsBody, cls: mujoco.MjsDefault, piece: ConvexPiece) -> None:
    """One collision geom for a convex piece: a box geom for a box, else a mesh geom."""
    if piece.is_box:
        lo, hi = (mm_to_m(b) for b in piece.mesh.bounds)
        body.add_geom(cls, name=piece.name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=(lo + hi) / 2.0,
                      size=(hi - lo) / 2.0)
    else:
        _mesh_geom(spec, body, cls, piece.name, piece.mesh)


def _part_geoms(spec: mujoco.MjSpec, body: mujoco.MjsBody, part: StaticPart | MovingPart,
                pieces: tuple[ConvexPiece, ...], classes: _Classes) -> None:
    """The visual geom ``{name}_visual`` (material ``name``) and the collision pieces."""
    visual = part.visual if part.visual is not None else part.collision
    _mesh_geom(spec, body, classes.visual, f"{part.name}{VISUAL_SUFFIX}", visual, material=part.name)
    for piece in pieces:
        _piece_geom(spec, body, classes.collision, piece)


def _placement_pos_quat(placement: Placement) -> tuple[np.ndarray, np.ndarray]:
    """A placement as a body ``pos`` (m) and unit ``quat`` (w, x, y, z)."""
    quat = np.asarray(placement.quat, dtype=np.float64)
    return mm_to_m(placement.position), quat / np.linalg.norm(quat)


def placement_qpos(placement: Placement) -> np.ndarray:
    """Free-joint qpos (7,) of a placement of the moving part: position (m), quaternion."""
    pos, quat = _placement_pos_quat(placement)
    return np.concatenate([pos, quat])


def _add_static(spec: mujoco.MjSpec, part: StaticPart, classes: _Classes) -> None:
    pos, quat = _placement_pos_quat(part.placement)
    body = spec.worldbody.add_body(name=part.name, pos=pos, quat=quat)
    _part_geoms(spec, body, part, part_pieces(part).pieces, classes)


def _add_moving(spec: mujoco.MjSpec, assembly: Assembly, classes: _Classes) -> None:
    """The moving body with its free joint and explicit inertia, placed at the start."""
    part = assembly.moving
    pos, quat = _placement_pos_quat(assembly.start)
    body = spec.worldbody.add_body(name=part.name, pos=pos, quat=quat)
    body.explicitinertial = True
    body.mass = float(part.mass.mass)
    body.ipos = mm_to_m(part.mass.com)
    body.iquat = np.asarray(part.mass.frame, dtype=np.float64) / np.linalg.norm(part.mass.frame)
    body.inertia = np.asarray(part.mass.inertia, dtype=np.float64)
    body.add_freejoint(name=free_joint_name(assembly))
    _part_geoms(spec, body, part, part_pieces(part).pieces, classes)


def _check_names(assembly: Assembly, keyframes: Mapping[str, Placement]) -> None:
    """Every name the model will hold is a valid, unique MJCF/file name."""
    parts: list[StaticPart | MovingPart] = [*assembly.static, assembly.moving]
    bodies = [assembly.name, *(p.name for p in parts)]
    geoms: list[str] = []
    for part in parts:
        geoms += [f"{part.name}{VISUAL_SUFFIX}", *(piece.name for piece in part_pieces(part).pieces)]
    for name in (*bodies, *geoms, *keyframes):
        if not NAME.fullmatch(name):
            raise InputError(f"{name!r} cannot name a part, piece or keyframe of a MuJoCo model: use letters, digits, "
                             "'_', '.' and '-' (not first)")
    for kind, names in (("geom", [*geoms, FLOOR_GEOM]), ("keyframe", list(keyframes)),
                        ("material", [*bodies[1:], FLOOR_MATERIAL])):
        seen: set[str] = set()
        for name in names:
            if name in seen:
                raise InputError(f"two {kind}s of the model would both be named {name!r}; rename a part or piece")
            seen.add(name)


def _add_keyframes(spec: mujoco.MjSpec, keyframes: Iterable[tuple[str, Placement]]) -> None:
    for name, placement in keyframes:
        if not isinstance(placement, Placement):
            raise InputError(f"keyframe {name!r} must be a placement of the moving part, got "
                             f"{type(placement).__name__}")
        spec.add_key(name=name, qpos=placement_qpos(placement))


def build_spec(assembly: Assembly, keyframes: Mapping[str, Placement]) -> mujoco.MjSpec:
    """The assembly's model (``{assembly.name}.xml``) as an MjSpec, mesh bytes in
    ``spec.assets``, with one keyframe per entry of ``keyframes`` (placements of the
    moving part, in order). Raises :class:`InputError` for names MuJoCo or a file system
    cannot take."""
    _check_names(assembly, keyframes)
    spec = mujoco.MjSpec()
    spec.modelname = assembly.name
    spec.compiler.degree = False
    spec.compiler.meshdir = MESHDIR
    spec.compiler.autolimits = True
    spec.visual.global_.offwidth = OFFSCREEN_WIDTH
    spec.visual.global_.offheight = OFFSCREEN_HEIGHT
    classes = _defaults(spec)
    parts: list[StaticPart | MovingPart] = [*assembly.static, assembly.moving]
    for part in parts:
        spec.add_material(name=part.name, rgba=part.rgba, specular=0.5, shininess=0.6)
    for static in assembly.static:
        _add_static(spec, static, classes)
    _add_moving(spec, assembly, classes)
    _add_keyframes(spec, keyframes.items())
    return spec


__all__ = [
    "COLLISION_CLASS",
    "COLLISION_GROUP",
    "FLOOR_GEOM",
    "FLOOR_MATERIAL",
    "MESHDIR",
    "VISUAL_CLASS",
    "VISUAL_GROUP",
    "build_spec",
    "free_joint_name",
    "placement_qpos",
]
