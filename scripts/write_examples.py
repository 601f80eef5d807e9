"""The example problems under ``problems/``, made by code: three small removal problems
in treemission's TOML format and in OMPL.app's .cfg format, with their meshes.

* ``peg_in_hole`` (TOML, mm, R3xS2): a peg in an undercut blind hole; the hole's mouth, a
  15 mm long bore, leaves the peg 1 mm of radial play. The peg starts in the wider
  chamber below the mouth and comes out straight up. A valid state keeps the checker's
  fine margin of clearance: with the default 1 mm the mouth leaves the peg no room to
  move sideways, so the file sets a finer resolution (``[planning] resolution = 1``:
  a 0.5 mm margin).
* ``ring_on_hook`` (TOML, cm, SE3): a ring hangs on the arm of a hook whose tip turns up;
  it must be lifted and slid over the tip. The goal is a region: wholly outside a box
  round the hook. The ring's frame origin is on its rim, inside its material (a ring has
  an axis of symmetry, but not through a point of its material, which the collision
  checker's certification needs), so it is planned in SE(3).
* ``bent_rod`` (OMPL.app .cfg with Z-up COLLADA meshes, SE3): an L-shaped rod must pass
  a slot in a wall. The slot is lower than the rod is long, so the rod must turn its
  L flat to pass; no axis of symmetry makes that turn free. The rod's tube has rings of
  vertices every 3 mm along its long arm so that the mean of its vertices, which
  OMPL.app takes as the robot's origin, lies in the rod's material.

The block, the hook and the ring are not convex; their TOML files list exact convex
pieces (``pieces = [...]``, one mesh file each under ``{part}_pieces/``) so that MuJoCo
collides the solids themselves rather than an approximate decomposition. The peg is
convex, its own exact piece.

Every output is deterministic (no time stamps, no random ids): ``uv run python
scripts/write_examples.py [FOLDER]`` writes the same bytes every time (default folder
``problems``). Lengths are mm in this module.
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path
from typing import Any

import numpy as np
import trimesh

from treemission.assemblies.ompl_cfg import UP_AXIS_TO_Y_UP

SECTIONS = 24
"""Facets round a cylinder or a ring."""

PEG_RADIUS = 10.0
"""mm: the peg's vertices lie on this radius."""
PEG_PLAY = 1.0
"""mm of radial play in the hole's mouth: its flats lie PEG_RADIUS + PEG_PLAY from the axis."""
PEG_LENGTH = 40.0
CHAMBER_APOTHEM = 15.0
"""mm from the axis to the flats of the chamber below the mouth."""
BLOCK = (60.0, 60.0, 75.0)
"""The block's size (mm); it stands on the floor at z = 0."""
CHAMBER_Z = (10.0, 60.0)
MOUTH_Z = (60.0, 75.0)

ROD_HALF = 5.0
"""Half the side of the rod's square section (mm)."""
ROD_LONG = 60.0
"""mm along the long arm's centreline, from its free end to the bend."""
ROD_SHORT = 20.0
"""mm along the short arm's centreline, from the bend to its free end."""
WALL_HALF = 100.0
"""Half the wall's width and height (mm); it is 10 mm thick."""
SLOT_HALF = (30.0, 11.0)
"""Half the slot's width (x) and height (z), mm."""


def _box(lower: tuple[float, float, float], upper: tuple[float, float, float]) -> trimesh.Trimesh:
    lo, hi = np.asarray(lower), np.asarray(upper)
    box: trimesh.Trimesh = trimesh.creation.box(extents=hi - lo,
                                                transform=trimesh.transformations.translation_matrix((lo + hi) / 2))
    return box


def _prism(apothem: float, z0: float, z1: float) -> trimesh.Trimesh:
    """A right prism of SECTIONS sides along z whose flats lie ``apothem`` from the axis."""
    radius = apothem / math.cos(math.pi / SECTIONS)
    tf = trimesh.transformations.translation_matrix((0.0, 0.0, (z0 + z1) / 2))
    prism: trimesh.Trimesh = trimesh.creation.cylinder(radius=radius, height=z1 - z0, sections=SECTIONS, transform=tf)
    return prism


