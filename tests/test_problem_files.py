"""Problem files: treemission's TOML format and OMPL.app's .cfg format, read into the very
assembly they describe (units, placements, symmetry axes; OMPL.app's Y-up reading and
robot centring), refused with one-line messages when wrong, and the example problems
under problems/ free at their starts and goals, solvable, and made by their script."""

from __future__ import annotations

import dataclasses
import itertools
import math
import re
import shutil
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import trimesh
from scripts import write_examples as examples
from scripts import write_problems, write_sequence_problems

from treemission.assemblies.ompl_cfg import read_ompl_cfg
from treemission.assemblies.source import load_assembly, problem_source
from treemission.assemblies.toml_problem import read_toml_problem
from treemission.collision import AssemblyChecker, CollisionSettings
from treemission.errors import InputError
from treemission.geometry import rotations
from treemission.model.assembly import Assembly, OutsideBox, Placement
from treemission.spaces import space_for

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = ROOT / "problems"
EXAMPLES = {
    "peg_in_hole": (PROBLEMS / "peg_in_hole" / "peg.toml", "R3xS2"),
    "ring_on_hook": (PROBLEMS / "ring_on_hook" / "ring_on_hook.toml", "SE3"),
    "bent_rod": (PROBLEMS / "bent_rod" / "bent_rod.cfg", "SE3"),
}
CLEARANCE = CollisionSettings(resolution=3.0, clearance=1.5)
"""Valid under these settings = at least 1.5 mm from every obstacle."""


@pytest.fixture(scope="module")
def loaded() -> dict[str, Assembly]:
    """The example problems, read once, through the same dispatch as the CLI."""
    return {name: load_assembly(problem_source(path)) for name, (path, _) in EXAMPLES.items()}


def _turn(axis: list[float], angle: float) -> tuple[float, float, float, float]:
    """The quaternion (w, x, y, z) of a turn by ``angle`` rad about ``axis``."""
    w, x, y, z = (float(v) for v in rotations.from_axis_angle(axis, angle))
    return (w, x, y, z)


def _world(mesh: trimesh.Trimesh, placement: Placement) -> np.ndarray:
    return np.asarray(mesh.vertices) @ placement.rotation().T + np.asarray(placement.position)


# --- the example problems ----------------------------------------------------------------


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_problems_have_free_starts_and_goals_in_their_volumes(loaded: dict[str, Assembly], name: str) -> None:
    a = loaded[name]
    space = space_for(a)
    assert space.name == EXAMPLES[name][1]
    checker = AssemblyChecker(a, space, CLEARANCE)
    assert checker.is_valid(space.from_placement(a.start)), "start closer than 1.5 mm to an obstacle"
    assert a.volume.contains(np.asarray(a.start.position))
    if isinstance(a.goal, Placement):
        assert checker.is_valid(space.from_placement(a.goal)), "goal closer than 1.5 mm to an obstacle"
        assert a.volume.contains(np.asarray(a.goal.position))
    assert sum(len(p.collision.faces) for p in a.static) + len(a.moving.collision.faces) < 700


def _motions_valid(a: Assembly, placements: list[Placement], settings: CollisionSettings | None = None) -> list[bool]:
    space = space_for(a)
    checker = AssemblyChecker(a, space, settings)
    states = [space.from_placement(p) for p in placements]
    return [checker.is_motion_valid(p, q) for p, q in itertools.pairwise(states)]


def test_the_peg_comes_out_straight_through_its_1mm_mouth(loaded: dict[str, Assembly]) -> None:
    a = loaded["peg_in_hole"]
    assert _motions_valid(a, [a.start, a.goal], CollisionSettings(resolution=1.0, clearance=0.5)) == [True]
    # 1 mm of radial play: shifted 0.6 mm sideways, the peg keeps less than the 0.5 mm margin in the mouth.
    assert isinstance(a.goal, Placement)
    beside = [Placement((0.6, 0.0, a.start.position[2])), Placement((0.6, 0.0, a.goal.position[2]))]
    assert _motions_valid(a, beside, CollisionSettings(resolution=1.0, clearance=0.5)) == [False]


def test_the_ring_must_be_lifted_over_the_tip(loaded: dict[str, Assembly]) -> None:
    a = loaded["ring_on_hook"]
    q = a.start.quat
    x, y, z = a.start.position
    lifted, away = Placement((x, y, z + 14.0), q), Placement((x + 70.0, y, z + 14.0), q)
    assert _motions_valid(a, [a.start, lifted, away]) == [True, True]
    assert _motions_valid(a, [a.start, Placement((x + 70.0, y, z), q)]) == [False]
    assert isinstance(a.goal, OutsideBox)
    inside = np.all((_world(a.moving.collision, away) >= a.goal.box.lower)
                    & (_world(a.moving.collision, away) <= a.goal.box.upper), axis=1)
    assert not inside.any(), "the end of the path is not in the goal region"


def test_the_bent_rod_must_turn_flat_to_pass_the_slot(loaded: dict[str, Assembly]) -> None:
    a = loaded["bent_rod"]
    assert isinstance(a.goal, Placement)
    flat = _turn([1.0, 0.0, 0.0], -math.pi / 2)
    (x, y0, z), y1 = a.start.position, a.goal.position[1]
    path = [a.start, Placement((x, y0, z), flat), Placement((x, y1, z), flat), a.goal]
    assert _motions_valid(a, path) == [True, True, True]
    assert _motions_valid(a, [a.start, Placement((x, y1, z), a.start.quat)]) == [False]


