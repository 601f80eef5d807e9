"""The path file, ``treemission.path/1``, and dense sampling of a path.

A path file is JSON::

    {"format": "treemission.path/1", "units": {"length": "mm", "angle": "rad"},
     "seed": N, "start": [x, y, z, theta, phi], "goal": [...],
     "raw": [[x, y, z, theta, phi], ...], "smoothed": [[...], ...], "stats": {...}}

Poses are (x, y, z, theta, phi) as in :mod:`treemission.pose`: position of the shaft
axis midpoint in mm, axis angles in rad. The motion between consecutive waypoints is
linear in position and SLERP on the axis (:func:`treemission.pose.interpolate`).
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .errors import InputError, PathFileError
from .limits import MAX_ANGLE_RAD, MAX_COORDINATE_MM, count_text
from .outputs import shown, write_json_atomic
from .pose import Array, axis_angle, great_circle_angle, interpolate, to_axis_form, to_pose

FORMAT = "treemission.path/1"
UNITS = {"length": "mm", "angle": "rad"}

MAX_PATH_FILE_BYTES = 256 * 2**20
"""A path file larger than this (bytes) is refused unread: the replay and video budgets
cap any path's waypoints far below it."""

MAX_SEED = 2**63
"""Seeds are 0 <= seed < 2**63, as ``--seed`` takes them."""

ENDPOINT_TOLERANCE = 1e-9
"""Relative tolerance when a path file's ``start``/``goal`` are compared with the first
and last waypoints (position: times max(1 mm, |position|); axis: unit vectors)."""


@dataclass(frozen=True)
class PathFile:
    """Contents of a path file. ``raw`` and ``smoothed`` are (k, 5) pose arrays."""

    seed: int
    start: tuple[float, ...]
    goal: tuple[float, ...]
    raw: Array
    smoothed: Array
    stats: dict[str, Any] = field(default_factory=dict)
    source: Path | None = field(default=None, compare=False)
    """The file this was read from (None when made in memory)."""
    sha256: str | None = field(default=None, compare=False, repr=False)
    """Hex SHA-256 of the bytes it was read from (None when made in memory)."""

    def to_json(self) -> dict[str, Any]:
        """The JSON document as a dict."""
        return {
            "format": FORMAT,
            "units": dict(UNITS),
            "seed": int(self.seed),
            "start": [float(v) for v in self.start],
            "goal": [float(v) for v in self.goal],
            "raw": np.asarray(self.raw, dtype=float).tolist(),
            "smoothed": np.asarray(self.smoothed, dtype=float).tolist(),
            "stats": self.stats,
        }


def save_path(path: PathFile, target: Path) -> Path:
    """Write ``path`` to ``target`` (atomically)."""
    return write_json_atomic(path.to_json(), target)


def _number(value: object) -> bool:
    """True for a JSON number: int or float, not bool (a string is no number)."""
    return isinstance(value, int | float) and not isinstance(value, bool)


def _poses(doc: dict[str, Any], key: str, source: Path) -> Array:
    """The poses under ``key`` as (k, 5) floats, refusing anything but lists of 5 JSON
    numbers within the working volume (:data:`MAX_COORDINATE_MM`, :data:`MAX_ANGLE_RAD`)."""
    if key not in doc:
        raise PathFileError(f"{shown(source)}: '{key}' is missing")
    value = doc[key]
    single = key in ("start", "goal")
    rows = [value] if single else value
    shape = "a pose of 5 numbers" if single else "a list of poses of 5 numbers"
    if not isinstance(rows, list) or not rows or not all(isinstance(r, list) for r in rows):
        raise PathFileError(f"{shown(source)}: '{key}' must be {shape} (x, y, z, theta, phi)")
    for i, row in enumerate(rows):
        where = f"'{key}'" if single else f"'{key}'[{i}]"
        if len(row) != 5:
            raise PathFileError(f"{shown(source)}: {where} must hold 5 numbers (x, y, z, theta, phi), got {len(row)}")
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
    for columns, limit, what, unit in ((slice(0, 3), MAX_COORDINATE_MM, "a coordinate", "mm"),
                                       (slice(3, 5), MAX_ANGLE_RAD, "an angle", "rad")):
        size = np.abs(arr[:, columns])
        if np.any(size > limit):
            i = int(np.argmax(np.max(size, axis=1)))
            where = f"'{key}'" if single else f"'{key}'[{i}]"
            bound = (f"outside the working volume (|x|, |y|, |z| <= {limit:g} mm)" if unit == "mm"
                     else f"beyond the limit |theta|, |phi| <= {limit:g} rad")
            raise PathFileError(f"{shown(source)}: {where} holds {what} of {float(np.max(size)):g} {unit}, {bound}")
    return arr


