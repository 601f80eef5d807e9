"""SM-465 variants set with ``--set key=value``: the bearing-hole radius (and the start
derived from its play) and a lid with a rectangular opening on the open top."""

from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh

from treemission.assemblies import builtin
from treemission.assemblies.sm465.geometry import TransmissionSpec
from treemission.collision import AssemblyChecker
from treemission.errors import InputError
from treemission.model.assembly import Assembly
from treemission.spaces import MotionSpace, space_for

RADII = (40.0, 30.0, 26.0, 22.0)
HOLE_SIDES = TransmissionSpec().tessellation.hole_segments
DERIVED = {  # the start pose (x, y, z, theta, phi) each radius gets
    40.0: (80.0, 0.0, 250.0, math.pi / 2, 0.0),
    30.0: (80.0, 0.0, 250.0, math.pi / 2, 0.0),  # 12 mm of play: still the 10 mm lift
    26.0: (82.0, 0.0, 244.0, math.pi / 2, 0.0),  # 8 mm of play: +2 mm in x, lifted 4
    22.0: (82.0, 0.0, 242.0, math.pi / 2, 0.0),  # 4 mm of play: +2 mm in x, lifted 2
}
LID = {"lid": "true"}  # the defaults: 25 mm thick, a 240 x 150 mm opening
MAIN_BEARING_Z, COUNTER_BEARING_Z = 240.0, 125.0


@pytest.fixture(scope="module")
def variants() -> dict[str, tuple[Assembly, MotionSpace, AssemblyChecker]]:
    """Each variant built once: the radii and the lid."""
    out = {}
    for name, values in [*((f"r{r:g}", {"bearing_radius": f"{r:g}"}) for r in RADII), ("lid", LID)]:
        assembly = builtin("sm465", values)
        space = space_for(assembly)
        out[name] = (assembly, space, AssemblyChecker(assembly, space))
    return out


def _case(assembly: Assembly) -> trimesh.Trimesh:
    return next(p for p in assembly.static if p.name == "case").collision


def _pose(space: MotionSpace, assembly: Assembly, which: str) -> np.ndarray:
    placement = assembly.start if which == "start" else assembly.goal
    return space.to_poses(space.from_placement(placement)[None, :])[0]


# --- bearing radius -------------------------------------------------------------------

@pytest.mark.parametrize("radius", RADII)
def test_derived_start_and_goal_are_valid(variants: dict, radius: float) -> None:
    assembly, space, checker = variants[f"r{radius:g}"]
    for which in ("start", "goal"):
        placement = assembly.start if which == "start" else assembly.goal
        assert checker.is_valid(space.from_placement(placement)), which
    np.testing.assert_allclose(_pose(space, assembly, "start"), DERIVED[radius], atol=1e-9)
    np.testing.assert_allclose(_pose(space, assembly, "goal"), (0.0, 0.0, 512.5, 0.0, 0.0), atol=1e-9)


def test_the_start_note_explains_the_derived_start(variants: dict) -> None:
    note = variants["r26"][0].note("start")
    assert "2 mm in +x" in note and "lifted 4 mm" in note and "8 mm of play" in note and "x = 6" in note
    assert "lifted 10 mm" in variants["r30"][0].note("start")


@pytest.mark.parametrize("radius", RADII)
def test_the_bearing_holes_have_the_radius_asked_for(variants: dict, radius: float) -> None:
    """The hole polygon's corners lie on the true circle; the circle just inside its
    edges is open and just outside the circle is wall, in both end walls."""
    case = _case(variants[f"r{radius:g}"][0])
    verts = np.asarray(case.vertices)
    for zc in (MAIN_BEARING_Z, COUNTER_BEARING_Z):
        for face in (165.0, 140.0, -140.0, -165.0):
            on_face = verts[np.isclose(verts[:, 0], face)]
            dist = np.hypot(on_face[:, 1], on_face[:, 2] - zc)
            near = dist[dist < radius + 5.0]
            assert len(near) == HOLE_SIDES and np.allclose(near, radius, atol=1e-9)
    ang = np.linspace(0.0, 2 * np.pi, 256, endpoint=False)
    inradius = radius * math.cos(math.pi / HOLE_SIDES)
    for x in (152.5, -152.5):
        for zc in (MAIN_BEARING_Z, COUNTER_BEARING_Z):
            def ring(r: float, x: float = x, zc: float = zc) -> np.ndarray:
                return np.column_stack([np.full_like(ang, x), r * np.cos(ang), zc + r * np.sin(ang)])
            assert not case.contains(ring(inradius - 0.01)).any()
            assert case.contains(ring(radius + 0.01)).all()


