"""The six problems of the kinds OMPL.app publishes (problems/window ... problems/maze):
the committed files are what scripts/write_problems.py writes; their meshes hold what
real files hold (several geometries, triangle soups, zero-area triangles, open quads,
overlapping closed boxes, Z-up, no unit); each .cfg reads as OMPL.app reads it and its
TOML file is the same problem; starts, goals and witness paths are free at zero
clearance on scripts/witness.py's dense check; treemission reads each .cfg and its TOML
file as one problem, and a path it plans (seed 1) is free on the same dense check. Each
test takes about a second or less; the slower ones are marked slow."""

from __future__ import annotations

import tomllib
from itertools import combinations
from pathlib import Path

import numpy as np
import pytest
import trimesh
from scripts import witness, write_problems

from treemission.assemblies.ompl_cfg import UP_AXIS_TO_Y_UP, parse_cfg, read_collada, read_ompl_cfg
from treemission.assemblies.source import problem_source
from treemission.assemblies.toml_problem import read_toml_problem
from treemission.geometry import rotations
from treemission.geometry.solids import MeshSolid
from treemission.model.assembly import Assembly, Placement
from treemission.planning import Budget
from treemission.workflow import PlanSettings, load_problem, plan

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = ROOT / "problems"

NAMES = write_problems.NAMES
WALLS = {"window": "wall", "cubicles": "partitions", "twist": "wall"}
"""The problems whose walls are open quads, and the geometry that holds them."""
BOXES = {"house": ("shell", "walls", "furniture"), "maze": ("shell", "blocks")}
"""The problems made of closed boxes, and the geometries that hold them."""


@pytest.fixture(scope="module")
def worlds() -> dict[str, witness.World]:
    return {name: witness.World(PROBLEMS / name / f"{name}.cfg") for name in NAMES}


