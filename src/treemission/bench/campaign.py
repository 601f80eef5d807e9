"""Which runs a benchmark makes: planners x seeds (x the values of a swept parameter).

Runs are listed seed by seed, every planner of a seed next to the others, so whatever
drift the machine has (load, heat) falls on every planner alike. Times in s, lengths in mm.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..errors import InputError
from ..limits import MAX_BUDGET_S, MAX_SEEDS
from ..model.source import AssemblySource
from ..planning import DEFAULT_PLANNER, make_planner, planner_traits
from .rows import BenchJob

OMPL_BEST_RANGE = 100.0
"""mm: OMPL RRTConnect's range that planned the built-in SM-465 fastest on the project's
checker (``benchmarks/tune_ompl_range.py``: ranges 10 to 150 and the default, 10 seeds;
80 and 100 were best, 0.52 and 0.51 s median), as in ``--planner
ompl-rrt-connect:range=100``. Its default is 0.2 times the space's largest extent (268 mm
here)."""


@dataclass(frozen=True)
class BenchSettings:
    """``seeds`` (runs 1..seeds per planner), ``budget`` (s of planning time a run may
    take), ``verify`` (replay every smoothed path in MuJoCo), ``iterations`` (a planner's
    iterations at most; None: the budget alone) and ``planners``: planner specs of
    :data:`treemission.planning.PLANNERS` (``"name"`` or ``"name:key=value,..."``), each
    once. Every spec is made into its planner here, so an unknown planner, a bad option
    or a missing optional extra is an :class:`InputError` before any run."""

    seeds: int = 100
    budget: float = 30.0
    verify: bool = True
    iterations: int | None = None
    planners: tuple[str, ...] = (DEFAULT_PLANNER,)

    def __post_init__(self) -> None:
        if self.iterations is not None and self.iterations < 1:
            raise InputError(f"a search needs at least 1 iteration, got {self.iterations}")
        if not 1 <= self.seeds <= MAX_SEEDS:
            raise InputError(f"a benchmark runs 1 to {MAX_SEEDS} seeds, not {self.seeds}")
        if not 0 < self.budget <= MAX_BUDGET_S:
            raise InputError(f"the time budget must be a positive number of seconds, at most {MAX_BUDGET_S:g}, "
                             f"got {self.budget}")
        if not self.planners:
            raise InputError("a benchmark needs at least one planner")
        labels = [spec.strip() for spec in self.planners]
        twice = sorted({label for label in labels if labels.count(label) > 1})
        if twice:
            raise InputError(f"planner {twice[0]!r} is given twice; give each once")
        for spec in self.planners:
            make_planner(spec)

    def ordered_planners(self) -> tuple[str, ...]:
        """The planner specs in the order runs use them: treemission's own planners first
        (the first of them is the reference the summary's ratios divide by), then the
        peers' (e.g. OMPL's), each group in the order given."""
        ours = [spec for spec in self.planners if planner_traits(make_planner(spec)).library == "treemission"]
        return (*ours, *(spec for spec in self.planners if spec not in ours))


@dataclass(frozen=True)
class Variant:
    """One problem a benchmark runs: its source, collision resolution (mm) and, in a
    sweep, the swept parameter's name and value."""

    source: AssemblySource
    resolution: float
    sweep: tuple[str, str] | tuple[()] = ()


def bench_jobs(variants: Sequence[Variant], settings: BenchSettings) -> list[BenchJob]:
    """Every run, variant by variant, seed by seed, planner by planner (in
    :meth:`BenchSettings.ordered_planners`)."""
    planners = settings.ordered_planners()
    return [BenchJob(v.source, planner, seed, settings.budget, v.resolution, settings.verify, v.sweep,
                     settings.iterations)
            for v in variants for seed in range(1, settings.seeds + 1) for planner in planners]


def parse_sweep(text: str) -> tuple[str, tuple[str, ...]]:
    """``"bearing_radius=40,34,30"`` -> ``("bearing_radius", ("40", "34", "30"))``."""
    name, sep, values = text.partition("=")
    items = tuple(v.strip() for v in values.split(","))
    if not sep or not name.strip() or not all(items):
        raise InputError(f"a sweep is NAME=V1,V2,... (e.g. bearing_radius=40,34,30), got {text!r}")
    if len(set(items)) != len(items):
        raise InputError(f"a sweep lists each value once, got {text!r}")
    return name.strip(), items


def sweep_sources(base: AssemblySource, name: str, values: Sequence[str]) -> list[tuple[AssemblySource, str]]:
    """The built-in assembly ``base`` with parameter ``name`` set to each value in turn."""
    if base.builtin is None:
        raise InputError("a sweep varies a parameter of a built-in assembly; a problem file has none")
    if any(k == name for k, _ in base.settings):
        raise InputError(f"{name} is both swept and set; give it once")
    return [(AssemblySource(builtin=base.builtin, settings=tuple(sorted((*base.settings, (name, v))))), v)
            for v in values]


__all__ = ["OMPL_BEST_RANGE", "BenchSettings", "Variant", "bench_jobs", "parse_sweep", "sweep_sources"]
