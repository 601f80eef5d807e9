"""The MJX variant's merged collision pieces state an error no smaller than a dense,
independent measurement of it, and its explicit contact pairs carry the collision class's
contact settings (issue 18, items 2 and 3)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest
import trimesh

from treemission.geometry.pieces import decompose, merge_pieces
from treemission.model.assembly import Assembly, ConvexPiece, Decomposition
from treemission.sim.mjcf.spec import CONTACT_SOLREF, build_spec, class_names, model_pieces

FOLDER = Path(__file__).resolve().parents[1] / "models" / "sm465"


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> trimesh.Trimesh:
    return trimesh.creation.box(bounds=np.array([lo, hi], dtype=np.float64))


def _union(meshes: list[trimesh.Trimesh]) -> trimesh.Trimesh:
    solid = trimesh.boolean.union(meshes, engine="manifold")
    assert solid.is_watertight
    return solid


def _boxes(bounds: list[tuple[tuple[float, float, float], tuple[float, float, float]]]) -> Decomposition:
    return Decomposition(tuple(ConvexPiece(f"b{i}", _box(lo, hi), is_box=True) for i, (lo, hi) in enumerate(bounds)),
                         exact=True)


def _dense_overshoot(solid: trimesh.Trimesh, pieces: tuple[ConvexPiece, ...], count: int = 8000,
                     seed: int = 1) -> float:
    """The largest distance (mm) outside ``solid`` of points sampled on the pieces'
    surfaces and in their insides (rejection sampling in each piece's box): an estimate
    from below, independent of the code measured."""
    rng = np.random.default_rng(seed)
    points = []
    for piece in pieces:
        hull = piece.mesh.convex_hull
        surface, _ = trimesh.sample.sample_surface(hull, count, seed=int(rng.integers(1 << 30)))
        lo, hi = hull.bounds
        box = rng.uniform(lo, hi, size=(4 * count, 3))
        inside = np.max(box @ hull.face_normals.T - np.sum(hull.face_normals * hull.triangles[:, 0], axis=1),
                        axis=1) <= 0
        points += [np.asarray(surface), box[inside], np.asarray(hull.vertices)]
    pts = np.vstack(points)
    signed = trimesh.proximity.signed_distance(solid, pts)  # positive inside
    return float(max(0.0, -np.min(signed)))


# (a) adversarial merges: the stated error bounds a dense measurement ----------------------

CASES = {
    # the hull of an L's arms fills the wedge between them; no vertex of it lies off the L
    "L": [((0, 0, 0), (60, 10, 10)), ((0, 0, 0), (10, 22, 10))],
    # the bent rod's case: a 60 x 22 x 10 mm slot bounded by three walls (a U)
    "U": [((0, 0, 0), (60, 4, 10)), ((0, 0, 0), (4, 30, 10)), ((0, 26, 0), (60, 30, 10))],
    # a staircase: successive merges, each of already-merged pieces
    "stairs": [((0, 0, 0), (10, 40, 10)), ((10, 0, 0), (20, 30, 10)), ((20, 0, 0), (30, 20, 10)),
               ((30, 0, 0), (40, 10, 10))],
    # a T: two pieces overlapping, a third touching only one of them
    "T": [((0, 0, 0), (50, 8, 8)), ((21, 0, 0), (29, 40, 8)), ((21, 40, 0), (29, 48, 30))],
}


@pytest.mark.parametrize("tolerance", [1.0, 5.0, 100.0])
@pytest.mark.parametrize("case", sorted(CASES))
def test_a_merges_stated_error_bounds_a_dense_measurement(case: str, tolerance: float) -> None:
    bounds = CASES[case]
    solid = _union([_box(lo, hi) for lo, hi in bounds])
    merged = merge_pieces(solid, _boxes(bounds), tolerance, "m")
    measured = _dense_overshoot(solid, merged.pieces)
    stated = 0.0 if merged.exact else merged.error_mm
    assert stated >= measured - 1e-9, (case, tolerance, len(merged.pieces), stated, measured)
    assert stated <= tolerance  # the promise: merged within the tolerance
    if tolerance == 100.0:
        assert len(merged.pieces) == 1  # one hull, so the adversarial wedge is really there
        assert measured > 0.5


def test_merging_exact_pieces_of_a_box_stays_exact() -> None:
    bounds = [((0, 0, 0), (10, 10, 10)), ((10, 0, 0), (60, 10, 10)), ((0, 10, 0), (60, 20, 10))]
    merged = merge_pieces(_box((0, 0, 0), (60, 20, 10)), _boxes(bounds), 2.0, "m")
    assert len(merged.pieces) == 1 and merged.exact and merged.error_mm == 0.0


def test_merged_error_adds_to_an_inexact_decompositions_own() -> None:
    bounds = CASES["U"]
    solid = _union([_box(lo, hi) for lo, hi in bounds])
    own = decompose(solid, "u")
    merged = merge_pieces(solid, own, 100.0, "m")
    assert len(merged.pieces) < len(own.pieces)
    measured = _dense_overshoot(solid, merged.pieces)
    assert merged.error_mm >= max(measured, 0.0 if own.exact else own.error_mm)


# (b) the MJX pairs carry the collision class's contact settings ---------------------------


def test_b_mjx_pairs_carry_the_collision_classs_solref_and_solimp(sm465: Assembly) -> None:
    model = build_spec(sm465, {}, mjx=True).compile()
    assert model.npair > 0
    collision = [g for g in range(model.ngeom) if model.geom_group[g] == 3]
    solimp = model.geom_solimp[collision[0]]
    for g in collision:
        np.testing.assert_allclose(model.geom_solref[g], CONTACT_SOLREF)
    for p in range(model.npair):
        np.testing.assert_allclose(model.pair_solref[p], CONTACT_SOLREF)
        np.testing.assert_allclose(model.pair_solimp[p], solimp)
        g = model.pair_geom1[p]
        f = model.geom_friction[g]
        np.testing.assert_allclose(model.pair_friction[p], [f[0], f[0], f[1], f[2], f[2]])
        assert model.pair_margin[p] == 0.0 and model.pair_gap[p] == 0.0


def test_b_committed_mjx_scene_pairs_and_floor_pairs_are_of_the_collision_class(sm465: Assembly) -> None:
    model = mujoco.MjModel.from_xml_path(str(FOLDER / "scene_mjx.xml"))
    floor = model.geom("floor").id
    floor_pairs = [p for p in range(model.npair) if floor in (model.pair_geom1[p], model.pair_geom2[p])]
    assert floor_pairs and len(floor_pairs) < model.npair
    for p in range(model.npair):
        np.testing.assert_allclose(model.pair_solref[p], CONTACT_SOLREF)
    collision = class_names(sm465)[2]
    for pair in ET.parse(FOLDER / "scene_mjx.xml").getroot().iter("pair"):
        assert pair.get("class") == collision


# (c) the committed folder states the error its MJX pieces have -------------------------


@pytest.mark.slow  # a dense measurement of every merged piece, about 30 s
def test_c_committed_readme_states_the_mjx_error_and_it_bounds_a_measurement(sm465: Assembly) -> None:
    text = (FOLDER / "README.md").read_text()
    found = re.search(r"largest error ([0-9.]+) mm", text)
    assert found, "the README states the MJX variant's error"
    stated = float(found.group(1))
    parts = [*sm465.static, sm465.moving]
    errors = {p.name: model_pieces(p, True) for p in parts}
    worst = max(0.0 if d.exact else d.error_mm for d in errors.values())
    assert stated == float(f"{worst:.3g}")
    for part in parts:
        pieces = errors[part.name]
        if pieces.exact:
            continue
        measured = _dense_overshoot(part.collision, pieces.pieces, count=1000)
        assert pieces.error_mm >= measured, (part.name, pieces.error_mm, measured)
        assert stated >= measured - 5e-4 * max(1.0, measured)  # README rounds to 3 figures


# the host recipe the README gives -------------------------------------------------------

HOST = '<mujoco><worldbody><geom name="table" type="plane" size="0 0 0.05" pos="0 0 -0.3"/></worldbody></mujoco>'


@pytest.mark.parametrize("mode", ["none", "pairs", "bits"])
def test_the_mjx_variant_collides_with_a_host_as_the_readme_says(sm465: Assembly, mode: str) -> None:
    host = mujoco.MjSpec.from_string(HOST)
    host.attach(mujoco.MjSpec.from_file(str(FOLDER / "sm465_mjx.xml")), prefix="a_", frame=host.worldbody.add_frame())
    collision = host.find_default(f"a_{class_names(sm465)[2]}")
    for geom in host.geoms:
        if mode == "pairs" and geom.name.startswith(f"a_mjx_{sm465.moving.name}_"):
            host.add_pair(name=f"table-{geom.name}", geomname1="table", geomname2=geom.name, default=collision)
        if mode == "bits" and geom.classname.name == collision.name:
            geom.conaffinity = 1
    model = host.compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    data.qpos[2] = -0.3  # the shaft's frame on the table's plane
    mujoco.mj_forward(model, data)
    contacts = data.contact[:data.ncon]
    bodies = {(model.body(model.geom_bodyid[c.geom1]).name, model.body(model.geom_bodyid[c.geom2]).name)
              for c in contacts}
    if mode == "none":
        assert data.ncon == 0  # the defect: attached, it falls through the host's floor
        return
    assert bodies == {("world", f"a_{sm465.moving.name}")}
    if mode == "pairs":
        np.testing.assert_allclose(np.asarray([c.solref for c in contacts]), [CONTACT_SOLREF] * data.ncon)


# (d) pieces that are one shape moved share one mesh, and stay where they were -----------


def test_d_mjx_pieces_of_one_shape_share_a_mesh_and_keep_their_place(sm465: Assembly) -> None:
    """MJX compiles a collision function per pair of distinct meshes: the SM-465's MJX
    variant has mesh pieces that are one shape moved, and they take one mesh, each geom
    still placing every vertex where its own piece has it."""
    model = build_spec(sm465, {}, mjx=True).compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    meshes = [g for g in range(model.ngeom)
              if model.geom_group[g] == 3 and model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    assert len({int(model.geom_dataid[g]) for g in meshes}) < len(meshes)
    for part in [*sm465.static, sm465.moving]:
        body = model.body(part.name).id
        place = part.placement if part is not sm465.moving else sm465.start
        for piece in model_pieces(part, True).pieces:
            if piece.is_box:
                continue
            g = model.geom(piece.name).id
            k = int(model.geom_dataid[g])
            local = model.mesh_vert[model.mesh_vertadr[k]:model.mesh_vertadr[k] + model.mesh_vertnum[k]]
            world = data.geom_xpos[g] + local.astype(np.float64) @ data.geom_xmat[g].reshape(3, 3).T
            hull = piece.mesh.convex_hull
            expected = (np.asarray(hull.vertices) @ place.rotation().T + np.asarray(place.position)) / 1000.0
            assert model.geom_bodyid[g] == body
            np.testing.assert_allclose(np.sort(world, axis=0), np.sort(expected, axis=0), atol=1e-6, err_msg=piece.name)