def _clean(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """Vertices rounded to 1e-9 mm and merged, so the written files do not depend on the
    last bits of a boolean's arithmetic."""
    out = trimesh.Trimesh(np.round(np.asarray(mesh.vertices), 9) + 0.0, np.asarray(mesh.faces), process=True)
    trimesh.repair.fix_normals(out)
    return out


def peg_block() -> trimesh.Trimesh:
    """The block with its undercut blind hole (world frame, on the floor z = 0)."""
    sx, sy, sz = BLOCK
    block = _box((-sx / 2, -sy / 2, 0.0), (sx / 2, sy / 2, sz))
    mouth = _prism(PEG_RADIUS + PEG_PLAY, MOUTH_Z[0] - 1.0, MOUTH_Z[1] + 1.0)
    chamber = _prism(CHAMBER_APOTHEM, *CHAMBER_Z)
    return _clean(trimesh.boolean.difference([block, mouth, chamber], engine="manifold"))


def _convex(points: np.ndarray) -> trimesh.Trimesh:
    """The convex hull of ``points`` rounded to 1e-9 mm, as a closed outward mesh."""
    hull: trimesh.Trimesh = trimesh.convex.convex_hull(np.round(np.asarray(points, dtype=np.float64), 9) + 0.0)
    return hull


def _polygon(apothem: float) -> np.ndarray:
    """The (SECTIONS, 2) corners of the prism section :func:`_prism` cuts, counter-clockwise
    from +x, rounded as :func:`_clean` rounds the block's vertices."""
    v = np.asarray(_prism(apothem, 0.0, 1.0).vertices)
    rim = v[np.linalg.norm(v[:, :2], axis=1) > 1e-9]
    rim = rim[rim[:, 2] > 0.5][:, :2]
    order = np.argsort(np.mod(np.arctan2(rim[:, 1], rim[:, 0]), 2 * math.pi))
    return np.asarray(np.round(rim[order], 9) + 0.0)


def _fan(apothem: float, half: float, z0: float, z1: float) -> list[trimesh.Trimesh]:
    """The square [-half, half]^2 minus the prism section of ``apothem``, from z0 to z1,
    as SECTIONS convex prisms: each lies between one edge of the section and the square,
    bounded by the rays from the axis through the edge's two corners. The corners lie
    every 360/SECTIONS degrees from +x, so with SECTIONS a multiple of 8 the rays through
    45, 135, ... degrees meet the square's corners and no piece holds a corner inside."""
    assert SECTIONS % 8 == 0
    corners = _polygon(apothem)
    out = []
    for k in range(SECTIONS):
        a, b = corners[k], corners[(k + 1) % SECTIONS]
        ends = [p * half / np.max(np.abs(p)) for p in (a, b)]  # where the rays meet the square
        section = np.array([a, b, *ends])
        out.append(_convex(np.vstack([np.column_stack([section, np.full(4, z)]) for z in (z0, z1)])))
    return out


def peg_block_pieces() -> list[trimesh.Trimesh]:
    """The block's solid as exact convex pieces: a slab under the chamber, a fan of prisms
    round the chamber and another round the mouth."""
    sx, sy, sz = BLOCK
    assert sx == sy
    slab = _box((-sx / 2, -sy / 2, 0.0), (sx / 2, sy / 2, CHAMBER_Z[0]))
    chamber = _fan(CHAMBER_APOTHEM, sx / 2, *CHAMBER_Z)
    mouth = _fan(PEG_RADIUS + PEG_PLAY, sx / 2, MOUTH_Z[0], sz)
    return [_convex(slab.vertices), *chamber, *mouth]


def peg() -> trimesh.Trimesh:
    """The peg, its axis +z through its centre (part frame)."""
    mesh: trimesh.Trimesh = trimesh.creation.cylinder(radius=PEG_RADIUS, height=PEG_LENGTH, sections=SECTIONS)
    return _clean(mesh)


HOOK_ARM_Z = 100.0
"""mm: height of the hook arm's axis; its 8 mm square section spans z 96 to 104."""


def hook() -> trimesh.Trimesh:
    """A post on the floor, an arm along +x at z = 100 and a tip turned up at its end."""
    post = _box((-8.0, -4.0, 0.0), (0.0, 4.0, 104.0))
    arm = _box((-4.0, -4.0, 96.0), (60.0, 4.0, 104.0))
    tip = _box((52.0, -4.0, 100.0), (60.0, 4.0, 116.0))
    return _clean(trimesh.boolean.union([post, arm, tip], engine="manifold"))


def hook_pieces() -> list[trimesh.Trimesh]:
    """The hook's solid as three boxes that do not overlap: post, arm beyond it, tip above it."""
    return [_convex(_box(lo, hi).vertices) for lo, hi in (
        ((-8.0, -4.0, 0.0), (0.0, 4.0, 104.0)),
        ((0.0, -4.0, 96.0), (60.0, 4.0, 104.0)),
        ((52.0, -4.0, 104.0), (60.0, 4.0, 116.0)))]


RING_MAJOR, RING_MINOR = 19.0, 4.0
"""mm: the ring's centreline radius and tube radius (15 mm free inside)."""


def ring() -> trimesh.Trimesh:
    """The ring, axis +z, its centre at (-19, 0, 0): the part frame's origin is on the
    centreline of its tube."""
    torus = trimesh.creation.torus(RING_MAJOR, RING_MINOR, major_sections=SECTIONS, minor_sections=8)
    return _clean(torus.apply_translation((-RING_MAJOR, 0.0, 0.0)))


def ring_pieces() -> list[trimesh.Trimesh]:
    """The ring's solid as SECTIONS convex pieces, one per facet step round its axis: the
    hull of two neighbouring (octagonal) cross-sections, whose side faces are the
    ring's own planar trapezoids."""
    v = np.asarray(ring().vertices)
    turn = np.mod(np.arctan2(v[:, 1], v[:, 0] + RING_MAJOR), 2 * math.pi)
    step = np.round(turn / (2 * math.pi / SECTIONS)).astype(int) % SECTIONS
    return [_convex(v[(step == k) | (step == (k + 1) % SECTIONS)]) for k in range(SECTIONS)]


def _tube(rings: list[np.ndarray]) -> trimesh.Trimesh:
    """A closed tube through square rings (each (4, 3), corners in the same order)."""
    vertices = np.vstack(rings)
    faces = []
    for i in range(len(rings) - 1):
        a, b = 4 * i, 4 * (i + 1)
        for k in range(4):
            k1 = (k + 1) % 4
            faces += [[a + k, a + k1, b + k1], [a + k, b + k1, b + k]]
    last = 4 * (len(rings) - 1)
    faces += [[0, 2, 1], [0, 3, 2], [last, last + 1, last + 2], [last, last + 2, last + 3]]
    mesh = trimesh.Trimesh(vertices, np.asarray(faces), process=True)
    trimesh.repair.fix_normals(mesh)
    return mesh


def bent_rod() -> trimesh.Trimesh:
    """The L-shaped rod of square section (mm): the long arm along +z from z = 0 to the
    bend at z = 60, the short arm along +x from the bend to x = 20. Rings of vertices lie
    every 3 mm along the long arm and every 5 mm along the short one, clear of the
    mitred bend."""
    h = ROD_HALF
    square = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]  # (u, v): u in the bend's plane, v along y
    rings = [np.array([(u * h, v * h, z) for u, v in square]) for z in np.arange(0.0, ROD_LONG - h, 3.0)]
    rings.append(np.array([(u * h, v * h, ROD_LONG - u * h) for u, v in square]))  # the mitre
    rings += [np.array([(x, v * h, ROD_LONG - u * h) for u, v in square]) for x in np.arange(2 * h, ROD_SHORT + 1, 5.0)]
    return _tube(rings)


