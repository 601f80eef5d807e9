"""Any assembly as a MuJoCo model (MJCF, Menagerie layout), built with ``mujoco.MjSpec``.

- :func:`build_spec`: the assembly (``{assembly.name}.xml``) as an MjSpec, with the
  keyframes handed in.
- :func:`build_model`: the scene (``scene.xml``, or with ``driven`` ``scene_driven.xml``)
  compiled in memory, equal to the folder.
- :func:`export_model`: write the folder (XML and its MJX variant, STL assets, README,
  LICENSE, CHANGELOG, thumbnail).

Names other modules rely on: the moving body is ``assembly.moving.name`` with the free
joint :func:`free_joint_name` (``f"{moving.name}_free"``); each static body is named as
its part; all bodies lie in one root frame named as the assembly (at the identity, so
world poses are unchanged); keyframes are ``{assembly.name}_{key}`` (``sm465_start``);
the floor is the plane geom ``floor`` of ``scene.xml``; the driven variant's mocap body
and its weld are :func:`driver_name` (``f"{assembly.name}_driver"``, :mod:`.driver`). The default classes are
:func:`class_names` (nested under a class named as the assembly). Parts without convex
pieces of their own are decomposed by :mod:`treemission.geometry.pieces`.

The thumbnail needs a headless OpenGL backend: call
:func:`treemission.sim.gl.choose_gl_backend` before anything imports mujoco. This
package imports mujoco only when one of the names below is first used, so
``treemission.sim.mjcf.meshes`` can be imported without it.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .driver import DRIVER, Driver, driver_name, tracking_bound_mm
    from .export import check_export_folder, export_model
    from .scene import (
        DRIVEN_SCENE_FILE,
        MJX_SCENE_FILE,
        SCENE_FILE,
        build_model,
        default_keyframes,
        model_file,
        model_files,
        scene_cameras,
        scene_xml,
    )
    from .spec import (
        COLLISION_CLASS,
        COLLISION_GROUP,
        FLOOR_GEOM,
        MJX_TOLERANCE,
        VISUAL_CLASS,
        VISUAL_GROUP,
        build_spec,
        class_names,
        free_joint_name,
        model_pieces,
        placement_qpos,
    )

_WHERE = {
    "DRIVER": "driver",
    "Driver": "driver",
    "driver_name": "driver",
    "tracking_bound_mm": "driver",
    "DRIVEN_SCENE_FILE": "scene",
    "check_export_folder": "export",
    "export_model": "export",
    "MJX_SCENE_FILE": "scene",
    "SCENE_FILE": "scene",
    "build_model": "scene",
    "default_keyframes": "scene",
    "model_file": "scene",
    "model_files": "scene",
    "scene_cameras": "scene",
    "scene_xml": "scene",
    "COLLISION_CLASS": "spec",
    "COLLISION_GROUP": "spec",
    "FLOOR_GEOM": "spec",
    "MJX_TOLERANCE": "spec",
    "VISUAL_CLASS": "spec",
    "VISUAL_GROUP": "spec",
    "build_spec": "spec",
    "class_names": "spec",
    "free_joint_name": "spec",
    "model_pieces": "spec",
    "placement_qpos": "spec",
}

__all__ = [
    "COLLISION_CLASS",
    "COLLISION_GROUP",
    "DRIVEN_SCENE_FILE",
    "DRIVER",
    "FLOOR_GEOM",
    "MJX_SCENE_FILE",
    "MJX_TOLERANCE",
    "SCENE_FILE",
    "VISUAL_CLASS",
    "VISUAL_GROUP",
    "Driver",
    "build_model",
    "build_spec",
    "check_export_folder",
    "class_names",
    "default_keyframes",
    "driver_name",
    "export_model",
    "free_joint_name",
    "model_file",
    "model_files",
    "model_pieces",
    "placement_qpos",
    "scene_cameras",
    "scene_xml",
    "tracking_bound_mm",
]


def __getattr__(name: str) -> object:
    """The public names, imported from their module when first used."""
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
    globals()[name] = value
    return value
