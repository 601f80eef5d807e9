"""FCL checker on known free and colliding poses, and the motion check's guarantee."""

from __future__ import annotations

import fcl
import numpy as np
import pytest

from treemission.assemblies import builtin
from treemission.collision import AssemblyChecker, CollisionSettings, bisection_order, max_resolution
from treemission.errors import InputError
from treemission.geometry.sphere import interpolate, to_axis_form
from treemission.spaces import space_for

SM465 = builtin("sm465")
SPACE = space_for(SM465)


def Checker(settings: CollisionSettings | None = None) -> AssemblyChecker:  # noqa: N802 (reads as a class)
    return AssemblyChecker(SM465, SPACE, settings)


@pytest.fixture(scope="module")
def checker() -> AssemblyChecker:
    return Checker()


def q(*p: float) -> np.ndarray:
    return to_axis_form(np.array(p))


ASSEMBLED = (80.0, 0.0, 240.0, np.pi / 2, 0.0)


def lifted(dz: float) -> np.ndarray:
    return q(ASSEMBLED[0], 0.0, ASSEMBLED[2] + dz, np.pi / 2, 0.0)


def test_assembled_pose_touches_and_lifted_pose_is_free(checker: AssemblyChecker) -> None:
    assert checker.colliding_parts(lifted(0.0)) == ["countershaft"]
    assert checker.is_free(lifted(10.0)) and checker.is_valid(lifted(10.0))


def test_contact_vanishes_between_8_and_8_5_mm_of_lift(checker: AssemblyChecker) -> None:
    """Lifted, the meshing gears clear at once, but at the shared face plane x = 6 the
    2nd gear (r 53) and the counter 3rd gear (r 70) overlap radially up to 8 mm of lift:
    there they only touch face to face, so the verdict is tested with the shaft shifted
    0.05 mm into the counter gear."""
    assert not checker.is_free(lifted(-0.5))  # the meshing gears overlap
    assert not checker.is_free(q(79.95, 0.0, 240.0 + 7.9, np.pi / 2, 0.0))
    assert checker.is_free(q(79.95, 0.0, 240.0 + 8.5, np.pi / 2, 0.0))
    assert checker.is_free(lifted(8.5))


def test_named_parts(checker: AssemblyChecker) -> None:
    assert checker.colliding_parts(lifted(-2.0)) == ["countershaft"]
    assert checker.colliding_parts(lifted(25.0)) == ["case (end wall +x)"]  # tail hits the bearing hole
    assert "case (base plate)" in checker.colliding_parts(q(0, 0, 112.5, 0, 0))
    assert checker.colliding_parts(q(0, 150, 212.5, 0, 0)) == ["case (side wall +y)"]


def test_default_start_and_goal_are_free(checker: AssemblyChecker) -> None:
    start, goal = SPACE.from_placement(SM465.start), SPACE.from_placement(SM465.goal)
    assert np.allclose(SPACE.to_poses(start[None])[0], (80.0, 0.0, 250.0, np.pi / 2, 0.0))
    assert np.allclose(SPACE.to_poses(goal[None])[0], (0.0, 0.0, 512.5, 0.0, 0.0))
    for state in (start, goal):
        assert checker.is_valid(state)


def test_fine_margin_rejects_close_but_free_poses(checker: AssemblyChecker) -> None:
    close = lifted(8.6)  # free by a few tenths of a mm
    assert checker.is_free(close) and not checker.is_valid(close)


def test_motion_check_rejects_a_motion_through_the_wall(checker: AssemblyChecker) -> None:
    a, b = q(0, 0, 512.5, 0, 0), q(0, 300, 212.5, 0, 0)
    assert checker.is_valid(a) and checker.is_valid(b)
    assert not checker.is_motion_valid(a, b)


def test_motion_check_catches_a_graze_between_its_samples() -> None:
    """The shaft lies across the case (axis +y) and slides along x over the +x end wall;
    only its 1st gear (r 65) dips 0.1 mm below the wall top, over about 32 mm of the
    slide. Samples 36 mm apart straddle that stretch,
    yet the margin-grown check finds it."""
    z = 325.0 + 65.0 - 0.1
    a, b = q(134.0, 0.0, z, np.pi / 2, np.pi / 2), q(170.0, 0.0, z, np.pi / 2, np.pi / 2)
    coarse = Checker(CollisionSettings(resolution=36.0, clearance=1.0, min_samples=1))
    assert coarse.sample_count(a, b) == 1
    plain = [coarse.is_free(s) for s in (a, b)]
    assert plain == [True, True]  # plain sampling at the same spacing misses it
    dense = interpolate(a, b, np.linspace(0.0, 1.0, 145))  # 0.25 mm apart
    assert not all(coarse.is_free(s) for s in dense)
    assert not coarse.is_motion_valid(a, b)
    raised = q(134.0, 0.0, z + 3.0, np.pi / 2, np.pi / 2), q(170.0, 0.0, z + 3.0, np.pi / 2, np.pi / 2)
    assert coarse.is_motion_valid(*raised)  # 2.9 mm clear: the same slide passes