def _same_pose(a: Array, b: Array) -> bool:
    """True when poses ``a`` and ``b`` (5,) place the shaft alike within
    :data:`ENDPOINT_TOLERANCE` (compared in axis form: (theta, phi) and (theta, phi + 2 pi)
    are one pose)."""
    qa, qb = to_axis_form(a), to_axis_form(b)
    scale = max(1.0, float(np.linalg.norm(qa[:3])), float(np.linalg.norm(qb[:3])))
    return (float(np.linalg.norm(qa[:3] - qb[:3])) <= ENDPOINT_TOLERANCE * scale
            and float(np.linalg.norm(qa[3:] - qb[3:])) <= ENDPOINT_TOLERANCE)


def _check_endpoints(path: PathFile, source: Path) -> None:
    """Refuse a file whose ``start``/``goal`` are not the first/last waypoints of ``raw``
    and ``smoothed``: such a file describes two different motions."""
    start, goal = np.asarray(path.start), np.asarray(path.goal)
    for key, poses in (("smoothed", path.smoothed), ("raw", path.raw)):
        for end, index, pose in (("start", 0, start), ("goal", -1, goal)):
            if not _same_pose(pose, poses[index]):
                waypoint = ", ".join(f"{v:g}" for v in poses[index])
                given = ", ".join(f"{v:g}" for v in pose)
                which = "first" if index == 0 else "last"
                raise PathFileError(f"{shown(source)}: '{end}' ({given}) is not the {which} waypoint of '{key}' "
                                    f"({waypoint}); the file is inconsistent")


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not a JSON number")


def load_path(source: Path) -> PathFile:
    """Read and validate a ``treemission.path/1`` file.

    Poses must be lists of 5 JSON numbers (not strings, not true/false) within the
    working volume (:data:`MAX_COORDINATE_MM`, :data:`MAX_ANGLE_RAD`), and ``start`` and
    ``goal`` must be the first and last waypoints of ``raw`` and ``smoothed``. The result
    carries the file's name and the SHA-256 of the bytes read. Raises
    :class:`PathFileError` with a one-line reason when the file is missing, is not JSON,
    or does not follow the format.
    """
    source = Path(source)
    try:
        if source.exists() and not source.is_dir() and not source.is_file():
            raise PathFileError(f"{shown(source)}: not a regular file")
        with source.open("rb") as fh:
            data = fh.read(MAX_PATH_FILE_BYTES + 1)
        if len(data) > MAX_PATH_FILE_BYTES:
            raise PathFileError(f"{shown(source)}: larger than {MAX_PATH_FILE_BYTES // 2**20} MiB, more than a "
                                "path file holds")
    except FileNotFoundError as exc:
        raise PathFileError(f"{shown(source)}: no such path file; run 'treemission plan' to make one") from exc
    except IsADirectoryError as exc:
        raise PathFileError(f"{shown(source)}: is a folder, not a path file") from exc
    except OSError as exc:
        raise PathFileError(f"{shown(source)}: cannot read the path file ({exc.strerror or exc})") from exc
    try:
        doc = json.loads(data.decode("utf-8"), parse_constant=_reject_constant)
    except UnicodeDecodeError as exc:
        raise PathFileError(f"{shown(source)}: not a UTF-8 text file ({exc.reason} at byte {exc.start})") from exc
    except json.JSONDecodeError as exc:
        raise PathFileError(f"{shown(source)}: not valid JSON (line {exc.lineno}: {exc.msg})") from exc
    except (ValueError, RecursionError) as exc:  # NaN/Infinity, a 5000-digit integer, [[[[...]]]]
        reason = "nested too deeply" if isinstance(exc, RecursionError) else str(exc).split(";")[0]
        raise PathFileError(f"{shown(source)}: not valid JSON ({reason})") from exc
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise PathFileError(f"{shown(source)}: not a {FORMAT} file (the 'format' field is missing or different)")
    if doc.get("units") != UNITS:
        raise PathFileError(f"{shown(source)}: units must be {UNITS}")
    seed = doc.get("seed")
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < MAX_SEED:
        raise PathFileError(f"{shown(source)}: 'seed' must be an integer from 0 to 2**63 - 1")
    stats = doc.get("stats", {})
    if not isinstance(stats, dict):
        raise PathFileError(f"{shown(source)}: 'stats' must be an object")
    path = PathFile(
        seed=seed,
        start=tuple(float(v) for v in _poses(doc, "start", source)[0]),
        goal=tuple(float(v) for v in _poses(doc, "goal", source)[0]),
        raw=_poses(doc, "raw", source),
        smoothed=_poses(doc, "smoothed", source),
        stats=stats,
        source=source,
        sha256=hashlib.sha256(data).hexdigest(),
    )
    _check_endpoints(path, source)
    return path


