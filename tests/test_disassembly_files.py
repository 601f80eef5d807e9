"""TOML problem files with several removable parts ([[removable]]): reading, units, every
mistake in one line, and the single-part problems of a read file's steps."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import trimesh

from treemission.assemblies.source import problem_source, read_disassembly, read_problem
from treemission.assemblies.toml_problem import SPACE_NAMES, read_toml_disassembly, read_toml_problem
from treemission.errors import InputError
from treemission.model.assembly import OutsideBox, Placement
from treemission.spaces import SPACES

ROOT = Path(__file__).resolve().parents[1]

TWO = """\
[problem]
name = "two"
unit = "cm"

[[static]]
name = "base"
mesh = "base.stl"

[[removable]]
name = "a"
mesh = "cube.stl"
density = 1000
position = [-2, 0, 1.5]

[[removable]]
name = "b"
mesh = "cube.stl"
mass = 0.01
position = [2, 0, 1.5]
goal = { position = [2, 0, 8] }
space = "R3"
clearance = 0.01
resolution = 0.2
note = "beside a"

[goal]
outside = { lower = [-6, -6, -1], upper = [6, 6, 4] }

[planning]
resolution = 0.3

[volume]
lower = [-10, -10, 0]
upper = [10, 10, 12]
"""
"""Two cubes of 1 cm on a base 10 x 10 x 1 cm: ``a`` goes to the default goal region,
``b`` (translation only) to its own goal."""


def _write(folder: Path, text: str = TWO) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    trimesh.creation.box((10.0, 10.0, 1.0)).export(folder / "base.stl")
    trimesh.creation.box((1.0, 1.0, 1.0)).export(folder / "cube.stl")
    path = folder / "two.toml"
    path.write_text(text)
    return path


def _changed(old: str, new: str) -> str:
    assert old in TWO, old
    return TWO.replace(old, new, 1)


def test_a_file_of_removable_parts_is_read_in_mm(tmp_path: Path) -> None:
    d = read_toml_disassembly(_write(tmp_path))
    assert d.name == "two" and d.part_names == ("a", "b") and [p.name for p in d.fixed] == ["base"]
    a, b = d.removable
    assert a.placement == Placement((-20.0, 0.0, 15.0)) and a.goal is None and a.space is None
    assert isinstance(d.goal, OutsideBox) and d.goal.box.lower == (-60.0, -60.0, -10.0)
    assert a.part.mass.mass == pytest.approx(1e-3, rel=1e-6)  # 1 cm^3 of 1000 kg/m^3
    assert np.ptp(np.asarray(a.part.collision.vertices), axis=0) == pytest.approx([10.0, 10.0, 10.0])
    assert b.goal == Placement((20.0, 0.0, 80.0)) and b.space == "R3" and b.note == "beside a"
    assert b.clearance == pytest.approx(0.1) and b.resolution == pytest.approx(2.0) and b.part.mass.mass == 0.01
    assert d.resolution == pytest.approx(3.0) and d.clearance is None


def test_a_step_is_the_single_part_problem_with_the_parts_still_there(tmp_path: Path) -> None:
    d = read_toml_disassembly(_write(tmp_path))
    first = d.stage("a")
    assert first.moving.name == "a" and [p.name for p in first.static] == ["base", "b"]
    assert first.start == Placement((-20.0, 0.0, 15.0)) and isinstance(first.goal, OutsideBox)
    assert first.resolution == pytest.approx(3.0) and first.space is None
    b_obstacle = first.static[1]
    assert b_obstacle.placement == Placement((20.0, 0.0, 15.0))
    assert np.array_equal(b_obstacle.collision.vertices, d.removable_part("b").part.collision.vertices)
    last = d.stage("b", present=())
    assert [p.name for p in last.static] == ["base"] and last.space == "R3" and last.note("start") == "beside a"
    assert last.default_resolution == pytest.approx(2.0) and last.default_clearance == pytest.approx(0.1)
    from treemission.spaces import space_for

    assert space_for(last).name == "R3"


def test_the_single_part_reader_sends_such_a_file_to_the_sequence_command(tmp_path: Path) -> None:
    path = _write(tmp_path)
    with pytest.raises(InputError, match=r"^two.toml has 2 removable parts \(\[\[removable\]\]\), not one \[moving\] "
                                         r"part: take it apart with 'treemission sequence'$"):
        read_toml_problem(path)
    with pytest.raises(InputError, match="take it apart with 'treemission sequence'"):
        read_problem(problem_source(path))


def test_every_file_of_a_disassembly_is_recorded(tmp_path: Path) -> None:
    path = _write(tmp_path)
    d, source = read_disassembly(problem_source(path))
    assert d.part_names == ("a", "b")
    assert source.files is not None and {name for name, _ in source.files} == {"base.stl", "cube.stl"}
    (tmp_path / "cube.stl").write_bytes((tmp_path / "cube.stl").read_bytes() + b"\n")
    with pytest.raises(InputError, match=r"cube\.stl"):
        read_disassembly(source)


def test_a_single_part_file_is_a_disassembly_of_one_part() -> None:
    d = read_toml_disassembly(ROOT / "problems" / "peg_in_hole" / "peg.toml")
    assert d.part_names == ("peg",) and [p.name for p in d.fixed] == ["block"]
    assert d.stage("peg").start == read_toml_problem(ROOT / "problems" / "peg_in_hole" / "peg.toml").start


def test_an_r3_goal_keeps_the_parts_orientation(tmp_path: Path) -> None:
    turned = _changed('position = [2, 0, 1.5]\n',
                      'position = [2, 0, 1.5]\nrotation = { axis = [0, 0, 1], angle = 90 }\n')
    b = read_toml_disassembly(_write(tmp_path, turned)).removable_part("b")
    assert b.goal is not None and isinstance(b.goal, Placement)
    assert b.goal.position == (20.0, 0.0, 80.0) and b.goal.quat == b.placement.quat
    assert b.placement.quat == pytest.approx((math.cos(math.pi / 4), 0.0, 0.0, math.sin(math.pi / 4)))
    # A default goal placement is given to each part (an R3 part's at its orientation).
    default = turned.replace('goal = { position = [2, 0, 8] }\n', '').replace(
        'outside = { lower = [-6, -6, -1], upper = [6, 6, 4] }', 'position = [0, 0, 9]')
    d = read_toml_disassembly(_write(tmp_path / "default", default))
    assert d.removable_part("a").goal == Placement((0.0, 0.0, 90.0))
    assert d.removable_part("b").goal == Placement((0.0, 0.0, 90.0), d.removable_part("b").placement.quat)


def test_space_names_are_the_registrys() -> None:
    assert set(SPACE_NAMES) == set(SPACES)


MISTAKES = [
    ('space = "R3"\n', 'space = "R3"\ncolour = 1\n',
     r"two.toml \[\[removable\]\] #2: unknown key 'colour'; known keys: axis, clearance"),
    ('[goal]\n', '[moving]\nname = "c"\nmesh = "cube.stl"\ndensity = 1\n\n[goal]\n',
     r"two.toml: give either \[moving\] and \[start\] \(one part to take out\) or \[\[removable\]\] tables"),
    ('[goal]\noutside = { lower = [-6, -6, -1], upper = [6, 6, 4] }\n', '',
     r"\[\[removable\]\] #1: 'goal' is missing and the file has no \[goal\] table to take it from"),
    ('name = "b"', 'name = "a"', r"\[\[removable\]\] #2: a part named 'a' is given twice; part names are unique"),
    ('name = "b"', 'name = "base"', r"\[\[removable\]\] #2: a part named 'base' is given twice"),
    ('name = "b"', 'name = "floor"', r"\[\[removable\]\] #2: a part may not be named 'floor'"),
    ('position = [-2, 0, 1.5]', 'position = [-2, 0, 15]',
     r"\[\[removable\]\] #1: the part's position \(-20.0, 0.0, 150.0\) mm lies outside the working volume"),
    ('goal = { position = [2, 0, 8] }', 'goal = { position = [2, 0, 80] }',
     r"\[\[removable\]\] #2: the goal position \(20.0, 0.0, 800.0\) mm lies outside the working volume"),
    ('space = "R3"\n', 'space = "R3"\naxis = [0, 0, 1]\n',
     r"#2: a part in the translation-only space R3 keeps its orientation, so it has no use for an 'axis'"),
    ('space = "R3"', 'space = "SO3"', r"#2: 'space' must be one of R3xS2, SE3, R3, got 'SO3'"),
    ('space = "R3"', 'space = "R3xS2"', r"#2: space R3xS2 needs the part's 'axis' of symmetry"),
    ('goal = { position = [2, 0, 8] }', 'goal = { position = [2, 0, 8], rotation = { axis = [1, 0, 0], angle = 30 } }',
     r"\[\[removable\]\] #2 goal: the goal of 'b' turns it by 30 degrees, but a part in space R3 keeps its "
     r"orientation"),
    ('goal = { position = [2, 0, 8] }', 'goal = { place = [2, 0, 8] }',
     r"\[\[removable\]\] #2 goal: unknown key 'place'; known keys: outside, position, quaternion, rotation"),
    ('goal = { position = [2, 0, 8] }', 'goal = { position = [2, 0, 8], outside = { lower = [0, 0, 0], upper = [1, 1, '
     '1] } }', r"#2 goal: give a placement \(position, rotation\) or 'outside', not both"),
    ('goal = { position = [2, 0, 8] }', 'goal = {}', r"#2 goal: give the goal as 'position'"),
    ('goal = { position = [2, 0, 8] }', 'goal = 3', r"\[\[removable\]\] #2 goal must be a table"),
    ('clearance = 0.01', 'clearance = -0.01', r"#2: 'clearance' must be at least 0, got -0.01"),
    ('resolution = 0.2', 'resolution = 0', r"#2: 'resolution' must be a positive number, got 0"),
    ('mass = 0.01\n', '', r"#2: give 'density' \(kg/m\^3\) or 'mass' \(kg\), exactly one"),
    ('position = [-2, 0, 1.5]\n', '', r"#1: 'position' is missing"),
    ('note = "beside a"', 'note = 5', r"#2: 'note' must be a non-empty string, got 5"),
]


@pytest.mark.parametrize(("old", "new", "message"), MISTAKES, ids=[m[2][:40] for m in MISTAKES])
def test_every_mistake_is_one_line(tmp_path: Path, old: str, new: str, message: str) -> None:
    with pytest.raises(InputError) as info:
        read_toml_disassembly(_write(tmp_path, _changed(old, new)))
    assert "\n" not in str(info.value)
    assert re.search(message, str(info.value)), str(info.value)


def test_one_removable_table_must_be_a_list_of_tables(tmp_path: Path) -> None:
    head, first, _second = TWO.split("[[removable]]")
    text = head + "[removable]" + first + "[volume]\nlower = [-10, -10, 0]\nupper = [10, 10, 12]\n"
    text = text.replace("[volume]", "[goal]\nposition = [0, 0, 9]\n\n[volume]", 1)
    with pytest.raises(InputError, match=r"\[\[removable\]\] is a list of tables, written \[\[removable\]\]"):
        read_toml_disassembly(_write(tmp_path, text))


def test_a_file_of_neither_kind_names_both(tmp_path: Path) -> None:
    text = TWO.split("[[removable]]")[0] + "[volume]\nlower = [-10, -10, 0]\nupper = [10, 10, 12]\n"
    with pytest.raises(InputError, match=r"the table \[moving\] is missing \(or give \[\[removable\]\] tables"):
        read_toml_disassembly(_write(tmp_path, text))
