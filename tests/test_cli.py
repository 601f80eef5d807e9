"""The command line: exit codes, one-line errors, reproducibility, outputs."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from treemission.cli import main
from treemission.workflow.stages import TIMING_KEYS


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "treemission.cli", *args], capture_output=True, text=True,
                          timeout=300)


def _without_timings(f: Path) -> dict:
    doc = json.loads(f.read_text())
    for k in TIMING_KEYS:
        doc["stats"].pop(k)
    return doc


def test_plan_writes_a_reproducible_path(tmp_path: Path) -> None:
    a, b = tmp_path / "a", tmp_path / "b"
    assert main(["plan", "--seed", "4", "--out-dir", str(a), "-q"]) == 0
    assert main(["plan", "--seed", "4", "--out-dir", str(b), "-q"]) == 0
    da, db = _without_timings(a / "path.json"), _without_timings(b / "path.json")
    assert da == db  # same seed, same path, bit for bit
    assert da["seed"] == 4 and da["format"] == "treemission.path/3"
    for key in ("iterations", "start_tree_nodes", "goal_tree_nodes", "plan_collision_checks",
                "raw_length_mm", "smoothed_length_mm"):
        assert key in da["stats"]
    assert da["stats"]["smoothed_length_mm"] <= da["stats"]["raw_length_mm"]
    assert main(["plan", "--seed", "5", "--out-dir", str(b), "-q"]) == 0
    assert _without_timings(b / "path.json")["smoothed"] != da["smoothed"]


def test_random_seed_is_printed_and_saved(tmp_path: Path) -> None:
    r = run("plan", "--out-dir", str(tmp_path))
    assert r.returncode == 0, r.stderr
    seed = int(r.stdout.split("seed ")[1].split()[0])
    assert json.loads((tmp_path / "path.json").read_text())["seed"] == seed


@pytest.mark.parametrize("args", [
    ("--iterations", "-3"),
    ("--iterations", "ten"),
    ("--seed", "-1"),
    ("--bogus",),
    ("plan", "--start", "1", "2"),
    ("plan", "--resolution", "0"),
])
def test_bad_arguments_exit_2_with_one_line(args: tuple[str, ...], tmp_path: Path) -> None:
    r = run(*args, "--out-dir", str(tmp_path))
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "error" in lines[0] and "Traceback" not in r.stderr


def test_start_in_collision_names_the_part(tmp_path: Path) -> None:
    r = run("plan", "--start", "80", "0", "240", "1.5707963", "0", "--out-dir", str(tmp_path))
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0 and "countershaft" in r.stderr
    assert not (tmp_path / "path.json").exists()


def test_goal_in_the_wall_names_the_wall(tmp_path: Path) -> None:
    r = run("plan", "--goal", "0", "92", "212.5", "0", "0", "--out-dir", str(tmp_path))
    assert r.returncode == 2 and "side wall +y" in r.stderr


def test_exhausted_budget_exits_1_and_says_what_to_try(tmp_path: Path) -> None:
    r = run("plan", "--seed", "1", "--iterations", "3", "--out-dir", str(tmp_path))
    assert r.returncode == 1
    assert "3 iterations" in r.stderr and "--iterations" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "path.json").exists()


def test_missing_and_corrupt_path_files(tmp_path: Path) -> None:
    r = run("verify", str(tmp_path / "nope.json"))
    assert r.returncode == 2 and "no such path file" in r.stderr
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    r = run("render", str(bad))
    assert r.returncode == 2 and "not valid JSON" in r.stderr and "Traceback" not in r.stderr


def test_verbose_explains_the_start(tmp_path: Path) -> None:
    r = run("plan", "--seed", "2", "-v", "--out-dir", str(tmp_path))
    assert r.returncode == 0 and r.stdout.count("lifted 10 mm") == 1


def test_help_lists_subcommands() -> None:
    r = run("--help")
    assert r.returncode == 0
    for cmd in ("run", "plan", "verify", "render", "figures", "export"):
        assert cmd in r.stdout


@pytest.mark.slow
def test_full_run_writes_everything_and_reports_the_verdict(tmp_path: Path) -> None:
    r = run("--seed", "1", "--out-dir", str(tmp_path), "--width", "320", "--height", "240")
    assert r.returncode == 0, r.stderr
    last = r.stdout.strip().splitlines()[-1]
    assert "0 penetrating contacts" in last and "min clearance" in last
    for name in ("path.json", "verification.json", "overview.png", "models.png", "path.png", "trees.png",
                 "sequence.png", "removal.mp4", "removal_still.png"):
        assert (tmp_path / name).stat().st_size > 0, name
    report = json.loads((tmp_path / "verification.json").read_text())
    assert report["penetrating_contacts"] == 0


@pytest.mark.slow
def test_verify_exits_1_on_a_penetrating_path(tmp_path: Path) -> None:
    assert main(["plan", "--seed", "2", "--out-dir", str(tmp_path), "-q"]) == 0
    good = tmp_path / "path.json"
    r = run("verify", str(good))
    assert r.returncode == 0 and "0 penetrating contacts" in r.stdout
    doc = json.loads(good.read_text())
    for key in ("raw", "smoothed"):  # sink the whole path into the gears, ends included
        doc[key] = [[p[0], p[1], p[2] - 30.0, p[3], p[4]] for p in doc[key]]
    doc["start"], doc["goal"] = doc["smoothed"][0], doc["smoothed"][-1]
    bad = tmp_path / "sunk.json"
    bad.write_text(json.dumps(doc))
    r = run("verify", str(bad))
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and "countershaft" in r.stderr and "Traceback" not in r.stderr


def test_plan_only_writes_only_the_path(tmp_path: Path) -> None:
    assert main(["plan", "--seed", "3", "--out-dir", str(tmp_path), "-q"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["manifest.json", "path.json"]


def test_bad_video_settings_fail_before_planning(tmp_path: Path) -> None:
    r = run("--seed", "1", "--width", "321", "--out-dir", str(tmp_path))
    assert r.returncode == 2 and "even" in r.stderr and r.stderr.count("\n") == 1
    assert not (tmp_path / "path.json").exists()


# --- outputs, settings and numbers: one line, exit 2, before the work (issue 6) ------------------

def _main(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def _refused(capsys: pytest.CaptureFixture[str], *args: str) -> str:
    """Run ``args`` in-process; assert exit 2, one line on stderr, no traceback, nothing
    on stdout (so no stage started: planning prints its seed first); return the line."""
    code, out, err = _main(capsys, *args)
    assert code == 2, (code, out, err)
    assert out == "" and err.count("\n") == 1 and "Traceback" not in err, (out, err)
    return err


@pytest.fixture(scope="module")
def planned(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A planned seed-1 path (read-only for the tests: they copy it when they write)."""
    out = tmp_path_factory.mktemp("planned")
    assert main(["plan", "--seed", "1", "--out-dir", str(out), "-q"]) == 0
    return out / "path.json"


