"""Disassembly sequences: the planner of sequences, the blocking relation, the sequence
file, the SM-465 teardown and the ``sequence`` command."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

from treemission.collision.blocking import blocking_relation
from treemission.errors import InputError, PathFileError, PoseInCollisionError
from treemission.geometry.directions import direction_name, directions26
from treemission.model.assembly import Box, MassProperties, MovingPart, OutsideBox, Placement, StaticPart
from treemission.model.disassembly import Disassembly, RemovablePart
from treemission.model.source import AssemblySource
from treemission.planning import Budget
from treemission.workflow import PlanSettings
from treemission.workflow.sequence import (
    SEQUENCE_PLANNER,
    DisassemblyProblem,
    SequenceSettings,
    attempt_seed,
    load_disassembly,
    plan_sequence,
)

MASS = MassProperties(1.0, (0.0, 0.0, 0.0), (1e-3, 1e-3, 1e-3))
TEST_SOURCE = AssemblySource(builtin="test")


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> trimesh.Trimesh:
    return trimesh.creation.box(bounds=np.array([lo, hi], dtype=np.float64))


def _cube_part(name: str, size: float = 10.0) -> MovingPart:
    h = size / 2.0
    return MovingPart(name, _box((-h, -h, -h), (h, h, h)), MASS)


def _cup() -> trimesh.Trimesh:
    """A box open at the top: floor 0..2, walls 2 thick, 40 wide, 30 high."""
    parts = [_box((-20, -20, 0), (20, 20, 2)), _box((-20, -20, 2), (-18, 20, 30)), _box((18, -20, 2), (20, 20, 30)),
             _box((-18, -20, 2), (18, -18, 30)), _box((-18, 18, 2), (18, 20, 30))]
    return trimesh.util.concatenate(parts)


GOAL = OutsideBox(Box((-25.0, -25.0, -5.0), (25.0, 25.0, 40.0)))
VOLUME = Box((-60.0, -60.0, 5.0), (60.0, 60.0, 90.0))


def cup_with_lid_and_cube() -> Disassembly:
    """A cup (fixed) holding a cube under a lid: the lid must leave first."""
    lid = RemovablePart(MovingPart("cover", _box((-22, -22, -1), (22, 22, 1)), MASS), Placement((0.0, 0.0, 32.0)))
    cube = RemovablePart(_cube_part("cube"), Placement((0.0, 0.0, 10.0)))
    return Disassembly("cup", fixed=(StaticPart("cup", _cup()),), removable=(cube, lid), volume=VOLUME, goal=GOAL,
                       clearance=0.25, resolution=1.0)


def closed_box_with_cube() -> Disassembly:
    """A cup with a fixed plate on it (a closed mesh's cavity counts as solid, so the box
    is two bodies) around a cube, and a free cube beside it: the second comes out, the
    one inside never does."""
    plate = StaticPart("plate", _box((-22, -22, 30.5), (22, 22, 33)))
    inside = RemovablePart(_cube_part("trapped"), Placement((0.0, 0.0, 12.0)))
    free = RemovablePart(_cube_part("loose"), Placement((40.0, 0.0, 12.0)))
    return Disassembly("shell", fixed=(StaticPart("shell", _cup()), plate), removable=(inside, free), volume=VOLUME,
                       goal=GOAL, clearance=0.25, resolution=1.0)


FAST = SequenceSettings(plan=PlanSettings(planner=SEQUENCE_PLANNER, budget=Budget(iterations=300)), probes=16)


def test_the_lid_leaves_before_what_it_covers() -> None:
    dp = DisassemblyProblem(TEST_SOURCE, cup_with_lid_and_cube())
    result = plan_sequence(dp, 5, FAST)
    assert result.order == ("cover", "cube") and result.complete
    first = result.attempts[0]
    assert first.part == "cube" and not first.success  # tried first, in the problem's order, and blocked
    assert dict(first.touched).get("cover", 0) > 0, first.touched
    assert ("cover", "cube", "attempt") in result.precedence()
    assert result.steps[1].present == ()
    assert result.blocking is not None and result.blocking.free_directions("cube") == []
    assert "+z" in result.blocking.free_directions("cube", gone=["cover"])


def test_a_sequence_is_the_same_for_the_same_seed_bit_for_bit() -> None:
    a = plan_sequence(DisassemblyProblem(TEST_SOURCE, cup_with_lid_and_cube()), 11, FAST, blocking=False)
    b = plan_sequence(DisassemblyProblem(TEST_SOURCE, cup_with_lid_and_cube()), 11, FAST, blocking=False)
    assert a.order == b.order
    for x, y in zip(a.steps, b.steps, strict=True):
        assert x.plan.seed == y.plan.seed and np.array_equal(x.plan.smoothed, y.plan.smoothed)
    assert [t.touched for t in a.attempts] == [t.touched for t in b.attempts]
    assert attempt_seed(11, 0, 1) == attempt_seed(11, 0, 1) != attempt_seed(11, 1, 1)


def test_a_part_that_cannot_come_out_is_reported_with_what_blocks_it() -> None:
    dp = DisassemblyProblem(TEST_SOURCE, closed_box_with_cube())
    result = plan_sequence(dp, 1, FAST)
    assert result.order == ("loose",) and result.stuck == ("trapped",) and not result.complete
    assert {name for name, _ in result.blockers("trapped")} <= {"shell", "plate"}
    assert result.blockers("trapped")
    assert result.blocking is not None and result.blocking.free_directions("trapped") == []


def test_the_cheapest_strategy_tries_every_part_and_the_random_one_is_seeded() -> None:
    cheapest = plan_sequence(DisassemblyProblem(TEST_SOURCE, cup_with_lid_and_cube()), 2,
                             SequenceSettings(plan=FAST.plan, strategy="cheapest", probes=0), blocking=False)
    assert cheapest.order == ("cover", "cube")
    assert [a.part for a in cheapest.attempts if a.stage == 0] == ["cube", "cover"]
    runs = [plan_sequence(DisassemblyProblem(TEST_SOURCE, cup_with_lid_and_cube()), 3,
                          SequenceSettings(plan=FAST.plan, strategy="random", probes=0), blocking=False)
            for _ in range(2)]
    assert [a.part for a in runs[0].attempts] == [a.part for a in runs[1].attempts]
    with pytest.raises(InputError, match="unknown sequence strategy"):
        SequenceSettings(strategy="best")


def test_a_part_placed_inside_another_is_refused_before_planning() -> None:
    d = cup_with_lid_and_cube()
    overlapping = Disassembly(d.name, d.fixed, (RemovablePart(_cube_part("cube"), Placement((0.0, 0.0, 6.0))),
                                                d.removable[1]), d.volume, d.goal, clearance=0.25, resolution=1.0)
    with pytest.raises(PoseInCollisionError, match="place of cube"):
        plan_sequence(DisassemblyProblem(TEST_SOURCE, overlapping), 1, FAST)


def test_the_record_refuses_what_cannot_be_a_disassembly() -> None:
    d = cup_with_lid_and_cube()
    with pytest.raises(InputError, match="given twice"):
        Disassembly("x", d.fixed, (d.removable[0], d.removable[0]), d.volume, d.goal)
    with pytest.raises(InputError, match="no goal"):
        Disassembly("x", d.fixed, d.removable, d.volume)
    with pytest.raises(InputError, match="outside its working volume"):
        Disassembly("x", d.fixed, (RemovablePart(_cube_part("far"), Placement((500.0, 0.0, 10.0))),), d.volume,
                    d.goal)
    with pytest.raises(InputError, match="no removable part 'nothing'"):
        d.stage("nothing")
    stage = d.stage("cube")
    assert [p.name for p in stage.static] == ["cup", "cover"] and stage.moving.name == "cube"
    assert [p.name for p in d.stage("cube", present=()).static] == ["cup"]


def test_the_blocking_relation_of_two_stacked_blocks() -> None:
    meshes = {"low": _box((0, 0, 0), (10, 10, 10)), "high": _box((0, 0, 10.5), (10, 10, 20.5)),
              "wall": _box((12, -5, -5), (14, 15, 25))}
    relation = blocking_relation(meshes, ["high"], clearance=0.1)
    names = [direction_name(d) for d in directions26()]
    blocked = dict(zip(names, relation.blocked["high"], strict=True))
    assert blocked["-z"] == {"low"} and blocked["+x"] == {"wall"} and blocked["+z"] == set()
    assert blocked["+x+z"] == {"wall"}  # the diagonal meets the wall before it clears it
    assert set(relation.free_directions("high")) >= {"+z", "-x", "+y", "-y"}
    assert relation.blockers("high") == {"low": 9, "wall": 9}


def test_rrt_connect_escapes_slide_a_part_out_of_a_tight_tube_at_once() -> None:
    tube = trimesh.boolean.difference([_box((-10, -10, 0), (10, 10, 100)), _box((-5.6, -5.6, -1), (5.6, 5.6, 101))],
                                      engine="manifold")
    d = Disassembly("tube", (StaticPart("tube", tube),), (RemovablePart(_cube_part("plug"), Placement((0, 0, 50.0))),),
                    Box((-80.0, -80.0, -80.0), (80.0, 80.0, 180.0)), OutsideBox(Box((-11, -11, -1), (11, 11, 101))),
                    clearance=0.2, resolution=0.5)
    dp = DisassemblyProblem(TEST_SOURCE, d)
    escaped = plan_sequence(dp, 1, FAST, blocking=False)
    assert escaped.complete and escaped.attempts[0].iterations == 0  # out before any random sample
    plain = SequenceSettings(plan=PlanSettings(planner="rrt-connect", budget=Budget(iterations=300)), probes=0)
    assert not plan_sequence(dp, 1, plain, blocking=False).complete


def test_the_sm465_teardown_takes_four_parts_out_in_order() -> None:
    dp = load_disassembly(AssemblySource(builtin="sm465", settings=(("lid", "true"),)))
    assert dp.disassembly.part_names == ("lid", "mainshaft", "countershaft", "cluster_gear")
    result = plan_sequence(dp, 1, blocking=False)
    assert result.order == ("lid", "mainshaft", "countershaft", "cluster_gear")
    spaces = [s.plan.space for s in result.steps]
    assert spaces == ["SE3", "R3xS2", "R3xS2", "SE3"]
    assert result.steps[3].present == ()


def test_the_cluster_gear_is_held_by_the_countershaft_and_the_mainshaft() -> None:
    dp = load_disassembly(AssemblySource(builtin="sm465"))
    assert dp.disassembly.part_names == ("mainshaft", "countershaft", "cluster_gear")
    settings = SequenceSettings(plan=PlanSettings(planner=SEQUENCE_PLANNER, budget=Budget(iterations=200)), probes=0)
    from treemission.errors import PlanningFailedError
    from treemission.workflow import plan

    for present in (("mainshaft", "countershaft"), ("countershaft",), ("mainshaft",)):
        with pytest.raises(PlanningFailedError):
            plan(dp.stage("cluster_gear", present), 1, settings.plan)
    assert plan(dp.stage("cluster_gear", ()), 1, settings.plan).stats.iterations == 0


def test_the_cluster_gears_pieces_are_proved_exact() -> None:
    from treemission.geometry.pieces import proven

    dp = load_disassembly(AssemblySource(builtin="sm465"))
    part = dp.disassembly.removable_part("cluster_gear").part
    assert part.pieces is not None and part.pieces.exact
    assert proven(part.collision, part.pieces.pieces).exact


@pytest.fixture(scope="module")
def sm465_sequence() -> object:
    """The SM-465's sequence (no lid), planned once for this module's file tests."""
    dp = load_disassembly(AssemblySource(builtin="sm465"))
    return plan_sequence(dp, 4, blocking=False)


def _sequence_file(tmp_path: Path, result: object) -> Path:
    from treemission.io.sequencefile import save_sequence

    return save_sequence(result, tmp_path / "sequence.json").file or Path()  # type: ignore[arg-type]


def test_a_sequence_file_reads_back_as_it_was_written(tmp_path: Path, sm465_sequence: object) -> None:
    from treemission.io.sequencefile import load_sequence, save_sequence

    result = sm465_sequence
    written = save_sequence(result, tmp_path / "sequence.json")  # type: ignore[arg-type]
    back = load_sequence(tmp_path / "sequence.json")
    assert back.order == result.order and back.sha256 == written.sha256  # type: ignore[attr-defined]
    assert back.source == result.source  # type: ignore[attr-defined]
    for a, b in zip(result.steps, back.steps, strict=True):  # type: ignore[attr-defined]
        assert a.part == b.part and a.present == b.present
        from treemission.spaces import SPACES

        codec = SPACES[a.plan.space]  # the file holds poses: equal to the last bit as poses
        assert np.array_equal(codec.to_poses(a.plan.smoothed), codec.to_poses(b.plan.smoothed))
        assert a.plan.seed == b.plan.seed


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d["steps"][0].update(part="case"), "not one of the parts still in place"),
    (lambda d: d["steps"][1].update(present=[]), "'present' must list the parts still in place"),
    (lambda d: d.update(stuck=["countershaft"]), "'stuck' must list the parts no step takes out"),
    (lambda d: d["steps"][0]["path"].update(seed=-1), "'seed' must be an integer"),
    (lambda d: d["steps"][0]["path"].update(assembly={"builtin": "sm465", "settings": {"lid": "true"}}),
     "planned for another problem"),
    (lambda d: d.update(format="treemission.sequence/9"), "not a treemission.sequence/1 file"),
])
def test_a_damaged_sequence_file_is_refused_in_one_line(tmp_path: Path, edit: object, message: str,
                                                        sm465_sequence: object) -> None:
    from treemission.io.sequencefile import load_sequence

    path = _sequence_file(tmp_path, sm465_sequence)
    doc = json.loads(path.read_text())
    edit(doc)  # type: ignore[operator]
    path.write_text(json.dumps(doc))
    with pytest.raises(PathFileError, match=message) as info:
        load_sequence(path)
    assert "\n" not in str(info.value)


def test_a_path_file_reader_names_a_sequence_file_for_what_it_is(tmp_path: Path, sm465_sequence: object) -> None:
    from treemission.io.pathfile import load_path

    with pytest.raises(PathFileError, match="a sequence file, not a path file"):
        load_path(_sequence_file(tmp_path, sm465_sequence))


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "treemission.cli", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=900)


@pytest.mark.parametrize(("args", "message"), [
    (["--set", "lid=maybe"], "sm465 setting lid must be true or false"),
    (["--strategy", "best"], "invalid choice: 'best'"),
    (["--assembly", "nope"], "unknown assembly 'nope'"),
    (["--planner", "ompl-rrt-connect"], "plans in SE3 only"),
    (["--iterations", "0"], "argument --iterations"),
])
def test_bad_sequence_arguments_exit_2_in_one_line_before_any_work(tmp_path: Path, args: list[str],
                                                                   message: str) -> None:
    r = _cli("sequence", "--no-viz", "--out-dir", str(tmp_path / "out"), *args, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and message in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.slow
def test_the_sequence_command_takes_the_sm465_apart_and_proves_every_step(tmp_path: Path) -> None:
    out = tmp_path / "teardown"
    r = _cli("sequence", "--set", "lid=true", "--seed", "2", "--out-dir", str(out), "--width", "320", "--height",
             "240", "--fps", "8", "--antialias", "0", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "4 of 4 parts out (lid -> mainshaft -> countershaft -> cluster_gear), every step verified" in r.stdout
    doc = json.loads((out / "sequence.json").read_text())
    assert doc["order"] == ["lid", "mainshaft", "countershaft", "cluster_gear"] and doc["complete"]
    for i, part in enumerate(doc["order"]):
        report = json.loads((out / f"step{i + 1}_{part}_verification.json").read_text())
        assert report["penetrating_contacts"] == 0 and report["verdict"] == "verified"
    import imageio.v3 as iio

    frames = [f for f in iio.imiter(out / "teardown.mp4", plugin="FFMPEG")]
    steps = sum(len(list(iio.imiter(out / f"step{i + 1}_{p}.mp4", plugin="FFMPEG")))
                for i, p in enumerate(doc["order"]))
    assert len(frames) == steps + 4 * round(1.5 * 8) and frames[0].shape == (240, 320, 3)
    page = (out / "index.html").read_text()
    assert "Sequence" in page and "teardown.mp4" in page and "precedence.png" in page
    assert (out / "precedence.png").stat().st_size > 10_000
    r = _cli("verify", str(out / "sequence.json"), cwd=tmp_path)
    assert r.returncode == 0 and "4 of 4 steps verified" in r.stdout, r.stderr


def test_a_part_that_cannot_come_out_exits_1_with_the_steps_that_did_written(tmp_path: Path) -> None:
    import shutil

    folder = tmp_path / "shut"
    shutil.copytree(Path(__file__).parent.parent / "problems" / "box_lid_peg", folder)
    text = (folder / "box_lid_peg.toml").read_text()
    lid = text.index('[[removable]]\nname = "lid"')
    text = text[:lid] + text[lid:].replace("[[removable]]", "[[static]]", 1).replace(
        'note = "the lid rests 2 mm above the rim of the box"\n', "", 1)
    text += '\n[[removable]]\nname = "spare"\nmesh = "peg.stl"\nposition = [70, 0, 27]\ndensity = 7850\n'
    (folder / "box_lid_peg.toml").write_text(text)
    before = {p: p.read_bytes() for p in folder.rglob("*") if p.is_file()}
    out = tmp_path / "out"
    r = _cli("sequence", "--problem", str(folder / "box_lid_peg.toml"), "--seed", "1", "--iterations", "300",
             "--no-viz", "--out-dir", str(out), cwd=tmp_path)
    assert r.returncode == 1, r.stderr
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert "did not come out: peg (its searches ran into" in r.stderr and "sequence.json" in r.stderr
    doc = json.loads((out / "sequence.json").read_text())
    assert doc["order"] == ["spare"] and doc["stuck"] == ["peg"] and not doc["complete"]
    assert next(iter(doc["blockers"]["peg"])) in ("box", "lid")
    assert (out / "step1_spare_verification.json").is_file() and (out / "index.html").is_file()
    assert {p: p.read_bytes() for p in folder.rglob("*") if p.is_file()} == before


def test_the_sequence_bench_compares_the_problems_order_with_a_random_one() -> None:
    from treemission.bench.sequences import bench_sequences, sequence_table, summarize_sequences

    dp = DisassemblyProblem(TEST_SOURCE, cup_with_lid_and_cube())
    rows = bench_sequences(dp, 3, FAST)
    assert [(r.strategy, r.seed) for r in rows] == [(s, k) for k in (1, 2, 3) for s in ("first", "random")]
    assert all(r.success and r.order == ("cover", "cube") for r in rows)
    first = [r for r in rows if r.strategy == "first"]
    assert all(r.attempts == 3 and r.failed_attempts == 1 for r in first)  # the cube is tried first, and waits
    summary = summarize_sequences(rows)
    assert summary["first"]["complete"] == 3
    assert summary["first"]["ratio_to_baseline"] == pytest.approx(summary["first"]["median_seconds"]
                                                                  / summary["random"]["median_seconds"])
    assert "first" in sequence_table(summary)


@pytest.mark.slow
@pytest.mark.parametrize(("name", "first"), [("box_lid_peg", "lid"), ("pin_brackets", "pin"), ("ring_stack", "ring_3"),
                                             ("burr", "piece_yp")])
def test_every_test_assembly_comes_apart_and_every_step_is_verified(tmp_path: Path, name: str, first: str) -> None:
    problem = Path(__file__).parent.parent / "problems" / name / f"{name}.toml"
    out = tmp_path / name
    r = _cli("sequence", "--problem", str(problem), "--seed", "1", "--no-viz", "--out-dir", str(out), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    doc = json.loads((out / "sequence.json").read_text())
    assert doc["complete"] and doc["order"][0] == first and sorted(doc["order"]) == sorted(doc["parts"])
    for i, part in enumerate(doc["order"]):
        report = json.loads((out / f"step{i + 1}_{part}_verification.json").read_text())
        assert report["verdict"] == "verified" and report["penetrating_contacts"] == 0
