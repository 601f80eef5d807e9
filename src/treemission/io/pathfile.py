"""The path file, ``treemission.path/3`` (``/2`` and ``/1`` files still load).

A path file is JSON::

    {"format": "treemission.path/3", "units": {"length": "mm", "angle": "rad"},
     "space": "R3xS2", "pose_layout": ["x", "y", "z", "theta", "phi"],
     "assembly": {"builtin": "sm465", "settings": {}},
     "seed": N, "start": [...], "goal": [...],
     "raw": [[...], ...], "smoothed": [[...], ...], "stats": {...}}

``space`` names the state space (:mod:`treemission.spaces`) and ``pose_layout`` its pose
numbers: R3xS2 poses are (x, y, z, theta, phi), the part frame's origin in mm and the
direction (sin theta cos phi, sin theta sin phi, cos theta) of its symmetry axis; SE3
poses are (x, y, z, qw, qx, qy, qz), the origin and the unit quaternion of the part's
orientation. ``assembly`` says which problem was planned: a built-in assembly with its
settings, or a problem file with the SHA-256 of its bytes and, under ``files``, the
SHA-256 of every file reading it read (its meshes, pieces and visuals, by their names
relative to the problem file's folder). Between consecutive waypoints the motion is the
space's interpolation (linear in position, SLERP in orientation, along the shorter arc),
and no motion turns by more than :data:`~treemission.spaces.MAX_MOTION_TURN` (nearly a
half turn), so that it is one way for every reader.

A ``treemission.path/2`` file is the same without ``assembly.files``: the problem file's
bytes are checked, its other files cannot be (they are read as they are now). A
``treemission.path/1`` file is an R3xS2 path of the built-in SM-465.

Reading a file bounds its poses only against what no problem can hold (coordinates
beyond :data:`~treemission.limits.MAX_COORDINATE_MM`, the bound of every problem's
working volume; angles beyond :data:`~treemission.limits.MAX_ANGLE_RAD`): the problem's
own working volume is checked once the problem is known
(:func:`treemission.workflow.check_plan`).
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InputError, PathFileError
from ..files import json_bytes, shown, write_bytes_atomic
from ..geometry.sphere import Array
from ..limits import MAX_ANGLE_RAD, MAX_COORDINATE_MM
from ..model.source import AssemblySource
from ..planning.plan import Plan, PlanStats
from ..spaces import MAX_MOTION_TURN, SPACES, SpaceClass

FORMAT = "treemission.path/3"
FORMAT_V2 = "treemission.path/2"
FORMAT_V1 = "treemission.path/1"
FORMATS = (FORMAT, FORMAT_V2, FORMAT_V1)
"""The formats :func:`load_path` reads."""
UNITS = {"length": "mm", "angle": "rad"}

MAX_PATH_FILE_BYTES = 256 * 2**20
"""A path file larger than this (bytes) is refused unread: the replay and video budgets
cap any path's waypoints far below it."""

MAX_SEED = 2**63
"""Seeds are 0 <= seed < 2**63, as ``--seed`` takes them."""

ENDPOINT_TOLERANCE = 1e-9
"""Relative tolerance when a path file's ``start``/``goal`` are compared with the first
and last waypoints (position: times max(1 mm, |position|); orientation: unit vectors)."""

SM465 = AssemblySource(builtin="sm465")
"""The problem a ``treemission.path/1`` file was planned for."""


@dataclass(frozen=True)
class PathFile:
    """A plan as a path file holds it: the :class:`~treemission.planning.plan.Plan`, and
    for a file read from (or written to) disk its name and the SHA-256 of its bytes."""

    plan: Plan
    file: Path | None = None
    sha256: str | None = field(default=None, repr=False)


