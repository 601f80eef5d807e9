"""The path file: round trip, validation of bad files, dense sampling."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from treemission.errors import InputError, PathFileError
from treemission.files import sha256_file
from treemission.geometry.sphere import to_axis_form
from treemission.io.pathfile import FORMAT, MAX_ANGLE_RAD, MAX_COORDINATE_MM, load_path, plan_document, save_path
from treemission.model.source import AssemblySource
from treemission.planning.plan import Plan, PlanStats
from treemission.spaces import R3S2Space, SpaceSettings, densify, frame_count, path_length, sweep_bound

SPACE = R3S2Space(SpaceSettings(lower=(-300.0, -300.0, 0.0), upper=(300.0, 300.0, 600.0), step_size=20.0,
                                step_size_rot=0.15, w_rot=165.0), reach=166.0)


RAW = np.array([[80, 0, 250, np.pi / 2, 0], [60, 0, 312.5, 1.0, 0.1], [0, 0, 512.5, 0, 0]], dtype=float)
"""The sample's raw poses (x, y, z, theta, phi)."""


def _sample() -> Plan:
    raw = R3S2Space.from_poses(RAW)
    return Plan(source=AssemblySource(builtin="sm465"), space="R3xS2", seed=3, raw=raw, smoothed=raw[[0, 2]],
                stats=PlanStats(iterations=10))


def _doc(plan: Plan) -> dict:
    """The path file's JSON document of ``plan``."""
    return plan_document(plan)


def test_round_trip_keeps_the_poses(tmp_path: Path) -> None:
    p = _sample()
    target = save_path(p, tmp_path / "sub" / "path.json").file
    assert target is not None
    back = load_path(target).plan
    assert back.seed == 3 and back.source == p.source and back.space == "R3xS2"
    np.testing.assert_allclose(back.raw, p.raw, atol=1e-15)
    np.testing.assert_allclose(back.smoothed, p.smoothed, atol=1e-15)
    assert back.stats.iterations == 10
    again = save_path(back, tmp_path / "again.json").file
    assert again is not None and json.loads(again.read_text())["raw"] == json.loads(target.read_text())["raw"]
    doc = json.loads(target.read_text())
    assert doc["format"] == FORMAT and doc["units"] == {"length": "mm", "angle": "rad"}
    assert not list(target.parent.glob(".path.json.*"))  # no temporary file left


@pytest.mark.parametrize(("content", "message"), [
    ("{not json", "not valid JSON"),
    ('{"format": "other"}', "not a treemission.path/3 file"),
    ('[1, 2]', "not a treemission.path/3 file"),
])
def test_bad_files_give_one_line_errors(tmp_path: Path, content: str, message: str) -> None:
    f = tmp_path / "bad.json"
    f.write_text(content)
    with pytest.raises(PathFileError, match=message) as info:
        load_path(f)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize(("key", "value", "message"), [
    ("smoothed", [[1, 2, 3]], "5 numbers"),
    ("raw", "nope", "must be a list of poses of 5 numbers"),
    ("seed", 1.5, "integer"),
    ("units", {"length": "m", "angle": "rad"}, "units"),
])
def test_malformed_fields_are_named(tmp_path: Path, key: str, value: object, message: str) -> None:
    doc = _doc(_sample())
    doc[key] = value
    f = tmp_path / "p.json"
    f.write_text(json.dumps(doc))
    with pytest.raises(PathFileError, match=message):
        load_path(f)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(PathFileError, match="no such path file"):
        load_path(tmp_path / "absent.json")


def test_densify_bounds_displacement_and_keeps_waypoints() -> None:
    poses = RAW
    dense = densify(SPACE, to_axis_form(poses), 0.5)
    steps = [sweep_bound(SPACE, a, b) for a, b in itertools.pairwise(dense)]
    assert max(steps) <= 0.5 + 1e-9
    q = to_axis_form(poses)
    assert np.array_equal(dense[0], q[0]) and np.array_equal(dense[-1], q[-1])
    assert any(np.array_equal(d, q[1]) for d in dense)


def test_path_length_adds_position_and_weighted_angle() -> None:
    poses = np.array([[0, 0, 0, np.pi / 2, 0], [3, 4, 0, np.pi / 2, 0], [3, 4, 0, 0, 0]], dtype=float)
    assert np.isclose(path_length(SPACE, to_axis_form(poses)), 5 + 165 * np.pi / 2)


def _write(tmp_path: Path, doc: dict, name: str = "p.json") -> Path:
    f = tmp_path / name
    f.write_text(json.dumps(doc))
    return f


