"""What the renderer needs from a MuJoCo model, and extras drawn into its scene.

Lengths handed in are mm (the planner's unit); MuJoCo gets metres through
:mod:`treemission.units`.
"""

from __future__ import annotations

import itertools

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError, ModelError
from ..mjcf import MAINSHAFT_BODY, quat_from_matrix
from ..pose import Array
from ..units import mm_to_m

SHAFT_BODY = MAINSHAFT_BODY
"""Body that moves along the path; it must have a free joint."""


def camera_names(model: mujoco.MjModel) -> list[str]:
    """Names of the model's cameras, in model order."""
    return [model.camera(i).name for i in range(model.ncam)]


def camera_id(model: mujoco.MjModel, name: str) -> int:
    """Id of the camera called ``name``; InputError listing the cameras if none is."""
    cid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, name)
    if cid < 0:
        known = ", ".join(camera_names(model)) or "none (add a <camera> to the scene)"
        raise InputError(f"unknown camera '{name}'; the model's cameras: {known}")
    return int(cid)


def check_image_size(model: mujoco.MjModel, width: int, height: int) -> None:
    """InputError unless width x height fits the model's offscreen buffer."""
    max_w, max_h = int(model.vis.global_.offwidth), int(model.vis.global_.offheight)
    if width > max_w or height > max_h:
        raise InputError(
            f"render size {width}x{height} exceeds the model's offscreen buffer; "
            f"the maximum is {max_w}x{max_h} (<visual><global offwidth/offheight>)"
        )


def free_joint_qposadr(model: mujoco.MjModel, body: str = SHAFT_BODY) -> int:
    """qpos address of the free joint of ``body``; ModelError if there is none."""
    bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
    if bid < 0:
        raise ModelError(f"the model has no body '{body}'; build it with treemission.mjcf")
    jid = int(model.body_jntadr[bid])
    if jid < 0 or model.jnt_type[jid] != mujoco.mjtJoint.mjJNT_FREE:
        raise ModelError(f"body '{body}' of the model has no free joint to move it along the path")
    return int(model.jnt_qposadr[jid])




def free_joint_qpos(positions_mm: ArrayLike, rotations: ArrayLike) -> Array:
    """Free-joint qpos (n, 7): position in metres and unit quaternion (w, x, y, z),
    from positions (n, 3) mm and rotation matrices (n, 3, 3) (the body frame is the
    shaft frame, as in :mod:`treemission.mjcf.qpos`)."""
    pos = mm_to_m(np.asarray(positions_mm, dtype=np.float64))
    return np.concatenate([pos, quat_from_matrix(rotations)], axis=1)


def add_polyline(
    scene: mujoco.MjvScene, points_mm: ArrayLike, width_px: float, rgba: ArrayLike
) -> int:
    """Append line segments joining consecutive points (m, 3) mm to ``scene``, drawn
    ``width_px`` pixels wide; returns the number added. Call after ``update_scene``
    (which clears the scene's geoms). Lines cost far less to draw than capsules on a
    software renderer and cast no shadow."""
    pts = mm_to_m(np.asarray(points_mm, dtype=np.float64))
    ends = [(a, b) for a, b in itertools.pairwise(pts) if np.any(a != b)]
    if scene.ngeom + len(ends) > scene.maxgeom:
        raise ModelError(
            f"the scene has room for {scene.maxgeom} geoms, too few for {len(ends)} path segments"
        )
    colour = np.asarray(rgba, dtype=np.float32)
    line = mujoco.mjtGeom.mjGEOM_LINE
    for a, b in ends:
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, line, np.zeros(3), np.zeros(3), np.eye(3).ravel(), colour)
        mujoco.mjv_connector(geom, line, float(width_px), a, b)
        scene.ngeom += 1
    return len(ends)
