"""Kinematic replay of a path in MuJoCo: does the mainshaft ever penetrate anything?

The smoothed path is sampled with :func:`treemission.path.densify` (no shaft point moves
more than ``resolution`` mm between frames), every frame is written into the mainshaft's
free-joint qpos and MuJoCo's collision pipeline (``mj_kinematics`` + ``mj_collision``)
runs on it. Nothing is integrated: gravity, velocities and forces play no part.

Reported: penetrating contacts (negative contact distance) over all frames, the first
and the deepest of them, and the clearance of every frame, the smallest signed distance
(``mj_geomDistance``) between a mainshaft collision geom and a static collision geom,
capped at ``clearance_cutoff``. Lengths in reports are mm.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from .errors import InputError, ModelError
from .limits import MAX_REPLAY_FRAMES, count_text
from .mjcf import body_reach_mm, build_model, poses_to_qpos
from .mjcf.clearance import GeomSets, frame_clearance, geom_sets, schedule
from .outputs import write_json_atomic
from .path import PathFile, densify, densify_count
from .pose import Array, to_pose
from .units import m_to_mm, mm_to_m

REPORT_FORMAT = "treemission.verification/1"
Progress = Callable[[int, int], None]



@dataclass(frozen=True)
class ReplaySettings:
    """``resolution``: bound (mm) on the largest displacement of any shaft point between
    two frames. ``clearance_cutoff`` (mm): clearances beyond it are not resolved and are
    reported as the cutoff. ``block_motion`` (mm): how far the shaft may move before the
    clearance search re-computes its pair bounds (speed only, never the result).
    ``progress_every``: frames between progress calls. ``max_frames``: the most frames a
    replay may take (:data:`treemission.limits.MAX_REPLAY_FRAMES`); more is refused with :class:`InputError`."""

    resolution: float = 0.5
    clearance_cutoff: float = 25.0
    block_motion: float = 16.0
    progress_every: int = 500
    max_frames: int = MAX_REPLAY_FRAMES

    def __post_init__(self) -> None:
        if not self.resolution > 0:
            raise InputError(f"replay resolution must be > 0 mm, got {self.resolution}")
        if not self.clearance_cutoff > 0:
            raise InputError(f"clearance cutoff must be > 0 mm, got {self.clearance_cutoff}")
        if not self.block_motion > 0:
            raise InputError(f"block motion must be > 0 mm, got {self.block_motion}")
        if self.progress_every < 1:
            raise InputError(f"progress_every must be >= 1, got {self.progress_every}")
        if isinstance(self.max_frames, bool) or not isinstance(self.max_frames, int) or self.max_frames < 1:
            raise InputError(f"replay max_frames must be a whole number of at least 1, got {self.max_frames!r}")


@dataclass(frozen=True)
class Penetration:
    """One penetrating contact: ``depth`` (mm, > 0) at ``frame``, between the mainshaft
    geom and the other geom, with the frame's pose (x, y, z mm, theta, phi rad)."""

    frame: int
    depth: float
    mainshaft_geom: str
    other_geom: str
    pose: tuple[float, float, float, float, float]

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {"frame": self.frame, "depth_mm": self.depth, "mainshaft_geom": self.mainshaft_geom,
                "other_geom": self.other_geom, "pose": list(self.pose)}

    def describe(self) -> str:
        """E.g. 'frame 812: mainshaft_gear_1st into countershaft_counter_3rd by 0.420 mm'."""
        return (f"frame {self.frame}: {self.mainshaft_geom} into {self.other_geom} by {self.depth:.3f} mm "
                f"(pose {', '.join(f'{v:.4g}' for v in self.pose)})")