@pytest.mark.parametrize(("end", "key", "index"), [
    ("start", "smoothed", 0), ("goal", "smoothed", -1), ("start", "raw", 0), ("goal", "raw", -1),
])
def test_start_and_goal_must_be_the_end_waypoints(tmp_path: Path, end: str, key: str, index: int) -> None:
    doc = _doc(_sample())
    doc[key][index] = [doc[key][index][0] + 1.0, *doc[key][index][1:]]  # 1 mm off
    with pytest.raises(PathFileError, match=f"'{end}' .* is not the (first|last) waypoint of '{key}'"):
        load_path(_write(tmp_path, doc))
    doc = _doc(_sample())
    doc[key][index] = [doc[key][index][0] * (1 + 1e-12), *doc[key][index][1:]]  # rounding: accepted
    load_path(_write(tmp_path, doc))


def test_the_same_axis_in_other_angles_is_the_same_pose(tmp_path: Path) -> None:
    doc = _doc(_sample())
    x, y, z, theta, phi = doc["start"]
    doc["start"] = [x, y, z, -theta, phi + np.pi]  # the same axis direction
    np.testing.assert_allclose(load_path(_write(tmp_path, doc)).plan.start, R3S2Space.from_poses(RAW[:1])[0],
                               atol=1e-15)


@pytest.mark.parametrize("value", ["12.5", True, False, None, [1.0], {"x": 1}])
def test_pose_numbers_must_be_json_numbers(tmp_path: Path, value: object) -> None:
    doc = _doc(_sample())
    doc["smoothed"][1] = [value, 0, 312.5, 1.0, 0.1]
    with pytest.raises(PathFileError, match=r"'smoothed'\[1\] holds .* not a JSON number"):
        load_path(_write(tmp_path, doc))


@pytest.mark.parametrize(("column", "value", "message"), [
    (0, 1e308, "coordinate of 1e\\+308 mm, beyond any problem's working volume"),
    (2, -1e12, "coordinate of 1e\\+12 mm"),
    (1, MAX_COORDINATE_MM * 1.0001, "working volume"),
    (3, 1e4, "angle of 10000 rad"),
    (4, -MAX_ANGLE_RAD * 2, "angle of 2000 rad"),
])
def test_poses_beyond_any_problem_are_refused(tmp_path: Path, column: int, value: float,
                                                     message: str) -> None:
    doc = _doc(_sample())
    doc["raw"][1][column] = value
    with pytest.raises(PathFileError, match=message) as info:
        load_path(_write(tmp_path, doc))
    assert "'raw'[1]" in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize(("text", "message"), [
    ('{"format": NaN}', "NaN is not a JSON number"),
    ('{"a": -Infinity}', "Infinity is not a JSON number"),
    ("[" * 100_000, "nested too deeply"),
    ('{"seed": ' + "9" * 5000 + "}", "not valid JSON"),
    ("\udcff", "not valid JSON|UTF-8"),
])
def test_json_that_python_would_half_accept_is_refused(tmp_path: Path, text: str, message: str) -> None:
    f = tmp_path / "odd.json"
    f.write_bytes(text.encode("utf-8", "surrogateescape"))
    with pytest.raises(PathFileError, match=message) as info:
        load_path(f)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("seed", [-1, 2**63, True])
def test_seed_must_be_what_plan_accepts(tmp_path: Path, seed: object) -> None:
    doc = _doc(_sample())
    doc["seed"] = seed
    with pytest.raises(PathFileError, match="'seed' must be an integer from 0"):
        load_path(_write(tmp_path, doc))


def test_a_loaded_path_knows_its_file_and_hash(tmp_path: Path) -> None:
    written = save_path(_sample(), tmp_path / "path.json")
    target = tmp_path / "path.json"
    back = load_path(target)
    assert back.file == target and back.sha256 == sha256_file(target) == written.sha256


def test_densify_count_is_known_before_sampling_and_budgeted() -> None:
    states = to_axis_form(RAW)
    assert frame_count(SPACE, states, 0.5) == len(densify(SPACE, states, 0.5))
    assert frame_count(SPACE, states[:1], 0.5) == 1
    huge = frame_count(SPACE, states, 1e-300)  # no overflow, no allocation
    assert huge > 10**300 or huge == 2**63
    with pytest.raises(InputError, match=r"takes 5\.36e\+08 states, more than the budget of 1000 "
                                         r"\(the path sweeps 536\.464 mm\)"):
        densify(SPACE, states, 1e-6, max_states=1000)


