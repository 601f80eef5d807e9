"""Soundness: the cases where treemission once accepted a path through a solid.

Each builds the problem a reliability review built by hand and shows that the planner now
refuses what it must (a start inside a solid, a path through a plate, a turned rod that
does not fit) or that the motion it accepts is one motion for every reader."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest
import trimesh

from treemission.assemblies.source import problem_source
from treemission.errors import PathFileError, PlanningFailedError, PoseInCollisionError
from treemission.planning import Budget
from treemission.spaces import MAX_MOTION_TURN, space_for
from treemission.workflow import PlanSettings, load_problem, plan

TOML = """[problem]
name = "case"
unit = "mm"

[[static]]
name = "obstacle"
mesh = "obstacle.stl"
{pieces}

[moving]
name = "part"
mesh = "part.stl"
density = 7850
{axis}

[start]
position = {start}
{start_turn}

[goal]
position = {goal}

[volume]
lower = [-200, -200, -200]
upper = [200, 200, 200]

[planning]
resolution = {resolution}
clearance = {clearance}
"""


def _problem(tmp_path: Path, obstacle: trimesh.Trimesh, part: trimesh.Trimesh, start: tuple[float, ...],
             goal: tuple[float, ...], pieces: list[trimesh.Trimesh] | None = None, axis: bool = False,
             start_turn: str = "", resolution: float = 2.0, clearance: float = 0.1) -> Path:
    obstacle.export(tmp_path / "obstacle.stl")
    part.export(tmp_path / "part.stl")
    listed = ""
    if pieces:
        for i, piece in enumerate(pieces):
            piece.export(tmp_path / f"piece_{i}.stl")
        listed = "pieces = [" + ", ".join(f'"piece_{i}.stl"' for i in range(len(pieces))) + "]"
    text = TOML.format(pieces=listed, axis="axis = [0, 0, 1]" if axis else "", start=list(start), goal=list(goal),
                       start_turn=start_turn, resolution=resolution, clearance=clearance)
    path = tmp_path / "case.toml"
    path.write_text(text)
    return path


def _box(lo: tuple[float, ...], hi: tuple[float, ...]) -> trimesh.Trimesh:
    return trimesh.creation.box(bounds=(lo, hi))


def test_pieces_that_leave_part_of_a_plate_uncovered_are_not_trusted(tmp_path: Path) -> None:
    """Four boxes cover a 300 x 300 x 2 mm plate but for a 4 x 4 mm square. A sampled
    Hausdorff estimate called them exact, the pre-check trusted them, and a 1 mm rod with
    an axis was planned straight through the plate. Now manifold booleans prove them not
    exact, the pre-check leaves them alone, and no path is found through the solid plate."""
    plate = _box((-150, -150, -1), (150, 150, 1))
    pieces = [_box((-150, -150, -1), (-2, 150, 1)), _box((2, -150, -1), (150, 150, 1)),
              _box((-2, -150, -1), (2, -2, 1)), _box((-2, 2, -1), (2, 150, 1))]
    rod = trimesh.creation.cylinder(radius=0.5, height=10.0, sections=16)
    path = _problem(tmp_path, plate, rod, (0, 0, -20), (0, 0, 20), pieces=pieces, axis=True)
    problem = load_problem(problem_source(path))
    listed = problem.assembly.static[0].pieces
    assert listed is not None and not listed.exact and listed.error_mm >= 2.0 - 1e-6  # the square's centre
    assert problem.checker()._pieces is None  # nothing rests on pieces not proved exact
    with pytest.raises(PlanningFailedError):
        plan(problem, 1, PlanSettings(budget=Budget(iterations=300)))


def test_a_cube_inside_two_overlapping_closed_boxes_is_in_collision(tmp_path: Path) -> None:
    """Two closed boxes that overlap (watertight, self-intersecting): ray parity counted
    two crossings from the overlap and called it outside, so a 6 mm cube wholly inside
    was a valid start. The winding number says inside."""
    shells = trimesh.util.concatenate([_box((-40, -40, -40), (10, 40, 40)), _box((-10, -40, -40), (40, 40, 40))])
    cube = _box((-3, -3, -3), (3, 3, 3))
    path = _problem(tmp_path, shells, cube, (0, 0, 0), (0, 0, 150))
    with pytest.raises(PoseInCollisionError, match=r"start pose .* is in collision with the obstacle"):
        plan(load_problem(problem_source(path)), 1)


def test_a_motion_wholly_inside_a_closed_solid_is_refused(tmp_path: Path) -> None:
    """Inside a closed box the part touches no surface, so FCL's distance alone says it
    is apart; the containment test says inside. The motion check skips that test only
    next to a state measured outside every solid (collision/anchors.py), so every motion
    in the box is refused, however its samples are ordered, and the same motions beside
    it pass."""
    path = _problem(tmp_path, _box((-100, -100, -100), (100, 100, 100)), _box((-3, -3, -3), (3, 3, 3)),
                    (0, 150, 0), (0, 160, 0))
    problem = load_problem(problem_source(path))
    checker = problem.checker(problem.collision_settings())
    assert checker._anchored and problem.space.name == "SE3"
    turn = (1.0, 0.0, 0.0, 0.0)
    corners = ((-60, 0, 0), (60, 0, 0), (0, 60, 40), (0, -60, -40))
    inside = [np.array([x, y, z, *turn], dtype=float) for x, y, z in corners]
    beside = [np.array([x, 150.0, z, *turn], dtype=float) for x, _, z in corners]
    for a, b in itertools.pairwise(inside):
        assert not checker.is_free(a) and not checker.is_motion_valid(a, b)
    for a, b in itertools.pairwise(beside):
        assert checker.is_motion_valid(a, b)
    assert checker.counters.inferred > 0

def test_a_rod_declared_round_is_planned_as_what_it_sweeps_when_it_spins(tmp_path: Path) -> None:
    """An octagonal rod (circumradius 20 mm) declared symmetric about its axis: R3xS2 has
    no roll, so a start turned 22.5 degrees about the axis was dropped and the aligned rod
    planned through an octagonal hole of circumradius 21.4 mm that the turned one cuts.
    Now the rod moves as the hull of its solid of revolution (radius 20 mm everywhere),
    which does not fit the hole's 19.8 mm apothem: the start in the hole is refused."""
    holed = trimesh.creation.cylinder(radius=60.0, height=40.0, sections=8).difference(
        trimesh.creation.cylinder(radius=21.4, height=60.0, sections=8))
    rod = trimesh.creation.cylinder(radius=20.0, height=100.0, sections=8)
    turn = 'rotation = { axis = [0, 0, 1], angle = 22.5 }'
    path = _problem(tmp_path, holed, rod, (0, 0, 0), (0, 0, 150), axis=True, start_turn=turn)
    problem = load_problem(problem_source(path))
    assert problem.space.name == "R3xS2" and problem.assembly.moving.spin_growth is not None
    with pytest.raises(PoseInCollisionError, match="start pose"):
        plan(problem, 1)


