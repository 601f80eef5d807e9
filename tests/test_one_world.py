"""Planner and MuJoCo see one world: the same obstacles, the floor included, and a path
planned at any resolution the checker accepts is clean in MuJoCo."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from treemission.collision import CollisionSettings, TransmissionCollisionChecker, max_resolution
from treemission.errors import InputError, PoseInCollisionError
from treemission.assemblies.sm465.geometry import Transmission
from treemission.mjcf import MAINSHAFT_BODY, build_model
from treemission.pipeline import PlanSettings, plan_removal
from treemission.problem import RemovalProblem, default_goal, default_start
from treemission.replay import verify_path


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return build_model()


def _mujoco_obstacles(model: mujoco.MjModel) -> set[str]:
    """Names of what the moving body can collide with: each body holding a colliding
    geom, and each colliding geom of the world body by its own name (the floor)."""
    names: set[str] = set()
    moving = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, MAINSHAFT_BODY)
    for g in range(model.ngeom):
        if model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0:
            continue
        body = int(model.geom_bodyid[g])
        if body == moving:
            continue
        names.add(model.geom(g).name if body == 0 else model.body(body).name)
    return names


def test_both_engines_hold_the_same_obstacles(model: mujoco.MjModel) -> None:
    checker = TransmissionCollisionChecker()
    assert _mujoco_obstacles(model) == set(checker.obstacle_names) == {"countershaft", "case", "floor"}


def test_the_floors_agree(model: mujoco.MjModel) -> None:
    floor = model.geom("floor")
    assert floor.type[0] == mujoco.mjtGeom.mjGEOM_PLANE
    top = float(Transmission().floor.bounds[1, 2])
    assert floor.pos[2] * 1000.0 == pytest.approx(top) == Transmission().spec.case.bottom


@pytest.mark.parametrize("goal", [(0.0, 0.0, -300.0, 0.0, 0.0), (0.0, 250.0, 40.0, np.pi / 2, 0.0)])
def test_a_goal_in_the_floor_is_refused(goal: tuple[float, float, float, float, float]) -> None:
    with pytest.raises(PoseInCollisionError, match="floor"):
        plan_removal(RemovalProblem(default_start(), goal), seed=1)


def test_a_goal_outside_the_working_volume_is_refused() -> None:
    with pytest.raises(InputError, match="outside the working volume"):
        plan_removal(RemovalProblem(default_start(), (0.0, 0.0, 5000.0, 0.0, 0.0)), seed=1)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_path_at_the_largest_resolution_is_clean_in_mujoco(model: mujoco.MjModel, seed: int) -> None:
    resolution = max_resolution(Transmission())
    settings = PlanSettings(collision=CollisionSettings(resolution=resolution))
    outcome = plan_removal(RemovalProblem(default_start(), default_goal()), seed, settings)
    report = verify_path(outcome.path, model=model)
    assert report.ok, report.failure_message()
    assert report.min_clearance > 0.9  # the planner's 1 mm margin, less MuJoCo's polygon slack
