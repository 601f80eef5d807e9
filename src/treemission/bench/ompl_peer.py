"""The OMPL peer of ``treemission bench``: OMPL's RRTConnect and its path simplifier on
the very problem treemission plans (the same start, goal, working volume and obstacles).

OMPL has no sphere space, so the peer always plans in OMPL's SE(3) with treemission's
:class:`~treemission.spaces.SE3Space` next to it: a state is (x, y, z, qw, qx, qy, qz),
mm and a unit quaternion. The two agree on

- the metric: OMPL's SE3 distance is the weighted sum of its two parts, the Euclidean
  distance (weight 1) and ``SO3StateSpace::distance``, which is ``acos(|q1 . q2|)``, half
  the rotation angle. With the SO(3) weight set to ``2 w_rot`` it is treemission's
  ``|dp| + w_rot * angle`` (mm). (OMPL calls a rotation of less than about 1e-4 rad zero,
  so the two differ by at most w_rot * 1e-4 mm there.)
- the motion: OMPL interpolates linearly in position and by SLERP on the shorter arc, as
  :meth:`SE3Space.interpolate` does; OMPL leaves intermediate quaternions unsigned (the
  same rotations; states read back are given qw >= 0) and keeps the first orientation on
  a turn below about 1e-4 rad.

Two validity checks (``PlannerSpec.checker``):

``"own"``
    OMPL asks treemission's :class:`~treemission.collision.AssemblyChecker` (built for
    the SE3 space; an axially symmetric part's checker works for any rotation):
    ``is_valid`` for states and, through a :class:`MotionValidator` subclass,
    ``is_motion_valid`` for motions, the certified check. The smoothed path is checked
    once more segment by segment with ``is_motion_valid`` on the very states reported.
``"fcl"``
    What a user of OMPL with python-fcl gets: the part's plain collision mesh against
    each obstacle's (the floor included) with ``fcl.collide``, no margin and no
    containment test (:class:`PlainFclChecker`), and OMPL's default
    DiscreteMotionValidator at the resolution of :func:`fcl_segment_fraction`. Nothing
    about such a path is certified; MuJoCo's replay says whether it is free.

Reproducibility. OMPL's random generators are seeded from one process-wide seed
generator (``ompl::RNG``): each generator takes the next seed from it when it is made.
``RNG.setSeed`` re-seeds that generator even after generators exist (OMPL then logs an
error that sampling will not be deterministic, which the peer silences): generators made
*afterwards* follow the new seed. Every generator a run uses (the planner's state
sampler, the simplifier's) is made inside the run, after :func:`run_ompl` reseeds with
the job's seed, so a run's path is fixed by its seed in a long-lived worker process too,
as long as one OMPL run at a time runs in the process (threads running OMPL at the same
time draw seeds from the same generator, and their order is not fixed). A run that ends
on its time budget depends on the machine's speed, as treemission's does. OMPL's log
level is process-wide too: a run sets it to errors only and puts it back when done.
"""

from __future__ import annotations

import importlib
import itertools
import math
import time
from dataclasses import replace
from typing import Any

import fcl
import numpy as np
import trimesh

from ..collision import AssemblyChecker, CollisionSettings
from ..collision.world import obstacle_meshes
from ..errors import InputError
from ..geometry import rotations as rot
from ..model.assembly import Assembly, Placement
from ..spaces import MotionSpace, SE3Space, space_for
from ..workflow.endpoints import check_free, check_in_volume, goal_state, pose_text
from .rows import BenchJob, BenchRow
from .worker import World, path_figures

Array = np.ndarray

CHECKERS = ("own", "fcl")
"""The validity checks the OMPL peer plans with (see the module docstring)."""

_SEED_LIMIT = 2**31 - 1
"""OMPL seeds are positive 32-bit numbers; a job's seed s is given to OMPL as
``1 + s mod (2**31 - 1)``."""


def ompl_available() -> bool:
    """True when OMPL's Python bindings (PyPI ``ompl`` 2.x) can be imported."""
    try:
        _ompl()
    except InputError:
        return False
    return True


def _ompl() -> tuple[Any, Any, Any]:
    """The modules ``ompl.base``, ``ompl.geometric``, ``ompl.util``; raises
    :class:`InputError` when OMPL is not installed."""
    try:
        return (importlib.import_module("ompl.base"), importlib.import_module("ompl.geometric"),
                importlib.import_module("ompl.util"))
    except ImportError as exc:
        raise InputError("the OMPL peer planner needs OMPL's Python bindings: install treemission's optional "
                         f"extra 'ompl' (PyPI ompl 2.x) ({exc})") from exc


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


