"""Four disassembly problems under ``problems/``, made by code: assemblies of several
removable parts whose geometry forces the order they come out in.

* ``box_lid_peg``: a box (fixed) with a lid resting 2 mm above its rim and a peg inside:
  the peg cannot leave until the lid is gone (order: lid, peg).
* ``pin_brackets``: a base with two brackets (fixed), a plate standing between them, and a
  square pin through both brackets and the plate: the pin must go first (translation
  only, R3), then the plate.
* ``ring_stack``: a square post on a base plate (fixed) and three square rings stacked
  on it, 2 mm apart: the top ring first, and so on down.
* ``burr``: a solid six-piece burr (sticks 2 x 2 x 6 units of 10 mm) with a solid key:
  the key slides out first, then the other five one by one; every piece translation only
  (R3). The design comes from :func:`find_burr` (a seeded search over how the burr's
  shared cells are split between the pieces) and is checked voxel by voxel
  (:func:`check_burr`): no two pieces share a cell, each piece is one connected solid,
  with all others in place only the key can escape by unit translations, and the rest
  then come apart one piece at a time, each escaping by unit translations while the
  others stay where they are assembled. Each piece's mesh is its voxels' union shrunk
  by half the gap (0.5 mm) on every face that borders another piece or the outside,
  so that pieces never touch; its exact convex pieces are the boxes of that solid.

Every part is a union of boxes, listed as its exact convex ``pieces``. Every removable
part sits at least twice its clearance from every other part. Every output is
deterministic: ``uv run python scripts/write_sequence_problems.py [FOLDER]`` writes the
same bytes every time (default ``problems``). Lengths are mm.
"""

from __future__ import annotations

import random
import sys
from collections import deque
from pathlib import Path

import manifold3d
import numpy as np
import trimesh

Box = tuple[tuple[float, float, float], tuple[float, float, float]]
Cell = tuple[int, int, int]

NAMES = ("box_lid_peg", "pin_brackets", "ring_stack", "burr")
"""The problems' folder names under ``problems/``."""

DIRECTIONS: tuple[Cell, ...] = ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))
"""Unit steps of a voxel piece."""


# --- meshes ------------------------------------------------------------------------------

def _cube(box: Box) -> manifold3d.Manifold:
    lo, hi = np.asarray(box[0], dtype=np.float64), np.asarray(box[1], dtype=np.float64)
    return manifold3d.Manifold.cube((hi - lo).tolist()).translate(lo.tolist())


def _trimesh(solid: manifold3d.Manifold) -> trimesh.Trimesh:
    """A manifold as a closed trimesh, vertices rounded to 1e-9 mm so the files do not
    depend on the last bits of a boolean's arithmetic."""
    m = solid.to_mesh()
    verts = np.round(np.asarray(m.vert_properties, dtype=np.float64)[:, :3], 9) + 0.0
    out = trimesh.Trimesh(verts, np.asarray(m.tri_verts, dtype=np.int64), process=True)
    trimesh.repair.fix_normals(out)
    return out


def union(boxes: list[Box]) -> trimesh.Trimesh:
    """The union of boxes (mm) as one closed mesh."""
    solid = _cube(boxes[0])
    for box in boxes[1:]:
        solid = solid + _cube(box)
    return _trimesh(solid)


def box_mesh(box: Box) -> trimesh.Trimesh:
    """One box as a closed mesh (a convex piece)."""
    return _trimesh(_cube(box))


def shifted(boxes: list[Box], by: tuple[float, float, float]) -> list[Box]:
    """``boxes`` moved by ``by`` (mm): a part's boxes in its own frame."""
    return [(tuple(a - b for a, b in zip(lo, by, strict=True)), tuple(a - b for a, b in zip(hi, by, strict=True)))
            for lo, hi in boxes]  # type: ignore[misc]


def _stl(mesh: trimesh.Trimesh) -> bytes:
    data = mesh.export(file_type="stl")
    assert isinstance(data, bytes)
    return data


def _fmt(values: tuple[float, ...] | list[float]) -> str:
    return "[" + ", ".join(f"{v:g}" for v in values) + "]"


def gap(a: list[Box], b: list[Box]) -> float:
    """Smallest distance (mm) between two unions of boxes (the largest per-axis gap of
    the closest pair of boxes, in Euclidean measure)."""
    best = np.inf
    for lo1, hi1 in a:
        for lo2, hi2 in b:
            d = np.maximum(0.0, np.maximum(np.subtract(lo2, hi1), np.subtract(lo1, hi2)))
            best = min(best, float(np.linalg.norm(d)))
    return best


