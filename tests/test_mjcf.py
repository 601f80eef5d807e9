"""The MJCF model of any assembly: layout, units, collision geometry against the planning
geometry, the committed SM-465 folder against the generator, loading and simulating in
real MuJoCo, and a small imported-style assembly whose static part CoACD decomposes."""

from __future__ import annotations

import dataclasses
import math
import re
import stat
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import imageio.v3 as iio
import manifold3d as mf
import mujoco
import numpy as np
import pytest
import trimesh
from scipy.spatial import ConvexHull

import treemission.sim.mjcf as mjcf
from treemission.assemblies.sm465.geometry import Transmission
from treemission.errors import InputError
from treemission.geometry import pieces as decompose_module
from treemission.geometry.pieces import (
    BOUND_FRACTION,
    THRESHOLD,
    decompose,
    decomposition_error,
    error_bound,
    is_convex,
    proven,
)
from treemission.model.assembly import (
    Assembly,
    Box,
    ConvexPiece,
    Decomposition,
    Floor,
    MassProperties,
    MovingPart,
    OutsideBox,
    Placement,
    StaticPart,
)
from treemission.sim.mjcf import (
    COLLISION_GROUP,
    VISUAL_GROUP,
    build_model,
    build_spec,
    default_keyframes,
    export_model,
    free_joint_name,
)
from treemission.sim.mjcf import export as export_module
from treemission.sim.mjcf.export import check_export_folder, foreign_entries
from treemission.spaces import MotionSpace
from treemission.units import STEEL_DENSITY, mm_to_m

COMMITTED = Path(__file__).parents[1] / "models" / "sm465"
LIFTED = (80.0, 0.0, 250.0, math.pi / 2, 0.0)
GOAL = (0.0, 0.0, 512.5, 0.0, 0.0)


@pytest.fixture(scope="module")
def transmission() -> Transmission:
    return Transmission()


@pytest.fixture(scope="module")
def keys(sm465: Assembly) -> dict[str, Placement]:
    return {"start": sm465.start, "goal": sm465.goal}  # type: ignore[dict-item]


@pytest.fixture(scope="module")
def model(sm465: Assembly) -> mujoco.MjModel:
    return build_model(sm465)


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory, sm465: Assembly, keys: dict[str, Placement]) -> Path:
    out = tmp_path_factory.mktemp("export") / "sm465"
    export_model(out, sm465, keys, thumbnail=False)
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
    """Vertices (m) of a box or mesh geom in its body frame."""
    if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX:
        local = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T * model.geom_size[g]
    else:
        mesh = model.geom_dataid[g]
        adr, num = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        local = model.mesh_vert[adr:adr + num].astype(np.float64)
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, model.geom_quat[g])
    return model.geom_pos[g] + local @ rot.reshape(3, 3).T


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


def _manifold(mesh: trimesh.Trimesh) -> mf.Manifold:
    return mf.Manifold(mf.Mesh(vert_properties=np.asarray(mesh.vertices, dtype=np.float32),
                               tri_verts=np.asarray(mesh.faces, dtype=np.uint32)))


def _trimesh(solid: mf.Manifold) -> trimesh.Trimesh:
    mesh = solid.to_mesh64()
    return trimesh.Trimesh(np.asarray(mesh.vert_properties)[:, :3], np.asarray(mesh.tri_verts), process=False)


def _assert_collision_meshes_convex(model: mujoco.MjModel) -> None:
    for g in range(model.ngeom):
        if model.geom_group[g] != COLLISION_GROUP or model.geom_type[g] != mujoco.mjtGeom.mjGEOM_MESH:
            continue
        mesh = model.geom_dataid[g]
        adr, num = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
        tri = trimesh.Trimesh(_body_points(model, g), model.mesh_face[adr:adr + num], process=False)
        assert tri.volume == pytest.approx(tri.convex_hull.volume, rel=1e-9), model.geom(g).name


def test_public_names_exist() -> None:
    for name in mjcf.__all__:
        assert hasattr(mjcf, name), name


def test_importing_the_mesh_helpers_does_not_import_mujoco() -> None:
    import subprocess
    import sys

    code = "import sys, treemission.sim.mjcf.meshes, treemission.sim.mjcf; print('mujoco' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


