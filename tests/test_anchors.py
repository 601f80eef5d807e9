"""Clearances measured on a motion bound the clearance of its other states, and a
checker that judges samples from them gives the verdicts of one that measures them all."""

from __future__ import annotations

from pathlib import Path

import fcl
import numpy as np
import pytest

from treemission.assemblies.source import problem_source
from treemission.collision.anchors import Anchors
from treemission.spaces import sweep_bound
from treemission.workflow import load_problem
from treemission.workflow.problem import Problem

ROOT = Path(__file__).resolve().parent.parent


def _problem(name: str) -> Problem:
    return load_problem(problem_source(ROOT / "problems" / name / f"{name}.cfg"))


def test_the_bound_is_the_best_measured_clearance_less_the_travel() -> None:
    anchors = Anchors(sweep=100.0)
    assert anchors.bound(0.5) == -np.inf and not anchors.proves(anchors.bound(0.5), 0.0)
    anchors.add(0.0, 30.0)
    anchors.add(1.0, 5.0)
    anchors.add(0.5, 0.0)  # touching: bounds nothing
    assert len(anchors) == 2
    assert anchors.bound(0.1) == pytest.approx(20.0)
    assert anchors.bound(0.9) == pytest.approx(max(30.0 - 90.0, 5.0 - 10.0))
    assert anchors.proves(anchors.bound(0.2), 9.9) and not anchors.proves(anchors.bound(0.2), 10.0)


def _clearance(problem: Problem, q: np.ndarray) -> float:
    """The part's distance to every obstacle at ``q``, straight from python-fcl."""
    space = problem.space
    part = problem.assembly.moving.collision
    model = fcl.BVHModel()
    model.beginModel(len(part.vertices), len(part.faces))
    model.addSubModel(np.asarray(part.vertices, dtype=np.float64), np.asarray(part.faces, dtype=np.int32))
    model.endModel()
    moving = fcl.CollisionObject(model, fcl.Transform(space.rotation(q), q[:3]))
    checker = problem.checker(problem.collision_settings())
    return min(fcl.distance(moving, other, fcl.DistanceRequest(), fcl.DistanceResult())
               for other in checker._queried.values())


@pytest.mark.parametrize("name", ["cubicles", "bent_rod"])
def test_a_measured_clearance_bounds_the_states_near_it(name: str) -> None:
    """The premise of the anchors: along a motion, the clearance falls no faster than the
    sweep bound times the change of the parameter."""
    problem = _problem(name)
    space = problem.space
    rng = np.random.default_rng(3)
    start = space.from_placement(problem.assembly.start)
    checked = 0
    for _ in range(40):
        b = space.interpolate(start, space.sample(rng), 0.3)
        sweep = sweep_bound(space, start, b)
        ts = np.linspace(0.0, 1.0, 9)
        states = space.interpolate(start, b, ts)
        clear = [_clearance(problem, q) for q in states]
        for i, ci in enumerate(clear):
            if ci <= 0.0:
                continue
            anchors = Anchors(sweep)
            anchors.add(float(ts[i]), ci)
            for j, cj in enumerate(clear):
                assert cj >= anchors.bound(float(ts[j])) - 1e-6 * (1.0 + sweep)
                checked += 1
    assert checked > 100


@pytest.mark.parametrize("name", ["cubicles", "bent_rod", "twist", "house", "tubes"])
def test_judging_from_anchors_gives_the_verdicts_of_measuring_every_sample(name: str) -> None:
    """Also where the obstacles are closed solids (house, tubes), so that a sample the
    anchors prove apart skips the containment test."""
    problem = _problem(name)
    anchored = problem.checker(problem.collision_settings()).fresh()
    assert anchored._anchored, "an SE3 mesh part with no pre-check is judged from anchors"
    measuring = anchored.fresh()
    measuring._anchored = False
    space = problem.space
    rng = np.random.default_rng(7)
    nodes = [space.from_placement(problem.assembly.start)]
    verdicts = []
    for _ in range(150):
        a = nodes[int(rng.integers(len(nodes)))]
        b = space.interpolate(a, space.sample(rng), 0.25)
        verdict = anchored.is_motion_valid(a, b)
        assert verdict == measuring.is_motion_valid(a, b)
        verdicts.append(verdict)
        if verdict:
            nodes.append(b)
    assert any(verdicts) and not all(verdicts)
    assert anchored.counters.inferred > 0
    assert anchored.counters.fcl < measuring.counters.fcl


def test_a_part_with_a_grower_is_not_judged_from_anchors(sm465_problem) -> None:  # type: ignore[no-untyped-def]
    """The SM-465's mainshaft tests margins on grown copies, which measure no distance."""
    assert not sm465_problem.checker(sm465_problem.collision_settings())._anchored