@dataclass(frozen=True)
class VerificationReport:
    """Outcome of :func:`verify_path`. ``clearance_profile`` is (frames,) mm, capped at
    ``settings.clearance_cutoff``; negative where the shaft penetrates."""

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

    @property
    def ok(self) -> bool:
        """True iff no frame has a penetrating contact and the clearances prove the
        motion between every two frames free too (see :attr:`gap_frame`)."""
        return self.penetrating_contacts == 0 and self.gap_frame is None

    @property
    def gap_frame(self) -> int | None:
        """The first frame ``i`` whose clearance and the next frame's add up to no more
        than the resolution, or None. No point moves more than the resolution between
        two frames, and along a motion each point's travel grows in proportion to the
        fraction travelled, so where ``c[i] + c[i + 1]`` exceeds the resolution the part
        stays clear all the way from frame ``i`` to ``i + 1``; elsewhere the replay
        cannot tell, and a penetration-free replay is still inconclusive."""
        c = self.clearance_profile
        gaps = np.flatnonzero(c[:-1] + c[1:] <= self.settings.resolution)
        return int(gaps[0]) if gaps.size else None

    @property
    def frames_per_second(self) -> float:
        """Replay speed: frames checked per second of wall time (model building excluded)."""
        return self.frames / max(self.elapsed, 1e-9)

    def summary_line(self) -> str:
        """One line, e.g. 'verified in MuJoCo: 1719 frames, 0 penetrating contacts, min clearance 1.52 mm'."""
        if self.penetrating_contacts == 0 and not self.ok:
            return (f"MuJoCo inconclusive: {self.frames} frames, 0 penetrating contacts, but {self._gap_text()}; "
                    f"min clearance {self.min_clearance:.2f} mm")
        head = "verified in MuJoCo" if self.ok else "MuJoCo found penetration"
        return (f"{head}: {self.frames} frames, {self.penetrating_contacts} penetrating contacts"
                f"{'' if self.ok else f' in {self.penetrating_frames} frames'}, "
                f"min clearance {self.min_clearance:.2f} mm ({self.frames_per_second:.0f} frames/s)")

    def failure_message(self) -> str:
        """One line naming the first and the deepest penetration (for a failed report)."""
        if self.first is None or self.deepest is None:
            if self.gap_frame is not None:
                return (f"no penetration at the {self.frames} frames of the replay, but {self._gap_text()}; "
                        "verify at a finer resolution")
            return "no penetration"
        return (f"the path penetrates in MuJoCo at {self.penetrating_frames} of {self.frames} frames; first at "
                f"{self.first.describe()}; deepest {self.deepest.depth:.3f} mm at frame {self.deepest.frame} "
                f"({self.deepest.mainshaft_geom} / {self.deepest.other_geom}); re-plan or re-smooth the path")

    def _gap_text(self) -> str:
        i = self.gap_frame
        assert i is not None
        c = self.clearance_profile
        return (f"frames {i} and {i + 1} are too far apart to prove the motion between them free "
                f"(clearances {c[i]:.3g} + {c[i + 1]:.3g} mm, not more than the {self.settings.resolution:g} mm "
                f"a point may move between them)")

    def to_json(self) -> dict[str, Any]:
        """The report as a JSON-ready dict (``treemission.verification/1``), profile included."""
        return {
            "format": REPORT_FORMAT,
            "units": {"length": "mm", "angle": "rad", "time": "s"},
            "ok": self.ok,
            "frames": self.frames,
            "resolution_mm": self.settings.resolution,
            "clearance_cutoff_mm": self.settings.clearance_cutoff,
            "penetrating_contacts": self.penetrating_contacts,
            "free_between_frames": self.gap_frame is None,
            "first_unproven_gap_frame": self.gap_frame,
            "penetrating_frames": self.penetrating_frames,
            "first_penetration": None if self.first is None else self.first.to_json(),
            "deepest_penetration": None if self.deepest is None else self.deepest.to_json(),
            "min_clearance_mm": self.min_clearance,
            "min_clearance_frame": self.min_clearance_frame,
            "min_clearance_geoms": None if self.min_clearance_geoms is None else list(self.min_clearance_geoms),
            "elapsed_s": self.elapsed,
            "frames_per_second": self.frames_per_second,
            "summary": self.summary_line(),
            "clearance_profile_mm": [round(float(v), 6) for v in self.clearance_profile],
        }


def write_report(report: VerificationReport, target: Path, path: PathFile | None = None) -> Path:
    """Write ``report.to_json()`` to ``target`` atomically; returns the path.

    With ``path`` (a path file read by :func:`treemission.path.load_path`, so it knows its
    file and hash), the report also records what it verified under ``"path"``: the file
    (relative to the report's folder when it can be), its SHA-256 and its seed.
    """
    doc = report.to_json()
    if path is not None:
        doc["path"] = path_identity(path, Path(target).parent)
    return write_json_atomic(doc, target)


def path_identity(path: PathFile, relative_to: Path) -> dict[str, Any]:
    """``{"file", "sha256", "seed"}`` of a path file read from disk; ``file`` relative to
    ``relative_to`` when on the same drive, else absolute; None for what is unknown."""
    file = None
    if path.source is not None:
        src = Path(path.source).absolute()
        try:
            file = os.path.relpath(src, Path(relative_to).absolute())
        except ValueError:  # another drive (Windows)
            file = str(src)
    return {"file": file, "sha256": path.sha256, "seed": int(path.seed)}


def replay_frames(path: PathFile, settings: ReplaySettings | None = None,
                  model: mujoco.MjModel | None = None) -> int:
    """How many frames :func:`verify_path` would check, computed without making them."""
    settings = ReplaySettings() if settings is None else settings
    model = build_model() if model is None else model
    return densify_count(path.smoothed, settings.resolution, body_reach_mm(model))


def check_budget(path: PathFile, settings: ReplaySettings | None = None,
                 model: mujoco.MjModel | None = None) -> int:
    """The frame count of :func:`replay_frames`; :class:`InputError` with the numbers when
    it exceeds ``settings.max_frames``."""
    settings = ReplaySettings() if settings is None else settings
    frames = replay_frames(path, settings, model)
    if frames > settings.max_frames:
        raise InputError(f"replaying this path at a resolution of {settings.resolution:g} mm takes "
                         f"{count_text(frames)} frames, more than the budget of {settings.max_frames}")
    return frames


@dataclass
class _Tally:
    """Running results of a replay (mutable while the replay runs)."""

    contacts: int = 0
    frames_hit: int = 0
    first: Penetration | None = None
    deepest: Penetration | None = None