class Part:
    """A part as world boxes (mm, non-overlapping), its frame origin (``origin``, world)
    and what its TOML table says besides mesh and pieces."""

    def __init__(self, name: str, boxes: list[Box], origin: tuple[float, float, float], keys: str = "") -> None:
        self.name, self.boxes, self.origin, self.keys = name, boxes, origin, keys


def write_problem(folder: Path, head: str, fixed: list[Part], removable: list[Part], tail: str,
                  clearance: float) -> Path:
    """Write ``folder/{folder.name}.toml`` and each part's mesh and box pieces (STL, in
    the part's own frame: its boxes less its origin); checks every removable part keeps
    at least twice ``clearance`` from every other part."""
    folder.mkdir(parents=True, exist_ok=True)
    parts = fixed + removable
    for r in removable:
        for other in parts:
            if other is not r:
                d = gap(r.boxes, other.boxes)
                if d < 2 * clearance:
                    raise AssertionError(f"{folder.name}: {r.name} is {d:g} mm from {other.name}, under "
                                         f"2 x {clearance:g} mm")
    text = [head.strip() + "\n"]
    for part in parts:
        local = shifted(part.boxes, part.origin)
        (folder / f"{part.name}.stl").write_bytes(_stl(union(local)))
        sub = folder / f"{part.name}_pieces"
        sub.mkdir(exist_ok=True)
        for old in sorted(sub.glob("*")):
            old.unlink()
        names = []
        for i, box in enumerate(local):
            (sub / f"{i:02d}.stl").write_bytes(_stl(box_mesh(box)))
            names.append(f'    "{sub.name}/{i:02d}.stl",\n')
        table = "[[static]]" if part in fixed else "[[removable]]"
        position = f"position = {_fmt(part.origin)}\n"
        text.append(f"\n{table}\nname = \"{part.name}\"\nmesh = \"{part.name}.stl\"\n{position}"
                    f"{part.keys.strip()}\npieces = [\n{''.join(names)}]\n")
    text.append("\n" + tail.strip() + "\n")
    path = folder / f"{folder.name}.toml"
    path.write_text("".join(text).replace("\n\n\n", "\n\n"), encoding="utf-8")
    return path


# --- box, lid and peg -----------------------------------------------------------------------

BOX_OUTER, BOX_WALL, BOX_FLOOR, BOX_HEIGHT = 60.0, 10.0, 5.0, 50.0
LID_GAP = 2.0
"""mm between the box's rim and the lid, and round the peg."""


def box_lid_peg(root: Path) -> Path:
    """problems/box_lid_peg: the box (fixed), its lid and the peg inside it."""
    h, w, f, top = BOX_OUTER / 2, BOX_WALL, BOX_FLOOR, BOX_HEIGHT
    box = Part("box", [((-h, -h, 0.0), (h, h, f)),
                       ((-h, -h, f), (-h + w, h, top)), ((h - w, -h, f), (h, h, top)),
                       ((-h + w, -h, f), (h - w, -h + w, top)), ((-h + w, h - w, f), (h - w, h, top))],
               (0.0, 0.0, 0.0), 'rgba = [0.45, 0.55, 0.75, 0.45]\ndensity = 2700')
    lid = Part("lid", [((-h, -h, top + LID_GAP), (h, h, top + LID_GAP + 6.0))], (0.0, 0.0, top + LID_GAP + 3.0),
               'density = 2700\nrgba = [0.85, 0.6, 0.2, 1]\nnote = "the lid rests 2 mm above the rim of the box"')
    peg_top = top - 3.0  # the peg stands 2 mm above the box's floor, 5 mm under the lid
    peg = Part("peg", [((-6.0, -6.0, f + LID_GAP), (6.0, 6.0, peg_top))], (0.0, 0.0, (f + LID_GAP + peg_top) / 2),
               'density = 7850\nrgba = [0.78, 0.22, 0.2, 1]\nnote = "the peg stands 2 mm above the floor of the box, '
               '5 mm under the lid"')
    head = '''# A box, its lid and a peg inside; written by scripts/write_sequence_problems.py.
[problem]
name = "box_lid_peg"
description = "A peg shut in a box by its lid: the lid comes off first, then the peg"
unit = "mm"'''
    tail = '''[goal]                                 # every part: wholly outside the box's space
outside = { lower = [-35, -35, -1], upper = [35, 35, 62] }

[planning]
resolution = 2
clearance = 0.25

[volume]
lower = [-100, -100, 0]
upper = [100, 100, 160]

[floor]
height = 0

[[camera]]
name = "overview"
position = [180, -220, 170]
target = [0, 0, 30]'''
    return write_problem(root / "box_lid_peg", head, [box], [lid, peg], tail, 0.25)


