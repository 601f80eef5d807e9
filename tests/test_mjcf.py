"""The MJCF model: layout, units, collision geometry against the planning geometry,
the committed folder against the generator, loading and simulating in real MuJoCo."""

from __future__ import annotations

import math
import re
import stat
import xml.etree.ElementTree as ET
from pathlib import Path

import imageio.v3 as iio
import manifold3d as mf
import mujoco
import numpy as np
import pytest
import trimesh
from scipy.spatial import ConvexHull

import treemission.mjcf as mjcf
from treemission.errors import InputError
from treemission.assemblies.sm465.geometry import Transmission
from treemission.mjcf import (
    COLLISION_GROUP,
    FREE_JOINT,
    KEY_ASSEMBLED,
    KEY_REMOVED,
    VISUAL_GROUP,
    build_model,
    build_spec,
    export_model,
    pose_to_qpos,
    poses_to_qpos,
)
from treemission.mjcf import export as export_module
from treemission.mjcf.export import check_export_folder, foreign_entries
from treemission.pose import rotation_from_axis, sample_axes, to_axis_form
from treemission.units import STEEL_DENSITY, mm_to_m

COMMITTED = Path(__file__).parents[1] / "models" / "sm465"
LIFTED = (80.0, 0.0, 237.5, math.pi / 2, 0.0)
GOAL = (0.0, 0.0, 500.0, 0.0, 0.0)


@pytest.fixture(scope="module")
def transmission() -> Transmission:
    return Transmission()


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return build_model()


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("export") / "sm465"
    export_model(out, thumbnail=False)
    return out


def _geom_ids(model: mujoco.MjModel, body: str, group: int) -> list[int]:
    bid = model.body(body).id
    return [g for g in range(model.ngeom) if model.geom_bodyid[g] == bid and model.geom_group[g] == group]


def _world_points(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> np.ndarray:
    """Vertices (m, world) of a box or mesh geom after kinematics."""
    if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX:
        local = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T * model.geom_size[g]
    else:
        mesh = model.geom_dataid[g]
        adr, num = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        local = model.mesh_vert[adr:adr + num].astype(np.float64)
    return data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T


def _body_points(model: mujoco.MjModel, g: int) -> np.ndarray:
    """Vertices (m) of a mesh geom in its body frame."""
    mesh = model.geom_dataid[g]
    adr, num = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, model.geom_quat[g])
    return model.geom_pos[g] + model.mesh_vert[adr:adr + num].astype(np.float64) @ rot.reshape(3, 3).T


def _winding_number(mesh: trimesh.Trimesh, points: np.ndarray, chunk: int = 1000) -> np.ndarray:
    """Generalised winding number of a closed mesh at points (n,): 1 inside, 0 outside."""
    tri = mesh.vertices[mesh.faces]
    out = []
    for start in range(0, len(points), chunk):
        rel = tri[None] - points[start:start + chunk, None, None, :]  # (n, f, 3, 3)
        a, b, c = rel[:, :, 0], rel[:, :, 1], rel[:, :, 2]
        la, lb, lc = (np.linalg.norm(v, axis=-1) for v in (a, b, c))
        det = np.einsum("nfi,nfi->nf", a, np.cross(b, c))
        dots = (np.einsum("nfi,nfi->nf", a, b) * lc + np.einsum("nfi,nfi->nf", a, c) * lb
                + np.einsum("nfi,nfi->nf", b, c) * la)
        out.append(np.sum(2.0 * np.arctan2(det, la * lb * lc + dots), axis=1) / (4.0 * np.pi))
    return np.concatenate(out)


def _max_plane_distance(points: np.ndarray, hulls: list[ConvexHull], chunk: int = 2000) -> np.ndarray:
    """(hulls, n): the largest face-plane offset of each point per hull (< 0 inside)."""
    eq = np.vstack([h.equations for h in hulls])
    starts = np.cumsum([0] + [len(h.equations) for h in hulls[:-1]])
    parts = [np.maximum.reduceat(points[i:i + chunk] @ eq[:, :3].T + eq[:, 3], starts, axis=1)
             for i in range(0, len(points), chunk)]
    return np.vstack(parts).T


