"""Kinematic replay in real MuJoCo: known-free paths pass, paths pushed into the
countershaft or the bearing wall fail naming the geoms, the clearance search matches a
brute-force search, and MuJoCo agrees with FCL near contact."""

from __future__ import annotations

import json
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from treemission.collision import TransmissionCollisionChecker
from treemission.errors import InputError, ModelError
from treemission.assemblies.sm465.geometry import Transmission
from treemission.mjcf import FREE_JOINT, build_model, poses_to_qpos
from treemission.path import PathFile, densify
from treemission.pose import to_axis_form
from treemission.replay import ReplaySettings, VerificationReport, verify_path, verify_states, write_report

COMMITTED_SCENE = Path(__file__).parents[1] / "models" / "sm465" / "scene.xml"
ASSEMBLED = np.array([80.0, 0.0, 227.5, math.pi / 2, 0.0])
UP = np.array([0.0, 0.0, 1.0, 0.0, 0.0])
LIFTED = ASSEMBLED + 10.0 * UP
# Above the open top: upright, then drifting and tilting, never lower than z = 560 mm.
ABOVE = np.array([(0.0, 0.0, 500.0, 0.0, 0.0), (0.0, 0.0, 600.0, 0.0, 0.0),
                  (120.0, 60.0, 620.0, 0.4, 0.8), (-80.0, -40.0, 580.0, 0.3, -2.0)])
# Around the lifted start: 2 mm of radial play at the 2nd gear / 3rd counter gear plane.
WIGGLE = LIFTED + np.array([(0.0, 0, 0, 0, 0), (2.0, 0, 0, 0, 0), (-2.0, 1.0, 0.5, 0, 0), (0.0, 0, 0, 0, 0)])


def _path(poses: np.ndarray) -> PathFile:
    return PathFile(seed=0, start=tuple(poses[0]), goal=tuple(poses[-1]), raw=poses, smoothed=poses)


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return build_model()


@pytest.fixture(scope="module")
def committed() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(COMMITTED_SCENE))


def _penetrating_geoms(model: mujoco.MjModel, pose: np.ndarray) -> set[str]:
    """Names of the geoms the mainshaft penetrates at a 5-number pose (mm, rad)."""
    data = mujoco.MjData(model)
    adr = model.jnt_qposadr[model.joint(FREE_JOINT).id]
    data.qpos[adr:adr + 7] = poses_to_qpos(to_axis_form(np.asarray(pose))[None])[0]
    mujoco.mj_kinematics(model, data)
    mujoco.mj_collision(model, data)
    shaft = model.body("mainshaft").id
    names = set()
    for c in data.contact[:data.ncon]:
        if c.dist < 0:
            other = c.geom[1] if model.geom_bodyid[c.geom[0]] == shaft else c.geom[0]
            names.add(model.geom(other).name)
    return names


def test_path_above_the_case_passes(model: mujoco.MjModel) -> None:
    report = verify_path(_path(ABOVE), model=model)
    assert report.ok and report.penetrating_contacts == 0 and report.first is None
    assert report.frames == len(densify(ABOVE, 0.5, Transmission().mainshaft_reach))
    assert report.clearance_profile.shape == (report.frames,)
    assert report.min_clearance > 20.0  # the goal stands 22.5 mm above the walls
    assert report.summary_line().startswith(f"verified in MuJoCo: {report.frames} frames, 0 penetrating contacts")


def test_wiggle_at_the_lifted_start_passes_with_its_known_clearance(model: mujoco.MjModel) -> None:
    report = verify_path(_path(WIGGLE), model=model)
    assert report.ok
    # 227.5 + 10 - 112.5 = 125 mm between the axes, 53 + 70 = 123 mm of tip radii.
    assert report.min_clearance == pytest.approx(2.0, abs=1e-3)
    assert report.min_clearance_geoms == ("mainshaft_gear_2nd", "countershaft_counter_3rd")


def test_path_pushed_into_the_countershaft_fails(model: mujoco.MjModel) -> None:
    lowered = WIGGLE - 12.0 * UP  # axes 113 mm apart: the 1st gears (65 + 50) overlap
    report = verify_path(_path(lowered), model=model)
    assert not report.ok
    assert report.penetrating_frames == report.frames
    assert report.first is not None and report.first.frame == 0
    assert report.first.other_geom.startswith("countershaft_")
    assert report.first.mainshaft_geom.startswith("mainshaft_")
    assert report.deepest is not None and report.deepest.depth > 0.5
    assert report.min_clearance < 0
    message = report.failure_message()
    assert "frame 0" in message and report.first.other_geom in message
    assert report.summary_line().startswith("MuJoCo found penetration")


