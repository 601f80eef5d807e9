"""What a command reads and what it may write (issue 16, items 5, 6, 8, 11).

* A path file records the identity of every file its problem reads (the problem file and
  its meshes, pieces and visuals): a changed mesh is named and refused, an old path file
  (``treemission.path/2``: the problem file's hash only) still loads, and says so.
* Every bound on a path is the problem's own: a problem whose working volume reaches
  beyond 10 m plans, runs and verifies, a path at the corners of the largest working
  volume any problem may have is written and read back, and a path outside its problem's
  volume is refused once the problem is known.
* No output of ``verify``, ``render``, ``figures``, ``run``, ``plan`` or ``export`` is an
  input of its problem, nor a file of a run set that is not the command's to make.
* What the numbers alone refuse is refused before any collision checker or MuJoCo model
  is built.

The problems are small TOML files written here (a box to take off a block), so each
command takes seconds.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import trimesh

from treemission.cli import main
from treemission.errors import InputError

BOX_PROBLEM = """
[problem]
unit = "{unit}"

[[static]]
name = "block"
mesh = "block.stl"
{pieces}
[moving]
name = "lid"
mesh = "lid.stl"
density = 1000

[start]
position = [{start}]

[goal]
position = [{goal}]

[volume]
lower = [{lower}]
upper = [{upper}]
"""


def write_box_problem(folder: Path, *, size: float = 10.0, start: str = "0, 0, 40", goal: str = "0, 0, 80",
                      lower: str = "-60, -60, 20", upper: str = "60, 60, 160", unit: str = "mm",
                      pieces: bool = False) -> Path:
    """``folder/box.toml``: a block (a cube of 2 ``size``, its pieces itself when
    ``pieces``) and a cube of ``size`` above it to take away (lengths in ``unit``)."""
    folder.mkdir(parents=True, exist_ok=True)
    trimesh.creation.box((2 * size, 2 * size, 2 * size)).export(folder / "block.stl")
    trimesh.creation.box((size, size, size)).export(folder / "lid.stl")
    listed = 'pieces = ["block.stl"]\n' if pieces else ""
    path = folder / "box.toml"
    path.write_text(BOX_PROBLEM.format(unit=unit, start=start, goal=goal, lower=lower, upper=upper, pieces=listed))
    return path


def _main(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def _refused(capsys: pytest.CaptureFixture[str], *args: str) -> str:
    code, out, err = _main(capsys, *args)
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err, (code, out, err)
    return err


def _plan(capsys: pytest.CaptureFixture[str], problem: Path, out: Path, *extra: str) -> Path:
    code, _out_text, err = _main(capsys, "plan", "--problem", str(problem), "--seed", "1", "--out-dir", str(out),
                                "-q", *extra)
    assert code == 0, err
    return out / "path.json"


@pytest.fixture()
def box(tmp_path: Path) -> Path:
    return write_box_problem(tmp_path / "problem")


# --- 5: the identity of every file a problem reads ------------------------------------------


def test_a_path_file_records_every_file_its_problem_reads(box: Path, tmp_path: Path,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    from treemission.files import sha256_file

    path = _plan(capsys, box, tmp_path / "out")
    doc = json.loads(path.read_text())
    assert doc["format"] == "treemission.path/3"
    assert doc["assembly"]["sha256"] == sha256_file(box)
    assert doc["assembly"]["files"] == {name: sha256_file(box.parent / name) for name in ("block.stl", "lid.stl")}


@pytest.mark.parametrize("changed", ["block.stl", "lid.stl", "block_piece.stl"])
def test_verify_refuses_a_path_whose_mesh_changed_and_names_it(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                               changed: str) -> None:
    """Issue 16, item 5: the path was planned for the old mesh; replayed against the new
    one it could say "verified" about another problem."""
    box = write_box_problem(tmp_path / "problem")
    text = box.read_text().replace('mesh = "block.stl"\n', 'mesh = "block.stl"\npieces = ["block_piece.stl"]\n')
    box.write_text(text)
    shutil.copy(box.parent / "block.stl", box.parent / "block_piece.stl")
    path = _plan(capsys, box, tmp_path / "out")
    assert _main(capsys, "verify", str(path))[0] == 0
    grown = trimesh.load(box.parent / changed, force="mesh")
    grown.apply_scale(1.01)
    grown.export(box.parent / changed)
    err = _refused(capsys, "verify", str(path), "--out", str(tmp_path / "again.json"))
    assert f"{changed} has changed since the path was planned (SHA-256 differs)" in err
    assert not (tmp_path / "again.json").exists()


def test_an_older_path_file_loads_and_says_its_meshes_are_unchecked(box: Path, tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture[str]) -> None:
    path = _plan(capsys, box, tmp_path / "out")
    doc = json.loads(path.read_text())
    doc["format"] = "treemission.path/2"
    del doc["assembly"]["files"]
    old = tmp_path / "old.json"
    old.write_text(json.dumps(doc))
    code, out, err = _main(capsys, "verify", str(old))
    assert code == 0, err
    assert "records only the SHA-256 of the problem file" in out and "unchecked" in out
    box.write_text(box.read_text() + "\n")  # the problem file itself is still checked
    assert "box.toml has changed since the path was planned" in _refused(capsys, "verify", str(old))


def test_a_problem_that_reads_other_files_than_recorded_is_refused(box: Path, tmp_path: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    from treemission.assemblies.source import read_problem
    from treemission.io.pathfile import load_path

    source = load_path(_plan(capsys, box, tmp_path / "out")).plan.source
    assert source.files is not None and [name for name, _ in source.files] == ["block.stl", "lid.stl"]
    missing = dataclasses.replace(source, files=source.files[:1])
    with pytest.raises(InputError, match=r"lid.stl: the problem now reads this file, which it did not read"):
        read_problem(missing)
    extra = dataclasses.replace(source, files=(*source.files, ("gone.stl", "0" * 64)))
    with pytest.raises(InputError, match=r"no longer reads gone.stl"):
        read_problem(extra)


# --- 6: every bound is the problem's own ---------------------------------------------------------


def test_a_problem_beyond_10_m_plans_runs_and_verifies(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 16, item 6: a goal at 12 000 mm planned and ran, then verify refused the path
    file by a bound of its own (10 000 mm)."""
    box = write_box_problem(tmp_path / "problem", size=100.0, start="0, 0, 11800", goal="0, 0, 12000",
                            lower="-500, -500, 0", upper="500, 500, 13000")
    out = tmp_path / "out"
    code, _, err = _main(capsys, "run", "--problem", str(box), "--seed", "1", "--no-viz", "--out-dir", str(out),
                         "-q")
    assert code == 0, err
    assert json.loads((out / "path.json").read_text())["goal"][2] == 12000.0
    code, out_text, err = _main(capsys, "verify", str(out / "path.json"), "--out", str(tmp_path / "v.json"))
    assert code == 0 and "verified" in out_text, err