def slotted_wall() -> trimesh.Trimesh:
    """A wall in the plane y = 0, 10 mm thick, with a slot 60 mm wide and 22 mm high."""
    wall = _box((-WALL_HALF, -5.0, -WALL_HALF), (WALL_HALF, 5.0, WALL_HALF))
    sx, sz = SLOT_HALF
    slot = _box((-sx, -6.0, -sz), (sx, 6.0, sz))
    return _clean(trimesh.boolean.difference([wall, slot], engine="manifold"))


def collada_z_up(mesh: trimesh.Trimesh) -> bytes:
    """``mesh`` (given in the Y-up frame OMPL.app plans in) as a Z_UP COLLADA file whose
    coordinates assimp turns back into it; written by trimesh's exporter, with its time
    stamps and random ids replaced by fixed ones."""
    file_frame = mesh.copy()
    file_frame.vertices = np.asarray(mesh.vertices) @ UP_AXIS_TO_Y_UP["Z_UP"]  # inverse of v -> M v
    text = trimesh.exchange.dae.export_collada(file_frame).decode("utf-8")
    text = re.sub(r"<created>[^<]*</created>", "<created>2026-01-01T00:00:00</created>", text)
    text = re.sub(r"<modified>[^<]*</modified>", "<modified>2026-01-01T00:00:00</modified>", text)
    text = text.replace("<up_axis>Y_UP</up_axis>", "<up_axis>Z_UP</up_axis>")
    ids: dict[str, str] = {}
    text = re.sub(r"\b[0-9a-f]{32}\b", lambda m: ids.setdefault(m.group(0), f"id{len(ids)}"), text)
    return text.encode("utf-8")


