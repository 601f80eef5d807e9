"""How far a part with an axis gets in one vertical plane: a breadth-first search over a
lattice of its states there, with the problem's own validity check.

    uv run python benchmarks/planar_reach.py [--set bearing_radius=24] [--problem FILE]
        [--step 0.5] [--turn 0.2] [--limit 20000000]

The plane is the vertical one through the start that holds the start's axis (the x-z one
when the axis stands upright). A lattice state is (s, z, tilt): the part's frame origin
moved ``s`` mm along the axis's horizontal direction and raised to ``z`` mm, its axis
turned ``tilt`` degrees in the plane (positive turns the axis's far end down); the
offset across the plane and the axis's heading stay the start's, and the frame origin
stays in the working volume. Neighbours differ by one step in one coordinate (``--step``
mm, ``--turn`` degrees). A state is kept when the checker finds it valid (it keeps the
clearance the planner keeps); the search grows from the start until the part lies wholly
above every static part (printed with the state), or until nothing more is reachable, or
``--limit`` states were visited.

What it shows and what it does not: states alone are checked, not the motions between
them, and only in one plane; so "clear above" is evidence that a removal in the plane
exists (the planner must still find and certify one), and a search that ends without it
says only that this lattice, at this step and in this plane, holds no way out: not that
none exists. It prints the extremes the start's component reached, which say where it is held.
Needs a part with an axis (an R3xS2 problem).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from treemission.assemblies.source import problem_source
from treemission.collision.world import placed
from treemission.model.source import AssemblySource
from treemission.workflow import load_problem
from treemission.workflow.problem import Problem

NEIGHBOURS = ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))


@dataclass(frozen=True)
class Reach:
    """What the search reached: ``visited`` states; the ranges of ``s`` (mm), ``z`` (mm)
    and ``tilt`` (degrees) among them; ``clear``: the first state (dim,) at which the part
    lay above every static part, None if none; ``exhausted``: nothing more was reachable."""

    visited: int
    s: tuple[float, float]
    z: tuple[float, float]
    tilt: tuple[float, float]
    clear: np.ndarray | None
    exhausted: bool


def planar_reach(problem: Problem, step: float = 0.5, turn: float = 0.2, tilts: tuple[float, float] = (-20.0, 90.0),
                 limit: int = 20_000_000, progress: Callable[[int, dict[str, list[float]]], None] | None = None
                 ) -> Reach:
    """Breadth-first over the lattice of the module docstring (``step`` mm, ``turn``
    degrees, tilts in ``tilts`` degrees, at most ``limit`` states). Raises ValueError for
    a part with no axis."""
    space, assembly = problem.space, problem.assembly
    if space.name != "R3xS2":
        raise ValueError(f"needs a part with an axis (an R3xS2 problem), not {space.name}")
    checker = problem.checker(problem.collision_settings())
    start = space.from_placement(assembly.start)
    axis = start[3:6] / np.linalg.norm(start[3:6])
    heading = np.array([axis[0], axis[1], 0.0])
    # An upright axis fixes no plane: the x-z one through the start is taken.
    heading = np.array([1.0, 0.0, 0.0]) if np.linalg.norm(heading) < 1e-6 else heading / np.linalg.norm(heading)
    base_tilt = math.atan2(-axis[2], math.hypot(axis[0], axis[1]))
    top = max(float(placed(part.collision, part.placement).bounds[1][2]) for part in assembly.static)
    vertices = np.asarray(assembly.moving.collision.vertices)
    lower, upper = np.asarray(space.settings.lower), np.asarray(space.settings.upper)
    z0 = float(start[2])

    def state(cell: tuple[int, int, int]) -> np.ndarray:
        a = base_tilt + math.radians(cell[2] * turn)
        q = start.copy()
        q[:3] = start[:3] + cell[0] * step * heading
        q[2] = z0 + cell[1] * step
        q[3:6] = math.cos(a) * heading + np.array([0.0, 0.0, -math.sin(a)])
        return q

    def kept(q: np.ndarray) -> bool:
        return bool(np.all(q[:3] >= lower) and np.all(q[:3] <= upper)) and checker.is_valid(q)

    lo_t, hi_t = round(tilts[0] / turn), round(tilts[1] / turn)
    seen = {(0, 0, 0)}
    queue = deque([(0, 0, 0)])
    ranges = {"s": [0.0, 0.0], "z": [z0, z0], "tilt": [0.0, 0.0]}
    visited = 0
    while queue and visited < limit:
        cell = queue.popleft()
        visited += 1
        for key, v in (("s", cell[0] * step), ("z", z0 + cell[1] * step), ("tilt", cell[2] * turn)):
            ranges[key] = [min(ranges[key][0], v), max(ranges[key][1], v)]
        q = state(cell)
        if float((space.rotation(q) @ vertices.T)[2].min() + q[2]) > top:
            return Reach(visited, _pair(ranges["s"]), _pair(ranges["z"]), _pair(ranges["tilt"]), q, False)
        if progress is not None and visited % 200_000 == 0:
            progress(visited, ranges)
        for di, dj, dk in NEIGHBOURS:
            nb = (cell[0] + di, cell[1] + dj, cell[2] + dk)
            if nb not in seen and lo_t <= nb[2] <= hi_t:
                seen.add(nb)
                if kept(state(nb)):
                    queue.append(nb)
    return Reach(visited, _pair(ranges["s"]), _pair(ranges["z"]), _pair(ranges["tilt"]), None, not queue)


def _pair(values: list[float]) -> tuple[float, float]:
    return float(values[0]), float(values[1])


def parse(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=(__doc__ or "").split("\n\n")[0])
    p.add_argument("--problem", type=Path, default=None, help="a problem file (default: the built-in SM-465)")
    p.add_argument("--set", action="append", default=[], dest="settings", metavar="KEY=VALUE",
                   help="a parameter of the built-in SM-465, e.g. bearing_radius=24 (repeatable)")
    p.add_argument("--step", type=float, default=0.5, help="lattice step in s and z, mm (default 0.5)")
    p.add_argument("--turn", type=float, default=0.2, help="lattice step in tilt, degrees (default 0.2)")
    p.add_argument("--tilts", type=float, nargs=2, default=(-20.0, 90.0), metavar=("LOW", "HIGH"),
                   help="tilt range, degrees (default -20 90)")
    p.add_argument("--limit", type=int, default=20_000_000, help="most states to visit (default 20 000 000)")
    args = p.parse_args(argv)
    if not (args.step > 0 and args.turn > 0 and args.limit > 0 and args.tilts[0] < 0 < args.tilts[1]):
        p.error("--step, --turn and --limit must be above 0, and the tilt range must hold 0")
    if any("=" not in kv for kv in args.settings):
        p.error("--set takes KEY=VALUE, e.g. bearing_radius=24")
    return args


def main(argv: list[str]) -> int:
    args = parse(argv)
    if args.problem is not None:
        source = problem_source(args.problem)
    else:
        settings = tuple(sorted((k, v) for k, v in (kv.split("=", 1) for kv in args.settings)))
        source = AssemblySource(builtin="sm465", settings=settings)
    problem = load_problem(source)
    t0 = time.perf_counter()
    print(f"lattice {args.step} mm and {args.turn} deg in the vertical plane through the start", flush=True)

    def progress(visited: int, ranges: dict[str, list[float]]) -> None:
        print(f"{visited} states, {time.perf_counter() - t0:.0f} s: s {ranges['s']}, z up to {ranges['z'][1]}, "
              f"tilt {ranges['tilt']}", flush=True)

    try:
        reach = planar_reach(problem, args.step, args.turn, tuple(args.tilts), args.limit, progress)
    except ValueError as e:
        print(f"planar_reach: {e}", file=sys.stderr)
        return 2
    ended = ("clear above every static part" if reach.clear is not None
             else "nothing more reachable" if reach.exhausted else f"stopped at the limit of {args.limit} states")
    print(f"{reach.visited} states visited in {time.perf_counter() - t0:.0f} s; {ended}")
    print(f"reached: s {reach.s[0]:.1f} .. {reach.s[1]:.1f} mm, z {reach.z[0]:.1f} .. {reach.z[1]:.1f} mm, "
          f"tilt {reach.tilt[0]:.1f} .. {reach.tilt[1]:.1f} deg")
    if reach.clear is not None:
        print(f"clear at state {np.round(reach.clear, 4).tolist()}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
