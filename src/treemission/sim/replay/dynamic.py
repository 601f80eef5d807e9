"""Driven replay of a path in MuJoCo: the part is pulled along the path by the driver
(:mod:`treemission.sim.mjcf.driver`, a mocap body welded to it) while MuJoCo integrates
it, with gravity and contacts: the dynamic cross-check the kinematic replay cannot give.

The path is sampled with :func:`treemission.spaces.densify` so that the commanded pose
moves no point of the part more than ``speed * timestep`` mm per step (``speed`` mm/s
of point travel, the model's timestep), and then held at the goal for ``settle``
seconds. Orientations are the space's :meth:`~treemission.spaces.MotionSpace.display_rotations`
(for a part with an axis of symmetry, the roll the state leaves open follows the axis
without spinning). Frame i is step i: the mocap body is set to command i, ``mj_step1``
runs (kinematics, collision at the part's pose at step i), the frame is recorded, and
``mj_step2`` integrates.

Per frame: the tracking error, the farthest any point of the part lies from where the
command puts it, bounded by the part frame's position error plus the part's reach times
the turn between the two orientations (:func:`pose_error`); the penetrating contacts
MuJoCo found (as the kinematic replay counts them); and the clearance of the pose the
part actually took (the kinematic replay's pruned search, run over the simulated poses
afterwards). Lengths in mm, angles in rad, times in s.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from ...errors import InputError, ModelError, WorkBudgetError
from ...limits import MAX_DRIVE_SPEED, MAX_DRIVE_STEPS, count_text
from ...model.assembly import Placement
from ...spaces import MotionSpace, densify, frame_count
from ...spaces.base import Array
from ...units import m_to_mm, mm_to_m
from .body import MovingBody
from .clearance import GeomSets, frame_clearance, geom_sets, schedule
from .kinematic import (
    Penetration,
    PenetrationTally,
    check_search_settings,
    decomposition_text,
    frame_penetrations,
    record_penetrations,
    replay_space,
)

DRIVE_FORMAT = "treemission.drive/1"
Progress = Callable[[int, int], None]

PER_FRAME_NOTE = (
    "frame i is simulation step i (time_s = i * timestep_s): the commanded pose is the i-th state of the path "
    "sampled at speed_mm_s * timestep_s mm of point travel, then held at the goal; error_mm bounds how far any point "
    "of the part lies from where the command puts it (position_error_mm + reach_mm * turn_error), clearance_mm is "
    "the smallest signed distance between a collision geom of the part, at the pose it took, and any other "
    "collision geom, searched up to clearance_cutoff_mm (the cutoff where nothing is nearer)"
)


@dataclass(frozen=True)
class DriveSettings:
    """``speed``: mm/s of point travel the command moves at, at most (no point of the
    part moves faster along the commanded path). ``settle``: s the goal is held at the
    end. ``clearance_cutoff`` and ``block_motion`` (mm): as the kinematic replay's
    (:class:`~treemission.sim.replay.ReplaySettings`). ``progress_every``: steps between
    progress calls. ``max_steps``: the most steps a drive may take
    (:data:`treemission.limits.MAX_DRIVE_STEPS`); more is refused with
    :class:`WorkBudgetError`. The speed is at most :data:`treemission.limits.MAX_DRIVE_SPEED`,
    the fastest the driver's stated error is measured at."""

    speed: float = 100.0
    settle: float = 0.2
    clearance_cutoff: float = 25.0
    block_motion: float = 16.0
    progress_every: int = 1000
    max_steps: int = MAX_DRIVE_STEPS

    def __post_init__(self) -> None:
        if not (math.isfinite(self.speed) and 0.0 < self.speed <= MAX_DRIVE_SPEED):
            raise InputError(f"the drive's speed must be above 0 and at most {MAX_DRIVE_SPEED:g} mm/s, got "
                             f"{self.speed}")
        if not (math.isfinite(self.settle) and self.settle >= 0.0):
            raise InputError(f"the drive's settling time must be a finite number of s, at least 0, got {self.settle}")
        check_search_settings(self.clearance_cutoff, self.block_motion, self.progress_every)
        if isinstance(self.max_steps, bool) or not isinstance(self.max_steps, int) or self.max_steps < 1:
            raise InputError(f"the drive's max_steps must be a whole number of at least 1, got {self.max_steps!r}")


