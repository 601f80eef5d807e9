"""Lazy PRM (Bohlin & Kavraki, ICRA 2000): a roadmap whose edges are checked only when
they lie on the shortest candidate path.

The roadmap holds the start, the goal and ``samples`` valid states drawn uniformly; each
state is joined to its ``neighbours`` nearest (in the space's metric) by an edge that is
not checked yet. Then, round after round, the shortest roadmap path from start to goal
(A*, the metric to the goal as its heuristic) is looked for. Its unchecked edges are
checked, alternately from either end inwards (where the start or the goal lies deep in
an assembly, its edges are the likeliest to be blocked); the first blocked one is
removed and the next round searches again. A path whose every edge passed is the
answer.

When no roadmap path joins start and goal, the roadmap is enhanced by ``samples`` new
valid states. Bohlin & Kavraki seed theirs near the removed edges; here a fraction
``expand`` of them grows the start's and the goal's components (alternately) the way an
RRT grows (LaValle 1998): a uniform random state is drawn, the component's node nearest
to it takes one step of the space's steering towards it, and the state reached, when
valid, joins the roadmap with an edge back to that node. From there a lazy CONNECT
(Kuffner & LaValle 2000) steps on towards the nearest node of the other query
component: each valid state reached is a new node (states are checked, the edges
between them are not), until a state is not valid or the target is within a step,
which then gets an edge. A part that must first slide out of a bore thus grows out of
it step by step, and every step offers a lazy way across. The other new states are
uniform samples. Every new node is also joined to its ``neighbours`` nearest.

Each round (a search, or an enhancement) is one iteration of the budget. All random
numbers come from the ``rng`` given, so a seed fixes the roadmap, the rounds and the
path. The graph returned is the roadmap as it stands (removed edges gone, unchecked ones
kept), its vertices grouped by connected component: the one of the start, the one of the
goal (the same one when solved, or when a budget ran out before an unchecked path was
refuted), and all the others together.
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..limits import MAX_ITERATIONS, MAX_NEIGHBOURS
from .protocol import (
    Array,
    Budget,
    PlannerGraph,
    ProgressFn,
    Solution,
    SolveStats,
    StateSpace,
    ValidityChecker,
)

START, GOAL = 0, 1
"""The roadmap indices of the start and the goal."""

MAX_REACH = 10_000
"""Steps at most of one lazy CONNECT (a guard: each step is a new node)."""

SOLVED = ("start and goal component", "other components")
UNSOLVED = ("start component", "goal component", "other components")
"""The graph's component names, when start and goal share a component (solved, or not
yet refuted: its path has unchecked edges) or not (empty groups are left out)."""


@dataclass(frozen=True)
class LazyPRMSettings:
    """``samples``: valid states in the first roadmap and in each enhancement;
    ``neighbours``: how many nearest nodes a new node is joined to; ``expand``: the
    fraction of an enhancement grown from the start's and the goal's components (the
    rest uniform); ``tries``: draws at most for one uniform valid sample (a sample not
    found in as many is left out)."""

    samples: int = 100
    neighbours: int = 10
    expand: float = 0.5
    tries: int = 100

    def __post_init__(self) -> None:
        if self.samples < 1 or self.neighbours < 1 or self.tries < 1:
            raise InputError(f"samples, neighbours and tries must be at least 1, got {self.samples}, "
                             f"{self.neighbours}, {self.tries}")
        if max(self.samples, self.tries) > MAX_ITERATIONS or self.neighbours > MAX_NEIGHBOURS:
            raise InputError(f"samples and tries must be at most {MAX_ITERATIONS:g} and neighbours at most "
                             f"{MAX_NEIGHBOURS}, got {self.samples}, {self.tries} and {self.neighbours}")
        if not 0.0 <= self.expand <= 1.0:
            raise InputError(f"expand must be a fraction from 0 to 1, got {self.expand}")


class LazyPRM:
    """Lazy PRM (:class:`~treemission.planning.protocol.Planner`) over any state space
    and validity check (see the module docstring)."""

    def __init__(self, settings: LazyPRMSettings | None = None) -> None:
        self.settings = settings or LazyPRMSettings()

    def solve(self, space: StateSpace, checker: ValidityChecker, start: Array, goal: Array,
              rng: np.random.Generator, budget: Budget, progress: ProgressFn | None = None) -> Solution:
        """Search for a free path from ``start`` to ``goal`` (both must be valid)."""
        return _Search(space, checker, self.settings, rng).plan(start, goal, budget, progress)


class _Search:
    """One Lazy PRM query: the roadmap and its bookkeeping."""

    def __init__(self, space: StateSpace, checker: ValidityChecker, settings: LazyPRMSettings,
                 rng: np.random.Generator) -> None:
        self.space = space
        self.checker = checker
        self.settings = settings
        self.rng = rng
        self._nodes = np.empty((1024, space.dim))
        self.size = 0
        self.adjacent: list[dict[int, float]] = []
        """Per node: neighbour -> edge length, for every edge not removed."""
        self.checked: set[tuple[int, int]] = set()
        """Edges (low index first) whose motion has passed the check."""
        self.reached: list[int] = []
        """The nodes the last search that found no path reached: the start's component."""
        self.removed = 0

    @property
    def nodes(self) -> Array:
        """The roadmap's states, (size, dim) (a view)."""
        return self._nodes[: self.size]

    def add(self, q: Array) -> int:
        """Append the (valid) state ``q`` with no edges; its index."""
        if self.size == len(self._nodes):
            self._nodes = np.concatenate([self._nodes, np.empty_like(self._nodes)])
        self._nodes[self.size] = q
        self.adjacent.append({})
        self.size += 1
        return self.size - 1

    def join(self, i: int, also: tuple[int, ...] = ()) -> None:
        """Edges from node ``i`` to its ``neighbours`` nearest other nodes (and to the
        nodes ``also``), unchecked."""
        d = self.space.distances(self.nodes, self.nodes[i])
        d[i] = math.inf
        k = min(self.settings.neighbours, self.size - 1)
        near = np.argpartition(d, k - 1)[:k] if 0 < k < self.size - 1 else np.flatnonzero(np.isfinite(d))
        for j in sorted({int(j) for j in near} | {j for j in also if j != i}):
            length = float(d[j])
            self.adjacent[i][j] = length
            self.adjacent[j][i] = length

    def remove(self, i: int, j: int) -> None:
        """Remove the blocked edge between ``i`` and ``j``."""
        del self.adjacent[i][j]
        del self.adjacent[j][i]
        self.removed += 1

    def component(self, root: int) -> list[int]:
        """The nodes joined to ``root`` by edges not removed (``root`` first)."""
        seen, order = {root}, [root]
        for u in order:
            for v in self.adjacent[u]:
                if v not in seen:
                    seen.add(v)
                    order.append(v)
        return order

    def nearest(self, among: list[int], q: Array) -> int:
        """The node of ``among`` nearest to ``q``."""
        return among[int(np.argmin(self.space.distances(self.nodes[among], q)))]

    def uniform(self) -> int | None:
        """A uniform valid sample added to the roadmap and joined; None when ``tries``
        draws found none."""
        for _ in range(self.settings.tries):
            q = self.space.sample(self.rng)
            if self.checker.is_valid(q):
                i = self.add(q)
                self.join(i)
                return i
        return None

    def link(self, i: int, j: int) -> None:
        """An unchecked edge between nodes ``i`` and ``j``."""
        length = float(self.space.distances(self.nodes[i : i + 1], self.nodes[j])[0])
        self.adjacent[i][j] = length
        self.adjacent[j][i] = length

    def reach(self, i: int, target: int, side: list[int]) -> None:
        """CONNECT, lazily: step from node ``i`` towards node ``target`` with the space's
        steering, each valid state reached a new node of ``side`` (joined to the one
        before and to its nearest), until a state is not valid (stop) or ``target`` is
        within a step (an edge to it)."""
        goal = self.nodes[target]
        last = i
        for _ in range(MAX_REACH):
            q = self.space.steer(self.nodes[last], goal)
            if np.array_equal(q, goal):
                self.link(last, target)
                return
            if not self.checker.is_valid(q):
                return
            j = self.add(q)
            self.join(j, also=(last,))
            side.append(j)
            last = j

    def enhance(self) -> None:
        """Add ``samples`` new nodes: a fraction ``expand`` grown from the start's and the
        goal's components in turn, each reaching towards the other one; the rest uniform
        (see the module docstring)."""
        sides = (list(self.reached or [START]), self.component(GOAL))
        grown = round(self.settings.expand * self.settings.samples)
        for k in range(grown):
            side, other = sides[k % 2], sides[1 - k % 2]
            target = self.space.sample(self.rng)
            origin = self.nearest(side, target)
            q = self.space.steer(self.nodes[origin], target)
            if self.checker.is_valid(q):
                i = self.add(q)
                self.join(i, also=(origin,))
                side.append(i)
                self.reach(i, self.nearest(other, q), side)
        for _ in range(self.settings.samples - grown):
            self.uniform()

    def shortest(self) -> list[int] | None:
        """The shortest roadmap path from the start to the goal (node indices), by A*
        with the metric to the goal as the heuristic; None when none joins them."""
        h = self.space.distances(self.nodes, self.nodes[GOAL]).tolist()
        self.reached = []
        best = {START: 0.0}
        parent: dict[int, int] = {}
        heap = [(h[START], 0.0, START)]
        done: set[int] = set()
        while heap:
            _, d, u = heapq.heappop(heap)
            if u in done:
                continue
            if u == GOAL:
                path = [u]
                while u != START:
                    u = parent[u]
                    path.append(u)
                return path[::-1]
            done.add(u)
            for v, length in self.adjacent[u].items():
                nd = d + length
                if nd < best.get(v, math.inf):
                    best[v] = nd
                    parent[v] = u
                    heapq.heappush(heap, (nd + h[v], nd, v))
        self.reached = sorted(done)
        return None

    def confirm(self, path: list[int]) -> bool:
        """Check the unchecked edges of ``path``, alternately from either end inwards;
        the first blocked one is removed (False). True when every edge is free."""
        edges = list(itertools.pairwise(path))
        order = [edges[k // 2] if k % 2 == 0 else edges[-1 - k // 2] for k in range(len(edges))]
        for u, v in order:
            key = (min(u, v), max(u, v))
            if key in self.checked:
                continue
            if not self.checker.is_motion_valid(self.nodes[u], self.nodes[v]):
                self.remove(u, v)
                return False
            self.checked.add(key)
        return True

    def plan(self, start: Array, goal: Array, budget: Budget, progress: ProgressFn | None,
             progress_every: int = 50) -> Solution:
        """Search for a free path from ``start`` to ``goal`` within ``budget``."""
        t0 = time.perf_counter()
        deadline = math.inf if budget.seconds is None else t0 + budget.seconds
        self.add(np.asarray(start, dtype=np.float64))
        self.add(np.asarray(goal, dtype=np.float64))
        for _ in range(self.settings.samples):
            self.uniform()
        self.join(START)
        self.join(GOAL)
        path = None
        k = 0
        limit = math.inf if budget.iterations is None else budget.iterations
        enhancements = 0
        while k < limit and time.perf_counter() <= deadline:
            k += 1
            candidate = self.shortest()
            if candidate is None:
                self.enhance()
                enhancements += 1
            elif self.confirm(candidate):
                path = self.nodes[candidate].copy()
                break
            if progress is not None and k % progress_every == 0:
                progress(k, self.size)
        if progress is not None:
            progress(k, self.size)
        graph = self.graph(solved=path is not None)
        stats = SolveStats(iterations=k, seconds=time.perf_counter() - t0, extra={
            "roadmap_nodes": self.size, "roadmap_edges": len(graph.edges), "edges_checked": len(self.checked),
            "edges_removed": self.removed, "enhancements": enhancements})
        return Solution(path=path, graph=graph, stats=stats)

    def graph(self, solved: bool) -> PlannerGraph:  # the names: see SOLVED
        """The roadmap as a :class:`PlannerGraph` (see the module docstring)."""
        edges = np.array([(i, j) for i in range(self.size) for j in sorted(self.adjacent[i]) if i < j],
                         dtype=np.int64).reshape(-1, 2)
        label = _components(self.size, edges)
        joined = solved or label[GOAL] == label[START]
        names = SOLVED if joined else UNSOLVED
        group = np.full(self.size, len(names) - 1, dtype=np.int64)
        group[label == label[START]] = 0
        if not joined:
            group[label == label[GOAL]] = 1
        present = [g for g in range(len(names)) if np.any(group == g)]
        renumber = np.full(len(names), -1, dtype=np.int64)
        renumber[present] = np.arange(len(present))
        return PlannerGraph(self.nodes.copy(), edges, renumber[group], tuple(names[g] for g in present))


def _components(n: int, edges: NDArray[np.int64]) -> NDArray[np.int64]:
    """A connected-component label per node (union-find over ``edges`` (e, 2))."""
    root = list(range(n))

    def find(i: int) -> int:
        while root[i] != i:
            root[i] = root[root[i]]
            i = root[i]
        return i

    for a, b in edges.tolist():
        ra, rb = find(a), find(b)
        if ra != rb:
            root[max(ra, rb)] = min(ra, rb)
    return np.array([find(i) for i in range(n)], dtype=np.int64)


__all__ = ["LazyPRM", "LazyPRMSettings"]
