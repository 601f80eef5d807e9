"""Measure script (not a CI test): how closely the driver follows planned paths.

Plans each problem from seeds 1..N (the workflow's ``plan``), drives every smoothed path
through the driven scene at each speed (the workflow's ``drive``) and prints, per run,
the largest tracking error against the driver's stated bound
(:func:`treemission.sim.mjcf.driver.tracking_bound_mm`), the deepest penetration and the
wall time; then the largest ratio of error to speed over all runs::

    uv run python benchmarks/drive_error.py [--seeds 5] [--speed 50 --speed 100 ...] [--problem FILE ...]

Without ``--problem``: the built-in SM-465 and the three example problems in ``problems/``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from treemission.assemblies.source import problem_source
from treemission.errors import PlanningFailedError
from treemission.model.source import AssemblySource
from treemission.sim.replay.dynamic import DriveSettings
from treemission.workflow import drive, load_problem, plan

ROOT = Path(__file__).parents[1]
EXAMPLES = ("problems/peg_in_hole/peg.toml", "problems/ring_on_hook/ring_on_hook.toml",
            "problems/bent_rod/bent_rod.cfg")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--speed", type=float, action="append", default=None)
    parser.add_argument("--problem", type=Path, action="append", default=None)
    args = parser.parse_args()
    speeds = args.speed or [50.0, 100.0, 300.0, 1000.0]
    sources = [AssemblySource(builtin="sm465")]
    sources += [problem_source(ROOT / p) for p in (args.problem or EXAMPLES)]
    worst = 0.0
    for source in sources:
        problem = load_problem(source)
        for seed in range(1, args.seeds + 1):
            try:
                planned = plan(problem, seed)
            except PlanningFailedError as exc:
                print(f"{problem.assembly.name} seed {seed}: no path ({exc})")
                continue
            for speed in speeds:
                report = drive(problem, planned, DriveSettings(speed=speed))
                ratio = report.max_error / speed * 1e3
                worst = max(worst, ratio)
                print(f"{problem.assembly.name:14s} seed {seed} {speed:6g} mm/s: error {report.max_error:7.3f} mm "
                      f"(bound {report.bound:.3g}, {ratio:.2f} ms of motion), final {report.final_error:.4f} mm, "
                      f"deepest {report.deepest_depth:.3f} mm, min clearance {report.min_clearance:.2f} mm, "
                      f"{report.frames} steps in {report.wall_time:.1f} s{'' if report.ok else '  NOT OK'}",
                      flush=True)
    print(f"largest error / speed over all runs: {worst:.2f} ms")


if __name__ == "__main__":
    main()