def test_public_names_exist() -> None:
    for name in mjcf.__all__:
        assert hasattr(mjcf, name), name


# --- qpos conversion -------------------------------------------------------------------

def test_quaternion_reproduces_rotation_from_axis() -> None:
    rng = np.random.default_rng(3)
    axes = np.vstack([sample_axes(rng, 200), np.eye(3), -np.eye(3), [[1e-13, 0, 1], [0, 1e-9, -1]]])
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    states = np.column_stack([rng.uniform(-300, 300, (len(axes), 3)), axes])
    qpos = poses_to_qpos(states)
    assert qpos.shape == (len(axes), 7)
    np.testing.assert_allclose(np.linalg.norm(qpos[:, 3:], axis=1), 1.0, atol=1e-12)
    assert np.all(qpos[:, 3] >= 0.0)
    np.testing.assert_allclose(qpos[:, :3], states[:, :3] * 1e-3, rtol=1e-15)
    for q, u in zip(qpos, axes, strict=True):
        mat = np.empty(9)
        mujoco.mju_quat2Mat(mat, q[3:])
        np.testing.assert_allclose(mat.reshape(3, 3), rotation_from_axis(u), atol=1e-12)


def test_pose_to_qpos_single_and_errors() -> None:
    q = to_axis_form(LIFTED)
    np.testing.assert_allclose(pose_to_qpos(q), [0.08, 0.0, 0.2375, math.sqrt(0.5), 0.0, math.sqrt(0.5), 0.0],
                               atol=1e-15)
    np.testing.assert_array_equal(pose_to_qpos(q), poses_to_qpos(q[None])[0])
    with pytest.raises(ValueError, match="axis-form"):
        pose_to_qpos(LIFTED)
    with pytest.raises(ValueError, match="axis-form"):
        poses_to_qpos(q)


# --- the committed folder --------------------------------------------------------------

def test_committed_folder_is_what_the_generator_writes(generated: Path) -> None:
    def listing(folder: Path) -> set[str]:
        return {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}

    committed, fresh = listing(COMMITTED) - {"thumbnail.png"}, listing(generated)
    assert committed == fresh, f"stale or missing files: {sorted(committed ^ fresh)}; run 'uv run treemission export'"
    changed = [rel for rel in sorted(fresh) if (COMMITTED / rel).read_bytes() != (generated / rel).read_bytes()]
    assert not changed, f"models/sm465 is out of date ({changed[:5]}); run 'uv run treemission export'"
    image = iio.imread(COMMITTED / "thumbnail.png")
    assert image.shape == (480, 640, 3)


def test_folder_layout_is_menagerie_style(generated: Path) -> None:
    text = (generated / "sm465.xml").read_text()
    root = ET.fromstring(text)
    order = [child.tag for child in root if child.tag in ("compiler", "default", "asset", "worldbody", "keyframe")]
    assert order == ["compiler", "default", "asset", "worldbody", "keyframe"]
    assert root.find("compiler").get("meshdir") == "assets"
    assert [d.get("class") for d in root.find("default")] == ["visual", "collision"]
    glob = root.find("visual/global")
    assert (glob.get("offwidth"), glob.get("offheight")) == ("1920", "1080")
    indents = {len(line) - len(line.lstrip(" ")) for line in text.splitlines() if line.strip()}
    assert all(i % 2 == 0 for i in indents)
    assert not re.search(r"\de-\d", text), "rounding noise (tiny exponents) in the written XML"
    scene = ET.fromstring((generated / "scene.xml").read_text())
    assert scene.find("include").get("file") == "sm465.xml"
    assert {c.get("name") for c in scene.iter("camera")} == {"overview", "side"}
    meshes = {m.get("file") for m in root.iter("mesh")}
    assert meshes == {p.name for p in (generated / "assets").iterdir()}
    assert "uv run treemission export" in (generated / "README.md").read_text()