def _frame_penetrations(sets: GeomSets, data: mujoco.MjData) -> list[tuple[float, int, int]]:
    """(depth m, mainshaft geom, other geom) of every penetrating contact in ``data``."""
    n = data.ncon
    if n == 0:
        return []
    dist = data.contact.dist[:n]
    geoms = data.contact.geom[:n]
    shaft_body = sets.model.geom_bodyid[sets.shaft[0]]
    out = []
    for k in np.flatnonzero(dist < 0.0):
        g1, g2 = int(geoms[k, 0]), int(geoms[k, 1])
        if sets.model.geom_bodyid[g1] != shaft_body:
            g1, g2 = g2, g1
        out.append((-float(dist[k]), g1, g2))
    return out


def _record(tally: _Tally, model: mujoco.MjModel, frame: int, pose: Array,
            hits: list[tuple[float, int, int]]) -> None:
    """Fold one frame's penetrating contacts (depth m, geom ids) into the tally."""
    tally.contacts += len(hits)
    tally.frames_hit += 1
    depth, g1, g2 = max(hits)
    name = model.geom
    pen = Penetration(frame, float(m_to_mm(depth)), name(g1).name, name(g2).name,
                      tuple(float(v) for v in pose))  # type: ignore[arg-type]
    if tally.first is None:
        tally.first = pen
    if tally.deepest is None or pen.depth > tally.deepest.depth:
        tally.deepest = pen


def verify_path(path: PathFile, settings: ReplaySettings | None = None,
                model: mujoco.MjModel | None = None,
                progress: Progress | None = None) -> VerificationReport:
    """Replay ``path.smoothed`` kinematically in MuJoCo and report penetration and clearance.

    ``model`` defaults to :func:`treemission.mjcf.build_model` (the committed scene);
    ``progress(done, total)`` is called every ``settings.progress_every`` frames and at the end.
    Raises :class:`InputError` before any replay when the path needs more than
    ``settings.max_frames`` frames.
    """
    settings = ReplaySettings() if settings is None else settings
    model = build_model() if model is None else model
    check_budget(path, settings, model)
    states = densify(path.smoothed, settings.resolution, body_reach_mm(model))
    return verify_states(states, settings, model, progress)


def verify_states(states: Array, settings: ReplaySettings | None = None,
                  model: mujoco.MjModel | None = None,
                  progress: Progress | None = None) -> VerificationReport:
    """Check axis-form states (n, 6) in mm as they are (no densifying); see :func:`verify_path`.

    Frame i of the report is ``states[i]``.
    """
    settings = ReplaySettings() if settings is None else settings
    if np.asarray(states).shape[0] == 0:
        raise ValueError("no states to verify")
    model = build_model() if model is None else model
    start = time.perf_counter()
    if model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT:
        raise ModelError("contacts are disabled in the model (option/flag contact); cannot verify")
    sets = geom_sets(model)
    data = mujoco.MjData(model)
    qpos = poses_to_qpos(states)
    poses = to_pose(states)
    cutoff = float(mm_to_m(settings.clearance_cutoff))
    plan = schedule(sets, qpos, cutoff, float(mm_to_m(settings.block_motion)))
    profile = np.empty(qpos.shape[0])
    closest: list[tuple[int, int] | None] = []
    tally = _Tally()
    adr, total = sets.qpos_adr, qpos.shape[0]
    for b, pairs in enumerate(plan.pairs):
        for i in range(int(plan.edges[b]), int(plan.edges[b + 1])):
            data.qpos[adr:adr + 7] = qpos[i]
            mujoco.mj_kinematics(model, data)
            mujoco.mj_collision(model, data)
            hits = _frame_penetrations(sets, data)
            if hits:
                _record(tally, model, i, poses[i], hits)
            profile[i], pair = frame_clearance(sets, data, pairs, float(plan.motion[i]), cutoff)
            closest.append(pair)
            if progress is not None and ((i + 1) % settings.progress_every == 0 or i + 1 == total):
                progress(i + 1, total)
    return _report(model, tally, m_to_mm(profile), closest, settings, time.perf_counter() - start)


def _report(model: mujoco.MjModel, tally: _Tally, profile: Array, closest: list[tuple[int, int] | None],
            settings: ReplaySettings, elapsed: float) -> VerificationReport:
    k = int(np.argmin(profile))
    pair = closest[k]
    names = None if pair is None else (model.geom(pair[0]).name, model.geom(pair[1]).name)
    profile.setflags(write=False)
    return VerificationReport(
        frames=int(profile.shape[0]), penetrating_contacts=tally.contacts, penetrating_frames=tally.frames_hit,
        first=tally.first, deepest=tally.deepest, min_clearance=float(profile[k]), min_clearance_frame=k,
        min_clearance_geoms=names, settings=settings, elapsed=elapsed, clearance_profile=profile)


__all__ = ["Penetration", "ReplaySettings", "VerificationReport", "check_budget", "path_identity",
           "replay_frames", "verify_path", "verify_states", "write_report"]