def _geometries(path: Path) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Per ``<geometry>`` of a COLLADA file: its name, its triangles' position indices
    (m, 3) and its triangles (m, 3, 3), as pycollada reads them."""
    import collada

    doc = collada.Collada(str(path))
    out = []
    for geometry in doc.geometries:
        for prim in geometry.primitives:
            index = np.asarray(prim.vertex_index).reshape(-1, 3)
            out.append((geometry.name, index, np.asarray(prim.vertex)[index]))
    return out


def _area(triangles: np.ndarray) -> np.ndarray:
    return np.linalg.norm(np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0]), axis=1) / 2


def _merged(triangles: np.ndarray) -> trimesh.Trimesh:
    """The triangles of positive area as one mesh, vertices merged by position."""
    keep = triangles[_area(triangles) > 1e-9]
    mesh = trimesh.Trimesh(keep.reshape(-1, 3), np.arange(3 * len(keep)).reshape(-1, 3), process=False)
    mesh.merge_vertices()
    return mesh


def test_the_committed_files_are_what_the_script_writes(tmp_path: Path) -> None:
    write_problems.main([str(tmp_path)])
    for name in NAMES:
        written = sorted(p.name for p in (tmp_path / name).iterdir())
        committed = sorted(p.name for p in (PROBLEMS / name).iterdir())
        assert written == committed, name
        for file in written:
            assert (tmp_path / name / file).read_bytes() == (PROBLEMS / name / file).read_bytes(), f"{name}/{file}"


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("part", ["env", "robot"])
def test_each_mesh_is_a_z_up_soup_of_several_geometries_with_a_zero_area_triangle(name: str, part: str) -> None:
    path = PROBLEMS / name / f"{name}_{part}.dae"
    text = path.read_text(encoding="utf-8")
    assert "<up_axis>Z_UP</up_axis>" in text and "<unit" not in text
    geometries = _geometries(path)
    assert len({g[0] for g in geometries}) >= 2
    for _, index, triangles in geometries:
        assert len(np.unique(index)) == index.size  # no vertex shared by two corners
        assert np.any(_area(triangles) == 0.0)  # a zero-area triangle in each geometry


@pytest.mark.parametrize("name", sorted(WALLS))
def test_the_walls_are_open_quads(name: str) -> None:
    """The wall geometry is open (edges of one face), and its triangles pair up into
    planar quads: every triangle of positive area shares its longest edge with a
    coplanar one."""
    triangles = next(t for g, _, t in _geometries(PROBLEMS / name / f"{name}_env.dae") if g == WALLS[name])
    mesh = _merged(triangles)
    assert not mesh.is_watertight
    assert len(trimesh.grouping.group_rows(mesh.edges_sorted, require_count=1)) >= 4
    normals = mesh.face_normals
    for k, face in enumerate(mesh.faces):
        corners = mesh.vertices[face]
        lengths = [np.linalg.norm(corners[(i + 1) % 3] - corners[i]) for i in range(3)]
        i = int(np.argmax(lengths))
        diagonal = {face[i], face[(i + 1) % 3]}
        partners = [j for j, other in enumerate(mesh.faces) if j != k and diagonal <= set(other)]
        assert any(abs(abs(float(normals[j] @ normals[k])) - 1.0) < 1e-9 for j in partners), (name, k)


@pytest.mark.parametrize("name", sorted(BOXES))
def test_the_scene_is_closed_boxes_that_overlap(name: str) -> None:
    """The box geometries are closed boxes of 12 triangles each, one after the other
    (zero-area triangles left out), and boxes overlap: their union is no manifold."""
    geometries = _geometries(PROBLEMS / name / f"{name}_env.dae")
    boxes = []
    for geometry, _, triangles in geometries:
        assert geometry in BOXES[name]
        solid = triangles[_area(triangles) > 0]
        assert len(solid) % 12 == 0
        for k in range(0, len(solid), 12):
            piece = _merged(solid[k:k + 12])
            assert piece.is_watertight and len(piece.faces) == 12
            lo, hi = piece.bounds
            assert piece.volume == pytest.approx(float(np.prod(hi - lo)), rel=1e-9)
            boxes.append((lo, hi))
    overlaps = sum(bool(np.all(np.minimum(a[1], b[1]) - np.maximum(a[0], b[0]) > 0))
                   for a, b in combinations(boxes, 2))
    assert len(boxes) >= 20 and overlaps >= len(boxes) // 2


@pytest.mark.parametrize("name", NAMES)
def test_each_cfg_reads_as_ompl_app_reads_it(name: str) -> None:
    cfg = PROBLEMS / name / f"{name}.cfg"
    values = parse_cfg(cfg)
    for key in ("world", "robot", *(f"{w}.{k}" for w in ("start", "goal") for k in
                                    ("x", "y", "z", "theta", "axis.x", "axis.y", "axis.z")),
                *(f"volume.{e}.{c}" for e in ("min", "max") for c in "xyz")):
        assert key in values, key
    text = cfg.read_text(encoding="utf-8")
    assert "[benchmark]\ntime_limit = 30.0\n" in text and "run_count = 10\n" in text
    assert "[planner]\nrrtconnect =\n" in text
    for key in ("world", "robot"):
        triangles, vertices, up, unit = read_collada(cfg.parent / values[key])
        assert up == "Z_UP" and unit == 1.0 and len(triangles) > 0 and len(vertices) > 0


@pytest.mark.parametrize("name", NAMES)
def test_the_robot_frame_is_the_mean_of_its_box_centres(name: str) -> None:
    """The mean of the robot's vertices as assimp lists them (OMPL.app's robot centre)
    is where the generator put the robot's frame: the mean of its boxes' centres."""
    problem = write_problems.PROBLEMS[name]()
    _, vertices, _, _ = read_collada(PROBLEMS / name / f"{name}_robot.dae")
    np.testing.assert_allclose(vertices.mean(axis=0), problem.robot_offset, atol=1e-6)


def _sorted_triangles(triangles: np.ndarray) -> np.ndarray:
    rows = np.round(np.sort(triangles.reshape(-1, 9), axis=0), 5)
    return rows[np.lexsort(rows.T[::-1])]


def _toml_mesh(path: Path) -> np.ndarray:
    mesh = trimesh.load(str(path), force="mesh", process=False)
    return np.asarray(mesh.vertices)[np.asarray(mesh.faces)]


@pytest.mark.parametrize("name", NAMES)
def test_the_toml_file_is_the_same_problem_as_the_cfg(name: str, worlds: dict[str, witness.World]) -> None:
    """The TOML file's meshes are the .cfg's turned Y-up (the robot centred as OMPL.app
    centres it), and its start, goal and volume are the .cfg's."""
    world = worlds[name]
    doc = tomllib.loads((PROBLEMS / name / f"{name}.toml").read_text(encoding="utf-8"))
    assert doc["problem"]["unit"] == "mm"
    env = _toml_mesh(PROBLEMS / name / doc["static"][0]["mesh"])
    robot = _toml_mesh(PROBLEMS / name / doc["moving"]["mesh"])
    assert len(env) == len(world.env) and len(robot) == len(world.robot)
    for ours, theirs in ((env, world.env), (robot, world.robot)):
        scale = float(np.max(np.abs(theirs)))
        np.testing.assert_allclose(np.sort(ours.reshape(-1, 3), axis=0), np.sort(theirs.reshape(-1, 3), axis=0),
                                   atol=1e-6 * scale)
    for which, state in (("start", world.start), ("goal", world.goal)):
        table = doc[which]
        turn = table["rotation"]
        q = rotations.from_axis_angle(np.asarray(turn["axis"], float), np.radians(turn["angle"]))
        assert witness.same_state(np.concatenate([table["position"], q]), state)
    np.testing.assert_allclose(doc["volume"]["lower"], world.lower)
    np.testing.assert_allclose(doc["volume"]["upper"], world.upper)