def test_a_motion_from_a_colliding_state_is_refused(checker: AssemblyChecker) -> None:
    """A motion may start anywhere (smoothing cuts segments at arbitrary points), so
    the first state is certified too: here only the first state collides (its 2nd gear
    0.05 mm into the counter 3rd gear) and the shaft slides out along its axis."""
    a, b = q(79.95, 0.0, 247.9, np.pi / 2, 0.0), q(85.0, 0.0, 247.9, np.pi / 2, 0.0)
    assert not checker.is_free(a)
    assert checker.is_valid(b)
    assert not checker.is_motion_valid(a, b)
    assert checker.is_motion_valid(SPACE.interpolate(a, b, 0.5), b)


def test_sample_count_bounds_point_displacement(checker: AssemblyChecker) -> None:
    a, b = q(0, 0, 512.5, 0, 0), q(0, 0, 512.5, np.pi / 2, 0)  # pure rotation: the centre stays put
    n = checker.sample_count(a, b)
    assert n * checker.settings.resolution >= checker.reach * np.pi / 2
    assert checker.reach >= 165.0  # the end faces are 165 mm from the midpoint


def test_floor_on_samples() -> None:
    c = Checker(CollisionSettings(min_samples=7))
    a = q(0, 0, 512.5, 0, 0)
    assert c.sample_count(a, a) == 7


def test_bisection_order_is_a_permutation() -> None:
    for n in (1, 2, 7, 16, 33):
        order = bisection_order(n)
        assert sorted(order) == list(range(1, n + 1))
    assert list(bisection_order(7)[:3]) == [4, 2, 6]


def test_settings_are_validated() -> None:
    with pytest.raises(InputError):
        CollisionSettings(resolution=0)
    with pytest.raises(InputError):
        CollisionSettings(resolution=float("inf"))
    with pytest.raises(InputError):
        CollisionSettings(resolution=5, clearance=3)


def test_resolution_is_bounded_by_the_geometry() -> None:
    """Half the shaft's reach (166 mm from the axis midpoint to its end-face rims)."""
    limit = max_resolution(SM465.moving)
    assert limit == 82.0
    Checker(CollisionSettings(resolution=limit))
    with pytest.raises(InputError, match="at most 82 mm"):
        Checker(CollisionSettings(resolution=limit + 0.5))
    with pytest.raises(InputError, match="at most 82 mm"):
        Checker(CollisionSettings(resolution=1000.0))


@pytest.mark.parametrize("name", ["bent_rod", "window", "cubicles"])
def test_the_finest_resolution_a_message_prints_is_accepted(name: str) -> None:
    """The refusal prints the bound to three digits; that figure must itself pass (the
    bent rod's thousandth of its reach is 0.0373005 mm: 0.0373 was refused)."""
    from pathlib import Path

    from treemission.assemblies.source import problem_source
    from treemission.workflow import load_problem

    problem = load_problem(problem_source(Path(__file__).parent.parent / "problems" / name / f"{name}.cfg"))
    part = problem.assembly.moving
    with pytest.raises(InputError, match="at least") as refused:
        problem.collision_settings(part.reach * 1e-4)
    printed = float(str(refused.value).split("at least ")[1].split(" mm")[0])
    assert printed >= part.reach * 1e-3
    assert problem.collision_settings(printed).resolution == printed


def test_the_floor_is_an_obstacle(checker: AssemblyChecker) -> None:
    assert checker.obstacle_names == ("countershaft", "case", "floor")
    beside = q(0.0, 400.0, 72.5, np.pi / 2, 0.0)  # lying beside the case, 7.5 mm above the floor
    assert checker.is_free(beside) and checker.is_valid(beside)
    assert checker.colliding_parts(q(0.0, 400.0, 52.5, np.pi / 2, 0.0)) == ["floor"]  # crosses the floor plane


def test_a_shaft_buried_in_the_floor_collides(checker: AssemblyChecker) -> None:
    """Wholly inside the floor slab: no surfaces cross, so FCL alone calls it free."""
    buried = q(0.0, 0.0, -287.5, 0.0, 0.0)
    shaft = checker._true.obj
    shaft.setTransform(fcl.Transform(np.eye(3), buried[:3]))
    floor = checker._obstacles["floor"]
    assert not fcl.collide(shaft, floor, fcl.CollisionRequest(), fcl.CollisionResult())
    assert not checker.is_free(buried) and not checker.is_valid(buried)
    assert checker.colliding_parts(buried) == ["floor"]
    assert not checker.is_motion_valid(q(0.0, 0.0, 512.5, 0.0, 0.0), buried)


def test_the_countershaft_inside_a_grown_shaft_collides() -> None:
    """At a resolution of 36 mm the coarse copy is grown 18 mm. Placed coaxially over
    the countershaft it swallows whole gears that FCL's surface test cannot see."""
    c = Checker(CollisionSettings(resolution=36.0))
    placement = SM465.static[0].placement  # the countershaft's
    over = np.concatenate([placement.position, placement.rotation()[:, 2]])
    assert not c.is_free(over)
    assert c._hits(c._probe(c.settings.levels()[0]), over)