def test_the_examples_are_what_their_script_writes(tmp_path: Path) -> None:
    examples.write_examples(tmp_path)
    committed = sorted(p.relative_to(PROBLEMS) for p in PROBLEMS.rglob("*")
                       if p.is_file() and p.relative_to(PROBLEMS).parts[0] not in
                       (*write_problems.NAMES, *write_sequence_problems.NAMES))
    written = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    assert committed == written
    for rel in written:
        assert (tmp_path / rel).read_bytes() == (PROBLEMS / rel).read_bytes(), f"{rel} differs from its script"


# --- R3xS2 would give a wrong verdict for a part without an axis of symmetry ----------


def test_r3s2_cannot_tell_apart_two_rolls_of_the_bent_rod_that_se3_finds_free_and_blocked(
        loaded: dict[str, Assembly]) -> None:
    """The L-shaped rod, upright 2 mm in front of the wall, with its short arm along +x
    (free) or turned about the long arm by 90 degrees so that the short arm goes through
    the wall (blocked). A fake symmetry axis along the long arm makes R3xS2 usable (the
    TOML reader would refuse it: the rod is not symmetric about it); R3xS2 keeps only the
    long arm's direction, so both poses are one state to it and one of its two verdicts is
    wrong. SE(3) keeps the roll and gets both right."""
    true = loaded["bent_rod"]
    fake = dataclasses.replace(true, moving=dataclasses.replace(true.moving, axis=(0.0, 0.0, 1.0)))
    se3, r3s2 = space_for(true), space_for(fake, kind="R3xS2")
    assert se3.name == "SE3" and r3s2.name == "R3xS2"
    exact, axial = AssemblyChecker(true, se3), AssemblyChecker(fake, r3s2)

    position = (30.0, -12.0, 30.0)  # the rod spans y -17 .. -7; the wall's face is at y = -5
    arm_along_x = Placement(position)
    arm_into_wall = Placement(position, _turn([0.0, 0.0, 1.0], math.pi / 2))

    assert exact.is_free(se3.from_placement(arm_along_x))
    assert not exact.is_free(se3.from_placement(arm_into_wall))
    assert exact.colliding_parts(se3.from_placement(arm_into_wall)) == ["environment"]

    read_free, read_blocked = r3s2.from_placement(arm_along_x), r3s2.from_placement(arm_into_wall)
    np.testing.assert_array_equal(read_free, read_blocked)  # the roll is gone
    np.testing.assert_allclose(r3s2.rotation(read_blocked), np.eye(3), atol=1e-12)
    assert axial.is_free(read_blocked), "R3xS2 calls the blocked pose free"


# --- TOML: what the file says is what the assembly holds ---------------------------------


def test_toml_lengths_are_stored_in_mm(loaded: dict[str, Assembly]) -> None:
    a = loaded["ring_on_hook"]  # written in cm
    assert a.start.position == pytest.approx(examples.RING_START)
    np.testing.assert_allclose(a.moving.collision.bounds, examples.ring().bounds, atol=1e-6)
    np.testing.assert_allclose(a.static[0].collision.bounds, examples.hook().bounds, atol=1e-6)
    assert a.volume.lower == pytest.approx(examples.RING_VOLUME[0])
    assert isinstance(a.goal, OutsideBox) and a.goal.box.upper == pytest.approx(examples.RING_GOAL_BOX[1])
    assert a.floor is not None and a.floor.height == 0.0
    assert a.cameras[0].position == pytest.approx((220.0, -260.0, 180.0))
    assert a.cameras[0].fovy == 40.0
    assert dict(a.notes)["goal"].startswith("anywhere")
    # turned 90 degrees about y: the ring's axis (+z in its frame) along the arm (+x)
    np.testing.assert_allclose(a.start.rotation() @ [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], atol=1e-12)


def test_toml_mass_properties_come_from_the_mesh(loaded: dict[str, Assembly]) -> None:
    peg = loaded["peg_in_hole"].moving
    volume = float(examples.peg().volume)  # mm^3
    assert peg.mass.mass == pytest.approx(7850.0 * volume * 1e-9)
    assert peg.mass.com == pytest.approx((0.0, 0.0, 0.0), abs=1e-9)
    r, h, m = examples.PEG_RADIUS, examples.PEG_LENGTH, peg.mass.mass
    axial, transverse = m * r * r / 2 * 1e-6, m * (3 * r * r + h * h) / 12 * 1e-6
    assert sorted(peg.mass.inertia) == pytest.approx(sorted([axial, transverse, transverse]), rel=0.02)


def _copy_peg(folder: Path) -> None:
    for name in ("block.stl", "peg.stl"):
        shutil.copy(PROBLEMS / "peg_in_hole" / name, folder / name)


BASE = """
[problem]
unit = "mm"

[[static]]
name = "block"
mesh = "block.stl"

[moving]
name = "peg"
mesh = "peg.stl"
density = 7850
axis = [0, 0, 1]

[start]
position = [0, 0, 35]

[goal]
position = [0, 0, 110]

[volume]
lower = [-60, -60, 20]
upper = [60, 60, 160]
"""


