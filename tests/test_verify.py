"""Kinematic replay in real MuJoCo (treemission.sim.replay) on the built-in SM-465: known-free
paths pass, paths pushed into the countershaft or the bearing wall fail naming the
geoms, the clearance search matches a brute-force search, MuJoCo agrees with FCL near
contact, the verdict states the collision pieces' fidelity and is inconclusive when
that error is not below the path's clearance, and the report holds per-frame data."""

from __future__ import annotations

import copy
import json
import math
import re
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest

from treemission.collision import AssemblyChecker
from treemission.errors import InputError, ModelError
from treemission.geometry.rotations import from_matrix
from treemission.io.verification import write_verification
from treemission.limits import count_text
from treemission.model.assembly import Assembly
from treemission.model.source import AssemblySource
from treemission.planning.plan import Plan
from treemission.sim.replay import (
    MovingBody,
    ReplaySettings,
    VerificationReport,
    body_reach_mm,
    check_budget,
    replay_frames,
    verify_path,
    verify_states,
)
from treemission.spaces import MotionSpace, R3S2Space, densify, frame_count, space_for
from treemission.workflow import Problem, check_plan

ROOT = Path(__file__).parents[1]
COMMITTED_SCENE = ROOT / "models" / "sm465" / "scene.xml"
ASSEMBLED = np.array([80.0, 0.0, 240.0, math.pi / 2, 0.0])
UP = np.array([0.0, 0.0, 1.0, 0.0, 0.0])
LIFTED = ASSEMBLED + 10.0 * UP
# Above the open top: upright, then drifting and tilting, never lower than z = 572.5 mm.
ABOVE = np.array([(0.0, 0.0, 512.5, 0.0, 0.0), (0.0, 0.0, 612.5, 0.0, 0.0),
                  (120.0, 60.0, 632.5, 0.4, 0.8), (-80.0, -40.0, 592.5, 0.3, -2.0)])
# Around the lifted start: 2 mm of radial play at the 2nd gear / 3rd counter gear plane.
WIGGLE = LIFTED + np.array([(0.0, 0, 0, 0, 0), (2.0, 0, 0, 0, 0), (-2.0, 1.0, 0.5, 0, 0), (0.0, 0, 0, 0, 0)])
ABOVE_MAIN_HOLE = {"case_end_px_main_02", "case_end_px_main_03", "case_end_px_main_04", "case_end_px_high"}
"""The +x end wall's boxes a tail raised 25 mm can reach: the ring boxes on the three upper
sides of the 16-gon (normals 67.5, 90 and 112.5 deg) and the box above the ring's square."""


def _path(poses: np.ndarray) -> np.ndarray:
    """The waypoint states of (x, y, z, theta, phi) poses."""
    return R3S2Space.from_poses(poses)


def _plan(poses: np.ndarray) -> Plan:
    states = _path(poses)
    return Plan(source=AssemblySource(builtin="sm465"), space="R3xS2", seed=0, raw=states, smoothed=states)


@pytest.fixture(scope="module")
def model(sm465: Assembly) -> mujoco.MjModel:
    from treemission.sim.mjcf import build_model

    return build_model(sm465)


@pytest.fixture(scope="module")
def committed() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(COMMITTED_SCENE))


def _penetrating_geoms(model: mujoco.MjModel, space: MotionSpace, pose: np.ndarray) -> set[str]:
    """Names of the geoms the moving body penetrates at a pose (the space's layout)."""
    body = MovingBody.of(model)
    data = mujoco.MjData(model)
    body.place(data, body.qpos(space, space.from_poses(np.asarray(pose)[None]))[0])
    mujoco.mj_kinematics(model, data)
    mujoco.mj_collision(model, data)
    names = set()
    for c in data.contact[:data.ncon]:
        if c.dist < 0:
            other = c.geom[1] if model.geom_bodyid[c.geom[0]] == body.body_id else c.geom[0]
            names.add(model.geom(other).name)
    return names


