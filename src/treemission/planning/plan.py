"""A planned removal, in memory: what ``plan`` returns and every later stage reads.

States are the space's own (:mod:`treemission.spaces`), never a file's pose layout; the
path file (:mod:`treemission.io.pathfile`) turns a :class:`Plan` into JSON and back.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..model.source import AssemblySource
from .protocol import Array, PlannerGraph


@dataclass(frozen=True)
class PlanStats:
    """What planning and smoothing did. Counts are whole numbers; times s; lengths mm in
    the space's metric. ``extra`` holds the planner's own figures (e.g. tree sizes)."""

    planner: str = ""
    iterations: int = 0
    plan_seconds: float = float("nan")
    smooth_seconds: float = float("nan")
    shortcuts: int = 0
    plan_collision_checks: int = 0
    plan_fcl_queries: int = 0
    plan_motion_checks: int = 0
    smooth_collision_checks: int = 0
    smooth_fcl_queries: int = 0
    raw_length_mm: float = float("nan")
    smoothed_length_mm: float = float("nan")
    extra: Mapping[str, float] = field(default_factory=dict)

    def figure(self, name: str) -> float | None:
        """A figure by name: a field, or one of ``extra``; None when there is none."""
        if name in self.extra:
            return float(self.extra[name])
        value = getattr(self, name, None)
        return float(value) if isinstance(value, int | float) else None


@dataclass(frozen=True)
class Plan:
    """One planned removal of ``source``'s moving part in the space named ``space``:
    ``raw`` (k, dim) and ``smoothed`` (m, dim) states from start to goal, from ``seed``.
    ``settings`` are the settings it was planned with, as a JSON-ready record; ``graph``
    what the planner grew (kept in memory only; None for a plan read from a file)."""

    source: AssemblySource
    space: str
    seed: int
    raw: Array
    smoothed: Array
    stats: PlanStats = field(default_factory=PlanStats)
    settings: Mapping[str, Any] = field(default_factory=dict)
    graph: PlannerGraph | None = field(default=None, compare=False, repr=False)

    @property
    def start(self) -> Array:
        """The first state, (dim,)."""
        return np.asarray(self.smoothed[0])

    @property
    def goal(self) -> Array:
        """The last state, (dim,)."""
        return np.asarray(self.smoothed[-1])

    @property
    def clearance(self) -> float | None:
        """mm of clearance the plan keeps, as its settings record it (None if unknown)."""
        collision = self.settings.get("collision")
        if not isinstance(collision, Mapping):
            return None
        value = collision.get("clearance", collision.get("fine_margin"))
        return float(value) if isinstance(value, int | float) and not isinstance(value, bool) else None


__all__ = ["Plan", "PlanStats"]
