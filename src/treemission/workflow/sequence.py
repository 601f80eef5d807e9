"""Disassembly sequences: take every removable part out, one at a time, each step planned
by the single-part planner with every part still in place as an obstacle.

:func:`plan_sequence` is assembly by disassembly: at each stage it tries the parts still
in place in the disassembly's order, plans each one's removal within the per-step budget
and takes out the first that comes out (strategy ``"first"``) or, having tried all, the
one whose path is shortest (``"cheapest"``); it repeats until every part is out or no
part comes out. A part that does not come out is reported with what blocks it: the parts
its failed attempts' trees ran into most often, and the straight-line blocking relation
of the assembly (:mod:`treemission.collision.blocking`). Every number comes from the
seed: each attempt plans with a seed of its own derived from it, its stage and its part.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from ..assemblies.source import read_disassembly
from ..collision import CollisionSettings
from ..collision.blocking import Blocking, blocking_relation
from ..collision.world import obstacle_meshes, placed
from ..errors import InputError, PlanningFailedError, PoseInCollisionError
from ..model.disassembly import Disassembly
from ..model.source import AssemblySource
from ..planning.plan import Plan
from .problem import Problem
from .settings import PlanSettings
from .stages import plan

STRATEGIES = ("first", "cheapest", "random")
"""How a stage picks the part to take out: the first that comes out in the
disassembly's order, the one with the shortest path of all that come out, or the first
that comes out in an order drawn at random (from the seed) at each stage, the baseline a
planned order is compared with."""

SEQUENCE_PLANNER = "rrt-connect:escapes=true"
"""The planner of each step: RRT-Connect whose start tree first tries straight
translations out (parts of an assembly mostly leave in straight lines)."""


@dataclass(frozen=True)
class SequenceSettings:
    """``plan``: each attempt's planning (planner, per-step budget, collision, smoothing);
    ``strategy``: one of :data:`STRATEGIES`; ``probes``: motions tried from a failed
    attempt's start tree to name what it runs into."""

    plan: PlanSettings = field(default_factory=lambda: PlanSettings(planner=SEQUENCE_PLANNER))
    strategy: str = "first"
    probes: int = 64

    def __post_init__(self) -> None:
        if self.strategy not in STRATEGIES:
            raise InputError(f"unknown sequence strategy {self.strategy!r}; strategies: {', '.join(STRATEGIES)}")
        if isinstance(self.probes, bool) or not 0 <= self.probes <= 100_000:
            raise InputError(f"probes must be a whole number from 0 to 100000, got {self.probes!r}")


class DisassemblyProblem:
    """A disassembly with its source, and the :class:`Problem` of each of its steps (a part
    and the parts still in place), each prepared once."""

    def __init__(self, source: AssemblySource, disassembly: Disassembly) -> None:
        self.source = source
        self.disassembly = disassembly
        self._stages: dict[tuple[str, frozenset[str]], Problem] = {}

    def stage(self, part: str, present: Sequence[str]) -> Problem:
        """The problem of taking ``part`` out while ``present`` (other removable parts)
        are still in place."""
        key = (part, frozenset(present) - {part})
        if key not in self._stages:
            self._stages[key] = Problem(self.source, self.disassembly.stage(part, key[1]))
        return self._stages[key]

    def blocking(self, clearance: float | None = None) -> Blocking:
        """The straight-line blocking relation of the whole assembly (every part in
        place), keeping ``clearance`` mm (None: the first part's default)."""
        d = self.disassembly
        first = d.stage(d.part_names[0])
        meshes = obstacle_meshes(first)
        meshes[first.moving.name] = placed(first.moving.collision, first.start)
        return blocking_relation(meshes, d.part_names, first.default_clearance if clearance is None else clearance)


def load_disassembly(source: AssemblySource) -> DisassemblyProblem:
    """The disassembly ``source`` names (a built-in or a problem file, checked as
    :func:`~treemission.workflow.load_problem` checks it)."""
    disassembly, read = read_disassembly(source)
    return DisassemblyProblem(read, disassembly)