def test_the_moving_body_is_found_by_name_and_by_its_free_joint(model: mujoco.MjModel, sm465: Assembly,
                                                                  sm465_space: MotionSpace) -> None:
    body = MovingBody.of(model)
    assert body.name == sm465.moving.name and MovingBody.of(model, sm465.moving.name) == body
    joint = model.joint(f"{sm465.moving.name}_free")
    assert body.joint_id == joint.id and body.qpos_adr == model.jnt_qposadr[joint.id]
    assert body.collision_geoms and set(body.collision_geoms) <= set(body.geoms)
    # The collision pieces of the parametric shaft are exact: they reach as far as the mesh.
    assert body.collision_reach == pytest.approx(sm465_space.reach, abs=1e-3)
    assert body_reach_mm(model, body.name) == body.reach >= body.collision_reach
    qpos = body.qpos(sm465_space, sm465_space.from_poses(ASSEMBLED[None]))
    assert qpos.shape == (1, 7)
    np.testing.assert_allclose(qpos[0, :3], ASSEMBLED[:3] * 1e-3)
    np.testing.assert_allclose(qpos[0, 3:], [math.sqrt(0.5), 0.0, math.sqrt(0.5), 0.0], atol=1e-12)
    with pytest.raises(ModelError, match="no body 'nothing'"):
        MovingBody.of(model, "nothing")
    with pytest.raises(ModelError, match="0 free joints"):
        MovingBody.of(mujoco.MjModel.from_xml_string("<mujoco/>"))


def test_path_above_the_case_passes(model: mujoco.MjModel, sm465_space: MotionSpace) -> None:
    report = verify_path(_path(ABOVE), sm465_space, model)
    assert report.ok and report.verdict == "verified" and report.penetrating_contacts == 0 and report.first is None
    assert report.frames == len(densify(sm465_space, sm465_space.from_poses(ABOVE), 0.5))
    assert report.clearance_profile.shape == (report.frames,)
    assert report.min_clearance > 20.0  # the goal stands 22.5 mm above the walls
    assert report.summary_line().startswith(f"verified in MuJoCo: {report.frames} frames, 0 penetrating contacts")
    assert "; collision pieces exact" in report.summary_line()


def test_wiggle_at_the_lifted_start_passes_with_its_known_clearance(model: mujoco.MjModel,
                                                                   sm465_space: MotionSpace) -> None:
    report = verify_path(_path(WIGGLE), sm465_space, model)
    assert report.ok
    # 240 + 10 - 125 = 125 mm between the axes, 53 + 70 = 123 mm of tip radii.
    assert report.min_clearance == pytest.approx(2.0, abs=1e-3)
    assert report.min_clearance_geoms == ("mainshaft_gear_2nd", "countershaft_counter_3rd")
    assert "min clearance 2.00 mm; collision pieces exact" in report.summary_line()


def test_path_pushed_into_the_countershaft_fails(model: mujoco.MjModel, sm465_space: MotionSpace) -> None:
    lowered = WIGGLE - 12.0 * UP  # axes 113 mm apart: the 1st gears (65 + 50) overlap
    report = verify_path(_path(lowered), sm465_space, model)
    assert not report.ok and report.verdict == "penetration"
    assert report.penetrating_frames == report.frames
    assert report.first is not None and report.first.frame == 0
    assert report.first.other_geom.startswith("countershaft_")
    assert report.first.moving_geom.startswith("mainshaft_")
    np.testing.assert_allclose(report.first.pose, lowered[0])  # in the space's pose layout
    assert report.deepest is not None and report.deepest.depth > 0.5
    assert report.min_clearance < 0
    message = report.failure_message()
    assert "frame 0" in message and report.first.other_geom in message
    assert "meshes themselves may be clear" not in message
    assert report.summary_line().startswith("MuJoCo found penetration")


def test_tail_pushed_into_the_bearing_wall_fails(model: mujoco.MjModel, sm465_space: MotionSpace) -> None:
    raised = WIGGLE + 25.0 * UP  # the tail (r 18) rises past the hole's 22 mm of play
    report = verify_path(_path(raised), sm465_space, model)
    assert not report.ok
    first = report.first
    assert first is not None and first.other_geom in ABOVE_MAIN_HOLE
    assert report.first.moving_geom == "mainshaft_core"