@pytest.mark.parametrize("space", ["SE3", "R3xS2"])
def test_a_path_on_the_corners_of_the_largest_volume_is_written_and_read_back(slot: object, tmp_path: Path,
                                                                              space: str) -> None:
    """The bounds each format accepts: a problem file's working volume up to
    MAX_COORDINATE_MM on every axis, a path file's poses within it, and the problem's own
    check of the path: poses on the volume's corners pass all three."""
    from itertools import product

    from treemission.io.pathfile import load_path, save_path
    from treemission.limits import MAX_COORDINATE_MM
    from treemission.model.assembly import Box
    from treemission.model.source import AssemblySource
    from treemission.planning.plan import Plan
    from treemission.spaces import SPACES, space_for
    from treemission.workflow import Problem, check_plan

    far = MAX_COORDINATE_MM
    folder = tmp_path / "problem"
    box = write_box_problem(folder, start=f"{far}, {-far}, {far}", goal=f"{-far}, {far}, {-far}",
                            lower=f"{-far}, {-far}, {-far}", upper=f"{far}, {far}, {far}")
    from treemission.assemblies.toml_problem import read_toml_problem

    assert read_toml_problem(box).volume == Box((-far,) * 3, (far,) * 3)
    in_m = write_box_problem(tmp_path / "in_m", size=0.01, start="1000, 0, 0", goal="0, 0, 0",
                             lower="-1000, -1000, -1000", upper="1000, 1000, 1000", unit="m")
    assert read_toml_problem(in_m).volume.upper == (far, far, far)
    beyond = write_box_problem(tmp_path / "beyond", lower=f"{-far * 1.0001}, 0, 0", upper=f"{far}, 1, 1")
    with pytest.raises(InputError, match=r"\[volume\]: 'lower' holds a coordinate of -?1.0001e\+06 mm, beyond"):
        read_toml_problem(beyond)

    assembly = dataclasses.replace(slot, volume=Box((-far,) * 3, (far,) * 3))  # type: ignore[type-var]
    if space == "R3xS2":
        assembly = dataclasses.replace(assembly, moving=dataclasses.replace(assembly.moving, axis=(0.0, 0.0, 1.0)))
    problem = Problem(AssemblySource(builtin="slot"), assembly)
    assert space_for(assembly, kind=space).name == space
    codec = SPACES[space]
    corners = np.array(list(product((-far, far), repeat=3)), dtype=np.float64)
    tail = [0.3, 1.2] if space == "R3xS2" else [0.5, 0.5, 0.5, 0.5]
    poses = np.array([[*c, *tail] for c in corners])
    states = codec.from_poses(poses)
    plan = Plan(AssemblySource(builtin="slot"), space, 1, states, states[[0, -1]])
    save_path(plan, tmp_path / "corners.json")
    back = load_path(tmp_path / "corners.json").plan
    np.testing.assert_array_equal(back.raw[:, :3], corners)
    check_plan(problem, back)  # on the corners of the problem's own volume: in it
    small = Problem(problem.source, dataclasses.replace(assembly, volume=Box((-1e5,) * 3, (1e5,) * 3)))
    with pytest.raises(InputError, match=r"the path's 'smoothed'\[0\] position \(-1e\+06, -1e\+06, -1e\+06\) mm lies "
                                         r"outside the working volume of slot"):
        check_plan(small, back)


