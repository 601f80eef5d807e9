"""The one error policy: library code raises treemission's own errors about the problem;
settings reject bad values with InputError; the CLI adds the advice about its options and
turns only deliberate errors into exit codes (a bug keeps its traceback)."""

from __future__ import annotations

import argparse
import ast
import re
from collections.abc import Callable
from pathlib import Path

import pytest

import treemission
from treemission.cli import app as cli
from treemission.cli import commands
from treemission.collision import CollisionSettings
from treemission.errors import InputError, PlanningFailedError, RenderBackendError
from treemission.planning import Budget, RRTConnectSettings
from treemission.planning.smoothing import SmoothingSettings
from treemission.sim.replay import ReplaySettings
from treemission.spaces import SpaceSettings
from treemission.viz.figures.settings import FigureSettings
from treemission.viz.video import RenderSettings
from treemission.workflow import PlanSettings, Problem, plan

PACKAGE = Path(treemission.__file__).parent
FLAG = re.compile(r"(?<![\w-])--[a-z][a-z-]*")
"""A command-line option such as ``--iterations``."""

BAD_SETTINGS: dict[str, Callable[[], object]] = {
    "smoothing attempts": lambda: SmoothingSettings(attempts=-1),
    "planner iterations": lambda: Budget(iterations=0),
    "planner connect radius": lambda: RRTConnectSettings(connect_radius=-1.0),
    "replay resolution": lambda: ReplaySettings(resolution=0.0),
    "replay clearance cutoff": lambda: ReplaySettings(clearance_cutoff=-1.0),
    "replay block motion": lambda: ReplaySettings(block_motion=0.0),
    "replay progress": lambda: ReplaySettings(progress_every=0),
    "figure dpi": lambda: FigureSettings(dpi=1),
    "figure faces": lambda: FigureSettings(max_faces=2),
    "figure alpha": lambda: FigureSettings(static_alpha=2.0),
    "render width": lambda: RenderSettings(width=0),
    "collision resolution": lambda: CollisionSettings(resolution=0.0),
    "space box": lambda: SpaceSettings(lower=(0.0, 0.0, 0.0), upper=(0.0, 0.0, 0.0), step_size=1.0,
                                       step_size_rot=0.1, w_rot=1.0),
}


@pytest.mark.parametrize("name", list(BAD_SETTINGS))
def test_settings_reject_bad_values_with_input_error(name: str) -> None:
    with pytest.raises(InputError):
        BAD_SETTINGS[name]()


def _library_modules() -> list[Path]:
    return [f for f in sorted(PACKAGE.rglob("*.py")) if "cli" not in f.relative_to(PACKAGE).parts]


def test_library_error_messages_name_no_command_line_option() -> None:
    found = []
    for f in _library_modules():
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Raise) and node.exc is not None:
                found += [f"{f.relative_to(PACKAGE)}:{node.lineno}: {c.value!r}" for c in ast.walk(node.exc)
                          if isinstance(c, ast.Constant) and isinstance(c.value, str) and FLAG.search(c.value)]
    assert found == []


def test_settings_checks_raise_only_input_error() -> None:
    found = []
    for f in _library_modules():
        for fn in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if not (isinstance(fn, ast.FunctionDef) and fn.name == "__post_init__"):
                continue
            for node in ast.walk(fn):
                if isinstance(node, ast.Raise) and node.exc is not None:
                    raised = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
                    if not (isinstance(raised, ast.Name) and raised.id == "InputError"):
                        found.append(f"{f.relative_to(PACKAGE)}:{node.lineno}")
    assert found == []


def test_planning_failure_is_about_the_search_and_the_cli_adds_the_advice(sm465_problem: Problem) -> None:
    settings = PlanSettings(budget=Budget(iterations=3))
    with pytest.raises(PlanningFailedError) as caught:
        plan(sm465_problem, 1, settings)
    assert "3 iterations" in str(caught.value) and not FLAG.search(str(caught.value))
    line = cli._error_line(caught.value)
    assert line.startswith("treemission: error: no path found") and "--iterations" in line and "\n" not in line


def test_an_unusable_gl_backend_is_bad_input() -> None:
    assert RenderBackendError.exit_code == 2


def test_a_value_error_in_a_command_is_a_bug_with_its_traceback(monkeypatch: pytest.MonkeyPatch,
                                                               tmp_path: Path) -> None:
    def buggy(args: argparse.Namespace) -> int:
        raise ValueError("a bug, not a user mistake")

    monkeypatch.setitem(commands.COMMANDS, "plan", buggy)
    with pytest.raises(ValueError, match="a bug"):
        cli.main(["plan", "--out-dir", str(tmp_path)])


def test_an_input_error_in_a_command_is_one_line_and_exit_2(monkeypatch: pytest.MonkeyPatch,
                                                           capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    def bad_input(args: argparse.Namespace) -> int:
        raise InputError("the widget must be blue, got red")

    monkeypatch.setitem(commands.COMMANDS, "plan", bad_input)
    assert cli.main(["plan", "--out-dir", str(tmp_path)]) == 2
    assert capsys.readouterr().err == "treemission: error: the widget must be blue, got red\n"