@pytest.mark.parametrize(("values", "message"), [
    ({"bearing_radus": "26"}, "unknown sm465 setting 'bearing_radus'; settings: bearing_radius, lid, "
                              "lid_opening_x, lid_opening_y, lid_thickness"),
    ({"bearing_radius": "wide"}, "sm465 setting bearing_radius must be a number, got 'wide'"),
    ({"bearing_radius": "inf"}, "sm465 setting bearing_radius must be finite"),
    ({"bearing_radius": "18"}, "bearing_radius must be above the 18 mm shaft core and at most 55 mm, got 18"),
    ({"bearing_radius": "60"}, "bearing_radius must be above the 18 mm shaft core and at most 55 mm, got 60"),
    ({"lid": "yes please"}, "sm465 setting lid must be true or false, got 'yes please'"),
    ({"lid_opening_x": "180"}, "sm465 setting lid_opening_x needs lid=true"),
    ({"lid": "true", "lid_thickness": "0.5"}, "lid_thickness must be from 1 to 100 mm, got 0.5"),
    ({"lid": "true", "lid_opening_x": "135"}, "lid_opening_x must be from 140 mm (the mainshaft's 130 mm gear"),
    ({"lid": "true", "lid_opening_y": "205"}, "lid_opening_y must be from 140 mm"),
    ({"lid": "true", "lid_opening_x": "330"}, "to 320 mm (a 5 mm rim of the 330 mm lid), got 330"),
])
def test_bad_settings_are_refused_in_one_line(values: dict[str, str], message: str) -> None:
    with pytest.raises(InputError) as info:
        builtin("sm465", values)
    assert message in str(info.value)
    assert "\n" not in str(info.value)


def test_a_bearing_too_tight_for_the_derived_start_is_refused_before_the_search() -> None:
    from treemission.errors import PoseInCollisionError
    from treemission.model.source import AssemblySource
    from treemission.workflow import load_problem, plan

    problem = load_problem(AssemblySource(builtin="sm465", settings=(("bearing_radius", "20"),)))
    with pytest.raises(PoseInCollisionError, match=r"start pose \(82, 0, 241, .*closer than 1 mm"):
        plan(problem, 1)


@pytest.mark.slow
def test_the_readme_names_the_tightest_bearing_the_start_allows() -> None:
    """The derived start keeps the checker's 1 mm of clearance from a bearing radius of
    20.8 mm (measured with the current model: 20.79 mm is refused); the README said
    "about 20.1 mm"."""
    from pathlib import Path

    readme = (Path(__file__).parents[1] / "README.md").read_text(encoding="utf-8")
    assert "keeps less than the checker's 1 mm of clearance (below 20.8 mm) is refused" in readme
    for radius, valid in (("20.8", True), ("20.79", False)):
        assembly = builtin("sm465", {"bearing_radius": radius})
        space = space_for(assembly)
        checker = AssemblyChecker(assembly, space)
        start = space.from_placement(assembly.start)
        assert checker.is_valid(start) is valid, radius
        assert checker.is_free(start)  # refused for its clearance, not for a collision


