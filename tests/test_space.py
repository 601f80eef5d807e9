"""The state spaces own the state: metric, interpolation, sampling, motion bound, poses."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from treemission.geometry import rotations as rot
from treemission.geometry.sphere import minimal_rotation
from treemission.model.assembly import Box, Placement
from treemission.spaces import R3S2Space, SE3Space, SpaceSettings, densify, frame_count, sweep_bound

SETTINGS = SpaceSettings(lower=(-100.0, -100.0, 0.0), upper=(100.0, 100.0, 200.0), step_size=20.0,
                         step_size_rot=0.15, w_rot=165.0)
SPACES = [R3S2Space(SETTINGS, reach=166.0), SE3Space(SETTINGS, reach=166.0)]
seeds = st.integers(0, 2**32 - 1)


def _pair(space: R3S2Space | SE3Space, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return space.sample(rng), space.sample(rng)


@pytest.mark.parametrize("space", SPACES, ids=lambda s: s.name)
@given(seed=seeds)
@settings(max_examples=60, deadline=None)
def test_metric_is_symmetric_and_zero_only_for_equal_states(space: R3S2Space | SE3Space, seed: int) -> None:
    a, b = _pair(space, seed)
    assert space.distance(a, b) == pytest.approx(space.distance(b, a), abs=1e-9)
    assert space.distance(a, a) == pytest.approx(0.0, abs=1e-6)
    assert space.distance(a, b) > 0
    assert space.distances(np.stack([a, b]), b)[0] == pytest.approx(space.distance(a, b), rel=1e-6, abs=1e-6)


@pytest.mark.parametrize("space", SPACES, ids=lambda s: s.name)
@given(seed=seeds)
@settings(max_examples=60, deadline=None)
def test_interpolation_hits_both_ends_and_stays_on_the_manifold(space: R3S2Space | SE3Space, seed: int) -> None:
    a, b = _pair(space, seed)
    ts = np.linspace(0.0, 1.0, 11)
    states = space.interpolate(a, b, ts)
    assert np.array_equal(states[0], a) and np.array_equal(states[-1], b)
    rot_part = states[:, 3:]
    assert np.allclose(np.linalg.norm(rot_part, axis=1), 1.0)
    # Constant speed: equal fractions, equal steps in the metric.
    steps = [space.distance(p, q) for p, q in itertools.pairwise(states)]
    assert np.allclose(steps, space.distance(a, b) / 10, rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("space", SPACES, ids=lambda s: s.name)
@given(seed=seeds)
@settings(max_examples=40, deadline=None)
def test_sweep_bound_bounds_every_point_of_the_part(space: R3S2Space | SE3Space, seed: int) -> None:
    rng = np.random.default_rng(seed)
    a, b = _pair(space, seed)
    points = rng.standard_normal((50, 3))
    points *= space.reach / np.linalg.norm(points, axis=1, keepdims=True) * rng.random((50, 1))
    states = space.interpolate(a, b, np.linspace(0.0, 1.0, 201))
    if isinstance(space, R3S2Space):
        # The state fixes the part only up to a roll about its axis, which moves no point
        # of an axially symmetric part's solid: follow its points without rolling.
        start = space.rotation(a)
        rotations = np.stack([minimal_rotation(a[3:6], s[3:6]) @ start for s in states])
    else:
        rotations = space.rotations(states)
    world = np.einsum("kij,pj->kpi", rotations, points) + states[:, None, :3]
    travel = np.sum(np.linalg.norm(np.diff(world, axis=0), axis=2), axis=0)
    assert np.all(travel <= sweep_bound(space, a, b) * (1 + 1e-9) + 1e-9)


@pytest.mark.parametrize("space", SPACES, ids=lambda s: s.name)
def test_steer_respects_both_step_limits(space: R3S2Space | SE3Space) -> None:
    rng = np.random.default_rng(3)
    for _ in range(50):
        a, b = space.sample(rng), space.sample(rng)
        c = space.steer(a, b)
        assert np.linalg.norm(c[:3] - a[:3]) <= SETTINGS.step_size + 1e-9
        assert space.turns(a[None], c[None])[0] <= SETTINGS.step_size_rot + 1e-9
    near = space.interpolate(a, b, 1e-4)
    assert np.array_equal(space.steer(a, near), near)


@pytest.mark.parametrize("space", SPACES, ids=lambda s: s.name)
def test_poses_round_trip_and_placements_map_to_states(space: R3S2Space | SE3Space) -> None:
    rng = np.random.default_rng(5)
    states = np.stack([space.sample(rng) for _ in range(20)])
    back = space.from_poses(space.to_poses(states))
    assert np.allclose(back, states, atol=1e-12)
    assert space.to_poses(states).shape == (20, len(space.pose_layout))
    for q in states[:5]:
        quat = rot.from_matrix(space.rotation(q))
        placement = Placement(tuple(q[:3]), tuple(float(v) for v in quat))
        again = space.from_placement(placement)
        assert np.allclose(space.rotation(again), space.rotation(q), atol=1e-9)
        assert np.allclose(space.quaternions(again[None]), space.quaternions(q[None]), atol=1e-9)


def test_uniform_rotations_have_no_preferred_direction() -> None:
    rng = np.random.default_rng(11)
    r = rot.to_matrix(rot.uniform(rng, 20000))
    # Where a fixed vector goes is uniform on the sphere: mean ~ 0, second moment ~ I/3.
    v = r @ np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    assert np.allclose(v.mean(axis=0), 0.0, atol=0.02)
    assert np.allclose(v.T @ v / len(v), np.eye(3) / 3, atol=0.02)


def test_quaternion_helpers_agree_with_matrices() -> None:
    rng = np.random.default_rng(2)
    p, q = rot.uniform(rng, 100), rot.uniform(rng, 100)
    assert np.allclose(rot.to_matrix(rot.multiply(p, q)), rot.to_matrix(p) @ rot.to_matrix(q))
    assert np.allclose(rot.from_matrix(rot.to_matrix(p)), rot.canonical(p))
    relative = rot.to_matrix(p).transpose(0, 2, 1) @ rot.to_matrix(q)
    angle = np.arccos(np.clip((np.trace(relative, axis1=1, axis2=2) - 1) / 2, -1, 1))
    assert np.allclose(rot.angle_between(p, q), angle, atol=1e-7)
    assert rot.angle_one(p[0], -p[0]) == pytest.approx(0.0, abs=1e-7)


def test_densify_and_frame_count_agree() -> None:
    space = SPACES[1]
    rng = np.random.default_rng(9)
    path = np.stack([space.sample(rng) for _ in range(4)])
    dense = densify(space, path, 5.0)
    assert frame_count(space, path, 5.0) == len(dense)
    sweeps = [sweep_bound(space, a, b) for a, b in itertools.pairwise(dense)]
    assert max(sweeps) <= 5.0 + 1e-9


def test_settings_from_the_part_scale() -> None:
    s = SpaceSettings.for_part(Box((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0)), reach=50.0)
    assert s.w_rot == 50.0 and s.step_size == pytest.approx(6.0) and s.step_size_rot == pytest.approx(0.15)