def test_penetration_starting_midway_is_found_at_its_frame(model: mujoco.MjModel, sm465_space: MotionSpace) -> None:
    poses = np.array([ABOVE[0], ASSEMBLED + 30.0 * UP])  # down from the goal, ending in the hole wall
    states = densify(sm465_space, sm465_space.from_poses(poses), 0.5)
    report = verify_states(states, sm465_space, model)
    assert not report.ok
    assert report.first is not None
    first = report.first.frame
    assert 0 < first < report.frames - 1
    assert report.clearance_profile[first - 1] >= 0 > report.clearance_profile[first]


def test_contact_probes_on_the_committed_scene(committed: mujoco.MjModel, sm465_space: MotionSpace) -> None:
    assert _penetrating_geoms(committed, sm465_space, LIFTED) == set()
    lowered = _penetrating_geoms(committed, sm465_space, ASSEMBLED - 2.0 * UP)
    assert lowered and all(name.startswith("countershaft_") for name in lowered)
    raised = _penetrating_geoms(committed, sm465_space, ASSEMBLED + 25.0 * UP)
    assert raised and raised <= ABOVE_MAIN_HOLE


def test_clearance_matches_a_brute_force_search(model: mujoco.MjModel, sm465_space: MotionSpace) -> None:
    rng = np.random.default_rng(11)
    near = LIFTED + np.column_stack([rng.uniform(-6, 6, 40), rng.uniform(-6, 6, 40), rng.uniform(-8, 20, 40),
                                     rng.uniform(-0.05, 0.05, 40), rng.uniform(-0.05, 0.05, 40)])
    rising = np.column_stack([rng.uniform(-30, 30, 20), rng.uniform(-10, 10, 20), rng.uniform(362.5, 572.5, 20),
                              rng.uniform(0.0, 0.3, 20), rng.uniform(-np.pi, np.pi, 20)])
    poses = np.vstack([near, rising])
    states = sm465_space.from_poses(poses)
    report = verify_states(states, sm465_space, model, ReplaySettings(clearance_cutoff=30.0))
    body = MovingBody.of(model)
    data = mujoco.MjData(model)
    colliding = [g for g in range(model.ngeom) if model.geom_contype[g] or model.geom_conaffinity[g]]
    moving = [g for g in colliding if model.geom_bodyid[g] == body.body_id]
    others = [g for g in colliding if model.geom_bodyid[g] != body.body_id]
    brute, nearest = [], []
    for q, k in zip(body.qpos(sm465_space, states), report.nearest, strict=True):
        body.place(data, q)
        mujoco.mj_kinematics(model, data)
        d = np.array([[mujoco.mj_geomDistance(model, data, a, b, 0.03, None) for b in others] for a in moving])
        brute.append(d.min())
        if k >= 0:  # the pair the report names is a nearest one (equal geoms may tie)
            a, b = report.nearest_pairs[k]
            nearest.append(d[moving.index(model.geom(a).id), others.index(model.geom(b).id)])
        else:
            nearest.append(np.nan)
    np.testing.assert_allclose(report.clearance_profile, np.array(brute) * 1e3, atol=1e-9)
    profile = report.clearance_profile
    assert np.sum(profile < 0) > 5 and np.sum((profile > 0) & (profile < 30)) > 5 and np.sum(profile == 30) > 5
    # Beyond the cutoff a frame is marked capped and names no pair; otherwise its pair is the nearest.
    np.testing.assert_array_equal(report.clearance_capped, profile == 30.0)
    resolved = ~report.clearance_capped
    np.testing.assert_allclose(np.array(nearest)[resolved], np.array(brute)[resolved], atol=1e-12)


