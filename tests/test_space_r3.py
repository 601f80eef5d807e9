"""The translation-only space R3: the part keeps its start orientation; metric, motions,
sampling, poses, path files, and both of treemission's planners in it."""

from __future__ import annotations

import dataclasses
import itertools
import math
from pathlib import Path

import manifold3d
import numpy as np
import pytest
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st

from treemission.errors import InputError
from treemission.geometry import rotations as rot
from treemission.io.pathfile import load_path, save_path
from treemission.model.assembly import Assembly, Box, MassProperties, MovingPart, Placement, StaticPart
from treemission.model.source import AssemblySource
from treemission.planning import Budget
from treemission.planning.plan import Plan
from treemission.spaces import SPACES, R3Space, SpaceSettings, densify, space_for, sweep_bound
from treemission.workflow import PlanSettings, Problem, plan, verify

TURN = tuple(float(v) for v in rot.from_axis_angle(np.array([0.0, 0.0, 1.0]), math.pi / 2))
"""A quarter turn about z: the orientation the tests' part keeps."""

SETTINGS = SpaceSettings(lower=(-100.0, -100.0, 0.0), upper=(100.0, 100.0, 200.0), step_size=20.0,
                         step_size_rot=0.15, w_rot=165.0, fixed=TURN)  # type: ignore[arg-type]
SPACE = R3Space(SETTINGS, reach=40.0)
seeds = st.integers(0, 2**32 - 1)


def test_r3_is_registered_and_needs_its_orientation() -> None:
    assert SPACES["R3"] is R3Space and SPACE.dim == 3 and SPACE.pose_layout == ("x", "y", "z")
    with pytest.raises(InputError, match="R3 space keeps one orientation"):
        R3Space(dataclasses.replace(SETTINGS, fixed=None), reach=40.0)
    with pytest.raises(InputError, match="must be a unit quaternion"):
        dataclasses.replace(SETTINGS, fixed=(1.0, 1.0, 0.0, 0.0))


@given(seed=seeds)
@settings(max_examples=40, deadline=None)
def test_metric_motion_and_steps_are_euclidean(seed: int) -> None:
    rng = np.random.default_rng(seed)
    a, b = SPACE.sample(rng), SPACE.sample(rng)
    assert a.shape == (3,) and SPACE.settings.lower[0] <= a[0] <= SPACE.settings.upper[0]
    assert SPACE.distance(a, b) == pytest.approx(float(np.linalg.norm(a - b)), rel=1e-12)
    assert SPACE.distances(np.stack([a, b]), b) == pytest.approx([SPACE.distance(a, b), 0.0], abs=1e-12)
    states = SPACE.interpolate(a, b, np.linspace(0.0, 1.0, 11))
    assert np.array_equal(states[0], a) and np.array_equal(states[-1], b)
    assert np.allclose([SPACE.distance(p, q) for p, q in itertools.pairwise(states)], SPACE.distance(a, b) / 10)
    assert np.array_equal(SPACE.interpolate(a, b, 0.5), states[5]) or np.allclose(SPACE.interpolate(a, b, 0.5),
                                                                                    states[5], atol=1e-12)
    step = SPACE.steer(a, b)
    assert SPACE.distance(a, step) == pytest.approx(min(20.0, SPACE.distance(a, b)), rel=1e-9)
    # The part never turns: the sweep bound is the travel, and it bounds every point.
    assert SPACE.turn(a, b) == 0.0 and sweep_bound(SPACE, a, b) == pytest.approx(SPACE.distance(a, b))
    points = rng.uniform(-40.0, 40.0, (20, 3)) / math.sqrt(3.0)
    r = SPACE.rotation(a)
    moved = [points @ r.T + q for q in SPACE.interpolate(a, b, np.linspace(0.0, 1.0, 7))]
    assert max(float(np.max(np.linalg.norm(m - moved[0], axis=1))) for m in moved) <= sweep_bound(SPACE, a, b) + 1e-9


def test_every_state_has_the_fixed_orientation() -> None:
    states = SPACE.sample(np.random.default_rng(1))[None, :].repeat(4, axis=0)
    turn = rot.to_matrix(np.asarray(TURN))
    assert np.allclose(SPACE.rotation(states[0]), turn)
    assert np.allclose(SPACE.rotations(states), turn) and SPACE.rotations(states).shape == (4, 3, 3)
    assert np.allclose(SPACE.quaternions(states), TURN) and SPACE.quaternions(states).shape == (4, 4)
    assert np.allclose(SPACE.world_axes(states, np.array([1.0, 0.0, 0.0])), [0.0, 1.0, 0.0])
    assert np.allclose(SPACE.display_rotations(states), turn)
    assert np.array_equal(SPACE.turns(states[:-1], states[1:]), np.zeros(3))
    # MuJoCo's free joint gets the fixed quaternion at every frame.
    from treemission.sim.replay.body import state_qpos

    qpos = state_qpos(SPACE, states)
    assert qpos.shape == (4, 7) and np.allclose(qpos[:, 3:], TURN)