def test_scene_loads_from_any_directory_without_output(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                      capfd: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    loaded = mujoco.MjModel.from_xml_path(str(COMMITTED / "scene.xml"))
    out, err = capfd.readouterr()
    assert (out, err) == ("", "")
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert loaded.ngeom == 1 + 274 + 7 + 12  # floor, case, countershaft, mainshaft


def test_in_memory_model_equals_the_folder(model: mujoco.MjModel) -> None:
    loaded = mujoco.MjModel.from_xml_path(str(COMMITTED / "scene.xml"))
    for field in ("geom_type", "geom_pos", "geom_quat", "geom_size", "geom_contype", "geom_conaffinity",
                  "geom_group", "geom_margin", "mesh_vert", "mesh_face", "body_pos", "body_quat",
                  "body_mass", "body_inertia", "body_ipos", "key_qpos", "cam_pos", "cam_quat"):
        np.testing.assert_array_equal(getattr(model, field), getattr(loaded, field), err_msg=field)


# --- bodies, classes, keyframes --------------------------------------------------------

def test_bodies_and_mainshaft_inertia(model: mujoco.MjModel, transmission: Transmission) -> None:
    for static in ("case", "countershaft"):
        body = model.body(static)
        assert body.jntnum[0] == 0 and model.body_weldid[body.id] == 0 and body.parentid[0] == 0
    shaft = model.body("mainshaft")
    joint = model.joint(FREE_JOINT)
    assert joint.type[0] == mujoco.mjtJoint.mjJNT_FREE and joint.bodyid[0] == shaft.id
    assert model.nq == 7 and model.body_mocapid[shaft.id] == -1
    detailed = transmission.mainshaft_detailed
    assert shaft.mass[0] == pytest.approx(detailed.volume * 1e-9 * STEEL_DENSITY, rel=1e-6)
    com = detailed.center_mass * 1e-3
    np.testing.assert_allclose(shaft.ipos, [0.0, 0.0, com[2]], atol=1e-6)
    moments = detailed.moment_inertia * 1e-15 * STEEL_DENSITY  # mm^5 * kg/m^3 -> kg m^2
    np.testing.assert_allclose(shaft.inertia, [moments[0, 0], moments[1, 1], moments[2, 2]], rtol=1e-5)


def test_geom_classes(model: mujoco.MjModel) -> None:
    visual = [g for g in range(model.ngeom) if model.geom_group[g] == VISUAL_GROUP]
    collision = [g for g in range(model.ngeom) if model.geom_group[g] == COLLISION_GROUP]
    assert len(visual) == 3 and len(collision) == 273 + 6 + 11
    assert all(model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0 for g in visual)
    assert all(model.geom_contype[g] and model.geom_conaffinity[g] for g in collision)
    assert all(model.geom_margin[g] == 0.0 and model.geom_gap[g] == 0.0 for g in collision)
    convex = {int(mujoco.mjtGeom.mjGEOM_BOX), int(mujoco.mjtGeom.mjGEOM_MESH)}
    assert all(model.geom_type[g] in convex for g in collision)
    assert model.mat_rgba[model.material("case").id][3] == pytest.approx(0.3)
    for name in ("mainshaft_gear_1st", "countershaft_counter_3rd", "case_end_px_main_07", "case_base",
                 "mainshaft_visual", "countershaft_visual", "case_visual"):
        model.geom(name)  # KeyError if missing


def test_collision_meshes_are_convex(model: mujoco.MjModel) -> None:
    for g in range(model.ngeom):
        if model.geom_group[g] != COLLISION_GROUP or model.geom_type[g] != mujoco.mjtGeom.mjGEOM_MESH:
            continue
        mesh = model.geom_dataid[g]
        adr, num = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
        tri = trimesh.Trimesh(_body_points(model, g), model.mesh_face[adr:adr + num], process=False)
        assert tri.volume == pytest.approx(tri.convex_hull.volume, rel=1e-9), model.geom(g).name


def test_keyframes(model: mujoco.MjModel) -> None:
    np.testing.assert_allclose(model.key(KEY_ASSEMBLED).qpos, pose_to_qpos(to_axis_form(LIFTED)), atol=1e-6)
    np.testing.assert_allclose(model.key(KEY_REMOVED).qpos, pose_to_qpos(to_axis_form(GOAL)), atol=1e-6)
    np.testing.assert_allclose(model.qpos0, model.key(KEY_ASSEMBLED).qpos, atol=1e-6)


# --- collision geometry against the planning geometry -----------------------------------

def test_case_pieces_cover_the_case_exactly(model: mujoco.MjModel, transmission: Transmission) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    hulls = [ConvexHull(_world_points(model, data, g)) for g in _geom_ids(model, "case", COLLISION_GROUP)]
    case_volume = transmission.case.volume * 1e-9
    assert sum(h.volume for h in hulls) == pytest.approx(case_volume, rel=1e-6)
    rng = np.random.default_rng(7)
    lo, hi = transmission.case.bounds * 1e-3
    uniform = rng.uniform(lo - 0.005, hi + 0.005, (5000, 3))
    # Points crowded around the four bearing holes, where the fans meet the hole polygons.
    n = 5000
    ang, rad = rng.uniform(0, 2 * np.pi, n), rng.uniform(0.036, 0.044, n)
    hole_z = rng.choice(mm_to_m(transmission.spec.case.bearing_centres_z), n)
    hole_x = rng.choice([-0.1525, 0.1525], n) + rng.uniform(-0.0125, 0.0125, n)
    rings = np.column_stack([hole_x, rad * np.cos(ang), hole_z + rad * np.sin(ang)])
    points = np.vstack([uniform, rings])
    signed = _max_plane_distance(points, hulls)
    clear = np.all(np.abs(signed) > 1e-7, axis=0)  # skip points within 0.1 um of a face
    points, inside_count = points[clear], np.sum(signed[:, clear] < 0, axis=0)
    winding = _winding_number(transmission.case, points * 1e3)
    assert np.all((np.abs(winding) < 1e-6) | (np.abs(winding - 1) < 1e-6))
    in_case = winding > 0.5
    assert in_case.sum() > 2000 and (~in_case).sum() > 2000
    assert np.all(inside_count[in_case] == 1)
    assert np.all(inside_count[~in_case] == 0)


@pytest.mark.parametrize("shaft", ["mainshaft", "countershaft"])
def test_shaft_collision_geoms_are_the_planning_mesh(model: mujoco.MjModel, transmission: Transmission,
                                                     shaft: str) -> None:
    pieces = [mf.Manifold.hull_points(_body_points(model, g) * 1e3)
              for g in _geom_ids(model, shaft, COLLISION_GROUP)]
    union = mf.Manifold.batch_boolean(pieces, mf.OpType.Add)
    mesh = getattr(transmission, shaft)
    planning = mf.Manifold(mf.Mesh(vert_properties=np.asarray(mesh.vertices, dtype=np.float32),
                                   tri_verts=np.asarray(mesh.faces, dtype=np.uint32)))
    assert union.volume() == pytest.approx(mesh.volume, rel=1e-6)
    assert (union - planning).volume() < 1e-6 * mesh.volume
    assert (planning - union).volume() < 1e-6 * mesh.volume


# --- simulation --------------------------------------------------------------------------

def test_static_geoms_never_collide_with_each_other(model: mujoco.MjModel) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(KEY_REMOVED).id)
    mujoco.mj_forward(model, data)
    assert data.ncon == 0  # although the floor touches the base plate's bottom face
    spec = build_spec()
    spec.body("countershaft").pos = [0.0, 0.0, 0.0]  # sunk into the base plate
    spec.body("mainshaft").pos = [0.0, 0.0, 0.5]
    sunk = spec.compile()
    sunk_data = mujoco.MjData(sunk)
    mujoco.mj_forward(sunk, sunk_data)
    assert sunk_data.ncon == 0


