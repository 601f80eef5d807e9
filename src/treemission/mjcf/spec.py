"""The SM-465 transmission as a :class:`mujoco.MjSpec` (what ``sm465.xml`` holds).

Layout follows the MuJoCo Menagerie: compiler (meshdir ``assets``), default classes
``visual`` and ``collision``, assets, worldbody, keyframes. SI units: every length is
converted from the geometry's mm with :mod:`treemission.units`.

Bodies: ``case`` and ``countershaft`` are static (children of the world, no joints);
``mainshaft`` has a free joint. Every body frame that carries a shaft is the shaft
frame (origin at the axis midpoint, +z along the axis).

- Collision geoms (class ``collision``, group 3): the case as one geom per
  :attr:`Transmission.case_pieces` piece (box geoms and convex mesh prisms); each shaft
  as the convex prisms of its FCL planning mesh (core + one per part).
- Visual geoms (class ``visual``, group 2, no contacts, no mass): the boolean-built case
  mesh and the detailed shaft meshes.

Mesh geometry is carried in ``spec.assets`` (file name -> binary STL bytes), so the
spec compiles in memory and :mod:`treemission.mjcf.export` writes the same bytes.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

import mujoco
import numpy as np
import trimesh

from ..assemblies.sm465.geometry import Transmission
from ..limits import OFFSCREEN_HEIGHT, OFFSCREEN_WIDTH
from ..pose import to_axis_form
from ..problem import START_LIFT, default_goal, default_start
from ..units import mm_to_m
from .inertia import shaft_inertia
from .meshes import shaft_collision_prisms, stl_bytes
from .qpos import pose_to_qpos

MODEL_NAME = "sm465"
MESHDIR = "assets"
VISUAL_CLASS = "visual"
COLLISION_CLASS = "collision"
VISUAL_GROUP = 2
COLLISION_GROUP = 3
CASE_BODY = "case"
COUNTERSHAFT_BODY = "countershaft"
MAINSHAFT_BODY = "mainshaft"
FREE_JOINT = "mainshaft_free"
KEY_ASSEMBLED = "assembled"
KEY_REMOVED = "removed"
START_LIFT_MM = START_LIFT
"""How far (mm) the ``assembled`` keyframe lifts the mainshaft above its meshed pose."""

_RGBA = MappingProxyType({
    "case": (0.35, 0.55, 0.85, 0.3),  # bluish, semi-transparent: the shafts show through
    "countershaft": (0.95, 0.55, 0.15, 1.0),  # orange
    "mainshaft": (0.78, 0.22, 0.2, 1.0),  # red
    "collision": (0.3, 0.8, 0.35, 0.5),  # green, for when group 3 is switched on
})


@dataclass(frozen=True)
class _Classes:
    """The two default classes, for adding geoms to them."""

    visual: mujoco.MjsDefault
    collision: mujoco.MjsDefault


def assembled_start_pose(transmission: Transmission) -> tuple[float, float, float, float, float]:
    """The ``assembled`` keyframe pose (mm, rad): the planner's default start, the meshed
    pose lifted by START_LIFT_MM."""
    return default_start(transmission.spec)


def removed_pose(transmission: Transmission) -> tuple[float, float, float, float, float]:
    """The ``removed`` keyframe pose (mm, rad): the planner's default goal, upright above
    the open top."""
    return default_goal(transmission.spec)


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
    collision.geom.rgba = _RGBA["collision"]
    return _Classes(visual, collision)


def _materials(spec: mujoco.MjSpec) -> None:
    """One material per visual body."""
    for name in ("case", "countershaft", "mainshaft"):
        spec.add_material(name=name, rgba=_RGBA[name], specular=0.5, shininess=0.6)


REFERENCE_GRID_MM = 0.1
"""Mesh files are written relative to a reference point on this grid (mm), near the
mesh's centre: the geom's ``pos`` then prints exactly in the XML, and MuJoCo's own
recentring of the mesh adds no rounding noise to the written model."""


def _reference_point(mesh_mm: trimesh.Trimesh) -> np.ndarray:
    """Bounding-box centre of a mesh rounded to REFERENCE_GRID_MM; (3,) mm."""
    centre = mesh_mm.bounds.mean(axis=0)
    point: np.ndarray = np.round(centre / REFERENCE_GRID_MM) * REFERENCE_GRID_MM + 0.0
    return point


def _mesh_geom(spec: mujoco.MjSpec, body: mujoco.MjsBody, cls: mujoco.MjsDefault, name: str,
               mesh_mm: trimesh.Trimesh, **kwargs: object) -> None:
    """Add mesh asset ``name`` (STL bytes in ``spec.assets``, vertices relative to the
    reference point) and a geom of the same name placed at the reference point.

    ``mesh_mm`` is in the body frame, mm.
    """
    ref = _reference_point(mesh_mm)
    local = trimesh.Trimesh(vertices=mesh_mm.vertices - ref, faces=mesh_mm.faces, process=False)
    file = f"{name}.stl"
    spec.add_mesh(name=name, file=file)
    spec.assets = {**spec.assets, file: stl_bytes(local)}
    body.add_geom(cls, name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                  pos=mm_to_m(ref), **kwargs)


def _add_case(spec: mujoco.MjSpec, tr: Transmission, classes: _Classes) -> None:
    """Static body ``case``: the boolean-built visual mesh and one geom per convex piece."""
    body = spec.worldbody.add_body(name=CASE_BODY)
    _mesh_geom(spec, body, classes.visual, "case_visual", tr.case, material="case")
    for piece in tr.case_pieces:
        name = f"case_{piece.name}"
        if piece.is_box:
            lo, hi = (mm_to_m(b) for b in piece.box_bounds)
            body.add_geom(classes.collision, name=name, type=mujoco.mjtGeom.mjGEOM_BOX,
                          pos=(lo + hi) / 2.0, size=(hi - lo) / 2.0)
        else:
            _mesh_geom(spec, body, classes.collision, name, piece.mesh)


def _add_shaft_geoms(spec: mujoco.MjSpec, body: mujoco.MjsBody, shaft_name: str,
                     detailed: trimesh.Trimesh, tr: Transmission, classes: _Classes) -> None:
    """The detailed visual mesh and the collision prisms (core, parts) of a shaft."""
    shaft = getattr(tr.spec, shaft_name)
    _mesh_geom(spec, body, classes.visual, f"{shaft_name}_visual", detailed, material=shaft_name)
    for part, mesh in shaft_collision_prisms(shaft, tr.spec.tessellation):
        _mesh_geom(spec, body, classes.collision, f"{shaft_name}_{part}", mesh)


def _add_countershaft(spec: mujoco.MjSpec, tr: Transmission, classes: _Classes) -> None:
    """Static body ``countershaft`` at its pose (body frame = shaft frame)."""
    qpos = pose_to_qpos(to_axis_form(tr.spec.countershaft_pose))
    body = spec.worldbody.add_body(name=COUNTERSHAFT_BODY, pos=qpos[:3], quat=qpos[3:])
    _add_shaft_geoms(spec, body, "countershaft", tr.countershaft_detailed, tr, classes)


def _add_mainshaft(spec: mujoco.MjSpec, tr: Transmission, classes: _Classes) -> None:
    """Body ``mainshaft`` with a free joint, steel inertia; placed at the assembled pose."""
    qpos = pose_to_qpos(to_axis_form(assembled_start_pose(tr)))
    body = spec.worldbody.add_body(name=MAINSHAFT_BODY, pos=qpos[:3], quat=qpos[3:])
    inertia = shaft_inertia(tr.mainshaft_detailed)
    body.explicitinertial = True
    body.mass = inertia.mass
    body.ipos = (0.0, 0.0, inertia.com_z)
    body.inertia = inertia.diaginertia
    body.add_freejoint(name=FREE_JOINT)
    _add_shaft_geoms(spec, body, "mainshaft", tr.mainshaft_detailed, tr, classes)


def _add_keyframes(spec: mujoco.MjSpec, tr: Transmission) -> None:
    """Keyframes ``assembled`` (the lifted start) and ``removed`` (upright above the top)."""
    for name, pose in ((KEY_ASSEMBLED, assembled_start_pose(tr)), (KEY_REMOVED, removed_pose(tr))):
        spec.add_key(name=name, qpos=pose_to_qpos(to_axis_form(pose)))


def build_spec(transmission: Transmission | None = None) -> mujoco.MjSpec:
    """The transmission model (``sm465.xml``) as an MjSpec, mesh bytes in ``spec.assets``."""
    tr = Transmission() if transmission is None else transmission
    spec = mujoco.MjSpec()
    spec.modelname = MODEL_NAME
    spec.compiler.degree = False
    spec.compiler.meshdir = MESHDIR
    spec.compiler.autolimits = True
    spec.visual.global_.offwidth = OFFSCREEN_WIDTH
    spec.visual.global_.offheight = OFFSCREEN_HEIGHT
    classes = _defaults(spec)
    _materials(spec)
    _add_case(spec, tr, classes)
    _add_countershaft(spec, tr, classes)
    _add_mainshaft(spec, tr, classes)
    _add_keyframes(spec, tr)
    return spec


__all__ = ["assembled_start_pose", "build_spec", "np"]