# --- a pin through two brackets and a plate -----------------------------------------------

PIN_HALF, HOLE_PLAY, PIN_Z = 5.0, 1.0, 45.0
"""The pin's half side (mm), the play round it in every hole (mm), its axis's height."""


def _holed_x(x0: float, x1: float, y: float, z0: float, z1: float) -> list[Box]:
    """Boxes of a slab x0..x1, -y..y, z0..z1 with a square hole along x round the pin."""
    a, lo, hi = PIN_HALF + HOLE_PLAY, PIN_Z - PIN_HALF - HOLE_PLAY, PIN_Z + PIN_HALF + HOLE_PLAY
    return [((x0, -y, z0), (x1, y, lo)), ((x0, -y, hi), (x1, y, z1)),
            ((x0, -y, lo), (x1, -a, hi)), ((x0, a, lo), (x1, y, hi))]


def pin_brackets(root: Path) -> Path:
    """problems/pin_brackets: base and brackets (fixed), the plate and the pin."""
    base = Part("base", [((-50.0, -20.0, 0.0), (50.0, 20.0, 10.0))], (0.0, 0.0, 0.0),
                'rgba = [0.45, 0.55, 0.75, 1]')
    left = Part("bracket_left", _holed_x(-35.0, -25.0, 20.0, 10.0, 60.0), (0.0, 0.0, 0.0),
                'rgba = [0.5, 0.6, 0.8, 0.5]')
    right = Part("bracket_right", _holed_x(25.0, 35.0, 20.0, 10.0, 60.0), (0.0, 0.0, 0.0),
                 'rgba = [0.5, 0.6, 0.8, 0.5]')
    pin = Part("pin", [((-50.0, -PIN_HALF, PIN_Z - PIN_HALF), (50.0, PIN_HALF, PIN_Z + PIN_HALF))],
               (0.0, 0.0, PIN_Z),
               'density = 7850\nrgba = [0.78, 0.22, 0.2, 1]\nspace = "R3"\ngoal = { position = [125, 0, 45] }\n'
               'note = "the pin passes both brackets and the plate with 1 mm of play all round"')
    plate = Part("plate", _holed_x(-5.0, 5.0, 18.0, 14.0, 60.0), (0.0, 0.0, 37.0),
                 'density = 2700\nrgba = [0.85, 0.6, 0.2, 1]\nnote = "the plate stands 4 mm above the base, held by '
                 'the pin"')
    head = '''# A pin through two brackets and a plate; written by scripts/write_sequence_problems.py.
[problem]
name = "pin_brackets"
description = "A plate held between two brackets by a pin: the pin slides out first, then the plate lifts out"
unit = "mm"'''
    tail = '''[goal]                                 # the plate: wholly outside the brackets' space
outside = { lower = [-55, -25, -1], upper = [55, 25, 66] }

[planning]
# The holes leave the pin 1 mm of play: this resolution keeps 0.2 mm of clearance.
resolution = 1
clearance = 0.2

[volume]
lower = [-150, -100, 0]
upper = [200, 100, 200]

[floor]
height = 0

[[camera]]
name = "overview"
position = [200, -260, 200]
target = [20, 0, 35]'''
    return write_problem(root / "pin_brackets", head, [base, left, right], [pin, plate], tail, 0.2)


# --- rings on a post -----------------------------------------------------------------------

RING_OUTER, RING_HOLE, RING_THICK, POST_HALF, RINGS = 20.0, 10.0, 8.0, 8.0, 3
"""Half sides (mm) of a ring's outline and hole, its thickness, the post's half side, the
number of rings: 2 mm of play round the post and 2 mm between rings."""


