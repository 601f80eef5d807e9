"""Batch verification on MuJoCo Warp's CPU device gives the C replay's verdicts (issue 18,
item 6): the same frames of the peg-in-hole problem, replayed one by one in C and as a
batch of worlds on Warp, have the same verdict, the same penetrating and capped frames,
and clearances within 0.01 mm (Warp computes in single precision), in the
main model and in the MJX variant (contacts through explicit pairs only). The Warp tests
compile Warp's kernels on first use (tens of seconds on a fresh machine): slow."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from treemission.assemblies.source import problem_source
from treemission.errors import InputError
from treemission.sim import batch
from treemission.sim.replay import ReplaySettings, VerificationReport, replay_states, verify_states
from treemission.workflow import Problem, load_problem

PEG = Path(__file__).resolve().parents[1] / "problems" / "peg_in_hole" / "peg.toml"
CLEARANCE_TOLERANCE = 0.01
"""mm: how far Warp's single-precision distances may lie from the C replay's on the peg
(its pieces are all meshes; see treemission.sim.batch.warp on other pairs)."""


@pytest.fixture(scope="module")
def peg() -> Problem:
    return load_problem(problem_source(PEG))


def _path(problem: Problem, case: str) -> np.ndarray:
    """Waypoints (k, dim): ``out`` lifts the peg straight out of its hole; ``wall`` pushes
    it sideways into the chamber's wall; ``mouth`` lifts it through the mouth with frames
    too far apart for the 1 mm of play to prove the motion free (with 5 mm frames)."""
    space, a = problem.space, problem.assembly
    start = space.from_placement(a.start)
    goal = space.from_placement(a.goal)  # type: ignore[arg-type]
    if case == "wall":
        side = start.copy()
        side[0] += 12.0
        return np.stack([start, side])
    return np.stack([start, goal])


CASES = {"out": ("verified", 0.25), "wall": ("penetration", 0.5), "mouth": ("inconclusive", 5.0)}
"""Case -> (the C replay's verdict, the replay resolution in mm)."""


def _agree(c: VerificationReport, w: VerificationReport) -> None:
    assert w.verdict == c.verdict and w.ok == c.ok
    assert w.frames == c.frames
    assert w.penetrating_frames == c.penetrating_frames
    np.testing.assert_array_equal(w.clearance_capped, c.clearance_capped)
    np.testing.assert_allclose(w.clearance_profile, c.clearance_profile, rtol=0, atol=CLEARANCE_TOLERANCE)
    assert w.min_clearance == pytest.approx(c.min_clearance, abs=CLEARANCE_TOLERANCE)
    assert (w.deepest is None) == (c.deepest is None)
    if c.deepest is not None and w.deepest is not None:
        assert w.deepest.depth == pytest.approx(c.deepest.depth, abs=CLEARANCE_TOLERANCE)
        assert w.first is not None and c.first is not None and w.first.frame == c.first.frame
    assert w.gap_frame == c.gap_frame


@pytest.mark.slow
@pytest.mark.parametrize("variant", ["main", "mjx"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_warp_batch_gives_the_c_replays_verdict(peg: Problem, case: str, variant: str) -> None:
    model = peg.model if variant == "main" else peg.mjx_model
    error = peg.decomposition_error if variant == "main" else max(peg.mjx_piece_errors.values())
    verdict, resolution = CASES[case]
    settings = ReplaySettings(resolution=resolution)
    states = replay_states(_path(peg, case), peg.space, model, resolution)
    c = verify_states(states, peg.space, model, settings, decomposition_error_mm=error)
    if variant == "main":
        assert c.verdict == verdict  # each case is the verdict it stands for
    worlds = c.frames // 3 + 1  # three launches, the last one padded
    w = batch.verify_states(states, peg.space, model, settings, decomposition_error_mm=error,
                            warp=batch.WarpSettings(worlds=worlds))
    _agree(c, w)


@pytest.mark.slow
def test_an_overflowing_contact_buffer_grows_and_drops_nothing(peg: Problem) -> None:
    """One contact slot per world cannot hold a frame near the walls: the batch is run
    again with room for all, and the result is the same as with room from the start."""
    settings = ReplaySettings(resolution=0.5)
    states = replay_states(_path(peg, "out"), peg.space, peg.model, 0.5)
    tight = batch.WarpReplay(peg.model, settings.clearance_cutoff, settings=batch.WarpSettings(contacts_per_world=1))
    small = batch.verify_states(states, peg.space, peg.model, settings, warp=tight)
    assert tight.contacts_per_world > 1
    roomy = batch.verify_states(states, peg.space, peg.model, settings,
                                warp=batch.WarpSettings(contacts_per_world=tight.contacts_per_world))
    np.testing.assert_array_equal(small.clearance_profile, roomy.clearance_profile)
    _agree(verify_states(states, peg.space, peg.model, settings), small)


@pytest.mark.slow
def test_the_waypoint_path_is_densified_as_the_c_replay_densifies_it(peg: Problem) -> None:
    from treemission.sim.replay import verify_path

    settings = ReplaySettings(resolution=0.5)
    path = _path(peg, "out")
    _agree(verify_path(path, peg.space, peg.model, settings), batch.verify_path(path, peg.space, peg.model, settings))


def test_without_mujoco_warp_batch_verification_is_a_one_line_input_error(monkeypatch: pytest.MonkeyPatch,
                                                                          peg: Problem) -> None:
    for name in ("warp", "mujoco_warp"):
        monkeypatch.setitem(sys.modules, name, None)  # what an import finds when the package is not there
    with pytest.raises(InputError, match="optional extra 'warp'") as info:
        batch.WarpReplay(peg.model, 25.0)
    assert "\n" not in str(info.value)
    assert not batch.warp_available()


def test_warp_settings_refuse_an_empty_batch() -> None:
    with pytest.raises(InputError, match="at least 1 world"):
        batch.WarpSettings(worlds=0)
    with pytest.raises(InputError, match="contacts_per_world"):
        batch.WarpSettings(contacts_per_world=0)


@pytest.mark.slow
def test_verify_on_warp_from_the_command_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``treemission verify --backend warp`` gives the C replay's verdict and says in its
    report what replayed the frames."""
    import json

    from treemission.cli import main

    problem = str(PEG)
    assert main(["plan", "--problem", problem, "--seed", "1", "--out-dir", str(tmp_path), "-q"]) == 0
    path = str(tmp_path / "path.json")
    reports = {}
    for backend in ("c", "warp"):
        out = tmp_path / f"{backend}.json"
        assert main(["verify", path, "--backend", backend, "--out", str(out)]) == 0
        printed = capsys.readouterr().out
        assert "verified in MuJoCo" in printed
        assert ("not bounded, so this is a cross-check" in printed) == (backend == "warp")
        reports[backend] = json.loads(out.read_text())
    assert reports["c"]["backend"] == "c" and reports["warp"]["backend"] == "warp:cpu"
    for key in ("verdict", "frames", "penetrating_frames", "capped_frames", "first_unproven_gap_frame"):
        assert reports["warp"][key] == reports["c"][key], key


def test_verify_on_warp_without_it_is_refused_before_any_work(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    from treemission.cli import main

    for name in ("warp", "mujoco_warp"):
        monkeypatch.setitem(sys.modules, name, None)
    missing = tmp_path / "no_such_path.json"  # not read: the backend is checked first
    assert main(["verify", str(missing), "--backend", "warp"]) == 2
    err = capsys.readouterr().err.strip()
    assert "optional extra 'warp'" in err and len(err.splitlines()) == 1
    assert not list(tmp_path.iterdir())


def test_a_device_warp_does_not_have_is_a_one_line_input_error(peg: Problem) -> None:
    with pytest.raises(InputError, match="no device 'cuda:7'") as info:
        batch.WarpReplay(peg.model, 25.0, settings=batch.WarpSettings(device="cuda:7"))
    assert "\n" not in str(info.value)
