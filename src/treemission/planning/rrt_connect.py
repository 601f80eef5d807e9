"""Bidirectional RRT (RRT-Connect; Kuffner & LaValle, ICRA 2000).

Two trees grow from start and goal. On even iterations the start tree EXTENDs towards a
random sample and the goal tree CONNECTs greedily towards the new node; on odd
iterations the roles swap. The path is assembled start to goal.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .protocol import Array, StateSpace, ValidityChecker
from .tree import Tree


@dataclass(frozen=True)
class PlannerSettings:
    """``max_iterations``: EXTEND attempts at most; ``connect_radius``: distance (in the
    space's metric) within which CONNECT tries a direct edge; ``max_seconds``: a budget
    of wall-clock time (s) the search gives up after, None for none. Without a time
    budget the result depends on the seed alone. ``lazy``: see below."""

    max_iterations: int = 30_000
    connect_radius: float = 30.0
    max_seconds: float | None = None
    lazy: bool = False
    """Check the motions of tree edges only when they lie on a path that joins the trees
    (each new node's own state is checked at once); an edge found blocked takes its
    subtree with it and the search goes on. The path returned is checked edge by edge
    either way. Off by default: on the built-in SM-465 it plans 1.3 times faster, but
    with a 26 mm bearing it solved 2 of 6 seeds within 30 s where the eager search
    solved 4."""

    def __post_init__(self) -> None:
        if self.max_iterations < 1:
            raise InputError(f"max_iterations must be >= 1, got {self.max_iterations}")
        if not self.connect_radius >= 0:
            raise InputError(f"connect_radius must be >= 0, got {self.connect_radius}")
        if self.max_seconds is not None and not self.max_seconds > 0:
            raise InputError(f"a planning time budget must be more than 0 s, got {self.max_seconds}")


@dataclass(frozen=True)
class PlanResult:
    """The outcome of one search.

    ``path`` is (k, dim) from start to goal, or None when the budget ran out.
    ``start_tree`` / ``goal_tree`` are (nodes (n, dim), parents (n,)) for figures.
    """

    path: Array | None
    iterations: int
    start_tree: tuple[Array, np.ndarray]
    goal_tree: tuple[Array, np.ndarray]
    seconds: float

    @property
    def success(self) -> bool:
        """True when start and goal were connected."""
        return self.path is not None


ProgressFn = Callable[[int, int, int], None]
"""Called as progress(iteration, start_tree_size, goal_tree_size)."""


class RRTConnect:
    """RRT-Connect over any :class:`StateSpace` and :class:`ValidityChecker`."""

    def __init__(self, space: StateSpace, checker: ValidityChecker,
                 settings: PlannerSettings | None = None) -> None:
        self.space = space
        self.checker = checker
        self.settings = settings or PlannerSettings()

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

    def plan(self, start: Array, goal: Array, rng: np.random.Generator,
             progress: ProgressFn | None = None, progress_every: int = 250) -> PlanResult:
        """Search for a free path from ``start`` to ``goal`` (both must be valid)."""
        t0 = time.perf_counter()
        start_tree, goal_tree = Tree(np.asarray(start)), Tree(np.asarray(goal))
        path = None
        k = 0
        deadline = math.inf if self.settings.max_seconds is None else t0 + self.settings.max_seconds
        for k in range(1, self.settings.max_iterations + 1):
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
                progress(k, start_tree.size, goal_tree.size)
        if progress is not None:
            progress(k, start_tree.size, goal_tree.size)
        return PlanResult(
            path=path,
            iterations=k,
            start_tree=(start_tree.nodes.copy(), start_tree.parents.copy()),
            goal_tree=(goal_tree.nodes.copy(), goal_tree.parents.copy()),
            seconds=time.perf_counter() - t0,
        )

    @staticmethod
    def _assemble(active: Tree, new: int, other: Tree, joint: int, start_tree: Tree) -> Array:
        """Join root->new in ``active`` with joint->root in ``other``, start first."""
        a = active.path_to_root(new)[::-1]  # active root ... new
        b = other.path_to_root(joint)  # joint ... other root
        path = np.vstack([a, b])
        return path if active is start_tree else path[::-1].copy()
