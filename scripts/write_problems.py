"""Six rigid-body problems of the kinds OMPL.app publishes, as users have them: a ``.cfg``
file, Z-up COLLADA meshes written as triangle soups, a treemission TOML file with OBJ and
PLY soups of the same problem, and a witness path that proves each solvable.

    uv run python scripts/write_problems.py [FOLDER]      # default: problems

Every problem is designed here in the COLLADA files' own Z-up frame (the "file frame").
OMPL.app plans in assimp's Y-up reading of it, (x, y, z) -> (x, z, -y) (the "world
frame"): the .cfg's start, goal and volume, the TOML file and its meshes, and the
witnesses are all in the world frame. The robot's frame origin is the mean of its
vertices as assimp lists them (a primitive's corners joined when position and normal
agree); each robot is made of boxes with flat normals and its zero-area triangles reuse
corners it already has, so that mean is the mean of its boxes' centres, a round point.

The meshes hold, on purpose, what real files hold: several ``<geometry>`` elements; no
shared vertices (every triangle its own three corners); walls that are open surfaces
(single quads, no thickness); a few zero-area triangles; closed boxes that overlap each
other; lengths in no stated unit. The bytes are fixed (no time stamps, numbers written
as given), so the test suite can check that the committed files are what this writes.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from treemission.geometry import rotations

FILE_TO_WORLD = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
"""assimp's turn of a Z_UP COLLADA file into the Y-up frame OMPL.app plans in."""

NAMES = ("window", "cubicles", "twist", "tubes", "house", "maze")
"""The six problems, in the order of OMPL.app's Easy, cubicles, Twistycool, alpha-1.5,
Home and Abstract."""


# --------------------------------------------------------------------------- geometry


ENVIRONMENT_RGBA = (0.6, 0.6, 0.65, 0.3)
"""The environment's colour in the TOML files: see-through, so that the video shows the
robot inside the house's rooms and the tubes."""


@dataclass
class Geometry:
    """One COLLADA ``<geometry>``: its triangles (m, 3, 3) and one flat normal each (m, 3)."""

    name: str
    triangles: np.ndarray
    normals: np.ndarray


@dataclass(frozen=True)
class Block:
    """A closed box: centre (3,), axes (3, 3) as columns, half sides (3,)."""

    centre: np.ndarray
    axes: np.ndarray
    half: np.ndarray

    def corners(self) -> np.ndarray:
        """The 8 corners (8, 3), index bit k set meaning + along axis k."""
        signs = np.array([[(i >> k & 1) * 2 - 1 for k in range(3)] for i in range(8)], dtype=np.float64)
        return self.centre + (signs * self.half) @ self.axes.T

    def faces(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """The 6 faces as (4 corners counter-clockwise seen from outside, outward normal)."""
        c = self.corners()
        out = []
        for k in range(3):
            j, i = (k + 1) % 3, (k + 2) % 3
            for side in (0, 1):
                base = side << k
                ring = [base, base | 1 << j, base | 1 << j | 1 << i, base | 1 << i]
                normal = self.axes[:, k] * (1.0 if side else -1.0)
                quad = c[ring]
                if np.dot(np.cross(quad[1] - quad[0], quad[2] - quad[0]), normal) < 0:
                    quad = quad[::-1]
                out.append((quad, normal))
        return out


def box(lower: tuple[float, float, float], upper: tuple[float, float, float]) -> Block:
    """An axis-aligned closed box from ``lower`` to ``upper``."""
    lo, hi = np.asarray(lower, dtype=np.float64), np.asarray(upper, dtype=np.float64)
    assert np.all(hi > lo), (lower, upper)
    return Block((lo + hi) / 2, np.eye(3), (hi - lo) / 2)


def axis_turn(axis: tuple[float, float, float], degrees: float) -> np.ndarray:
    """The rotation matrix of a turn by ``degrees`` about ``axis``."""
    return rotations.to_matrix(rotations.from_axis_angle(np.asarray(axis, dtype=np.float64), math.radians(degrees)))


class Soup:
    """Triangles with flat normals, collected quad by quad and box by box."""

    def __init__(self) -> None:
        self.triangles: list[np.ndarray] = []
        self.normals: list[np.ndarray] = []

    def triangle(self, a: np.ndarray, b: np.ndarray, c: np.ndarray, normal: np.ndarray) -> None:
        self.triangles.append(np.array([a, b, c], dtype=np.float64))
        self.normals.append(np.asarray(normal, dtype=np.float64))

    def quad(self, corners: np.ndarray, normal: np.ndarray | None = None) -> None:
        """A planar quad (4, 3), corners counter-clockwise seen from its normal's side,
        as the two triangles (0, 1, 2) and (0, 2, 3)."""
        q = np.asarray(corners, dtype=np.float64)
        n = np.cross(q[1] - q[0], q[2] - q[0]) if normal is None else np.asarray(normal, dtype=np.float64)
        n = n / np.linalg.norm(n)
        self.triangle(q[0], q[1], q[2], n)
        self.triangle(q[0], q[2], q[3], n)

    def rect(self, origin: tuple[float, ...], u: tuple[float, ...], v: tuple[float, ...]) -> None:
        """The parallelogram origin, origin + u, origin + u + v, origin + v (one open quad)."""
        o, du, dv = (np.asarray(x, dtype=np.float64) for x in (origin, u, v))
        self.quad(np.array([o, o + du, o + du + dv, o + dv]))

    def block(self, b: Block) -> None:
        for quad, normal in b.faces():
            self.quad(quad, normal)

    def sliver(self, a: tuple[float, ...], b: tuple[float, ...], normal: tuple[float, ...]) -> None:
        """A zero-area triangle: a, the midpoint of a b, b (collinear)."""
        p, q = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
        self.triangle(p, (p + q) / 2, q, np.asarray(normal, dtype=np.float64) / np.linalg.norm(normal))

    def needle(self, b: Block) -> None:
        """A zero-area triangle on an edge of ``b``'s first face, its first corner twice:
        no corner assimp would not already list, so the vertex mean stays put."""
        quad, normal = b.faces()[0]
        self.triangle(quad[0], quad[1], quad[0], normal)

    def geometry(self, name: str) -> Geometry:
        return Geometry(name, np.array(self.triangles), np.array(self.normals))


@dataclass(frozen=True)
class Pose:
    """A placement of the robot's frame: position (3,) and a turn of ``degrees`` about
    ``axis``; in the file frame unless said otherwise."""

    position: tuple[float, float, float]
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    degrees: float = 0.0

    def matrix(self) -> np.ndarray:
        return axis_turn(self.axis, self.degrees)

    def world(self) -> Pose:
        """The same placement in the world (Y-up) frame: the axis turned with the frame."""
        return Pose(_tuple(FILE_TO_WORLD @ self.position), _tuple(FILE_TO_WORLD @ self.axis), self.degrees)

    def state(self) -> np.ndarray:
        """(x, y, z, qw, qx, qy, qz) of the placement as given (no change of frame)."""
        q = rotations.from_axis_angle(np.asarray(self.axis, dtype=np.float64), math.radians(self.degrees))
        return np.concatenate([np.asarray(self.position, dtype=np.float64), q])


def _tuple(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]) + 0.0, float(v[1]) + 0.0, float(v[2]) + 0.0)