def ring_stack(root: Path) -> Path:
    """problems/ring_stack: the post (fixed) and its rings, listed top first."""
    post = Part("post", [((-40.0, -40.0, 0.0), (40.0, 40.0, 10.0)),
                         ((-POST_HALF, -POST_HALF, 10.0), (POST_HALF, POST_HALF, 90.0))],
                (0.0, 0.0, 0.0), 'rgba = [0.45, 0.55, 0.75, 1]')
    rings = []
    o, i = RING_OUTER, RING_HOLE
    for k in range(RINGS):
        z0 = 12.0 + k * (RING_THICK + 2.0)
        z1 = z0 + RING_THICK
        boxes: list[Box] = [((-o, -o, z0), (o, -i, z1)), ((-o, i, z0), (o, o, z1)),
                            ((-o, -i, z0), (-i, i, z1)), ((i, -i, z0), (o, i, z1))]
        colour = ("0.85, 0.6, 0.2", "0.78, 0.22, 0.2", "0.3, 0.6, 0.35", "0.6, 0.3, 0.7")[k]
        rings.append(Part(f"ring_{k + 1}", boxes, (0.0, -15.0, (z0 + z1) / 2),
                          f'density = 7850\nrgba = [{colour}, 1]\nnote = "ring {k + 1} from the bottom, 2 mm above '
                          f'{"the base" if k == 0 else "the ring below"}"'))
    head = '''# A stack of rings on a post; written by scripts/write_sequence_problems.py.
[problem]
name = "ring_stack"
description = "Three square rings on a square post: the top ring comes off first, and so on down"
unit = "mm"'''
    tail = '''[goal]                                 # every ring: wholly outside the post's space
outside = { lower = [-45, -45, -1], upper = [45, 45, 95] }

[planning]
resolution = 2
clearance = 0.25

[volume]
lower = [-120, -120, 0]
upper = [120, 120, 200]

[floor]
height = 0

[[camera]]
name = "overview"
position = [200, -240, 180]
target = [0, 0, 45]'''
    return write_problem(root / "ring_stack", head, [post], list(reversed(rings)), tail, 0.25)


# --- the six-piece burr ---------------------------------------------------------------------

BURR_UNIT, BURR_GAP = 10.0, 1.0
"""mm: the burr's voxel edge, and the gap between neighbouring pieces (each piece is
shrunk by half of it on every face it shares with another piece or the outside)."""

BURR_NAMES = ("X+", "X-", "Y+", "Y-", "Z+", "Z-")
"""The pieces by the axis they lie along and the side of the centre they lie on."""
BURR_KEY = "Y+"
"""The solid key."""


def nominal_sticks() -> dict[str, set[Cell]]:
    """The six sticks (2 x 2 x 6 cells, cell (i, j, k) = [i, i + 1] x [j, j + 1] x [k, k + 1]
    units) before any notch: pairs along x, y and z crossing in the centre."""
    r, inner, up, down = range(-3, 3), (-1, 0), (0, 1), (-2, -1)
    return {
        "X+": {(x, y, z) for x in r for y in inner for z in up},
        "X-": {(x, y, z) for x in r for y in inner for z in down},
        "Y+": {(x, y, z) for y in r for z in inner for x in up},
        "Y-": {(x, y, z) for y in r for z in inner for x in down},
        "Z+": {(x, y, z) for z in r for x in inner for y in up},
        "Z-": {(x, y, z) for z in r for x in inner for y in down},
    }


def connected(cells: set[Cell]) -> bool:
    """True when the cells form one face-connected solid."""
    if not cells:
        return False
    first = min(cells)
    seen, todo = {first}, [first]
    while todo:
        c = todo.pop()
        for d in DIRECTIONS:
            n = (c[0] + d[0], c[1] + d[1], c[2] + d[2])
            if n in cells and n not in seen:
                seen.add(n)
                todo.append(n)
    return len(seen) == len(cells)


ESCAPE = 8
"""Unit steps from home beyond which a piece has left the burr (its sticks are 6 long)."""


def escape_path(piece: set[Cell], others: list[set[Cell]]) -> list[Cell] | None:
    """The shortest sequence of unit translations (offsets from home) that takes ``piece``
    out of the burr with ``others`` fixed, or None when there is none (breadth first over
    offsets within :data:`ESCAPE` steps on every axis)."""
    occupied = set().union(*others) if others else set()
    cells = sorted(piece)
    start: Cell = (0, 0, 0)
    parent: dict[Cell, Cell | None] = {start: None}
    todo = deque([start])
    while todo:
        o = todo.popleft()
        if max(abs(v) for v in o) >= ESCAPE:
            path = [o]
            while parent[path[-1]] is not None:
                path.append(parent[path[-1]])  # type: ignore[arg-type]
            return path[::-1]
        for d in DIRECTIONS:
            n = (o[0] + d[0], o[1] + d[1], o[2] + d[2])
            if n in parent or any((c[0] + n[0], c[1] + n[1], c[2] + n[2]) in occupied for c in cells):
                continue
            parent[n] = o
            todo.append(n)
    return None