def read_path(path: Any) -> Array:
    """The states (k, 7) of an OMPL geometric path, quaternions with qw >= 0."""
    states = np.array([read_state(path.getState(i)) for i in range(path.getStateCount())], dtype=np.float64)
    states[:, 3:] = rot.canonical(states[:, 3:])
    return states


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


def _bvh(mesh: trimesh.Trimesh) -> fcl.BVHModel:
    model = fcl.BVHModel()
    model.beginModel(len(mesh.vertices), len(mesh.faces))
    model.addSubModel(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int32))
    model.endModel()
    return model


class PlainFclChecker:
    """The part's plain collision mesh against each obstacle mesh (the floor included)
    with ``fcl.collide``: no margin, no containment test. ``poses`` counts the states
    tested, ``queries`` the FCL placements of the part (one per state, as in
    :class:`~treemission.collision.CheckCounters`), ``collides`` the ``fcl.collide`` calls."""

    def __init__(self, assembly: Assembly, space: MotionSpace) -> None:
        self._space = space
        self._part = fcl.CollisionObject(_bvh(assembly.moving.collision), fcl.Transform())
        self._obstacles = [fcl.CollisionObject(_bvh(m), fcl.Transform()) for m in obstacle_meshes(assembly).values()]
        self._request = fcl.CollisionRequest()
        self.poses = 0
        self.queries = 0
        self.collides = 0

    def is_valid(self, q: Array) -> bool:
        """True when the part's mesh at ``q`` (a state of the space) touches no obstacle's."""
        self.poses += 1
        self.queries += 1
        self._part.setTransform(fcl.Transform(self._space.rotation(q), np.asarray(q[:3], dtype=np.float64)))
        for obstacle in self._obstacles:
            self.collides += 1
            if fcl.collide(self._part, obstacle, self._request, fcl.CollisionResult()):
                return False
        return True


def _problem_states(assembly: Assembly, space: SE3Space, seed: int, settings: CollisionSettings,
                    own: AssemblyChecker | None) -> tuple[Array, Array]:
    """Start and goal as SE3 states, the goal the one treemission's run of ``seed`` gets:
    the goal placement, or for a goal region the state :func:`goal_state` draws first
    with ``default_rng(seed)`` in the part's own space (and its own checker), turned
    into SE3 (same position, same rotation)."""
    start = space.from_placement(assembly.start)
    if isinstance(assembly.goal, Placement):
        return start, space.from_placement(assembly.goal)
    rng = np.random.default_rng(seed)
    native = space_for(assembly)
    same = native.name == space.name
    checker = own if same and own is not None else AssemblyChecker(assembly, native, settings)
    g = goal_state(assembly, native, checker, rng)
    if same:
        return start, g
    quat = rot.from_matrix(native.rotation(g))
    return start, np.concatenate([np.asarray(g[:3], dtype=np.float64), quat])


def _motion_validator(ob: Any, si: Any, checker: AssemblyChecker) -> Any:
    """An OMPL MotionValidator that asks ``checker.is_motion_valid``."""

    class CertifiedMotions(ob.MotionValidator):
        # ``si`` is passed in, not closed over: a reference from this class to the
        # SpaceInformation that owns its instance would be a cycle through C++.
        def __init__(self, information: Any) -> None:
            super().__init__(information)

        def checkMotion(self, s1: Any, s2: Any) -> bool:  # noqa: N802 (OMPL's name)
            return checker.is_motion_valid(read_state(s1), read_state(s2))

    return CertifiedMotions(si)


def _tree_sizes(ob: Any, si: Any, setup: Any) -> tuple[int, int]:
    """Vertices of RRTConnect's start tree (tag 1) and goal tree (tag 2)."""
    data = ob.PlannerData(si)
    setup.getPlannerData(data)
    tags = [data.getVertex(i).getTag() for i in range(data.numVertices())]
    return tags.count(1), tags.count(2)


_FAILURES = {"APPROXIMATE_SOLUTION": "approximate", "TIMEOUT": "budget"}


