"""What the renderer needs from a MuJoCo model, and extras drawn into its scene.

Written for the model :func:`treemission.sim.mjcf.build_model` makes of any assembly: the
moving part is the body named after it, with a free joint
(:class:`treemission.sim.replay.body.MovingBody`); cameras are the assembly's.
Lengths handed in are mm (the planner's unit); MuJoCo gets metres through
:mod:`treemission.units`.
"""

from __future__ import annotations

import itertools
from typing import TypeAlias

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from ...errors import InputError
from ...spaces.base import Array
from ...units import mm_to_m

PATH_LINE_SEGMENTS = 1000
"""Most segments of the path line drawn into a frame: a path of any number of waypoints
is drawn from a polyline decimated to this many (a picture, not the path itself)."""

Camera: TypeAlias = "int | mujoco.MjvCamera"
"""A camera to film with: a model camera's id, or a free camera."""


def camera_names(model: mujoco.MjModel) -> list[str]:
    """Names of the model's cameras, in model order."""
    return [model.camera(i).name for i in range(model.ncam)]


def camera_id(model: mujoco.MjModel, name: str) -> int:
    """Id of the camera called ``name``; InputError listing the cameras if none is."""
    cid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, name)
    if cid < 0:
        known = ", ".join(camera_names(model)) or "none (add a <camera> to the scene)"
        raise InputError(f"unknown camera {name!r}; the model's cameras: {known}")
    return int(cid)


def check_image_size(model: mujoco.MjModel, width: int, height: int) -> None:
    """InputError unless width x height fits the model's offscreen buffer."""
    max_w, max_h = int(model.vis.global_.offwidth), int(model.vis.global_.offheight)
    if width > max_w or height > max_h:
        raise InputError(
            f"render size {width}x{height} exceeds the model's offscreen buffer; "
            f"the maximum is {max_w}x{max_h} (<visual><global offwidth/offheight>)"
        )


def resolve_camera(model: mujoco.MjModel, name: str | None) -> Camera:
    """The camera called ``name`` (:func:`camera_id`); with None, the model's first
    camera, or when it has none a free camera that frames the whole model (MuJoCo's
    default view of its extent)."""
    if name is not None:
        return camera_id(model, name)
    if model.ncam > 0:
        return 0
    free: Camera = mujoco.MjvCamera()
    mujoco.mjv_defaultFreeCamera(model, free)
    return free


def decimate_polyline(points: ArrayLike, max_segments: int) -> Array:
    """At most ``max_segments`` + 1 of the points (m, 3), first and last included, spread
    evenly along the polyline's length: a point is kept where the line passes each of
    ``max_segments`` equal steps of length (repeated points are dropped first). Every
    kept point is an original one, and the decimated line stays within one step of the
    original. Fewer points than that come back unchanged (without repeats)."""
    if max_segments < 1:
        raise ValueError(f"max_segments must be >= 1, got {max_segments}")
    pts: Array = np.atleast_2d(np.asarray(points, dtype=np.float64))
    if pts.shape[0] > 1:
        moved = np.concatenate([[True], np.any(pts[1:] != pts[:-1], axis=1)])
        pts = pts[moved]
    if pts.shape[0] <= max_segments + 1:
        return pts
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    marks = np.linspace(0.0, cum[-1], max_segments + 1)
    keep = np.unique(np.concatenate([[0, pts.shape[0] - 1],
                                     np.clip(np.searchsorted(cum, marks), 0, pts.shape[0] - 1)]))
    return np.asarray(pts[keep], dtype=np.float64)


def add_polyline(
    scene: mujoco.MjvScene, points_mm: ArrayLike, width_px: float, rgba: ArrayLike
) -> int:
    """Append line segments joining consecutive points (m, 3) mm to ``scene``, drawn
    ``width_px`` pixels wide; returns the number added. Call after ``update_scene``
    (which clears the scene's geoms). Lines cost far less to draw than capsules on a
    software renderer and cast no shadow. A polyline with more segments than the
    scene has room for is drawn decimated (:func:`decimate_polyline`) to fit."""
    room = scene.maxgeom - scene.ngeom
    if room < 1:
        return 0
    pts = mm_to_m(decimate_polyline(np.asarray(points_mm, dtype=np.float64), room))
    ends = [(a, b) for a, b in itertools.pairwise(pts) if np.any(a != b)]
    colour = np.asarray(rgba, dtype=np.float32)
    line = mujoco.mjtGeom.mjGEOM_LINE
    for a, b in ends:
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, line, np.zeros(3), np.zeros(3), np.eye(3).ravel(), colour)
        mujoco.mjv_connector(geom, line, float(width_px), a, b)
        scene.ngeom += 1
    return len(ends)


def add_gap_marks(scene: mujoco.MjvScene, a_m: ArrayLike, b_m: ArrayLike, radius_m: float,
                  rgba: ArrayLike = (1.0, 0.9, 0.1, 1.0), width_px: float = 3.0) -> int:
    """Mark the nearest points ``a_m`` and ``b_m`` (3,) metres of a gap with two spheres
    of ``radius_m`` and a line between them; returns the number of geoms added (as many
    as the scene has room for, up to 3). Call after ``update_scene``."""
    colour = np.asarray(rgba, dtype=np.float32)
    a, b = np.asarray(a_m, dtype=np.float64), np.asarray(b_m, dtype=np.float64)
    added = 0
    for centre in (a, b):
        if scene.ngeom >= scene.maxgeom:
            return added
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_SPHERE, np.full(3, radius_m), centre,
                            np.eye(3).ravel(), colour)
        scene.ngeom += 1
        added += 1
    if scene.ngeom < scene.maxgeom and np.any(a != b):
        geom = scene.geoms[scene.ngeom]
        line = mujoco.mjtGeom.mjGEOM_LINE
        mujoco.mjv_initGeom(geom, line, np.zeros(3), np.zeros(3), np.eye(3).ravel(), colour)
        mujoco.mjv_connector(geom, line, float(width_px), a, b)
        scene.ngeom += 1
        added += 1
    return added
