"""benchmarks/planar_reach.py: the lattice search in the shafts' plane, on the SM-465 with a
wide bearing (the shaft gets out) and a tight one (it does not), at a coarse lattice."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from benchmarks.planar_reach import main, planar_reach

from treemission.assemblies.source import problem_source
from treemission.collision.world import placed
from treemission.model.source import AssemblySource
from treemission.workflow import load_problem

ROOT = Path(__file__).resolve().parent.parent


def _sm465(radius: str):
    return load_problem(AssemblySource(builtin="sm465", settings=(("bearing_radius", radius),)))


def test_with_the_standard_bearing_the_shaft_gets_clear_above_the_case() -> None:
    problem = _sm465("40")
    reach = planar_reach(problem, step=4.0, turn=1.0)
    assert reach.clear is not None and not reach.exhausted
    checker = problem.checker(problem.collision_settings())
    assert checker.is_valid(reach.clear)
    # wholly above the case and the countershaft: its lowest point above their highest
    top = max(float(placed(part.collision, part.placement).bounds[1][2]) for part in problem.assembly.static)
    lowest = float((problem.space.rotation(reach.clear) @ problem.assembly.moving.collision.vertices.T)[2].min())
    assert lowest + reach.clear[2] > top >= 312.5
    # it had to slide out of the +x bearing and tilt on the way
    assert reach.s[0] < -60 and reach.tilt[1] > 20


def test_with_a_24_mm_bearing_the_tail_stays_in_the_wall_at_this_lattice() -> None:
    problem = _sm465("24")
    reach = planar_reach(problem, step=2.0, turn=0.5)
    assert reach.clear is None and reach.exhausted
    # the tail end (165 mm along the axis) stays outside the +x wall's outer face (165 mm)
    start_x = float(problem.space.from_placement(problem.assembly.start)[0])
    tail_end = start_x + reach.s[0] + 165 * np.cos(np.radians(max(abs(t) for t in reach.tilt)))
    assert tail_end > 165


def test_an_upright_part_from_a_problem_file_is_searched_in_the_x_z_plane() -> None:
    """The peg stands upright in its hole (STL meshes, a TOML problem): it comes straight out."""
    problem = load_problem(problem_source(ROOT / "problems" / "peg_in_hole" / "peg.toml"))
    reach = planar_reach(problem, step=1.0, turn=1.0)
    assert reach.clear is not None
    assert problem.checker(problem.collision_settings()).is_valid(reach.clear)
    assert reach.clear[2] > problem.space.from_placement(problem.assembly.start)[2]


def test_a_part_with_no_axis_is_refused() -> None:
    problem = load_problem(problem_source(ROOT / "problems" / "window" / "window.cfg"))
    with pytest.raises(ValueError, match="needs a part with an axis"):
        planar_reach(problem)


def test_the_command_line_refuses_a_setting_without_a_value(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as e:
        main(["--set", "bearing_radius"])
    assert e.value.code == 2
    assert "KEY=VALUE" in capsys.readouterr().err
