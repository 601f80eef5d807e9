"""The SM-465 as a MuJoCo model (MJCF, Menagerie layout), built with ``mujoco.MjSpec``.

- :func:`build_spec`: the transmission (``sm465.xml``) as an MjSpec.
- :func:`build_model`: the scene (``scene.xml``) compiled in memory, equal to the folder.
- :func:`export_model`: write the folder (XML, STL assets, README, thumbnail).
- :func:`pose_to_qpos`, :func:`poses_to_qpos`: planner states (mm, axis form) -> free-joint qpos.
"""

from __future__ import annotations

import os

# The OpenGL backend of mujoco is fixed when mujoco is first imported; the offscreen
# thumbnail needs a headless one. Respect a choice already made.
os.environ.setdefault("MUJOCO_GL", "egl")

from .export import export_model  # noqa: E402
from .qpos import pose_to_qpos, poses_to_qpos, quat_from_matrix  # noqa: E402
from .scene import CAMERAS, SCENE_FILE, build_model, scene_xml  # noqa: E402
from .spec import (  # noqa: E402
    CASE_BODY,
    COLLISION_CLASS,
    COLLISION_GROUP,
    COUNTERSHAFT_BODY,
    FREE_JOINT,
    KEY_ASSEMBLED,
    KEY_REMOVED,
    MAINSHAFT_BODY,
    MODEL_NAME,
    REMOVED_POSE,
    VISUAL_CLASS,
    VISUAL_GROUP,
    assembled_start_pose,
    build_spec,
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
    "REMOVED_POSE",
    "SCENE_FILE",
    "VISUAL_CLASS",
    "VISUAL_GROUP",
    "assembled_start_pose",
    "build_model",
    "build_spec",
    "export_model",
    "pose_to_qpos",
    "poses_to_qpos",
    "quat_from_matrix",
    "scene_xml",
]
