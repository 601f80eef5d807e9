"""FCL checker on known free and colliding poses, and the motion check's guarantee."""

from __future__ import annotations

import numpy as np
import pytest

from treemission.collision import CollisionSettings, TransmissionCollisionChecker, bisection_order
from treemission.path import densify
from treemission.pose import to_axis_form
from treemission.problem import default_goal, default_start


@pytest.fixture(scope="module")
def checker() -> TransmissionCollisionChecker:
    return TransmissionCollisionChecker()


def q(*p: float) -> np.ndarray:
    return to_axis_form(np.array(p))


ASSEMBLED = (80.0, 0.0, 227.5, np.pi / 2, 0.0)


def lifted(dz: float) -> np.ndarray:
    return q(ASSEMBLED[0], 0.0, ASSEMBLED[2] + dz, np.pi / 2, 0.0)


def test_assembled_pose_touches_and_lifted_pose_is_free(checker: TransmissionCollisionChecker) -> None:
    assert checker.colliding_parts(lifted(0.0)) == ["countershaft"]
    assert checker.is_free(lifted(10.0)) and checker.is_valid(lifted(10.0))


def test_contact_vanishes_between_8_and_8_5_mm_of_lift(checker: TransmissionCollisionChecker) -> None:
    assert not checker.is_free(lifted(8.0))
    assert checker.is_free(lifted(8.5))


def test_named_parts(checker: TransmissionCollisionChecker) -> None:
    assert checker.colliding_parts(lifted(-2.0)) == ["countershaft"]
    assert checker.colliding_parts(lifted(25.0)) == ["case (end wall +x)"]  # tail hits the bearing hole
    assert "case (base plate)" in checker.colliding_parts(q(0, 0, 100, 0, 0))
    assert checker.colliding_parts(q(0, 150, 200, 0, 0)) == ["case (side wall +y)"]


def test_default_start_and_goal_are_free(checker: TransmissionCollisionChecker) -> None:
    assert default_start() == (80.0, 0.0, 237.5, np.pi / 2, 0.0)
    for p in (default_start(), default_goal()):
        assert checker.is_valid(to_axis_form(np.array(p)))


def test_fine_margin_rejects_close_but_free_poses(checker: TransmissionCollisionChecker) -> None:
    close = lifted(8.6)  # free by a few tenths of a mm
    assert checker.is_free(close) and not checker.is_valid(close)


def test_motion_check_rejects_a_motion_through_the_wall(checker: TransmissionCollisionChecker) -> None:
    a, b = q(0, 0, 500, 0, 0), q(0, 300, 200, 0, 0)
    assert checker.is_valid(a) and checker.is_valid(b)
    assert not checker.is_motion_valid(a, b)


def test_motion_check_catches_a_thin_graze(checker: TransmissionCollisionChecker) -> None:
    """Two free end poses whose straight motion clips a wall edge between samples."""
    a = q(0.0, 0.0, 500.0, 0.0, 0.0)
    b = q(0.0, 0.0, 500.0, np.pi / 2, 0.0)  # turning flat above the case: the tail dips
    coarse = TransmissionCollisionChecker(settings=CollisionSettings(resolution=60.0, fine_margin=1.0))
    dense = densify(np.array([[0, 0, 500, 0, 0], [0, 0, 500, np.pi / 2, 0]]), 0.25, coarse.reach)
    truly_free = all(coarse.is_free(s) for s in dense)
    assert coarse.is_motion_valid(a, b) == truly_free


def test_sample_count_bounds_point_displacement(checker: TransmissionCollisionChecker) -> None:
    a, b = q(0, 0, 500, 0, 0), q(0, 0, 500, np.pi / 2, 0)  # pure rotation: the centre stays put
    n = checker.sample_count(a, b)
    assert n * checker.settings.resolution >= checker.reach * np.pi / 2
    assert checker.reach >= 165.0  # the end faces are 165 mm from the midpoint


def test_floor_on_samples() -> None:
    c = TransmissionCollisionChecker(settings=CollisionSettings(min_samples=7))
    a = q(0, 0, 500, 0, 0)
    assert c.sample_count(a, a) == 7


def test_bisection_order_is_a_permutation() -> None:
    for n in (1, 2, 7, 16, 33):
        order = bisection_order(n)
        assert sorted(order) == list(range(1, n + 1))
    assert list(bisection_order(7)[:3]) == [4, 2, 6]


def test_settings_are_validated() -> None:
    with pytest.raises(ValueError):
        CollisionSettings(resolution=0)
    with pytest.raises(ValueError):
        CollisionSettings(resolution=5, fine_margin=3)
