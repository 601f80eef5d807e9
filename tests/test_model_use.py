"""Issue 18, models others simulate with: static parts with mass (a freed one moves), the
MuJoCo versions the folder states, one root frame that places the whole model beside
other models, prefixed keyframes and their sites, Menagerie's MJX file names, the scenes'
integrator and gravity, a dated changelog."""

from __future__ import annotations

import dataclasses
import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest

from treemission.assemblies.toml_problem import read_toml_problem
from treemission.errors import InputError
from treemission.model.assembly import Assembly, Box, OutsideBox, Placement
from treemission.sim.mjcf import build_model, build_spec, export_model
from treemission.sim.mjcf.readme import MUJOCO_NEEDED
from treemission.sim.mjcf.scene import scene_xml
from treemission.sim.mjcf.spec import STATIC_DENSITY, spec_xml
from treemission.units import mm_to_m

ROOT = Path(__file__).parents[1]
COMMITTED = ROOT / "models" / "sm465"
PEG = ROOT / "problems" / "peg_in_hole" / "peg.toml"
ROBOT = """<mujoco model="arm">
  <default><default class="visual"><geom contype="0" conaffinity="0"/></default></default>
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <geom name="base" type="cylinder" size="0.05 0.1"/>
      <body name="link" pos="0 0 0.1">
        <joint name="shoulder" type="hinge" axis="0 0 1"/>
        <geom name="link" class="visual" type="capsule" fromto="0 0 0 0.3 0 0" size="0.02"/>
        <site name="tool" pos="0.3 0 0"/>
      </body>
    </body>
  </worldbody>
  <keyframe><key name="home" qpos="0.5"/></keyframe>
</mujoco>
"""
"""A small robot-like model with its own classes, sites and keyframe."""


@pytest.fixture(scope="module")
def keys(sm465: Assembly) -> dict[str, Placement]:
    return {"start": sm465.start, "goal": sm465.goal}  # type: ignore[dict-item]


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory, sm465: Assembly, keys: dict[str, Placement]) -> Path:
    out = tmp_path_factory.mktemp("use") / "sm465"
    export_model(out, sm465, keys, thumbnail=False)
    return out