def _copy(path: Path, folder: Path, name: str = "path.json") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / name
    target.write_bytes(path.read_bytes())
    return target


def test_verification_names_the_path_it_verified(planned: Path, tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    from treemission.files import sha256_file

    p = _copy(planned, tmp_path)
    code, out, _ = _main(capsys, "verify", str(p))
    assert code == 0 and "0 penetrating contacts" in out
    report = json.loads((tmp_path / "verification.json").read_text())
    assert report["path"] == {"file": "path.json", "sha256": sha256_file(p), "seed": 1,
                              "assembly": {"builtin": "sm465", "settings": {}}}
    elsewhere = tmp_path / "reports" / "v.json"
    assert _main(capsys, "verify", str(p), "--out", str(elsewhere))[0] == 0
    assert json.loads(elsewhere.read_text())["path"]["file"] == "../path.json"


def test_a_path_file_that_disagrees_with_itself_is_refused(planned: Path, tmp_path: Path,
                                                           capsys: pytest.CaptureFixture[str]) -> None:
    doc = json.loads(planned.read_text())
    doc["start"] = [0.0, 0.0, 512.5, 0.0, 0.0]  # the goal: not where the waypoints start
    bad = tmp_path / "p.json"
    bad.write_text(json.dumps(doc))
    assert "'start' (0, 0, 512.5, 0, 0) is not the first waypoint of 'smoothed'" in _refused(capsys, "verify", str(bad))


@pytest.mark.parametrize(("command", "option", "name"), [
    ("verify", "--out", "path.json"),
    ("render", "--out", "path.json"),
    ("render", "--out", "x.mp4"),  # its still, x_still.png, is the input
    ("figures", "--out-dir", "."),  # the input is called overview.png
])
def test_an_output_that_is_the_input_is_refused(planned: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                command: str, option: str, name: str) -> None:
    input_name = {"x.mp4": "x_still.png", ".": "overview.png"}.get(name, "path.json")
    p = _copy(planned, tmp_path, input_name)
    before = p.read_bytes()
    err = _refused(capsys, command, str(p), option, str(tmp_path / name))
    assert "is the input file" in err and f"choose another {option}" in err
    assert p.read_bytes() == before and sorted(f.name for f in tmp_path.iterdir()) == [input_name]


@pytest.mark.parametrize(("args", "message"), [
    (("plan", "--out-dir", "{file}"), "is a file, not a folder; choose another --out-dir"),
    (("plan", "--out-dir", "{file}/sub"), "is a file; choose another --out-dir"),
    (("plan", "--out-dir", "/proc/x"), "nothing can be written in /proc"),
    (("run", "--no-viz", "--out-dir", "/proc/x"), "nothing can be written in /proc"),
    (("run", "--out-dir", "{busy}"), "removal.mp4 is a folder, not a file"),
    (("verify", "{path}", "--out", "{dir}"), "is a folder, not a file; choose another --out"),
    (("render", "{path}", "--out", "/proc/x/v.mp4"), "nothing can be written in /proc"),
    (("figures", "{path}", "--out-dir", "{file}"), "is a file, not a folder"),
    (("export", "--out-dir", "/proc/foo"), "nothing can be written in /proc"),
    (("export", "--out-dir", "{file}", "--no-thumbnail"), "is a file, not a folder"),
])
def test_a_bad_output_location_fails_before_the_work(planned: Path, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str],
                                                     args: tuple[str, ...], message: str) -> None:
    file = tmp_path / "a_file"
    file.write_text("keep")
    busy = tmp_path / "busy"
    (busy / "removal.mp4").mkdir(parents=True)
    places = {"file": file, "dir": tmp_path, "busy": busy, "path": _copy(planned, tmp_path / "in")}
    err = _refused(capsys, *(a.format(**places) for a in args))
    assert message in err
    assert file.read_text() == "keep" and not (busy / "path.json").exists()


