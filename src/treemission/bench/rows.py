"""What one benchmark run is (a :class:`BenchJob`) and what it measured (a :class:`BenchRow`).

Both are plain frozen data that pickle, so a run can be sent to another process or to a
Dask worker and its row sent back. Times in s, lengths in mm, angles in degrees.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields
from typing import Any

from ..errors import InputError
from ..model.source import AssemblySource
from ..planning import DEFAULT_PLANNER


@dataclass(frozen=True)
class BenchJob:
    """One run: plan ``source`` with the planner ``planner`` names (a spec of
    :data:`treemission.planning.PLANNERS`, ``"name"`` or ``"name:key=value,..."``, also
    the run's label) from ``seed``, within ``budget`` s of planning time, and
    (``verify``) replay the smoothed path in MuJoCo.

    ``resolution`` (mm) is the collision resolution of the project's checker (and for a
    planner on plain FCL the most any point moves between two of its checks).
    ``sweep`` names the swept parameter and its value (``("bearing_radius", "26")``), or
    is empty. ``iterations`` caps the planner's iterations, its own unit of work (None:
    the time budget alone ends a search).
    """

    source: AssemblySource
    planner: str = DEFAULT_PLANNER
    seed: int = 1
    budget: float = 30.0
    resolution: float = 5.0
    verify: bool = True
    sweep: tuple[str, str] | tuple[()] = ()
    iterations: int | None = None

    @property
    def label(self) -> str:
        """The planner's label in rows and reports: its spec as given."""
        return self.planner.strip()


@dataclass(frozen=True)
class BenchRow:
    """The figures of one run. A failed run keeps its times (the budget used) and NaN
    for what it did not produce.

    ``planner`` is the job's label (its planner spec). ``plan_seconds`` is the search's
    time; ``smooth_seconds`` the time spent shortening its path: treemission's smoothing
    and, for a planner that simplifies its own path, that simplification (its figure
    ``simplify_seconds``). Counts are the search's. ``raw_length_mm`` is the length of
    the path the planner returned (a self-simplifying planner's after its
    simplification). ``verdict`` is the MuJoCo verification's (``"verified"``,
    ``"penetration"``, ``"inconclusive"``) or ``""`` when the run did not verify
    (failed, or no --verify). ``certified`` is True only for ``"verified"``: the smoothed
    path was proven free all along. ``error`` says why a run failed: ``budget`` (time),
    ``iterations``, or ``no path`` (the planner gave up before either).
    ``figures`` are the planner's own (e.g. tree sizes), by name: one CSV column each.
    """

    planner: str
    seed: int
    success: bool
    plan_seconds: float
    smooth_seconds: float = math.nan
    pose_checks: int = 0
    motion_checks: int = 0
    fcl_queries: int = 0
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
    figures: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        clash = sorted(set(self.figures) & set(self.columns()))
        if clash:
            raise InputError(f"a planner figure may not be named like a bench column: {', '.join(clash)}")
        object.__setattr__(self, "figures", dict(self.figures))

    @property
    def certified(self) -> bool:
        """The smoothed path passed MuJoCo verification."""
        return self.verdict == "verified"

    def to_dict(self) -> dict[str, Any]:
        """Column name -> value: the fields in order, then the planner's figures (for
        CSV and JSON)."""
        out = asdict(self)
        del out["figures"]
        return {**out, **self.figures}

    def figure(self, name: str) -> float:
        """A column's value or a planner figure as a float; NaN when this row has none."""
        if name in self.figures:
            return float(self.figures[name])
        value = getattr(self, name, math.nan) if name in self.columns() else math.nan
        return float(value)

    @classmethod
    def columns(cls) -> tuple[str, ...]:
        """The fixed CSV columns: field names in order (the figures' columns follow)."""
        return tuple(f.name for f in fields(cls) if f.name != "figures")


def figure_names(rows: list[BenchRow] | tuple[BenchRow, ...]) -> list[str]:
    """The planner figures found in any of ``rows``, in order of first appearance."""
    return list(dict.fromkeys(name for row in rows for name in row.figures))


TIMING_FIELDS = ("plan_seconds", "smooth_seconds", "verify_seconds")
"""Fields that vary from run to run on one machine, as do planner figures whose names end
in ``_seconds`` (:func:`is_timing`); every other field and figure of a successful run is
fixed by the job (same seed, same row, on any executor). A run that fails on its time
budget depends on the machine's speed, so its counts do too."""


def is_timing(name: str) -> bool:
    """True for a column or figure that varies from run to run (see :data:`TIMING_FIELDS`)."""
    return name in TIMING_FIELDS or name.endswith("_seconds")


__all__ = ["TIMING_FIELDS", "BenchJob", "BenchRow", "figure_names", "is_timing"]
