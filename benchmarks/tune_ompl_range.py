"""Pick OMPL's best RRTConnect range on the built-in SM-465, honestly.

Runs OMPL's RRTConnect + path simplifier (the planner ``ompl-rrt-connect``) over a list of ranges
(mm of the SE3 metric, travel + reach x turn; "default" is OMPL's own, a fifth of the
space's maximum extent) for seeds 1..N each, and prints per range: how many runs found
a path, the median planning time (s) over all runs (a failed run counts with the time
it used, at least the budget, so failures push the median up rather than drop out), the
median smoothing time (s) and smoothed length (mm) over the successful runs, and with
``--verify`` how many smoothed paths MuJoCo certified.

    uv run python benchmarks/tune_ompl_range.py --seeds 10
    uv run python benchmarks/tune_ompl_range.py --seeds 5 --checker fcl --verify --ranges default,60
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time

from treemission.bench.rows import BenchJob, BenchRow
from treemission.bench.worker import BenchWorker
from treemission.model.source import AssemblySource

DEFAULT_RANGES = "10,20,30,40,60,80,100,150,default"


def _ranges(text: str) -> list[str]:
    return [word.strip() if word.strip() == "default" else f"{float(word):g}" for word in text.split(",")]


def _median(values: list[float]) -> float:
    return statistics.median(values) if values else math.nan


def _line(label: str, rows: list[BenchRow], verify: bool) -> str:
    ok = [r for r in rows if r.success]
    text = (f"{label:>14}  {len(ok):>3}/{len(rows):<3}  {_median([r.plan_seconds for r in rows]):>9.3f}  "
            f"{_median([r.smooth_seconds for r in ok]):>9.3f}  {_median([r.smoothed_length_mm for r in ok]):>9.1f}")
    if verify:
        text += f"  {sum(r.certified for r in rows):>3}/{len(rows):<3}"
    return text


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10, help="seeds 1..N per range (default 10)")
    parser.add_argument("--budget", type=float, default=30.0, help="planning time budget per run, s (default 30)")
    parser.add_argument("--ranges", default=DEFAULT_RANGES,
                        help=f"comma-separated ranges, mm (default {DEFAULT_RANGES})")
    parser.add_argument("--checker", choices=("own", "fcl"), default="own", help="validity check (default own)")
    parser.add_argument("--verify", action="store_true", help="replay each smoothed path in MuJoCo")
    parser.add_argument("--treemission", action="store_true", help="add treemission's own planner as a last line")
    args = parser.parse_args(argv)
    source = AssemblySource(builtin="sm465")
    worker = BenchWorker()
    resolution = worker.world(source).assembly.resolution
    specs = [(r, f"ompl-rrt-connect:checker={args.checker},range={r}") for r in _ranges(args.ranges)]
    if args.treemission:
        specs.append(("rrt-connect", "rrt-connect"))
    header = f"{'range mm':>14}  {'found':>7}  {'plan s':>9}  {'smooth s':>9}  {'length mm':>9}"
    if args.verify:
        header += "  certified"
    print(f"SM-465, OMPL RRTConnect ({args.checker} checker), seeds 1..{args.seeds}, budget {args.budget:g} s, "
          f"resolution {resolution:g} mm; medians")
    print(header, flush=True)
    t0 = time.perf_counter()
    for label, spec in specs:
        rows = [worker.run(BenchJob(source, spec, seed, budget=args.budget, resolution=resolution,
                                    verify=args.verify)) for seed in range(1, args.seeds + 1)]
        print(_line(label, rows, args.verify), flush=True)
    print(f"({time.perf_counter() - t0:.0f} s in all)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
