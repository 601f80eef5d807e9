"""Seeds 1..20 succeed on the built-in SM-465 (1..3 in the default suite, the rest with
``-m slow``), each smoothed path is free when replayed at 0.25 mm, and MuJoCo's own
contact detection finds no penetration along it at 0.5 mm.

The FCL replay samples the path densely on its own (independent of the planner's
samples) and asks about the part itself, without margin.
"""

from __future__ import annotations

import numpy as np
import pytest

from treemission.collision import AssemblyChecker
from treemission.model.assembly import Assembly
from treemission.spaces import MotionSpace, densify
from treemission.workflow import Problem, plan, verify


@pytest.mark.parametrize("seed", [*range(1, 4), *(pytest.param(s, marks=pytest.mark.slow) for s in range(4, 21))])
def test_seed_plans_a_free_smoothed_path(seed: int, sm465_problem: Problem, sm465: Assembly,
                                         sm465_space: MotionSpace, sm465_checker: AssemblyChecker) -> None:
    space, checker = sm465_space, sm465_checker
    planned = plan(sm465_problem, seed, checker=checker)
    smoothed = planned.smoothed
    assert np.allclose(smoothed[0], space.from_placement(sm465.start))
    assert np.allclose(smoothed[-1], space.from_placement(sm465.goal))  # type: ignore[arg-type]
    dense = densify(space, smoothed, 0.25)
    hits = [i for i, q in enumerate(dense) if not checker.is_free(q)]
    assert hits == [], f"seed {seed}: {len(hits)} of {len(dense)} replay samples collide"
    assert planned.stats.smoothed_length_mm <= planned.stats.raw_length_mm
    report = verify(sm465_problem, planned)
    assert report.ok and report.penetrating_contacts == 0, report.failure_message()
    assert report.min_clearance >= checker.settings.fine_margin - 1e-6  # the clearance the planner keeps
