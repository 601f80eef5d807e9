"""What a planner needs from a problem, and what every planner hands back.

A planner sees a state space and a validity check, never a mesh or a part name. States
are float arrays of shape (dim,); batches are (n, dim). Every planner returns a
:class:`Solution`: the path (or None), one generic :class:`PlannerGraph` whether it grew
two trees or a roadmap (as OMPL's ``PlannerData``), and typed :class:`SolveStats`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..limits import MAX_ITERATIONS

Array = NDArray[np.float64]


class StateSpace(Protocol):
    """Sampling, metric and steering of a configuration space."""

    @property
    def dim(self) -> int:
        """Width of a state array."""
        ...

    def sample(self, rng: np.random.Generator) -> Array:
        """One state drawn from the sampling region, shape (dim,)."""
        ...

    def distances(self, states: Array, q: Array) -> Array:
        """Distance from each row of ``states`` (n, dim) to ``q`` (dim,); shape (n,)."""
        ...

    def steer(self, a: Array, b: Array) -> Array:
        """The state one step from ``a`` towards ``b`` (``b`` itself when within a step)."""
        ...

    def interpolate(self, a: Array, b: Array, t: float) -> Array:
        """The state at fraction ``t`` in [0, 1] of the motion from ``a`` to ``b``."""
        ...


class ValidityChecker(Protocol):
    """Collision checks of single states and of motions between two states."""

    def is_valid(self, q: Array) -> bool:
        """True when state ``q`` is free."""
        ...

    def is_motion_valid(self, a: Array, b: Array) -> bool:
        """True when the motion from ``a`` (assumed free) to ``b`` is free, ``b`` included."""
        ...


@dataclass(frozen=True)
class Budget:
    """When a search gives up: after ``iterations`` (None: no limit) or ``seconds`` of
    wall time (None: no limit). Without a time limit the result depends on the seed
    alone."""

    iterations: int | None = 30_000
    seconds: float | None = None

    def __post_init__(self) -> None:
        if self.iterations is not None and (isinstance(self.iterations, bool) or not
                                            1 <= self.iterations <= MAX_ITERATIONS):
            raise InputError(f"a search takes 1 to {MAX_ITERATIONS} iterations, not {self.iterations}")
        if self.seconds is not None and not (0 < self.seconds < math.inf):
            raise InputError(f"a planning time budget must be a positive number of seconds, got {self.seconds}")
        if self.iterations is None and self.seconds is None:
            raise InputError("a planning budget needs an iteration limit, a time limit or both")


@dataclass(frozen=True)
class PlannerGraph:
    """The graph a planner grew: ``vertices`` (n, dim) states, ``edges`` (e, 2) vertex
    indices (from, to: a tree's parent and child, or a roadmap's two ends) and
    ``component`` (n,): which tree or roadmap component each vertex belongs to, named by
    ``component_names`` (e.g. ``("start tree", "goal tree")``)."""

    vertices: Array
    edges: NDArray[np.int64]
    component: NDArray[np.int64]
    component_names: tuple[str, ...]

    def count(self, name: str) -> int:
        """Vertices of the component ``name`` (0 when there is none)."""
        if name not in self.component_names:
            return 0
        return int(np.count_nonzero(self.component == self.component_names.index(name)))

    def subtree(self, name: str) -> tuple[Array, NDArray[np.int64]]:
        """The vertices (k, dim) of component ``name`` and the index of each one's parent
        among them (-1 for a root or a vertex whose edge leaves the component)."""
        index = self.component_names.index(name)
        keep = np.flatnonzero(self.component == index)
        local = np.full(len(self.component), -1, dtype=np.int64)
        local[keep] = np.arange(len(keep))
        parents = np.full(len(keep), -1, dtype=np.int64)
        for a, b in self.edges.tolist():
            if local[a] >= 0 and local[b] >= 0:
                parents[local[b]] = local[a]
        return self.vertices[keep], parents


def empty_graph(dim: int) -> PlannerGraph:
    """A graph with no vertices (a planner that keeps none)."""
    return PlannerGraph(np.zeros((0, dim)), np.zeros((0, 2), dtype=np.int64), np.zeros(0, dtype=np.int64), ())


@dataclass(frozen=True)
class SolveStats:
    """What a search did: ``iterations`` (the planner's own unit of work), ``seconds`` of
    wall time, and ``extra`` figures of its own (an open map of counts and lengths, e.g.
    ``{"start_tree_nodes": 40}``), which reports and the bench carry as they are."""

    iterations: int
    seconds: float
    extra: Mapping[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class Solution:
    """A planner's answer: ``path`` (k, dim) from start to goal, or None when the budget
    ran out; the graph it grew; its stats."""

    path: Array | None
    graph: PlannerGraph
    stats: SolveStats

    @property
    def success(self) -> bool:
        """True when start and goal were connected."""
        return self.path is not None


ProgressFn = Callable[[int, int], None]
"""Called as progress(iterations so far, graph vertices so far)."""


SIMPLIFY_SECONDS = "simplify_seconds"
"""The figure (in :attr:`SolveStats.extra`) under which a planner that simplifies its own
path (:attr:`PlannerTraits.simplifies`) reports the wall time (s) of that simplification;
its :attr:`SolveStats.seconds` are then the search's alone."""


@dataclass(frozen=True)
class PlannerTraits:
    """What a caller may need to know of a planner before it plans (a planner without a
    ``traits`` attribute has the defaults; read them with :func:`planner_traits`).

    ``space``: the name of the only state space it plans in (e.g. ``"SE3"``: it raises
    :class:`InputError` for another), None when it plans in any. ``simplifies``: the path
    it returns is already simplified by its own method (the time under
    :data:`SIMPLIFY_SECONDS`), so a caller comparing planners may leave it as it is.
    ``library``: whose implementation it runs: ``"treemission"`` for the project's own,
    else the peer library's name (e.g. ``"OMPL"``).
    """

    space: str | None = None
    simplifies: bool = False
    library: str = "treemission"


class Planner(Protocol):
    """A motion planner: one call plans one query. A planner may also have a ``traits``
    attribute (a :class:`PlannerTraits`)."""

    def solve(self, space: StateSpace, checker: ValidityChecker, start: Array, goal: Array,
              rng: np.random.Generator, budget: Budget, progress: ProgressFn | None = None) -> Solution:
        """Search a free path from ``start`` to ``goal`` (both valid) within ``budget``,
        drawing every random number from ``rng``."""
        ...


def planner_traits(planner: Planner) -> PlannerTraits:
    """``planner``'s traits: its ``traits`` attribute, or the defaults when it has none."""
    traits = getattr(planner, "traits", None)
    return traits if isinstance(traits, PlannerTraits) else PlannerTraits()


__all__ = ["SIMPLIFY_SECONDS", "Array", "Budget", "Planner", "PlannerGraph", "PlannerTraits", "ProgressFn", "Solution",
           "SolveStats", "StateSpace", "ValidityChecker", "empty_graph", "planner_traits"]
