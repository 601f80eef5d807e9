"""Kinematic replay of a path in MuJoCo: does the moving part ever penetrate anything?

The smoothed path is sampled with :func:`treemission.spaces.densify` (no point of the
moving part moves more than ``resolution`` mm between frames), every frame is written
into the moving body's free-joint qpos and MuJoCo's collision pipeline
(``mj_kinematics`` + ``mj_collision``) runs on it. Nothing is integrated: gravity,
velocities and forces play no part. Works for any model :func:`treemission.sim.mjcf.build_model`
makes and any state space: the moving body is the model's free-jointed body.

Reported: penetrating contacts (negative contact distance) over all frames, the first
and the deepest of them, and per frame the arc length travelled and turned, the
clearance (the smallest signed distance, ``mj_geomDistance``, between a collision geom
of the moving body and any other collision geom, searched up to ``clearance_cutoff``;
frames farther than that are marked capped) and the pair of geoms it is measured
between. Lengths in reports are mm.

The verdict is "verified" only when MuJoCo's collision pieces prove the planning meshes
free: no frame penetrates, the clearances of every two consecutive frames prove the
motion between them free, and the path's minimum clearance is larger than
``decomposition_error_mm``, how far MuJoCo's collision pieces may lie from the meshes.
Otherwise it is "penetration" or "inconclusive", and :attr:`VerificationReport.ok` is
False either way.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...errors import InputError, ModelError, WorkBudgetError
from ...limits import MAX_REPLAY_FRAMES, count_text
from ...spaces import MotionSpace, arc_lengths, densify, frame_count
from ...spaces.base import Array
from ...units import m_to_mm, mm_to_m
from .body import MovingBody
from .clearance import GeomSets, frame_clearance, geom_sets, schedule

REPORT_FORMAT = "treemission.verification/2"
Progress = Callable[[int, int], None]

PER_FRAME_NOTE = (
    "frame i is the i-th state of the densified path; travel_mm and turn_deg are the cumulative "
    "translation of the part frame's origin and rotation of the part up to it; clearance_mm is the "
    "smallest signed distance (negative: penetration depth) between a collision geom of the moving body "
    "and any other collision geom, searched up to clearance_cutoff_mm: where clearance_capped is true "
    "nothing is nearer than the cutoff, the clearance is at least the cutoff and is recorded as the "
    "cutoff, and nearest_pair is null; otherwise nearest_pair indexes nearest_pairs (moving geom, other geom) "
    "and nearest_pair_parts (the parts those geoms belong to: moving part, static part or floor)"
)


def check_search_settings(clearance_cutoff: float, block_motion: float, progress_every: int) -> None:
    """:class:`InputError` unless the clearance search's cutoff and block motion (mm) are
    above 0 and progress comes every ``progress_every`` >= 1 frames (a replay's settings,
    kinematic or driven)."""
    if not clearance_cutoff > 0:
        raise InputError(f"clearance cutoff must be > 0 mm, got {clearance_cutoff}")
    if not block_motion > 0:
        raise InputError(f"block motion must be > 0 mm, got {block_motion}")
    if progress_every < 1:
        raise InputError(f"progress_every must be >= 1, got {progress_every}")


@dataclass(frozen=True)
class ReplaySettings:
    """``resolution``: bound (mm) on the largest displacement of any point of the moving
    part between two frames. ``clearance_cutoff`` (mm): clearances beyond it are not
    resolved; such frames are marked capped and recorded as the cutoff.
    ``block_motion`` (mm): how far the part may move before the clearance search
    re-computes its pair bounds (speed only, never the result). ``progress_every``:
    frames between progress calls. ``max_frames``: the most frames a replay may take
    (:data:`treemission.limits.MAX_REPLAY_FRAMES`); more is refused with :class:`InputError`."""

    resolution: float = 0.5
    clearance_cutoff: float = 25.0
    block_motion: float = 16.0
    progress_every: int = 500
    max_frames: int = MAX_REPLAY_FRAMES

    def __post_init__(self) -> None:
        if not self.resolution > 0:
            raise InputError(f"replay resolution must be > 0 mm, got {self.resolution}")
        check_search_settings(self.clearance_cutoff, self.block_motion, self.progress_every)
        if isinstance(self.max_frames, bool) or not isinstance(self.max_frames, int) or self.max_frames < 1:
            raise InputError(f"replay max_frames must be a whole number of at least 1, got {self.max_frames!r}")


@dataclass(frozen=True)
class Penetration:
    """One penetrating contact: ``depth`` (mm, > 0) at ``frame``, between a geom of the
    moving body and another geom, with the frame's pose in the space's pose layout."""

    frame: int
    depth: float
    moving_geom: str
    other_geom: str
    pose: tuple[float, ...]

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {"frame": self.frame, "depth_mm": self.depth, "moving_geom": self.moving_geom,
                "other_geom": self.other_geom, "pose": list(self.pose)}

    def describe(self) -> str:
        """E.g. 'frame 812: part_gear into block_wall by 0.420 mm (pose 80, 0, 250, 1.571, 0)'."""
        return (f"frame {self.frame}: {self.moving_geom} into {self.other_geom} by {self.depth:.3f} mm "
                f"(pose {', '.join(f'{v:.4g}' for v in self.pose)})")


def decomposition_text(error_mm: float) -> str:
    """How faithful MuJoCo's collision pieces are, for a verdict: 'collision pieces exact'
    or 'collision pieces within 0.6 mm of the meshes'."""
    return "collision pieces exact" if error_mm == 0.0 else f"collision pieces within {error_mm:.3g} mm of the meshes"


@dataclass(frozen=True)
class VerificationReport:
    """Outcome of :func:`verify_path`.

    Per frame (arrays of length ``frames``): ``clearance_profile`` (mm, negative where the
    part penetrates; the cutoff where :attr:`clearance_capped`), ``travel`` (mm) and
    ``turn`` (rad), the cumulative arc length, and ``nearest`` (index into
    ``nearest_pairs``, the (moving geom, other geom) names; -1 where capped);
    ``nearest_parts[k]`` names the parts of ``nearest_pairs[k]`` (the bodies the two geoms
    belong to; a geom of the world body, such as the floor, by its own name).
    ``decomposition_error`` (mm): how far MuJoCo's collision pieces may lie from the
    planning meshes (0 when exact). Poses are in ``pose_layout`` of ``space``.
    """

    frames: int
    penetrating_contacts: int
    penetrating_frames: int
    first: Penetration | None
    deepest: Penetration | None
    min_clearance: float
    min_clearance_frame: int
    min_clearance_geoms: tuple[str, str] | None
    settings: ReplaySettings
    elapsed: float
    clearance_profile: Array = field(repr=False, compare=False)
    decomposition_error: float = 0.0
    space: str = ""
    pose_layout: tuple[str, ...] = ()
    moving_body: str = ""
    travel: Array = field(default_factory=lambda: np.zeros(0), repr=False, compare=False)
    turn: Array = field(default_factory=lambda: np.zeros(0), repr=False, compare=False)
    nearest: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64), repr=False,
                                       compare=False)
    nearest_pairs: tuple[tuple[str, str], ...] = field(default=(), repr=False, compare=False)
    nearest_parts: tuple[tuple[str, str], ...] = field(default=(), repr=False, compare=False)
    meshes: tuple[tuple[str, str, str], ...] = field(default=(), compare=False)
    """Per part (name, what its collision mesh holds, what a collision check guarantees
    for it): closed solids are solid, open surfaces are surfaces only."""
    backend: str = "c"
    """What replayed the frames: ``"c"`` (MuJoCo's C library, frame by frame) or
    ``"warp:DEVICE"`` (MuJoCo Warp, batches of worlds, :mod:`treemission.sim.batch`)."""

    @property
    def clearance_capped(self) -> NDArray[np.bool_]:
        """(frames,) True where nothing came nearer than the cutoff (the clearance is at
        least ``settings.clearance_cutoff`` and is recorded as the cutoff)."""
        capped: NDArray[np.bool_] = self.nearest < 0
        return capped

    @property
    def min_clearance_parts(self) -> tuple[str, str] | None:
        """The parts (moving, other) of :attr:`min_clearance_geoms`; None where capped."""
        if not self.nearest.size or self.nearest[self.min_clearance_frame] < 0 or not self.nearest_parts:
            return None
        return self.nearest_parts[int(self.nearest[self.min_clearance_frame])]

    @property
    def within_decomposition_error(self) -> bool:
        """True when the collision pieces are not exact and the path's minimum clearance
        is not larger than their error: MuJoCo cannot tell whether the meshes touch."""
        return self.decomposition_error > 0.0 and self.min_clearance <= self.decomposition_error

    @property
    def ok(self) -> bool:
        """True iff no frame has a penetrating contact, the clearances prove the motion
        between every two frames free too (see :attr:`gap_frame`) and the minimum
        clearance is larger than the decomposition error."""
        return self.penetrating_contacts == 0 and self.gap_frame is None and not self.within_decomposition_error

    @property
    def within_piece_error(self) -> bool:
        """True when MuJoCo found penetration, but none deeper than how far its collision
        pieces may lie from the meshes: the meshes themselves may be clear."""
        return (self.penetrating_contacts > 0 and self.deepest is not None and self.decomposition_error > 0.0
                and self.deepest.depth <= self.decomposition_error)

    @property
    def verdict(self) -> str:
        """``"verified"``, ``"penetration"`` or ``"inconclusive"`` (no penetration but no
        proof either, or penetration no deeper than the collision pieces' error)."""
        if self.penetrating_contacts and not self.within_piece_error:
            return "penetration"
        return "verified" if self.ok else "inconclusive"

    @property
    def gap_frame(self) -> int | None:
        """The first frame ``i`` whose clearance and the next frame's add up to no more
        than the resolution plus twice the decomposition error, or None.

        No point moves more than the resolution r between two frames, and along a motion
        each point's travel grows in proportion to the fraction travelled, so at fraction
        t of the motion from frame i to i + 1 the clearance is at least
        max(c[i] - t r, c[i + 1] - (1 - t) r) >= (c[i] + c[i + 1] - r) / 2. Where that
        exceeds the decomposition error e (c[i] + c[i + 1] > r + 2 e) the meshes stay
        clear all the way from frame i to i + 1; elsewhere the replay cannot tell, and a
        penetration-free replay is still inconclusive."""
        c = self.clearance_profile
        limit = self.settings.resolution + 2.0 * self.decomposition_error
        gaps = np.flatnonzero(c[:-1] + c[1:] <= limit)
        return int(gaps[0]) if gaps.size else None

    @property
    def frames_per_second(self) -> float:
        """Replay speed: frames checked per second of wall time (model building excluded)."""
        return self.frames / max(self.elapsed, 1e-9)

    def _clearance_text(self) -> str:
        if self.clearance_capped.size and self.clearance_capped[self.min_clearance_frame]:
            return f"min clearance over {self.settings.clearance_cutoff:g} mm (the search cutoff)"
        return f"min clearance {self.min_clearance:.2f} mm"

    def summary_line(self) -> str:
        """One line, e.g. 'verified in MuJoCo: 1563 frames, 0 penetrating contacts, min
        clearance 2.00 mm; collision pieces within 0.6 mm of the meshes (13012 frames/s)';
        a replay on another backend than MuJoCo's C library says so at its end."""
        line = self._summary()
        if self.backend == "c":
            return line
        return (f"{line} [replayed on {self.backend}: its distances come from its own collision detection and are not "
                f"bounded, so this is a cross-check; the C replay's verdict is the one of record]")

    def _summary(self) -> str:
        pieces = decomposition_text(self.decomposition_error)
        if self.within_piece_error:
            assert self.deepest is not None
            return (f"MuJoCo inconclusive: {self.frames} frames, {self.penetrating_contacts} penetrating contacts, "
                    f"none deeper ({self.deepest.depth:.3g} mm) than the {self.decomposition_error:.3g} mm the "
                    f"collision pieces may lie from the meshes; {pieces}")
        if self.verdict == "inconclusive":
            return (f"MuJoCo inconclusive: {self.frames} frames, 0 penetrating contacts, but "
                    f"{'; '.join(self._doubts())}; {self._clearance_text()}; {pieces}")
        head = "verified in MuJoCo" if self.ok else "MuJoCo found penetration"
        return (f"{head}: {self.frames} frames, {self.penetrating_contacts} penetrating contacts"
                f"{'' if self.ok else f' in {self.penetrating_frames} frames'}, "
                f"{self._clearance_text()}; {pieces}{self._surfaces_text()} ({self.frames_per_second:.0f} frames/s)")

    def _surfaces_text(self) -> str:
        """'; open surfaces, as surfaces: environment' when a part's mesh holds any."""
        named = [name for name, _, guarantee in self.meshes if "surface only" in guarantee]
        return f"; open surfaces (crossing them collides): {', '.join(named)}" if named else ""

    def failure_message(self) -> str:
        """One line saying why the report is not ok (for a failed report)."""
        if self.first is None or self.deepest is None:
            if self.ok:
                return "no penetration"
            advice = []
            if self.within_decomposition_error:
                advice.append("use collision pieces closer to the meshes or a path with more clearance")
            if self.gap_frame is not None and not self.within_decomposition_error:
                advice.append("verify at a finer resolution")
            return (f"no penetration at the {self.frames} frames of the replay, but {'; '.join(self._doubts())}; "
                    f"{' or '.join(advice)}")
        if self.within_piece_error:
            return (f"MuJoCo cannot tell: every penetration ({self.penetrating_frames} frames, deepest "
                    f"{self.deepest.depth:.3f} mm at frame {self.deepest.frame}) is within the "
                    f"{self.decomposition_error:.3g} mm the collision pieces may lie from the meshes; use collision "
                    "pieces closer to the meshes or a path with more clearance")
        shallow = ""
        return (f"the path penetrates in MuJoCo at {self.penetrating_frames} of {self.frames} frames; first at "
                f"{self.first.describe()}; deepest {self.deepest.depth:.3f} mm at frame {self.deepest.frame} "
                f"({self.deepest.moving_geom} / {self.deepest.other_geom}){shallow}; re-plan or re-smooth the path")

    def _doubts(self) -> list[str]:
        """Why a penetration-free replay does not prove the path free."""
        doubts = []
        if self.within_decomposition_error:
            where = "" if self.min_clearance_geoms is None else f", {' / '.join(self.min_clearance_geoms)}"
            doubts.append(f"the path's min clearance {self.min_clearance:.3g} mm (frame {self.min_clearance_frame}"
                          f"{where}) is not larger than the collision pieces' decomposition error "
                          f"{self.decomposition_error:.3g} mm, so MuJoCo cannot tell whether the meshes touch")
        if self.gap_frame is not None:
            doubts.append(self._gap_text())
        return doubts

    def _gap_text(self) -> str:
        i = self.gap_frame
        assert i is not None
        c = self.clearance_profile
        allowance = f"the {self.settings.resolution:g} mm a point may move between them"
        if self.decomposition_error > 0.0:
            allowance += f" plus twice the {self.decomposition_error:.3g} mm decomposition error"
        return (f"frames {i} and {i + 1} are too far apart to prove the motion between them free "
                f"(clearances {c[i]:.3g} + {c[i + 1]:.3g} mm, not more than {allowance})")

    def to_json(self) -> dict[str, Any]:
        """The report as a JSON-ready dict (``treemission.verification/2``), per-frame data included."""
        capped = self.clearance_capped
        min_capped = bool(capped[self.min_clearance_frame]) if capped.size else False
        return {
            "format": REPORT_FORMAT,
            "units": {"length": "mm", "angle": "rad", "time": "s"},
            "ok": self.ok,
            "verdict": self.verdict,
            "summary": self.summary_line(),
            "frames": self.frames,
            "space": self.space,
            "pose_layout": list(self.pose_layout),
            "moving_body": self.moving_body,
            "resolution_mm": self.settings.resolution,
            "clearance_cutoff_mm": self.settings.clearance_cutoff,
            "decomposition_error_mm": self.decomposition_error,
            "collision_pieces_exact": self.decomposition_error == 0.0,
            "clearance_within_decomposition_error": self.within_decomposition_error,
            "penetrating_contacts": self.penetrating_contacts,
            "free_between_frames": self.gap_frame is None,
            "first_unproven_gap_frame": self.gap_frame,
            "penetrating_frames": self.penetrating_frames,
            "first_penetration": None if self.first is None else self.first.to_json(),
            "deepest_penetration": None if self.deepest is None else self.deepest.to_json(),
            "min_clearance_mm": self.min_clearance,
            "min_clearance_capped": min_capped,
            "min_clearance_frame": self.min_clearance_frame,
            "min_clearance_geoms": None if self.min_clearance_geoms is None else list(self.min_clearance_geoms),
            "min_clearance_parts": None if self.min_clearance_parts is None else list(self.min_clearance_parts),
            "capped_frames": int(np.count_nonzero(capped)),
            "elapsed_s": self.elapsed,
            "frames_per_second": self.frames_per_second,
            "backend": self.backend,
            "meshes": [{"part": name, "holds": holds, "guarantee": guarantee}
                       for name, holds, guarantee in self.meshes],
            "nearest_pairs": [list(p) for p in self.nearest_pairs],
            "nearest_pair_parts": [list(p) for p in self.nearest_parts],
            "per_frame": {
                "note": PER_FRAME_NOTE,
                "travel_mm": [round(float(v), 6) for v in self.travel],
                "turn_deg": [round(math.degrees(float(v)), 6) for v in self.turn],
                "clearance_mm": [round(float(v), 6) for v in self.clearance_profile],
                "clearance_capped": [bool(v) for v in capped],
                "nearest_pair": [None if k < 0 else int(k) for k in self.nearest],
            },
        }


def replay_space(space: MotionSpace, body: MovingBody | None) -> MotionSpace:
    """``space``, or a copy of it whose reach covers the body's collision geoms when they
    reach farther than the planning mesh (a decomposition may stick out a little): the
    resolution must bound the travel of every point MuJoCo collides."""
    if body is None or body.collision_reach <= space.reach:
        return space
    wider = copy.copy(space)
    wider.reach = body.collision_reach
    return wider


def replay_frames(waypoints: Array, space: MotionSpace, settings: ReplaySettings | None = None,
                  model: mujoco.MjModel | None = None, body: str | None = None) -> int:
    """How many frames :func:`verify_path` would check for ``waypoints`` (k, dim),
    computed without making them.
    Without ``model`` the count takes the part's reach from ``space`` alone; the model's
    collision geoms may reach a little farther (the replay itself counts with them)."""
    settings = ReplaySettings() if settings is None else settings
    sweep = replay_space(space, None if model is None else MovingBody.of(model, body))
    return frame_count(sweep, np.asarray(waypoints, dtype=np.float64), settings.resolution)


def check_budget(waypoints: Array, space: MotionSpace, settings: ReplaySettings | None = None,
                 model: mujoco.MjModel | None = None, body: str | None = None) -> int:
    """The frame count of :func:`replay_frames`; :class:`InputError` with the numbers when
    it exceeds ``settings.max_frames``."""
    settings = ReplaySettings() if settings is None else settings
    frames = replay_frames(waypoints, space, settings, model, body)
    if frames > settings.max_frames:
        raise WorkBudgetError(f"replaying this path at a resolution of {settings.resolution:g} mm takes "
                              f"{count_text(frames)} frames, more than the budget of {settings.max_frames}", "replay")
    return frames


@dataclass
class PenetrationTally:
    """Running penetration results of a replay, kinematic or driven (mutable while the
    replay runs; :func:`record_penetrations` folds a frame in)."""

    contacts: int = 0
    frames_hit: int = 0
    first: Penetration | None = None
    deepest: Penetration | None = None


def frame_penetrations(sets: GeomSets, data: mujoco.MjData) -> list[tuple[float, int, int]]:
    """(depth m, moving geom, other geom) of every penetrating contact of the moving body in ``data``."""
    n = data.ncon
    if n == 0:
        return []
    dist = data.contact.dist[:n]
    geoms = data.contact.geom[:n]
    body = sets.body.body_id
    owner = sets.model.geom_bodyid
    out = []
    for k in np.flatnonzero(dist < 0.0):
        g1, g2 = int(geoms[k, 0]), int(geoms[k, 1])
        if owner[g1] != body:
            g1, g2 = g2, g1
        if owner[g1] == body:
            out.append((-float(dist[k]), g1, g2))
    return out


def record_penetrations(tally: PenetrationTally, model: mujoco.MjModel, frame: int, pose: Array,
            hits: list[tuple[float, int, int]]) -> None:
    """Fold one frame's penetrating contacts (depth m, geom ids) into the tally."""
    tally.contacts += len(hits)
    tally.frames_hit += 1
    depth, g1, g2 = max(hits)
    pen = Penetration(frame, float(m_to_mm(depth)), model.geom(g1).name, model.geom(g2).name,
                      tuple(float(v) for v in pose))
    if tally.first is None:
        tally.first = pen
    if tally.deepest is None or pen.depth > tally.deepest.depth:
        tally.deepest = pen


def _check_error(decomposition_error_mm: float) -> float:
    value = float(decomposition_error_mm)
    if not (math.isfinite(value) and value >= 0.0):
        raise InputError(f"the decomposition error must be a finite number of mm, at least 0, got {value}")
    return value


def verify_path(waypoints: Array, space: MotionSpace, model: mujoco.MjModel,
                settings: ReplaySettings | None = None, progress: Progress | None = None,
                decomposition_error_mm: float = 0.0, body: str | None = None) -> VerificationReport:
    """Replay the waypoint path ``waypoints`` (k, dim; states of ``space``) kinematically
    in MuJoCo and report penetration and clearance.

    ``model`` is one :func:`treemission.sim.mjcf.build_model` made for the path's
    assembly; ``body`` names the moving body (None: the model's only body with a free
    joint).
    ``decomposition_error_mm``: how far the model's collision pieces may lie from the
    planning meshes (:func:`treemission.geometry.pieces.decomposition_error`; 0 when
    exact); a path whose minimum clearance is not larger is "inconclusive".
    ``progress(done, total)`` is called every ``settings.progress_every`` frames and at
    the end. Raises :class:`InputError` before any replay when the path needs more than
    ``settings.max_frames`` frames.
    """
    settings = ReplaySettings() if settings is None else settings
    error = _check_error(decomposition_error_mm)
    moving = MovingBody.of(model, body)
    waypoints = np.asarray(waypoints, dtype=np.float64)
    check_budget(waypoints, space, settings, model, moving.name)
    states = densify(replay_space(space, moving), waypoints, settings.resolution)
    return verify_states(states, space, model, settings, progress, error, moving.name)


def replay_states(waypoints: Array, space: MotionSpace, model: mujoco.MjModel, resolution: float,
                  body: str | None = None) -> Array:
    """The states (n, dim) :func:`verify_path` replays for ``waypoints`` at ``resolution``:
    frame i of its report is state i."""
    moving = MovingBody.of(model, body)
    return densify(replay_space(space, moving), np.asarray(waypoints, dtype=np.float64), resolution)


def verify_states(states: ArrayLike, space: MotionSpace, model: mujoco.MjModel,
                  settings: ReplaySettings | None = None, progress: Progress | None = None,
                  decomposition_error_mm: float = 0.0, body: str | None = None) -> VerificationReport:
    """Check states (n, dim) of ``space`` as they are (no densifying); see :func:`verify_path`.

    Frame i of the report is ``states[i]``.
    """
    settings = ReplaySettings() if settings is None else settings
    error = _check_error(decomposition_error_mm)
    states = np.asarray(states, dtype=np.float64)
    if states.ndim != 2 or states.shape[0] == 0:
        raise ValueError("no states to verify")
    if model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT:
        raise ModelError("contacts are disabled in the model (option/flag contact); cannot verify")
    start = time.perf_counter()
    moving = MovingBody.of(model, body)
    sets = geom_sets(model, moving)
    data = mujoco.MjData(model)
    qpos = moving.qpos(space, states)
    cutoff = float(mm_to_m(settings.clearance_cutoff))
    plan = schedule(sets, qpos, cutoff, float(mm_to_m(settings.block_motion)))
    profile = np.empty(qpos.shape[0])
    closest: list[tuple[int, int] | None] = []
    hits: dict[int, list[tuple[float, int, int]]] = {}
    total = qpos.shape[0]
    for b, pairs in enumerate(plan.pairs):
        for i in range(int(plan.edges[b]), int(plan.edges[b + 1])):
            moving.place(data, qpos[i])
            mujoco.mj_kinematics(model, data)
            mujoco.mj_collision(model, data)
            found = frame_penetrations(sets, data)
            if found:
                hits[i] = found
            profile[i], pair = frame_clearance(sets, data, pairs, float(plan.motion[i]), cutoff)
            closest.append(pair)
            if progress is not None and ((i + 1) % settings.progress_every == 0 or i + 1 == total):
                progress(i + 1, total)
    frames = FrameResults(profile, tuple(closest), hits)
    return report_of(frames, states, space, model, settings, time.perf_counter() - start, error, moving.name)


@dataclass(frozen=True)
class FrameResults:
    """What a replay found at each of its n frames, before any verdict: ``clearance``
    (n,) m, the smallest signed distance between a moving collision geom and any other
    (capped at the cutoff); ``nearest[i]`` its geom pair (moving, other), None where
    capped; ``hits[i]`` the penetrating contacts (depth m, moving geom, other geom) of
    frame i, for the frames that have any. Any backend that fills it (the C replay
    here, :mod:`treemission.sim.batch`) gets the same report from :func:`report_of`."""

    clearance: Array
    nearest: tuple[tuple[int, int] | None, ...]
    hits: dict[int, list[tuple[float, int, int]]]


def report_of(frames: FrameResults, states: ArrayLike, space: MotionSpace, model: mujoco.MjModel,
              settings: ReplaySettings, elapsed: float, decomposition_error_mm: float = 0.0,
              body: str | None = None, backend: str = "c") -> VerificationReport:
    """The report (and so the verdict) of a replay of ``states`` (n, dim) that found
    ``frames``; ``elapsed`` (s) is the replay's wall time, ``backend`` what replayed it
    (:attr:`VerificationReport.backend`)."""
    error = _check_error(decomposition_error_mm)
    states = np.asarray(states, dtype=np.float64)
    moving = MovingBody.of(model, body)
    tally = PenetrationTally()
    for i in sorted(frames.hits):
        record_penetrations(tally, model, i, space.to_poses(states[i:i + 1])[0], frames.hits[i])
    travel, turn = arc_lengths(space, states)
    report = _report(model, tally, m_to_mm(np.asarray(frames.clearance, dtype=np.float64)), list(frames.nearest),
                     settings, elapsed, error=error, space=space, moving=moving, travel=travel, turn=turn)
    return dataclasses.replace(report, backend=backend)


def _report(model: mujoco.MjModel, tally: PenetrationTally, profile: Array, closest: list[tuple[int, int] | None],
            settings: ReplaySettings, elapsed: float, *, error: float, space: MotionSpace, moving: MovingBody,
            travel: Array, turn: Array) -> VerificationReport:
    table: dict[tuple[int, int], int] = {}
    nearest = np.array([-1 if p is None else table.setdefault(p, len(table)) for p in closest], dtype=np.int64)
    names = tuple((model.geom(a).name, model.geom(b).name) for a, b in table)
    parts = tuple((geom_part(model, a), geom_part(model, b)) for a, b in table)
    k = int(np.argmin(profile))
    for array in (profile, travel, turn, nearest):
        array.setflags(write=False)
    return VerificationReport(
        frames=int(profile.shape[0]), penetrating_contacts=tally.contacts, penetrating_frames=tally.frames_hit,
        first=tally.first, deepest=tally.deepest, min_clearance=float(profile[k]), min_clearance_frame=k,
        min_clearance_geoms=None if nearest[k] < 0 else names[nearest[k]], settings=settings, elapsed=elapsed,
        clearance_profile=profile, decomposition_error=error, space=space.name,
        pose_layout=tuple(space.pose_layout), moving_body=moving.name, travel=travel, turn=turn,
        nearest=nearest, nearest_pairs=names, nearest_parts=parts)


def geom_part(model: mujoco.MjModel, geom: int) -> str:
    """The part geom ``geom`` belongs to: its body's name (every part is one body), or the
    geom's own name for a geom of the world body (the floor)."""
    body = int(model.geom_bodyid[geom])
    name: str = model.geom(geom).name if body == 0 else model.body(body).name
    return name


__all__ = [
    "REPORT_FORMAT",
    "FrameResults",
    "Penetration",
    "PenetrationTally",
    "ReplaySettings",
    "VerificationReport",
    "check_budget",
    "check_search_settings",
    "decomposition_text",
    "frame_penetrations",
    "geom_part",
    "record_penetrations",
    "replay_frames",
    "replay_space",
    "replay_states",
    "report_of",
    "verify_path",
    "verify_states",
]