def test_tail_pushed_into_the_bearing_wall_fails(model: mujoco.MjModel) -> None:
    raised = WIGGLE + 25.0 * UP  # the tail (r 18) rises past the hole's 22 mm of play
    report = verify_path(_path(raised), model=model)
    assert not report.ok
    assert report.first is not None and report.first.other_geom.startswith("case_end_px_main_")
    assert report.first.mainshaft_geom == "mainshaft_core"


def test_penetration_starting_midway_is_found_at_its_frame(model: mujoco.MjModel) -> None:
    poses = np.array([ABOVE[0], ASSEMBLED + 30.0 * UP])  # down from the goal, ending in the hole wall
    states = densify(poses, 0.5, Transmission().mainshaft_reach)
    report = verify_states(states, model=model)
    assert not report.ok
    first = report.first.frame
    assert 0 < first < report.frames - 1
    assert report.clearance_profile[first - 1] >= 0 > report.clearance_profile[first]


def test_contact_probes_on_the_committed_scene(committed: mujoco.MjModel) -> None:
    assert _penetrating_geoms(committed, LIFTED) == set()
    lowered = _penetrating_geoms(committed, ASSEMBLED - 2.0 * UP)
    assert lowered and all(name.startswith("countershaft_") for name in lowered)
    raised = _penetrating_geoms(committed, ASSEMBLED + 25.0 * UP)
    assert raised and all(name.startswith("case_end_px_main_") for name in raised)


def test_clearance_matches_a_brute_force_search(model: mujoco.MjModel) -> None:
    rng = np.random.default_rng(11)
    near = LIFTED + np.column_stack([rng.uniform(-6, 6, 40), rng.uniform(-6, 6, 40), rng.uniform(-8, 20, 40),
                                     rng.uniform(-0.05, 0.05, 40), rng.uniform(-0.05, 0.05, 40)])
    rising = np.column_stack([rng.uniform(-30, 30, 20), rng.uniform(-10, 10, 20), rng.uniform(350, 560, 20),
                              rng.uniform(0.0, 0.3, 20), rng.uniform(-np.pi, np.pi, 20)])
    poses = np.vstack([near, rising])
    states = to_axis_form(poses)
    settings = ReplaySettings(clearance_cutoff=30.0)
    report = verify_states(states, settings, model=model)
    data = mujoco.MjData(model)
    adr = model.jnt_qposadr[model.joint(FREE_JOINT).id]
    shaft_body = model.body("mainshaft").id
    colliding = [g for g in range(model.ngeom) if model.geom_contype[g]]
    shaft = [g for g in colliding if model.geom_bodyid[g] == shaft_body]
    static = [g for g in colliding if model.geom_bodyid[g] != shaft_body]
    brute = []
    for q in poses_to_qpos(states):
        data.qpos[adr:adr + 7] = q
        mujoco.mj_kinematics(model, data)
        brute.append(min(mujoco.mj_geomDistance(model, data, a, b, 0.03, None) for a in shaft for b in static))
    np.testing.assert_allclose(report.clearance_profile, np.array(brute) * 1e3, atol=1e-9)
    profile = report.clearance_profile
    assert np.sum(profile < 0) > 5 and np.sum((profile > 0) & (profile < 30)) > 5 and np.sum(profile == 30) > 5


def test_fcl_and_mujoco_agree_near_contact(model: mujoco.MjModel) -> None:
    rng = np.random.default_rng(5)
    n = 400
    poses = ASSEMBLED + np.column_stack([rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(-12, 12, n),
                                         rng.uniform(-0.02, 0.02, n), rng.uniform(-0.02, 0.02, n)])
    states = to_axis_form(poses)
    checker = TransmissionCollisionChecker()
    fcl_free = np.array([checker.is_free(q) for q in states])
    mujoco_free = np.array([not _penetrating_geoms(model, p) for p in poses])
    assert 0.2 < fcl_free.mean() < 0.8  # the samples straddle contact
    clearance = verify_states(states, ReplaySettings(clearance_cutoff=5.0), model=model).clearance_profile
    disagree = fcl_free != mujoco_free
    # Identical polygons: verdicts may differ only within float32 mesh rounding of contact.
    assert np.all(np.abs(clearance[disagree]) < 1e-3), clearance[disagree]
    assert np.array_equal(clearance < 0, ~mujoco_free)
    # The planner's validity keeps a 1 mm margin; MuJoCo must measure at least that.
    fcl_valid = np.array([checker.is_valid(q) for q in states])
    assert fcl_valid.any() and np.all(clearance[fcl_valid] >= 1.0 - 1e-3)


