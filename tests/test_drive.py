"""The driver (a mocap body welded to the moving part, ``scene_driven.xml``) and the driven
replay (treemission.sim.replay.dynamic, the workflow's ``drive``, ``treemission drive``):
the part follows the SM-465's planned path within the driver's stated error with no
penetration, a weakened weld or a path into the case is caught, the error metric measures
what it says, and bad input is one line with exit code 2."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from treemission.cli import main
from treemission.errors import InputError, ModelError, WorkBudgetError
from treemission.io.drive import write_drive
from treemission.io.pathfile import load_path, save_path
from treemission.model.source import AssemblySource
from treemission.planning.plan import Plan
from treemission.sim.mjcf.driver import DRIVER, ERROR_FLOOR_MM, driver_name, tracking_bound_mm
from treemission.sim.replay.dynamic import DriveReport, DriveSettings, drive_path, pose_error
from treemission.spaces import R3S2Space
from treemission.workflow import Problem, drive, plan

LIFTED = np.array([80.0, 0.0, 250.0, math.pi / 2, 0.0])
"""The SM-465's default start."""


@pytest.fixture(scope="module")
def planned(sm465_problem: Problem) -> Plan:
    """The SM-465's path from seed 1, planned and smoothed by the workflow."""
    return plan(sm465_problem, 1)


@pytest.fixture(scope="module")
def followed(sm465_problem: Problem, planned: Plan) -> DriveReport:
    """That path driven at the default 100 mm/s."""
    return drive(sm465_problem, planned)


def _into_the_wall() -> Plan:
    """From the start straight up by 40 mm: the shaft core rises into the tops of the
    bearing holes (22 mm of play below the start's 10 mm lift)."""
    states = R3S2Space.from_poses(np.array([LIFTED, LIFTED + np.array([0.0, 0.0, 40.0, 0.0, 0.0])]))
    return Plan(source=AssemblySource(builtin="sm465"), space="R3xS2", seed=0, raw=states, smoothed=states)


def test_the_driven_scene_holds_a_mocap_body_welded_to_the_part(sm465_problem: Problem) -> None:
    model = sm465_problem.driven_model
    name = driver_name(sm465_problem.assembly)
    assert name == "sm465_driver"
    body = model.body(name)
    assert model.body_mocapid[body.id] == 0 and model.nmocap == 1
    assert not np.any(model.geom_bodyid == body.id)  # no geoms: no mass, no contacts
    weld = model.equality(name)
    assert weld.type[0] == mujoco.mjtEq.mjEQ_WELD and model.eq_active0[weld.id]
    assert {int(weld.obj1id[0]), int(weld.obj2id[0])} == {body.id, model.body("mainshaft").id}
    np.testing.assert_array_equal(model.eq_data[weld.id, 3:10], [0, 0, 0, 1, 0, 0, 0])
    assert model.opt.timestep == DRIVER.timestep and tuple(weld.solref) == DRIVER.solref
    # Every keyframe puts the mocap body where it puts the part, and holds it there.
    for key in range(model.nkey):
        np.testing.assert_allclose(model.key_mpos[key], model.key_qpos[key, :3])
        np.testing.assert_allclose(model.key_mquat[key], model.key_qpos[key, 3:7])
        data = mujoco.MjData(model)
        mujoco.mj_resetDataKeyframe(model, data, key)
        start = data.qpos.copy()
        while data.time < 0.5:
            mujoco.mj_step(model, data)
        _, _, error = pose_error(data.qpos[None, :7], start[None, :7], 166.0)
        assert error[0] < ERROR_FLOOR_MM
    # The plain scene is unchanged: no driver.
    assert sm465_problem.model.nmocap == 0 and sm465_problem.model.neq == 0


def test_the_driver_follows_the_planned_path_within_its_stated_error(followed: DriveReport, planned: Plan,
                                                                     sm465_problem: Problem) -> None:
    report = followed
    assert report.speed == 100.0 and report.bound == pytest.approx(tracking_bound_mm(100.0))
    assert report.max_error <= report.bound and report.tracked
    assert report.penetrating_contacts == 0 and report.deepest is None and not report.penetrates
    assert report.min_clearance > 1.0  # the planner keeps 1 mm; the part, tracking within 0.6 mm, keeps most of it
    assert report.ok and report.summary_line().startswith("driven in MuJoCo at 100 mm/s")
    assert report.final_error < ERROR_FLOOR_MM  # settled at the goal, against gravity
    # Point travel per step at most speed x timestep, then the settling hold.
    sweep = sum(sm465_problem.space.distance(a, b) for a, b in zip(planned.smoothed[:-1], planned.smoothed[1:],
                                                                   strict=True))
    assert report.frames >= sweep / (100.0 * DRIVER.timestep) * 0.5
    assert report.sim_time == pytest.approx(report.frames * DRIVER.timestep)
    assert report.error.shape == report.clearance.shape == (report.frames,)
    assert report.max_error == report.error[report.max_error_frame] == report.error.max()
    again = drive(sm465_problem, planned)  # MuJoCo is deterministic: the same drive, bit for bit
    assert np.array_equal(again.error, report.error) and np.array_equal(again.clearance, report.clearance)


@pytest.mark.slow
@pytest.mark.parametrize("speed", [20.0, 1000.0])
def test_the_stated_error_holds_from_slow_to_the_fastest_speed(sm465_problem: Problem, planned: Plan,
                                                              speed: float) -> None:
    report = drive(sm465_problem, planned, DriveSettings(speed=speed))
    assert report.max_error <= tracking_bound_mm(speed) and report.penetrating_contacts == 0 and report.ok


