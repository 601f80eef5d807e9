"""Which runs a benchmark makes: planners x seeds (x the values of a swept parameter).

Runs are listed seed by seed, every planner of a seed next to the others, so whatever
drift the machine has (load, heat) falls on every planner alike. Times in s, lengths in mm.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..errors import InputError
from ..model.source import AssemblySource
from .rows import BenchJob, PlannerSpec

PEERS = ("ompl",)
"""Peer planners a benchmark can hold treemission against."""

OMPL_BEST_RANGE = 100.0
"""mm: OMPL RRTConnect's range that planned the built-in SM-465 fastest on the project's
checker (``benchmarks/tune_ompl_range.py``: ranges 10 to 150 and the default, 10 seeds;
80 and 100 were best, 0.52 and 0.51 s median). Its default is 0.2 times the space's
largest extent (268 mm here)."""


@dataclass(frozen=True)
class BenchSettings:
    """``seeds`` (runs 1..seeds per planner), ``budget`` (s of planning time a run may
    take), ``verify`` (replay every smoothed path in MuJoCo), ``peers`` (e.g.
    ``("ompl",)``), ``iterations`` (treemission's RRT-Connect iterations at most; None:
    the budget alone), ``ompl_ranges`` (None: OMPL's default) and ``ompl_checkers``
    (``"own"``: the project's certified checks; ``"fcl"``: plain FCL with discrete
    motion checks)."""

    seeds: int = 100
    budget: float = 30.0
    verify: bool = True
    iterations: int | None = None
    peers: tuple[str, ...] = ()
    ompl_ranges: tuple[float | None, ...] = (None, OMPL_BEST_RANGE)
    ompl_checkers: tuple[str, ...] = ("own", "fcl")

    def __post_init__(self) -> None:
        if self.iterations is not None and self.iterations < 1:
            raise InputError(f"a search needs at least 1 iteration, got {self.iterations}")
        if self.seeds < 1:
            raise InputError(f"a benchmark needs at least 1 seed, got {self.seeds}")
        if not 0 < self.budget < float("inf"):
            raise InputError(f"the time budget must be a positive number of seconds, got {self.budget}")
        unknown = [p for p in self.peers if p not in PEERS]
        if unknown:
            raise InputError(f"unknown peer planner {unknown[0]!r}; peers: {', '.join(PEERS)}")
        if any(r is not None and not r > 0 for r in self.ompl_ranges):
            raise InputError(f"OMPL ranges must be above 0 mm, got {self.ompl_ranges}")
        if any(c not in ("own", "fcl") for c in self.ompl_checkers):
            raise InputError(f"OMPL checkers are 'own' and 'fcl', got {self.ompl_checkers}")

    def planners(self) -> tuple[PlannerSpec, ...]:
        """treemission first, then every peer configuration."""
        specs = [PlannerSpec()]
        if "ompl" in self.peers:
            specs += [PlannerSpec("ompl", checker, reach) for checker in self.ompl_checkers
                      for reach in self.ompl_ranges]
        return tuple(specs)


@dataclass(frozen=True)
class Variant:
    """One problem a benchmark runs: its source, collision resolution (mm) and, in a
    sweep, the swept parameter's name and value."""

    source: AssemblySource
    resolution: float
    sweep: tuple[str, str] | tuple[()] = ()


def bench_jobs(variants: Sequence[Variant], settings: BenchSettings) -> list[BenchJob]:
    """Every run, variant by variant, seed by seed, planner by planner."""
    return [BenchJob(v.source, planner, seed, settings.budget, v.resolution, settings.verify, v.sweep,
                     settings.iterations)
            for v in variants for seed in range(1, settings.seeds + 1) for planner in settings.planners()]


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


__all__ = ["OMPL_BEST_RANGE", "PEERS", "BenchSettings", "Variant", "bench_jobs", "parse_sweep", "sweep_sources"]
