"""The runs of ``treemission bench`` on the six problems scripts/write_problems.py writes
(OMPL.app's Easy, cubicles, Twistycool, alpha-1.5, Home and Abstract in kind), each
path replayed on scripts/witness.py's dense zero-clearance check; and how long each
planner's collision checker takes to build.

    uv run python benchmarks/ompl_analogs.py [--seeds N] [--budget S] [-v] [NAME ...]

A run here is the bench's run of the same planner spec and seed (the bench worker's own
problem view, settings and planner; no MuJoCo replay), so its path is the bench's path
(up to a run that ends on its time budget, which depends on the machine). The dense
check shares nothing with treemission's checker but python-fcl's triangle test: FCL at
steps of the robot's thinnest block side over 20, and no vertex of either solid inside
a closed box of the other. Printed per problem and planner: solved runs, paths that
collide on the dense check (touching triangles, or one solid inside the other), and the
build time of the checker the planner plans on: treemission's certified
``AssemblyChecker`` (BVHs, closed solids, containment grids; its first query included,
which builds what it builds lazily) or, for ``ompl-rrt-connect:checker=fcl``, the plain
python-fcl ``PlainFclChecker``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # for ``scripts``
from scripts import witness, write_problems  # noqa: E402  (scripts/witness.py, scripts/write_problems.py)

from treemission.assemblies.source import problem_source  # noqa: E402
from treemission.bench.rows import BenchJob  # noqa: E402
from treemission.bench.worker import BenchWorker, plan_settings  # noqa: E402
from treemission.collision import AssemblyChecker  # noqa: E402
from treemission.collision.plain import PlainFclChecker  # noqa: E402
from treemission.errors import PlanningFailedError  # noqa: E402
from treemission.planning import make_planner, planner_traits  # noqa: E402
from treemission.workflow import load_problem, plan  # noqa: E402

PLANNERS = ("rrt-connect", "ompl-rrt-connect:checker=fcl")
"""The bench's planners, as ``treemission bench --planner`` names them."""


def build_seconds(cfg: Path) -> dict[str, float]:
    """Seconds to build each planner's checker on a freshly read problem (median of 3)."""
    out: dict[str, list[float]] = {p: [] for p in PLANNERS}
    for _ in range(3):
        problem = load_problem(problem_source(cfg))
        settings = problem.collision_settings()
        start = np.array([*problem.assembly.start.position, *problem.assembly.start.quat])
        t0 = time.perf_counter()
        checker = AssemblyChecker(problem.assembly, problem.space, settings)
        checker.is_valid(start)
        out[PLANNERS[0]].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        plain = PlainFclChecker(problem.assembly, problem.space, settings.resolution)
        plain.is_valid(start)
        out[PLANNERS[1]].append(time.perf_counter() - t0)
    return {p: float(np.median(v)) for p, v in out.items()}


def bench_path(worker: BenchWorker, job: BenchJob) -> np.ndarray | None:
    """The smoothed path (k, 7) of the bench's run ``job`` (no MuJoCo replay), or None."""
    world = worker.world(job.source)
    traits = planner_traits(make_planner(job.planner))
    problem = world.problem_for(traits.space, job.seed, job.resolution)
    try:
        planned = plan(problem, job.seed, plan_settings(problem, job, traits.simplifies))
    except PlanningFailedError:
        return None
    return np.asarray(planned.smoothed, dtype=np.float64)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", default=list(write_problems.NAMES))
    parser.add_argument("--seeds", type=int, default=10, help="seeds 1..N per problem (default 10)")
    parser.add_argument("--budget", type=float, default=30.0, help="planning time budget per run, s (default 30)")
    parser.add_argument("--folder", default=str(ROOT / "problems"))
    parser.add_argument("-v", "--verbose", action="store_true", help="a line per run too")
    args = parser.parse_args(argv)
    print(f"treemission bench runs, seeds 1..{args.seeds}, budget {args.budget:g} s, replayed on "
          f"scripts/witness.py's dense zero-clearance check")
    print(f"{'problem':>9}  {'planner':<29}  {'solved':>6}  {'dense hits (touch, inside)':>26}  "
          f"{'checker build s':>15}")
    t0 = time.perf_counter()
    for name in args.names:
        cfg = Path(args.folder) / name / f"{name}.cfg"
        dense = witness.World(cfg)
        built = build_seconds(cfg)
        worker = BenchWorker()
        source = problem_source(cfg)
        resolution = worker.world(source).assembly.default_resolution
        for spec in PLANNERS:
            solved, touch, inside = 0, 0, 0
            for seed in range(1, args.seeds + 1):
                job = BenchJob(source, spec, seed, args.budget, resolution, verify=False)
                path = bench_path(worker, job)
                hit = dense.first_collision(path) if path is not None else None
                solved += path is not None
                if hit is not None:
                    touched = dense.touches(hit[1])
                    touch += touched
                    inside += not touched
                if args.verbose:
                    print(f"  {name} {spec} seed {seed}: "
                          + ("no path" if path is None else f"{len(path)} states, dense hit "
                             + ("none" if hit is None else f"on segment {hit[0]}")), flush=True)
            print(f"{name:>9}  {spec:<29}  {solved:>2}/{args.seeds:<3}  {touch + inside:>8}/{solved:<3} "
                  f"({touch}, {inside}){'':>8}  {built[spec]:>15.3f}", flush=True)
    print(f"({time.perf_counter() - t0:.0f} s in all)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