def _write(folder: Path, text: str, name: str = "p.toml") -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def test_toml_orientations_as_quaternion_or_axis_angle_agree(tmp_path: Path) -> None:
    _copy_peg(tmp_path)
    half = math.sqrt(0.5)
    by_quat = read_toml_problem(_write(tmp_path, BASE.replace(
        "position = [0, 0, 110]", f"position = [0, 0, 110]\nquaternion = [{half}, {half}, 0, 0]")))
    by_turn = read_toml_problem(_write(tmp_path, BASE.replace(
        "position = [0, 0, 110]", "position = [0, 0, 110]\nrotation = { axis = [2, 0, 0], angle = 90 }"), "q.toml"))
    assert isinstance(by_quat.goal, Placement) and isinstance(by_turn.goal, Placement)
    np.testing.assert_allclose(by_quat.goal.quat, by_turn.goal.quat, atol=1e-12)
    assert by_quat.name == "p" and by_quat.floor is None and by_quat.cameras == ()


def test_toml_a_declared_axis_is_turned_onto_z_with_mesh_and_placements(tmp_path: Path) -> None:
    """The peg written lying along x, its axis declared as x, placed turned: the reader
    turns the mesh so the axis is +z and corrects the placements, so the part is where the
    file put it."""
    _copy_peg(tmp_path)
    lying = examples.peg().apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))
    lying.export(tmp_path / "lying.stl")
    text = (BASE.replace('mesh = "peg.stl"', 'mesh = "lying.stl"').replace("axis = [0, 0, 1]", "axis = [1, 0, 0]")
            .replace("position = [0, 0, 35]", "position = [0, 0, 35]\nrotation = { axis = [0, 1, 0], angle = -90 }"))
    a = read_toml_problem(_write(tmp_path, text))
    assert a.moving.axis == (0.0, 0.0, 1.0) and a.moving.visual is not None
    np.testing.assert_allclose(a.moving.visual.bounds, examples.peg().bounds, atol=1e-9)
    as_written = Placement((0.0, 0.0, 35.0), _turn([0.0, 1.0, 0.0], -math.pi / 2))
    got = _world(a.moving.visual, a.start)
    want = _world(trimesh.load(tmp_path / "lying.stl", force="mesh"), as_written)
    np.testing.assert_allclose(np.sort(got, axis=0), np.sort(want, axis=0), atol=1e-9)
    assert space_for(a).name == "R3xS2"


def test_a_part_with_an_axis_is_planned_as_its_solid_of_revolution(tmp_path: Path) -> None:
    """An octagonal rod (circumradius 20 mm) declared round: it has no roll in R3xS2, so
    the planner moves the hull of what it sweeps when it spins (radius 20 mm at least
    everywhere), not the octagon, and the hull's prisms are its exact pieces."""
    from treemission.geometry.solids import MeshSolid

    _copy_peg(tmp_path)
    rod = trimesh.creation.cylinder(radius=20.0, height=100.0, sections=8)
    rod.export(tmp_path / "rod.stl")
    a = read_toml_problem(_write(tmp_path, BASE.replace('mesh = "peg.stl"', 'mesh = "rod.stl"')))
    hull, part = a.moving.collision, a.moving
    turned = rod.copy().apply_transform(trimesh.transformations.rotation_matrix(math.pi / 8, [0, 0, 1]))
    inside = MeshSolid.from_mesh(hull).contains(np.vstack([rod.vertices, turned.vertices]) * (1 - 1e-9))
    assert inside.all()  # the rod at any roll lies in the hull
    assert part.spin_growth is not None and part.spin_growth >= 20.0 - 20.0 * math.cos(math.pi / 8) - 1e-9
    assert part.pieces is not None and part.pieces.exact and len(part.pieces.pieces) == 1
    assert part.visual is not None and len(part.visual.faces) == len(rod.faces)


def test_toml_refuses_an_axis_the_part_is_not_symmetric_about(tmp_path: Path) -> None:
    _copy_peg(tmp_path)
    examples.bent_rod().export(tmp_path / "rod.stl")
    with pytest.raises(InputError, match=r"not symmetric about its 'axis'"):
        read_toml_problem(_write(tmp_path, BASE.replace('mesh = "peg.stl"', 'mesh = "rod.stl"')))


def test_toml_reads_a_glb_scene_as_one_mesh(tmp_path: Path) -> None:
    _copy_peg(tmp_path)
    scene = trimesh.Scene()
    scene.add_geometry(trimesh.creation.box((10, 10, 10)))
    scene.add_geometry(trimesh.creation.box((10, 10, 10)), transform=trimesh.transformations.translation_matrix(
        (0, 0, 20)))
    scene.export(tmp_path / "two.glb")
    a = read_toml_problem(_write(tmp_path, BASE.replace('mesh = "peg.stl"', 'mesh = "two.glb"')
                                 .replace("axis = [0, 0, 1]\n", "")))
    assert len(a.moving.collision.faces) == 24
    np.testing.assert_allclose(a.moving.collision.bounds, [[-5, -5, -5], [5, 5, 25]], atol=1e-9)
    assert a.moving.mass.com == pytest.approx((0.0, 0.0, 10.0))


def _open_box(path: Path) -> None:
    box = trimesh.creation.box((10, 10, 10))
    trimesh.Trimesh(box.vertices, box.faces[:-1], process=False).export(path)


