"""OMPL's RRTConnect with plain python-fcl checks on the six problems of problems/ that
scripts/write_problems.py writes (OMPL.app's Easy, cubicles, Twistycool, alpha-1.5,
Home and Abstract in kind).

    uv run python benchmarks/ompl_analogs.py [--seeds N] [--budget S] [NAME ...]

Per run, as a user of OMPL with python-fcl would set it up: OMPL's SE3StateSpace with
the .cfg's volume as its bounds and its default weights; a state is valid when
``fcl.collide`` finds no triangle of the robot touching one of the environment (no
containment test); OMPL's DiscreteMotionValidator at a state validity checking
resolution f = D / (50 (D + pi r)), D the volume's diagonal and r the robot's reach
from its frame's origin: OMPL checks a motion at the largest of its position part's
count (steps of f D) and its rotation part's (turns of f pi), so no point of the robot
moves more than D / 50 between two checked states. RRTConnect with its default range,
``SimpleSetup.simplifySolution()`` after a solution. Seeds 1..N (OMPL's RNG.setSeed).

Printed per problem: how many runs found a path, the median planning time over all runs
(a failed run counts with the budget it used), the median simplification time, and how
many returned (simplified) paths collide on scripts/witness.py's dense zero-clearance
check (FCL at steps of the robot's smallest feature / 20 plus the containment test).
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # for ``scripts``
from scripts import witness, write_problems  # noqa: E402  (scripts/witness.py, scripts/write_problems.py)

CHECKS_APART = 50
"""No point of the robot moves more than the volume's diagonal over this between OMPL's
checked states."""


def _state(s: object) -> np.ndarray:
    r = s.rotation()  # type: ignore[attr-defined]
    return np.array([s.getX(), s.getY(), s.getZ(), r.w, r.x, r.y, r.z])  # type: ignore[attr-defined]


@dataclass
class Run:
    """One OMPL run: found or not, wall and CPU seconds of the solve, state checks made,
    and for a found one the simplification's seconds and the simplified path (k, 7)."""

    found: bool
    seconds: float
    cpu: float
    checks: int
    simplify: float = math.nan
    path: np.ndarray | None = None


def run(world: witness.World, seed: int, budget: float) -> Run:
    """One OMPL run on ``world`` with OMPL's seed ``seed``."""
    import ompl.base as ob
    import ompl.geometric as og
    import ompl.util as ou

    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(seed)
    space = ob.SE3StateSpace()
    bounds = ob.RealVectorBounds(3)
    for i in range(3):
        bounds.setLow(i, float(world.lower[i]))
        bounds.setHigh(i, float(world.upper[i]))
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: not world.touches(_state(s)))
    diagonal = float(np.linalg.norm(world.upper - world.lower))
    si.setStateValidityCheckingResolution(diagonal / (CHECKS_APART * (diagonal + math.pi * world.reach)))
    si.setup()
    setup = og.SimpleSetup(si)
    start, goal = si.allocState(), si.allocState()
    for state, q in ((start, world.start), (goal, world.goal)):
        state.setXYZ(*(float(v) for v in q[:3]))
        r = state.rotation()
        r.w, r.x, r.y, r.z = (float(v) for v in q[3:])
    setup.setStartAndGoalStates(start, goal)
    setup.setPlanner(og.RRTConnect(si))
    setup.setup()
    before = world.touch_checks
    t0, c0 = time.perf_counter(), time.process_time()
    status = setup.solve(float(budget))
    out = Run(status.getStatus() == ob.PlannerStatus.EXACT_SOLUTION, time.perf_counter() - t0,
              time.process_time() - c0, world.touch_checks - before)
    if out.found:
        t1 = time.perf_counter()
        setup.simplifySolution()
        out.simplify = time.perf_counter() - t1
        p = setup.getSolutionPath()
        out.path = np.array([_state(p.getState(i)) for i in range(p.getStateCount())])
    return out


def _median(values: list[float]) -> float:
    return statistics.median(values) if values else math.nan


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", default=list(write_problems.NAMES))
    parser.add_argument("--seeds", type=int, default=10, help="seeds 1..N per problem (default 10)")
    parser.add_argument("--budget", type=float, default=30.0, help="planning time budget per run, s (default 30)")
    parser.add_argument("--folder", default=str(ROOT / "problems"))
    parser.add_argument("-v", "--verbose", action="store_true", help="a line per run too")
    args = parser.parse_args(argv)
    print(f"OMPL RRTConnect + plain python-fcl, seeds 1..{args.seeds}, budget {args.budget:g} s; medians over all "
          f"runs (a failed run counts with its budget) except simplify and states (found runs)")
    print(f"{'problem':>9}  {'found':>6}  {'plan s':>7}  {'cpu s':>7}  {'checks':>8}  {'simplify s':>10}  "
          f"{'states':>6}  {'dense hits (touch, inside)':>26}")
    t0 = time.perf_counter()
    for name in args.names:
        world = witness.World(Path(args.folder) / name / f"{name}.cfg")
        runs, touch, inside = [], 0, 0
        for seed in range(1, args.seeds + 1):
            r = run(world, seed, args.budget)
            runs.append(r)
            hit = world.first_collision(r.path) if r.path is not None else None
            if hit is not None:
                touch += world.touches(hit[1])
                inside += not world.touches(hit[1])
            if args.verbose:
                print(f"  {name} seed {seed}: found {r.found}, {r.seconds:.2f} s, {r.checks} checks, "
                      f"dense hit {'-' if r.path is None else hit is not None}", flush=True)
        ok = [r for r in runs if r.found]
        states = _median([float(len(r.path)) for r in ok if r.path is not None])
        print(f"{name:>9}  {len(ok):>2}/{len(runs):<3}  {_median([r.seconds for r in runs]):>7.2f}  "
              f"{_median([r.cpu for r in runs]):>7.2f}  {_median([float(r.checks) for r in runs]):>8.0f}  "
              f"{_median([r.simplify for r in ok]):>10.2f}  {states:>6.1f}  "
              f"{touch + inside:>8}/{len(ok):<3} ({touch}, {inside})", flush=True)
    print(f"({time.perf_counter() - t0:.0f} s in all)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