def test_fcl_and_mujoco_agree_near_contact(model: mujoco.MjModel, sm465_space: MotionSpace,
                                           sm465_checker: AssemblyChecker) -> None:
    rng = np.random.default_rng(5)
    n = 400
    poses = ASSEMBLED + np.column_stack([rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(-12, 12, n),
                                         rng.uniform(-0.02, 0.02, n), rng.uniform(-0.02, 0.02, n)])
    states = sm465_space.from_poses(poses)
    fcl_free = np.array([sm465_checker.is_free(q) for q in states])
    mujoco_free = np.array([not _penetrating_geoms(model, sm465_space, p) for p in poses])
    assert 0.2 < fcl_free.mean() < 0.8  # the samples straddle contact
    clearance = verify_states(states, sm465_space, model, ReplaySettings(clearance_cutoff=5.0)).clearance_profile
    disagree = fcl_free != mujoco_free
    # Identical polygons: verdicts may differ only within float32 mesh rounding of contact.
    assert np.all(np.abs(clearance[disagree]) < 1e-3), clearance[disagree]
    assert np.array_equal(clearance < 0, ~mujoco_free)
    # The planner's validity keeps a 1 mm margin; MuJoCo must measure at least that.
    fcl_valid = np.array([sm465_checker.is_valid(q) for q in states])
    assert fcl_valid.any() and np.all(clearance[fcl_valid] >= 1.0 - 1e-3)


def test_any_space_gives_the_same_replay(model: mujoco.MjModel, sm465: Assembly,
                                         sm465_space: MotionSpace) -> None:
    """The same motions as SE(3) states (position + quaternion) replay frame for frame
    as the R3xS2 states they came from: the replay reads states through the space."""
    se3 = space_for(sm465, kind="SE3")
    axis = densify(sm465_space, sm465_space.from_poses(WIGGLE - 12.0 * UP), 0.5)
    quat = np.concatenate([axis[:, :3], from_matrix(sm465_space.rotations(axis))], axis=1)
    a = verify_states(axis, sm465_space, model)
    b = verify_states(quat, se3, model)
    assert (a.penetrating_contacts, a.penetrating_frames) == (b.penetrating_contacts, b.penetrating_frames)
    np.testing.assert_allclose(a.clearance_profile, b.clearance_profile, atol=1e-9)
    assert b.space == "SE3" and b.first is not None and len(b.first.pose) == 7
    with pytest.raises(InputError, match="planned in the R3xS2 space, but"):
        check_plan(Problem(AssemblySource(builtin="sm465"), replace(sm465, moving=replace(sm465.moving, axis=None))),
                   _plan(WIGGLE))


def test_replay_is_kinematic_only(model: mujoco.MjModel, sm465_space: MotionSpace) -> None:
    heavy = copy.deepcopy(model)
    heavy.opt.gravity[:] = (3.0, -2.0, -1.0e4)
    heavy.opt.timestep = 0.05
    a = verify_path(_path(WIGGLE - 12.0 * UP), sm465_space, model)
    b = verify_path(_path(WIGGLE - 12.0 * UP), sm465_space, heavy)
    assert (a.penetrating_contacts, a.deepest, a.first) == (b.penetrating_contacts, b.deepest, b.first)
    np.testing.assert_array_equal(a.clearance_profile, b.clearance_profile)


