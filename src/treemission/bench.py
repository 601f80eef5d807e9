"""Benchmark of the planner over many seeds: prints figures, asserts nothing.

Run as ``treemission bench``. Times are wall-clock on this machine and noisy on a
shared one: quote medians, and compare variants only within one run.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .assembly.record import Assembly
from .assembly.source import AssemblySource
from .collision import AssemblyChecker
from .errors import PlanningFailedError
from .pipeline import PlanSettings, plan_removal
from .space import space_for


@dataclass(frozen=True)
class BenchRow:
    """One seed's figures (times in s, lengths in mm)."""

    seed: int
    success: bool
    plan_seconds: float
    smooth_seconds: float
    checks: int
    fcl_queries: int
    smoothed_length: float
    verify_seconds: float = float("nan")
    verify_frames: int = 0
    penetrating_contacts: int = 0
    min_clearance: float = float("nan")


def run_bench(assembly: Assembly, source: AssemblySource, seeds: range, settings: PlanSettings | None = None,
              report: Callable[[BenchRow], None] | None = None, verify: bool = False) -> list[BenchRow]:
    """Plan ``assembly`` once per seed, reusing one collision checker; with ``verify``,
    also replay each smoothed path in MuJoCo (one model for all seeds)."""
    settings = settings or PlanSettings()
    space = space_for(assembly)
    checker = AssemblyChecker(assembly, space, settings.collision)
    model = None
    if verify:
        from .assembly.decompose import decomposition_error
        from .mjcf import build_model

        model = build_model(assembly)
        error = decomposition_error(assembly)
    rows = []
    for seed in seeds:
        t0 = time.perf_counter()
        try:
            path = plan_removal(assembly, space, seed, source, settings, checker=checker).path
            s = path.stats
            row = BenchRow(seed, True, s["plan_seconds"], s["smooth_seconds"], s["plan_collision_checks"],
                           s["plan_fcl_queries"], s["smoothed_length_mm"])
        except PlanningFailedError:
            row = BenchRow(seed, False, time.perf_counter() - t0, 0.0, 0, 0, float("nan"))
        if verify and row.success:
            from dataclasses import replace

            from .verify import verify_path

            t1 = time.perf_counter()
            rep = verify_path(path, space, model=model, decomposition_error_mm=error)
            row = replace(row, verify_seconds=time.perf_counter() - t1, verify_frames=rep.frames,
                          penetrating_contacts=rep.penetrating_contacts, min_clearance=rep.min_clearance)
        rows.append(row)
        if report:
            report(row)
    return rows


def summary(rows: list[BenchRow]) -> str:
    """Success rate, medians and 90th percentiles as text."""
    ok = [r for r in rows if r.success]
    lines = [f"success {len(ok)}/{len(rows)}"]
    if ok:
        def stat(name: str, values: list[float], unit: str, scale: float = 1.0) -> str:
            v = np.asarray(values) * scale
            return f"{name}: median {np.median(v):.1f} {unit}, p90 {np.percentile(v, 90):.1f} {unit}"

        lines += [
            stat("plan time", [r.plan_seconds for r in ok], "ms", 1e3),
            stat("smoothing time", [r.smooth_seconds for r in ok], "ms", 1e3),
            stat("collision checks (planning)", [r.checks for r in ok], ""),
            stat("FCL queries (planning)", [r.fcl_queries for r in ok], ""),
            stat("smoothed path length", [r.smoothed_length for r in ok], "mm"),
        ]
        checked = [r for r in ok if r.verify_frames]
        if checked:
            fps = [r.verify_frames / r.verify_seconds for r in checked]
            lines += [
                stat("MuJoCo verification time", [r.verify_seconds for r in checked], "ms", 1e3),
                stat("MuJoCo replay speed", fps, "frames/s"),
                f"MuJoCo: {sum(r.penetrating_contacts for r in checked)} penetrating contacts over "
                f"{len(checked)} paths; min clearance {min(r.min_clearance for r in checked):.2f} mm "
                f"(median of per-path minima {np.median([r.min_clearance for r in checked]):.2f} mm)",
            ]
    return "\n".join(lines)