# --- the committed folder --------------------------------------------------------------

def test_committed_folder_is_what_the_generator_writes(generated: Path) -> None:
    def listing(folder: Path) -> set[str]:
        return {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}

    committed, fresh = listing(COMMITTED) - {"sm465.png"}, listing(generated)
    assert committed == fresh, f"stale or missing files: {sorted(committed ^ fresh)}; run 'uv run treemission export'"
    changed = [rel for rel in sorted(fresh) if (COMMITTED / rel).read_bytes() != (generated / rel).read_bytes()]
    assert not changed, f"models/sm465 is out of date ({changed[:5]}); run 'uv run treemission export'"
    image = iio.imread(COMMITTED / "sm465.png")
    assert image.shape == (480, 640, 3)


def test_folder_layout_is_menagerie_style(generated: Path) -> None:
    text = (generated / "sm465.xml").read_text()
    root = ET.fromstring(text)
    assert root.get("model") == "sm465"
    order = [child.tag for child in root if child.tag in ("compiler", "default", "asset", "worldbody", "keyframe")]
    assert order == ["compiler", "default", "asset", "worldbody", "keyframe"]
    assert root.find("compiler").get("meshdir") is None  # paths name assets/: they resolve when included
    assert [d.get("class") for d in root.find("default")] == ["sm465"]
    assert [d.get("class") for d in root.find("default/default")] == ["sm465_visual", "sm465_collision"]
    assert root.find("size") is None  # no <size nkey>: it warns on every attach
    glob = root.find("visual/global")
    assert (glob.get("offwidth"), glob.get("offheight")) == ("1920", "1080")
    indents = {len(line) - len(line.lstrip(" ")) for line in text.splitlines() if line.strip()}
    assert all(i % 2 == 0 for i in indents)
    assert not re.search(r"\de-\d", text), "rounding noise (tiny exponents) in the written XML"
    scene = ET.fromstring((generated / "scene.xml").read_text())
    assert scene.find("include").get("file") == "sm465.xml"
    assert {c.get("name") for c in scene.iter("camera")} == {"overview", "side"}
    meshes = {m.get("file") for m in root.iter("mesh")}
    mjx_meshes = {m.get("file") for m in ET.parse(generated / "sm465_mjx.xml").getroot().iter("mesh")}
    assert meshes | mjx_meshes == {f"assets/{p.name}" for p in (generated / "assets").iterdir()}
    readme = (generated / "README.md").read_text()
    assert "uv run treemission export" in readme
    assert "Decomposition error: 0 mm" in readme