def test_report_json_and_progress(model: mujoco.MjModel, sm465_space: MotionSpace, tmp_path: Path) -> None:
    calls: list[tuple[int, int]] = []
    report = verify_path(_path(WIGGLE - 12.0 * UP), sm465_space, model, ReplaySettings(progress_every=50),
                         progress=lambda i, n: calls.append((i, n)))
    assert calls[-1] == (report.frames, report.frames)
    assert [i for i, _ in calls] == sorted({i for i, _ in calls})
    target = write_verification(report, tmp_path / "out" / "verification.json")
    doc = json.loads(target.read_text())
    assert doc["format"] == "treemission.verification/2" and doc["ok"] is False and doc["verdict"] == "penetration"
    assert doc["space"] == "R3xS2" and doc["pose_layout"] == ["x", "y", "z", "theta", "phi"]
    assert doc["moving_body"] == "mainshaft"
    assert doc["decomposition_error_mm"] == 0.0 and doc["collision_pieces_exact"] is True
    assert doc["penetrating_contacts"] == report.penetrating_contacts
    assert doc["first_penetration"]["other_geom"] == report.first.other_geom
    assert doc["first_penetration"]["moving_geom"] == report.first.moving_geom
    assert len(doc["first_penetration"]["pose"]) == 5
    assert doc["summary"] == report.summary_line()
    assert doc["clearance_cutoff_mm"] == 25.0
    frames = doc["per_frame"]
    assert "cutoff" in frames["note"]
    for key in ("travel_mm", "turn_deg", "clearance_mm", "clearance_capped", "nearest_pair"):
        assert len(frames[key]) == report.frames == doc["frames"], key
    assert frames["travel_mm"][0] == 0.0 and np.all(np.diff(frames["travel_mm"]) >= 0)
    # WIGGLE moves 2 + sqrt(4^2 + 1 + 0.25) + sqrt(4 + 1 + 0.25) mm and never turns.
    assert frames["travel_mm"][-1] == pytest.approx(2 + math.sqrt(17.25) + math.sqrt(5.25), abs=1e-5)
    assert frames["turn_deg"][-1] == pytest.approx(0.0, abs=1e-9)
    pairs = doc["nearest_pairs"]
    assert all(k is not None for k in frames["nearest_pair"])  # all near: none capped
    assert frames["clearance_capped"] == [False] * report.frames and doc["capped_frames"] == 0
    k = doc["min_clearance_frame"]
    assert pairs[frames["nearest_pair"][k]] == doc["min_clearance_geoms"]
    assert frames["clearance_mm"][k] == pytest.approx(doc["min_clearance_mm"], abs=1e-6)
    assert isinstance(report, VerificationReport) and report.frames_per_second > 0


def test_capped_clearances_are_marked_and_the_cutoff_stated(model: mujoco.MjModel, sm465: Assembly,
                                                           sm465_space: MotionSpace, tmp_path: Path) -> None:
    report = verify_path(_path(ABOVE), sm465_space, model, ReplaySettings(clearance_cutoff=5.0))
    assert report.ok and bool(np.all(report.clearance_capped)) and report.min_clearance == 5.0
    assert report.min_clearance_geoms is None
    assert "min clearance over 5 mm (the search cutoff)" in report.summary_line()
    doc = json.loads(write_verification(report, tmp_path / "v.json").read_text())
    assert doc["clearance_cutoff_mm"] == 5.0 and doc["min_clearance_capped"] is True
    assert doc["capped_frames"] == report.frames and all(doc["per_frame"]["clearance_capped"])
    assert set(doc["per_frame"]["nearest_pair"]) == {None} and doc["nearest_pairs"] == []
    # ABOVE turns: the cumulative rotation in degrees matches the space's own measure.
    travel = doc["per_frame"]["travel_mm"]
    turn = doc["per_frame"]["turn_deg"]
    states = sm465_space.from_poses(ABOVE)
    total = float(np.sum(sm465_space.turns(states[:-1], states[1:])))
    assert turn[-1] == pytest.approx(math.degrees(total), rel=1e-6) and np.all(np.diff(turn) >= -1e-9)
    assert travel[-1] == pytest.approx(float(np.sum(np.linalg.norm(np.diff(ABOVE[:, :3], axis=0), axis=1))),
                                       rel=1e-6)