@dataclass(frozen=True)
class DriverLink:
    """The mocap body of ``model`` that drives the moving body ``body``: its mocap index
    and the weld that joins them."""

    body: MovingBody
    mocap_id: int
    name: str
    weld_id: int

    @classmethod
    def of(cls, model: mujoco.MjModel, body: MovingBody) -> DriverLink:
        """The mocap body welded to ``body`` by an active weld; :class:`ModelError` when
        there is none, or more than one."""
        found = []
        for e in range(model.neq):
            if model.eq_type[e] != mujoco.mjtEq.mjEQ_WELD or not model.eq_active0[e]:
                continue
            if model.eq_objtype[e] != mujoco.mjtObj.mjOBJ_BODY:
                continue
            a, b = int(model.eq_obj1id[e]), int(model.eq_obj2id[e])
            for mocap, part in ((a, b), (b, a)):
                if part == body.body_id and model.body_mocapid[mocap] >= 0:
                    found.append((e, mocap))
        if len(found) != 1:
            raise ModelError(f"the model has {len(found)} active welds from a mocap body to '{body.name}'; a drive "
                             "needs one: build the driven scene (treemission.sim.mjcf.build_model(..., driven=True))")
        e, mocap = found[0]
        rel = model.eq_data[e, 3:10]
        if not np.allclose(rel, (0, 0, 0, 1, 0, 0, 0), atol=1e-12):
            raise ModelError(f"the weld '{model.equality(e).name}' holds '{body.name}' at an offset from its mocap "
                             "body; a drive commands the part frame itself (relpose the identity)")
        return cls(body=body, mocap_id=int(model.body_mocapid[mocap]), name=model.body(mocap).name, weld_id=e)


def pose_error(actual: ArrayLike, commanded: ArrayLike, reach_mm: float) -> tuple[Array, Array, Array]:
    """Tracking errors of free-joint poses ``actual`` against ``commanded`` (n, 7; m and
    w, x, y, z): position error of the part frame (mm), turn between the orientations
    (rad) and their bound on any point's distance, position + ``reach_mm`` * turn (mm);
    each (n,)."""
    a, c = np.atleast_2d(np.asarray(actual, dtype=np.float64)), np.atleast_2d(np.asarray(commanded, dtype=np.float64))
    position: Array = m_to_mm(np.linalg.norm(a[:, :3] - c[:, :3], axis=1))
    qa = a[:, 3:7] / np.linalg.norm(a[:, 3:7], axis=1, keepdims=True)
    qc = c[:, 3:7] / np.linalg.norm(c[:, 3:7], axis=1, keepdims=True)
    turn: Array = 2.0 * np.arccos(np.minimum(1.0, np.abs(np.sum(qa * qc, axis=1))))
    return position, turn, position + reach_mm * turn


def commanded_qpos(space: MotionSpace, states: Array) -> Array:
    """Free-joint poses (n, 7) of states (n, dim) to command: positions in m and the
    space's display orientations, which follow the states without spinning."""
    rotations = space.display_rotations(states)
    qpos = np.empty((len(states), 7))
    qpos[:, :3] = mm_to_m(states[:, :3])
    for i, rotation in enumerate(rotations):
        mujoco.mju_mat2Quat(qpos[i, 3:], np.ascontiguousarray(rotation).ravel())
    return qpos