def stats_document(plan: Plan) -> dict[str, Any]:
    """The ``stats`` object of a path file: every figure of the plan, its waypoint counts
    and its settings (a figure not measured, such as the time of a plan made in code, is
    null)."""
    s = plan.stats
    doc: dict[str, Any] = {"planner": s.planner, "iterations": s.iterations, **dict(s.extra),
                           "plan_collision_checks": s.plan_collision_checks, "plan_fcl_queries": s.plan_fcl_queries,
                           "plan_motion_checks": s.plan_motion_checks,
                           "smooth_collision_checks": s.smooth_collision_checks,
                           "smooth_fcl_queries": s.smooth_fcl_queries, "plan_seconds": s.plan_seconds,
                           "smooth_seconds": s.smooth_seconds, "shortcuts": s.shortcuts,
                           "raw_waypoints": len(plan.raw), "smoothed_waypoints": len(plan.smoothed),
                           "raw_length_mm": s.raw_length_mm, "smoothed_length_mm": s.smoothed_length_mm,
                           "settings": dict(plan.settings)}
    return {key: None if isinstance(value, float) and not math.isfinite(value) else value for key, value in doc.items()}


def _stats(doc: dict[str, Any]) -> tuple[PlanStats, dict[str, Any]]:
    """A path file's ``stats`` object as typed stats and the recorded settings; missing
    figures keep their defaults (files of older versions carry fewer)."""
    names = {f.name: f.type for f in fields(PlanStats) if f.name != "extra"}
    values: dict[str, Any] = {}
    extra: dict[str, float] = {}
    for key, value in doc.items():
        if key == "planner" and isinstance(value, str):
            values[key] = value
        elif key in names and _number(value):
            values[key] = int(value) if names[key] in ("int", int) else float(value)
        elif key not in ("settings", "raw_waypoints", "smoothed_waypoints") and _number(value):
            extra[key] = float(value)
    settings = doc.get("settings")
    return PlanStats(**values, extra=extra), dict(settings) if isinstance(settings, dict) else {}


def plan_document(plan: Plan) -> dict[str, Any]:
    """The JSON document of ``plan`` as a path file (see the module docstring)."""
    space = SPACES[plan.space]
    raw, smoothed = space.to_poses(plan.raw), space.to_poses(plan.smoothed)
    return {
        "format": FORMAT,
        "units": dict(UNITS),
        "space": plan.space,
        "pose_layout": list(SPACES[plan.space].pose_layout),
        "assembly": plan.source.to_json(),
        "seed": int(plan.seed),
        "start": [float(v) for v in smoothed[0]],
        "goal": [float(v) for v in smoothed[-1]],
        "raw": np.asarray(raw, dtype=float).tolist(),
        "smoothed": np.asarray(smoothed, dtype=float).tolist(),
        "stats": stats_document(plan),
    }


def save_path(plan: Plan, target: Path) -> PathFile:
    """Write ``plan`` to ``target`` (atomically); the path file as written."""
    data = json_bytes(plan_document(plan))
    target = write_bytes_atomic(data, target)
    return PathFile(plan, target, hashlib.sha256(data).hexdigest())


def _number(value: object) -> bool:
    """True for a JSON number: int or float, not bool (a string is no number)."""
    return isinstance(value, int | float) and not isinstance(value, bool)


def _poses(doc: dict[str, Any], key: str, source: Path, space: SpaceClass) -> Array:
    """The poses under ``key`` as (k, n) floats, refusing anything but lists of n JSON
    numbers within what any problem holds (:data:`MAX_COORDINATE_MM`) that name states of
    ``space`` (its :meth:`~treemission.spaces.MotionSpace.pose_fault`)."""
    layout = space.pose_layout
    n = len(layout)
    names = ", ".join(layout)
    if key not in doc:
        raise PathFileError(f"{shown(source)}: '{key}' is missing")
    value = doc[key]
    single = key in ("start", "goal")
    rows = [value] if single else value
    shape = f"a pose of {n} numbers" if single else f"a list of poses of {n} numbers"
    if not isinstance(rows, list) or not rows or not all(isinstance(r, list) for r in rows):
        raise PathFileError(f"{shown(source)}: '{key}' must be {shape} ({names})")
    for i, row in enumerate(rows):
        where = f"'{key}'" if single else f"'{key}'[{i}]"
        if len(row) != n:
            raise PathFileError(f"{shown(source)}: {where} must hold {n} numbers ({names}), got {len(row)}")
        for v in row:
            if not _number(v):
                raise PathFileError(f"{shown(source)}: {where} holds {json.dumps(v)}, which is not a JSON number")
            try:
                f = float(v)
            except OverflowError:
                f = math.inf
            if not math.isfinite(f):
                raise PathFileError(f"{shown(source)}: {where} holds a non-finite number")
    arr = np.asarray(rows, dtype=np.float64)
    size = np.abs(arr[:, :3])
    if np.any(size > MAX_COORDINATE_MM):
        i = int(np.argmax(np.max(size, axis=1)))
        where = f"'{key}'" if single else f"'{key}'[{i}]"
        raise PathFileError(f"{shown(source)}: {where} holds a coordinate of {float(np.max(size)):g} mm, beyond "
                            f"any problem's working volume (|x|, |y|, |z| <= {MAX_COORDINATE_MM:g} mm)")
    fault = space.pose_fault(arr)
    if fault is not None:
        where = f"'{key}'" if single else f"'{key}'[{fault[0]}]"
        raise PathFileError(f"{shown(source)}: {where} holds {fault[1]}")
    return arr