def _pose(pos: np.ndarray, quat: np.ndarray, pos2: np.ndarray, quat2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pose (pos, quat) ∘ (pos2, quat2)."""
    out_pos, out_quat = np.zeros(3), np.zeros(4)
    mujoco.mju_mulPose(out_pos, out_quat, np.asarray(pos, float), np.asarray(quat, float),
                       np.asarray(pos2, float), np.asarray(quat2, float))
    return out_pos, out_quat


def _same_rotation(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(abs(abs(float(np.dot(a, b))) - 1.0) < 1e-9)


# --- 1. mass of the static parts, versions ------------------------------------------------

def test_static_parts_weigh_their_collision_solid(sm465: Assembly) -> None:
    model = build_model(sm465)
    for part in sm465.static:
        body = model.body(part.name)
        volume_m3 = float(part.collision.volume) * 1e-9
        density = STATIC_DENSITY if part.density is None else part.density
        assert body.mass[0] == pytest.approx(volume_m3 * density, rel=1e-5)  # the XML keeps 6 digits
        a, b, c = sorted(body.inertia)
        assert a > 1e-6 and a + b >= c
        assert model.body_weldid[body.id] == 0  # still welded to the world


def test_a_freed_static_part_simulates(sm465: Assembly, keys: dict[str, Placement]) -> None:
    """Every static body given a free joint compiles (no "mass and inertia of moving bodies
    must be larger than mjMINVAL") and falls under gravity."""
    spec = build_spec(sm465, keys)
    for part in sm465.static:
        spec.body(part.name).add_freejoint()
    model = spec.compile()
    data = mujoco.MjData(model)
    case = model.body(sm465.static[0].name).id
    z0 = None
    for _ in range(50):
        mujoco.mj_step(model, data)
        z0 = data.xpos[case][2] if z0 is None else z0
    assert np.isfinite(data.qpos).all() and data.xpos[case][2] < z0


def test_stated_densities(sm465: Assembly, keys: dict[str, Placement]) -> None:
    part = sm465.static[0]
    assert part.density is not None  # the SM-465 states its materials (the case is cast iron)
    own = build_spec(sm465, keys).compile().body(part.name).mass[0]
    assert own == pytest.approx(float(part.collision.volume) * 1e-9 * part.density, rel=1e-5)
    other = build_spec(sm465, keys, densities={part.name: 2700.0}).compile().body(part.name).mass[0]
    assert other == pytest.approx(own * 2700.0 / part.density, rel=1e-9)
    with pytest.raises(InputError, match="no static part"):
        build_spec(sm465, keys, densities={"nothing": 7200.0})
    with pytest.raises(InputError, match="positive number"):
        build_spec(sm465, keys, densities={part.name: 0.0})


def test_a_problem_files_static_parts_have_mass(tmp_path: Path) -> None:
    assembly = read_toml_problem(PEG)
    model = build_model(assembly)
    for part in assembly.static:
        assert part.density is None
        assert model.body(part.name).mass[0] == pytest.approx(float(part.collision.volume) * 1e-9 * STATIC_DENSITY,
                                                              rel=1e-5)
    folder = tmp_path / "peg"
    shutil.copytree(PEG.parent, folder)
    text = (folder / PEG.name).read_text(encoding="utf-8")
    (folder / PEG.name).write_text(text.replace('name = "block"\n', 'name = "block"\ndensity = 2700\n', 1),
                                   encoding="utf-8")
    stated = read_toml_problem(folder / PEG.name)
    block = stated.static[0]
    assert block.density == 2700.0
    assert build_model(stated).body(block.name).mass[0] == pytest.approx(
        float(block.collision.volume) * 1e-9 * 2700.0, rel=1e-5)


def test_readme_states_the_installed_and_the_lowest_version(folder: Path) -> None:
    bound = re.search(r'"mujoco>=([0-9.]+),', (ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert bound and bound.group(1) == MUJOCO_NEEDED
    readme = (folder / "README.md").read_text(encoding="utf-8")
    assert f"Tested with MuJoCo {mujoco.__version__} (the version that wrote this folder)" in readme
    assert f"Lowest supported:\nMuJoCo {MUJOCO_NEEDED}" in readme
    assert "carry no mass" not in readme


# --- 2. placing the model ----------------------------------------------------------------

def test_one_root_frame_holds_the_whole_model(folder: Path, sm465: Assembly) -> None:
    for name in ("sm465.xml", "sm465_mjx.xml"):
        world = ET.parse(folder / name).getroot().find("worldbody")
        assert world is not None
        children = list(world)
        assert [(c.tag, c.get("name")) for c in children] == [("frame", "sm465")], name
        bodies = {b.get("name") for b in children[0].iter("body")}
        assert bodies == {p.name for p in (*sm465.static, sm465.moving)}
        keys = [k.get("name") for k in ET.parse(folder / name).getroot().iter("key")]
        assert keys == ["sm465_start", "sm465_goal"]


def test_two_placed_copies_and_a_robot(folder: Path, sm465: Assembly) -> None:
    """Two copies attached under turned frames (prefixes left_ and right_) beside a robot:
    no name clash; each copy's static parts, qpos0 and sites follow its frame; a keyframe
    at the start follows it too, the goal keyframe holds world coordinates, and the goal
    site's pose put into the free joint places the part at the goal relative to the frame
    (what the README says)."""
    spec = mujoco.MjSpec.from_string(ROBOT)
    frames = {"left_": (np.array([1.0, 0.5, 0.2]), np.array([np.cos(0.4), 0.0, 0.0, np.sin(0.4)])),
              "right_": (np.array([-1.0, 0.0, 0.0]), np.array([1.0, 0.0, 0.0, 0.0]))}
    for prefix, (pos, quat) in frames.items():
        frame = spec.worldbody.add_frame(pos=pos, quat=quat)
        spec.attach(mujoco.MjSpec.from_file(str(folder / "sm465.xml")), prefix=prefix, frame=frame)
    model = spec.compile()
    names = [model.key(k).name for k in range(model.nkey)]
    assert names == ["home", "left_sm465_start", "left_sm465_goal", "right_sm465_start", "right_sm465_goal"]
    data = mujoco.MjData(model)
    moving, free = sm465.moving.name, f"{sm465.moving.name}_free"
    goal = sm465.goal
    assert isinstance(goal, Placement)
    start_pos, start_quat = mm_to_m(sm465.start.position), np.asarray(sm465.start.quat, float)
    goal_pos, goal_quat = mm_to_m(goal.position), np.asarray(goal.quat, float)
    for prefix, (pos, quat) in frames.items():
        mujoco.mj_resetData(model, data)
        mujoco.mj_kinematics(model, data)
        for part in sm465.static:
            want, _ = _pose(pos, quat, mm_to_m(part.placement.position), np.asarray(part.placement.quat, float))
            np.testing.assert_allclose(data.body(prefix + part.name).xpos, want, atol=1e-9)
        want_pos, want_quat = _pose(pos, quat, start_pos, start_quat)
        np.testing.assert_allclose(data.body(prefix + moving).xpos, want_pos, atol=1e-9)
        np.testing.assert_allclose(data.site(f"{prefix}sm465_start").xpos, want_pos, atol=1e-9)
        mujoco.mj_resetDataKeyframe(model, data, model.key(f"{prefix}sm465_start").id)
        mujoco.mj_kinematics(model, data)
        np.testing.assert_allclose(data.body(prefix + moving).xpos, want_pos, atol=1e-9)
        assert _same_rotation(data.body(prefix + moving).xquat, want_quat)
        mujoco.mj_resetDataKeyframe(model, data, model.key(f"{prefix}sm465_goal").id)
        mujoco.mj_kinematics(model, data)
        np.testing.assert_allclose(data.body(prefix + moving).xpos, goal_pos, atol=1e-9)  # world coordinates
        # the README's recipe: the goal site's pose into the free joint
        site = data.site(f"{prefix}sm465_goal")
        qpos = np.concatenate([site.xpos, np.zeros(4)])
        mujoco.mju_mat2Quat(qpos[3:], site.xmat)
        data.joint(prefix + free).qpos = qpos
        mujoco.mj_kinematics(model, data)
        want_pos, want_quat = _pose(pos, quat, goal_pos, goal_quat)
        np.testing.assert_allclose(data.body(prefix + moving).xpos, want_pos, atol=1e-9)
        assert _same_rotation(data.body(prefix + moving).xquat, want_quat)


def test_xml_attach_and_two_included_folders(folder: Path, tmp_path: Path) -> None:
    """The README's XML recipes: two copies attached in XML, and two treemission folders
    included into one scene (keyframes named by model, so they do not clash)."""
    peg = tmp_path / "peg"
    assembly = read_toml_problem(PEG)
    keys = {"start": assembly.start}
    if isinstance(assembly.goal, Placement):
        keys["goal"] = assembly.goal
    export_model(peg, assembly, keys, thumbnail=False)
    model_xml = folder / "sm465.xml"
    attach = tmp_path / "attach.xml"
    attach.write_text(f"""<mujoco>
  <asset><model name="sm465" file="{model_xml}"/></asset>
  <worldbody>
    <frame pos="0.5 0 0.8" quat="0.7071068 0 0 0.7071068"><attach model="sm465" prefix="a_"/></frame>
    <frame pos="-0.5 0 0"><attach model="sm465" prefix="b_"/></frame>
  </worldbody>
</mujoco>
""", encoding="utf-8")
    model = mujoco.MjModel.from_xml_path(str(attach))
    assert model.nkey == 4 and model.njnt == 2
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    np.testing.assert_allclose(data.body("a_case").xpos, [0.5, 0.0, 0.8], atol=1e-9)
    both = tmp_path / "both.xml"
    both.write_text(f"""<mujoco>
  <include file="{model_xml}"/>
  <include file="{peg / f'{assembly.name}.xml'}"/>
</mujoco>
""", encoding="utf-8")
    model = mujoco.MjModel.from_xml_path(str(both))
    names = {model.key(k).name for k in range(model.nkey)}
    assert {"sm465_start", "sm465_goal", f"{assembly.name}_start"} <= names


# --- 3. smaller ----------------------------------------------------------------------------

def test_mjx_files_have_menageries_names(folder: Path) -> None:
    names = {p.name for p in folder.iterdir()}
    assert {"sm465_mjx.xml", "scene_mjx.xml"} <= names
    assert not {n for n in names if n.startswith("mjx_")}
    include = ET.parse(folder / "scene_mjx.xml").getroot().find("include")
    assert include is not None and include.get("file") == "sm465_mjx.xml"
    assert ET.parse(folder / "sm465_mjx.xml").getroot().get("model") == "sm465_mjx"
    readme = (folder / "README.md").read_text(encoding="utf-8")
    assert "mjx_scene.xml" not in readme and "mjx_sm465.xml" not in readme


def test_scenes_use_implicitfast(folder: Path) -> None:
    for scene in ("scene.xml", "scene_mjx.xml"):
        model = mujoco.MjModel.from_xml_path(str(folder / scene))
        assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST, scene
        np.testing.assert_allclose(model.opt.gravity, [0.0, 0.0, -9.81])


def test_a_scene_without_a_floor_has_no_gravity(sm465: Assembly) -> None:
    floating = dataclasses.replace(sm465, floor=None)
    for mjx in (False, True):
        assert 'gravity="0 0 0"' in scene_xml(floating, mjx)
        assert "gravity" not in scene_xml(sm465, mjx)
    model = build_model(floating)
    np.testing.assert_allclose(model.opt.gravity, 0.0)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("sm465_start").id)
    before = data.qpos.copy()
    for _ in range(20):
        mujoco.mj_step(model, data)
    np.testing.assert_allclose(data.qpos, before, atol=1e-9)  # nothing to fall onto, nothing falls


def test_sites_mark_the_goal_pose_and_the_goal_box(sm465: Assembly) -> None:
    model = build_model(sm465)
    goal = sm465.goal
    assert isinstance(goal, Placement)
    np.testing.assert_allclose(model.site("sm465_goal").pos, mm_to_m(goal.position), atol=1e-12)
    np.testing.assert_allclose(model.site("sm465_start").pos, mm_to_m(sm465.start.position), atol=1e-12)
    box = Box((-100.0, -80.0, 0.0), (100.0, 80.0, 350.0))
    outside = dataclasses.replace(sm465, goal=OutsideBox(box))
    model = build_model(outside)
    site = model.site("sm465_goal_box")
    assert site.type[0] == mujoco.mjtGeom.mjGEOM_BOX
    np.testing.assert_allclose(site.pos, [0.0, 0.0, 0.175], atol=1e-12)
    np.testing.assert_allclose(site.size, [0.1, 0.08, 0.175], atol=1e-12)
    assert 'name="sm465_goal_box"' in spec_xml(build_spec(outside, {"start": sm465.start}))


def test_changelog_entries_are_dated(folder: Path) -> None:
    text = (folder / "CHANGELOG.md").read_text(encoding="utf-8")
    headings = re.findall(r"^## (.*)$", text, flags=re.MULTILINE)
    assert headings
    dates = []
    for heading in headings:
        found = re.fullmatch(r"Folder format \d+ \((\d{4}-\d{2}-\d{2})\)", heading)
        assert found, heading
        dates.append(found.group(1))
    assert dates == sorted(dates, reverse=True)


def test_committed_folder_states_its_versions() -> None:
    """The committed README's "tested with" is a version number, not a placeholder."""
    readme = (COMMITTED / "README.md").read_text(encoding="utf-8")
    assert re.search(r"Tested with MuJoCo \d+\.\d+\.\d+ \(the version that wrote this folder\)", readme)