def test_the_world_frame_is_assimps_y_up_reading() -> None:
    np.testing.assert_array_equal(write_problems.FILE_TO_WORLD, UP_AXIS_TO_Y_UP["Z_UP"])


@pytest.mark.parametrize("name", NAMES)
def test_start_and_goal_are_free_with_room(name: str, worlds: dict[str, witness.World]) -> None:
    world = worlds[name]
    for state in (world.start, world.goal):
        assert world.in_volume(state)
        assert not world.collides(state)
        assert world.clearance(state) >= 0.01 * world.reach


def test_the_dense_check_sees_touching_and_containment(worlds: dict[str, witness.World]) -> None:
    """Not a vacuous check: the table half through a house wall touches it; the maze's L
    lying in the shell's bottom slab touches nothing, yet is inside a closed box."""
    house = worlds["house"]
    through = write_problems.world_state(np.array([5000.0, 3000.0, 1000.0, 1.0, 0.0, 0.0, 0.0]))  # the x = 5000 wall
    assert house.touches(through) and house.collides(through)
    maze = worlds["maze"]
    buried = write_problems.world_state(np.array([200.0, 200.0, -50.0, 1.0, 0.0, 0.0, 0.0]))
    assert not maze.touches(buried) and maze.contained(buried) and maze.collides(buried)


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n == "maze" else n for n in NAMES])
def test_the_witness_is_free_on_the_dense_check(name: str, worlds: dict[str, witness.World]) -> None:
    """(The maze's, 68 poses and 10 000 dense steps, takes a few seconds: slow.)"""
    world = worlds[name]
    path = witness.read_witness(PROBLEMS / name / "witness.json")
    assert witness.same_state(path[0], world.start) and witness.same_state(path[-1], world.goal)
    assert all(world.in_volume(s) for s in path)
    assert world.first_collision(path) is None


def _placement_state(p: Placement) -> np.ndarray:
    return np.array([*p.position, *p.quat], dtype=np.float64)


def _triangles(mesh: trimesh.Trimesh) -> np.ndarray:
    return np.asarray(mesh.vertices)[np.asarray(mesh.faces)]


@pytest.mark.parametrize("name", NAMES)
def test_treemission_reads_the_cfg_and_the_toml_file_as_one_problem(name: str) -> None:
    """Through treemission's own readers (which take open quads, soups, zero-area and
    overlapping closed triangles as they are), the .cfg and the TOML file give the same
    start, goal, volume and meshes (mm), the robot in the same frame."""
    cfg: Assembly = read_ompl_cfg(PROBLEMS / name / f"{name}.cfg")
    toml: Assembly = read_toml_problem(PROBLEMS / name / f"{name}.toml")
    assert isinstance(cfg.goal, Placement) and isinstance(toml.goal, Placement)
    for a, b in ((cfg.start, toml.start), (cfg.goal, toml.goal)):
        assert witness.same_state(_placement_state(a), _placement_state(b))
    np.testing.assert_allclose(cfg.volume.lower, toml.volume.lower)
    np.testing.assert_allclose(cfg.volume.upper, toml.volume.upper)
    assert len(cfg.static) == len(toml.static) == 1
    pairs = ((cfg.static[0].collision, toml.static[0].collision), (cfg.moving.collision, toml.moving.collision))
    for ours, theirs in pairs:
        a, b = _triangles(ours), _triangles(theirs)
        assert a.shape == b.shape
        scale = float(np.max(np.abs(a)))
        np.testing.assert_allclose(_sorted_triangles(a / scale), _sorted_triangles(b / scale), atol=1e-6)


