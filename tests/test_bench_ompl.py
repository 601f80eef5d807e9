"""OMPL's RRTConnect as a planner (``ompl-rrt-connect``) and in the bench: OMPL's SE3
agrees with treemission's SE3 space (metric, interpolation, the discrete motion check's
spacing), and real OMPL runs on the SM-465 and on a problem file, in both checker
modes, through the one path every planner takes (the workflow's ``plan``)."""

from __future__ import annotations

import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("ompl")

import ompl.base as ob

from treemission.assemblies.source import problem_source
from treemission.bench.rows import BenchJob, BenchRow, is_timing
from treemission.bench.worker import BenchWorker, World
from treemission.errors import InputError, PlanningFailedError
from treemission.geometry import rotations as rot
from treemission.model.assembly import Box, OutsideBox
from treemission.model.source import AssemblySource
from treemission.planning import Budget, PlannerTraits, make_planner, planner_traits
from treemission.planning.ompl_rrt_connect import (
    OmplRRTConnect,
    OmplRRTConnectSettings,
    fcl_segment_fraction,
    ompl_available,
    ompl_se3_space,
    read_state,
    write_state,
)
from treemission.spaces import SE3Space, space_for, sweep_bound
from treemission.workflow import PlanSettings, Problem, plan
from treemission.workflow.endpoints import goal_state

PROBLEMS = Path(__file__).parents[1] / "problems"
SM465 = AssemblySource(builtin="sm465")


@pytest.fixture(scope="module")
def worker() -> BenchWorker:
    """One worker for the module, as a bench process keeps one (worlds are reused)."""
    return BenchWorker()


@pytest.fixture(scope="module")
def se3(worker: BenchWorker) -> SE3Space:
    space = space_for(worker.world(SM465).assembly, kind="SE3")
    assert isinstance(space, SE3Space)
    return space


@pytest.fixture(scope="module")
def ompl_si(se3: SE3Space):  # type: ignore[no-untyped-def]
    """OMPL's SE3 space for the SM-465 and a space information at a 5 mm motion resolution."""
    sp = ompl_se3_space(se3)
    si = ob.SpaceInformation(sp)
    si.setStateValidityChecker(lambda s: True)
    si.setStateValidityCheckingResolution(fcl_segment_fraction(sp.getMaximumExtent(), 5.0))
    si.setup()
    return sp, si


