"""What one benchmark run is (a :class:`BenchJob`) and what it measured (a :class:`BenchRow`).

Both are plain frozen data that pickle, so a run can be sent to another process or to a
Dask worker and its row sent back. Times in s, lengths in mm, angles in degrees.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import Any

from ..model.source import AssemblySource


@dataclass(frozen=True)
class PlannerSpec:
    """Which planner a run uses.

    ``name``: ``"treemission"`` (RRT-Connect + shortcutting) or ``"ompl"`` (OMPL's
    RRTConnect + its path simplifier). ``checker``: ``"own"`` (the project's certified
    ``is_valid`` / ``is_motion_valid``) or ``"fcl"`` (plain FCL mesh checks with OMPL's
    discrete motion validation; OMPL only). ``range``: OMPL's RRTConnect range in the
    metric's mm, None for OMPL's default.
    """

    name: str = "treemission"
    checker: str = "own"
    range: float | None = None

    @property
    def label(self) -> str:
        """E.g. ``treemission``, ``ompl/own/range 60``, ``ompl/fcl/default range``."""
        if self.name == "treemission":
            return "treemission" if self.checker == "own" else f"treemission/{self.checker}"
        reach = "default range" if self.range is None else f"range {self.range:g}"
        return f"{self.name}/{self.checker}/{reach}"


@dataclass(frozen=True)
class BenchJob:
    """One run: plan ``source`` with ``planner`` from ``seed``, within ``budget`` s of
    planning time, and (``verify``) replay the smoothed path in MuJoCo.

    ``resolution`` (mm) is the collision resolution of the project's checker, and for
    OMPL on plain FCL the most any point moves between two of its checks.
    ``sweep`` names the swept parameter and its value (``("bearing_radius", "26")``), or
    is empty. ``iterations`` caps treemission's RRT-Connect iterations (None: the time
    budget alone ends a search).
    """

    source: AssemblySource
    planner: PlannerSpec
    seed: int
    budget: float = 30.0
    resolution: float = 5.0
    verify: bool = True
    sweep: tuple[str, str] | tuple[()] = ()
    iterations: int | None = None


@dataclass(frozen=True)
class BenchRow:
    """The figures of one run. A failed run keeps its times (the budget used) and NaN
    for what it did not produce.

    ``verdict`` is the MuJoCo verification's (``"verified"``, ``"penetration"``,
    ``"inconclusive"``) or ``""`` when the run did not verify (failed, or no --verify).
    ``certified`` is True only for ``"verified"``: the smoothed path was proven free all
    along. ``error`` says why a run failed when it was not the budget.
    """

    planner: str
    seed: int
    success: bool
    plan_seconds: float
    smooth_seconds: float = math.nan
    pose_checks: int = 0
    motion_checks: int = 0
    fcl_queries: int = 0
    start_tree_nodes: int = 0
    goal_tree_nodes: int = 0
    raw_length_mm: float = math.nan
    smoothed_length_mm: float = math.nan
    smoothed_travel_mm: float = math.nan
    smoothed_turn_deg: float = math.nan
    smoothed_waypoints: int = 0
    min_clearance_mm: float = math.nan
    verdict: str = ""
    verify_seconds: float = math.nan
    sweep_name: str = ""
    sweep_value: str = ""
    error: str = ""

    @property
    def certified(self) -> bool:
        """The smoothed path passed MuJoCo verification."""
        return self.verdict == "verified"

    def to_dict(self) -> dict[str, Any]:
        """Field name -> value, in field order (for CSV and JSON)."""
        return asdict(self)

    @classmethod
    def columns(cls) -> tuple[str, ...]:
        """The CSV header: field names in order."""
        return tuple(f.name for f in fields(cls))


TIMING_FIELDS = ("plan_seconds", "smooth_seconds", "verify_seconds")
"""Fields that vary from run to run on one machine; every other field of a successful
run is fixed by the job (same seed, same row, on any executor). A run that fails on its
time budget depends on the machine's speed, so its counts do too."""

__all__ = ["TIMING_FIELDS", "BenchJob", "BenchRow", "PlannerSpec"]
