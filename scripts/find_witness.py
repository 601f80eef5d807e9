"""Find a witness path where a hand-made one is hard to write: OMPL's RRTConnect between
via states under scripts/witness.py's zero-clearance check (FCL plus containment), each
found segment checked densely and planned again finer where it fails, then random
shortcuts that keep the dense check. Prints the states (world frame) to paste into
scripts/write_problems.py.

    uv run python scripts/find_witness.py maze [--seed 1] [--budget 120] [--folder problems]

The via states: the maze's one passage is a chain of straight runs of cells; for each run
the robot lies along it, its short arm pointing one of four ways across, centred in the
run's cells. Between two runs OMPL plans the turn at the corner cell (the four ways are
tried in turn until one connects).
"""

from __future__ import annotations

import argparse
import itertools
import math
import sys
import time
from pathlib import Path

import numpy as np

if __package__ in (None, ""):  # run as a script: the repository root on the path, for ``scripts``
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from scripts import witness
from scripts import write_problems as wp

from treemission.geometry import rotations


def _read(s: object) -> np.ndarray:
    r = s.rotation()  # type: ignore[attr-defined]
    return np.array([s.getX(), s.getY(), s.getZ(), r.w, r.x, r.y, r.z])  # type: ignore[attr-defined]


def plan(world: witness.World, a: np.ndarray, b: np.ndarray, seed: int, budget: float,
         step: float) -> list[np.ndarray] | None:
    """RRTConnect from a to b (world states) with the full check, motions checked at steps
    of at most ``step`` of any point's travel; the raw path's states, or None."""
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
    si.setStateValidityChecker(lambda s: not world.collides(_read(s)))
    diagonal = float(np.linalg.norm(world.upper - world.lower))
    si.setStateValidityCheckingResolution(step / (diagonal + math.pi * world.reach))
    si.setup()
    setup = og.SimpleSetup(si)
    sa, sb = si.allocState(), si.allocState()
    for state, q in ((sa, a), (sb, b)):
        state.setXYZ(*(float(v) for v in q[:3]))
        r = state.rotation()
        r.w, r.x, r.y, r.z = (float(v) for v in q[3:])
    setup.setStartAndGoalStates(sa, sb)
    setup.setPlanner(og.RRTConnect(si))
    setup.setup()
    if setup.solve(float(budget)).getStatus() != ob.PlannerStatus.EXACT_SOLUTION:
        return None
    p = setup.getSolutionPath()
    return [_read(p.getState(i)) for i in range(p.getStateCount())]


def dense_free(world: witness.World, a: np.ndarray, b: np.ndarray) -> bool:
    return not any(world.collides(s) for s in world.motion(a, b))


def repaired(world: witness.World, path: list[np.ndarray], seed: int, budget: float) -> list[np.ndarray] | None:
    """``path`` with each segment that fails the dense check planned again at the dense
    check's own step."""
    out = [path[0]]
    for a, b in itertools.pairwise(path):
        if dense_free(world, a, b):
            out.append(b)
            continue
        part = plan(world, a, b, seed, budget, world.step)
        if part is None:
            return None
        fixed = repaired(world, part, seed + 1, budget) if len(part) > 2 else None
        if fixed is None:
            return None
        out += fixed[1:]
    return out


def shortcut(world: witness.World, path: list[np.ndarray], rng: np.random.Generator, tries: int) -> list[np.ndarray]:
    """Random shortcuts: join two states of the path straight when the dense check
    allows, dropping the states between."""
    path = list(path)
    for _ in range(tries):
        if len(path) < 3:
            break
        i, j = sorted(rng.choice(len(path), size=2, replace=False))
        if j - i < 2:
            continue
        if dense_free(world, path[i], path[j]):
            path = path[: i + 1] + path[j:]
    return path


def maze_vias() -> list[list[np.ndarray]]:
    """For each straight run of the maze's passage, four world states (one per way the
    short arm points across) lying along the run, centred in its cells."""
    problem = wp.maze()
    out = []
    for run in wp.maze_runs():
        along = (run[1] - run[0]).astype(np.float64)
        centre = np.mean([wp.maze_cell(tuple(c)) for c in run], axis=0)
        options = []
        for k in range(3):
            if along[k] != 0:
                continue
            for sign in (1.0, -1.0):
                across = np.zeros(3)
                across[k] = sign
                turn = wp.lying(along, across)
                position = wp.centred(problem.robot_blocks, turn, centre)
                options.append(wp.world_state(np.concatenate([position, rotations.from_matrix(turn)])))
        out.append(options)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("name", choices=["maze"])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--budget", type=float, default=120.0, help="s per segment (default 120)")
    parser.add_argument("--folder", default="problems")
    args = parser.parse_args(argv)
    world = witness.World(Path(args.folder) / args.name / f"{args.name}.cfg")
    vias = maze_vias()
    current = world.start
    path = [current]
    t0 = time.perf_counter()
    problem = wp.maze()
    last = wp.maze_runs()[-1]
    along = last[-1] - last[-2]
    ends = [(world.goal, wp.MAZE_GOAL_ACROSS)]
    for k in range(3):
        for sign in (1, -1):
            across = tuple(int(sign * (i == k)) for i in range(3))
            if along[k] == 0 and across != tuple(wp.MAZE_GOAL_ACROSS):
                goal = wp.maze_end(problem.robot_blocks, True, across).world().state()
                ends.append((goal, across))
    goals = {id(g): a for g, a in ends}
    for k, options in enumerate([*vias[1:], [g for g, _ in ends]], start=1):
        options = sorted(options, key=lambda s: -world.clearance(s))
        for option in options:
            if world.collides(option):
                continue
            part = plan(world, current, option, args.seed + k, args.budget, 4 * world.step)
            part = repaired(world, part, args.seed + k, args.budget) if part is not None else None
            if part is not None:
                path += part[1:]
                current = option
                print(f"segment {k}: {len(part)} states ({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
                if id(option) in goals and goals[id(option)] != tuple(wp.MAZE_GOAL_ACROSS):
                    print(f"the goal reached points the short arm {goals[id(option)]}: set MAZE_GOAL_ACROSS to it",
                          file=sys.stderr)
                break
        else:
            print(f"segment {k}: no way found", file=sys.stderr)
            return 1
    path = shortcut(world, path, np.random.default_rng(args.seed), 400)
    hit = world.first_collision(np.array(path))
    print(f"{len(path)} states; dense check: {'free' if hit is None else hit}", file=sys.stderr)
    for s in path:
        print("    (" + ", ".join(wp.num(v) for v in s) + "),")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