@dataclass(frozen=True)
class DriveReport:
    """Outcome of :func:`drive_path`.

    ``frames``: simulation steps (``timestep`` s each; ``sim_time`` s in all,
    ``wall_time`` s of wall time, model building excluded). The largest tracking error
    ``max_error`` (mm, :func:`pose_error`) is at ``max_error_frame``, where the command is
    ``max_error_pose`` (in ``pose_layout``) ``max_error_travel`` mm along the path;
    ``bound`` is the stated tracking error at ``speed`` (mm). Penetration as the
    kinematic replay reports it; ``min_clearance`` (mm) of the poses the part took.
    Per frame (arrays of length ``frames``): ``error``, ``position_error`` (mm),
    ``turn_error`` (rad), ``clearance`` (mm).
    """

    frames: int
    speed: float
    timestep: float
    settle: float
    reach: float
    bound: float
    max_error: float
    max_error_frame: int
    max_error_pose: tuple[float, ...]
    max_error_travel: float
    max_position_error: float
    max_turn_error: float
    final_error: float
    penetrating_contacts: int
    penetrating_frames: int
    first: Penetration | None
    deepest: Penetration | None
    min_clearance: float
    min_clearance_frame: int
    min_clearance_geoms: tuple[str, str] | None
    decomposition_error: float
    sim_time: float
    wall_time: float
    space: str
    pose_layout: tuple[str, ...]
    moving_body: str
    driver: str
    settings: DriveSettings
    error: Array = field(repr=False, compare=False)
    position_error: Array = field(repr=False, compare=False)
    turn_error: Array = field(repr=False, compare=False)
    clearance: Array = field(repr=False, compare=False)

    @property
    def tracked(self) -> bool:
        """True when the largest tracking error is within the stated bound."""
        return self.max_error <= self.bound

    @property
    def deepest_depth(self) -> float:
        """mm of the deepest penetrating contact (0 without one)."""
        return 0.0 if self.deepest is None else self.deepest.depth

    @property
    def penetrates(self) -> bool:
        """True when a contact went deeper than the collision pieces' error: the part
        went into an obstacle along the driven motion."""
        return self.deepest_depth > self.decomposition_error

    @property
    def ok(self) -> bool:
        """The part followed within the bound and went into nothing."""
        return self.tracked and not self.penetrates

    @property
    def steps_per_second(self) -> float:
        """Simulation speed: steps per second of wall time."""
        return self.frames / max(self.wall_time, 1e-9)

    def _penetration_text(self) -> str:
        if self.deepest is None:
            return "0 penetrating contacts"
        return (f"{self.penetrating_contacts} penetrating contacts in {self.penetrating_frames} frames, deepest "
                f"{self.deepest.depth:.3f} mm (frame {self.deepest.frame}, {self.deepest.moving_geom} / "
                f"{self.deepest.other_geom})")

    def summary_line(self) -> str:
        """One line, e.g. 'driven in MuJoCo at 100 mm/s: 8290 steps (8.29 s simulated, 0.9 s
        wall), largest tracking error 0.42 mm (bound 0.55 mm) at frame 902, 0 penetrating
        contacts, min clearance 1.62 mm; collision pieces exact'."""
        head = "driven in MuJoCo" if self.ok else "driven in MuJoCo, FAILED"
        clearance = (f"min clearance over {self.settings.clearance_cutoff:g} mm"
                     if self.min_clearance >= self.settings.clearance_cutoff else
                     f"min clearance {self.min_clearance:.2f} mm")
        return (f"{head} at {self.speed:g} mm/s: {self.frames} steps ({self.sim_time:.2f} s simulated, "
                f"{self.wall_time:.1f} s wall), largest tracking error {self.max_error:.3f} mm (bound "
                f"{self.bound:.3g} mm) at frame {self.max_error_frame}, {self._penetration_text()}, {clearance}; "
                f"{decomposition_text(self.decomposition_error)}")

    def failure_message(self) -> str:
        """One line saying why the report is not ok."""
        reasons = []
        if not self.tracked:
            advice = "" if self.penetrates else "; drive it slower"
            reasons.append(f"the part lagged {self.max_error:.3f} mm behind the command at frame "
                           f"{self.max_error_frame} ({self.max_error_travel:.1f} mm along the path), more than the "
                           f"driver's stated {self.bound:.3g} mm at {self.speed:g} mm/s{advice}")
        if self.penetrates:
            assert self.deepest is not None
            reasons.append(f"the driven part went into an obstacle: {self.deepest.describe()}, deeper than the "
                           f"{self.decomposition_error:.3g} mm the collision pieces may lie from the meshes")
        return "; ".join(reasons) if reasons else "the part followed the path"

    def to_json(self) -> dict[str, Any]:
        """The report as a JSON-ready dict (``treemission.drive/1``), per-frame data included."""
        return {
            "format": DRIVE_FORMAT,
            "units": {"length": "mm", "angle": "rad", "time": "s"},
            "ok": self.ok,
            "summary": self.summary_line(),
            "frames": self.frames,
            "space": self.space,
            "pose_layout": list(self.pose_layout),
            "moving_body": self.moving_body,
            "driver": self.driver,
            "speed_mm_s": self.speed,
            "timestep_s": self.timestep,
            "settle_s": self.settle,
            "reach_mm": self.reach,
            "tracking_bound_mm": self.bound,
            "tracked_within_bound": self.tracked,
            "max_error_mm": self.max_error,
            "max_error_frame": self.max_error_frame,
            "max_error_time_s": self.max_error_frame * self.timestep,
            "max_error_pose": list(self.max_error_pose),
            "max_error_travel_mm": self.max_error_travel,
            "max_position_error_mm": self.max_position_error,
            "max_turn_error_rad": self.max_turn_error,
            "final_error_mm": self.final_error,
            "decomposition_error_mm": self.decomposition_error,
            "penetrating_contacts": self.penetrating_contacts,
            "penetrating_frames": self.penetrating_frames,
            "penetrates": self.penetrates,
            "first_penetration": None if self.first is None else self.first.to_json(),
            "deepest_penetration": None if self.deepest is None else self.deepest.to_json(),
            "min_clearance_mm": self.min_clearance,
            "min_clearance_frame": self.min_clearance_frame,
            "min_clearance_geoms": None if self.min_clearance_geoms is None else list(self.min_clearance_geoms),
            "clearance_cutoff_mm": self.settings.clearance_cutoff,
            "sim_time_s": self.sim_time,
            "wall_time_s": self.wall_time,
            "steps_per_second": self.steps_per_second,
            "per_frame": {
                "note": PER_FRAME_NOTE,
                "error_mm": [round(float(v), 6) for v in self.error],
                "position_error_mm": [round(float(v), 6) for v in self.position_error],
                "turn_error_deg": [round(math.degrees(float(v)), 6) for v in self.turn_error],
                "clearance_mm": [round(float(v), 6) for v in self.clearance],
            },
        }


