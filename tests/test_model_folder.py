"""The model folder as a MuJoCo user meets it, Menagerie style: the files every folder
must hold, every scene and keyframe compiling and stepping for 1 s without a warning, the
model included into another scene from another folder next to a model with its own
``visual`` class, and two copies attached through MjSpec. For the committed SM-465 folder
and for an export of a problem-file assembly."""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest

from treemission.assemblies.source import load_assembly, problem_source
from treemission.model.assembly import Assembly
from treemission.sim.mjcf import export_model
from treemission.sim.mjcf.scene import default_keyframes

ROOT = Path(__file__).parents[1]
COMMITTED = ROOT / "models" / "sm465"
PEG = ROOT / "problems" / "peg_in_hole" / "peg.toml"
REQUIRED = ("README.md", "LICENSE", "CHANGELOG.md", "scene.xml", "scene_mjx.xml", "scene_driven.xml")

HOST = """<mujoco model="host">
  <compiler meshdir="meshes"/>
  <default>
    <default class="visual"><geom contype="0" conaffinity="0" group="1" rgba="1 0 0 1"/></default>
    <default class="collision"><geom group="4"/></default>
  </default>
  <asset><mesh name="host_mesh" file="host.stl"/></asset>
  <worldbody>
    <geom name="host_floor" type="plane" size="1 1 0.1"/>
    <body name="host_arm" pos="1 0 0.5">
      <geom class="visual" type="mesh" mesh="host_mesh"/>
      <geom class="collision" type="box" size="0.01 0.01 0.01"/>
    </body>
  </worldbody>
  <include file="{include}"/>
</mujoco>
"""