def test_placements_of_another_orientation_are_refused() -> None:
    assert np.array_equal(SPACE.from_placement(Placement((1.0, 2.0, 3.0), TURN)), [1.0, 2.0, 3.0])  # type: ignore
    flipped = Placement((1.0, 2.0, 3.0), tuple(-v for v in TURN))  # type: ignore[arg-type]
    assert np.array_equal(SPACE.from_placement(flipped), [1.0, 2.0, 3.0])  # the same orientation
    with pytest.raises(InputError, match=r"turns the part to \(1, 0, 0, 0\), 90 degrees from the orientation"):
        SPACE.from_placement(Placement((1.0, 2.0, 3.0)))


def test_poses_are_positions_and_a_path_file_round_trips(tmp_path: Path) -> None:
    states = np.array([[0.0, 0.0, 10.0], [5.5, -2.25, 10.0], [60.0, 0.0, 1e-7]])
    assert np.array_equal(R3Space.to_poses(states), states) and np.array_equal(R3Space.from_poses(states), states)
    assert R3Space.pose_fault(states) is None
    dense = densify(SPACE, states, 1.0)
    assert float(np.max(np.linalg.norm(np.diff(dense, axis=0), axis=1))) <= 1.0 + 1e-12
    source = AssemblySource(builtin="sm465")
    written = save_path(Plan(source=source, space="R3", seed=4, raw=states, smoothed=states[[0, 2]]),
                        tmp_path / "r3.json")
    assert written.file is not None
    back = load_path(written.file).plan
    assert back.space == "R3" and back.seed == 4
    np.testing.assert_array_equal(back.raw, states)
    np.testing.assert_array_equal(back.smoothed, states[[0, 2]])


def _box(lower: tuple[float, float, float], upper: tuple[float, float, float]) -> manifold3d.Manifold:
    size = np.subtract(upper, lower)
    return manifold3d.Manifold.cube(size.tolist()).translate(list(lower))


def _mesh(solid: manifold3d.Manifold) -> trimesh.Trimesh:
    m = solid.to_mesh()
    return trimesh.Trimesh(np.asarray(m.vert_properties)[:, :3], np.asarray(m.tri_verts), process=True)


def _pocket() -> Assembly:
    """A block (30 x 10 x 10 mm, turned a quarter about z) in a pocket open towards +x
    that leaves it 2 mm each side: it can only slide out along +x without turning."""
    pocket = _mesh(_box((-30.0, -25.0, -15.0), (20.0, 25.0, 15.0)) - _box((-10.0, -17.0, -7.0), (40.0, 17.0, 7.0)))
    block = _mesh(_box((-15.0, -5.0, -5.0), (15.0, 5.0, 5.0)))
    mass = MassProperties(0.02, (0.0, 0.0, 0.0), (1e-6, 1e-6, 1e-6))
    return Assembly(name="pocket", static=(StaticPart("pocket", pocket),),
                    moving=MovingPart("block", block, mass), start=Placement((0.0, 0.0, 0.0), TURN),  # type: ignore
                    goal=Placement((70.0, 0.0, 0.0), TURN), volume=Box((-20.0, -40.0, -40.0), (100.0, 40.0, 40.0)),  # type: ignore
                    resolution=2.0, clearance=0.5, space="R3")


@pytest.mark.parametrize("planner", ["rrt-connect", "lazy-prm"])
def test_planners_take_a_block_out_of_a_pocket_without_turning(planner: str) -> None:
    assembly = _pocket()
    problem = Problem(AssemblySource(builtin="pocket"), assembly)
    assert problem.space.name == "R3" and space_for(assembly).name == "R3"
    planned = plan(problem, seed=1, settings=PlanSettings(planner=planner))
    assert planned.space == "R3" and planned.smoothed.shape[1] == 3
    np.testing.assert_array_equal(planned.smoothed[0], [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(planned.smoothed[-1], [70.0, 0.0, 0.0])
    # Densely, every state keeps the clearance, at the one orientation.
    checker = problem.checker()
    dense = densify(problem.space, planned.smoothed, 0.25)
    assert all(checker.is_free(q) for q in dense)
    # The pocket's walls leave the block 2 mm: in y and z it stays within them inside.
    inside = dense[dense[:, 0] < 25.0]
    assert np.all(np.abs(inside[:, 1]) <= 2.0) and np.all(np.abs(inside[:, 2]) <= 2.0)
    report = verify(problem, planned)
    assert report.ok and report.penetrating_contacts == 0 and report.space == "R3"


def test_a_goal_at_another_orientation_is_refused_before_planning() -> None:
    assembly = dataclasses.replace(_pocket(), goal=Placement((70.0, 0.0, 0.0)))
    with pytest.raises(InputError, match="keeps in the translation-only R3 space"):
        plan(Problem(AssemblySource(builtin="pocket"), assembly), seed=1)


def test_the_ompl_planner_refuses_r3_in_one_line() -> None:
    pytest.importorskip("ompl")
    from treemission.planning import make_planner

    problem = Problem(AssemblySource(builtin="pocket"), _pocket())
    with pytest.raises(InputError, match="plans in OMPL's SE3 space only; this part moves in R3"):
        make_planner("ompl-rrt-connect").solve(problem.space, problem.checker(), np.zeros(3), np.ones(3),
                                               np.random.default_rng(1), Budget())