def drive_steps(waypoints: Array, space: MotionSpace, model: mujoco.MjModel, settings: DriveSettings,
                body: str | None = None) -> int:
    """How many steps :func:`drive_path` takes for ``waypoints`` (k, dim), counted
    without making them; :class:`WorkBudgetError` with the numbers when more than
    ``settings.max_steps``."""
    moving = MovingBody.of(model, body)
    step = settings.speed * float(model.opt.timestep)
    steps = frame_count(replay_space(space, moving), np.asarray(waypoints, dtype=np.float64), step)
    steps += _hold_steps(settings, model)
    if steps > settings.max_steps:
        raise WorkBudgetError(f"driving this path at {settings.speed:g} mm/s takes {count_text(steps)} steps of "
                              f"{model.opt.timestep:g} s, more than the budget of {settings.max_steps}", "drive")
    return steps


def _hold_steps(settings: DriveSettings, model: mujoco.MjModel) -> int:
    return math.ceil(settings.settle / float(model.opt.timestep) - 1e-9)


def drive_path(waypoints: Array, space: MotionSpace, model: mujoco.MjModel, settings: DriveSettings | None = None,
               bound_mm: float | None = None, progress: Progress | None = None, decomposition_error_mm: float = 0.0,
               body: str | None = None) -> DriveReport:
    """Play the waypoint path ``waypoints`` (k, dim; states of ``space``) through the
    driver of ``model`` (a driven scene, :func:`treemission.sim.mjcf.build_model` with
    ``driven=True``) and report tracking error, penetration and clearance.

    The part starts at rest at the first commanded pose. ``bound_mm``: the stated
    tracking error the report is judged by (default: the driver's,
    :func:`treemission.sim.mjcf.driver.tracking_bound_mm` at the speed).
    ``decomposition_error_mm``: how far the collision pieces may lie from the planning
    meshes; a penetration no deeper is not held against the path. ``progress(done,
    total)`` every ``settings.progress_every`` steps and at the end. Raises
    :class:`WorkBudgetError` before any work when the drive takes more than
    ``settings.max_steps`` steps, :class:`ModelError` when the model has no driver.
    """
    from ..mjcf.driver import tracking_bound_mm

    settings = DriveSettings() if settings is None else settings
    error_mm = float(decomposition_error_mm)
    if not (math.isfinite(error_mm) and error_mm >= 0.0):
        raise InputError(f"the decomposition error must be a finite number of mm, at least 0, got {error_mm}")
    if model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT:
        raise ModelError("contacts are disabled in the model (option/flag contact); cannot drive")
    moving = MovingBody.of(model, body)
    driver = DriverLink.of(model, moving)
    waypoints = np.asarray(waypoints, dtype=np.float64)
    drive_steps(waypoints, space, model, settings, moving.name)
    wide = replay_space(space, moving)
    timestep = float(model.opt.timestep)
    states = densify(wide, waypoints, settings.speed * timestep)
    states = np.vstack([states, np.repeat(states[-1:], _hold_steps(settings, model), axis=0)])
    bound = tracking_bound_mm(settings.speed) if bound_mm is None else float(bound_mm)
    return _drive(states, space, model, moving, driver, settings, bound, progress, error_mm, wide.reach)