def test_scene_loads_from_any_directory_without_output(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                      capfd: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    loaded = mujoco.MjModel.from_xml_path(str(COMMITTED / "scene.xml"))
    out, err = capfd.readouterr()
    assert (out, err) == ("", "")
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert loaded.ngeom == 1 + 84 + 7 + 12  # floor, case, countershaft, mainshaft


def test_in_memory_model_equals_the_folder(model: mujoco.MjModel) -> None:
    loaded = mujoco.MjModel.from_xml_path(str(COMMITTED / "scene.xml"))
    for field in ("geom_type", "geom_pos", "geom_quat", "geom_size", "geom_contype", "geom_conaffinity",
                  "geom_group", "geom_margin", "mesh_vert", "mesh_face", "body_pos", "body_quat",
                  "body_mass", "body_inertia", "body_ipos", "key_qpos", "cam_pos", "cam_quat"):
        np.testing.assert_array_equal(getattr(model, field), getattr(loaded, field), err_msg=field)


# --- bodies, classes, keyframes --------------------------------------------------------

def test_bodies_and_mainshaft_inertia(model: mujoco.MjModel, sm465: Assembly) -> None:
    for static in ("case", "countershaft"):
        body = model.body(static)
        assert body.jntnum[0] == 0 and model.body_weldid[body.id] == 0 and body.parentid[0] == 0
    shaft = model.body("mainshaft")
    joint = model.joint("mainshaft_free")
    assert free_joint_name(sm465) == "mainshaft_free"
    assert joint.type[0] == mujoco.mjtJoint.mjJNT_FREE and joint.bodyid[0] == shaft.id
    assert model.nq == 7 and model.body_mocapid[shaft.id] == -1
    detailed = sm465.moving.visual
    assert shaft.mass[0] == pytest.approx(detailed.volume * 1e-9 * STEEL_DENSITY, rel=1e-6)
    com = detailed.center_mass * 1e-3
    np.testing.assert_allclose(shaft.ipos, [0.0, 0.0, com[2]], atol=1e-6)
    moments = detailed.moment_inertia * 1e-15 * STEEL_DENSITY  # mm^5 * kg/m^3 -> kg m^2
    np.testing.assert_allclose(shaft.inertia, [moments[0, 0], moments[1, 1], moments[2, 2]], rtol=1e-5)


def test_static_bodies_sit_at_their_placements(model: mujoco.MjModel, sm465: Assembly) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    for part in sm465.static:
        body = model.body(part.name).id
        np.testing.assert_allclose(data.xpos[body], mm_to_m(part.placement.position), atol=1e-9)
        np.testing.assert_allclose(data.xmat[body].reshape(3, 3), part.placement.rotation(), atol=1e-6)


def test_geom_classes(model: mujoco.MjModel) -> None:
    visual = [g for g in range(model.ngeom) if model.geom_group[g] == VISUAL_GROUP]
    collision = [g for g in range(model.ngeom) if model.geom_group[g] == COLLISION_GROUP]
    assert len(visual) == 3 and len(collision) == 83 + 6 + 11
    assert all(model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0 for g in visual)
    assert all(model.geom_contype[g] and model.geom_conaffinity[g] for g in collision)
    assert all(model.geom_margin[g] == 0.0 and model.geom_gap[g] == 0.0 for g in collision)
    convex = {int(mujoco.mjtGeom.mjGEOM_BOX), int(mujoco.mjtGeom.mjGEOM_MESH)}
    assert all(model.geom_type[g] in convex for g in collision)
    assert model.mat_rgba[model.material("case").id][3] == pytest.approx(0.3)
    for name in ("mainshaft_gear_1st", "countershaft_counter_3rd", "case_end_px_main_07", "case_base",
                 "mainshaft_visual", "countershaft_visual", "case_visual"):
        model.geom(name)  # KeyError if missing
    assert model.geom("floor").type[0] == mujoco.mjtGeom.mjGEOM_PLANE
    assert model.geom("floor").pos[2] == pytest.approx(0.0)


def test_collision_meshes_are_convex(model: mujoco.MjModel) -> None:
    _assert_collision_meshes_convex(model)


def test_keyframes(model: mujoco.MjModel, sm465: Assembly, sm465_space: MotionSpace) -> None:
    """The keyframes are the start and goal, and MuJoCo's qpos turns the part as the
    planner's state space does."""
    assert [model.key(k).name for k in range(model.nkey)] == ["sm465_start", "sm465_goal"]
    states = sm465_space.from_poses(np.array([LIFTED, GOAL]))
    for key, state, quat in zip(("start", "goal"), states, sm465_space.quaternions(states), strict=True):
        qpos = model.key(f"sm465_{key}").qpos
        np.testing.assert_allclose(qpos[:3], state[:3] * 1e-3, atol=1e-12)
        np.testing.assert_allclose(qpos[3:], quat, atol=1e-6)
        mat = np.empty(9)
        mujoco.mju_quat2Mat(mat, qpos[3:])
        np.testing.assert_allclose(mat.reshape(3, 3), sm465_space.rotation(state), atol=1e-6)
    np.testing.assert_allclose(model.qpos0, model.key("sm465_start").qpos, atol=1e-6)
    assert set(default_keyframes(sm465)) == {"start", "goal"}
    outside = dataclasses.replace(sm465, goal=OutsideBox(Box((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))))
    assert list(default_keyframes(outside)) == ["start"]


def test_keyframes_must_be_placements(sm465: Assembly) -> None:
    with pytest.raises(InputError, match="keyframe 'goal' must be a placement"):
        build_spec(sm465, {"goal": OutsideBox(Box((0.0, 0.0, 0.0), (1.0, 1.0, 1.0)))})  # type: ignore[dict-item]
    with pytest.raises(InputError, match="cannot name"):
        build_spec(sm465, {"lifted start": sm465.start})


# --- collision geometry against the planning geometry -----------------------------------

def test_case_pieces_cover_the_case_exactly(model: mujoco.MjModel, transmission: Transmission) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    hulls = [ConvexHull(_world_points(model, data, g)) for g in _geom_ids(model, "case", COLLISION_GROUP)]
    case_volume = transmission.case.volume * 1e-9
    assert sum(h.volume for h in hulls) >= case_volume * (1 - 1e-6)  # boxes overlap
    rng = np.random.default_rng(7)
    lo, hi = transmission.case.bounds * 1e-3
    uniform = rng.uniform(lo - 0.005, hi + 0.005, (5000, 3))
    # Points crowded around the four bearing holes, where the ring boxes meet the hole polygons.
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
    assert np.all(inside_count[in_case] >= 1)
    assert np.all(inside_count[~in_case] == 0)


@pytest.mark.parametrize("shaft", ["mainshaft", "countershaft"])
def test_shaft_collision_geoms_are_the_planning_mesh(model: mujoco.MjModel, sm465: Assembly, shaft: str) -> None:
    pieces = [mf.Manifold.hull_points(_body_points(model, g) * 1e3)
              for g in _geom_ids(model, shaft, COLLISION_GROUP)]
    union = mf.Manifold.batch_boolean(pieces, mf.OpType.Add)
    part = sm465.moving if shaft == sm465.moving.name else next(p for p in sm465.static if p.name == shaft)
    mesh = part.collision
    planning = _manifold(mesh)
    assert union.volume() == pytest.approx(mesh.volume, rel=1e-6)
    assert (union - planning).volume() < 1e-6 * mesh.volume
    assert (planning - union).volume() < 1e-6 * mesh.volume


def test_sm465_pieces_are_exact(sm465: Assembly) -> None:
    assert decomposition_error(sm465) == 0.0
    assert all(p.pieces is not None and p.pieces.exact for p in (*sm465.static, sm465.moving))


# --- simulation --------------------------------------------------------------------------

def test_static_geoms_never_collide_with_each_other(model: mujoco.MjModel, sm465: Assembly,
                                                    keys: dict[str, Placement]) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("sm465_goal").id)
    mujoco.mj_forward(model, data)
    assert data.ncon == 0  # although the floor touches the base plate's bottom face
    spec = build_spec(sm465, keys)
    spec.body("countershaft").pos = [0.0, 0.0, 0.0125]  # sunk into the base plate
    spec.body("mainshaft").pos = [0.0, 0.0, 0.5125]
    sunk = spec.compile()
    sunk_data = mujoco.MjData(sunk)
    mujoco.mj_forward(sunk, sunk_data)
    assert sunk_data.ncon == 0