def _export(mesh: trimesh.Trimesh, file_type: str, **kwargs: Any) -> bytes:
    """``mesh`` in a mesh file format, as bytes."""
    data = mesh.export(file_type=file_type, **kwargs)
    if isinstance(data, str):
        return data.encode("utf-8")
    if not isinstance(data, bytes):
        raise TypeError(f"trimesh exported {file_type} as {type(data).__name__}")
    return data


def _write_pieces(folder: Path, name: str, pieces: list[trimesh.Trimesh], file_type: str,
                  **kwargs: Any) -> str:
    """Write ``pieces`` as ``{name}_pieces/NN.{file_type}`` under ``folder``; returns the
    TOML list of their paths, one a line."""
    sub = folder / f"{name}_pieces"
    sub.mkdir(parents=True, exist_ok=True)
    for old in sub.glob("*"):
        old.unlink()
    names = []
    for i, piece in enumerate(pieces):
        (sub / f"{i:02d}.{file_type}").write_bytes(_export(piece, file_type, **kwargs))
        names.append(f'"{sub.name}/{i:02d}.{file_type}"')
    return "[\n" + "".join(f"    {n},\n" for n in names) + "]"


def _fmt(values: tuple[float, ...] | list[float]) -> str:
    return "[" + ", ".join(f"{v:g}" for v in values) + "]"


PEG_START_Z = CHAMBER_Z[0] + 5.0 + PEG_LENGTH / 2
"""The peg's centre at the start: 5 mm above the chamber's floor (its top is 5 mm below the mouth)."""
PEG_GOAL_Z = BLOCK[2] + PEG_LENGTH / 2 + 15.0
"""The peg's centre at the goal: 15 mm above the block."""


PEG_RESOLUTION = 1.0
"""mm: the peg problem's collision resolution; the clearance kept, half of it, is less
than the mouth's play."""