def removal_order(pieces: dict[str, set[Cell]]) -> list[str] | None:
    """Names in an order in which each piece escapes with the ones after it in place
    (the first that can, each time), or None when the pieces lock."""
    left, order = dict(pieces), []
    while left:
        free = [n for n in left if escape_path(left[n], [left[m] for m in left if m != n]) is not None]
        if not free:
            return None
        order.append(free[0])
        del left[free[0]]
    return order


def check_burr(pieces: dict[str, set[Cell]]) -> list[str]:
    """The burr's removal order after checking it (AssertionError otherwise): no cell in
    two pieces, every piece within its stick and connected, the key solid and the only
    piece that escapes with all others in place, and the rest coming apart one by one."""
    sticks = nominal_sticks()
    names = list(pieces)
    for a in names:
        assert pieces[a] <= sticks[a], f"{a} leaves its stick"
        assert connected(pieces[a]), f"{a} is not one solid"
        for b in names:
            assert a == b or not pieces[a] & pieces[b], f"{a} and {b} share a cell"
    assert pieces[BURR_KEY] == sticks[BURR_KEY], "the key is not solid"
    first = [n for n in names if escape_path(pieces[n], [pieces[m] for m in names if m != n]) is not None]
    assert first == [BURR_KEY], f"with all in place, these escape: {first}"
    rest = removal_order({n: p for n, p in pieces.items() if n != BURR_KEY})
    assert rest is not None, "without the key, the other five lock"
    return [BURR_KEY, *rest]


def find_burr(seed: int = 1, tries: int = 10_000) -> dict[str, set[Cell]]:
    """A solid burr (every cell of the sticks' union in exactly one piece) with a solid
    key: each cell shared by several sticks goes to one of them at random (seeded), the
    key's to the key, until :func:`check_burr` accepts the split."""
    sticks = nominal_sticks()
    owners: dict[Cell, list[str]] = {}
    for name in BURR_NAMES:
        for cell in sorted(sticks[name]):
            owners.setdefault(cell, []).append(name)
    rng = random.Random(seed)
    for _ in range(tries):
        pieces: dict[str, set[Cell]] = {n: set() for n in BURR_NAMES}
        for cell in sorted(owners):
            names = owners[cell]
            pieces[BURR_KEY if BURR_KEY in names else rng.choice(names)].add(cell)
        try:
            check_burr(pieces)
        except AssertionError:
            continue
        return pieces
    raise RuntimeError(f"no burr found in {tries} tries")


def shrunk_boxes(cells: set[Cell], unit: float = BURR_UNIT, gap_mm: float = BURR_GAP) -> list[Box]:
    """The piece's voxels' union (mm) shrunk by half the gap wherever it borders a cell
    not its own, as non-overlapping boxes: each voxel is cut into 3 x 3 x 3 boxes by the
    planes half a gap inside its faces, those that no other cell grown by half the gap
    reaches are kept, and neighbours are merged along x, then y, then z."""
    h = gap_mm / 2.0
    lo = np.min(np.array(sorted(cells)), axis=0) - 1
    hi = np.max(np.array(sorted(cells)), axis=0) + 2
    cuts = [sorted({v for i in range(int(lo[a]), int(hi[a]) + 1) for v in (i * unit, i * unit + h, (i + 1) * unit - h)})
            for a in range(3)]
    n = [len(c) - 1 for c in cuts]
    keep = np.zeros(n, dtype=bool)
    for i in range(n[0]):
        for j in range(n[1]):
            for k in range(n[2]):
                mid = np.array([(cuts[0][i] + cuts[0][i + 1]) / 2, (cuts[1][j] + cuts[1][j + 1]) / 2,
                                (cuts[2][k] + cuts[2][k + 1]) / 2])
                cell = tuple(int(v) for v in np.floor(mid / unit))
                if cell not in cells:
                    continue
                # kept when every cell within half a gap (L-infinity) of the box is the piece's
                keep[i, j, k] = _near(cuts, (i, j, k), unit, h) <= cells
    boxes: list[Box] = []
    used = np.zeros_like(keep)
    for k in range(n[2]):
        for j in range(n[1]):
            for i in range(n[0]):
                if not keep[i, j, k] or used[i, j, k]:
                    continue
                i1 = i
                while i1 + 1 < n[0] and keep[i1 + 1, j, k] and not used[i1 + 1, j, k]:
                    i1 += 1
                j1 = j
                while j1 + 1 < n[1] and np.all(keep[i:i1 + 1, j1 + 1, k] & ~used[i:i1 + 1, j1 + 1, k]):
                    j1 += 1
                k1 = k
                while k1 + 1 < n[2] and np.all(keep[i:i1 + 1, j:j1 + 1, k1 + 1] & ~used[i:i1 + 1, j:j1 + 1, k1 + 1]):
                    k1 += 1
                used[i:i1 + 1, j:j1 + 1, k:k1 + 1] = True
                boxes.append(((cuts[0][i], cuts[1][j], cuts[2][k]),
                              (cuts[0][i1 + 1], cuts[1][j1 + 1], cuts[2][k1 + 1])))
    return boxes