@pytest.mark.parametrize("start", ["goal", "dropped"])
def test_mainshaft_simulates_under_gravity(model: mujoco.MjModel, sm465_space: MotionSpace, start: str) -> None:
    data = mujoco.MjData(model)
    if start == "goal":
        mujoco.mj_resetDataKeyframe(model, data, model.key("sm465_goal").id)
    else:  # tilted above the case, falls onto the walls and the countershaft
        state = sm465_space.from_poses(np.array([(20.0, 10.0, 432.5, 1.2, 0.4)]))
        data.qpos[:] = np.concatenate([state[0, :3] * 1e-3, sm465_space.quaternions(state)[0]])
    z0 = data.qpos[2]
    while data.time < 1.0:
        mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
    assert data.qpos[2] < z0 - 0.05  # it fell
    assert data.qpos[2] > 0.0125  # and did not fall through the case
    assert [w.number for w in data.warning] == [0] * len(data.warning)


# --- export ------------------------------------------------------------------------------

def test_export_replaces_only_model_folders(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, sm465: Assembly,
                                            keys: dict[str, Placement]) -> None:
    foreign = tmp_path / "notes"
    foreign.mkdir()
    (foreign / "todo.txt").write_text("keep me")
    with pytest.raises(InputError, match=r"holds files an export does not write \(todo.txt\)"):
        export_model(foreign, sm465, keys, thumbnail=False)
    assert (foreign / "todo.txt").read_text() == "keep me"

    out = tmp_path / "model"
    files = export_model(out, sm465, keys, thumbnail=False)
    assert files == sorted(files) and all(f.is_file() for f in files)
    assert {f.name for f in files} >= {"sm465.xml", "scene.xml", "sm465_mjx.xml", "scene_mjx.xml", "README.md",
                                       "LICENSE", "CHANGELOG.md", "mainshaft_gear_1st.stl"}
    assert {stat.S_IMODE(f.stat().st_mode) for f in files} == {0o644}
    (out / "assets" / "renamed_part.stl").write_bytes(b"an older export's mesh")

    def broken(*_args: object) -> Path:
        raise RuntimeError("renderer died")

    monkeypatch.setattr(export_module, "render_thumbnail", broken)
    with pytest.raises(RuntimeError, match="renderer died"):
        export_model(out, sm465, keys, thumbnail=True)
    assert (out / "assets" / "renamed_part.stl").exists()  # a failed export leaves the old folder alone
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model", "notes"]  # no staging left over
    monkeypatch.undo()
    export_model(out, sm465, keys, thumbnail=False)  # a previous export (its meshes included) is replaced whole
    assert not (out / "assets" / "renamed_part.stl").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model", "notes"]