@pytest.mark.parametrize(("args", "message"), [
    (("--camera", "nosuch"), "unknown camera 'nosuch'; the model's cameras: overview, side; choose one with --camera"),
    (("--width", "4000"), "--width: must be an even whole number from 2 to 1920, got 4000"),
    (("--height", "1082"), "--height: must be an even whole number from 2 to 1080"),
    (("--fps", "1000"), "--fps: must be a whole number from 1 to 240"),
    (("--goal", "0", "0", "512.5", "0", "1e300"),   # no path file holds it
     "--goal holds an angle of 1e+300 rad, beyond the limit |theta|, |phi| <= 1000 rad"),
])
def test_every_setting_is_checked_before_planning(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                  args: tuple[str, ...], message: str) -> None:
    try:
        err = _refused(capsys, "run", "--seed", "1", "--out-dir", str(tmp_path / "r"), *args)
    except SystemExit as exc:  # argparse exits from inside main()
        assert exc.code == 2
        err = capsys.readouterr().err
    assert message in err
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("width", ["0", "1", "3"])
def test_the_width_message_states_the_true_bound(width: str) -> None:
    r = run("--width", width)
    assert r.returncode == 2 and f"must be an even whole number from 2 to 1920, got {width}" in r.stderr


@pytest.mark.slow
def test_a_run_leaves_one_identifiable_set(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    from treemission.files import sha256_file
    from treemission.viz import video as render

    small = ("--width", "160", "--height", "120", "--fps", "10")
    assert _main(capsys, "--seed", "1", "--out-dir", str(tmp_path), "-q", *small)[0] == 0
    doc = json.loads((tmp_path / "manifest.json").read_text())
    assert doc["complete"] is True and doc["seed"] == 1 and doc["path"] == "path.json"
    assert sorted(doc["outputs"]) == sorted(p.name for p in tmp_path.iterdir() if p.name != "manifest.json")
    assert all(sha256_file(tmp_path / n) == e["sha256"] for n, e in doc["outputs"].items())

    def interrupted(*_args: object, **_kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(render, "render_video", interrupted)  # Ctrl-C while rendering seed 2
    assert _main(capsys, "--seed", "2", "--out-dir", str(tmp_path), "-q", *small)[0] == 130
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "removal.mp4" not in names and "removal_still.png" not in names  # seed 1's video is gone
    doc = json.loads((tmp_path / "manifest.json").read_text())
    assert doc["complete"] is False and doc["seed"] == 2
    assert sorted(doc["outputs"]) == [n for n in names if n != "manifest.json"]
    assert json.loads((tmp_path / "path.json").read_text())["seed"] == 2
    assert json.loads((tmp_path / "verification.json").read_text())["path"]["seed"] == 2
    monkeypatch.undo()
    # A stage command adds to the set of its own path, and a plan starts a new one.
    assert _main(capsys, "render", str(tmp_path / "path.json"), *small)[0] == 0
    assert "removal.mp4" in json.loads((tmp_path / "manifest.json").read_text())["outputs"]
    assert _main(capsys, "plan", "--seed", "3", "--out-dir", str(tmp_path), "-q")[0] == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["manifest.json", "path.json"]


def _zigzag(folder: Path, corners: int) -> Path:
    import numpy as np

    from treemission.io.pathfile import save_path
    from treemission.model.source import AssemblySource
    from treemission.planning.plan import Plan
    from treemission.spaces import R3S2Space

    # Between two far corners of the SM-465's working volume (the path's bounds are its problem's)
    lower, upper = (-250.0, -200.0, 62.5), (250.0, 200.0, 572.5)
    states = R3S2Space.from_poses(np.array([[*(lower if i % 2 else upper), 0.0, 0.0] for i in range(corners)]))
    save_path(Plan(AssemblySource(builtin="sm465"), "R3xS2", 0, states, states), folder / "zigzag.json")
    return folder / "zigzag.json"


def test_work_beyond_the_budgets_is_refused_with_the_numbers(planned: Path, tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    p = _copy(planned, tmp_path)
    err = _refused(capsys, "verify", str(p), "--resolution", "1e-6")
    assert re.search(r"at a resolution of 1e-06 mm takes \d\.\d\de\+0[89] frames, more than the budget of 2000000",
                     err)
    assert "--resolution" in err
    zigzag = _zigzag(tmp_path, 1301)  # 1300 legs of 819 mm, inside the working volume: 1065 m
    err = _refused(capsys, "render", str(zigzag))  # 10 mm a frame, and the held frames
    assert re.search(r"takes 106\d\d\d frames at 24 frames/s and 240 mm/s, more than the budget of 100000 frames",
                     err), err
    err = _refused(capsys, "verify", str(zigzag))  # 0.5 mm a frame
    assert "takes 2.13e+06 frames, more than the budget of 2000000" in err
    assert sorted(f.name for f in tmp_path.iterdir()) == ["path.json", "zigzag.json"]


def test_plan_quiet_prints_the_final_summary(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _main(capsys, "plan", "--seed", "1", "--out-dir", str(tmp_path), "-q")
    assert code == 0 and err == ""
    assert len(out.splitlines()) == 1
    assert re.fullmatch(rf"path: {re.escape(str(tmp_path / 'path.json'))} \(seed 1, \d+ waypoints, \d+ mm\)\n", out)


def test_start_equal_to_goal_smooths_to_one_motion(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pose = ("0", "0", "512.5", "0", "0")
    assert _main(capsys, "plan", "--seed", "1", "--start", *pose, "--goal", *pose, "--out-dir", str(tmp_path))[0] == 0
    doc = json.loads((tmp_path / "path.json").read_text())
    assert doc["stats"]["smoothed_waypoints"] <= doc["stats"]["raw_waypoints"]
    assert doc["smoothed"] == [[0.0, 0.0, 512.5, 0.0, 0.0]] * 2


@pytest.mark.slow
def test_bench_exits_1_when_a_seed_fails(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _main(capsys, "bench", "--seeds", "2", "--iterations", "1", "--no-verify", "--executor",
                           "serial", "--out-dir", str(tmp_path))
    assert code == 1 and re.search(r"^rrt-connect +0/2 ", out, re.M), out
    assert err.count("\n") == 1
    assert "2 of 2 rrt-connect runs found no path within 30 s or 1 iterations (seeds 1, 2" in err
    assert (tmp_path / "runs.csv").is_file() and (tmp_path / "summary.json").is_file()


@pytest.mark.parametrize(("word", "hint"), [("plna", " (did you mean 'plan'?)"), ("xyzzy", "")])
def test_an_unknown_command_is_named(word: str, hint: str) -> None:
    r = run(word)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    known = "run, plan, sequence, verify, drive, render, figures, export, bench"
    assert f"unknown command '{word}'{hint}; known commands: {known}" in r.stderr


def test_a_name_with_a_line_break_stays_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    err = _refused(capsys, "verify", str(tmp_path / "a\nb.json"))
    assert "a\\nb.json': no such path file" in err
    try:
        err = _refused(capsys, "run", "--camera", "x\ry", "--out-dir", str(tmp_path / "r"))
    except SystemExit as exc:
        assert exc.code == 2
        err = capsys.readouterr().err
    assert "unknown camera 'x\\ry'" in err and err.count("\n") == 1


def test_export_refuses_a_folder_with_other_files_before_any_work(tmp_path: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "sm465.xml").write_text("<mujoco/>")
    (tmp_path / "important.txt").write_text("mine")
    err = _refused(capsys, "export", "--out-dir", str(tmp_path))
    assert "holds files an export does not write (important.txt)" in err and "--out-dir" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["important.txt", "sm465.xml"]


@pytest.mark.parametrize("resolution", ["0.1", "82.5", "1000"])
def test_a_resolution_the_geometry_cannot_certify_is_refused_before_planning(
        capsys: pytest.CaptureFixture[str], tmp_path: Path, resolution: str) -> None:
    code, out, err = _main(capsys, "plan", "--seed", "1", "--resolution", resolution, "--out-dir", str(tmp_path))
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "pass a --resolution from 0.166 to 82 mm" in err
    assert not any(tmp_path.iterdir())


@pytest.mark.parametrize(("args", "message"), [
    (("--assembly", "nosuch"), "unknown assembly 'nosuch'; built-in assemblies: sm465"),
    (("--set", "nosuch=1"), "unknown sm465 setting 'nosuch'"),
    (("--set", "bearing_radius"), "a setting must be written key=value"),
    (("--start", "1", "2", "3"), "--start needs 5 numbers for the R3xS2 space"),
    (("--problem", "nosuch.toml"), "nosuch.toml: no such problem file"),
])
def test_a_bad_problem_choice_is_one_line_before_planning(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                                          args: tuple[str, ...], message: str) -> None:
    code, out, err = _main(capsys, "plan", "--seed", "1", *args, "--out-dir", str(tmp_path))
    assert code == 2 and "path found" not in out
    assert err.count("\n") == 1 and message in err, err
    assert not (tmp_path / "path.json").exists()


def test_a_v3_path_file_names_its_space_and_assembly(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    assert _main(capsys, "plan", "--seed", "1", "--out-dir", str(tmp_path))[0] == 0
    doc = json.loads((tmp_path / "path.json").read_text())
    assert doc["format"] == "treemission.path/3" and doc["space"] == "R3xS2"
    assert doc["pose_layout"] == ["x", "y", "z", "theta", "phi"]
    assert doc["assembly"] == {"builtin": "sm465", "settings": {}}


@pytest.mark.slow
def test_bench_plans_a_problem_at_its_own_resolution(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The peg's 1 mm of play needs its file's finer resolution: bench must use it."""
    problem = Path(__file__).parents[1] / "problems" / "peg_in_hole" / "peg.toml"
    code, out, err = _main(capsys, "bench", "--problem", str(problem), "--seeds", "1", "--executor", "serial",
                           "--out-dir", str(tmp_path))
    assert code == 0, err
    assert re.search(r"^rrt-connect +1/1 +1/1 ", out, re.M), out  # solved, and certified by MuJoCo


@pytest.mark.parametrize("name", ["runs.csv", "summary.json", "plan_time_distribution.png", "success_vs_budget.png"])
def test_bench_checks_its_outputs_before_any_run(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                name: str) -> None:
    """Issue 16, item 10: ``runs.csv`` or ``summary.json`` existing as folders failed
    with IsADirectoryError after the whole bench."""
    (tmp_path / name).mkdir()
    err = _refused(capsys, "bench", "--seeds", "1", "--iterations", "5", "--no-verify", "--executor", "serial",
                   "--out-dir", str(tmp_path))
    assert f"{name} is a folder, not a file; choose another --out-dir" in err


@pytest.mark.parametrize(("args", "message"), [
    (("bench", "--budget", "1e308"), "--budget: must be at most 86400, got 1e308"),
    (("bench", "--seeds", "1000000000"), "--seeds: must be at most 100000"),
    (("bench", "--executor", "local:100000"), "worker processes; at most"),
    (("plan", "--iterations", str(10**12)), "--iterations: must be at most 1e+07"),
    (("plan", "--smooth-attempts", str(10**12)), "--smooth-attempts: must be at most 1e+06"),
])
def test_counts_and_budgets_are_bounded_with_the_bound_named(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                             args: tuple[str, ...], message: str) -> None:
    """A budget of 1e308 s failed in the bench's plots (axis limits cannot be NaN or Inf)
    after the whole bench; the counts had no upper bound."""
    try:
        code = main([*args, "--out-dir", str(tmp_path / "out")])
    except SystemExit as exc:  # argparse exits from inside main()
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    assert code == 2 and err.count("\n") == 1 and message in err, (code, out, err)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(("planner", "message"), [
    ("prm", "unknown planner 'prm'; planners: rrt-connect, lazy-prm, ompl-rrt-connect; check --planner"),
    ("lazy-prm:neighbors=3", "planner lazy-prm"),
    ("ompl-rrt-connect", "--planner ompl-rrt-connect plans in SE3 only, and mainshaft is planned in R3xS2"),
])
def test_a_planner_that_cannot_plan_the_problem_is_refused_before_planning(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], planner: str, message: str) -> None:
    assert main(["plan", "--planner", planner, "--out-dir", str(tmp_path), "-q"]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err and "Traceback" not in err
    assert not (tmp_path / "path.json").exists()


def test_plan_takes_another_planner_and_records_it(tmp_path: Path) -> None:
    assert main(["plan", "--planner", "lazy-prm", "--seed", "2", "--out-dir", str(tmp_path), "-q"]) == 0
    doc = json.loads((tmp_path / "path.json").read_text())
    assert doc["stats"]["planner"] == "lazy-prm" and doc["stats"]["settings"]["planner"] == "lazy-prm"
