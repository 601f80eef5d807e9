"""The command line: exit codes, one-line errors, reproducibility, outputs."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from treemission.cli import main
from treemission.pipeline import TIMING_KEYS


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
    assert da["seed"] == 4 and da["format"] == "treemission.path/1"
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
    r = run("plan", "--start", "80", "0", "227.5", "1.5707963", "0", "--out-dir", str(tmp_path))
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0 and "countershaft" in r.stderr
    assert not (tmp_path / "path.json").exists()


def test_goal_in_the_wall_names_the_wall(tmp_path: Path) -> None:
    r = run("plan", "--goal", "0", "92", "200", "0", "0", "--out-dir", str(tmp_path))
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


def test_verify_exits_1_on_a_penetrating_path(tmp_path: Path) -> None:
    assert main(["plan", "--seed", "2", "--out-dir", str(tmp_path), "-q"]) == 0
    good = tmp_path / "path.json"
    r = run("verify", str(good))
    assert r.returncode == 0 and "0 penetrating contacts" in r.stdout
    doc = json.loads(good.read_text())
    doc["smoothed"] = [[p[0], p[1], p[2] - 30.0, p[3], p[4]] for p in doc["smoothed"]]  # sink it into the gears
    bad = tmp_path / "sunk.json"
    bad.write_text(json.dumps(doc))
    r = run("verify", str(bad))
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and "countershaft" in r.stderr and "Traceback" not in r.stderr


def test_plan_only_writes_only_the_path(tmp_path: Path) -> None:
    assert main(["plan", "--seed", "3", "--out-dir", str(tmp_path), "-q"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["path.json"]


def test_bad_video_settings_fail_before_planning(tmp_path: Path) -> None:
    r = run("--seed", "1", "--width", "321", "--out-dir", str(tmp_path))
    assert r.returncode == 2 and "even" in r.stderr and r.stderr.count("\n") == 1
    assert not (tmp_path / "path.json").exists()