def sweep_bound(a: Array, b: Array, reach: float) -> float:
    """Upper bound (mm) on how far any shaft point moves on the motion a -> b (axis
    form), for a shaft whose points lie within ``reach`` mm of the axis midpoint."""
    dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
    return math.sqrt(dx * dx + dy * dy + dz * dz) + reach * axis_angle(a[3:6], b[3:6])


def _cuts(q: Array, resolution: float, reach: float) -> Array:
    """Pieces (float, (k - 1,)) each segment of axis-form states ``q`` is cut into so that
    no shaft point moves more than ``resolution`` mm per piece; at least 1 each."""
    if q.shape[0] < 2:
        return np.zeros(0)
    return np.maximum(1.0, np.ceil(segment_lengths(q, reach) / resolution))


def densify_count(poses: Array, resolution: float, reach: float) -> int:
    """How many states :func:`densify` returns for ``poses`` (k, 5), computed without
    making them (a float count beyond 2**53 is rounded, never overflowed)."""
    if not resolution > 0:
        raise InputError(f"resolution must be more than 0 mm, got {resolution}")
    q = to_axis_form(np.atleast_2d(np.asarray(poses, dtype=np.float64)))
    total = 1.0 + float(np.sum(_cuts(q, resolution, reach)))
    return int(total) if math.isfinite(total) else 2**63


def densify(poses: Array, resolution: float, reach: float, max_states: int | None = None) -> Array:
    """Axis-form states (m, 6) along a waypoint path (k, 5) such that no shaft point
    moves more than ``resolution`` mm between consecutive states.

    Waypoints are kept exactly; each segment is cut into equal fractions. With
    ``max_states``, raises :class:`InputError` (naming the count) before allocating
    anything when more states than that would be needed.
    """
    if not resolution > 0:
        raise InputError(f"resolution must be more than 0 mm, got {resolution}")
    q = to_axis_form(np.atleast_2d(np.asarray(poses, dtype=np.float64)))
    if max_states is not None:
        count = densify_count(poses, resolution, reach)
        if count > max_states:
            sweep = float(np.sum(segment_lengths(q, reach))) if q.shape[0] > 1 else 0.0
            raise InputError(f"sampling this path every {resolution:g} mm of shaft travel takes "
                             f"{count_text(count)} states, more than the budget of {max_states} "
                             f"(the path sweeps {sweep:.6g} mm)")
    cuts = _cuts(q, resolution, reach).astype(np.int64)
    out = [q[:1]]
    for (a, b), n in zip(itertools.pairwise(q), cuts, strict=True):
        out.append(interpolate(a, b, np.arange(1, n + 1) / n))
    return np.vstack(out)


def segment_lengths(states: Array, weight: float) -> Array:
    """Position change plus ``weight`` times axis turn (mm) of each motion between
    consecutive axis-form states (k, 6); returns (k - 1,).

    With ``weight`` = w_rot this is the planner's metric; with ``weight`` = the shaft's
    reach it is :func:`sweep_bound`, the travel bound of the fastest shaft point.
    """
    dp = np.linalg.norm(np.diff(states[:, :3], axis=0), axis=1)
    return np.asarray(dp + weight * great_circle_angle(states[:-1, 3:6], states[1:, 3:6]), dtype=np.float64)


def path_length(poses: Array, w_rot: float) -> float:
    """Length of a waypoint path (k, 5) in the planner's metric, mm."""
    q = to_axis_form(np.asarray(poses, dtype=np.float64))
    return float(np.sum(segment_lengths(q, w_rot))) if q.shape[0] > 1 else 0.0


__all__ = ["FORMAT", "MAX_ANGLE_RAD", "MAX_COORDINATE_MM", "PathFile", "densify", "densify_count", "load_path",
           "path_length", "save_path", "segment_lengths", "sweep_bound", "to_pose", "write_json_atomic"]