@pytest.fixture(scope="module")
def peg_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An export of the peg-in-hole problem file (any assembly, not only the SM-465)."""
    assembly = load_assembly(problem_source(PEG))
    out = tmp_path_factory.mktemp("peg") / assembly.name
    export_model(out, assembly, default_keyframes(assembly), thumbnail=False)
    return out


def _folders(peg_folder: Path) -> list[Path]:
    return [COMMITTED, peg_folder]


def _model_name(folder: Path) -> str:
    return str(ET.parse(folder / "scene.xml").getroot().find("include").get("file"))[:-len(".xml")]


def _no_output(capfd: pytest.CaptureFixture[str]) -> None:
    out, err = capfd.readouterr()
    assert (out, err) == ("", ""), "MuJoCo printed a warning"


def _steps_one_second(model: mujoco.MjModel, key: int | None) -> None:
    data = mujoco.MjData(model)
    if key is not None:
        mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)
    while data.time < 1.0:
        mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
    warned = {mujoco.mjtWarning(i).name: w.number for i, w in enumerate(data.warning) if w.number}
    assert not warned, f"warnings after 1 s from keyframe {key}: {warned}"


def test_required_files_are_present(peg_folder: Path) -> None:
    for folder in _folders(peg_folder):
        name = _model_name(folder)
        for file in (*REQUIRED, f"{name}.xml", f"{name}_mjx.xml", f"{name}_driven.xml"):
            assert (folder / file).is_file(), f"{folder.name} has no {file}"
        assert (folder / "assets").is_dir() and any((folder / "assets").glob("*.stl"))
        readme = (folder / "README.md").read_text()
        for words in ("Lowest supported:\nMuJoCo 3.3.6", "world coordinates", "## MJX variant", "## Contacts", "sinks",
                      "## Driver", "data.mocap_pos"):
            assert words in readme, f"{folder.name}/README.md does not say {words!r}"
        assert (folder / "LICENSE").read_text().startswith("MIT License")
    assert (COMMITTED / "sm465.png").is_file() and not (COMMITTED / "thumbnail.png").exists()


@pytest.mark.parametrize("scene", ["scene.xml", "scene_mjx.xml", "scene_driven.xml"])
def test_every_scene_and_keyframe_steps_a_second_without_a_warning(
        peg_folder: Path, scene: str, capfd: pytest.CaptureFixture[str]) -> None:
    for folder in _folders(peg_folder):
        model = mujoco.MjModel.from_xml_path(str(folder / scene))
        _no_output(capfd)
        assert model.nkey >= 1
        for key in (None, *range(model.nkey)):
            _steps_one_second(model, key)
        _no_output(capfd)


def test_the_mjx_variant_has_few_pairs_and_no_automatic_contacts(sm465: Assembly) -> None:
    full = mujoco.MjModel.from_xml_path(str(COMMITTED / "scene.xml"))
    mjx = mujoco.MjModel.from_xml_path(str(COMMITTED / "scene_mjx.xml"))
    moving = sm465.moving.name

    def colliding(model: mujoco.MjModel, body: int, inside: bool) -> list[int]:
        return [g for g in range(model.ngeom) if (model.geom_bodyid[g] == body) == inside
                and (model.geom_contype[g] or model.geom_conaffinity[g])]

    mine = colliding(full, full.body(moving).id, True)
    full_pairs = len(mine) * len(colliding(full, full.body(moving).id, False))
    assert full.npair == 0 and full_pairs == 11 * (83 + 6 + 1)
    assert not colliding(mjx, -1, False)  # no geom collides through contype/conaffinity
    pieces = [g for g in range(mjx.ngeom) if mjx.geom_group[g] == 3]
    ours = sum(1 for g in pieces if mjx.geom_bodyid[g] == mjx.body(moving).id)
    assert mjx.npair == ours * (len(pieces) - ours + 1)  # every static piece and the floor
    assert mjx.npair < full_pairs
    # MJX compiles one collision function per (geom types, mesh ids) of a pair: every box
    # against one mesh shares one, distinct meshes each need their own.
    def keys(model: mujoco.MjModel, pairs: list[tuple[int, int]]) -> set[tuple[tuple[int, int], ...]]:
        return {tuple(sorted((int(model.geom_type[g]), int(model.geom_dataid[g])) for g in pair)) for pair in pairs}
    others = colliding(full, full.body(moving).id, False)
    full_keys = keys(full, [(g, h) for g in mine for h in others])
    mjx_keys = keys(mjx, [(int(mjx.pair_geom1[p]), int(mjx.pair_geom2[p])) for p in range(mjx.npair)])
    assert len(mjx_keys) < len(full_keys) <= 11 * (1 + 6 + 1)  # boxes, countershaft meshes, floor
    for p in range(mjx.npair):
        bodies = {int(mjx.geom_bodyid[mjx.pair_geom1[p]]), int(mjx.geom_bodyid[mjx.pair_geom2[p]])}
        assert mjx.body(moving).id in bodies and len(bodies) == 2


def _stl(path: Path) -> None:
    import trimesh

    path.parent.mkdir(parents=True, exist_ok=True)
    trimesh.creation.box((0.02, 0.02, 0.02)).export(path)


@pytest.mark.parametrize("variant", ["", "_mjx", "_driven"])
def test_included_from_another_folder_next_to_a_model_with_its_own_classes(
        tmp_path: Path, peg_folder: Path, variant: str, capfd: pytest.CaptureFixture[str]) -> None:
    for folder in _folders(peg_folder):
        copy = tmp_path / "menagerie" / folder.name
        shutil.copytree(folder, copy)
        host_dir = tmp_path / "elsewhere" / folder.name
        _stl(host_dir / "meshes" / "host.stl")
        include = Path("..", "..", "menagerie", folder.name, f"{_model_name(folder)}{variant}.xml").as_posix()
        (host_dir / "host.xml").write_text(HOST.format(include=include))
        model = mujoco.MjModel.from_xml_path(str(host_dir / "host.xml"))
        _no_output(capfd)
        alone = mujoco.MjModel.from_xml_path(str(copy / f"{_model_name(folder)}{variant}.xml"))
        assert model.nmesh == alone.nmesh + 1 and model.nbody == alone.nbody + 1
        arm = [g for g in range(model.ngeom) if model.geom_bodyid[g] == model.body("host_arm").id]
        assert [int(model.geom_group[g]) for g in arm] == [1, 4]  # the host's own classes, untouched
        _steps_one_second(model, 0)
        _no_output(capfd)


def test_two_copies_attach_through_mjspec(tmp_path: Path, peg_folder: Path,
                                          capfd: pytest.CaptureFixture[str]) -> None:
    for folder in _folders(peg_folder):
        name = _model_name(folder)
        host = mujoco.MjSpec()
        for i, prefix in enumerate(("left_", "right_")):
            child = mujoco.MjSpec.from_file(str(folder / f"{name}.xml"))
            frame = host.worldbody.add_frame(pos=[0.0, 1.0 * i, 0.0])
            host.attach(child, prefix=prefix, frame=frame)
        model = host.compile()
        _no_output(capfd)
        alone = mujoco.MjModel.from_xml_path(str(folder / f"{name}.xml"))
        assert model.nbody == 2 * (alone.nbody - 1) + 1 and model.ngeom == 2 * alone.ngeom
        assert model.nkey == 2 * alone.nkey  # each copy's keyframes, prefixed
        for prefix in ("left_", "right_"):
            model.body(f"{prefix}{alone.body(1).name}")  # KeyError if the copy is missing
        _steps_one_second(model, None)
        _no_output(capfd)