def _same_pose(space: SpaceClass, a: Array, b: Array) -> bool:
    """True when poses ``a`` and ``b`` of ``space`` place the part alike within
    :data:`ENDPOINT_TOLERANCE` (mm relative to the larger position, rad of turn)."""
    sa, sb = space.from_poses(np.stack([a, b]))
    scale = max(1.0, float(np.linalg.norm(sa[:3])), float(np.linalg.norm(sb[:3])))
    return (float(np.linalg.norm(sa[:3] - sb[:3])) <= ENDPOINT_TOLERANCE * scale
            and float(space.turns(sa[None, :], sb[None, :])[0]) <= ENDPOINT_TOLERANCE)


def _check_endpoints(space: SpaceClass, path: dict[str, Array], source: Path) -> None:
    """Refuse a file whose ``start``/``goal`` are not the first/last waypoints of ``raw``
    and ``smoothed``: such a file describes two different motions."""
    start, goal = path["start"][0], path["goal"][0]
    for key, poses in (("smoothed", path["smoothed"]), ("raw", path["raw"])):
        for end, index, pose in (("start", 0, start), ("goal", -1, goal)):
            if not _same_pose(space, pose, poses[index]):
                waypoint = ", ".join(f"{v:g}" for v in poses[index])
                given = ", ".join(f"{v:g}" for v in pose)
                which = "first" if index == 0 else "last"
                raise PathFileError(f"{shown(source)}: '{end}' ({given}) is not the {which} waypoint of '{key}' "
                                    f"({waypoint}); the file is inconsistent")


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not a JSON number")


def read_json_document(source: Path, what: str = "path file", hint: str = "run 'treemission plan' to make one"
                       ) -> tuple[object, bytes]:
    """The JSON value in ``source`` and the bytes read (at most
    :data:`MAX_PATH_FILE_BYTES`), or :class:`PathFileError` with a one-line reason
    (missing, not a file, too large, not UTF-8, not JSON, NaN, nested too deeply)."""
    source = Path(source)
    try:
        if source.exists() and not source.is_dir() and not source.is_file():
            raise PathFileError(f"{shown(source)}: not a regular file")
        with source.open("rb") as fh:
            data = fh.read(MAX_PATH_FILE_BYTES + 1)
        if len(data) > MAX_PATH_FILE_BYTES:
            raise PathFileError(f"{shown(source)}: larger than {MAX_PATH_FILE_BYTES // 2**20} MiB, more than a "
                                f"{what} holds")
    except FileNotFoundError as exc:
        raise PathFileError(f"{shown(source)}: no such {what}; {hint}") from exc
    except IsADirectoryError as exc:
        raise PathFileError(f"{shown(source)}: is a folder, not a {what}") from exc
    except OSError as exc:
        raise PathFileError(f"{shown(source)}: cannot read the {what} ({exc.strerror or exc})") from exc
    try:
        doc = json.loads(data.decode("utf-8"), parse_constant=_reject_constant)
    except UnicodeDecodeError as exc:
        raise PathFileError(f"{shown(source)}: not a UTF-8 text file ({exc.reason} at byte {exc.start})") from exc
    except json.JSONDecodeError as exc:
        raise PathFileError(f"{shown(source)}: not valid JSON (line {exc.lineno}: {exc.msg})") from exc
    except (ValueError, RecursionError) as exc:  # NaN/Infinity, a 5000-digit integer, [[[[...]]]]
        reason = "nested too deeply" if isinstance(exc, RecursionError) else str(exc).split(";")[0]
        raise PathFileError(f"{shown(source)}: not valid JSON ({reason})") from exc
    return doc, data