@pytest.mark.xfail(strict=True, reason="MeshSolid fills the inside of a closed frame of slabs that share edges (their "
                   "outer faces make a closed surface that is no box's); when this passes, the maze's shell may "
                   "go back to slabs of one extent")
def test_a_shell_of_slabs_of_one_extent_leaves_its_inside_free() -> None:
    """Why the maze's slabs reach out by different amounts: six closed slabs of one
    extent round a cube (as the maze's shell was first written) have outer faces that
    meet edge to edge in a closed cube that is no box's, and MeshSolid takes it for a
    solid, so the free inside of the shell reads as filled. Each slab is closed and the
    point lies in none: it should be outside."""
    lo, hi, top = -100.0, 600.0, 500.0
    slabs = [((lo, lo, lo), (hi, hi, 0)), ((lo, lo, top), (hi, hi, hi)), ((lo, lo, lo), (hi, 0, hi)),
             ((lo, top, lo), (hi, hi, hi)), ((lo, lo, lo), (0, hi, hi)), ((top, lo, lo), (hi, hi, hi))]
    boxes = [trimesh.creation.box(bounds=b) for b in slabs]
    soup = trimesh.util.concatenate(boxes)
    solid = MeshSolid(np.asarray(soup.vertices), np.asarray(soup.faces))
    assert not solid.contains(np.array([[250.0, 250.0, 250.0]]))[0]


PLANS_SLOW = {"house", "maze"}
"""The problems whose plan (seed 1) takes more than a few seconds."""
ITERATIONS = {"maze": 300_000}
"""Iterations a problem's plan needs beyond the default 30 000: the maze's 53-cell passage
took 268 050 from seed 1 (about 3 minutes on two shared cores)."""


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n in PLANS_SLOW else n for n in NAMES])
def test_a_path_treemission_plans_is_free_on_the_dense_check(name: str, worlds: dict[str, witness.World]) -> None:
    """treemission plans the .cfg (seed 1, its own default settings); the smoothed path it
    accepts is free all along on scripts/witness.py's dense zero-clearance check, which
    shares nothing with treemission's checker but python-fcl's triangle test."""
    world = worlds[name]
    problem = load_problem(problem_source(PROBLEMS / name / f"{name}.cfg"))
    settings = PlanSettings(budget=Budget(iterations=ITERATIONS[name])) if name in ITERATIONS else None
    planned = plan(problem, 1, settings)
    path = np.asarray(planned.smoothed, dtype=np.float64)
    assert path.shape[1] == 7
    assert witness.same_state(path[0], world.start) and witness.same_state(path[-1], world.goal)
    assert all(world.in_volume(s) for s in path)
    assert world.first_collision(path) is None


@pytest.mark.parametrize("name", ["window", "tubes"])
def test_a_small_problem_s_planned_path_is_verified_in_mujoco(name: str) -> None:
    """The two problems of tens of units keep hundredths of a mm of clearance (mm read for
    units): MuJoCo's replay at ``run``'s resolution for that clearance proves the path free
    (at a fixed 0.5 mm it could only say "inconclusive")."""
    from treemission.sim.replay import ReplaySettings
    from treemission.workflow import replay_resolution, verify

    problem = load_problem(problem_source(PROBLEMS / name / f"{name}.cfg"))
    planned = plan(problem, 1)
    resolution = replay_resolution(problem.collision_settings().clearance)
    assert resolution < 0.5
    report = verify(problem, planned, ReplaySettings(resolution=resolution))
    assert report.ok, report.failure_message()


def test_verify_of_a_path_keeping_hundredths_replays_finely_enough(tmp_path: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    """``verify`` without ``--resolution`` spaces its frames by the clearance the path file
    records (the window's part keeps hundredths of a unit): the path is verified, not
    left inconclusive by frames too far apart."""
    from treemission.cli import main

    cfg = str(PROBLEMS / "window" / "window.cfg")
    assert main(["plan", "--problem", cfg, "--seed", "1", "--out-dir", str(tmp_path), "-q"]) == 0
    capsys.readouterr()
    assert main(["verify", str(tmp_path / "path.json")]) == 0
    assert "verified in MuJoCo" in capsys.readouterr().out