def test_a_weak_weld_lags_and_fails(sm465_problem: Problem, planned: Plan) -> None:
    """The metric sees lag: the default weld's time constant (0.02 s) on the same path."""
    weak = copy.copy(sm465_problem.driven_model)
    weak.eq_solref[weak.equality(driver_name(sm465_problem.assembly)).id] = (0.02, 1.0)
    report = drive_path(planned.smoothed, sm465_problem.space, weak, DriveSettings(speed=300.0))
    assert report.max_error > 3.0 * tracking_bound_mm(300.0)
    assert not report.tracked and not report.ok
    assert "lagged" in report.failure_message() and "FAILED" in report.summary_line()


def test_the_error_metric_measures_position_and_turn() -> None:
    origin = np.array([[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]])
    moved = np.array([[0.003, 0.004, 0.0, 1.0, 0.0, 0.0, 0.0]])  # 5 mm
    half = math.sqrt(0.5)
    turned = np.array([[0.0, 0.0, 0.0, half, 0.0, 0.0, -half]])  # a quarter turn, the other sign of w
    position, turn, error = pose_error(np.vstack([moved, turned]), np.vstack([origin, -origin]), 100.0)
    np.testing.assert_allclose(position, [5.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(turn, [0.0, math.pi / 2], atol=1e-7)
    np.testing.assert_allclose(error, [5.0, 50.0 * math.pi], atol=1e-5)


def test_a_path_into_the_case_is_caught(sm465_problem: Problem) -> None:
    report = drive(sm465_problem, _into_the_wall())
    assert report.penetrating_contacts > 0 and report.deepest is not None and report.deepest.depth > 0.0
    assert report.penetrates and not report.ok
    assert report.deepest.other_geom.startswith("case_")
    assert report.max_error > tracking_bound_mm(100.0)  # the case holds the part back
    assert "went into an obstacle" in report.failure_message()
    assert report.min_clearance < 0.0


def test_a_model_without_a_driver_and_bad_settings_are_refused(sm465_problem: Problem, planned: Plan) -> None:
    with pytest.raises(ModelError, match="driven scene"):
        drive_path(planned.smoothed, sm465_problem.space, sm465_problem.model)
    with pytest.raises(WorkBudgetError, match="steps"):
        drive(sm465_problem, planned, DriveSettings(speed=0.001))
    for bad in ({"speed": 0.0}, {"speed": -1.0}, {"speed": float("nan")}, {"speed": 1001.0}, {"settle": -1.0},
                {"max_steps": 0}):
        with pytest.raises(InputError):
            DriveSettings(**bad)  # type: ignore[arg-type]


def test_the_report_file_names_the_path_it_drove(followed: DriveReport, planned: Plan, tmp_path: Path) -> None:
    path = save_path(planned, tmp_path / "path.json")
    doc = json.loads(write_drive(followed, tmp_path / "drive.json", planned, load_path(path.file)).read_text())
    assert doc["format"] == "treemission.drive/1" and doc["ok"] is True
    assert doc["path"]["file"] == "path.json" and doc["path"]["seed"] == 1
    assert doc["max_error_mm"] == followed.max_error <= doc["tracking_bound_mm"]
    assert doc["deepest_penetration"] is None and doc["penetrating_contacts"] == 0
    assert len(doc["per_frame"]["error_mm"]) == len(doc["per_frame"]["clearance_mm"]) == doc["frames"]
    bare = json.loads(write_drive(followed, tmp_path / "bare.json", planned).read_text())
    assert bare["path"] == {"file": None, "sha256": None, "seed": 1, "assembly": {"builtin": "sm465", "settings": {}}}


def test_the_command_drives_a_path_file(planned: Plan, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = save_path(planned, tmp_path / "path.json").file
    assert main(["drive", "--path", str(path), "-q"]) == 0
    out = capsys.readouterr().out
    assert out.count("\n") == 1 and "largest tracking error" in out and "0 penetrating contacts" in out
    doc = json.loads((tmp_path / "drive.json").read_text())
    assert doc["ok"] and doc["speed_mm_s"] == 100.0
    wall = save_path(_into_the_wall(), tmp_path / "wall" / "path.json").file
    assert main(["drive", "--path", str(wall), "-q"]) == 1
    captured = capsys.readouterr()
    assert "went into an obstacle" in captured.err and captured.err.count("\n") == 1
    assert json.loads((tmp_path / "wall" / "drive.json").read_text())["penetrates"] is True


@pytest.mark.parametrize("args, words", [
    (["--speed", "0"], "--speed: must be more than 0"),
    (["--speed", "5000"], "--speed: must be at most 1000"),
    (["--path", "no/such.json"], "no such path file"),
    (["--path", "PATH", "--seed", "3"], "drop --seed"),
    (["--path", "PATH", "--set", "lid=true"], "drop --set"),
    (["--path", "PATH", "--speed", "0.0001"], "pass a larger --speed"),
    (["--path", "PATH", "--out-dir", "PATH"], "not a folder"),
    (["--set", "nope=1"], "unknown sm465 setting"),
])
def test_bad_input_is_one_line_and_exit_2(planned: Plan, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                          args: list[str], words: str) -> None:
    path = save_path(planned, tmp_path / "path.json").file
    argv = ["drive", *(str(path) if a == "PATH" else a for a in args)]
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own refusals
        code = int(exc.code or 0)
    assert code == 2
    captured = capsys.readouterr()
    assert words in captured.err and captured.err.count("\n") == 1 and "Traceback" not in captured.err
    assert not (tmp_path / "drive.json").exists()
