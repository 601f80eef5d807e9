"""Pose maths: metric, SLERP interpolation, rotations and sampling, poles included."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from treemission.geometry.sphere import (
    W_ROT,
    angles_from_axis,
    axis_from_angles,
    distance,
    great_circle_angle,
    interpolate,
    minimal_rotation,
    pose_distance,
    rotation_from_angles,
    rotation_from_axis,
    sample_axes,
    to_axis_form,
    to_pose,
    transported_rotations,
)

coord = st.floats(-500, 500, allow_nan=False)
theta = st.floats(0, np.pi)
phi = st.floats(-np.pi, np.pi)
pose = st.tuples(coord, coord, coord, theta, phi)
frac = st.floats(0, 1)


def q(p: tuple[float, ...]) -> np.ndarray:
    return to_axis_form(np.array(p))


@given(pose, pose)
def test_distance_is_symmetric_and_non_negative(a: tuple, b: tuple) -> None:
    d1, d2 = distance(q(a), q(b)), distance(q(b), q(a))
    assert d1 >= 0 and np.isclose(d1, d2, rtol=1e-12, atol=1e-9)


@given(pose)
def test_distance_to_itself_is_zero(a: tuple) -> None:
    assert distance(q(a), q(a)) < 1e-9


@given(pose, pose, pose)
def test_triangle_inequality(a: tuple, b: tuple, c: tuple) -> None:
    assert distance(q(a), q(c)) <= distance(q(a), q(b)) + distance(q(b), q(c)) + 1e-7


def test_distance_weights_rotation_by_half_shaft_length() -> None:
    a, b = (0, 0, 0, np.pi / 2, 0), (0, 0, 0, np.pi / 2, np.pi / 2)
    assert pose_distance(a, b) == np.float64(W_ROT * np.pi / 2)
    assert W_ROT == 165.0
    assert np.isclose(pose_distance((0, 0, 0, 0, 0), (3, 4, 0, 0, 0)), 5.0)


@given(pose, pose)
def test_interpolation_hits_both_ends_exactly(a: tuple, b: tuple) -> None:
    qa, qb = q(a), q(b)
    assert np.array_equal(interpolate(qa, qb, 0.0), qa)
    assert np.array_equal(interpolate(qa, qb, 1.0), qb)


@given(pose, pose, frac)
def test_interpolation_stays_on_sphere_and_divides_distance(a: tuple, b: tuple, t: float) -> None:
    qa, qb = q(a), q(b)
    m = interpolate(qa, qb, t)
    assert np.isclose(np.linalg.norm(m[3:]), 1.0)
    total = distance(qa, qb)
    assert np.isclose(distance(qa, m), t * total, atol=1e-6 * max(1.0, total))
    assert np.isclose(distance(m, qb), (1 - t) * total, atol=1e-6 * max(1.0, total))


@given(pose)
def test_pose_round_trip(a: tuple) -> None:
    back = to_axis_form(to_pose(q(a)))
    assert np.allclose(back, q(a), atol=1e-9)


@given(theta, phi)
def test_rotation_maps_local_z_to_axis(th: float, ph: float) -> None:
    u = axis_from_angles(th, ph)
    r = rotation_from_axis(u)
    assert np.allclose(r @ [0, 0, 1], u, atol=1e-12)
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-12) and np.isclose(np.linalg.det(r), 1.0)


def test_rotation_matches_rz_ry_composition_away_from_poles() -> None:
    for th, ph in [(0.3, 0.2), (np.pi / 2, 0.0), (2.0, -2.5)]:
        assert np.allclose(rotation_from_axis(axis_from_angles(th, ph)), rotation_from_angles(th, ph))


def test_poles_are_legal() -> None:
    up = axis_from_angles(0.0, 1.234)
    assert np.allclose(up, [0, 0, 1])
    assert np.allclose(rotation_from_axis(up), np.eye(3))
    th, ph = angles_from_axis(np.array([0.0, 0.0, 1.0]))
    assert th == 0.0 and ph == 0.0
    # interpolation through and next to the pole, and between antipodes
    a, b = q((0, 0, 0, 0.0, 0.0)), q((0, 0, 0, 1e-9, 2.0))
    assert np.all(np.isfinite(interpolate(a, b, np.linspace(0, 1, 5))))
    down = q((0, 0, 0, np.pi, 0.0))
    mid = interpolate(a, down, 0.5)
    assert np.isclose(np.linalg.norm(mid[3:]), 1.0) and abs(mid[5]) < 1e-9
    assert np.isclose(great_circle_angle(a[3:], down[3:]), np.pi)


def test_sampling_is_uniform_on_the_sphere_not_in_theta() -> None:
    u = sample_axes(np.random.default_rng(0), 200_000)
    assert np.allclose(np.linalg.norm(u, axis=1), 1.0)
    # uniform on the sphere: z = cos(theta) is uniform on [-1, 1]
    hist, _ = np.histogram(u[:, 2], bins=10, range=(-1, 1))
    assert np.all(np.abs(hist / hist.mean() - 1) < 0.03)
    assert np.allclose(u.mean(axis=0), 0, atol=0.01)


def test_sampling_is_seeded() -> None:
    a = sample_axes(np.random.default_rng(5), 10)
    b = sample_axes(np.random.default_rng(5), 10)
    assert np.array_equal(a, b)


@given(st.tuples(theta, phi), st.tuples(theta, phi))
def test_minimal_rotation_takes_u_to_v(a: tuple, b: tuple) -> None:
    u, v = axis_from_angles(*a), axis_from_angles(*b)
    r = minimal_rotation(u, v)
    assert np.allclose(r @ u, v, atol=1e-9) and np.allclose(r @ r.T, np.eye(3), atol=1e-9)


@settings(max_examples=30)
@given(st.lists(st.tuples(theta, phi), min_size=2, max_size=8))
def test_transported_rotations_follow_the_axes(angles: list) -> None:
    axes = np.array([axis_from_angles(*a) for a in angles])
    rs = transported_rotations(axes)
    assert np.allclose(np.einsum("nij,j->ni", rs, [0, 0, 1]), axes, atol=1e-9)