def load_path(source: Path) -> PathFile:
    """Read and validate a ``treemission.path/3`` (or ``/2``, ``/1``) file.

    Poses must be lists of JSON numbers (not strings, not true/false) in the layout of
    the file's space, within any problem's bounds (:data:`MAX_COORDINATE_MM`,
    :data:`MAX_ANGLE_RAD`, unit quaternions), and ``start`` and
    ``goal`` must be the first and last waypoints of ``raw`` and ``smoothed``. The result
    carries the file's name and the SHA-256 of the bytes read. Raises
    :class:`PathFileError` with a one-line reason when the file is missing, is not JSON,
    or does not follow the format.
    """
    source = Path(source)
    doc, data = read_json_document(source)
    if isinstance(doc, dict) and doc.get("format") == "treemission.sequence/1":
        raise PathFileError(f"{shown(source)}: a sequence file, not a path file; 'verify' and 'render' take it as "
                            f"it is")
    return PathFile(plan_from_document(doc, source), source, hashlib.sha256(data).hexdigest())


def plan_from_document(doc: object, source: Path) -> Plan:
    """The plan a path document holds (read from ``source``, named in messages); see
    :func:`load_path` for what is checked."""
    if not isinstance(doc, dict) or doc.get("format") not in FORMATS:
        raise PathFileError(f"{shown(source)}: not a {FORMAT} file (the 'format' field is missing or different)")
    space: str
    if doc["format"] == FORMAT_V1:
        space, assembly = "R3xS2", SM465
    else:
        named = doc.get("space")
        if not isinstance(named, str) or named not in SPACES:
            raise PathFileError(f"{shown(source)}: 'space' must be one of {', '.join(SPACES)}, got "
                                f"{json.dumps(named)[:40]}")
        space = named
        layout = list(SPACES[space].pose_layout)
        if doc.get("pose_layout") != layout:
            raise PathFileError(f"{shown(source)}: 'pose_layout' of a {space} path must be {layout}")
        try:
            assembly = AssemblySource.from_json(doc.get("assembly"), files=doc["format"] == FORMAT)
        except InputError as exc:
            raise PathFileError(f"{shown(source)}: {exc}") from None
    codec = SPACES[space]
    if doc.get("units") != UNITS:
        raise PathFileError(f"{shown(source)}: units must be {UNITS}")
    seed = doc.get("seed")
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < MAX_SEED:
        raise PathFileError(f"{shown(source)}: 'seed' must be an integer from 0 to 2**63 - 1")
    stats = doc.get("stats", {})
    if not isinstance(stats, dict):
        raise PathFileError(f"{shown(source)}: 'stats' must be an object")
    poses = {key: _poses(doc, key, source, codec) for key in ("start", "goal", "raw", "smoothed")}
    _check_endpoints(codec, poses, source)
    plan_stats, settings = _stats(stats)
    states = {key: codec.from_poses(poses[key]) for key in ("raw", "smoothed")}
    for key, waypoints in states.items():
        if len(waypoints) > 1:
            turns = codec.turns(waypoints[:-1], waypoints[1:])
            if np.any(turns > MAX_MOTION_TURN):
                i = int(np.argmax(turns))
                raise PathFileError(f"{shown(source)}: '{key}'[{i}] to [{i + 1}] turns by {math.degrees(turns[i]):.4g} "
                                    f"degrees, nearly a half turn, which SLERP turns no defined way; a motion may turn "
                                    f"at most {math.degrees(MAX_MOTION_TURN):.4g} degrees")
    return Plan(source=assembly, space=space, seed=seed, raw=states["raw"], smoothed=states["smoothed"],
                stats=plan_stats, settings=settings)


__all__ = ["FORMAT", "FORMATS", "FORMAT_V1", "FORMAT_V2", "MAX_ANGLE_RAD", "MAX_COORDINATE_MM", "PathFile",
           "load_path", "plan_document", "plan_from_document", "read_json_document", "save_path",
           "stats_document"]
