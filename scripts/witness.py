"""A dense zero-clearance check of paths on the problems scripts/write_problems.py writes.

    uv run python scripts/witness.py [FOLDER [NAME ...]]   # check each problem's witness.json

A problem is read from its .cfg file as OMPL.app reads it (treemission's ``parse_cfg``
and ``read_collada``: the Z-up meshes turned Y-up, the robot moved so that the mean of
its vertices is its frame's origin), the triangles as they are: nothing of treemission's
mesh processing, solids or collision checker is used. A state (x, y, z, qw, qx, qy, qz)
collides when

* python-fcl finds a triangle of the robot touching a triangle of the environment
  (both meshes as triangle soups), or
* a vertex of the robot lies inside a closed box of the environment, or a vertex of the
  environment inside one of the robot's boxes (one solid wholly inside the other, which
  touches no triangle). The boxes are the generator's; they are the closed meshes of the
  files.

A motion from state a to b (linear in position, SLERP on the shorter arc) is checked at
equal steps along which no point of the robot moves more than ``feature / STEPS_PER_FEATURE``
(the robot's thinnest block side over 20): a point at distance r from the frame's origin
moves at most |dp| + r * angle.
"""

from __future__ import annotations

import itertools
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import fcl
import numpy as np

if __package__ in (None, ""):  # run as a script: the repository root on the path, for ``scripts``
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from scripts import write_problems

from treemission.assemblies.ompl_cfg import UP_AXIS_TO_Y_UP, parse_cfg, read_collada
from treemission.geometry import rotations

STEPS_PER_FEATURE = 20
"""A motion is checked at steps of at most the robot's smallest feature over this."""


@dataclass
class Solid:
    """Closed boxes as arrays: centres (k, 3), axes (k, 3, 3) (columns), half sides (k, 3)."""

    centres: np.ndarray
    axes: np.ndarray
    half: np.ndarray

    @classmethod
    def of(cls, blocks: list[write_problems.Block], turn: np.ndarray) -> Solid:
        if not blocks:
            return cls(np.zeros((0, 3)), np.zeros((0, 3, 3)), np.zeros((0, 3)))
        return cls(np.array([turn @ b.centre for b in blocks]), np.array([turn @ b.axes for b in blocks]),
                   np.array([b.half for b in blocks]))

    def holds(self, points: np.ndarray) -> bool:
        """True when a point (n, 3) lies strictly inside a box."""
        if len(self.centres) == 0 or len(points) == 0:
            return False
        local = np.einsum("nd,kde->nke", points, self.axes) - np.einsum("kd,kde->ke", self.centres, self.axes)
        return bool(np.any(np.all(np.abs(local) < self.half, axis=-1)))


def _bvh(triangles: np.ndarray) -> fcl.BVHModel:
    model = fcl.BVHModel()
    corners = np.ascontiguousarray(triangles.reshape(-1, 3), dtype=np.float64)
    model.beginModel(len(corners), len(triangles))
    model.addSubModel(corners, np.arange(len(corners), dtype=np.int32).reshape(-1, 3))
    model.endModel()
    return model


def matrix(state: np.ndarray) -> np.ndarray:
    """The rotation matrix of a state's quaternion (normalised), in plain floats: numpy's
    batch functions cost more than FCL's query on these small meshes."""
    w, x, y, z = (float(v) for v in state[3:7])
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def _pose(values: dict[str, str], which: str) -> np.ndarray:
    position = [float(values[f"{which}.{c}"]) for c in "xyz"]
    axis = np.array([float(values[f"{which}.axis.{c}"]) for c in "xyz"])
    theta = float(values[f"{which}.theta"])
    quat = rotations.from_axis_angle(axis, theta) if np.linalg.norm(axis) > 1e-9 else np.array([1.0, 0, 0, 0])
    return np.concatenate([position, quat])