def test_verify_refuses_a_path_outside_its_problems_volume(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A path file of the SM-465 with a waypoint 9 m out: within what a path file may hold,
    outside the SM-465's working volume, so no path planned for it; refused before the
    replay, naming the waypoint."""
    sample = json.loads((Path(__file__).parents[1] / "renders" / "sample_path.json").read_text())
    sample["smoothed"][3][0] = 9000.0
    bad = tmp_path / "far.json"
    bad.write_text(json.dumps(sample))
    err = _refused(capsys, "verify", str(bad))
    assert "the path's 'smoothed'[3] position (9000," in err and "outside the working volume of sm465" in err


# --- 8: an input is never overwritten, nor a file of a run set ------------------------------------


@pytest.fixture()
def planned_box(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> Path:
    """A run of the box problem (folder ``run``: its set, with a manifest)."""
    box = write_box_problem(tmp_path / "problem", pieces=True)
    code, _, err = _main(capsys, "run", "--problem", str(box), "--seed", "1", "--no-viz", "--out-dir",
                         str(tmp_path / "run"), "-q")
    assert code == 0, err
    return tmp_path / "run" / "path.json"


@pytest.mark.parametrize(("command", "target", "message"), [
    ("verify", "problem/box.toml", "is the input file"),
    ("verify", "problem/block.stl", "is the input file"),
    ("verify", "run/index.html", "is a file of the run in"),
    ("verify", "run/manifest.json", "is the manifest of the run in"),
    ("render", "problem/lid.stl", "is the input file"),
    ("render", "run/index.html", "is a file of the run in"),
])
def test_an_output_onto_an_input_or_a_run_file_is_refused(planned_box: Path, capsys: pytest.CaptureFixture[str],
                                                          command: str, target: str, message: str) -> None:
    """Issue 16, item 8: ``verify P --out`` onto the problem file or its mesh, or onto a
    run's page or manifest, exited 0 and replaced the file with the report."""
    root = planned_box.parent.parent
    file = root / target
    before = file.read_bytes()
    extra = ["--width", "64", "--height", "48", "--fps", "2"] if command == "render" else []
    err = _refused(capsys, command, str(planned_box), "--out", str(file), *extra)
    assert message in err and "choose another --out" in err
    assert file.read_bytes() == before


def test_a_stage_may_replace_its_own_file_of_a_run_set(planned_box: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = _main(capsys, "verify", str(planned_box))
    assert code == 0, err
    doc = json.loads((planned_box.parent / "manifest.json").read_text())
    assert "verification.json" in doc["outputs"] and doc["complete"] is True


def test_run_and_export_never_write_over_or_remove_an_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A problem whose files lie in the output folder: ``run`` keeps them (even when an
    old manifest lists them), ``export`` refuses a folder it would replace with them in
    it."""
    from treemission.files import sha256_file

    folder = tmp_path / "here"
    box = write_box_problem(folder)
    (folder / "manifest.json").write_text(json.dumps({
        "format": "treemission.manifest/1", "complete": True, "seed": 1, "path": "path.json",
        "outputs": {"lid.stl": {"sha256": sha256_file(folder / "lid.stl"), "bytes": 1}}}))
    assert _main(capsys, "plan", "--problem", str(box), "--seed", "1", "--out-dir", str(folder), "-q")[0] == 0
    assert (folder / "lid.stl").exists() and (folder / "block.stl").exists()
    models = tmp_path / "model"
    models.mkdir()
    (models / "assets").mkdir()
    inside = write_box_problem(tmp_path / "elsewhere")
    shutil.move(inside.parent / "lid.stl", models / "assets" / "lid.stl")
    inside.write_text(inside.read_text().replace('"lid.stl"', f'"{models / "assets" / "lid.stl"}"'))
    err = _refused(capsys, "export", "--problem", str(inside), "--out-dir", str(models), "--no-thumbnail")
    assert "lid.stl is an input of the problem and lies in" in err
    assert (models / "assets" / "lid.stl").exists()


# --- 11: what the numbers refuse comes before any geometry --------------------------------------


def test_a_goal_beyond_the_volume_is_refused_before_any_checker_or_model(box: Path, tmp_path: Path,
                                                                         capsys: pytest.CaptureFixture[str],
                                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    import treemission.sim.mjcf
    import treemission.workflow.problem

    def never(*args: object, **kwargs: object) -> None:
        raise AssertionError("a collision checker or a MuJoCo model was built for a refusal the numbers decide")

    monkeypatch.setattr(treemission.workflow.problem, "AssemblyChecker", never)
    monkeypatch.setattr(treemission.sim.mjcf, "build_model", never)
    for command in ("plan", "run"):
        err = _refused(capsys, command, "--problem", str(box), "--goal", "1e12", "0", "80", "1", "0", "0", "0",
                       "--out-dir", str(tmp_path / command))
        assert "goal position (1e+12, 0, 80) mm lies outside the working volume" in err