def test_clearance_within_the_decomposition_error_is_inconclusive(model: mujoco.MjModel,
                                                                   sm465_space: MotionSpace,
                                                                   tmp_path: Path) -> None:
    """2 mm of clearance proves nothing about the meshes when MuJoCo's collision pieces
    may lie 2.5 mm from them: 'inconclusive' with both numbers, never 'verified'."""
    close = verify_path(_path(WIGGLE), sm465_space, model, decomposition_error_mm=2.5)
    assert close.penetrating_contacts == 0
    assert not close.ok and close.verdict == "inconclusive" and close.within_decomposition_error
    line = close.summary_line()
    assert line.startswith("MuJoCo inconclusive:") and "2 mm" in line and "2.5 mm" in line
    assert line.endswith("collision pieces within 2.5 mm of the meshes")
    message = close.failure_message()
    assert "min clearance 2 mm" in message and "decomposition error 2.5 mm" in message
    assert "mainshaft_gear_2nd / countershaft_counter_3rd" in message
    doc = json.loads(write_verification(close, tmp_path / "v.json").read_text())
    assert doc["ok"] is False and doc["verdict"] == "inconclusive" and doc["decomposition_error_mm"] == 2.5
    assert doc["clearance_within_decomposition_error"] is True and doc["collision_pieces_exact"] is False
    # An error below the clearance: verified, and the summary says how faithful the pieces are.
    fine = verify_path(_path(WIGGLE), sm465_space, model, decomposition_error_mm=0.6)
    assert fine.ok and fine.verdict == "verified"
    assert re.search(r"min clearance 2\.00 mm; collision pieces within 0\.6 mm of the meshes \(\d+ frames/s\)$",
                     fine.summary_line())
    # A penetration shallower than the error is reported, and said to be possibly the pieces'.
    # (0.5 mm along the axis into the 3rd counter gear, whose face the 2nd gear's shares.)
    shallow = np.array([LIFTED + np.array([-0.5, 0.0, -3.0, 0.0, 0.0])] * 2)
    grazing = verify_path(_path(shallow), sm465_space, model, decomposition_error_mm=2.5)
    # Penetration no deeper than the pieces' error is no proof of penetration either.
    assert grazing.verdict == "inconclusive" and not grazing.ok and grazing.deepest is not None
    assert grazing.deepest.depth == pytest.approx(0.5, abs=1e-3) and grazing.within_piece_error
    assert grazing.summary_line().startswith("MuJoCo inconclusive:") and "none deeper" in grazing.summary_line()
    assert "within the 2.5 mm the collision pieces may lie" in grazing.failure_message()
    deeper = verify_path(_path(shallow), sm465_space, model, decomposition_error_mm=0.3)
    assert deeper.verdict == "penetration" and not deeper.within_piece_error
    assert "cannot tell" not in deeper.failure_message()
    with pytest.raises(InputError, match="decomposition error"):
        verify_path(_path(WIGGLE), sm465_space, model, decomposition_error_mm=-1.0)


def test_settings_and_model_are_checked(model: mujoco.MjModel, sm465_space: MotionSpace) -> None:
    with pytest.raises(InputError, match="resolution"):
        ReplaySettings(resolution=0.0)
    with pytest.raises(InputError, match="cutoff"):
        ReplaySettings(clearance_cutoff=-1.0)
    with pytest.raises(ModelError, match="free joint"):
        verify_path(_path(ABOVE), sm465_space, mujoco.MjModel.from_xml_string("<mujoco/>"))
    no_contacts = copy.deepcopy(model)
    no_contacts.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    with pytest.raises(ModelError, match="contacts are disabled"):
        verify_path(_path(ABOVE), sm465_space, no_contacts)


def test_a_replay_beyond_its_frame_budget_is_refused_before_it_starts(model: mujoco.MjModel,
                                                                      sm465_space: MotionSpace) -> None:
    frames = replay_frames(_path(ABOVE), sm465_space, ReplaySettings(), model)
    assert replay_frames(_path(ABOVE), sm465_space) == frames  # the pieces reach no farther than the mesh
    assert frames == len(densify(sm465_space, sm465_space.from_poses(ABOVE), 0.5))
    assert check_budget(_path(ABOVE), sm465_space, ReplaySettings(max_frames=frames), model) == frames
    with pytest.raises(InputError, match=f"resolution of 0.5 mm takes {frames} frames, more than the budget of 10$"):
        verify_path(_path(ABOVE), sm465_space, model, ReplaySettings(max_frames=10))
    huge = frame_count(sm465_space, sm465_space.from_poses(ABOVE), 1e-6)
    assert count_text(huge) == "6.44e+08"
    with pytest.raises(InputError, match=r"resolution of 1e-06 mm takes 6\.44e\+08 frames, more than the budget of "
                                         r"2000000"):
        verify_path(_path(ABOVE), sm465_space, model, ReplaySettings(resolution=1e-6))
    with pytest.raises(InputError, match="max_frames"):
        ReplaySettings(max_frames=0)