BAD_TOML = [
    ("unknown key", lambda t: t.replace("density = 7850", "densty = 7850"),
     r"\[moving\]: unknown key 'densty'; known keys: axis, density, mass, mesh, name, pieces, rgba, visual"),
    ("unknown table", lambda t: t + "\n[lid]\nheight = 1\n", r"unknown table \[lid\]; tables: problem"),
    ("bad unit", lambda t: t.replace('unit = "mm"', 'unit = "furlong"'), r"unknown unit 'furlong'; units: mm, cm"),
    ("no unit", lambda t: t.replace('unit = "mm"', ""), r"'unit' is missing"),
    ("missing mesh", lambda t: t.replace("block.stl", "nothing.stl"), r"nothing.stl: no such mesh file"),
    ("open piece", lambda t: t.replace('mesh = "peg.stl"', 'mesh = "peg.stl"\npieces = ["open.stl"]'),
     r"open.stl: the mesh is not closed \(0 closed solids \(0 triangles\), 1 open surface \(11 triangles\)\)"),
    ("NaN vertex", lambda t: t.replace("block.stl", "nan.obj"), r"nan.obj: .*(finite|NaN|no triangles)"),
    ("mesh format", lambda t: t.replace("block.stl", "block.dae"), r"unsupported mesh format '.dae'"),
    ("garbage mesh", lambda t: t.replace("block.stl", "garbage.ply"), r"garbage.ply: (cannot read|the file holds no)"),
    ("density and mass", lambda t: t.replace("density = 7850", "density = 7850\nmass = 1"), r"exactly one"),
    ("negative density", lambda t: t.replace("density = 7850", "density = -1"),
     r"'density' must be a number from 1 to 100000 kg/m\^3, got -1"),
    ("goal twice", lambda t: t.replace("position = [0, 0, 110]",
                                       "position = [0, 0, 110]\noutside = { lower = [0,0,0], upper = [1,1,1] }"),
     r"not both"),
    ("not a unit quaternion", lambda t: t.replace("position = [0, 0, 35]",
                                                  "position = [0, 0, 35]\nquaternion = [1, 1, 0, 0]"),
     r"must be a unit quaternion"),
    ("two numbers", lambda t: t.replace("position = [0, 0, 35]", "position = [0, 35]"),
     r"\[start\]: 'position' must be a list of 3 finite numbers"),
    ("text for a number", lambda t: t.replace("position = [0, 0, 35]", 'position = [0, 0, "35"]'),
     r"must be a list of 3 finite numbers"),
    ("start outside", lambda t: t.replace("position = [0, 0, 35]", "position = [0, 0, 5]"),
     r"the start position \(0.0, 0.0, 5.0\) mm lies outside the working volume"),
    ("empty volume", lambda t: t.replace("upper = [60, 60, 160]", "upper = [60, 60, 10]"),
     r"\[volume\]: 'lower' must be below 'upper'"),
    ("rgba", lambda t: t.replace("density = 7850", "density = 7850\nrgba = [1, 2, 0, 1]"), r"from 0 to 1"),
    ("array of tables", lambda t: t.replace("[moving]", "[[moving]]"), r"\[moving\] is one table"),
    ("bad toml", lambda t: t.replace("[volume]", "[volume"), r"not valid TOML"),
    ("missing table", lambda t: t.replace("[goal]\nposition = [0, 0, 110]", ""), r"the table \[goal\] is missing"),
    ("duplicate names", lambda t: t.replace('name = "block"', 'name = "peg"'), r"may not be named 'peg'"),
    ("non-convex piece", lambda t: t.replace('mesh = "block.stl"', 'mesh = "block.stl"\npieces = ["block.stl"]'),
     r"\[\[static\]\] #1: the piece block.stl is not convex"),
    ("pieces not a list", lambda t: t.replace('mesh = "peg.stl"', 'mesh = "peg.stl"\npieces = "peg.stl"'),
     r"'pieces' must be a non-empty list of mesh file names"),
    ("missing piece", lambda t: t.replace('mesh = "peg.stl"', 'mesh = "peg.stl"\npieces = ["nothing.stl"]'),
     r"nothing.stl: no such mesh file"),
    ("bad resolution", lambda t: t + "\n[planning]\nresolution = -1\n",
     r"\[planning\]: 'resolution' must be a positive"),
    ("planning key", lambda t: t + "\n[planning]\nresolutoin = 1\n", r"\[planning\]: unknown key 'resolutoin'"),
    # issue 16, item 10: numbers no stage can use, refused with their bound before any work
    ("density 1e30", lambda t: t.replace("density = 7850", "density = 1e30"),
     r"\[moving\]: 'density' must be a number from 1 to 100000 kg/m\^3, got 1e\+30"),
    ("mass 1e-12", lambda t: t.replace("density = 7850", "mass = 1e-12"),
     r"\[moving\]: 'mass' must be a number from 1e-06 to 1e\+06 kg, got 1e-12"),
    ("inertia", lambda t: t.replace("density = 7850", "mass = 1e-6").replace("peg.stl", "speck.stl"),
     r"\[moving\]: the part's smallest principal moment of inertia, .* is below 1e-14 kg m\^2"),
    ("volume 1e308", lambda t: t.replace("upper = [60, 60, 160]", "upper = [1e308, 60, 160]"),
     r"\[volume\]: 'upper' holds a coordinate of 1e\+308 mm, beyond the limit of 1e\+06 mm"),
    ("goal 12 km", lambda t: t.replace("position = [0, 0, 110]", "position = [0, 0, 12e6]"),
     r"\[goal\]: 'position' holds a coordinate of 1.2e\+07 mm, beyond the limit"),
    ("vertex 1e30", lambda t: t.replace("block.stl", "huge.obj"), r"huge.obj: the mesh has a coordinate of 1e\+30 mm"),
    ("symlink loop", lambda t: t.replace("block.stl", "loop.stl"),
     r"loop.stl: cannot read the mesh file \(Too many levels of symbolic links\)"),
    ("fovy 720", lambda t: t + CAMERA.format(name="a", fovy=720), r"'fovy' must be a number from 1 to 179 degrees"),
    ("two cameras", lambda t: t + CAMERA.format(name="a", fovy=45) + CAMERA.format(name="a", fovy=30),
     r"\[\[camera\]\] #2: a camera named 'a' is given twice"),
    ("camera name", lambda t: t + CAMERA.format(name='a\\"b', fovy=45), r"'name' cannot be 'a\"b': it holds '\"'"),
    ("part name", lambda t: t.replace('name = "block"', 'name = "../block"'), r"'name' cannot be '../block'"),
    ("turn", lambda t: t.replace("position = [0, 0, 35]", "position = [0, 0, 35]\nrotation = { axis = [1, 0, 0], "
                                                          "angle = 1e300 }"), r"'angle' must be a number from"),
    ("huge integer", lambda t: t.replace("density = 7850", "density = " + "9" * 400), r"'density' must be a number"),
    ("deep arrays", lambda t: t.replace("[start]\n", "[start]\nnote = " + "[" * 3000 + "]" * 3000 + "\n"),
     r"not valid TOML \(arrays or tables nested too deeply\)"),
    ("deep tables", lambda t: t.replace("[start]\n", "[start]\nnote = " + "{a=" * 3000 + "1" + "}" * 3000 + "\n"),
     r"not valid TOML \(arrays or tables nested too deeply\)"),
    ("deep mixed", lambda t: t.replace("position = [0, 0, 35]", "position = " + "[{a=" * 1500 + "1" + "}]" * 1500),
     r"not valid TOML \(arrays or tables nested too deeply\)"),
]