@dataclass(frozen=True)
class Attempt:
    """One try at taking ``part`` out at ``stage`` (0 first) while ``present`` were in
    place, planned with ``seed``: whether it came out, its wall time (s), iterations, why
    it failed, and per part what its failed search ran into (``touched``: name, count)."""

    stage: int
    part: str
    present: tuple[str, ...]
    seed: int
    success: bool
    seconds: float
    iterations: int
    reason: str = ""
    touched: tuple[tuple[str, int], ...] = ()
    length_mm: float = float("nan")


@dataclass(frozen=True)
class Step:
    """One removal of the sequence: ``part`` taken out along ``plan`` while ``present``
    (the other removable parts still in place) stayed."""

    part: str
    present: tuple[str, ...]
    plan: Plan


@dataclass(frozen=True)
class SequenceResult:
    """A planned disassembly: the steps in order, every attempt, the parts that did not
    come out (``stuck``), the blocking relation of the assembled parts, and the wall
    time (s)."""

    source: AssemblySource
    name: str
    seed: int
    strategy: str
    parts: tuple[str, ...]
    steps: tuple[Step, ...]
    attempts: tuple[Attempt, ...]
    stuck: tuple[str, ...]
    blocking: Blocking | None = None
    seconds: float = float("nan")
    settings: dict[str, object] = field(default_factory=dict)

    @property
    def complete(self) -> bool:
        """True when every removable part came out."""
        return not self.stuck

    @property
    def order(self) -> tuple[str, ...]:
        """The parts in the order they came out."""
        return tuple(s.part for s in self.steps)

    def blockers(self, part: str) -> list[tuple[str, int]]:
        """What ``part``'s failed attempts ran into, most often first (name, count)."""
        counts: dict[str, int] = {}
        for a in self.attempts:
            if a.part == part and not a.success:
                for name, n in a.touched:
                    counts[name] = counts.get(name, 0) + n
        return sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))

    def precedence(self) -> list[tuple[str, str, str]]:
        """Edges ``(before, after, why)`` of "must leave before": a part that a failed
        attempt ran into and that left before the part came out (``"attempt"``), and
        a part that blocks every straight line the fixed parts leave free (``"blocking"``)."""
        edges: dict[tuple[str, str], str] = {}
        removed_at = {s.part: i for i, s in enumerate(self.steps)}
        for a in self.attempts:
            if a.success:
                continue
            for name, _ in a.touched:
                left_first = name in removed_at and (a.part not in removed_at
                                                     or removed_at[name] < removed_at[a.part])
                if left_first or (a.part in self.stuck and name in self.parts):
                    edges.setdefault((name, a.part), "attempt")
        if self.blocking is not None:
            movable = set(self.parts)
            for part in self.parts:
                rows = self.blocking.blocked[part]
                open_rows = [by for by in rows if by <= movable]
                if not open_rows:
                    continue
                for other in sorted(set.intersection(*(set(by) for by in open_rows))):
                    edges.setdefault((other, part), "blocking")
        return [(a, b, why) for (a, b), why in edges.items()]


ProgressFn = Callable[[Attempt], None]


def attempt_seed(seed: int, stage: int, index: int) -> int:
    """The seed of the attempt at ``stage`` on the ``index``-th removable part: a
    function of the three alone."""
    state = np.random.SeedSequence([int(seed), int(stage), int(index)]).generate_state(2, np.uint64)
    return int(state[0] >> np.uint64(1))


def _touched(problem: Problem, error: PlanningFailedError, rng: np.random.Generator, probes: int,
             collision: CollisionSettings | None = None) -> list[tuple[str, int]]:
    """Per obstacle, how often motions from the failed search's start tree towards random
    states first touch it (the part itself, no margin); sampled at the attempt's own
    ``collision`` settings (None: the problem's)."""
    from ..planning.protocol import PlannerGraph

    graph = error.graph
    if probes == 0 or not isinstance(graph, PlannerGraph) or len(graph.vertices) == 0:
        return []
    space = problem.space
    collision = collision or problem.collision_settings()
    checker = problem.checker(collision)
    start = space.from_placement(problem.assembly.start)
    own = int(graph.component[int(np.argmin(space.distances(graph.vertices, start)))])
    nodes = graph.vertices[graph.component == own]
    counts: dict[str, int] = {}
    spacing = max(collision.clearance, 0.25 * collision.resolution)
    for _ in range(probes):
        a = nodes[int(rng.integers(len(nodes)))]
        b = space.sample(rng)
        n = int(min(400, max(2, np.ceil(float(space.distances(a[None, :], b)[0]) / spacing))))
        for t in np.linspace(0.0, 1.0, n)[1:]:
            q = space.interpolate(a, b, float(t))
            if not checker.is_free(q):
                for label in checker.colliding_parts(q):
                    name = label.split(" (")[0]
                    counts[name] = counts.get(name, 0) + 1
                break
    return sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))