def test_export_never_deletes_a_file_it_did_not_write(tmp_path: Path, sm465: Assembly,
                                                      keys: dict[str, Placement]) -> None:
    """A model folder that also holds a user's files is refused, naming them (it was
    replaced whole, and important.txt lost)."""
    out = tmp_path / "model"
    export_model(out, sm465, keys, thumbnail=False)
    (out / "important.txt").write_text("mine")
    (out / "assets" / "notes.md").write_text("mine too")
    (out / "drafts").mkdir()
    (out / "other.xml").write_text("<mujoco/>")  # not the model file the scene includes
    assert foreign_entries(out) == ["assets/notes.md", "drafts/", "important.txt", "other.xml"]
    before = sorted(p.relative_to(out) for p in out.rglob("*"))
    with pytest.raises(InputError, match=r"holds files an export does not write \(assets/notes.md, drafts/, "
                                         r"important.txt, other.xml\)") as info:
        export_model(out, sm465, keys, thumbnail=False)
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


def test_export_renders_a_thumbnail(tmp_path: Path, sm465: Assembly, keys: dict[str, Placement]) -> None:
    files = export_model(tmp_path / "sm465", sm465, keys, thumbnail=True)
    thumb = tmp_path / "sm465" / "sm465.png"
    assert thumb in files
    image = iio.imread(thumb)
    assert image.shape == (480, 640, 3)
    assert image.reshape(-1, 3).std(axis=0).min() > 10  # a picture, not a blank frame


# --- decomposition -----------------------------------------------------------------------

BLOCK = (60.0, 60.0, 20.0)
"""mm: the test block, with a 20 mm round hole (32-gon) through it along z."""
HOLE_RADIUS = 10.0


def _block_with_hole() -> trimesh.Trimesh:
    block = mf.Manifold.cube(BLOCK, center=True)
    hole = mf.Manifold.cylinder(BLOCK[2] + 10.0, HOLE_RADIUS, HOLE_RADIUS, 32, center=True)
    return _trimesh(block - hole)


def test_a_convex_mesh_is_its_own_exact_piece() -> None:
    box = trimesh.creation.box((10.0, 20.0, 30.0))
    rod = trimesh.creation.cylinder(radius=4.0, height=40.0, sections=16)
    assert is_convex(box) and is_convex(rod) and not is_convex(_block_with_hole())
    for mesh, is_box in ((box, True), (rod, False)):
        result = decompose(mesh, "part")
        assert result.exact and result.error_mm == 0.0
        assert [(p.name, p.is_box) for p in result.pieces] == [("part_00", is_box)]
        np.testing.assert_array_equal(result.pieces[0].mesh.vertices, mesh.vertices)
    # An open box (two triangles short) is a surface: slabs, with their half thickness as error.
    opened = decompose(trimesh.Trimesh(box.vertices, box.faces[:-2], process=False), "open")
    assert not opened.exact and len(opened.pieces) == 10
    assert opened.error_mm == pytest.approx(1e-4 * float(np.linalg.norm([10.0, 20.0, 30.0])))
    with pytest.raises(InputError, match="no triangle with area"):
        decompose(trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2]], process=False), "flat")


