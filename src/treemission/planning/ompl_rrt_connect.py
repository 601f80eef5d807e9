"""OMPL's RRTConnect (and, optionally, its path simplifier) as a treemission planner:
``ompl-rrt-connect[:range=R,checker=own|fcl,simplify=true|false]``.

OMPL is an optional extra (``ompl``, PyPI ``ompl`` 2.x): without it, choosing this
planner is an :class:`~treemission.errors.InputError` that names the extra.

The space. OMPL has no sphere space, so this planner plans in OMPL's SE(3) only
(:class:`~treemission.planning.PlannerTraits` ``space="SE3"``) next to treemission's
:class:`~treemission.spaces.SE3Space`: a state is (x, y, z, qw, qx, qy, qz), mm and a
unit quaternion. The two agree on

- the metric: OMPL's SE3 distance is the weighted sum of its two parts, the Euclidean
  distance (weight 1) and ``SO3StateSpace::distance``, which is ``acos(|q1 . q2|)``, half
  the rotation angle. With the SO(3) weight set to ``2 w_rot`` it is treemission's
  ``|dp| + w_rot * angle`` (mm). (OMPL calls a rotation of less than about 1e-4 rad zero,
  so the two differ by at most w_rot * 1e-4 mm there.)
- the motion: OMPL interpolates linearly in position and by SLERP on the shorter arc, as
  treemission's SE3 space does, so a motion OMPL asks about is the motion the project's
  checker certifies and MuJoCo replays.
- the working volume: OMPL's position bounds are the volume's.

The options. ``range`` (mm; ``default`` or ``none``: OMPL's own, a fifth of the space's
largest extent) is RRTConnect's step. ``checker``:

- ``own``: OMPL asks the validity checker it is given (the project's certified one in
  the workflow): ``is_valid`` for states and, through a MotionValidator, its certified
  ``is_motion_valid`` for motions.
- ``fcl``: plain python-fcl mesh checks of the given checker's assembly
  (:class:`~treemission.collision.plain.PlainFclChecker`) and OMPL's own
  DiscreteMotionValidator, its state validity checking resolution set
  (:func:`fcl_segment_fraction`) so that no point of the part moves more than the given
  checker's collision resolution between two checked states. Nothing about such a path
  is certified; MuJoCo's replay says whether it is free. The search's work is counted on
  the given checker's counters (states, FCL placements, and OMPL's motion checks), so a
  caller sees the search's figures in either mode.

``simplify`` (default true) simplifies the path as ``SimpleSetup::simplifySolution``
does (``PathSimplifier::simplifyMax``); the solution is then the simplified path, its
stats' seconds the search's alone, and the simplification's time the figure
:data:`~treemission.planning.SIMPLIFY_SECONDS`. Its checks are made on a checker of
their own (:meth:`AssemblyChecker.fresh`, or fresh counters in ``fcl`` mode), so they
are not counted as the search's. When the simplified path is not valid (OMPL says so,
or, with ``own``, one of its motions fails the certified check), the raw path is
returned and the figure ``simplify_failed`` is 1.

Reproducibility. OMPL's random generators are seeded from one process-wide seed
generator (``ompl::RNG``): each generator takes the next seed from it when it is made.
``RNG.setSeed`` re-seeds that generator even after generators exist (OMPL then logs an
error that sampling will not be deterministic, which the planner silences): generators
made *afterwards* follow the new seed. Every generator a solve uses (the planner's state
sampler, the simplifier's) is made inside the solve, after it reseeds OMPL with a seed
drawn from the ``rng`` it is given, so a solve's path is fixed by that generator in a
long-lived process too, as long as one OMPL solve at a time runs in the process (threads
running OMPL at the same time draw seeds from the same generator, and their order is not
fixed). A solve that ends on its time budget depends on the machine's speed. OMPL's log
level is process-wide too: a solve sets it to errors only and puts it back when done.
"""

from __future__ import annotations

import importlib
import itertools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..collision import AssemblyChecker, CheckCounters
from ..errors import InputError
from ..geometry import rotations as rot
from ..spaces import SE3Space, path_length
from .protocol import (
    SIMPLIFY_SECONDS,
    Array,
    Budget,
    PlannerGraph,
    PlannerTraits,
    ProgressFn,
    Solution,
    SolveStats,
    StateSpace,
    ValidityChecker,
)
from .rrt_connect import TREES

NAME = "ompl-rrt-connect"
"""This planner's name in :data:`treemission.planning.PLANNERS`."""