def test_the_default_assembly_is_unchanged(sm465: Assembly, sm465_space: MotionSpace) -> None:
    np.testing.assert_allclose(_pose(sm465_space, sm465, "start"), (80.0, 0.0, 250.0, math.pi / 2, 0.0), atol=1e-9)
    np.testing.assert_allclose(_pose(sm465_space, sm465, "goal"), (0.0, 0.0, 512.5, 0.0, 0.0), atol=1e-9)
    assert sm465.volume.lower == (-250.0, -200.0, 62.5) and sm465.volume.upper == (250.0, 200.0, 572.5)
    assert "lifted 10 mm" in sm465.note("start") and "22 mm of play" in sm465.note("start")
    assert "lid" not in {r.label for p in sm465.static for r in p.regions}
    assert _case(sm465).bounds[1][2] == pytest.approx(325.0)


# --- lid ---------------------------------------------------------------------------------

def test_the_lid_is_in_the_case_mesh_with_its_opening(variants: dict) -> None:
    case = _case(variants["lid"][0])
    assert case.is_watertight and case.is_volume
    assert case.bounds[1][2] == pytest.approx(350.0)
    in_lid = np.array([[150.0, 0.0, 337.5], [-140.0, 50.0, 337.5], [0.0, 90.0, 337.5], [0.0, -90.0, 332.5],
                       [0.0, 78.0, 348.5]])
    in_opening = np.array([[0.0, 0.0, 337.5], [115.0, 70.0, 337.5], [-115.0, -70.0, 326.5], [0.0, 0.0, 357.5]])
    assert case.contains(in_lid).all()
    assert not case.contains(in_opening).any()


def test_the_lid_pieces_cover_the_case_exactly(variants: dict) -> None:
    assembly = variants["lid"][0]
    part = next(p for p in assembly.static if p.name == "case")
    assert part.pieces is not None and part.pieces.exact
    pieces = part.pieces.pieces
    lid = [p for p in pieces if p.name.startswith("case_lid_")]
    assert len(lid) == 4 and all(p.is_box for p in lid)
    assert all(p.mesh.is_convex and p.mesh.is_volume for p in pieces)
    rng = np.random.default_rng(1)
    pts = rng.uniform([-170, -110, 302.5], [170, 110, 357.5], size=(3000, 3))  # the lid and the walls' tops
    counts = sum(p.mesh.contains(pts).astype(int) for p in pieces)  # pieces overlap: in one or more
    assert np.array_equal(counts > 0, part.collision.contains(pts))
    assert "lid" in {r.label for r in part.regions}


def test_the_goal_is_above_the_lid_and_a_lid_contact_is_named(variants: dict) -> None:
    assembly, space, checker = variants["lid"]
    np.testing.assert_allclose(_pose(space, assembly, "goal"), (0.0, 0.0, 537.5, 0.0, 0.0), atol=1e-9)
    assert checker.is_valid(space.from_placement(assembly.goal))
    assert checker.is_valid(space.from_placement(assembly.start))
    assert assembly.volume.upper[2] == pytest.approx(597.5)
    # upright, its lower end face 2.5 mm into the lid and its core over the lid's +y strip
    q = space.from_poses(np.array([[0.0, 90.0, 492.5, 0.0, 0.0]]))[0]
    assert checker.colliding_parts(q) == ["case (lid)"]


def test_lid_settings_shape_the_lid(variants: dict) -> None:
    assembly = builtin("sm465", {"lid": "true", "lid_thickness": "10", "lid_opening_x": "300",
                                 "lid_opening_y": "160"})
    case = _case(assembly)
    assert case.bounds[1][2] == pytest.approx(335.0)
    assert not case.contains(np.array([[145.0, 0.0, 330.5]])).any()  # inside the 300 mm opening
    assert case.contains(np.array([[155.0, 0.0, 330.5], [0.0, 85.0, 330.5]])).all()
    space = space_for(assembly)
    np.testing.assert_allclose(_pose(space, assembly, "goal"), (0.0, 0.0, 522.5, 0.0, 0.0), atol=1e-9)


def test_small_play_makes_the_planner_step_fit_the_bearing_pocket() -> None:
    from treemission.assemblies import builtin
    from treemission.spaces import space_for

    assert builtin("sm465").step_size is None  # the default problem keeps the default steps
    tight = builtin("sm465", {"bearing_radius": "26"})
    assert tight.step_size == 8.0
    assert space_for(tight).settings.step_size == 8.0