def test_the_report_names_the_path_file_it_verified(model: mujoco.MjModel, sm465_space: MotionSpace,
                                                    tmp_path: Path) -> None:
    from treemission.files import sha256_file
    from treemission.io.pathfile import load_path, save_path

    source = save_path(_plan(ABOVE), tmp_path / "paths" / "above.json").file
    assert source is not None
    loaded = load_path(source)
    report = verify_path(loaded.plan.smoothed, sm465_space, model)
    doc = json.loads(write_verification(report, tmp_path / "verification.json", loaded).read_text())
    assert doc["path"] == {"file": "paths/above.json", "sha256": sha256_file(source), "seed": 0,
                           "assembly": {"builtin": "sm465", "settings": {}}}
    assert "path" not in json.loads(write_verification(report, tmp_path / "bare.json").read_text())


def test_frames_too_far_apart_make_the_verdict_inconclusive(model: mujoco.MjModel,
                                                           sm465_space: MotionSpace) -> None:
    """At a coarse resolution the replay samples a free path too sparsely to prove the
    motion between its frames free: not 'verified'."""
    from treemission.io.pathfile import load_path

    path = load_path(ROOT / "renders" / "sample_path.json").plan.smoothed
    coarse = verify_path(path, sm465_space, model, ReplaySettings(resolution=400.0))
    assert coarse.penetrating_contacts == 0
    assert not coarse.ok and coarse.gap_frame is not None and coarse.verdict == "inconclusive"
    assert coarse.summary_line().startswith("MuJoCo inconclusive")
    assert "finer resolution" in coarse.failure_message()
    fine = verify_path(path, sm465_space, model, ReplaySettings(resolution=0.5))
    assert fine.ok and fine.gap_frame is None


def test_verification_names_no_part_of_any_assembly() -> None:
    """treemission.sim.replay works on whatever model it is handed: no part names in it."""
    package = ROOT / "src" / "treemission" / "sim" / "replay"
    sources = sorted(package.glob("*.py"))
    assert len(sources) >= 3
    for source in sources:
        text = source.read_text()
        for word in ("mainshaft", "countershaft", "shaft", r"\bcase\b"):
            assert not re.search(word, text, flags=re.IGNORECASE), f"{source.name} names {word}"


def test_the_replay_of_a_run_is_fine_enough_for_the_clearance_its_path_keeps() -> None:
    """A replay proves the motion between two frames free only when their clearances add
    up to more than the frames' spacing: frames of ``run`` are RUN_RESOLUTION apart (the
    SM-465's 1 mm clearance), or half the clearance where the planner keeps less (a part
    of a few mm keeps hundredths); at clearance 0 nothing could be proven by spacing."""
    from treemission.workflow import RUN_RESOLUTION, replay_resolution

    assert replay_resolution(1.0) == RUN_RESOLUTION
    assert replay_resolution(0.05) == pytest.approx(0.025)
    assert replay_resolution(0.0) == RUN_RESOLUTION and replay_resolution(None) == RUN_RESOLUTION


def test_a_replay_too_fine_for_its_budget_is_spaced_to_fit_it(sm465_problem) -> None:  # type: ignore[no-untyped-def]
    """``run --clearance 0.00001`` asked for frames 5e-6 mm apart (1.6e8 of them) and
    stopped with an error after planning; the replay is now spaced to fit its budget
    (its verdict says when frames are too far apart to prove)."""
    from treemission.sim.replay import ReplaySettings, replay_frames
    from treemission.workflow import plan
    from treemission.workflow.stages import fitted_replay

    planned = plan(sm465_problem, 1)
    fine = ReplaySettings(resolution=1e-5, max_frames=5000)
    assert replay_frames(planned.smoothed, sm465_problem.space, fine) > fine.max_frames
    fitted = fitted_replay(sm465_problem, planned, fine)
    assert fitted.resolution > fine.resolution
    assert replay_frames(planned.smoothed, sm465_problem.space, fitted) <= fine.max_frames
    coarse = ReplaySettings(resolution=0.5)
    assert fitted_replay(sm465_problem, planned, coarse) == coarse