CHECKERS = ("own", "fcl")
"""The validity checks the planner plans with (see the module docstring)."""

SEED_LIMIT = 2**31 - 1
"""OMPL seeds are positive 32-bit numbers: a solve draws one from 1 to this."""


def _ompl() -> tuple[Any, Any, Any]:
    """The modules ``ompl.base``, ``ompl.geometric``, ``ompl.util``; raises
    :class:`InputError` when OMPL is not installed."""
    try:
        return (importlib.import_module("ompl.base"), importlib.import_module("ompl.geometric"),
                importlib.import_module("ompl.util"))
    except ImportError as exc:
        raise InputError(f"the planner {NAME} needs OMPL's Python bindings: install treemission's optional extra "
                         f"'ompl' (PyPI ompl 2.x) ({exc})") from exc


def ompl_available() -> bool:
    """True when OMPL's Python bindings (PyPI ``ompl`` 2.x) can be imported."""
    try:
        _ompl()
    except InputError:
        return False
    return True


@dataclass(frozen=True)
class OmplRRTConnectSettings:
    """``range``: RRTConnect's range in the metric's mm, None for OMPL's default;
    ``checker``: ``own`` or ``fcl``; ``simplify``: run OMPL's simplifier on the path (see
    the module docstring)."""

    range: float | None = None
    checker: str = "own"
    simplify: bool = True

    def __post_init__(self) -> None:
        if self.range is not None and not (math.isfinite(self.range) and self.range > 0):
            raise InputError(f"planner {NAME}: range must be a positive number of mm or 'default', got {self.range}")
        if self.checker not in CHECKERS:
            raise InputError(f"planner {NAME}: unknown checker {self.checker!r}; checkers: {', '.join(CHECKERS)}")


def ompl_se3_space(space: SE3Space) -> Any:
    """OMPL's ``SE3StateSpace`` with ``space``'s working volume as its bounds (mm) and its
    SO(3) part weighted ``2 w_rot``, so that its distance is ``space.distance``."""
    ob, _, _ = _ompl()
    sp = ob.SE3StateSpace()
    bounds = ob.RealVectorBounds(3)
    for i, (lo, hi) in enumerate(zip(space.settings.lower, space.settings.upper, strict=True)):
        bounds.setLow(i, float(lo))
        bounds.setHigh(i, float(hi))
    sp.setBounds(bounds)
    sp.setSubspaceWeight(1, 2.0 * space.settings.w_rot)
    return sp


def write_state(state: Any, q: Array) -> None:
    """Set an OMPL SE3 state from (x, y, z, qw, qx, qy, qz) (mm, unit quaternion)."""
    state.setXYZ(float(q[0]), float(q[1]), float(q[2]))
    r = state.rotation()
    r.w, r.x, r.y, r.z = float(q[3]), float(q[4]), float(q[5]), float(q[6])


def read_state(state: Any) -> Array:
    """An OMPL SE3 state as (x, y, z, qw, qx, qy, qz), (7,); the quaternion as OMPL has it
    (its sign not fixed)."""
    r = state.rotation()
    return np.array([state.getX(), state.getY(), state.getZ(), r.w, r.x, r.y, r.z], dtype=np.float64)


def _canonical(states: Array) -> Array:
    """States (k, 7) with their quaternions' qw >= 0 (treemission's SE3 convention)."""
    states = np.asarray(states, dtype=np.float64).reshape(-1, 7)
    states[:, 3:] = rot.canonical(states[:, 3:])
    return states


def read_path(path: Any) -> Array:
    """The states (k, 7) of an OMPL geometric path, quaternions with qw >= 0."""
    return _canonical(np.array([read_state(path.getState(i)) for i in range(path.getStateCount())]))