def _pairs(space: SE3Space, n: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Random state pairs: far apart, short motions, and exact half turns."""
    rng = np.random.default_rng(7)
    out = []
    for k in range(n):
        a, b = space.sample(rng), space.sample(rng)
        if k % 3 == 1:
            b = space.interpolate(a, b, 0.02)
        elif k % 3 == 2:  # b turned by close to pi from a: the shorter arc matters
            b = np.concatenate([b[:3], rot.multiply(a[3:], rot.normalise([1e-3, 1.0, 0.0, 0.0]))])
        out.append((a, b))
    return out


def test_omplsdistance_is_the_se3_metric(se3: SE3Space, ompl_si) -> None:  # type: ignore[no-untyped-def]
    sp, si = ompl_si
    a, b = si.allocState(), si.allocState()
    for p, q in _pairs(se3, 300):
        write_state(a, p)
        write_state(b, q)
        assert sp.distance(a, b) == pytest.approx(se3.distance(p, q), rel=1e-9, abs=1e-9)
    # the weight really matters: a pure turn of 90 degrees is w_rot * pi / 2 mm
    p = np.array([0.0, 0.0, 100.0, 1.0, 0.0, 0.0, 0.0])
    q = np.array([0.0, 0.0, 100.0, math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0, 0.0])
    write_state(a, p)
    write_state(b, q)
    assert sp.distance(a, b) == pytest.approx(se3.settings.w_rot * math.pi / 2, rel=1e-12)


def test_ompl_interpolation_is_the_se3_motion(se3: SE3Space, ompl_si) -> None:  # type: ignore[no-untyped-def]
    sp, si = ompl_si
    a, b, out = si.allocState(), si.allocState(), si.allocState()
    for p, q in _pairs(se3, 150):
        write_state(a, p)
        write_state(b, q)
        for t in (0.0, 0.25, 0.5, 0.9, 1.0):
            sp.interpolate(a, b, t, out)
            got = read_state(out)
            got[3:] = rot.canonical(got[3:])
            want = se3.interpolate(p, q, t)
            want[3:] = rot.canonical(want[3:])
            np.testing.assert_allclose(got, want, atol=1e-9)


def test_discrete_motion_check_spacing_bounds_point_travel(se3: SE3Space, ompl_si) -> None:  # type: ignore[no-untyped-def]
    """No point of the part moves more than the resolution (5 mm) between OMPL's checks,
    and the bound is nearly tight (the spacing is not needlessly fine)."""
    sp, si = ompl_si
    assert sp.getLongestValidSegmentLength() == pytest.approx(5.0)
    a, b = si.allocState(), si.allocState()
    worst = 0.0
    for p, q in _pairs(se3, 300):
        write_state(a, p)
        write_state(b, q)
        step = sweep_bound(se3, p, q) / sp.validSegmentCount(a, b)
        assert step <= 5.0 + 1e-9
        worst = max(worst, step)
    assert worst > 4.0


def _row(worker: BenchWorker, spec: str, seed: int, source: AssemblySource = SM465, verify: bool = True,
         budget: float = 30.0) -> BenchRow:
    resolution = worker.world(source).assembly.resolution
    return worker.run(BenchJob(source, spec, seed, budget=budget, resolution=resolution, verify=verify))


def test_own_checker_run_on_the_sm465_is_certified(worker: BenchWorker) -> None:
    row = _row(worker, "ompl-rrt-connect:range=60,checker=own", 2)
    assert row.success, row.error
    assert row.planner == "ompl-rrt-connect:range=60,checker=own"
    assert row.verdict == "verified" and row.certified
    assert row.min_clearance_mm > 0.0
    assert row.pose_checks > row.motion_checks > 0 and row.fcl_queries > 0
    assert row.figures["start_tree_nodes"] >= 1 and row.figures["goal_tree_nodes"] >= 1
    # OMPL's simplifier alone shortened the path: treemission smoothed nothing on top
    assert row.smoothed_length_mm < row.figures["unsimplified_length_mm"]
    assert row.raw_length_mm == row.smoothed_length_mm and row.figures["simplify_failed"] == 0
    assert row.smoothed_waypoints >= 2 and row.plan_seconds > 0 and row.smooth_seconds > 0
    assert row.smooth_seconds >= row.figures["simplify_seconds"] > 0


def test_fcl_run_on_the_sm465_counts_its_own_queries(worker: BenchWorker) -> None:
    row = _row(worker, "ompl-rrt-connect:range=60,checker=fcl", 2)
    assert row.success, row.error
    assert row.verdict in ("verified", "penetration", "inconclusive")
    assert row.fcl_queries == row.pose_checks > row.motion_checks > 0


def test_same_seed_same_row_in_one_process(worker: BenchWorker) -> None:
    """OMPL's generators are process-wide; reseeding per run makes a seed's run repeat
    in a long-lived worker, with other seeds run in between."""
    spec = "ompl-rrt-connect:range=60,checker=fcl"

    def fixed(row: BenchRow) -> dict[str, object]:
        return {k: v for k, v in row.to_dict().items() if not is_timing(k) and k != "min_clearance_mm"}

    first = [fixed(_row(worker, spec, s, verify=False)) for s in (1, 3)]
    again = [fixed(_row(worker, spec, s, verify=False)) for s in (3, 1)][::-1]
    assert first == again
    assert first[0] != first[1]


def test_missing_range_is_omplsdefault(worker: BenchWorker, se3: SE3Space) -> None:
    """No range: RRTConnect configures its own, a fifth of the space's maximum extent; the
    run equals one given that range outright."""
    default = _row(worker, "ompl-rrt-connect:checker=fcl,range=default", 1, verify=False)
    assert default.planner == "ompl-rrt-connect:checker=fcl,range=default"
    explicit = 0.2 * ompl_se3_space(se3).getMaximumExtent()
    given = _row(worker, f"ompl-rrt-connect:checker=fcl,range={explicit!r}", 1, verify=False)
    assert default.success and given.success
    for name in ("raw_length_mm", "smoothed_length_mm", "pose_checks"):
        assert getattr(default, name) == getattr(given, name), name
    for name in ("unsimplified_length_mm", "start_tree_nodes", "goal_tree_nodes"):
        assert default.figures[name] == given.figures[name], name
    other = _row(worker, "ompl-rrt-connect:checker=fcl,range=40", 1, verify=False)
    assert other.figures["unsimplified_length_mm"] != default.figures["unsimplified_length_mm"]


def test_problem_file_with_a_goal_region(worker: BenchWorker) -> None:
    """The ring on the hook (TOML, SE3, goal region): the goal is treemission's for the
    seed in either mode (drawn by the workflow with the project's checker, in the part's
    own space, which is OMPL's), and the own-checker path is certified."""
    source = problem_source(PROBLEMS / "ring_on_hook" / "ring_on_hook.toml")
    world = worker.world(source)
    problem = world.problem
    assert isinstance(problem.assembly.goal, OutsideBox) and problem.space.name == "SE3"
    assert world.problem_for("SE3", 4, problem.assembly.resolution) is problem
    want = goal_state(problem.assembly, problem.space, problem.checker(), np.random.default_rng(4))
    for checker in ("fcl", "own"):
        planned = plan(problem, 4, PlanSettings(planner=f"ompl-rrt-connect:checker={checker}",
                                                budget=Budget(iterations=None, seconds=30.0)))
        np.testing.assert_array_equal(planned.smoothed[-1], want)
    row = _row(worker, "ompl-rrt-connect", 1, source=source)
    assert row.success, row.error
    assert row.verdict == "verified"


def test_goal_region_of_an_axially_symmetric_part_keeps_its_axis(worker: BenchWorker) -> None:
    """The mainshaft (R3xS2) with a goal region, the lower half of the working volume: the
    goal OMPL's SE3 view plans to is the one treemission's run of the seed draws in the
    part's own space (the same position and rotation), and lies above the box."""
    base = worker.world(SM465).problem
    assembly = base.assembly
    lo, hi = assembly.volume.lower, assembly.volume.upper
    box = Box(lo, (hi[0], hi[1], (lo[2] + hi[2]) / 2))
    region = Problem(SM465, replace(assembly, goal=OutsideBox(box)))
    native = region.space
    assert native.name == "R3xS2"
    view = World(region).problem_for("SE3", 5, assembly.resolution)
    assert view.space.name == "SE3" and view.checker().space.name == "SE3"
    goal = view.space.from_placement(view.assembly.goal)  # type: ignore[arg-type]
    want = goal_state(region.assembly, native, region.checker(), np.random.default_rng(5))
    np.testing.assert_allclose(goal[:3], want[:3])
    np.testing.assert_allclose(view.space.rotation(goal), native.rotation(want), atol=1e-12)
    assert goal[2] > box.upper[2]


def test_options_traits_and_bad_settings() -> None:
    planner = make_planner("ompl-rrt-connect:range=100,checker=fcl,simplify=false")
    assert isinstance(planner, OmplRRTConnect)
    assert planner.settings == OmplRRTConnectSettings(range=100.0, checker="fcl", simplify=False)
    assert planner_traits(planner) == PlannerTraits(space="SE3", simplifies=False, library="OMPL")
    assert planner_traits(make_planner("ompl-rrt-connect")) == PlannerTraits("SE3", True, "OMPL")
    assert make_planner("ompl-rrt-connect:range=default").settings.range is None  # type: ignore[attr-defined]
    with pytest.raises(InputError, match=r"unknown checker 'mesh'.*own, fcl"):
        make_planner("ompl-rrt-connect:checker=mesh")
    with pytest.raises(InputError, match="range must be a positive"):
        make_planner("ompl-rrt-connect:range=-5")
    with pytest.raises(InputError, match="range must be a number"):
        make_planner("ompl-rrt-connect:range=far")


def test_only_se3_and_an_iteration_budget(sm465_problem: Problem) -> None:
    """On the mainshaft's own R3xS2 space the planner says it plans in SE3 only; in the
    SE3 view, an iteration budget stops OMPL after that many iterations."""
    with pytest.raises(InputError, match="plans in OMPL's SE3 space only; this part moves in R3xS2"):
        plan(sm465_problem, 1, PlanSettings(planner="ompl-rrt-connect"))
    view = World(sm465_problem).problem_for("SE3", 1, 5.0)
    with pytest.raises(PlanningFailedError) as caught:
        plan(view, 1, PlanSettings(planner="ompl-rrt-connect", budget=Budget(iterations=3)))
    assert caught.value.stats.iterations == 3  # type: ignore[union-attr]


def test_graph_is_omplsplanner_data_and_unsimplified_paths_are_smoothed(sm465_problem: Problem) -> None:
    """The graph: RRTConnect's two trees (tags), each a tree rooted at start or goal with
    edges from parent to child, sizes as the figures say. Without ``simplify`` the
    workflow smooths OMPL's raw path with treemission's shortcutting."""
    view = World(sm465_problem).problem_for("SE3", 2, 5.0)
    planned = plan(view, 2, PlanSettings(planner="ompl-rrt-connect:range=60,simplify=false"))
    graph = planned.graph
    assert graph is not None and graph.component_names == ("start tree", "goal tree")
    for name, root in (("start tree", planned.raw[0]), ("goal tree", planned.raw[-1])):
        nodes, parents = graph.subtree(name)
        assert len(nodes) == planned.stats.extra[name.replace(" ", "_") + "_nodes"]
        assert np.count_nonzero(parents < 0) == 1
        np.testing.assert_allclose(nodes[parents < 0][0], root)
    assert "simplify_seconds" not in planned.stats.extra
    assert planned.stats.smoothed_length_mm < planned.stats.raw_length_mm


def test_missing_ompl_is_a_one_line_input_error(monkeypatch: pytest.MonkeyPatch) -> None:
    assert ompl_available()
    monkeypatch.setitem(sys.modules, "ompl.base", None)  # what an absent package looks like to import
    assert not ompl_available()
    with pytest.raises(InputError, match="optional extra 'ompl'") as caught:
        make_planner("ompl-rrt-connect:range=100")
    assert "\n" not in str(caught.value)


def test_a_run_out_of_budget_fails_with_its_counts(worker: BenchWorker) -> None:
    row = _row(worker, "ompl-rrt-connect:range=20,checker=fcl", 1, budget=0.005)
    assert not row.success and row.error == "budget"
    assert row.plan_seconds >= 0.005 and row.pose_checks > 0
    assert math.isnan(row.raw_length_mm) and row.verdict == ""
    assert row.figures["start_tree_nodes"] >= 1