def test_no_motion_turns_by_nearly_a_half_turn(sm465_problem) -> None:  # type: ignore[no-untyped-def]
    """Between opposite axes SLERP turns no defined way: the tool turned about one
    perpendicular while a reader of the file's numbers turned about another. No such
    motion is accepted, and a path file holding one is refused."""
    space = sm465_problem.space
    checker = sm465_problem.checker()
    up = np.array([0.0, 0.0, 700.0, 0.0, 0.0, 1.0])
    down = np.array([0.0, 0.0, 700.0, 1e-16, 0.0, -1.0])
    assert space.turn(up, down) > MAX_MOTION_TURN
    assert checker.is_valid(up) and checker.is_valid(down)  # both ends free, far above the case
    assert not checker.is_motion_valid(up, down)
    tilted = np.array([0.0, 0.0, 700.0, math.sin(0.5), 0.0, math.cos(0.5)])
    assert checker.is_motion_valid(up, tilted)


def test_a_path_file_with_a_half_turn_is_refused(tmp_path: Path) -> None:
    from treemission.io.pathfile import load_path, save_path
    from treemission.model.source import AssemblySource
    from treemission.planning.plan import Plan
    from treemission.spaces import R3S2Space

    states = R3S2Space.from_poses(np.array([[0, 0, 700, 0, 0], [0, 0, 700, math.pi, 0]], dtype=float))
    save_path(Plan(AssemblySource(builtin="sm465"), "R3xS2", 1, states, states), tmp_path / "flip.json")
    with pytest.raises(PathFileError, match=r"'raw'\[0\] to \[1\] turns by 180 degrees"):
        load_path(tmp_path / "flip.json")


def test_the_se3_space_limits_turns_alike(slot) -> None:  # type: ignore[no-untyped-def]
    space = space_for(slot)
    a = np.array([0.0, 0.0, 50.0, 1.0, 0.0, 0.0, 0.0])
    half = np.array([0.0, 0.0, 50.0, 0.0, 0.0, 0.0, 1.0])  # a half turn about z
    assert space.turn(a, half) > MAX_MOTION_TURN