@pytest.mark.parametrize("start", ["removed", "dropped"])
def test_mainshaft_simulates_under_gravity(model: mujoco.MjModel, start: str) -> None:
    data = mujoco.MjData(model)
    if start == "removed":
        mujoco.mj_resetDataKeyframe(model, data, model.key(KEY_REMOVED).id)
    else:  # tilted above the case, falls onto the walls and the countershaft
        data.qpos[:] = pose_to_qpos(to_axis_form((20.0, 10.0, 420.0, 1.2, 0.4)))
    z0 = data.qpos[2]
    while data.time < 1.0:
        mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
    assert data.qpos[2] < z0 - 0.05  # it fell
    assert data.qpos[2] > 0.0  # and did not fall through the case
    assert [w.number for w in data.warning] == [0] * len(data.warning)


# --- export ------------------------------------------------------------------------------

def test_export_replaces_only_model_folders(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    foreign = tmp_path / "notes"
    foreign.mkdir()
    (foreign / "todo.txt").write_text("keep me")
    with pytest.raises(InputError, match=r"holds files an export does not write \(todo.txt\)"):
        export_model(foreign, thumbnail=False)
    assert (foreign / "todo.txt").read_text() == "keep me"

    out = tmp_path / "model"
    files = export_model(out, thumbnail=False)
    assert files == sorted(files) and all(f.is_file() for f in files)
    assert {f.name for f in files} >= {"sm465.xml", "scene.xml", "README.md", "mainshaft_gear_1st.stl"}
    assert {stat.S_IMODE(f.stat().st_mode) for f in files} == {0o644}
    (out / "assets" / "renamed_part.stl").write_bytes(b"an older export's mesh")

    def broken(*_args: object) -> Path:
        raise RuntimeError("renderer died")

    monkeypatch.setattr(export_module, "render_thumbnail", broken)
    with pytest.raises(RuntimeError, match="renderer died"):
        export_model(out, thumbnail=True)
    assert (out / "assets" / "renamed_part.stl").exists()  # a failed export leaves the old folder alone
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model", "notes"]  # no staging left over
    monkeypatch.undo()
    export_model(out, thumbnail=False)  # a previous export (its meshes included) is replaced whole
    assert not (out / "assets" / "renamed_part.stl").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model", "notes"]


def test_export_never_deletes_a_file_it_did_not_write(tmp_path: Path) -> None:
    """A model folder that also holds a user's files is refused, naming them (it was
    replaced whole, and important.txt lost)."""
    out = tmp_path / "model"
    export_model(out, thumbnail=False)
    (out / "important.txt").write_text("mine")
    (out / "assets" / "notes.md").write_text("mine too")
    (out / "drafts").mkdir()
    assert foreign_entries(out) == ["assets/notes.md", "drafts/", "important.txt"]
    before = sorted(p.relative_to(out) for p in out.rglob("*"))
    with pytest.raises(InputError, match=r"holds files an export does not write \(assets/notes.md, drafts/, "
                                         r"important.txt\)") as info:
        export_model(out, thumbnail=False)
    assert "\n" not in str(info.value) and info.value.exit_code == 2
    assert sorted(p.relative_to(out) for p in out.rglob("*")) == before
    assert (out / "important.txt").read_text() == "mine"


def test_export_checks_its_folder_before_any_work(tmp_path: Path) -> None:
    (tmp_path / "f").write_text("x")
    for bad, message in ((tmp_path / "f", "is a file, not a folder"),
                         (tmp_path / "f" / "m", "is a file"),
                         (Path("/proc/foo"), "nothing can be written in /proc")):
        with pytest.raises(InputError, match=message):
            check_export_folder(bad)
    assert check_export_folder(tmp_path / "new" / "m") == tmp_path / "new" / "m"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f"]


def test_export_renders_a_thumbnail(tmp_path: Path) -> None:
    files = export_model(tmp_path / "sm465", thumbnail=True)
    thumb = tmp_path / "sm465" / "thumbnail.png"
    assert thumb in files
    image = iio.imread(thumb)
    assert image.shape == (480, 640, 3)
    assert image.reshape(-1, 3).std(axis=0).min() > 10  # a picture, not a blank frame