def fcl_segment_fraction(space_information_extent: float, resolution: float) -> float:
    """OMPL's state validity checking resolution (a fraction of the space's maximum
    extent) at which its DiscreteMotionValidator checks states along a motion no more
    than ``resolution`` mm of any point's travel apart.

    Why it holds. OMPL's SE3 space is compound: the motion a -> b is checked at ``n``
    equal steps, ``n`` the largest of the parts' own counts, ``ceil(|dp| / (f E_p))``
    for the position and ``ceil(h / (f E_r))`` for the rotation (``h`` half the turn
    ``theta``), with ``f`` the fraction and ``E_p``, ``E_r`` = pi / 2 the parts'
    unweighted extents. The whole space's extent is ``E = E_p + 2 w_rot E_r`` =
    ``E_p + w_rot pi`` (mm). Along a linear + SLERP motion each step moves the frame
    origin ``|dp| / n <= f E_p`` and turns ``theta / n <= f pi``, and a point of the part
    lies at most ``reach`` from the origin, so it travels at most ``f E_p + reach f pi``
    per step. The rotation weight is the reach (``w_rot = reach``), so that is ``f E``:
    with ``f = resolution / E`` no point moves more than ``resolution`` between two
    checked states. (OMPL checks the interior states and the end, not the start, which
    the tree already checked.)
    """
    if not (math.isfinite(resolution) and resolution > 0):
        raise InputError(f"the motion resolution must be a positive number of mm, got {resolution}")
    return min(1.0, resolution / space_information_extent)


def planner_graph(ob: Any, si: Any, setup: Any) -> PlannerGraph:
    """RRTConnect's PlannerData as a graph: vertices (n, 7), the start tree (tag 1) and
    the goal tree (tag 2) as the components :data:`~treemission.planning.rrt_connect.TREES`,
    tree edges from parent to child (OMPL stores the goal tree's the other way round)
    and the edge that joined the trees, if any, from the start tree to the goal tree."""
    data = ob.PlannerData(si)
    setup.getPlannerData(data)
    n = data.numVertices()
    vertices = _canonical(np.array([read_state(data.getVertex(i).getState()) for i in range(n)]))
    tags = [data.getVertex(i).getTag() for i in range(n)]
    component = np.array([0 if tag == 1 else 1 for tag in tags], dtype=np.int64)
    edges = []
    for v in range(n):
        for w in data.getEdges(v):
            goal_tree_edge = tags[v] == 2 and tags[w] == 2
            edges.append((w, v) if goal_tree_edge else (v, w))
    return PlannerGraph(vertices, np.array(edges, dtype=np.int64).reshape(-1, 2), component, TREES)


class _Checks:
    """The checker OMPL's callbacks ask, switchable between the search and the
    simplification."""

    def __init__(self, checker: ValidityChecker) -> None:
        self.checker = checker

    def is_valid(self, state: Any) -> bool:
        return self.checker.is_valid(read_state(state))

    def is_motion_valid(self, s1: Any, s2: Any) -> bool:
        return self.checker.is_motion_valid(read_state(s1), read_state(s2))


def _motion_validator(ob: Any, si: Any, checks: _Checks) -> Any:
    """An OMPL MotionValidator that asks ``checks.is_motion_valid``."""

    class CertifiedMotions(ob.MotionValidator):
        # ``si`` is passed in, not closed over: a reference from this class to the
        # SpaceInformation that owns its instance would be a cycle through C++.
        def __init__(self, information: Any) -> None:
            super().__init__(information)

        def checkMotion(self, s1: Any, s2: Any) -> bool:  # noqa: N802 (OMPL's name)
            return checks.is_motion_valid(s1, s2)

    return CertifiedMotions(si)


def _termination(ob: Any, budget: Budget, counter: Callable[[], bool]) -> Any:
    """The budget as an OMPL termination condition: ``counter`` (called once per check,
    so it counts the iterations; true past the iteration limit) or the time limit."""
    counting = ob.PlannerTerminationCondition(counter)
    if budget.seconds is None:
        return counting
    return ob.plannerOrTerminationCondition(counting, ob.timedPlannerTerminationCondition(float(budget.seconds)))