def _drive(states: Array, space: MotionSpace, model: mujoco.MjModel, moving: MovingBody, driver: DriverLink,
           settings: DriveSettings, bound: float, progress: Progress | None, error_mm: float,
           reach: float) -> DriveReport:
    start = time.perf_counter()
    command = commanded_qpos(space, states)
    sets = geom_sets(model, moving)
    data = mujoco.MjData(model)
    mujoco.mj_resetData(model, data)
    moving.place(data, command[0])
    data.mocap_pos[driver.mocap_id] = command[0, :3]
    data.mocap_quat[driver.mocap_id] = command[0, 3:]
    total = command.shape[0]
    actual = np.empty_like(command)
    tally = PenetrationTally()
    adr = moving.qpos_adr
    for i in range(total):
        data.mocap_pos[driver.mocap_id] = command[i, :3]
        data.mocap_quat[driver.mocap_id] = command[i, 3:]
        mujoco.mj_step1(model, data)
        actual[i] = data.qpos[adr:adr + 7]
        hits = frame_penetrations(sets, data)
        if hits:
            record_penetrations(tally, model, i, _pose(space, actual[i]), hits)
        mujoco.mj_step2(model, data)
        if progress is not None and ((i + 1) % settings.progress_every == 0 or i + 1 == total):
            progress(i + 1, total)
    if not np.all(np.isfinite(actual)):
        raise ModelError("the driven simulation diverged (a pose is not finite)")
    position, turn, error = pose_error(actual, command, reach)
    clearance, closest = _clearances(sets, model, actual, settings)
    wall = time.perf_counter() - start
    k = int(np.argmax(error))
    c = int(np.argmin(clearance))
    travel = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(states[:, :3], axis=0), axis=1))])
    for array in (error, position, turn, clearance):
        array.setflags(write=False)
    return DriveReport(
        frames=total, speed=settings.speed, timestep=float(model.opt.timestep), settle=settings.settle, reach=reach,
        bound=bound, max_error=float(error[k]), max_error_frame=k,
        max_error_pose=tuple(float(v) for v in space.to_poses(states[k:k + 1])[0]),
        max_error_travel=float(travel[k]), max_position_error=float(position.max()),
        max_turn_error=float(turn.max()), final_error=float(error[-1]),
        penetrating_contacts=tally.contacts, penetrating_frames=tally.frames_hit, first=tally.first,
        deepest=tally.deepest, min_clearance=float(clearance[c]), min_clearance_frame=c,
        min_clearance_geoms=None if closest[c] is None else closest[c], decomposition_error=error_mm,
        sim_time=total * float(model.opt.timestep), wall_time=wall, space=space.name,
        pose_layout=tuple(space.pose_layout), moving_body=moving.name, driver=driver.name, settings=settings,
        error=error, position_error=position, turn_error=turn, clearance=clearance)


def _pose(space: MotionSpace, qpos: Array) -> Array:
    """The pose (in the space's layout) of the part at free-joint ``qpos`` (7,)."""
    x, y, z = (float(v) for v in m_to_mm(qpos[:3]))
    w, qx, qy, qz = (float(v) for v in qpos[3:7] / np.linalg.norm(qpos[3:7]))
    placement = Placement((x, y, z), (w, qx, qy, qz))
    pose: Array = space.to_poses(space.from_placement(placement)[None, :])[0]
    return pose


def _clearances(sets: GeomSets, model: mujoco.MjModel, qpos: Array,
                settings: DriveSettings) -> tuple[Array, list[tuple[str, str] | None]]:
    """Clearance (mm, capped at the cutoff) of each simulated pose (n, 7), and the geom
    names of its nearest pair (None where capped)."""
    data = mujoco.MjData(model)
    cutoff = float(mm_to_m(settings.clearance_cutoff))
    plan = schedule(sets, qpos, cutoff, float(mm_to_m(settings.block_motion)))
    out = np.empty(qpos.shape[0])
    names: list[tuple[str, str] | None] = []
    for b, pairs in enumerate(plan.pairs):
        for i in range(int(plan.edges[b]), int(plan.edges[b + 1])):
            sets.body.place(data, qpos[i])
            mujoco.mj_kinematics(model, data)
            out[i], pair = frame_clearance(sets, data, pairs, float(plan.motion[i]), cutoff)
            names.append(None if pair is None else (model.geom(pair[0]).name, model.geom(pair[1]).name))
    clearance: Array = m_to_mm(out)
    return clearance, names


__all__ = ["DRIVE_FORMAT", "DriveReport", "DriveSettings", "DriverLink", "commanded_qpos", "drive_path", "drive_steps",
           "pose_error"]