def world_state(state: np.ndarray) -> np.ndarray:
    """A file-frame state (x, y, z, qw, qx, qy, qz) in the world frame: position and the
    quaternion's vector part turned (the turn's angle stays, its axis turns)."""
    s = np.asarray(state, dtype=np.float64)
    return np.concatenate([FILE_TO_WORLD @ s[:3], s[3:4], FILE_TO_WORLD @ s[4:7]]) + 0.0


def file_state(state: np.ndarray) -> np.ndarray:
    """The inverse of :func:`world_state`."""
    s = np.asarray(state, dtype=np.float64)
    return np.concatenate([FILE_TO_WORLD.T @ s[:3], s[3:4], FILE_TO_WORLD.T @ s[4:7]]) + 0.0


@dataclass
class Problem:
    """One problem as designed, in the file frame.

    ``robot_blocks`` are in the robot's own frame (the mean of its blocks' centres at the
    origin); the robot file holds them moved by ``robot_offset``. ``witness`` is a list
    of file-frame states (x, y, z, qw, qx, qy, qz) from start to goal.
    """

    name: str
    title: str
    env: list[Geometry]
    env_blocks: list[Block]
    robot: list[Geometry]
    robot_blocks: list[Block]
    robot_offset: tuple[float, float, float]
    start: Pose
    goal: Pose
    volume: tuple[tuple[float, float, float], tuple[float, float, float]]
    witness: list[np.ndarray]
    feature: float
    """The robot's smallest feature (its thinnest block's side)."""
    notes: list[str] = field(default_factory=list)

    def world_volume(self) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        """The volume in the world frame: the file box turned, its corners sorted."""
        corners = np.array([FILE_TO_WORLD @ np.asarray(c, dtype=np.float64) for c in self.volume])
        return _tuple(corners.min(axis=0)), _tuple(corners.max(axis=0))

    def world_witness(self) -> np.ndarray:
        """The witness in the world frame, (k, 7)."""
        return np.array([world_state(s) for s in self.witness])


def robot_parts(blocks: list[tuple[str, list[Block]]]) -> tuple[list[Geometry], list[Block]]:
    """The robot's geometries (one per named group of blocks, each with a needle) and its
    blocks moved so that the mean of their centres is the origin."""
    every = [b for _, group in blocks for b in group]
    centre = np.mean([b.centre for b in every], axis=0)
    geometries = []
    for name, group in blocks:
        soup = Soup()
        for b in group:
            soup.block(Block(b.centre - centre, b.axes, b.half))
        soup.needle(Block(group[0].centre - centre, group[0].axes, group[0].half))
        geometries.append(soup.geometry(name))
    return geometries, [Block(b.centre - centre, b.axes, b.half) for b in every]


def moved(geometries: list[Geometry], offset: tuple[float, float, float]) -> list[Geometry]:
    return [Geometry(g.name, g.triangles + np.asarray(offset), g.normals) for g in geometries]


def states(poses: list[Pose]) -> list[np.ndarray]:
    return [p.state() for p in poses]


def file_pose(position: tuple[float, float, float], turn: np.ndarray) -> np.ndarray:
    """A file-frame state (7,) of a position and a rotation matrix."""
    return np.concatenate([np.asarray(position, dtype=np.float64), rotations.from_matrix(turn)])


def pose_of(state: np.ndarray) -> Pose:
    """The Pose of a file-frame state: its turn as an axis and degrees."""
    q = rotations.canonical(state[3:])
    angle = 2 * math.degrees(math.atan2(float(np.linalg.norm(q[1:])), float(q[0])))
    axis = q[1:] / np.linalg.norm(q[1:]) if angle > 1e-9 else np.array([0.0, 0.0, 1.0])
    return Pose(_tuple(state[:3]), _tuple(axis), angle)