def run_ompl(world: World, job: BenchJob) -> BenchRow:
    """Plan ``job`` with OMPL's RRTConnect within ``job.budget`` s, simplify the path as
    ``SimpleSetup.simplifySolution()`` does (``PathSimplifier.simplifyMax``), and
    (``job.verify``) replay it in MuJoCo.

    Counts (pose and motion checks, FCL queries) are the search's, as in treemission's
    row; tree sizes are filled for failed runs too. Raises :class:`InputError` when OMPL
    is missing or the job's settings are out of range, and
    :class:`~treemission.errors.PoseInCollisionError` for a start or goal that is not
    valid to the project's checker (own mode).
    """
    ob, og, ou = _ompl()
    spec = job.planner
    if spec.checker not in CHECKERS:
        raise InputError(f"unknown checker {spec.checker!r} for the OMPL peer; checkers: {', '.join(CHECKERS)}")
    if spec.range is not None and not (math.isfinite(spec.range) and spec.range > 0):
        raise InputError(f"OMPL's RRTConnect range must be a positive number of mm, got {spec.range}")
    if not (math.isfinite(job.budget) and job.budget > 0):
        raise InputError(f"the time budget must be a positive number of seconds, got {job.budget}")
    assembly = world.assembly
    res = job.resolution
    settings = CollisionSettings.for_resolution(res)
    space = space_for(assembly, kind="SE3")
    assert isinstance(space, SE3Space)
    own = world.checker(space, settings) if spec.checker == "own" else None
    start, goal = _problem_states(assembly, space, job.seed, settings, own)
    for state, what in ((start, "start"), (goal, "goal")):
        if own is not None:
            check_free(own, state, what, pose_text(space, state))
        check_in_volume(state, assembly.volume, what)
    level = ou.getLogLevel()
    try:
        ou.setLogLevel(ou.LOG_NONE)
        ou.RNG.setSeed(1 + job.seed % _SEED_LIMIT)
        ou.setLogLevel(ou.LOG_ERROR)
        row, smoothed = _plan(ob, og, assembly, job, space, own, start, goal)
    finally:
        ou.setLogLevel(level)
    if smoothed is not None and job.verify:
        verdict, clearance, seconds = world.verify(space, smoothed)
        row = replace(row, verdict=verdict, min_clearance_mm=clearance, verify_seconds=seconds)
    return row


def _plan(ob: Any, og: Any, assembly: Assembly, job: BenchJob, space: SE3Space, own: AssemblyChecker | None,
          start: Array, goal: Array) -> tuple[BenchRow, Array | None]:
    """The OMPL part of :func:`run_ompl`: the row, and the smoothed states (k, 7) of a
    successful run (None for a failed one)."""
    spec = job.planner
    sp = ompl_se3_space(space)
    si = ob.SpaceInformation(sp)
    plain: PlainFclChecker | None = None
    if own is not None:
        checker = own
        si.setStateValidityChecker(lambda s: checker.is_valid(read_state(s)))
        validator = _motion_validator(ob, si, own)
        si.setMotionValidator(validator)
    else:
        plain = PlainFclChecker(assembly, space)
        fcl_checker = plain
        si.setStateValidityChecker(lambda s: fcl_checker.is_valid(read_state(s)))
        si.setStateValidityCheckingResolution(fcl_segment_fraction(sp.getMaximumExtent(), job.resolution))
    si.setup()
    setup = og.SimpleSetup(si)
    a, b = si.allocState(), si.allocState()
    write_state(a, start)
    write_state(b, goal)
    setup.setStartAndGoalStates(a, b)
    planner = og.RRTConnect(si)
    if spec.range is not None:
        planner.setRange(float(spec.range))
    setup.setPlanner(planner)
    setup.setup()

    def counts() -> tuple[int, int, int]:
        if own is not None:
            c = own.counters
            return c.poses, c.segments, c.fcl
        assert plain is not None
        return plain.poses, int(si.getCheckedMotionCount()), plain.queries

    before = counts()
    t0 = time.perf_counter()
    status = setup.solve(ob.timedPlannerTerminationCondition(float(job.budget)))
    plan_seconds = time.perf_counter() - t0
    poses, motions, queries = (x - y for x, y in zip(counts(), before, strict=True))
    start_nodes, goal_nodes = _tree_sizes(ob, si, setup)
    row = BenchRow(spec.label, job.seed, False, plan_seconds, pose_checks=poses, motion_checks=motions,
                   fcl_queries=queries, start_tree_nodes=start_nodes, goal_tree_nodes=goal_nodes)
    kind = status.getStatus()
    if kind != ob.PlannerStatus.EXACT_SOLUTION:
        name = str(kind.name) if hasattr(kind, "name") else str(kind)
        return replace(row, error=_FAILURES.get(name, status.asString().lower())), None
    path = setup.getSolutionPath()
    raw = read_path(path)
    t1 = time.perf_counter()
    valid = setup.getPathSimplifier().simplifyMax(path)
    smooth_seconds = time.perf_counter() - t1
    smoothed = read_path(path)
    row = replace(row, smooth_seconds=smooth_seconds, **path_figures(space, raw, smoothed))
    if not valid:
        return replace(row, error="simplified path invalid"), None
    if own is not None and not all(own.is_motion_valid(p, q) for p, q in itertools.pairwise(smoothed)):
        return replace(row, error="smoothed path fails the certified check"), None
    return replace(row, success=True), smoothed


__all__ = ["CHECKERS", "PlainFclChecker", "fcl_segment_fraction", "ompl_available", "ompl_se3_space", "read_path",
           "read_state", "run_ompl", "write_state"]
