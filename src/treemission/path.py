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

import itertools
import json
import math
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .errors import PathFileError
from .pose import Array, axis_angle, great_circle_angle, interpolate, to_axis_form, to_pose

FORMAT = "treemission.path/1"
UNITS = {"length": "mm", "angle": "rad"}


@dataclass(frozen=True)
class PathFile:
    """Contents of a path file. ``raw`` and ``smoothed`` are (k, 5) pose arrays."""

    seed: int
    start: tuple[float, ...]
    goal: tuple[float, ...]
    raw: Array
    smoothed: Array
    stats: dict[str, Any] = field(default_factory=dict)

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


def write_json_atomic(doc: dict[str, Any], target: Path) -> Path:
    """Write ``doc`` as JSON to ``target`` via a temporary file and a rename, so a
    reader never sees half a file."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    try:
        os.fchmod(fd, 0o644)  # mkstemp makes 0600; a result file is for others to read
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=1, allow_nan=False)
            fh.write("\n")
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def save_path(path: PathFile, target: Path) -> Path:
    """Write ``path`` to ``target`` (atomically)."""
    return write_json_atomic(path.to_json(), target)


def _poses(doc: dict[str, Any], key: str, source: Path) -> Array:
    try:
        arr = np.asarray(doc[key], dtype=np.float64)
    except (KeyError, TypeError, ValueError) as exc:
        raise PathFileError(f"{source}: '{key}' is missing or not a list of numbers") from exc
    if arr.ndim == 1 and key in ("start", "goal"):
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 5 or arr.shape[0] < 1:
        raise PathFileError(f"{source}: '{key}' must hold poses of 5 numbers (x, y, z, theta, phi)")
    if not np.all(np.isfinite(arr)):
        raise PathFileError(f"{source}: '{key}' holds a non-finite number")
    return arr


def load_path(source: Path) -> PathFile:
    """Read and validate a ``treemission.path/1`` file.

    Raises :class:`PathFileError` with a one-line reason when the file is missing,
    is not JSON, or does not follow the format.
    """
    source = Path(source)
    try:
        text = source.read_text(encoding="utf-8")
    except FileNotFoundError as exc:
        raise PathFileError(f"{source}: no such path file; run 'treemission plan' to make one") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise PathFileError(f"{source}: cannot read the path file ({exc})") from exc
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as exc:
        raise PathFileError(f"{source}: not valid JSON (line {exc.lineno}: {exc.msg})") from exc
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise PathFileError(f"{source}: not a {FORMAT} file (the 'format' field is missing or different)")
    if doc.get("units") != UNITS:
        raise PathFileError(f"{source}: units must be {UNITS}")
    seed = doc.get("seed")
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise PathFileError(f"{source}: 'seed' must be an integer")
    stats = doc.get("stats", {})
    if not isinstance(stats, dict):
        raise PathFileError(f"{source}: 'stats' must be an object")
    return PathFile(
        seed=seed,
        start=tuple(_poses(doc, "start", source)[0]),
        goal=tuple(_poses(doc, "goal", source)[0]),
        raw=_poses(doc, "raw", source),
        smoothed=_poses(doc, "smoothed", source),
        stats=stats,
    )


def sweep_bound(a: Array, b: Array, reach: float) -> float:
    """Upper bound (mm) on how far any shaft point moves on the motion a -> b (axis
    form), for a shaft whose points lie within ``reach`` mm of the axis midpoint."""
    dx, dy, dz = float(b[0] - a[0]), float(b[1] - a[1]), float(b[2] - a[2])
    return math.sqrt(dx * dx + dy * dy + dz * dz) + reach * axis_angle(a[3:6], b[3:6])


def densify(poses: Array, resolution: float, reach: float) -> Array:
    """Axis-form states (m, 6) along a waypoint path (k, 5) such that no shaft point
    moves more than ``resolution`` mm between consecutive states.

    Waypoints are kept exactly; each segment is cut into equal fractions.
    """
    if resolution <= 0:
        raise ValueError(f"resolution must be > 0 mm, got {resolution}")
    q = to_axis_form(np.asarray(poses, dtype=np.float64))
    out = [q[:1]]
    for a, b in itertools.pairwise(q):
        n = max(1, math.ceil(sweep_bound(a, b, reach) / resolution))
        out.append(interpolate(a, b, np.arange(1, n + 1) / n))
    return np.vstack(out)


def segment_lengths(states: Array, weight: float) -> Array:
    """Position change plus ``weight`` times axis turn (mm) of each motion between
    consecutive axis-form states (k, 6); returns (k - 1,).

    With ``weight`` = w_rot this is the planner's metric; with ``weight`` = the shaft's
    reach it is :func:`sweep_bound`, the travel bound of the fastest shaft point.
    """
    dp = np.linalg.norm(np.diff(states[:, :3], axis=0), axis=1)
    return dp + weight * great_circle_angle(states[:-1, 3:6], states[1:, 3:6])


def path_length(poses: Array, w_rot: float) -> float:
    """Length of a waypoint path (k, 5) in the planner's metric, mm."""
    q = to_axis_form(np.asarray(poses, dtype=np.float64))
    return float(np.sum(segment_lengths(q, w_rot))) if q.shape[0] > 1 else 0.0


__all__ = ["FORMAT", "PathFile", "densify", "load_path", "path_length", "save_path",
           "segment_lengths", "sweep_bound", "to_pose", "write_json_atomic"]