def _near(cuts: list[list[float]], index: tuple[int, int, int], unit: float, h: float) -> set[Cell]:
    """The cells that the fine box ``index`` reaches when grown by ``h`` (mm)."""
    lo = np.array([cuts[a][index[a]] for a in range(3)]) - h
    hi = np.array([cuts[a][index[a] + 1] for a in range(3)]) + h
    first = np.floor((lo + 1e-9) / unit).astype(int)
    last = np.floor((hi - 1e-9) / unit).astype(int)
    return {(x, y, z) for x in range(first[0], last[0] + 1) for y in range(first[1], last[1] + 1)
            for z in range(first[2], last[2] + 1)}


def burr(root: Path) -> Path:
    """problems/burr: the six pieces, every one removable and translation only."""
    pieces = find_burr()
    order = check_burr(pieces)
    colours = {"X+": "0.85, 0.6, 0.2", "X-": "0.75, 0.5, 0.15", "Y+": "0.78, 0.22, 0.2", "Y-": "0.6, 0.15, 0.15",
               "Z+": "0.3, 0.6, 0.35", "Z-": "0.2, 0.45, 0.3"}
    parts = []
    for name in order:
        cells = pieces[name]
        stick = np.array(sorted(nominal_sticks()[name]), dtype=np.float64)
        centre = tuple(float(v) for v in (stick.min(axis=0) + stick.max(axis=0) + 1) / 2 * BURR_UNIT)
        solid = "solid, the key" if name == BURR_KEY else f"{24 - len(cells)} of its 24 cells notched away"
        parts.append(Part(f"piece_{name[0].lower()}{'p' if name[1] == '+' else 'm'}", shrunk_boxes(cells),
                          centre,  # type: ignore[arg-type]
                          f'density = 700\nrgba = [{colours[name]}, 1]\nspace = "R3"\n'
                          f'note = "the {name} stick of the burr ({solid}), 1 mm from its neighbours"'))
    description = (f"A solid six-piece burr of 2 x 2 x 6 sticks ({BURR_UNIT:g} mm cells, every piece shrunk "
                   f"{BURR_GAP / 2:g} mm on each face it shares, a {BURR_GAP:g} mm gap between pieces): the solid key "
                   f"slides out first, then the others one by one, every piece translation only; pieces listed in "
                   f"the order they come out ({', '.join(order)})")
    head = f'''# A six-piece burr; written by scripts/write_sequence_problems.py.
[problem]
name = "burr"
description = "{description}"
unit = "mm"'''
    tail = '''[goal]                                 # every piece: wholly outside the burr's space
outside = { lower = [-32, -32, -32], upper = [32, 32, 32] }

[planning]
# 1 mm between pieces: a clearance under half the gap, and a resolution that tests the
# first samples of a motion at 0.4 mm.
resolution = 0.8
clearance = 0.2

[volume]
lower = [-130, -130, -130]
upper = [130, 130, 130]

[[camera]]
name = "overview"
position = [150, -180, 130]
target = [0, 0, 0]'''
    return write_problem(root / "burr", head, [], parts, tail, 0.2)


def write_sequence_problems(root: Path) -> list[Path]:
    """Write the four problems under ``root``; returns their files."""
    root = Path(root)
    return [box_lid_peg(root), pin_brackets(root), ring_stack(root), burr(root)]


def main(argv: list[str] | None = None) -> int:
    """``uv run python scripts/write_sequence_problems.py [FOLDER]``."""
    args = sys.argv[1:] if argv is None else argv
    for path in write_sequence_problems(Path(args[0] if args else "problems")):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
