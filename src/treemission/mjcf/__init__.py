"""The SM-465 as a MuJoCo model (MJCF, Menagerie layout), built with ``mujoco.MjSpec``.

- :func:`build_spec`: the transmission (``sm465.xml``) as an MjSpec.
- :func:`build_model`: the scene (``scene.xml``) compiled in memory, equal to the folder.
- :func:`export_model`: write the folder (XML, STL assets, README, thumbnail).
- :func:`pose_to_qpos`, :func:`poses_to_qpos`: planner states (mm, axis form) -> free-joint qpos.

The thumbnail needs a headless OpenGL backend: call
:func:`treemission.glbackend.choose_gl_backend` before anything imports mujoco.
"""

from __future__ import annotations

from .export import export_model
from .qpos import pose_to_qpos, poses_to_qpos, quat_from_matrix
from .reach import body_reach_mm
from .scene import CAMERAS, SCENE_FILE, build_model, scene_xml
from .spec import (
    CASE_BODY,
    COLLISION_CLASS,
    COLLISION_GROUP,
    COUNTERSHAFT_BODY,
    FREE_JOINT,
    KEY_ASSEMBLED,
    KEY_REMOVED,
    MAINSHAFT_BODY,
    MODEL_NAME,
    VISUAL_CLASS,
    VISUAL_GROUP,
    assembled_start_pose,
    build_spec,
    removed_pose,
)

__all__ = [
    "CAMERAS",
    "CASE_BODY",
    "COLLISION_CLASS",
    "COLLISION_GROUP",
    "COUNTERSHAFT_BODY",
    "FREE_JOINT",
    "KEY_ASSEMBLED",
    "KEY_REMOVED",
    "MAINSHAFT_BODY",
    "MODEL_NAME",
    "SCENE_FILE",
    "VISUAL_CLASS",
    "VISUAL_GROUP",
    "assembled_start_pose",
    "body_reach_mm",
    "build_model",
    "build_spec",
    "export_model",
    "pose_to_qpos",
    "poses_to_qpos",
    "quat_from_matrix",
    "removed_pose",
    "scene_xml",
]