def write_peg_in_hole(folder: Path) -> Path:
    """problems/peg_in_hole: peg.toml, block.stl, peg.stl."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "block.stl").write_bytes(_export(peg_block(), "stl"))
    (folder / "peg.stl").write_bytes(_export(peg(), "stl"))
    block_pieces = _write_pieces(folder, "block", peg_block_pieces(), "stl")
    toml = f'''# A peg in an undercut blind hole; written by treemission.assembly.examples.
[problem]
name = "peg_in_hole"
description = "A peg comes out of a blind hole whose 15 mm long mouth leaves it 1 mm of radial play"
unit = "mm"

[[static]]
name = "block"
mesh = "block.stl"
rgba = [0.45, 0.55, 0.75, 0.35]
# Exact convex pieces for MuJoCo: a slab under the chamber and fans of prisms round the
# chamber and the mouth.
pieces = {block_pieces}

[moving]
name = "peg"
mesh = "peg.stl"
density = 7850
axis = [0, 0, 1]

[start]
position = [0, 0, {PEG_START_Z:g}]
note = "the peg stands in the chamber below the mouth, 5 mm above its floor and 5 mm below the mouth"

[goal]
position = [0, 0, {PEG_GOAL_Z:g}]

[planning]
# The mouth leaves 1 mm of radial play; this resolution keeps {PEG_RESOLUTION / 2:g} mm of clearance.
resolution = {PEG_RESOLUTION:g}

[volume]
lower = [-60, -60, 20]
upper = [60, 60, 160]

[floor]
height = 0

[[camera]]
name = "overview"
position = [220, -260, 210]
target = [0, 0, 60]
'''
    path = folder / "peg.toml"
    path.write_text(toml, encoding="utf-8")
    return path


RING_START = (30.0, 0.0, HOOK_ARM_Z - 8.0 - RING_MAJOR)
"""mm: the ring's origin (the bottom of its rim) at the start; its centre 8 mm below the arm's axis."""
RING_GOAL_BOX = ((-20.0, -30.0, -1.0), (70.0, 30.0, 130.0))
"""mm: the ring must end wholly outside this box round the hook."""
RING_VOLUME = ((-40.0, -60.0, 20.0), (140.0, 60.0, 170.0))


def write_ring_on_hook(folder: Path) -> Path:
    """problems/ring_on_hook: ring_on_hook.toml (in cm), hook.obj, ring.ply."""
    folder.mkdir(parents=True, exist_ok=True)
    cm = 0.1
    (folder / "hook.obj").write_bytes(_export(hook().apply_scale(cm), "obj", include_normals=False,
                                              include_texture=False))
    (folder / "ring.ply").write_bytes(_export(ring().apply_scale(cm), "ply", encoding="ascii"))
    hook_pieces_list = _write_pieces(folder, "hook", [p.apply_scale(cm) for p in hook_pieces()], "obj",
                                     include_normals=False, include_texture=False)
    ring_pieces_list = _write_pieces(folder, "ring", [p.apply_scale(cm) for p in ring_pieces()], "ply",
                                     encoding="ascii")
    start = tuple(v * cm for v in RING_START)
    lower, upper = (tuple(v * cm for v in corner) for corner in RING_GOAL_BOX)
    vol_lo, vol_hi = (tuple(v * cm for v in corner) for corner in RING_VOLUME)
    toml = f'''# A ring to lift off a hook; written by treemission.assembly.examples. Lengths in cm.
[problem]
name = "ring_on_hook"
description = "A ring hanging on a hook must be lifted over the hook's upturned tip"
unit = "cm"

[[static]]
name = "hook"
mesh = "hook.obj"
rgba = [0.55, 0.55, 0.6, 1]
pieces = {hook_pieces_list}  # exact convex pieces for MuJoCo: post, arm, tip

[moving]
name = "ring"
mesh = "ring.ply"
density = 7850
rgba = [0.85, 0.65, 0.2, 1]
# Exact convex pieces for MuJoCo: the hull of each two neighbouring cross-sections.
pieces = {ring_pieces_list}

[start]
# The ring's axis along the arm (+x); its frame origin, on the rim, at the bottom.
position = {_fmt(start)}
rotation = {{ axis = [0, 1, 0], angle = 90 }}
note = "the ring hangs round the arm, its centre 8 mm below the arm's axis; the tip is higher than its inside"

[goal]
outside = {{ lower = {_fmt(lower)}, upper = {_fmt(upper)} }}
note = "anywhere wholly outside a box round the hook"

[volume]
lower = {_fmt(vol_lo)}
upper = {_fmt(vol_hi)}

[floor]
height = 0

[[camera]]
name = "overview"
position = [22, -26, 18]
target = [3, 0, 9]
fovy = 40
'''
    path = folder / "ring_on_hook.toml"
    path.write_text(toml, encoding="utf-8")
    return path


ROD_OFFSET = (40.0, 30.0, -20.0)
"""mm: where the rod's mesh is written, away from the origin: OMPL.app centres it anyway."""
ROD_START_X = -5.5
"""mm: x of the rod's origin, which centres its 25 mm wide L in the slot when flat."""