class OmplRRTConnect:
    """OMPL's RRTConnect (:class:`~treemission.planning.protocol.Planner`) in OMPL's SE3
    space (see the module docstring). Raises :class:`InputError` when OMPL is missing."""

    def __init__(self, settings: OmplRRTConnectSettings | None = None) -> None:
        _ompl()
        self.settings = settings or OmplRRTConnectSettings()
        self.traits = PlannerTraits(space="SE3", simplifies=self.settings.simplify, library="OMPL")

    def solve(self, space: StateSpace, checker: ValidityChecker, start: Array, goal: Array,
              rng: np.random.Generator, budget: Budget, progress: ProgressFn | None = None) -> Solution:
        """Plan from ``start`` to ``goal`` with OMPL's RRTConnect within ``budget`` (its
        iterations: how often RRTConnect asked whether to stop), then simplify the path
        (``simplify``). Raises :class:`InputError` for a space that is not SE3, and in
        ``fcl`` mode for a checker that is no :class:`AssemblyChecker` (it has the
        assembly and the resolution the plain checks need)."""
        if not isinstance(space, SE3Space):
            name = getattr(space, "name", type(space).__name__)
            raise InputError(f"the planner {NAME} plans in OMPL's SE3 space only; this part moves in {name} (the "
                             "benchmark plans it in SE3)")
        if self.settings.checker == "fcl" and not isinstance(checker, AssemblyChecker):
            raise InputError(f"the planner {NAME} with checker=fcl needs an assembly's checker, got "
                             f"{type(checker).__name__}")
        ob, og, ou = _ompl()
        level = ou.getLogLevel()
        try:
            ou.setLogLevel(ou.LOG_NONE)
            ou.RNG.setSeed(int(rng.integers(1, SEED_LIMIT, endpoint=True)))
            ou.setLogLevel(ou.LOG_ERROR)
            return self._solve(ob, og, space, checker, start, goal, budget, progress)
        finally:
            ou.setLogLevel(level)

    def _solve(self, ob: Any, og: Any, space: SE3Space, checker: ValidityChecker, start: Array, goal: Array,
               budget: Budget, progress: ProgressFn | None) -> Solution:
        settings = self.settings
        sp = ompl_se3_space(space)
        si = ob.SpaceInformation(sp)
        plain = None
        if settings.checker == "own":
            checks = _Checks(checker)
            si.setStateValidityChecker(checks.is_valid)
            si.setMotionValidator(_motion_validator(ob, si, checks))
        else:
            from ..collision.plain import PlainFclChecker

            assert isinstance(checker, AssemblyChecker)
            plain = PlainFclChecker(checker.assembly, space, checker.settings.resolution, counters=checker.counters)
            checks = _Checks(plain)
            si.setStateValidityChecker(checks.is_valid)
            si.setStateValidityCheckingResolution(fcl_segment_fraction(sp.getMaximumExtent(),
                                                                       checker.settings.resolution))
        si.setup()
        setup = og.SimpleSetup(si)
        a, b = si.allocState(), si.allocState()
        write_state(a, start)
        write_state(b, goal)
        setup.setStartAndGoalStates(a, b)
        planner = og.RRTConnect(si)
        if settings.range is not None:
            planner.setRange(float(settings.range))
        setup.setPlanner(planner)
        setup.setup()
        asked = 0
        limit = math.inf if budget.iterations is None else budget.iterations

        def counter() -> bool:
            nonlocal asked
            asked += 1
            return asked > limit

        t0 = time.perf_counter()
        status = setup.solve(_termination(ob, budget, counter))
        seconds = time.perf_counter() - t0
        iterations = int(min(asked, limit))
        if plain is not None:
            plain.counters.segments += int(si.getCheckedMotionCount())
        graph = planner_graph(ob, si, setup)
        extra: dict[str, float] = {"start_tree_nodes": graph.count(TREES[0]), "goal_tree_nodes": graph.count(TREES[1])}
        if progress is not None:
            progress(iterations, len(graph.vertices))
        if status.getStatus() != ob.PlannerStatus.EXACT_SOLUTION:
            return Solution(None, graph, SolveStats(iterations, seconds, extra))
        path = setup.getSolutionPath()
        raw = read_path(path)
        if not settings.simplify:
            return Solution(raw, graph, SolveStats(iterations, seconds, extra))
        # The simplifier's checks are its own, not the search's: on a checker with
        # counters of its own (own mode), or on fresh counters of the plain checker.
        if plain is None:
            checks.checker = checker.fresh() if isinstance(checker, AssemblyChecker) else checker
        else:
            plain.counters = CheckCounters()
        t1 = time.perf_counter()
        valid = setup.getPathSimplifier().simplifyMax(path)
        simplified = read_path(path)
        if valid and plain is None:
            valid = all(checks.checker.is_motion_valid(p, q) for p, q in itertools.pairwise(simplified))
        extra.update({SIMPLIFY_SECONDS: time.perf_counter() - t1, "simplify_failed": int(not valid),
                      "unsimplified_waypoints": len(raw), "unsimplified_length_mm": path_length(space, raw)})
        return Solution(simplified if valid else raw, graph, SolveStats(iterations, seconds, extra))


__all__ = ["CHECKERS", "NAME", "OmplRRTConnect", "OmplRRTConnectSettings", "fcl_segment_fraction", "ompl_available",
           "ompl_se3_space", "planner_graph", "read_path", "read_state", "write_state"]