def check_starts(dp: DisassemblyProblem, settings: SequenceSettings) -> None:
    """:class:`PoseInCollisionError` naming the parts when a removable part, where it sits,
    does not keep its step's clearance from the fixed parts and the others (the first
    step of every part starts there)."""
    from .endpoints import check_free, pose_text

    names = dp.disassembly.part_names
    for name in names:
        problem = dp.stage(name, names)
        collision = settings.plan.collision or problem.collision_settings()
        state = problem.space.from_placement(problem.assembly.start)
        check_free(problem.checker(collision), state, f"place of {name}", pose_text(problem.space, state))


def plan_sequence(dp: DisassemblyProblem, seed: int, settings: SequenceSettings | None = None,
                  progress: ProgressFn | None = None, blocking: bool = True) -> SequenceResult:
    """Plan the disassembly of ``dp`` (see the module docstring); ``blocking``: also
    compute the straight-line blocking relation. A part's place in collision is an
    :class:`InputError` before any planning; a stage where nothing comes out ends the
    sequence with the parts still in place as ``stuck``."""
    settings = settings or SequenceSettings()
    t0 = time.perf_counter()
    d = dp.disassembly
    check_starts(dp, settings)
    order = list(d.part_names)
    present = list(order)
    steps: list[Step] = []
    attempts: list[Attempt] = []
    stage = 0
    while present:
        found: list[tuple[Attempt, Step]] = []
        tried = list(present)
        if settings.strategy == "random":
            shuffle = np.random.default_rng(attempt_seed(seed, stage, len(order)))
            tried = [tried[i] for i in shuffle.permutation(len(tried))]
        for name in tried:
            index = order.index(name)
            problem = dp.stage(name, present)
            step_seed = attempt_seed(seed, stage, index)
            started = time.perf_counter()
            others = tuple(p for p in present if p != name)
            try:
                planned = plan(problem, step_seed, settings.plan)
            except (PlanningFailedError, PoseInCollisionError) as exc:
                rng = np.random.default_rng(step_seed)
                touched = (_touched(problem, exc, rng, settings.probes, settings.plan.collision)
                           if isinstance(exc, PlanningFailedError) else [])
                iterations = int(getattr(exc.stats, "iterations", 0)) if isinstance(exc, PlanningFailedError) else 0
                a = Attempt(stage, name, others, step_seed, False, time.perf_counter() - started, iterations,
                            str(exc), tuple(touched))
                attempts.append(a)
                if progress is not None:
                    progress(a)
                continue
            a = Attempt(stage, name, others, step_seed, True, time.perf_counter() - started, planned.stats.iterations,
                        length_mm=planned.stats.smoothed_length_mm)
            attempts.append(a)
            if progress is not None:
                progress(a)
            found.append((a, Step(name, others, planned)))
            if settings.strategy != "cheapest":
                break
        if not found:
            break
        _, chosen = min(found, key=lambda f: (f[0].length_mm, order.index(f[1].part)))
        steps.append(chosen)
        present.remove(chosen.part)
        stage += 1
    relation = dp.blocking(settings.plan.collision.clearance if settings.plan.collision else None) if blocking else None
    recorded: dict[str, object] = {"planner": settings.plan.planner, "strategy": settings.strategy,
                                   "probes": settings.probes}
    return SequenceResult(dp.source, d.name, seed, settings.strategy, d.part_names, tuple(steps), tuple(attempts),
                          tuple(present), relation, time.perf_counter() - t0, recorded)


def with_steps(result: SequenceResult, steps: Sequence[Step]) -> SequenceResult:
    """``result`` with other steps (e.g. read back from a file)."""
    return replace(result, steps=tuple(steps))


__all__ = ["SEQUENCE_PLANNER", "STRATEGIES", "Attempt", "DisassemblyProblem", "SequenceResult", "SequenceSettings",
           "Step", "attempt_seed", "check_starts", "load_disassembly", "plan_sequence"]