def test_a_v1_file_loads_as_an_sm465_path_in_r3s2(tmp_path: Path) -> None:
    doc = _doc(_sample())
    for key in ("space", "pose_layout", "assembly"):
        del doc[key]
    doc["format"] = "treemission.path/1"
    back = load_path(_write(tmp_path, doc)).plan
    assert back.space == "R3xS2" and back.source.builtin == "sm465"
    np.testing.assert_allclose(back.raw, _sample().raw, atol=1e-15)


def _se3_sample() -> Plan:
    # turns of 60 degrees about x, then 120 degrees about y (no motion nears a half turn)
    raw = np.array([[0, 0, 10, 1, 0, 0, 0], [5, 0, 20, np.sqrt(0.75), 0.5, 0, 0], [9, 1, 30, 0.5, 0, np.sqrt(0.75), 0]],
                   dtype=float)
    return Plan(source=AssemblySource(problem=Path("/p/bent.cfg"), sha256="ab" * 32), space="SE3", seed=1,
                raw=raw, smoothed=raw[[0, 2]])


def test_an_se3_path_round_trips_with_its_problem_file(tmp_path: Path) -> None:
    p = _se3_sample()
    save_path(p, tmp_path / "path.json")
    loaded = load_path(tmp_path / "path.json")
    back = loaded.plan
    assert back.space == "SE3" and json.loads((tmp_path / "path.json").read_text())["pose_layout"] == [
        "x", "y", "z", "qw", "qx", "qy", "qz"]
    assert back.source == p.source and back.source.sha256 == "ab" * 32
    np.testing.assert_allclose(back.smoothed, p.smoothed, atol=1e-15)


@pytest.mark.parametrize(("change", "message"), [
    (lambda d: d.update(space="SO3"), "'space' must be one of R3xS2, SE3"),
    (lambda d: d.update(pose_layout=["x"]), "'pose_layout' of a SE3 path must be"),
    (lambda d: d["raw"][1].__setitem__(3, 2.0), r"'raw'\[1\] holds a quaternion of length"),
    (lambda d: d["raw"][1].pop(), r"'raw'\[1\] must hold 7 numbers \(x, y, z, qw, qx, qy, qz\)"),
    (lambda d: d.update(assembly=[1]), "'assembly' must be an object"),
    (lambda d: d.update(goal=[9, 1, 30, -0.5, 0, -np.sqrt(0.75), 0]), None),  # -q is the same orientation as q
])
def test_se3_path_files_are_validated(tmp_path: Path, change: object, message: str | None) -> None:
    doc = _doc(_se3_sample())
    change(doc)  # type: ignore[operator]
    if message is None:
        assert load_path(_write(tmp_path, doc)).plan.space == "SE3"
        return
    with pytest.raises(PathFileError, match=message):
        load_path(_write(tmp_path, doc))


@pytest.mark.parametrize(("change", "message"), [
    (lambda d: d["assembly"].update(files=[1]), "'assembly.files' must be an object of file names"),
    (lambda d: d["assembly"].update(files={"a.stl": "xyz"}), "'assembly.files' must be an object of file names"),
    (lambda d: d["assembly"].update(files={"": "ab" * 32}), "'assembly.files' must be an object of file names"),
    (lambda d: d["assembly"].update(problem=""), "'assembly.problem' must be a file name"),
    (lambda d: d["assembly"].update(files={"a.stl": "ab" * 32}), None),
    (lambda d: d["assembly"].pop("files", None), None),
])
def test_the_files_a_problem_read_are_validated(tmp_path: Path, change: object, message: str | None) -> None:
    """``treemission.path/3`` records the SHA-256 of every file a problem file made its
    readers read (issue 16, item 5)."""
    doc = _doc(_se3_sample())
    change(doc)  # type: ignore[operator]
    if message is None:
        source = load_path(_write(tmp_path, doc)).plan.source
        assert source.files == (tuple(sorted(doc["assembly"]["files"].items())) if "files" in doc["assembly"]
                                else None)
        return
    with pytest.raises(PathFileError, match=message):
        load_path(_write(tmp_path, doc))


def test_a_v2_file_of_a_problem_loads_without_its_files(tmp_path: Path) -> None:
    doc = _doc(_se3_sample())
    doc["format"] = "treemission.path/2"
    doc["assembly"]["files"] = {"ignored.stl": "cd" * 32}  # no part of /2: not read
    source = load_path(_write(tmp_path, doc)).plan.source
    assert source.problem == Path("/p/bent.cfg") and source.sha256 == "ab" * 32 and source.files is None
