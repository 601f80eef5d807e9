"""Path shortening: vertex reduction, then probabilistic shortcutting (Geraerts &
Overmars, IJRR 2007).

First, vertex reduction: from the first waypoint, the farthest later waypoint with a
free direct motion is found by bisection over the waypoint index (trying the last one
first), the waypoints between are dropped, and the search goes on from there. Free
space is not convex, so bisection may miss a farther reachable waypoint; it only costs
a little length, which the shortcuts then win back, and it takes a logarithmic number
of motion checks per kept waypoint.

Then shortcutting: repeatedly pick two random points on the path (anywhere along it,
by arc length in the planner's metric); when the direct motion between them is free and
shorter, it replaces the stretch of path between them. Works on any state space and
validity check. A cut point within :data:`SNAP` (relative to the path's length) of its
neighbouring waypoint is not kept as a waypoint, so no shortcut leaves a degenerate,
zero-length segment behind.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..limits import MAX_SMOOTH_ATTEMPTS
from .protocol import Array, StateSpace, ValidityChecker

SNAP = 1e-9
"""A cut point closer than this times max(1, path length) to its neighbouring waypoint,
or to the other cut point, is not kept as a waypoint (in the space's distance unit)."""


@dataclass(frozen=True)
class SmoothingSettings:
    """``attempts``: random shortcut attempts (each costs at most three motion checks);
    ``reduce``: drop waypoints by vertex reduction first. With ``attempts`` = 0 and no
    reduction the path is left as it is."""

    attempts: int = 40
    reduce: bool = True

    def __post_init__(self) -> None:
        if not 0 <= self.attempts <= MAX_SMOOTH_ATTEMPTS:
            raise InputError(f"smoothing takes 0 to {MAX_SMOOTH_ATTEMPTS} attempts, not {self.attempts}")


@dataclass(frozen=True)
class SmoothingResult:
    """The shortened path (k, dim), how many shortcuts were taken, and the time (s)."""

    path: Array
    shortcuts: int
    seconds: float


def _dist(space: StateSpace, a: Array, b: Array) -> float:
    return float(space.distances(a[None, :], b)[0])


def _point_at(space: StateSpace, path: Array, cum: Array, s: float) -> tuple[int, Array]:
    """Segment index and state at arc length ``s`` (0 <= s <= cum[-1])."""
    i = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(path) - 2))
    seg = cum[i + 1] - cum[i]
    t = 0.0 if seg <= 0 else float(np.clip((s - cum[i]) / seg, 0.0, 1.0))
    return i, space.interpolate(path[i], path[i + 1], t)


def _reduce_vertices(checker: ValidityChecker, path: Array) -> tuple[Array, int]:
    """Drop waypoints (see the module docstring): the kept ones (k', dim), with the
    first and last, and how many direct motions replaced a stretch of path."""
    keep, i, n, taken = [0], 0, len(path), 0
    while i < n - 1:
        if checker.is_motion_valid(path[i], path[n - 1]):
            j = n - 1
        else:
            j, blocked = i + 1, n - 1  # path[i] -> path[i + 1] is a path edge: free
            while blocked - j > 1:
                mid = (j + blocked) // 2
                if checker.is_motion_valid(path[i], path[mid]):
                    j = mid
                else:
                    blocked = mid
        taken += j > i + 1
        keep.append(j)
        i = j
    return path[keep], taken


def shortcut(space: StateSpace, checker: ValidityChecker, path: Array, rng: np.random.Generator,
             settings: SmoothingSettings | None = None) -> SmoothingResult:
    """Shorten ``path`` (k, dim), which must be free, by random shortcuts.

    The result is never longer than the input, starts and ends at the same states, and
    every edge it adds has passed ``checker.is_motion_valid``. Vertex reduction (which
    draws no random number) comes first, when ``settings.reduce``; then come
    ``settings.attempts`` random shortcuts. Without reduction the first attempt is the
    direct motion between the two ends. No waypoint it adds lies within :data:`SNAP` times
    max(1, path length) of a neighbour.
    """
    settings = settings or SmoothingSettings()
    t0 = time.perf_counter()
    path = np.array(path, dtype=np.float64)
    taken = 0
    if settings.reduce and len(path) >= 3:
        path, taken = _reduce_vertices(checker, path)
    lengths = np.array([_dist(space, p, q) for p, q in itertools.pairwise(path)])
    snap = SNAP * max(1.0, float(lengths.sum()))
    if not settings.reduce and settings.attempts > 0 and len(path) >= 3 \
            and checker.is_motion_valid(path[0], path[-1]):
        path, lengths = path[[0, -1]], np.array([_dist(space, path[0], path[-1])])
        taken += 1
    for _ in range(settings.attempts):
        if len(path) < 3:
            break
        cum = np.concatenate([[0.0], np.cumsum(lengths)])
        s1, s2 = np.sort(rng.random(2) * cum[-1])
        i, a = _point_at(space, path, cum, s1)
        j, b = _point_at(space, path, cum, s2)
        if j <= i:
            continue  # both points on one segment: already straight there
        # The stretch from a to b is replaced by the direct motion. A cut point within
        # ``snap`` of the state before it (a) or of either neighbour (b) is not kept as a
        # waypoint; the motion then starts or ends at that neighbour instead, so no
        # degenerate segment is ever added.
        keep_a = _dist(space, path[i], a) > snap
        start = a if keep_a else path[i]
        keep_b = _dist(space, start, b) > snap and _dist(space, b, path[j + 1]) > snap
        end = b if keep_b else path[j + 1]
        old = (cum[i + 1] - (s1 if keep_a else cum[i])) + (cum[j] - cum[i + 1]) \
            + ((s2 if keep_b else cum[j + 1]) - cum[j])
        new = _dist(space, start, end)
        if not new < old - 1e-9:
            continue
        if not checker.is_motion_valid(start, end):
            continue
        # The edges to and from the cut points lie on checked edges, but are checked
        # again at their own sampling: every edge of the result has been checked.
        if keep_a and not checker.is_motion_valid(path[i], a):
            continue
        if keep_b and not checker.is_motion_valid(b, path[j + 1]):
            continue
        parts, seg = [path[: i + 1]], [lengths[:i]]
        if keep_a:
            parts.append(a[None, :])
            seg.append(np.array([s1 - cum[i]]))
        seg.append(np.array([new]))
        if keep_b:
            parts.append(b[None, :])
            seg.append(np.array([cum[j + 1] - s2]))
        parts.append(path[j + 1 :])
        seg.append(lengths[j + 1 :])
        path, lengths = np.vstack(parts), np.concatenate(seg)
        taken += 1
    return SmoothingResult(path=path, shortcuts=taken, seconds=time.perf_counter() - t0)
