"""The four disassembly problems of problems/ (scripts/write_sequence_problems.py): the
files are what the script writes, the burr is a valid burr voxel by voxel, every part
that must wait is blocked in every straight direction while the others are in place,
and the first part of each plans out."""

from __future__ import annotations

import itertools
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from scripts import write_sequence_problems

from treemission.assemblies.source import problem_source, read_disassembly
from treemission.errors import PlanningFailedError
from treemission.model.disassembly import Disassembly
from treemission.model.source import AssemblySource
from treemission.planning import Budget
from treemission.workflow import PlanSettings, Problem, plan

ROOT = Path(__file__).resolve().parents[1]
ORDERS = {
    "box_lid_peg": ("lid", "peg"),
    "pin_brackets": ("pin", "plate"),
    "ring_stack": ("ring_3", "ring_2", "ring_1"),
    "burr": ("piece_yp", "piece_zp", "piece_xp", "piece_ym", "piece_xm", "piece_zm"),
}
"""Each problem's removable parts in the order they must come out (the files list them so)."""
FREE = {"box_lid_peg": (0, 0, 1), "pin_brackets": (1, 0, 0), "ring_stack": (0, 0, 1), "burr": (0, 1, 0)}
"""A straight direction the first part leaves by."""
WAITING = {"box_lid_peg": 2, "pin_brackets": 2, "ring_stack": 3, "burr": 1}
"""For how many steps every later part is blocked (the burr: while its key is in; later,
several of its pieces may be free at once)."""
STEPS = [d for d in itertools.product((-1, 0, 1), repeat=3) if any(d)]
DIRECTIONS = [np.array(d, dtype=np.float64) / np.linalg.norm(d) for d in STEPS]
"""The 26 directions of the cube's faces, edges and corners."""
REACH = 200.0
"""mm a straight move goes: past every part of every problem."""


def _script() -> ModuleType:
    return write_sequence_problems


def _read(name: str) -> tuple[Disassembly, AssemblySource]:
    return read_disassembly(problem_source(ROOT / "problems" / name / f"{name}.toml"))


def test_the_folders_are_what_the_script_writes(tmp_path: Path) -> None:
    _script().write_sequence_problems(tmp_path)
    assert tuple(ORDERS) == write_sequence_problems.NAMES
    for name in ORDERS:
        written = sorted(p.relative_to(tmp_path / name) for p in (tmp_path / name).rglob("*") if p.is_file())
        kept = sorted(p.relative_to(ROOT / "problems" / name) for p in (ROOT / "problems" / name).rglob("*")
                      if p.is_file())
        assert written == kept, name
        for rel in written:
            assert (tmp_path / name / rel).read_bytes() == (ROOT / "problems" / name / rel).read_bytes(), rel


def test_the_burr_is_a_burr_voxel_by_voxel() -> None:
    script = _script()
    pieces = script.find_burr()
    order = script.check_burr(pieces)  # raises on any fault (see its docstring)
    assert order[0] == script.BURR_KEY and sorted(order) == sorted(script.BURR_NAMES)
    cells = [c for p in pieces.values() for c in p]
    assert len(cells) == len(set(cells)) == 104  # solid: every cell of the six sticks' union, once
    # Every other piece is locked while the key is in; then each in turn escapes with the
    # ones after it in place.
    for other in order[1:]:
        assert script.escape_path(pieces[other], [pieces[m] for m in order if m != other]) is None, other
    for i, name in enumerate(order):
        assert script.escape_path(pieces[name], [pieces[m] for m in order[i + 1:]]) is not None, name
    # A shared cell given to the wrong piece is caught.
    broken = {n: set(p) for n, p in pieces.items()}
    broken["X+"].add(next(iter(pieces["Y+"])))
    with pytest.raises(AssertionError):
        script.check_burr(broken)
    # The meshes' boxes keep the gap between pieces, and lie in their cells.
    boxes = {n: script.shrunk_boxes(p) for n, p in pieces.items()}
    for a, b in itertools.combinations(boxes, 2):
        assert script.gap(boxes[a], boxes[b]) >= script.BURR_GAP - 1e-9, (a, b)
    for name, p in pieces.items():
        volume = sum(float(np.prod(np.subtract(hi, lo))) for lo, hi in boxes[name])
        assert volume < len(p) * script.BURR_UNIT ** 3


@pytest.mark.parametrize("name", sorted(ORDERS))
def test_a_problem_reads_with_exact_pieces_and_its_parts_in_order(name: str) -> None:
    d, _ = _read(name)
    assert d.part_names == ORDERS[name]
    for part in d.removable:
        assert part.part.pieces is not None and part.part.pieces.exact, part.name
    for fixed in d.fixed:
        assert fixed.pieces is not None and fixed.pieces.exact, fixed.name
    if name == "burr":
        assert {r.space for r in d.removable} == {"R3"} and not d.fixed


def _free_directions(d: Disassembly, source: AssemblySource, part: str, present: tuple[str, ...]) -> list[int]:
    """Which of :data:`DIRECTIONS` the part moves along, :data:`REACH` mm straight from
    its start, without touching anything (certified by the checker)."""
    problem = Problem(source, d.stage(part, present))
    space, checker = problem.space, problem.checker()
    start = space.from_placement(problem.assembly.start)
    assert checker.is_valid(start), f"{part} starts in collision or nearer than the clearance"
    free = []
    for i, direction in enumerate(DIRECTIONS):
        end = start.copy()
        end[:3] += REACH * direction
        if checker.is_motion_valid(start, end):
            free.append(i)
    return free


@pytest.mark.parametrize("name", sorted(ORDERS))
def test_each_part_is_blocked_in_every_straight_direction_until_its_turn(name: str) -> None:
    d, source = _read(name)
    order = ORDERS[name]
    for i in range(WAITING[name]):
        left = order[i:]
        for other in left[1:]:
            assert _free_directions(d, source, other, left) == [], f"{other} leaves straight with {left} in place"
    first = _free_directions(d, source, order[0], order)
    assert STEPS.index(FREE[name]) in first


def _plan_first(name: str) -> None:
    d, source = _read(name)
    first = ORDERS[name][0]
    problem = Problem(source, d.stage(first))
    planned = plan(problem, seed=1)
    assert planned.smoothed[0] == pytest.approx(problem.space.from_placement(problem.assembly.start))
    checker = problem.checker()
    from treemission.spaces import densify

    assert all(checker.is_free(q) for q in densify(problem.space, planned.smoothed, 0.5))


@pytest.mark.parametrize("name", ["box_lid_peg", "pin_brackets"])
def test_the_first_part_plans_out(name: str) -> None:
    _plan_first(name)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["ring_stack", "burr"])
def test_the_first_part_plans_out_slow(name: str) -> None:
    _plan_first(name)


@pytest.mark.parametrize(("name", "part"), [("box_lid_peg", "peg"), ("pin_brackets", "plate")])
def test_a_part_that_must_wait_finds_no_path_in_a_short_budget(name: str, part: str) -> None:
    d, source = _read(name)
    problem = Problem(source, d.stage(part))
    with pytest.raises(PlanningFailedError):
        plan(problem, seed=1, settings=PlanSettings(budget=Budget(iterations=300)))