def write_bent_rod(folder: Path) -> Path:
    """problems/bent_rod: bent_rod.cfg, bent_rod_env.dae, bent_rod_robot.dae."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "bent_rod_env.dae").write_bytes(collada_z_up(slotted_wall()))
    (folder / "bent_rod_robot.dae").write_bytes(collada_z_up(bent_rod().apply_translation(ROD_OFFSET)))
    cfg = f'''# An L-shaped rod must turn flat to pass a slot in a wall; written by treemission.assembly.examples.
# OMPL.app's format: positions of the robot's centre (the mean of its vertices), rotations
# as theta (rad) about an axis, meshes Z-up COLLADA (OMPL.app plans in their Y-up reading).
[problem]
name = bent_rod
world = bent_rod_env.dae
robot = bent_rod_robot.dae
start.x = {ROD_START_X:g}
start.y = -60
start.z = 0
start.theta = 1.5707963267948966
start.axis.x = 0
start.axis.y = 0
start.axis.z = 1
goal.x = {ROD_START_X:g}
goal.y = 60
goal.z = 0
goal.theta = 0
goal.axis.x = 1
goal.axis.y = 0
goal.axis.z = 0
volume.min.x = -40
volume.min.y = -90
volume.min.z = -40
volume.max.x = 40
volume.max.y = 90
volume.max.z = 40

[benchmark]
time_limit = 30.0
mem_limit = 1000.0
run_count = 10

[planner]
rrtconnect =
'''
    path = folder / "bent_rod.cfg"
    path.write_text(cfg, encoding="utf-8")
    return path


README = """# Example problems

Three small removal problems, made by `uv run python scripts/write_examples.py problems`
(which says how each is built), and six problems of the kinds of OMPL.app's published
rigid-body benchmarks, made by `uv run python scripts/write_problems.py problems`; the
test suite checks that these files are what the scripts write. They are this project's own work,
under its licence; no OMPL.app mesh is here (those may not be redistributed).

- `peg_in_hole/peg.toml` (TOML, mm, STL meshes; R3xS2): a peg 20 mm across and 40 mm long
  comes straight up out of a blind hole whose 15 mm long mouth leaves it 1 mm of radial
  play.
- `ring_on_hook/ring_on_hook.toml` (TOML, cm, OBJ and PLY meshes; SE3): a ring 46 mm
  across is lifted over the upturned tip of a hook; the goal is a region, wholly
  outside a box round the hook.
- `bent_rod/bent_rod.cfg` (OMPL.app's format, Z-up COLLADA meshes; SE3): an L-shaped rod
  of 10 mm square section must turn to pass a 60 x 22 mm slot in a wall.

The peg's mouth leaves exactly the checker's default clearance margin (1 mm), so
`peg.toml` sets `[planning] resolution = 1` (a 0.5 mm margin). The block, the hook
and the ring come with exact convex pieces for MuJoCo (the `*_pieces/` folders). Try one
with
`treemission plan --problem problems/bent_rod/bent_rod.cfg`.

## Six problems of OMPL.app's kinds

`window`, `cubicles`, `twist`, `tubes`, `house` and `maze` are problems of the kinds of
OMPL.app's six published rigid-body benchmarks (Easy, cubicles, Twistycool, alpha-1.5,
Home and Abstract), this project's own (scripts/write_problems.py says how each is
built; tests/test_problem_analogs.py checks the bytes, the meshes' kinds and the paths).
Each folder holds

- `NAME.cfg` in OMPL.app's format (with `[benchmark]` and `[planner] rrtconnect =`) and
  its meshes `NAME_env.dae` and `NAME_robot.dae`, written as users' files are: Z-up
  COLLADA, several `<geometry>` elements, triangle soups (every triangle its own three
  vertices and one flat normal), a zero-area triangle in each geometry, lengths in no
  stated unit (treemission reads them as mm; the scales run from tens to thousands);
- `NAME.toml` with `NAME_env.obj` and `NAME_robot.ply`: the same problem in treemission's
  format, in the Y-up frame OMPL.app plans in (assimp turns a Z-up file's (x, y, z) into
  (x, z, -y)), the robot's mesh centred on the mean of its vertices as OMPL.app centres
  it;