class World:
    """One problem read from its .cfg, with its collision checks (world frame)."""

    def __init__(self, cfg: Path, problem: write_problems.Problem | None = None) -> None:
        cfg = Path(cfg)
        values = parse_cfg(cfg)
        self.name = values.get("name", cfg.stem)
        problem = problem if problem is not None else write_problems.PROBLEMS[self.name]()
        env, _, up, unit = read_collada(cfg.parent / values["world"])
        self.env = env @ (UP_AXIS_TO_Y_UP[up] * unit).T
        robot, vertices, up, unit = read_collada(cfg.parent / values["robot"])
        turn = UP_AXIS_TO_Y_UP[up] * unit
        self.centre = vertices.mean(axis=0) @ turn.T
        self.robot = robot @ turn.T - self.centre
        self.start, self.goal = _pose(values, "start"), _pose(values, "goal")
        self.lower = np.array([float(values[f"volume.min.{c}"]) for c in "xyz"])
        self.upper = np.array([float(values[f"volume.max.{c}"]) for c in "xyz"])
        self.robot_points = np.unique(self.robot.reshape(-1, 3), axis=0)
        self.env_points = np.unique(self.env.reshape(-1, 3), axis=0)
        self.reach = float(np.max(np.linalg.norm(self.robot_points, axis=1)))
        self.feature = problem.feature
        self.step = self.feature / STEPS_PER_FEATURE
        world = write_problems.FILE_TO_WORLD
        self.env_solid = Solid.of(problem.env_blocks, world)
        self.robot_solid = Solid.of(problem.robot_blocks, world)
        self._robot = fcl.CollisionObject(_bvh(self.robot), fcl.Transform())
        self._env = fcl.CollisionObject(_bvh(self.env), fcl.Transform())
        self._request = fcl.CollisionRequest()
        self.checks = 0
        self.touch_checks = 0

    def _place(self, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        turn, position = matrix(state), np.array(state[:3], dtype=np.float64)
        self._robot.setTransform(fcl.Transform(turn, position))
        return turn, position

    def touches(self, state: np.ndarray) -> bool:
        """True when the robot's triangles touch the environment's at ``state`` (plain FCL)."""
        self.touch_checks += 1
        q = np.asarray(state[3:7], dtype=np.float64)
        self._robot.setTranslation(np.asarray(state[:3], dtype=np.float64))
        self._robot.setQuatRotation(q / math.sqrt(float(q @ q)))
        return bool(fcl.collide(self._robot, self._env, self._request, fcl.CollisionResult()))

    def contained(self, state: np.ndarray) -> bool:
        """True when a robot vertex lies in a closed box of the environment or an
        environment vertex in a box of the robot."""
        turn, position = self._place(state)
        if self.env_solid.holds(self.robot_points @ turn.T + position):
            return True
        near = self.env_points[np.linalg.norm(self.env_points - position, axis=1) < self.reach]
        return self.robot_solid.holds((near - position) @ turn)

    def collides(self, state: np.ndarray) -> bool:
        """The zero-clearance check: FCL's triangles, then the containment test."""
        self.checks += 1
        return self.touches(state) or self.contained(state)

    def clearance(self, state: np.ndarray) -> float:
        """FCL's distance between the robot's and the environment's triangles at ``state``
        (0 when they touch); -1 when one solid is inside the other."""
        if self.contained(state):
            return -1.0
        self._place(state)
        result = fcl.DistanceResult()
        return float(fcl.distance(self._robot, self._env, fcl.DistanceRequest(), result))

    def steps(self, a: np.ndarray, b: np.ndarray) -> int:
        """How many equal steps the motion a -> b needs so that no point moves more than
        ``self.step`` per step."""
        travel = float(np.linalg.norm(b[:3] - a[:3])) + self.reach * rotations.angle_one(a[3:], b[3:])
        return max(1, math.ceil(travel / self.step))

    def motion(self, a: np.ndarray, b: np.ndarray, n: int | None = None) -> np.ndarray:
        """The states of the motion a -> b at ``n`` (default :meth:`steps`) equal steps, both
        ends included, (n + 1, 7)."""
        n = self.steps(a, b) if n is None else n
        t = np.linspace(0.0, 1.0, n + 1)
        positions = a[:3] + t[:, None] * (b[:3] - a[:3])
        return np.hstack([positions, rotations.slerp(a[3:], b[3:], t)])

    def first_collision(self, path: np.ndarray) -> tuple[int, np.ndarray] | None:
        """The first segment index and state of ``path`` (k, 7) that collides on the dense
        check, or None when the whole path is free."""
        for i in range(len(path) - 1):
            for state in self.motion(path[i], path[i + 1]):
                if self.collides(state):
                    return i, state
        return None

    def in_volume(self, state: np.ndarray) -> bool:
        return bool(np.all(self.lower <= state[:3]) and np.all(state[:3] <= self.upper))


def read_witness(path: Path) -> np.ndarray:
    import json

    doc = json.loads(Path(path).read_text(encoding="utf-8"))
    return np.array(doc["poses"], dtype=np.float64)


def same_state(a: np.ndarray, b: np.ndarray, tol: float = 1e-6) -> bool:
    """True when two states agree to ``tol`` (a quaternion and its negative agree)."""
    if not np.allclose(a[:3], b[:3], atol=tol * max(1.0, float(np.max(np.abs(b[:3]))))):
        return False
    return bool(min(np.max(np.abs(a[3:] - b[3:])), np.max(np.abs(a[3:] + b[3:]))) <= tol)


def check_problem(folder: Path, problem: write_problems.Problem | None = None) -> list[str]:
    """Check one problem folder's start, goal and witness; returns the faults found."""
    name = problem.name if problem is not None else folder.name
    world = World(folder / f"{name}.cfg", problem)
    path = read_witness(folder / "witness.json")
    faults = []
    for what, state in (("start", world.start), ("goal", world.goal)):
        room = world.clearance(state)
        if room < 0.01 * world.reach:
            faults.append(f"{name}: the {what} has {room:.4g} of room, less than 1 % of the robot's reach")
    if not (same_state(path[0], world.start) and same_state(path[-1], world.goal)):
        faults.append(f"{name}: the witness does not run from the start to the goal")
    if not all(world.in_volume(s) for s in path):
        faults.append(f"{name}: a witness pose lies outside the volume")
    hit = world.first_collision(path)
    if hit is not None:
        faults.append(f"{name}: the witness collides on segment {hit[0]} at {np.round(hit[1], 4).tolist()}")
    return faults


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    root = Path(args[0] if args else "problems")
    names = args[1:] or list(write_problems.NAMES)
    bad = 0
    for name in names:
        folder = root / name
        if not folder.is_dir():
            continue
        world = World(folder / f"{name}.cfg")
        path = read_witness(folder / "witness.json")
        faults = check_problem(folder)
        steps = sum(world.steps(a, b) for a, b in itertools.pairwise(path))
        print(f"{name}: {len(path)} poses, {steps} dense steps of at most {world.step:.4g}, "
              f"start room {world.clearance(world.start):.4g}, goal room {world.clearance(world.goal):.4g}: "
              + ("; ".join(faults) if faults else "free"))
        bad += bool(faults)
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
