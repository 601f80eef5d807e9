"""Bidirectional RRT (RRT-Connect; Kuffner & LaValle, ICRA 2000).

Two trees grow from start and goal. On even iterations the start tree EXTENDs towards a
random sample and the goal tree CONNECTs greedily towards the new node; on odd
iterations the roles swap. The path is assembled start to goal.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..geometry.directions import directions26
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
from .tree import Tree


@dataclass(frozen=True)
class RRTConnectSettings:
    """``connect_radius``: distance (in the space's metric) within which CONNECT tries a
    direct edge; ``lazy``: see below."""

    connect_radius: float = 30.0
    lazy: bool = False
    """Check the motions of tree edges only when they lie on a path that joins the trees
    (each new node's own state is checked at once); an edge found blocked takes its
    subtree with it and the search goes on. The path returned is checked edge by edge
    either way. Off by default: on the built-in SM-465 it plans faster, but in narrow
    passages (a 26 mm bearing) it solved fewer seeds within a time budget."""

    escapes: bool = False
    """Before sampling, CONNECT the start tree towards the working volume's boundary along
    each of the 26 grid directions (translations, orientation kept; needs a space with
    ``straight_targets``): a part that slides out straight finds its way at once, however
    narrow the passage. Off by default (the seed's path stays as it was)."""

    def __post_init__(self) -> None:
        if not self.connect_radius >= 0:
            raise InputError(f"connect_radius must be >= 0, got {self.connect_radius}")
        if self.escapes and self.lazy:
            raise InputError("the rrt-connect options escapes and lazy do not go together: escapes check every "
                             "motion as they grow")


TREES = ("start tree", "goal tree")
"""The graph components of an RRT-Connect search."""


def tree_graph(start_tree: Tree, goal_tree: Tree) -> PlannerGraph:
    """Both trees as one graph: the start tree's nodes first, then the goal tree's."""
    n = start_tree.size
    vertices = np.vstack([start_tree.nodes, goal_tree.nodes])
    edges = [np.column_stack([tree.parents[1:] + offset, np.arange(1, tree.size) + offset])
             for tree, offset in ((start_tree, 0), (goal_tree, n))]
    component = np.concatenate([np.zeros(n, dtype=np.int64), np.ones(goal_tree.size, dtype=np.int64)])
    return PlannerGraph(vertices, np.vstack(edges).astype(np.int64), component, TREES)


class RRTConnect:
    """RRT-Connect (:class:`~treemission.planning.protocol.Planner`) over any state space
    and validity check."""

    def __init__(self, settings: RRTConnectSettings | None = None) -> None:
        self.settings = settings or RRTConnectSettings()

    def solve(self, space: StateSpace, checker: ValidityChecker, start: Array, goal: Array,
              rng: np.random.Generator, budget: Budget, progress: ProgressFn | None = None) -> Solution:
        """Search for a free path from ``start`` to ``goal`` (both must be valid)."""
        return _Search(space, checker, self.settings).plan(start, goal, rng, budget, progress)


class _Search:
    """One RRT-Connect query over ``space`` and ``checker``."""

    def __init__(self, space: StateSpace, checker: ValidityChecker, settings: RRTConnectSettings) -> None:
        self.space = space
        self.checker = checker
        self.settings = settings

    def _extend_from(self, tree: Tree, i: int, target: Array) -> int:
        """One step from node ``i`` of ``tree`` towards ``target``: the new node's index,
        or -1 when the step (lazy: its end state; else its motion) is blocked."""
        q_near = tree.nodes[i]
        q_new = self.space.steer(q_near, target)
        if self.settings.lazy:
            if not self.checker.is_valid(q_new):
                return -1
            return tree.add(q_new, i, checked=False)
        # The motion check tests its end state first, with the valid state's margin.
        if not self.checker.is_motion_valid(q_near, q_new):
            return -1
        return tree.add(q_new, i)

    def _connect(self, tree: Tree, target: Array) -> int:
        """Extend ``tree`` greedily towards ``target`` until it is blocked (-1) or a node
        within ``connect_radius`` has a direct edge to it (that node's index; the edge is
        checked now unless the search is lazy)."""
        radius = self.settings.connect_radius
        i, d = tree.nearest(self.space, target)
        while True:
            if d <= radius and (self.settings.lazy or self.checker.is_motion_valid(tree.nodes[i], target)):
                return i
            i = self._extend_from(tree, i, target)
            if i < 0:
                return -1
            d = float(self.space.distances(tree.nodes[i : i + 1], target)[0])

    def _confirm(self, active: Tree, new: int, other: Tree, joint: int) -> bool:
        """Check every unchecked edge of the path root -> ``new`` (``active``), the
        joining edge ``new`` -> ``joint``, and ``joint`` -> root (``other``). A blocked
        tree edge removes its subtree; a blocked joining edge is just dropped. True when
        the whole path is free."""
        ok = True
        for tree, leaf in ((active, new), (other, joint)):
            chain = []
            i = leaf
            while i > 0:
                chain.append(i)
                i = int(tree.parents[i])
            for j in reversed(chain):  # from the root outwards
                if tree.edge_checked(j):
                    continue
                if self.checker.is_motion_valid(tree.nodes[int(tree.parents[j])], tree.nodes[j]):
                    tree.mark_checked(j)
                    continue
                tree.remove_subtree(j)
                ok = False
                break
        if not ok:
            return False
        return self.checker.is_motion_valid(active.nodes[new], other.nodes[joint])

    def plan(self, start: Array, goal: Array, rng: np.random.Generator, budget: Budget,
             progress: ProgressFn | None = None, progress_every: int = 250) -> Solution:
        """Search for a free path from ``start`` to ``goal`` within ``budget``."""
        t0 = time.perf_counter()
        start_tree, goal_tree = Tree(np.asarray(start)), Tree(np.asarray(goal))
        path = None
        k = 0
        if self.settings.escapes:
            path = self._escape(start_tree, goal_tree)
            if path is not None:
                stats = SolveStats(iterations=0, seconds=time.perf_counter() - t0,
                                   extra={"start_tree_nodes": start_tree.size, "goal_tree_nodes": goal_tree.size})
                return Solution(path=path, graph=tree_graph(start_tree, goal_tree), stats=stats)
        deadline = math.inf if budget.seconds is None else t0 + budget.seconds
        iterations = itertools.count(1) if budget.iterations is None else range(1, budget.iterations + 1)
        for k in iterations:
            if k % 16 == 0 and time.perf_counter() > deadline:
                break
            active, other = (start_tree, goal_tree) if k % 2 == 0 else (goal_tree, start_tree)
            q_rand = self.space.sample(rng)
            new = self._extend_from(active, active.nearest(self.space, q_rand)[0], q_rand)
            if new >= 0:
                q_new = active.nodes[new]
                joint = self._connect(other, q_new)
                if joint >= 0 and (not self.settings.lazy or self._confirm(active, new, other, joint)):
                    path = self._assemble(active, new, other, joint, start_tree)
                    break
            if progress is not None and k % progress_every == 0:
                progress(k, start_tree.size + goal_tree.size)
        if progress is not None:
            progress(k, start_tree.size + goal_tree.size)
        stats = SolveStats(iterations=k, seconds=time.perf_counter() - t0,
                           extra={"start_tree_nodes": start_tree.size, "goal_tree_nodes": goal_tree.size})
        return Solution(path=path, graph=tree_graph(start_tree, goal_tree), stats=stats)

    def _escape(self, start_tree: Tree, goal_tree: Tree) -> Array | None:
        """Grow the start tree along straight translations to the volume's boundary (see
        :attr:`RRTConnectSettings.escapes`), trying to join the goal tree from each; the
        path when one joins."""
        targets_of = getattr(self.space, "straight_targets", None)
        if targets_of is None:
            raise InputError("the rrt-connect option escapes needs a state space that moves a part in straight lines")
        for target in targets_of(start_tree.nodes[0], directions26()):
            before = start_tree.size
            reached = self._connect(start_tree, target)
            if reached < 0 and start_tree.size == before:
                continue
            leaf = reached if reached >= 0 else start_tree.size - 1
            joint = self._connect(goal_tree, start_tree.nodes[leaf])
            if joint >= 0:
                return self._assemble(start_tree, leaf, goal_tree, joint, start_tree)
        return None

    @staticmethod
    def _assemble(active: Tree, new: int, other: Tree, joint: int, start_tree: Tree) -> Array:
        """Join root->new in ``active`` with joint->root in ``other``, start first."""
        a = active.path_to_root(new)[::-1]  # active root ... new
        b = other.path_to_root(joint)  # joint ... other root
        path = np.vstack([a, b])
        return path if active is start_tree else path[::-1].copy()