- `witness.json`: a path from the start to the goal, SE3 poses `x y z qw qx qy qz` in that
  Y-up frame with linear and SLERP motions between them, free at zero clearance on
  `scripts/witness.py`'s dense check: python-fcl's triangle test at steps where no point
  of the robot moves more than a twentieth of its thinnest part, and no vertex of either
  solid inside a closed box of the other.

Like users' files, the meshes need not enclose solids: the walls of `window`, `cubicles`
and `twist` are single open quads of no thickness; the closed boxes of `tubes`, `house`
and `maze` overlap, so their union is no manifold. Every robot is made of closed boxes
that overlap.

- `window` (OMPL.app's Easy; scale: tens): a wall 120 across of four open quads round a
  19 x 15 window, a closed sill box under it; an L of two overlapping boxes, 12 x 9 x 3,
  passes through, turning on the way. 22 and 26 triangles (environment, robot).
- `cubicles` (cubicles; thousands): an office 9000 x 6000 all of open quads: a floor,
  outer walls 2000 high and six cubicles 3000 x 2500 of partitions 1500 high, each with a
  1500 wide opening onto an aisle; a chair of five overlapping boxes, 600 x 600 x 960,
  goes from the south-west cubicle to the north middle one, the volume keeping it below
  the partitions' tops. 45 and 64 triangles.
- `twist` (Twistycool; hundreds): a wall 1200 across of open quads with a 155 x 62 slot,
  closed posts at its ends; a bar 200 long of 20 square section with two crosspieces 80
  long at right angles to each other, one near each end: the back one passes only after
  a quarter turn about the bar with the bar in the slot. 34 and 38 triangles.
- `tubes` (alpha-1.5; tens): two linked rings of square tube 4 thick, each of overlapping
  closed boxes; the static one, 36 across, is split by a gap of 6.2 (1.55 tubes), the
  moving one, a closed ring 18 across, hangs tilted round the split side's lower stub. It
  turns upright, slides to the gap and passes its own tube through. 62 and 50 triangles.
- `house` (Home; thousands): a house 10000 x 8000 x 2600 of 21 closed boxes overlapping at
  every corner: floor and ceiling slabs, outer walls, two crossing inner walls with four
  doorways 1075 x 2000, furniture; a table of a top and four legs (overlapping boxes),
  1600 x 900 x 760, is carried lengthwise through two doors from the south-west room to
  the north-east one. 255 and 62 triangles.
- `maze` (Abstract; hundreds): a 5 x 5 x 5 block maze, each solid cell a closed box 2
  larger on every side than its 100 cell (neighbours overlap), in a shell of six
  overlapping slabs; one winding passage of 53 cells, touching itself nowhere, turns 22
  times about every axis. An L of two boxes 24 thick, arms 110 and 80, longer than a cell
  is wide, goes from one end to the other. 938 and 26 triangles.

The maze's witness was found by `scripts/find_witness.py` (OMPL's RRTConnect between
states lying along each straight run of the passage, under the dense check, then
shortcuts). The maze's slabs reach out by different amounts so that no two share an
edge: with one extent their outer faces meet edge to edge in a closed cube that is no
box's, and treemission's solid finder takes that cube for a solid (the test suite keeps
that case as an expected failure). Try one with
`treemission plan --problem problems/twist/twist.cfg`; the README's table "Measured on
the six analogues" gives what treemission and OMPL make of them.
"""
"""problems/README.md."""


def write_examples(root: Path) -> list[Path]:
    """Write the three example problems and a README under ``root``; returns the
    problem files."""
    root = Path(root)
    paths = [write_peg_in_hole(root / "peg_in_hole"), write_ring_on_hook(root / "ring_on_hook"),
             write_bent_rod(root / "bent_rod")]
    (root / "README.md").write_text(README, encoding="utf-8")
    return paths


def main(argv: list[str] | None = None) -> int:
    """``uv run python scripts/write_examples.py [FOLDER]``."""
    args = sys.argv[1:] if argv is None else argv
    for path in write_examples(Path(args[0] if args else "problems")):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())


__all__ = ["bent_rod", "collada_z_up", "hook", "hook_pieces", "main", "peg", "peg_block", "peg_block_pieces", "ring",
           "ring_pieces", "slotted_wall", "write_bent_rod", "write_examples", "write_peg_in_hole", "write_ring_on_hook"]
