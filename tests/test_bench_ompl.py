"""The OMPL peer planner of ``treemission bench``: OMPL's SE3 agrees with treemission's
SE3 space (metric, interpolation, the discrete motion check's spacing), and real OMPL
runs on the SM-465 and on a problem file, in both checker modes."""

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
from treemission.bench.ompl_peer import (
    _problem_states,
    fcl_segment_fraction,
    ompl_available,
    ompl_se3_space,
    read_state,
    run_ompl,
    write_state,
)
from treemission.bench.rows import TIMING_FIELDS, BenchJob, BenchRow, PlannerSpec
from treemission.bench.worker import BenchWorker
from treemission.collision import AssemblyChecker, CollisionSettings
from treemission.errors import InputError
from treemission.geometry import rotations as rot
from treemission.model.assembly import Box, OutsideBox
from treemission.model.source import AssemblySource
from treemission.spaces import SE3Space, space_for, sweep_bound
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


def _row(worker: BenchWorker, spec: PlannerSpec, seed: int, source: AssemblySource = SM465, verify: bool = True,
         budget: float = 30.0) -> BenchRow:
    resolution = worker.world(source).assembly.resolution
    return worker.run(BenchJob(source, spec, seed, budget=budget, resolution=resolution, verify=verify))


def test_own_checker_run_on_the_sm465_is_certified(worker: BenchWorker) -> None:
    row = _row(worker, PlannerSpec("ompl", "own", 60.0), 2)
    assert row.success, row.error
    assert row.planner == "ompl/own/range 60"
    assert row.verdict == "verified" and row.certified
    assert row.min_clearance_mm > 0.0
    assert row.pose_checks > row.motion_checks > 0 and row.fcl_queries > 0
    assert row.start_tree_nodes >= 1 and row.goal_tree_nodes >= 1
    assert row.smoothed_length_mm < row.raw_length_mm
    assert row.smoothed_waypoints >= 2 and row.plan_seconds > 0 and row.smooth_seconds > 0


def test_fcl_run_on_the_sm465_counts_its_own_queries(worker: BenchWorker) -> None:
    row = _row(worker, PlannerSpec("ompl", "fcl", 60.0), 2)
    assert row.success, row.error
    assert row.verdict in ("verified", "penetration", "inconclusive")
    assert row.fcl_queries == row.pose_checks > row.motion_checks > 0


def test_same_seed_same_row_in_one_process(worker: BenchWorker) -> None:
    """OMPL's generators are process-wide; reseeding per run makes a seed's run repeat
    in a long-lived worker, with other seeds run in between."""
    spec = PlannerSpec("ompl", "fcl", 60.0)

    def fixed(row: BenchRow) -> dict[str, object]:
        return {k: v for k, v in row.to_dict().items() if k not in TIMING_FIELDS and k != "min_clearance_mm"}

    first = [fixed(_row(worker, spec, s, verify=False)) for s in (1, 3)]
    again = [fixed(_row(worker, spec, s, verify=False)) for s in (3, 1)][::-1]
    assert first == again
    assert first[0] != first[1]


def test_missing_range_is_omplsdefault(worker: BenchWorker, se3: SE3Space) -> None:
    """No range: RRTConnect configures its own, a fifth of the space's maximum extent; the
    run equals one given that range outright."""
    default = _row(worker, PlannerSpec("ompl", "fcl", None), 1, verify=False)
    assert default.planner == "ompl/fcl/default range"
    explicit = 0.2 * ompl_se3_space(se3).getMaximumExtent()
    given = _row(worker, PlannerSpec("ompl", "fcl", explicit), 1, verify=False)
    assert default.success and given.success
    for name in ("raw_length_mm", "smoothed_length_mm", "pose_checks", "start_tree_nodes", "goal_tree_nodes"):
        assert getattr(default, name) == getattr(given, name), name
    other = _row(worker, PlannerSpec("ompl", "fcl", 40.0), 1, verify=False)
    assert other.raw_length_mm != default.raw_length_mm


def test_problem_file_with_a_goal_region(worker: BenchWorker) -> None:
    """The ring on the hook (TOML, SE3, goal region): the goal is treemission's for the
    seed, drawn in either mode, and the own-checker path is certified."""
    source = problem_source(PROBLEMS / "ring_on_hook" / "ring_on_hook.toml")
    assembly = worker.world(source).assembly
    assert isinstance(assembly.goal, OutsideBox)
    space = space_for(assembly, kind="SE3")
    assert isinstance(space, SE3Space)
    settings = CollisionSettings(resolution=assembly.resolution, clearance=min(1.0, assembly.resolution / 2))
    own = AssemblyChecker(assembly, space, settings)
    _, with_own = _problem_states(assembly, space, 4, settings, own)
    _, without = _problem_states(assembly, space, 4, settings, None)
    np.testing.assert_array_equal(with_own, without)
    row = _row(worker, PlannerSpec("ompl", "own", None), 1, source=source)
    assert row.success, row.error
    assert row.verdict == "verified"


def test_goal_region_of_an_axially_symmetric_part_keeps_its_axis(worker: BenchWorker) -> None:
    """The mainshaft (R3xS2) with a goal region, the lower half of the working volume: the
    goal drawn in its own space, turned into SE3, is treemission's goal for the seed (the
    same position and rotation) and lies above the box."""
    assembly = worker.world(SM465).assembly
    lo, hi = assembly.volume.lower, assembly.volume.upper
    box = Box(lo, (hi[0], hi[1], (lo[2] + hi[2]) / 2))
    region = replace(assembly, goal=OutsideBox(box))
    native = space_for(region)
    assert native.name == "R3xS2"
    space = space_for(region, kind="SE3")
    assert isinstance(space, SE3Space)
    settings = CollisionSettings()
    _, goal = _problem_states(region, space, 5, settings, None)
    want = goal_state(region, native, AssemblyChecker(region, native, settings), np.random.default_rng(5))
    np.testing.assert_allclose(goal[:3], want[:3])
    np.testing.assert_allclose(space.rotation(goal), native.rotation(want), atol=1e-12)
    assert goal[2] > box.upper[2]


def test_bad_settings_are_input_errors(worker: BenchWorker) -> None:
    world = worker.world(SM465)
    with pytest.raises(InputError, match=r"unknown checker 'mesh'.*own, fcl"):
        run_ompl(world, BenchJob(SM465, PlannerSpec("ompl", "mesh"), 1))
    with pytest.raises(InputError, match="range must be a positive"):
        run_ompl(world, BenchJob(SM465, PlannerSpec("ompl", "own", -5.0), 1))


def test_missing_ompl_is_an_input_error(worker: BenchWorker, monkeypatch: pytest.MonkeyPatch) -> None:
    assert ompl_available()
    monkeypatch.setitem(sys.modules, "ompl.base", None)  # what an absent package looks like to import
    assert not ompl_available()
    with pytest.raises(InputError, match="optional extra 'ompl'"):
        run_ompl(worker.world(SM465), BenchJob(SM465, PlannerSpec("ompl"), 1))


def test_a_run_out_of_budget_fails_with_its_counts(worker: BenchWorker) -> None:
    row = _row(worker, PlannerSpec("ompl", "fcl", 20.0), 1, budget=0.005)
    assert not row.success and row.error in ("budget", "approximate")
    assert row.plan_seconds >= 0.005 and row.pose_checks > 0
    assert math.isnan(row.raw_length_mm) and row.verdict == ""