CAMERA = """
[[camera]]
name = "{name}"
position = [200, 0, 100]
target = [0, 0, 0]
fovy = {fovy}
"""


@pytest.mark.parametrize(("change", "message"), [(c, m) for _, c, m in BAD_TOML], ids=[i for i, _, _ in BAD_TOML])
def test_toml_mistakes_are_one_line_input_errors(tmp_path: Path, change: Callable[[str], str], message: str) -> None:
    _copy_peg(tmp_path)
    _open_box(tmp_path / "open.stl")
    (tmp_path / "nan.obj").write_text("v 0 0 0\nv nan 1 0\nv 0 1 0\nv 1 1 1\nf 1 2 3\nf 1 3 4\n")
    (tmp_path / "block.dae").write_text("<COLLADA/>")
    (tmp_path / "garbage.ply").write_bytes(b"ply\nformat nonsense\n\x00\x01")
    (tmp_path / "huge.obj").write_text("v 0 0 0\nv 1e30 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
    (tmp_path / "loop.stl").symlink_to("loop.stl")
    trimesh.creation.box((0.1, 0.1, 0.1)).export(tmp_path / "speck.stl")
    path = _write(tmp_path, change(BASE))
    with pytest.raises(InputError, match=message) as info:
        read_toml_problem(path)
    assert "\n" not in str(info.value)


def test_the_example_parts_bring_exact_measured_pieces(loaded: dict[str, Assembly]) -> None:
    from treemission.geometry.pieces import decomposition_error
    peg, ring = loaded["peg_in_hole"], loaded["ring_on_hook"]
    parts = [*peg.static, *ring.static, ring.moving]
    assert [p.name for p in parts] == ["block", "hook", "ring"]
    for part, count in zip(parts, (49, 3, 24), strict=True):
        assert part.pieces is not None and len(part.pieces.pieces) == count
        assert part.pieces.exact and part.pieces.error_mm <= 1e-5, part.name
        for piece in part.pieces.pieces:
            assert piece.mesh.is_watertight and piece.mesh.is_convex
    assert sum(p.is_box for p in peg.static[0].pieces.pieces) == 1  # type: ignore[union-attr]
    assert all(p.is_box for p in ring.static[0].pieces.pieces)  # type: ignore[union-attr]
    assert sum(float(p.mesh.volume) for p in peg.static[0].pieces.pieces) == pytest.approx(  # type: ignore[union-attr]
        float(peg.static[0].collision.volume), rel=1e-8)
    # The peg has an axis: it moves as the hull of its solid of revolution, one exact
    # prism (0.1 mm beyond the 24-gon); so every part of the peg problem is exact.
    assert peg.moving.pieces is not None and len(peg.moving.pieces.pieces) == 1 and peg.moving.pieces.exact
    assert peg.moving.spin_growth == pytest.approx(0.0976, abs=1e-3) and decomposition_error(peg) == 0.0
    assert peg.resolution == 1.0 and ring.resolution is None  # the ring's: a fraction of its reach
    assert ring.default_resolution == pytest.approx(0.03 * ring.moving.reach)


def test_toml_pieces_are_measured_not_taken_on_trust(tmp_path: Path) -> None:
    """Pieces that leave part of the solid out are read, but not as exact: their measured
    error is what the verdict will carry."""
    _copy_peg(tmp_path)
    shutil.copytree(PROBLEMS / "peg_in_hole" / "block_pieces", tmp_path / "block_pieces")
    some = ", ".join(f'"block_pieces/{i:02d}.stl"' for i in range(25))  # the slab and the chamber's fan
    text = BASE.replace('mesh = "block.stl"', f'mesh = "block.stl"\npieces = [{some}]')
    a = read_toml_problem(_write(tmp_path, text))
    pieces = a.static[0].pieces
    assert pieces is not None and len(pieces.pieces) == 25 and not pieces.exact
    assert pieces.error_mm > 1.0
    assert [p.name for p in pieces.pieces[:2]] == ["block_00", "block_01"]


def test_toml_planning_resolution_is_read_in_the_file_unit(tmp_path: Path) -> None:
    _copy_peg(tmp_path)
    plain = read_toml_problem(_write(tmp_path, BASE))
    assert plain.resolution is None and plain.default_resolution == pytest.approx(0.03 * plain.moving.reach)
    assert plain.default_clearance == pytest.approx(0.006 * plain.moving.reach)
    assert read_toml_problem(_write(tmp_path, BASE + "\n[planning]\nresolution = 1.5\n")).resolution == 1.5
    both = read_toml_problem(_write(tmp_path, BASE + "\n[planning]\nresolution = 1.5\nclearance = 0\n"))
    assert both.default_clearance == 0.0
    cm = BASE.replace('unit = "mm"', 'unit = "cm"') + "\n[planning]\nresolution = 0.2\n"
    assert read_toml_problem(_write(tmp_path, cm)).resolution == pytest.approx(2.0)


def test_the_readme_example_is_a_problem_file(tmp_path: Path) -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Problem files", 1)[1]
    example = re.search(r"```toml\n(.*?)```", section, re.S)
    assert example is not None
    _copy_peg(tmp_path)
    a = read_toml_problem(_write(tmp_path, example.group(1)))
    assert a.name == "peg_in_hole" and a.moving.axis == (0.0, 0.0, 1.0) and len(a.cameras) == 1


# --- OMPL.app: read as OMPL.app reads it ---------------------------------------------------


def _dae(mesh: trimesh.Trimesh, path: Path, up: str = "Z_UP") -> None:
    """``mesh`` written as is, in file coordinates, declaring ``up``."""
    text = trimesh.exchange.dae.export_collada(mesh).decode()
    path.write_text(text.replace("<up_axis>Y_UP</up_axis>", f"<up_axis>{up}</up_axis>"))


CFG = """[problem]
name = tiny
world = world.dae
robot = robot.dae
start.x = 10
start.y = 20
start.z = 30
start.theta = 1.5707963267948966
start.axis.x = 0
start.axis.y = 0
start.axis.z = 2
goal.x = 10
goal.y = 120
goal.z = 30
goal.theta = 0
goal.axis.x = 1
goal.axis.y = 0
goal.axis.z = 0
volume.min.x = -50
volume.min.y = -50
volume.min.z = -50
volume.max.x = 150
volume.max.y = 150
volume.max.z = 150
threshold = 1e-6

[planner]
aps=
aps.name=APS1
aps=
"""


def _tiny(folder: Path, up: str = "Z_UP") -> Path:
    """A world box and an off-centre box robot in file coordinates."""
    world = trimesh.creation.box(extents=(100, 10, 50), transform=trimesh.transformations.translation_matrix(
        (50, 5, 25)))  # x 0..100, y 0..10, z 0..50
    robot = trimesh.creation.box(extents=(4, 6, 8), transform=trimesh.transformations.translation_matrix((7, 8, 9)))
    _dae(world, folder / "world.dae", up)
    _dae(robot, folder / "robot.dae", up)
    path = folder / "tiny.cfg"
    path.write_text(CFG)
    return path


def test_ompl_z_up_meshes_are_read_y_up_and_the_robot_about_its_vertex_mean(tmp_path: Path) -> None:
    a = read_ompl_cfg(_tiny(tmp_path))
    (world,) = a.static
    assert world.name == "environment" and a.moving.name == "robot" and a.name == "tiny"
    # (x, y, z) -> (x, z, -y): the box x 0..100, y 0..10, z 0..50 becomes x 0..100, y 0..50, z -10..0
    np.testing.assert_allclose(world.collision.bounds, [[0, 0, -10], [100, 50, 0]], atol=1e-9)
    # the robot box (extents 4, 6, 8) turned the same way and centred on its vertex mean
    np.testing.assert_allclose(a.moving.collision.bounds, [[-2, -4, -3], [2, 4, 3]], atol=1e-9)
    np.testing.assert_allclose(np.asarray(a.moving.collision.vertices).mean(axis=0), 0.0, atol=1e-9)
    assert "(7, 9, -8)" in dict(a.notes)["source"]
    assert a.moving.axis is None and space_for(a).name == "SE3"
    assert a.floor is None
    assert a.moving.mass.mass == pytest.approx(4 * 6 * 8 * 1e-9 * 1000.0)


def test_ompl_y_up_meshes_are_taken_as_they_are(tmp_path: Path) -> None:
    a = read_ompl_cfg(_tiny(tmp_path, up="Y_UP"))
    np.testing.assert_allclose(a.static[0].collision.bounds, [[0, 0, 0], [100, 10, 50]], atol=1e-9)
    np.testing.assert_allclose(a.moving.collision.bounds, [[-2, -3, -4], [2, 3, 4]], atol=1e-9)


def test_ompl_states_are_positions_and_turns_by_theta_about_the_axis(tmp_path: Path) -> None:
    a = read_ompl_cfg(_tiny(tmp_path))
    assert a.start.position == (10.0, 20.0, 30.0)
    np.testing.assert_allclose(a.start.quat, [math.sqrt(0.5), 0, 0, math.sqrt(0.5)], atol=1e-12)  # axis normalised
    assert isinstance(a.goal, Placement) and a.goal.quat == (1.0, 0.0, 0.0, 0.0)
    assert a.volume.lower == (-50.0, -50.0, -50.0) and a.volume.upper == (150.0, 150.0, 150.0)
    in_cm = read_ompl_cfg(tmp_path / "tiny.cfg", unit="cm")
    assert in_cm.start.position == (100.0, 200.0, 300.0)
    np.testing.assert_allclose(in_cm.static[0].collision.bounds, [[0, 0, -100], [1000, 500, 0]], atol=1e-9)


def test_ompl_without_a_volume_takes_the_world_bounds_grown_to_hold_start_and_goal(tmp_path: Path) -> None:
    path = _tiny(tmp_path)
    path.write_text("\n".join(line for line in CFG.splitlines() if not line.startswith("volume.")))
    a = read_ompl_cfg(path)
    assert a.volume.lower == pytest.approx((0.0, 0.0, -10.0))
    assert a.volume.upper == pytest.approx((100.0, 120.0, 30.0))


def test_the_bent_rod_frame_is_its_vertex_mean_as_written(loaded: dict[str, Assembly]) -> None:
    rod = loaded["bent_rod"].moving
    design = examples.bent_rod()
    shift = np.asarray(design.vertices).mean(axis=0)
    np.testing.assert_allclose(rod.collision.bounds, design.bounds - shift, atol=1e-6)


def _sketchup_style_pyramid(path: Path) -> None:
    """A square pyramid as SketchUp writes COLLADA: one position and one face normal per
    corner, every face twice (both windings), its slanted edges again as lines with zero
    normals; Z_UP. Base corners (+-1, +-1, 0), apex (0, 0, 3)."""
    import collada
    from collada import source

    apex, base = np.array([0.0, 0.0, 3.0]), np.array([[1, 1, 0], [-1, 1, 0], [-1, -1, 0], [1, -1, 0]], float)
    faces = [np.array([base[i], base[(i + 1) % 4], apex]) for i in range(4)]
    faces += [base[[0, 2, 1]], base[[0, 3, 2]]]
    faces += [f[::-1] for f in faces]  # double-sided
    corners = np.vstack(faces)
    normals = np.vstack([np.repeat([np.cross(f[1] - f[0], f[2] - f[0])], 3, axis=0) for f in faces])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    line_ends = np.vstack([[b, apex] for b in base])
    positions = np.vstack([corners, line_ends])
    normals = np.vstack([normals, np.zeros((len(line_ends), 3))])
    doc = collada.Collada()
    doc.assetInfo.upaxis = collada.asset.UP_AXIS.Z_UP
    geom = collada.geometry.Geometry(doc, "g", "g", [source.FloatSource("p", positions.ravel(), ("X", "Y", "Z")),
                                                     source.FloatSource("n", normals.ravel(), ("X", "Y", "Z"))])
    inputs = source.InputList()
    inputs.addInput(0, "VERTEX", "#p")
    inputs.addInput(1, "NORMAL", "#n")
    tri = np.repeat(np.arange(len(corners)), 2)
    lines = np.repeat(np.arange(len(corners), len(positions)), 2)
    geom.primitives += [geom.createTriangleSet(tri, inputs, "m"), geom.createLineSet(lines, inputs, "m")]
    doc.geometries.append(geom)
    node = collada.scene.Node("n", children=[collada.scene.GeometryNode(geom, [])])
    doc.scenes.append(collada.scene.Scene("s", [node]))
    doc.scene = doc.scenes[0]
    doc.write(str(path))


def test_ompl_robot_centre_counts_vertices_as_assimp_lists_them(tmp_path: Path) -> None:
    """assimp joins a primitive's corners only when position and normal agree: with flat
    normals the apex (on 4 faces) counts 4 times per winding, a base corner 3 times (its
    two base triangles share a normal); the lines add each end once more. Mean height:
    (2 * 4 * 3 + 1 * 3) / (2 * 16 + 5) = 27 / 37, not the 3 / 5 of the five positions."""
    path = _tiny(tmp_path)
    _sketchup_style_pyramid(tmp_path / "robot.dae")
    a = read_ompl_cfg(path)
    assert len(a.moving.collision.faces) == 6 and a.moving.collision.is_watertight
    height = 27.0 / 37.0
    # Z-up (x, y, z) -> (x, z, -y): the apex (0, 0, 3) goes to (0, 3, 0), less the centre (0, h, 0)
    np.testing.assert_allclose(a.moving.collision.bounds, [[-1, -height, -1], [1, 3 - height, 1]], atol=1e-9)


def _sub(old: str, new: str) -> Callable[[str], str]:
    return lambda t: t.replace(old, new)


BAD_CFG = [
    ("missing theta", _sub("start.theta = 1.5707963267948966\n", ""), r"\[problem\] start.theta is missing"),
    ("not a number", _sub("start.x = 10", "start.x = ten"), r"start.x must be a number, got 'ten'"),
    ("not finite", _sub("start.x = 10", "start.x = nan"), r"start.x must be finite"),
    ("twice", _sub("start.x = 10", "start.x = 10\nstart.x = 11"), r"line 6: \[problem\] start.x is given twice"),
    ("not key value", _sub("start.x = 10", "start.x 10"), r"line 5: expected 'key = value'"),
    ("2-D", lambda t: "\n".join(x for x in t.splitlines() if not x.startswith(("start.z", "start.axis"))),
     r"a 2-D \(SE\(2\)\) problem"),
    ("control", _sub("threshold", "control = quadrotor\nthreshold"), r"a control problem"),
    ("missing robot", _sub("robot = robot.dae", "robot = gone.dae"), r"gone.dae: no such mesh file"),
    ("not collada", _sub("robot = robot.dae", "robot = robot.stl"), r"read with COLLADA \(.dae\) meshes"),
    ("garbage", _sub("robot = robot.dae", "robot = garbage.dae"), r"garbage.dae: cannot read the COLLADA"),
    ("part of the volume", _sub("volume.max.z = 150\n", ""), r"missing volume.max.z"),
    ("start outside", _sub("start.x = 10", "start.x = 1000"), r"start position .* lies outside the volume"),
    # issue 16: a wrong cause named ("start in collision" for an axis pycollada drops), numbers beyond their bounds
    ("unknown up axis", _sub("robot = robot.dae", "robot = w_up.dae"), r"w_up.dae: unknown <up_axis> 'W_UP'"),
    ("bad unit", _sub("robot = robot.dae", "robot = unit.dae"), r"unit.dae: <unit meter> must be a positive number"),
    ("volume 1e308", _sub("volume.max.x = 150", "volume.max.x = 1e308"),
     r"volume.max has a coordinate of 1e\+308 mm, beyond the limit of 1e\+06 mm"),
    ("theta", _sub("start.theta = 1.5707963267948966", "start.theta = 1e300"), r"start.theta is 1e\+300 rad, beyond"),
    ("name", _sub("name = tiny", "name = a<b"), r"\[problem\] name cannot be 'a<b'"),
    ("symlink loop", _sub("robot = robot.dae", "robot = loop.dae"), r"Too many levels of symbolic links"),
]


@pytest.mark.parametrize(("change", "message"), [(c, m) for _, c, m in BAD_CFG], ids=[i for i, _, _ in BAD_CFG])
def test_ompl_mistakes_are_one_line_input_errors(tmp_path: Path, change: Callable[[str], str], message: str) -> None:
    path = _tiny(tmp_path)
    (tmp_path / "robot.stl").write_text("solid x\nendsolid x\n")
    (tmp_path / "garbage.dae").write_text("<COLLADA><library_geometries>")
    box = trimesh.creation.box((4, 4, 4))
    _dae(trimesh.Trimesh(box.vertices, box.faces[:-2], process=False), tmp_path / "open.dae")
    _dae(box, tmp_path / "w_up.dae", up="W_UP")
    _dae(box, tmp_path / "unit.dae", up='Z_UP</up_axis><unit meter="abc"/><up_axis>Z_UP')
    (tmp_path / "loop.dae").symlink_to("loop.dae")
    path.write_text(change(CFG))
    with pytest.raises(InputError, match=message) as info:
        read_ompl_cfg(path)
    assert "\n" not in str(info.value)


def test_an_open_mesh_is_read_as_a_surface_and_an_open_robot_as_one(tmp_path: Path) -> None:
    """Real files hold open surfaces: a TOML static part and an OMPL.app robot of open
    triangles are read, and the kinds of mesh are known."""
    from treemission.assemblies.meshes import kinds

    _copy_peg(tmp_path)
    _open_box(tmp_path / "open.stl")
    a = read_toml_problem(_write(tmp_path, BASE.replace("block.stl", "open.stl")))
    solid = kinds(a.static[0].collision, "open.stl")
    assert solid.solid_count == 0 and solid.surface_count == 1 and len(solid.open_faces) == 11
    path = _tiny(tmp_path)
    box = trimesh.creation.box((4, 4, 4))
    _dae(trimesh.Trimesh(box.vertices, box.faces[:-2], process=False), tmp_path / "open.dae")
    path.write_text(CFG.replace("robot = robot.dae", "robot = open.dae"))
    robot = read_ompl_cfg(path).moving
    assert kinds(robot.collision, "open.dae").surface_count == 1 and robot.mass.mass > 0  # the hull's mass


def test_problem_files_are_dispatched_by_suffix(tmp_path: Path) -> None:
    cfg = load_assembly(problem_source(_tiny(tmp_path)))
    assert cfg.name == "tiny"
    with pytest.raises(InputError, match=r"unknown problem file type '.yaml'"):
        load_assembly(problem_source(_write(tmp_path, "x: 1", "p.yaml")))
