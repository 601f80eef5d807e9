"""Seeds 1..20 succeed on the built-in SM-465, and each smoothed path is free when
replayed at 0.25 mm, and MuJoCo's own contact detection finds no penetration along it
at 0.5 mm.

The FCL replay samples the path densely on its own (independent of the planner's
coarse and fine samples) and asks about the part itself, without margin.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from treemission.assemblies.source import AssemblySource
from treemission.collision import AssemblyChecker
from treemission.model.assembly import Assembly
from treemission.sim.mjcf import build_model
from treemission.sim.replay import verify_path
from treemission.spaces import MotionSpace, densify
from treemission.workflow.plan import plan_removal


@pytest.fixture(scope="module")
def model(sm465: Assembly) -> mujoco.MjModel:
    return build_model(sm465)


@pytest.mark.parametrize("seed", range(1, 21))
def test_seed_plans_a_free_smoothed_path(seed: int, sm465: Assembly, sm465_space: MotionSpace,
                                         sm465_checker: AssemblyChecker, model: mujoco.MjModel) -> None:
    space, checker = sm465_space, sm465_checker
    outcome = plan_removal(sm465, space, seed, AssemblySource(builtin="sm465"), checker=checker)
    smoothed = space.from_poses(outcome.path.smoothed)
    assert np.allclose(smoothed[0], space.from_placement(sm465.start))
    assert np.allclose(smoothed[-1], space.from_placement(sm465.goal))  # type: ignore[arg-type]
    dense = densify(space, smoothed, 0.25)
    hits = [i for i, q in enumerate(dense) if not checker.is_free(q)]
    assert hits == [], f"seed {seed}: {len(hits)} of {len(dense)} replay samples collide"
    assert outcome.path.stats["smoothed_length_mm"] <= outcome.path.stats["raw_length_mm"]
    report = verify_path(outcome.path, space, model=model)
    assert report.ok and report.penetrating_contacts == 0, report.failure_message()
    assert report.min_clearance >= checker.settings.fine_margin - 1e-6  # the clearance the planner keeps
