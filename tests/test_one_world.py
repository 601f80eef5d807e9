"""Planner and MuJoCo see one world: the same obstacles, the floor included, and a path
planned at any resolution the checker accepts is clean in MuJoCo."""

from __future__ import annotations

from dataclasses import replace

import mujoco
import numpy as np
import pytest

from treemission.collision import AssemblyChecker, CollisionSettings, max_resolution
from treemission.errors import InputError, PoseInCollisionError
from treemission.geometry.rotations import from_matrix
from treemission.model.assembly import Assembly, Box, Placement
from treemission.model.source import AssemblySource
from treemission.spaces import MotionSpace
from treemission.workflow import PlanSettings, Problem, plan, verify

SOURCE = AssemblySource(builtin="sm465")


@pytest.fixture(scope="module")
def model(sm465_problem: Problem) -> mujoco.MjModel:
    return sm465_problem.model


def _mujoco_obstacles(model: mujoco.MjModel, moving: str) -> set[str]:
    """Names of what the moving body can collide with: each body holding a colliding
    geom, and each colliding geom of the world body by its own name (the floor)."""
    names: set[str] = set()
    moving_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, moving)
    for g in range(model.ngeom):
        if model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0:
            continue
        body = int(model.geom_bodyid[g])
        if body == moving_id:
            continue
        names.add(model.geom(g).name if body == 0 else model.body(body).name)
    return names


def test_both_engines_hold_the_same_obstacles(model: mujoco.MjModel, sm465: Assembly,
                                              sm465_checker: AssemblyChecker) -> None:
    assert _mujoco_obstacles(model, sm465.moving.name) == set(sm465_checker.obstacle_names) == set(
        sm465.obstacle_names)
    assert "floor" in sm465.obstacle_names


def test_the_floors_agree(model: mujoco.MjModel, sm465: Assembly) -> None:
    floor = model.geom("floor")
    assert floor.type[0] == mujoco.mjtGeom.mjGEOM_PLANE
    assert sm465.floor is not None
    assert floor.pos[2] * 1000.0 == pytest.approx(sm465.floor.height)


def _goal(space: MotionSpace, pose: tuple[float, ...]) -> Placement:
    state = space.from_poses(np.asarray([pose]))[0]
    quat = from_matrix(space.rotation(state))
    return Placement(tuple(state[:3]), tuple(float(v) for v in quat))  # type: ignore[arg-type]


@pytest.mark.parametrize("goal", [(0.0, 0.0, -300.0, 0.0, 0.0), (0.0, 250.0, 40.0, np.pi / 2, 0.0)])
def test_a_goal_in_the_floor_is_refused(sm465: Assembly, sm465_space: MotionSpace,
                                        goal: tuple[float, ...]) -> None:
    # the working volume reaches below the floor here, so that the floor is what refuses it
    (x0, _, _), (x1, _, z1) = sm465.volume.lower, sm465.volume.upper
    volume = Box((x0, -300.0, -400.0), (x1, 300.0, z1))
    problem = Problem(SOURCE, replace(sm465, goal=_goal(sm465_space, goal), volume=volume))
    with pytest.raises(PoseInCollisionError, match="floor"):
        plan(problem, 1)


def test_a_goal_outside_the_working_volume_is_refused(sm465: Assembly, sm465_space: MotionSpace) -> None:
    problem = Problem(SOURCE, replace(sm465, goal=_goal(sm465_space, (0.0, 0.0, 5000.0, 0.0, 0.0))))
    with pytest.raises(InputError, match="outside the working volume"):
        plan(problem, 1)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_path_at_the_largest_resolution_is_clean_in_mujoco(sm465_problem: Problem, sm465: Assembly,
                                                             sm465_space: MotionSpace, seed: int) -> None:
    resolution = max_resolution(sm465.moving)
    settings = PlanSettings(collision=CollisionSettings(resolution=resolution))
    report = verify(sm465_problem, plan(sm465_problem, seed, settings))
    assert report.ok, report.failure_message()
    assert report.min_clearance > 0.9  # the planner's 1 mm margin, less MuJoCo's polygon slack
