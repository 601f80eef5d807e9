"""Seeds 1..20 succeed, and each smoothed path is free when replayed at 0.25 mm, and
MuJoCo's own contact detection finds no penetration along it at 0.5 mm.

The FCL replay samples the path densely on its own (independent of the planner's
coarse and fine samples) and asks about the shaft itself, without margin.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from treemission.collision import TransmissionCollisionChecker
from treemission.mjcf import build_model
from treemission.path import densify
from treemission.pipeline import plan_removal
from treemission.problem import RemovalProblem, default_goal, default_start
from treemission.replay import verify_path


@pytest.fixture(scope="module")
def checker() -> TransmissionCollisionChecker:
    return TransmissionCollisionChecker()


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return build_model()


@pytest.mark.parametrize("seed", range(1, 21))
def test_seed_plans_a_free_smoothed_path(seed: int, checker: TransmissionCollisionChecker,
                                         model: mujoco.MjModel) -> None:
    outcome = plan_removal(RemovalProblem(default_start(), default_goal()), seed, checker=checker)
    smoothed = outcome.path.smoothed
    assert np.allclose(smoothed[0], default_start()) and np.allclose(smoothed[-1], default_goal())
    dense = densify(smoothed, 0.25, checker.reach)
    hits = [i for i, q in enumerate(dense) if not checker.is_free(q)]
    assert hits == [], f"seed {seed}: {len(hits)} of {len(dense)} replay samples collide"
    assert outcome.path.stats["smoothed_length_mm"] <= outcome.path.stats["raw_length_mm"]
    report = verify_path(outcome.path, model=model)
    assert report.ok and report.penetrating_contacts == 0, report.failure_message()
    assert report.min_clearance >= checker.settings.fine_margin - 1e-6  # the clearance the planner keeps