def test_the_error_bound_against_known_distances() -> None:
    """Exact pieces are proved exact (error 0); a single hull that fills the hole strays by
    the hole's apothem (the axis is that far from the wall: the bound is at least that and
    within its refinement tolerance of it); pieces that miss half a block miss it by the
    half's width."""
    slab = trimesh.creation.box(bounds=((-30.0, -30.0, -10.0), (30.0, 30.0, 10.0)))
    halves = (ConvexPiece("a", trimesh.creation.box(bounds=((-30.0, -30.0, -10.0), (0.0, 30.0, 10.0)))),
              ConvexPiece("b", trimesh.creation.box(bounds=((0.0, -30.0, -10.0), (30.0, 30.0, 10.0)))))
    assert proven(slab, halves).exact and proven(slab, halves).error_mm == 0.0
    tolerance = BOUND_FRACTION * float(np.linalg.norm([60.0, 60.0, 20.0]))
    assert 30.0 - 1e-9 <= error_bound(slab, halves[:1]) <= 30.0 + tolerance
    holed = _block_with_hole()
    apothem = HOLE_RADIUS * math.cos(math.pi / 32)
    filled = error_bound(holed, (ConvexPiece("hull", holed.convex_hull),))
    assert apothem - 1e-9 <= filled <= apothem + tolerance


@pytest.fixture(scope="module")
def holed() -> Assembly:
    """An imported-style problem: a 60 x 60 x 20 mm block with a 20 mm hole, given without
    convex pieces (so CoACD splits it), a 6 mm rod (convex: its own piece) to take out of
    the hole, no cameras (the scene makes one) and a goal region."""
    block = _block_with_hole()
    rod = trimesh.creation.cylinder(radius=3.0, height=40.0, sections=24)
    mass = 7850.0 * rod.volume * 1e-9
    inertia = tuple(float(v) for v in np.diag(rod.moment_inertia) * 7850.0 * 1e-15)
    return Assembly(
        name="holed_block",
        static=(StaticPart("block", block, placement=Placement((0.0, 0.0, 10.0)), rgba=(0.3, 0.5, 0.9, 0.5)),),
        moving=MovingPart("rod", rod, MassProperties(mass, (0.0, 0.0, 0.0), inertia), axis=(0.0, 0.0, 1.0)),
        start=Placement((0.0, 0.0, 25.0)),
        goal=OutsideBox(Box((-40.0, -40.0, -1.0), (40.0, 40.0, 45.0))),
        volume=Box((-80.0, -80.0, 0.0), (80.0, 80.0, 120.0)),
        floor=Floor(0.0),
        description="A rod in a round hole through a block (a test problem).",
    )


@pytest.fixture(scope="module")
def holed_pieces(holed: Assembly) -> tuple[Decomposition, float]:
    """CoACD's decomposition of the block, and the seconds it took (pieces and error)."""
    t0 = time.perf_counter()
    result = decompose(holed.static[0].collision, "block")
    return result, time.perf_counter() - t0


def test_coacd_decomposes_an_imported_part(holed: Assembly, holed_pieces: tuple[Decomposition, float]) -> None:
    """CoACD stops splitting when each piece is within its concavity threshold of its
    hull, measured on the mesh scaled to unit size, so the hulls should stray no more
    than about THRESHOLD x the largest extent (0.05 x 60 mm = 3 mm); the measured error
    must be above 0 (hulls of pieces of a round hole bridge the 32-gon's chords) and
    within that."""
    result, seconds = holed_pieces
    block = holed.static[0].collision
    assert not result.exact and len(result.pieces) >= 4
    assert 0.0 < result.error_mm < THRESHOLD * max(BLOCK)
    assert all(is_convex(p.mesh) for p in result.pieces)
    assert all(re.fullmatch(r"block_\d\d", p.name) for p in result.pieces)
    union = mf.Manifold.batch_boolean([_manifold(p.mesh) for p in result.pieces], mf.OpType.Add)
    assert union.volume() == pytest.approx(block.volume, rel=0.05)
    print(f"CoACD: {len(result.pieces)} pieces, error {result.error_mm:.3f} mm, {seconds:.1f} s")


