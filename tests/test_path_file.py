"""The path file: round trip, validation of bad files, dense sampling."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from treemission.errors import PathFileError
from treemission.path import FORMAT, PathFile, densify, load_path, path_length, save_path, sweep_bound
from treemission.pose import to_axis_form


def _sample() -> PathFile:
    raw = np.array([[80, 0, 237.5, np.pi / 2, 0], [60, 0, 300, 1.0, 0.1], [0, 0, 500, 0, 0]], dtype=float)
    return PathFile(seed=3, start=tuple(raw[0]), goal=tuple(raw[-1]), raw=raw, smoothed=raw[[0, 2]],
                    stats={"iterations": 10})


def test_round_trip_is_exact(tmp_path: Path) -> None:
    p = _sample()
    target = save_path(p, tmp_path / "sub" / "path.json")
    back = load_path(target)
    assert back.seed == 3 and back.start == p.start and back.goal == p.goal
    assert np.array_equal(back.raw, p.raw) and np.array_equal(back.smoothed, p.smoothed)
    assert back.stats == {"iterations": 10}
    doc = json.loads(target.read_text())
    assert doc["format"] == FORMAT and doc["units"] == {"length": "mm", "angle": "rad"}
    assert not list(target.parent.glob(".path.json.*"))  # no temporary file left


@pytest.mark.parametrize(("content", "message"), [
    ("{not json", "not valid JSON"),
    ('{"format": "other"}', "not a treemission.path/1 file"),
    ('[1, 2]', "not a treemission.path/1 file"),
])
def test_bad_files_give_one_line_errors(tmp_path: Path, content: str, message: str) -> None:
    f = tmp_path / "bad.json"
    f.write_text(content)
    with pytest.raises(PathFileError, match=message) as info:
        load_path(f)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize(("key", "value", "message"), [
    ("smoothed", [[1, 2, 3]], "5 numbers"),
    ("raw", "nope", "not a list of numbers"),
    ("seed", 1.5, "integer"),
    ("units", {"length": "m", "angle": "rad"}, "units"),
])
def test_malformed_fields_are_named(tmp_path: Path, key: str, value: object, message: str) -> None:
    doc = _sample().to_json()
    doc[key] = value
    f = tmp_path / "p.json"
    f.write_text(json.dumps(doc))
    with pytest.raises(PathFileError, match=message):
        load_path(f)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(PathFileError, match="no such path file"):
        load_path(tmp_path / "absent.json")


def test_densify_bounds_displacement_and_keeps_waypoints() -> None:
    poses = _sample().raw
    dense = densify(poses, 0.5, reach=166.0)
    steps = [sweep_bound(a, b, 166.0) for a, b in itertools.pairwise(dense)]
    assert max(steps) <= 0.5 + 1e-9
    q = to_axis_form(poses)
    assert np.array_equal(dense[0], q[0]) and np.array_equal(dense[-1], q[-1])
    assert any(np.array_equal(d, q[1]) for d in dense)


def test_path_length_adds_position_and_weighted_angle() -> None:
    poses = np.array([[0, 0, 0, np.pi / 2, 0], [3, 4, 0, np.pi / 2, 0], [3, 4, 0, 0, 0]], dtype=float)
    assert np.isclose(path_length(poses, 165.0), 5 + 165 * np.pi / 2)
