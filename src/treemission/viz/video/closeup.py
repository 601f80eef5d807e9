"""The tightest moment of a path and a camera that looks across its gap.

:func:`clearances` measures the clearance of the moving body at states (MuJoCo's own
replay, :func:`treemission.sim.replay.verify_states`: the smallest signed distance between
a collision geom of the moving body and any other collision geom). :func:`find_tightest`
finds the smallest along a whole path from the video's frames: clearance changes by no
more than the point travel between two states, so only frames whose clearance minus the
travel to their neighbours is below the best found can hide a tighter moment, and those
stretches are searched again ``fine_mm`` apart. :func:`closeup_view` chooses a view
direction perpendicular to the gap (so the gap is seen side on, not through a wall), the
one with the freest line of sight (MuJoCo ray casts against the visible geoms), nearest
the main camera's direction among equals.

Lengths: mm unless a name says ``_m`` (MuJoCo's metres).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from ...sim.replay import ReplaySettings, VerificationReport, verify_states
from ...sim.replay.body import MovingBody
from ...spaces import MotionSpace
from ...spaces.base import Array
from ...units import m_to_mm, mm_to_m
from .framing import View
from .trajectory import states_at_sweep

FINE_MM = 0.2
"""Point travel between the states of the refined search for the tightest moment."""
MAX_STRETCHES = 24
"""Most video-frame stretches searched again (the most promising first)."""
DIRECTIONS = 24
"""Candidate view directions around the gap normal."""


@dataclass(frozen=True)
class Tightest:
    """The smallest clearance along a path: at point travel ``sweep_mm`` from the start
    (as :func:`treemission.viz.video.trajectory.sweep_length` measures it), state ``state``
    (dim,), ``clearance_mm``, between the geoms ``geoms`` (moving, other) of the parts
    ``parts`` (moving, other)."""

    sweep_mm: float
    state: Array
    clearance_mm: float
    geoms: tuple[str, str]
    parts: tuple[str, str]


def clearances(space: MotionSpace, states: Array, model: mujoco.MjModel, body: MovingBody) -> VerificationReport:
    """MuJoCo's clearance report of ``states`` (n, dim), frame i being ``states[i]``."""
    return verify_states(states, space, model, ReplaySettings(), body=body.name)


def find_tightest(space: MotionSpace, waypoints: Array, model: mujoco.MjModel, body: MovingBody,
                  sweep_mm: Array, report: VerificationReport, fine_mm: float = FINE_MM) -> Tightest | None:
    """The tightest moment along the waypoint path, given the clearance ``report`` of the
    states at point travels ``sweep_mm`` (n,) (spaced with the reach of ``body``'s geoms).
    None when no frame comes within the search cutoff of anything."""
    c = np.asarray(report.clearance_profile, dtype=np.float64)
    if c.size == 0 or bool(np.all(report.clearance_capped)):
        return None
    s = np.asarray(sweep_mm, dtype=np.float64)
    gaps = np.diff(s)
    before = np.concatenate([[0.0], gaps])
    after = np.concatenate([gaps, [0.0]])
    bound = c - np.maximum(before, after)  # nothing within a neighbour's stretch is below this
    best = float(c.min())
    order = [int(i) for i in np.argsort(bound) if bound[i] < best][:MAX_STRETCHES]
    order = order or [int(np.argmin(c))]
    fine = [np.arange(s[i] - before[i], s[i] + after[i] + fine_mm / 2, fine_mm) for i in order]
    where = np.concatenate([np.atleast_1d(f) for f in fine])
    states = states_at_sweep(space, waypoints, where, body.reach)
    refined = clearances(space, states, model, body)
    k = int(np.argmin(refined.clearance_profile))
    if refined.clearance_capped[k]:
        return None
    pair = int(refined.nearest[k])
    return Tightest(sweep_mm=float(where[k]), state=states[k].copy(),
                    clearance_mm=float(refined.clearance_profile[k]), geoms=refined.nearest_pairs[pair],
                    parts=refined.nearest_parts[pair])


def nearest_points(model: mujoco.MjModel, data: mujoco.MjData, geoms: tuple[str, str],
                   cutoff_mm: float) -> tuple[float, Array, Array] | None:
    """Signed distance (mm) between the two named geoms in ``data`` (after kinematics)
    and the nearest point of each, world (3,) metres; None beyond ``cutoff_mm``."""
    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name) for name in geoms]
    fromto = np.zeros(6)
    dist = mujoco.mj_geomDistance(model, data, ids[0], ids[1], float(mm_to_m(cutoff_mm)), fromto)
    if dist >= float(mm_to_m(cutoff_mm)):
        return None
    return float(m_to_mm(dist)), fromto[:3].copy(), fromto[3:].copy()


def _perpendiculars(normal: Array, count: int) -> Array:
    """``count`` unit vectors (count, 3) perpendicular to the unit ``normal``, evenly around it."""
    helper = np.eye(3)[int(np.argmin(np.abs(normal)))]
    e1 = np.cross(normal, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal, e1)
    angles = np.linspace(0.0, 2.0 * math.pi, count, endpoint=False)
    dirs: Array = np.cos(angles)[:, None] * e1 + np.sin(angles)[:, None] * e2
    return dirs


def _free_sight(model: mujoco.MjModel, data: mujoco.MjData, point: Array, towards: Array,
                groups: np.ndarray) -> float:
    """Distance (m) from ``point`` along the unit ``towards`` to the first visible geom
    (infinite when none)."""
    hit = np.zeros(1, dtype=np.int32)
    dist = mujoco.mj_ray(model, data, point, towards, groups, True, -1, hit)
    return math.inf if dist < 0 else float(dist)


def closeup_view(model: mujoco.MjModel, data: mujoco.MjData, p_moving: Array, p_other: Array,
                 main_forward: Array, fovy_deg: float, aspect: float, height_m: float,
                 groups: np.ndarray) -> tuple[View, Array, float]:
    """A view across the gap from ``p_moving`` to ``p_other`` (world, m): the look-at
    point (their midpoint), the distance at which the picture is ``height_m`` tall there,
    and a direction perpendicular to the gap. Among :data:`DIRECTIONS` such directions
    the one whose line of sight from the gap to the camera runs farthest before it meets
    a visible geom (of ``groups``) wins, up to the camera's distance; ties go to the
    direction nearest ``main_forward``, then to looking down."""
    gap = np.asarray(p_other, dtype=np.float64) - np.asarray(p_moving, dtype=np.float64)
    normal = gap / np.linalg.norm(gap) if np.linalg.norm(gap) > 1e-12 else np.array([0.0, 0.0, 1.0])
    middle = 0.5 * (np.asarray(p_moving, dtype=np.float64) + np.asarray(p_other, dtype=np.float64))
    distance = 0.5 * height_m / math.tan(math.radians(fovy_deg) / 2.0)
    main = np.asarray(main_forward, dtype=np.float64) / np.linalg.norm(main_forward)
    best: tuple[float, Array] | None = None
    for forward in _perpendiculars(normal, DIRECTIONS):
        if abs(forward[2]) > math.sin(math.radians(85.0)):
            continue  # a roll-free camera cannot look straight down or up
        sight = min(_free_sight(model, data, middle, -forward, groups), distance) / distance
        score = sight + 0.25 * float(forward @ main) - 0.1 * float(forward[2])
        if best is None or score > best[0]:
            best = (score, forward)
    forward = main if best is None else best[1]
    return View.looking(forward, fovy_deg, aspect), middle, distance


__all__ = ["Tightest", "clearances", "closeup_view", "find_tightest", "nearest_points"]