def test_decomposition_is_deterministic(holed: Assembly, holed_pieces: tuple[Decomposition, float],
                                        monkeypatch: pytest.MonkeyPatch) -> None:
    first, _ = holed_pieces
    monkeypatch.setattr(decompose_module, "_cache", type(decompose_module._cache)())
    again = decompose(holed.static[0].collision, "block")
    assert again is not first and again.error_mm == first.error_mm
    assert [p.name for p in again.pieces] == [p.name for p in first.pieces]
    for a, b in zip(again.pieces, first.pieces, strict=True):
        np.testing.assert_array_equal(a.mesh.vertices, b.mesh.vertices)


def test_model_of_an_imported_assembly(holed: Assembly, holed_pieces: tuple[Decomposition, float],
                                       tmp_path: Path) -> None:
    pieces, _ = holed_pieces
    assert decomposition_error(holed) == pieces.error_mm  # the same (cached) decomposition
    keys = default_keyframes(holed)
    assert list(keys) == ["start"]
    files = export_model(tmp_path / "holed", holed, keys, thumbnail=True)
    names = {f.relative_to(tmp_path / "holed").as_posix() for f in files}
    assert {"holed_block.xml", "scene.xml", "README.md", "holed_block.png", "assets/block_visual.stl",
            "assets/rod_visual.stl", "assets/rod_00.stl"} <= names
    assert {f"assets/{p.name}.stl" for p in pieces.pieces} <= names
    model = mujoco.MjModel.from_xml_path(str(tmp_path / "holed" / "scene.xml"))
    block, rod = model.body("block"), model.body("rod")
    assert block.jntnum[0] == 0 and model.body_weldid[block.id] == 0 and block.parentid[0] == 0
    np.testing.assert_allclose(block.pos, [0.0, 0.0, 0.01])
    joint = model.joint("rod_free")
    assert joint.type[0] == mujoco.mjtJoint.mjJNT_FREE and joint.bodyid[0] == rod.id
    assert rod.mass[0] == pytest.approx(holed.moving.mass.mass, rel=1e-5)
    np.testing.assert_allclose(model.key("holed_block_start").qpos, [0.0, 0.0, 0.025, 1.0, 0.0, 0.0, 0.0])
    assert model.geom("floor").pos[2] == 0.0 and model.camera("overview").id == 0
    assert len(_geom_ids(model, "block", COLLISION_GROUP)) == len(pieces.pieces)
    assert len(_geom_ids(model, "rod", COLLISION_GROUP)) == 1
    assert len(_geom_ids(model, "block", VISUAL_GROUP)) == len(_geom_ids(model, "rod", VISUAL_GROUP)) == 1
    _assert_collision_meshes_convex(model)
    readme = (tmp_path / "holed" / "README.md").read_text()
    assert f"within {pieces.error_mm:.3g} mm" in readme and f"Decomposition error: {pieces.error_mm:.3g} mm" in readme
    assert "A rod in a round hole through a block" in readme
    image = iio.imread(tmp_path / "holed" / "holed_block.png")
    assert image.reshape(-1, 3).std(axis=0).min() > 10
    # In the hole the rod stands free; dropped from above onto the block it comes to rest on it.
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("holed_block_start").id)
    mujoco.mj_forward(model, data)
    assert data.ncon == 0
    data.qpos[:] = [0.02, 0.0, 0.04, math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0]  # lying along y, above the top
    while data.time < 1.0:
        mujoco.mj_step(model, data)
    assert data.qpos[2] == pytest.approx(0.02 + 0.003, abs=5e-4)  # on the top face (z = 20 mm)
    # Without a floor the scene has none; static names may not clash with the floor geom.
    bare = build_model(dataclasses.replace(holed, floor=None))
    assert mujoco.mj_name2id(bare, mujoco.mjtObj.mjOBJ_GEOM, "floor") == -1