def test_replay_is_kinematic_only(model: mujoco.MjModel) -> None:
    heavy = build_model()
    heavy.opt.gravity[:] = (3.0, -2.0, -1.0e4)
    heavy.opt.timestep = 0.05
    a = verify_path(_path(WIGGLE - 12.0 * UP), model=model)
    b = verify_path(_path(WIGGLE - 12.0 * UP), model=heavy)
    assert (a.penetrating_contacts, a.deepest, a.first) == (b.penetrating_contacts, b.deepest, b.first)
    np.testing.assert_array_equal(a.clearance_profile, b.clearance_profile)


def test_report_json_and_progress(model: mujoco.MjModel, tmp_path: Path) -> None:
    calls: list[tuple[int, int]] = []
    report = verify_path(_path(WIGGLE - 12.0 * UP), ReplaySettings(progress_every=50), model=model,
                         progress=lambda i, n: calls.append((i, n)))
    assert calls[-1] == (report.frames, report.frames)
    assert [i for i, _ in calls] == sorted({i for i, _ in calls})
    target = write_report(report, tmp_path / "out" / "verification.json")
    doc = json.loads(target.read_text())
    assert doc["format"] == "treemission.verification/1" and doc["ok"] is False
    assert doc["frames"] == report.frames == len(doc["clearance_profile_mm"])
    assert doc["penetrating_contacts"] == report.penetrating_contacts
    assert doc["first_penetration"]["other_geom"] == report.first.other_geom
    assert doc["summary"] == report.summary_line()
    assert isinstance(report, VerificationReport) and report.frames_per_second > 0


def test_settings_and_model_are_checked() -> None:
    with pytest.raises(InputError, match="resolution"):
        ReplaySettings(resolution=0.0)
    with pytest.raises(InputError, match="cutoff"):
        ReplaySettings(clearance_cutoff=-1.0)
    with pytest.raises(ModelError, match="mainshaft"):
        verify_path(_path(ABOVE), model=mujoco.MjModel.from_xml_string("<mujoco/>"))
    no_contacts = build_model()
    no_contacts.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    with pytest.raises(ModelError, match="contacts are disabled"):
        verify_path(_path(ABOVE), model=no_contacts)


def test_a_replay_beyond_its_frame_budget_is_refused_before_it_starts(model: mujoco.MjModel) -> None:
    from treemission.replay import check_budget, replay_frames

    frames = replay_frames(_path(ABOVE), ReplaySettings(), model)
    assert frames == len(densify(ABOVE, 0.5, Transmission().mainshaft_reach))
    assert check_budget(_path(ABOVE), ReplaySettings(max_frames=frames), model) == frames
    with pytest.raises(InputError, match=f"resolution of 0.5 mm takes {frames} frames, more than the budget of 10$"):
        verify_path(_path(ABOVE), ReplaySettings(max_frames=10), model=model)
    with pytest.raises(InputError, match=r"resolution of 1e-06 mm takes 6\.44e\+08 frames, more than the budget of "
                                         r"2000000"):
        verify_path(_path(ABOVE), ReplaySettings(resolution=1e-6), model=model)
    with pytest.raises(InputError, match="max_frames"):
        ReplaySettings(max_frames=0)


def test_the_report_names_the_path_file_it_verified(model: mujoco.MjModel, tmp_path: Path) -> None:
    from treemission.outputs import sha256_file
    from treemission.path import load_path, save_path

    source = save_path(_path(ABOVE), tmp_path / "paths" / "above.json")
    loaded = load_path(source)
    report = verify_path(loaded, model=model)
    doc = json.loads(write_report(report, tmp_path / "verification.json", loaded).read_text())
    assert doc["path"] == {"file": "paths/above.json", "sha256": sha256_file(source), "seed": 0}
    assert "path" not in json.loads(write_report(report, tmp_path / "bare.json").read_text())


def test_frames_too_far_apart_make_the_verdict_inconclusive(model: mujoco.MjModel) -> None:
    """At a coarse resolution the replay samples a free path too sparsely to prove the
    motion between its frames free: not 'verified'."""
    from treemission.path import load_path

    path = load_path(Path(__file__).parents[1] / "renders" / "sample_path.json")
    coarse = verify_path(path, ReplaySettings(resolution=400.0), model=model)
    assert coarse.penetrating_contacts == 0
    assert not coarse.ok and coarse.gap_frame is not None
    assert coarse.summary_line().startswith("MuJoCo inconclusive")
    assert "finer resolution" in coarse.failure_message()
    fine = verify_path(path, ReplaySettings(resolution=0.5), model=model)
    assert fine.ok and fine.gap_frame is None