def fit(blocks: list[Block], turn: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The bounding box (lower, upper) of ``blocks`` turned by ``turn`` about the origin."""
    corners = np.vstack([b.corners() for b in blocks]) @ turn.T
    return corners.min(axis=0), corners.max(axis=0)


def centred(blocks: list[Block], turn: np.ndarray, point: np.ndarray) -> np.ndarray:
    """The position that puts the centre of the bounding box of ``blocks`` turned by
    ``turn`` at ``point``."""
    lo, hi = fit(blocks, turn)
    return np.asarray(point, dtype=np.float64) - (lo + hi) / 2


# --------------------------------------------------------------------------- writers


def num(v: float) -> str:
    """A number as written in every file: up to 9 significant digits, no "-0"."""
    text = f"{float(v):.9g}" if abs(float(v)) > 1e-12 else "0"
    return "0" if text in ("-0", "0") else text


def collada(geometries: list[Geometry], title: str) -> bytes:
    """A Z_UP COLLADA 1.4.1 file of the geometries, each its own node; every triangle has
    its own three positions and one normal."""
    lines = [
        '<?xml version="1.0" encoding="utf-8"?>',
        '<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">',
        "  <asset>",
        "    <contributor>",
        "      <authoring_tool>treemission scripts/write_problems.py</authoring_tool>",
        f"      <comments>{title}</comments>",
        "    </contributor>",
        "    <created>2026-01-01T00:00:00</created>",
        "    <modified>2026-01-01T00:00:00</modified>",
        "    <up_axis>Z_UP</up_axis>",
        "  </asset>",
        "  <library_geometries>",
    ]
    for g in geometries:
        m = len(g.triangles)
        positions = " ".join(num(v) for v in g.triangles.reshape(-1))
        normals = " ".join(num(v) for v in g.normals.reshape(-1))
        index = " ".join(f"{3 * k} {k} {3 * k + 1} {k} {3 * k + 2} {k}" for k in range(m))
        lines += [
            f'    <geometry id="{g.name}" name="{g.name}">',
            "      <mesh>",
            f'        <source id="{g.name}-positions">',
            f'          <float_array id="{g.name}-positions-array" count="{9 * m}">{positions}</float_array>',
            "          <technique_common>",
            f'            <accessor source="#{g.name}-positions-array" count="{3 * m}" stride="3">',
            '              <param name="X" type="float"/>',
            '              <param name="Y" type="float"/>',
            '              <param name="Z" type="float"/>',
            "            </accessor>",
            "          </technique_common>",
            "        </source>",
            f'        <source id="{g.name}-normals">',
            f'          <float_array id="{g.name}-normals-array" count="{3 * m}">{normals}</float_array>',
            "          <technique_common>",
            f'            <accessor source="#{g.name}-normals-array" count="{m}" stride="3">',
            '              <param name="X" type="float"/>',
            '              <param name="Y" type="float"/>',
            '              <param name="Z" type="float"/>',
            "            </accessor>",
            "          </technique_common>",
            "        </source>",
            f'        <vertices id="{g.name}-vertices">',
            f'          <input semantic="POSITION" source="#{g.name}-positions"/>',
            "        </vertices>",
            f'        <triangles count="{m}">',
            f'          <input semantic="VERTEX" source="#{g.name}-vertices" offset="0"/>',
            f'          <input semantic="NORMAL" source="#{g.name}-normals" offset="1"/>',
            f"          <p>{index}</p>",
            "        </triangles>",
            "      </mesh>",
            "    </geometry>",
        ]
    lines += ["  </library_geometries>", "  <library_visual_scenes>", '    <visual_scene id="scene" name="scene">']
    for g in geometries:
        lines += [f'      <node id="{g.name}-node" name="{g.name}">',
                  f'        <instance_geometry url="#{g.name}"/>',
                  "      </node>"]
    lines += ["    </visual_scene>", "  </library_visual_scenes>", "  <scene>",
              '    <instance_visual_scene url="#scene"/>', "  </scene>", "</COLLADA>", ""]
    return "\n".join(lines).encode("utf-8")


def obj(geometries: list[Geometry], title: str) -> bytes:
    """A Wavefront OBJ soup of the geometries in the world frame, one ``o`` each."""
    lines = [f"# {title}", "# written by treemission scripts/write_problems.py; world frame (Y-up)"]
    count = 0
    for g in geometries:
        lines.append(f"o {g.name}")
        for corner in (g.triangles @ FILE_TO_WORLD.T).reshape(-1, 3):
            lines.append("v " + " ".join(num(v) for v in corner))
        for k in range(len(g.triangles)):
            lines.append(f"f {count + 3 * k + 1} {count + 3 * k + 2} {count + 3 * k + 3}")
        count += 3 * len(g.triangles)
    return ("\n".join(lines) + "\n").encode("utf-8")


def ply(geometries: list[Geometry], title: str) -> bytes:
    """An ASCII PLY soup of all the geometries' triangles in the world frame."""
    corners = np.concatenate([g.triangles for g in geometries]) @ FILE_TO_WORLD.T
    m = len(corners)
    lines = ["ply", "format ascii 1.0", f"comment {title}",
             "comment written by treemission scripts/write_problems.py; world frame (Y-up)",
             f"element vertex {3 * m}", "property double x", "property double y", "property double z",
             f"element face {m}", "property list uchar int vertex_indices", "end_header"]
    lines += [" ".join(num(v) for v in corner) for corner in corners.reshape(-1, 3)]
    lines += [f"3 {3 * k} {3 * k + 1} {3 * k + 2}" for k in range(m)]
    return ("\n".join(lines) + "\n").encode("utf-8")


def _xyz(values: tuple[float, float, float]) -> str:
    return "[" + ", ".join(num(v) for v in values) + "]"


def cfg_text(p: Problem) -> str:
    start, goal = p.start.world(), p.goal.world()
    lower, upper = p.world_volume()
    lines = [f"# {p.title}",
             "# Written by scripts/write_problems.py. OMPL.app's format: positions of the robot's centre (the",
             "# mean of its vertices), turns as theta (rad) about an axis, all in the Y-up frame assimp reads",
             "# the Z-up COLLADA meshes into. Lengths in no stated unit.",
             "[problem]", f"name = {p.name}", f"world = {p.name}_env.dae", f"robot = {p.name}_robot.dae"]
    for which, pose in (("start", start), ("goal", goal)):
        lines += [f"{which}.{c} = {num(v)}" for c, v in zip("xyz", pose.position, strict=True)]
        lines.append(f"{which}.theta = {math.radians(pose.degrees)!r}")
        lines += [f"{which}.axis.{c} = {num(v)}" for c, v in zip("xyz", pose.axis, strict=True)]
    for end, corner in (("min", lower), ("max", upper)):
        lines += [f"volume.{end}.{c} = {num(v)}" for c, v in zip("xyz", corner, strict=True)]
    lines += ["", "[benchmark]", "time_limit = 30.0", "mem_limit = 1000.0", "run_count = 10", "",
              "[planner]", "rrtconnect =", ""]
    return "\n".join(lines)


def toml_text(p: Problem) -> str:
    start, goal = p.start.world(), p.goal.world()
    lower, upper = p.world_volume()
    lines = [f"# {p.title}",
             f"# Written by scripts/write_problems.py: the problem of {p.name}.cfg, in its Y-up world frame",
             "# (the meshes below are the .dae files' triangles turned as assimp turns them; the robot's",
             "# frame is the mean of its vertices, as OMPL.app centres it). Lengths in mm, as treemission reads",
             "# the .cfg's unitless numbers.",
             "[problem]", f'name = "{p.name}"', f'description = "{p.title}"', 'unit = "mm"', "",
             "[[static]]", 'name = "environment"', f'mesh = "{p.name}_env.obj"',
             "# see-through, so that pictures show the robot inside rooms and tubes",
             f"rgba = {list(ENVIRONMENT_RGBA)}", "",
             "[moving]", 'name = "robot"', f'mesh = "{p.name}_robot.ply"', "density = 1000", ""]
    for which, pose in (("start", start), ("goal", goal)):
        lines += [f"[{which}]", f"position = {_xyz(pose.position)}",
                  f"rotation = {{ axis = {_xyz(pose.axis)}, angle = {num(pose.degrees)} }}", ""]
    lines += ["[volume]", f"lower = {_xyz(lower)}", f"upper = {_xyz(upper)}", ""]
    return "\n".join(lines)


def witness_text(p: Problem) -> str:
    """witness.json: the frame, the space and the poses, one a line."""
    head = {"frame": "world: the Y-up frame OMPL.app plans in (assimp's reading of the Z-up meshes); the robot's "
                     "frame origin is the mean of its vertices",
            "space": "SE3", "state": "x y z qw qx qy qz", "motion": "linear position, SLERP on the shorter arc"}
    lines = ["{"] + [f"  {json.dumps(k)}: {json.dumps(v)}," for k, v in head.items()] + ['  "poses": [']
    rows = ["    [" + ", ".join(num(v) for v in s) + "]" for s in p.world_witness()]
    lines += [",\n".join(rows), "  ]", "}", ""]
    return "\n".join(lines)


def write(p: Problem, folder: Path) -> list[Path]:
    """Write one problem's files into ``folder``; returns their paths."""
    folder.mkdir(parents=True, exist_ok=True)
    robot_file = moved(p.robot, p.robot_offset)
    files = {
        f"{p.name}_env.dae": collada(p.env, f"{p.title}: the environment"),
        f"{p.name}_robot.dae": collada(robot_file, f"{p.title}: the robot"),
        f"{p.name}_env.obj": obj(p.env, f"{p.title}: the environment"),
        f"{p.name}_robot.ply": ply(p.robot, f"{p.title}: the robot, in its own frame"),
        f"{p.name}.cfg": cfg_text(p).encode("utf-8"),
        f"{p.name}.toml": toml_text(p).encode("utf-8"),
        "witness.json": witness_text(p).encode("utf-8"),
    }
    paths = []
    for name, data in files.items():
        (folder / name).write_bytes(data)
        paths.append(folder / name)
    return paths


# --------------------------------------------------------------------------- 1. window


def window(start: tuple[float, float, float] = (-20, -20, 15), goal: tuple[float, float, float] = (20, 20, -15),
           size: tuple[float, float] = (19, 15)) -> Problem:
    """A wall of four open quads, 120 across, round a ``size`` (19 x 15) window, with a
    closed sill box under it; an L of two boxes 12 x 9 x 3 passes from one side to the
    other, turning on the way. Scale: tens."""
    a, b = size[0] / 2, size[1] / 2
    wall = Soup()
    for x0, x1, z0, z1 in ((-60, -a, -60, 60), (a, 60, -60, 60), (-a, a, -60, -b), (-a, a, b, 60)):
        wall.rect((x0, 0, z0), (0, 0, z1 - z0), (x1 - x0, 0, 0))
    wall.sliver((-a, 0, b), (a, 0, b), (0, -1, 0))
    sill_block = box((-a - 4, -4, -b - 3), (a + 4, 4, -b))
    sill = Soup()
    sill.block(sill_block)
    sill.sliver((-a - 4, -4, -b), (a + 4, -4, -b), (0, -1, 0))
    robot, blocks = robot_parts([("bar", [box((-6, -1.5, -1.5), (6, 1.5, 1.5))]),
                                 ("upright", [box((3, -1.5, -1.5), (6, 1.5, 7.5))])])
    start_pose = Pose(start, (1, 1, 0), 60)
    goal_pose = Pose(goal, (0, 0, 1), 90)
    witness = states([start_pose, Pose((0, -12, 0)), Pose((0, 12, 0)), goal_pose])
    return Problem("window", "A small L passes a window in a wall of open quads", [wall.geometry("wall"),
                   sill.geometry("sill")], [sill_block], robot, blocks, (20, 10, 5), start_pose, goal_pose,
                   ((-30, -30, -30), (30, 30, 30)), witness, feature=3.0)


# --------------------------------------------------------------------------- 2. cubicles


def cubicles(door: float = 1500.0, goal_x: float = 4500.0) -> Problem:
    """An office 9000 x 6000 of open quads: a floor, outer walls 2000 high and six
    cubicles 3000 x 2500 of partitions 1500 high on both sides of an aisle, each with a
    ``door`` (1500) wide opening onto it; a chair of five overlapping boxes, 600 x 600 x
    960, goes from the south-west cubicle to the north middle one. The volume keeps it
    lower than the partitions. Scale: thousands."""
    floor = Soup()
    floor.rect((0, 0, 0), (9000, 0, 0), (0, 6000, 0))
    floor.sliver((0, 0, 0), (9000, 6000, 0), (0, 0, 1))
    outer = Soup()
    for origin, along in (((0, 0, 0), (9000, 0, 0)), ((9000, 0, 0), (0, 6000, 0)), ((9000, 6000, 0), (-9000, 0, 0)),
                          ((0, 6000, 0), (0, -6000, 0))):
        outer.rect(origin, along, (0, 0, 2000))
    outer.sliver((9000, 6000, 2000), (0, 6000, 2000), (0, -1, 0))
    partitions = Soup()
    for x in (3000, 6000):
        partitions.rect((x, 0, 0), (0, 2500, 0), (0, 0, 1500))
        partitions.rect((x, 3500, 0), (0, 2500, 0), (0, 0, 1500))
    for y in (2500, 3500):
        for x0 in (0, 3000, 6000):
            side = (3000 - door) / 2
            partitions.rect((x0, y, 0), (side, 0, 0), (0, 0, 1500))
            partitions.rect((x0 + 3000 - side, y, 0), (side, 0, 0), (0, 0, 1500))
    partitions.sliver((3000, 0, 1500), (3000, 2500, 1500), (1, 0, 0))
    robot, blocks = robot_parts([
        ("seat", [box((-250, -250, 400), (250, 250, 480))]),
        ("back", [box((-250, 190, 460), (250, 250, 1000))]),
        ("post", [box((-40, -40, 100), (40, 40, 420))]),
        ("base", [box((-300, -40, 40), (300, 40, 120)), box((-40, -300, 40), (40, 300, 120))]),
    ])
    start = Pose((1500, 1200, 500), (0, 0, 1), 30)
    goal = Pose((goal_x, 4800, 500), (0, 0, 1), 200)
    witness = states([start, Pose((1500, 2000, 500)), Pose((1500, 3000, 500)), Pose((goal_x, 3000, 500)),
                      Pose((goal_x, 4000, 500)), goal])
    return Problem("cubicles", "A chair goes from one cubicle of an office of open partitions to another",
                   [floor.geometry("floor"), outer.geometry("walls"), partitions.geometry("partitions")], [],
                   robot, blocks, (4000, 3000, 0), start, goal, ((0, 0, 200), (9000, 6000, 700)), witness,
                   feature=60.0)


# --------------------------------------------------------------------------- 3. twist

TWIST_SLOT = (155.0, 62.0)
"""The twist wall's slot: width (x) and height (z)."""


def twist(slot: tuple[float, float] = TWIST_SLOT) -> Problem:
    """A wall of open quads, 1200 across, with a ``slot`` (155 x 62), between two closed
    posts at its ends; the robot is a bar 200 long of 20 square section with two
    crosspieces 80 long, one near each end, at right angles to each other. The front one
    passes the slot lying along its length; the back one, longer than the slot is high,
    passes only after the robot has turned a quarter turn about its bar, which it must do
    with the bar in the slot (the bar's section, 28 across its diagonal, turns in the
    slot's 62). Scale: hundreds."""
    a, b = slot[0] / 2, slot[1] / 2
    wall = Soup()
    for x0, x1, z0, z1 in ((-600, -a, -600, 600), (a, 600, -600, 600), (-a, a, -600, -b), (-a, a, b, 600)):
        wall.rect((x0, 0, z0), (0, 0, z1 - z0), (x1 - x0, 0, 0))
    wall.sliver((-a, 0, -b), (a, 0, -b), (0, -1, 0))
    frame = Soup()
    for x0, x1, z0, z1 in ((-600, -590, -600, 600), (590, 600, -600, 600)):
        frame.block(box((x0, -10, z0), (x1, 10, z1)))
    frame.sliver((-600, -10, 600), (-600, 10, 600), (0, 0, 1))
    robot, blocks = robot_parts([
        ("bar", [box((-100, -10, -10), (100, 10, 10))]),
        ("crosspieces", [box((40, -40, -10), (60, 40, 10)), box((-60, -10, -40), (-40, 10, 40))]),
    ])
    start = Pose((-60, -170, 40), (1, 0, 0), 90)
    goal = Pose((50, 170, -30), (0, 1, 1), 120)
    along = axis_turn((0, 0, 1), 90)
    twisted = axis_turn((0, 1, 0), 90) @ along
    path = [start.state(), file_pose((0, -130, 0), along), file_pose((0, 0, 0), along), file_pose((0, 0, 0), twisted),
            file_pose((0, 130, 0), twisted), goal.state()]
    return Problem("twist", "A bar with two crosspieces must twist to pass a slot in a wall of open quads",
                   [wall.geometry("wall"), frame.geometry("posts")], [box((-600, -10, -600), (-590, 10, 600)),
                                                                      box((590, -10, -600), (600, 10, 600))],
                   robot, blocks, (300, -200, 100), start, goal, ((-150, -250, -150), (150, 250, 150)), path,
                   feature=20.0)


# --------------------------------------------------------------------------- 4. tubes

TUBE = 4.0
"""The side of both tubes' square section."""
TUBE_GAP = 6.2
"""The free gap in the split ring's +x side: 1.55 tubes wide."""


def square_ring(side: float, gap: float | None = None) -> list[Block]:
    """A ring of square section TUBE whose centreline is a square of ``side`` in the x-y
    plane round the origin: four bars overlapping at the corners; with ``gap``, the +x
    bar is two stubs with that much free between their ends, round y = 0."""
    h, t = side / 2, TUBE / 2
    bars = [box((-h - t, -h - t, -t), (h + t, -h + t, t)), box((-h - t, h - t, -t), (h + t, h + t, t)),
            box((-h - t, -h - t, -t), (-h + t, h + t, t))]
    if gap is None:
        return [*bars, box((h - t, -h - t, -t), (h + t, h + t, t))]
    return [*bars, box((h - t, -h - t, -t), (h + t, -gap / 2, t)), box((h - t, gap / 2, -t), (h + t, h + t, t))]


def tubes(gap: float = TUBE_GAP, tilt: float = 25.0) -> Problem:
    """Two linked rings of square tube 4 thick: the static one, 36 across its centreline
    in the x-y plane, is split on its +x side by a gap 1.55 tubes wide; the moving one, a
    closed ring 18 across, hangs round the lower stub of the split side, tilted by
    ``tilt`` degrees. To come off it turns upright, slides along the stub to the gap,
    passes its own tube through the gap and rises to lie flat above. Scale: tens."""
    static = square_ring(36.0, gap)
    soup = Soup()
    for b in static[:3]:
        soup.block(b)
    soup.sliver(static[0].corners()[0], static[0].corners()[1], (0, -1, 0))
    stubs = Soup()
    for b in static[3:]:
        stubs.block(b)
    stubs.sliver(static[3].corners()[0], static[3].corners()[1], (0, -1, 0))
    ring = square_ring(18.0)
    robot, blocks = robot_parts([("sides", ring[:2]), ("ends", ring[2:])])
    across = axis_turn((0, 0, 1), 90) @ axis_turn((0, 1, 0), 90)  # the ring's plane x-z, round the y-axis stub
    tilted = axis_turn((1, 0, 0), tilt) @ across
    start = file_pose((18, -10, 0), tilted)
    goal = Pose((0, 0, 20))
    path = [start, file_pose((18, 0, 0), across), file_pose((40, 0, 0), across), file_pose((40, 0, 20), np.eye(3)),
            goal.state()]
    return Problem("tubes", "A closed ring of square tube must come off a split ring through its gap",
                   [soup.geometry("ring"), stubs.geometry("stubs")], static, robot, blocks, (30, 30, -10),
                   pose_of(start), goal, ((-40, -40, -25), (45, 40, 25)), path, feature=TUBE)


# --------------------------------------------------------------------------- 5. house

HOUSE_DOOR = 1075.0
"""The house's door width: more than the table's width (900), less than its length (1600)."""


def walls_with_doors(along: int, across: tuple[float, float], span: tuple[float, float],
                     doors: list[float], width: float, height: tuple[float, float, float]) -> list[Block]:
    """The boxes of a straight wall with doorways: ``along`` 0 (the wall runs along x) or
    1 (along y), ``across`` its thickness range on the other axis, ``span`` its length
    range, ``doors`` where each doorway starts, ``width`` their width, ``height`` (wall
    bottom, door head, wall top). A lintel over each door overlaps the pieces beside it
    by 50."""
    bottom, head, top = height

    def piece(a0: float, a1: float, z0: float, z1: float) -> Block:
        lo, hi = [0.0, 0.0, z0], [0.0, 0.0, z1]
        lo[along], hi[along] = a0, a1
        lo[1 - along], hi[1 - along] = across
        return box((lo[0], lo[1], lo[2]), (hi[0], hi[1], hi[2]))

    out, edge = [], span[0]
    for d in doors:
        out.append(piece(edge, d, bottom, top))
        out.append(piece(d - 50, d + width + 50, head, top))
        edge = d + width
    out.append(piece(edge, span[1], bottom, top))
    return out


def house(door: float = HOUSE_DOOR) -> Problem:
    """A house 10000 x 8000 of closed boxes that overlap at every corner: floor and
    ceiling slabs, outer walls, two crossing inner walls making four rooms with a doorway
    2000 high between each two neighbours, and furniture on the floor. A table of a top
    and four legs (overlapping boxes), 1600 x 900 x 760, is carried from the south-west
    room to the north-east one through two doors, each wider than the table but much
    shorter than it is long: it goes through lengthwise, turning between them. Scale:
    thousands."""
    shell = [box((-200, -200, -200), (10200, 8200, 0)), box((-200, -200, 2600), (10200, 8200, 2800)),
             box((-200, -200, -100), (10200, 0, 2700)), box((-200, 8000, -100), (10200, 8200, 2700)),
             box((-200, -200, -100), (0, 8200, 2700)), box((10000, -200, -100), (10200, 8200, 2700))]
    inner = (walls_with_doors(1, (4925, 5075), (-50, 8050), [1500, 6000], door, (-100, 2000, 2700))
             + walls_with_doors(0, (3925, 4075), (-50, 10050), [2000, 7000], door, (-100, 2000, 2700)))
    furniture = [box((500, 7000, -50), (2800, 7900, 450)), box((500, 7700, 400), (2800, 7900, 900)),
                 box((7500, 6000, -50), (9500, 7900, 600)), box((5200, 100, -50), (9800, 700, 900)),
                 box((100, 3000, -50), (700, 3850, 2200))]
    soups = []
    for name, group in (("shell", shell), ("walls", inner), ("furniture", furniture)):
        soup = Soup()
        for b in group:
            soup.block(b)
        first = group[0].corners()
        soup.sliver(first[0], first[1], (0, -1, 0))
        soups.append(soup.geometry(name))
    robot, blocks = robot_parts([
        ("top", [box((-800, -450, 700), (800, 450, 760))]),
        ("legs", [box((x - 35, y - 35, 0), (x + 35, y + 35, 730)) for x in (-700, 700) for y in (-380, 380)]),
    ])
    low = -fit(blocks, np.eye(3))[0][2] + 60  # the origin's height with the legs 60 above the floor
    start = Pose((2500, 2000, low))
    goal = Pose((7000, 5000, low), (0, 0, 1), 90)
    y1, x2 = 1500 + door / 2, 7000 + door / 2  # the middles of the two doors it goes through
    path = states([start, Pose((3500, y1, low)), Pose((6600, y1, low)), Pose((x2, 2400, low), (0, 0, 1), 90),
                   Pose((x2, 5000, low), (0, 0, 1), 90), goal])
    return Problem("house", "A table is carried through the doors of a house of overlapping boxes", soups,
                   shell + inner + furniture, robot, blocks, (-3000, 2000, 0), start, goal,
                   ((0, 0, 0), (10000, 8000, 2600)), path, feature=60.0)


# --------------------------------------------------------------------------- 6. maze

MAZE_CELL = 100.0
"""The maze's cell side."""
MAZE_SIZE = 5
"""Cells along each side of the maze."""
MAZE_PATH = ((0, 0, 0), (0, 0, 1), (0, 0, 2), (1, 0, 2), (2, 0, 2), (2, 0, 3), (2, 0, 4), (1, 0, 4), (0, 0, 4),
             (0, 1, 4), (0, 2, 4), (0, 3, 4), (0, 4, 4), (1, 4, 4), (2, 4, 4), (2, 3, 4), (2, 2, 4), (2, 2, 3),
             (2, 2, 2), (1, 2, 2), (0, 2, 2), (0, 3, 2), (0, 4, 2), (1, 4, 2), (2, 4, 2), (2, 4, 1), (2, 4, 0),
             (1, 4, 0), (0, 4, 0), (0, 3, 0), (0, 2, 0), (1, 2, 0), (2, 2, 0), (2, 1, 0), (2, 0, 0), (3, 0, 0),
             (4, 0, 0), (4, 1, 0), (4, 2, 0), (4, 3, 0), (4, 4, 0), (4, 4, 1), (4, 4, 2), (4, 4, 3), (4, 4, 4),
             (4, 3, 4), (4, 2, 4), (4, 2, 3), (4, 2, 2), (4, 1, 2), (4, 0, 2), (4, 0, 3), (4, 0, 4))
"""The free cells of the maze, from the start's to the goal's: one winding passage of 53
cells that touches itself nowhere but from each cell to the next, with 22 turns about
every axis, each straight run at least two steps long; every other cell is solid."""


def maze_runs() -> list[list[np.ndarray]]:
    """The passage's straight runs of cells (index vectors), each from one turn's cell to
    the next; neighbouring runs share their corner cell."""
    cells = [np.asarray(c) for c in MAZE_PATH]
    runs = [[cells[0], cells[1]]]
    for c in cells[2:]:
        if np.array_equal(c - runs[-1][-1], runs[-1][-1] - runs[-1][-2]):
            runs[-1].append(c)
        else:
            runs.append([runs[-1][-1], c])
    return runs


def lying(along: np.ndarray, across: np.ndarray) -> np.ndarray:
    """The maze robot's turn that lays its long arm along ``along`` and points its short
    arm ``across`` (unit axis vectors, at right angles)."""
    a, c = np.asarray(along, dtype=np.float64), np.asarray(across, dtype=np.float64)
    return np.column_stack([a, -c, np.cross(a, -c)])


MAZE_WITNESS = (
    (36, 121.5, -50, 0.5, 0.5, 0.5, 0.5),
    (38.2385775, 204.817486, -39.2748441, 0.0840703756, 0.57908355, 0.676059237, 0.447815052),
    (89.8906596, 234.02642, -44.5657782, -0.581789007, -0.515015829, -0.409585238, -0.478037844),
    (171.5, 250, -64, 1, 0, 0, 0),
    (233.312377, 256.738657, -51.362124, -0.898146323, 0.381058666, -0.119495816, -0.183978874),
    (238.772917, 340.335583, -53.1076322, -0.695406086, -0.140737268, -0.308802076, -0.633438769),
    (247.522992, 403.003789, -57.7350599, 0.127985215, 0.603671442, 0.624435678, 0.478832601),
    (213.40903, 442.267024, -26.4935706, 0.085026163, -0.0736419021, -0.690933919, -0.714113255),
    (99.3937735, 441.688661, -68.1404826, -0.046754598, -0.0923053195, 0.570939808, 0.814445499),
    (53.9483813, 446.920868, -98.9246903, 0.335025983, -0.313292441, 0.869457249, 0.183438081),
    (50, 436, -271.5, 0.5, -0.5, 0.5, 0.5),
    (43.0754218, 442.255735, -418.614976, 0.596339297, -0.221091889, 0.710426374, 0.301317418),
    (97.9610624, 439.589339, -453.101763, -0.774161719, 0.583995093, -0.223440982, -0.0984758494),
    (217.462605, 437.778003, -434.879089, 0.696227631, -0.702444767, 0.0755050811, -0.127033137),
    (258.824571, 454.463908, -345.989237, 0.4407131, -0.383958503, -0.209153097, -0.783966079),
    (250, 436, -328.5, 0.5, -0.5, -0.5, -0.5),
    (249.415911, 429.254317, -281.937117, 0.649397386, -0.21673564, -0.622854097, -0.378631048),
    (262.110571, 420.433263, -280.453928, -0.785953497, -0.120515268, 0.565309803, 0.219494872),
    (267.219743, 377.75678, -250.119561, 0.475701572, 0.533301178, -0.492519801, -0.496711297),
    (240.225563, 341.59736, -250.529647, -0.764591114, -0.0616969267, -0.276587609, 0.578872363),
    (240.371809, 272.100962, -250.430762, 0.419023667, -0.413362752, 0.64300534, -0.489994423),
    (225.612538, 270.002975, -242.247033, -0.221207219, -0.598581535, 0.76928986, 0.0309939179),
    (234.087784, 261.569163, -251.70122, -0.45543077, -0.550355035, 0.60563386, 0.350570643),
    (185.983932, 261.781375, -234.287684, 0.0224407487, 0.0772163781, -0.981718216, 0.172520691),
    (78.5594851, 233.664419, -247.82889, -0.232872583, 0.0516576415, 0.971134005, -0.000770051473),
    (36, 250, -371.5, 0.707106781, 0, 0.707106781, 0),
    (39.7980325, 252.512842, -422.212902, -0.605163725, 0.220637197, -0.745003201, -0.173396435),
    (107.501179, 238.129436, -434.374175, -0.811668863, -0.275443488, -0.512750486, 0.0491068408),
    (86.0178306, 254.214023, -455.846502, 0.830798991, 0.426560617, 0.291821363, 0.206541446),
    (171.5, 250, -436, 0, 1, 0, 0),
    (211.365076, 246.827442, -438.551728, -0.455172431, -0.889508137, 0.0212605817, 0.0337834342),
    (262.866434, 124.268576, -444.278878, -0.645691317, -0.398857845, 0.509100518, 0.405970203),
    (246.802286, 83.3698898, -473.340081, -0.402975924, -0.562246752, 0.434587413, 0.576734579),
    (159.001473, 42.5187373, -440.5785, -0.185321168, -0.256371563, 0.724787716, 0.612055924),
    (128.5, 50, -436, 0, 0, 1, 0),
    (56.830729, 63.157205, -455.257149, 0.0866213933, 0.184139089, 0.276252712, -0.9392944),
    (36, 50, -328.5, 0, 0.707106781, 0, 0.707106781),
    (31.4077124, 61.8999708, -277.922086, -0.314934987, -0.613556625, 0.211307857, -0.69261332),
    (171.5, 50, -236, 0, 1, 0, 0),
    (196.094937, 67.8155436, -241.4494, 0.964129733, 0.140142753, 0.225369616, 0.00473309698),
    (233.547412, 38.4211605, -198.943222, -0.943019171, 0.0273067425, 0.32337878, -0.0734530393),
    (250, 36, -128.5, 0.5, -0.5, -0.5, -0.5),
    (254.256742, 41.4342455, -101.010641, 0.580947979, -0.293263633, -0.412962488, -0.637148233),
    (326.99962, 50.7299597, -49.2726488, -0.434538806, 0.834572584, -0.0824015087, 0.328442718),
    (371.5, 50, -36, 0, 1, 0, 0),
    (390.998022, 47.5870511, -42.3580186, -0.0985018883, -0.955479931, 0.200406161, -0.19285448),
    (464.991636, 65.7255224, -165.050337, -0.304409827, -0.662896526, -0.350857074, 0.587198576),
    (443.113655, 51.2713293, -164.153427, 0.335652514, 0.304218767, 0.803189805, -0.386877849),
    (448.377809, 50.380475, -213.062669, 0.285527422, 0.437837639, 0.785783442, -0.330630723),
    (436, 50, -271.5, 0.707106781, 0, 0.707106781, 0),
    (439.003852, 37.2135639, -317.568469, -0.652972459, 0.367836099, -0.644707019, -0.150586961),
    (468.51087, 47.4707174, -443.265724, -0.510857237, 0.686346308, -0.41745322, -0.306082404),
    (441.002301, 98.3039171, -447.441473, 0.480516403, 0.389309558, 0.676198126, 0.400372513),
    (454.284697, 406.149874, -438.501848, -0.225105142, 0.797758123, 0.559352392, -0.00587830938),
    (453.786591, 459.615176, -439.834592, 0.778357752, -0.0334514762, -0.213623481, 0.589410907),
    (450, 436, -328.5, 0.5, -0.5, -0.5, -0.5),
    (440.700618, 454.566726, -296.180853, -0.189349225, -0.645334731, 0.176607492, -0.71867917),
    (445.934548, 426.995775, -263.416632, -0.170286557, 0.4687035, -0.279665347, 0.820430869),
    (449.835011, 274.021093, -257.031496, 0.559748054, -0.141434466, 0.56693838, -0.58758768),
    (447.998974, 281.844855, -234.99284, 0.0506619813, 0.745834057, -0.664202004, 0.000788779295),
    (464.825349, 272.058278, -216.548983, -0.723828781, -0.178886113, 0.632189808, 0.210731349),
    (464, 250, -128.5, 0.707106781, 0, -0.707106781, 0),
    (456.35899, 270.870763, -63.3972463, 0.561848639, -0.28227794, -0.675277006, -0.385546672),
    (446.941264, 291.039844, -66.9321221, -0.545064761, 0.440062976, 0.700693398, 0.135195214),
    (458.522045, 296.104491, -56.6474561, 0.550668931, -0.708990026, -0.27718017, 0.342444193),
    (428.766887, 322.28734, -54.3589705, -0.72165736, 0.235833699, -0.101160351, -0.64293056),
    (436, 371.5, -50, 0.5, 0.5, 0.5, 0.5),
    (436, 421.5, -50, 0.5, 0.5, 0.5, 0.5),
)
"""A witness through the maze (world frame), found by scripts/find_witness.py: RRTConnect
between states lying along each straight run of the passage, under the dense check,
then random shortcuts (400 there, 3000 more after); the tests check it again, densely."""


def maze_cell(cell: tuple[int, int, int]) -> np.ndarray:
    """The centre of a maze cell: the maze's cells span 0 .. 500 on each axis."""
    return (np.asarray(cell, dtype=np.float64) + 0.5) * MAZE_CELL


MAZE_START_ACROSS = (1, 0, 0)
MAZE_GOAL_ACROSS = (1, 0, 0)
"""Where the robot's short arm points at the start and at the goal."""


def maze_end(blocks: list[Block], last: bool, across: tuple[int, int, int]) -> Pose:
    """The robot lying in the passage's first (or ``last``) two cells, its long arm along
    the way through (the short arm ahead), the short arm pointing ``across``, centred."""
    first, second = (np.asarray(c) for c in (MAZE_PATH[-2:] if last else MAZE_PATH[:2]))
    turn = lying(second - first, np.asarray(across))
    middle = (maze_cell(tuple(first)) + maze_cell(tuple(second))) / 2
    return pose_of(file_pose(_tuple(centred(blocks, turn, middle)), turn))


def maze() -> Problem:
    """A 5 x 5 x 5 block maze of closed boxes, each solid cell its own box 2 larger on
    every side than the cell (so neighbours overlap), inside a shell of six slabs 100
    thick that overlap at the edges (and share none); one winding passage of 53 cells. The robot, an L of
    two boxes 24 thick, its arms 110 and 80 long, goes from the passage's first cells to
    its last; it is longer than a cell is wide, so it must turn at each of the 22 corners
    in the right way. Scale: hundreds."""
    free, n = set(MAZE_PATH), MAZE_SIZE
    cells = [box(tuple(np.asarray(c) * MAZE_CELL - 2), tuple((np.asarray(c) + 1) * MAZE_CELL + 2))
             for c in ((i, j, k) for i in range(n) for j in range(n) for k in range(n)) if c not in free]
    top = n * MAZE_CELL
    lo, hi = -100.0, top + 100.0
    # The slabs reach out by different amounts (z 100, y 80 and 50, x 50 and 70), so no
    # two share an edge: six slabs of one extent would have outer faces that meet edge to
    # edge in a closed cube, a closed surface of no box's (treemission's MeshSolid takes
    # it for a solid and fills the maze; tests/test_problem_analogs.py holds that case).
    shell = [box((lo, lo, lo), (hi, hi, 0)), box((lo, lo, top), (hi, hi, hi)),
             box((lo + 20, lo, lo + 50), (hi - 20, 0, hi - 50)), box((lo + 20, top, lo + 50), (hi - 20, hi, hi - 50)),
             box((lo, lo + 50, lo + 30), (0, hi - 50, hi - 30)), box((top, lo + 50, lo + 30), (hi, hi - 50, hi - 30))]
    soups = []
    for name, group in (("shell", shell), ("blocks", cells)):
        soup = Soup()
        for b in group:
            soup.block(b)
        first = group[0].corners()
        soup.sliver(first[0], first[1], (0, -1, 0))
        soups.append(soup.geometry(name))
    long, short, thick = 110.0, 80.0, 24.0
    t = thick / 2
    robot, blocks = robot_parts([("long", [box((-long / 2, -t, -t), (long / 2, t, t))]),
                                 ("short", [box((long / 2 - thick, t - short, -t), (long / 2, t, t))])])
    ends = [maze_end(blocks, False, MAZE_START_ACROSS), maze_end(blocks, True, MAZE_GOAL_ACROSS)]
    path = [file_state(np.asarray(w, dtype=np.float64)) for w in MAZE_WITNESS]
    return Problem("maze", "An L of two boxes goes through a winding 3-D passage in a block maze", soups,
                   shell + cells, robot, blocks, (250, -150, 75), ends[0], ends[1], ((0, 0, 0), (top, top, top)),
                   path, feature=thick)


PROBLEMS = {"window": window, "cubicles": cubicles, "twist": twist, "tubes": tubes, "house": house, "maze": maze}


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    root = Path(args[0] if args else "problems")
    for name, make in PROBLEMS.items():
        for path in write(make(), root / name):
            print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
