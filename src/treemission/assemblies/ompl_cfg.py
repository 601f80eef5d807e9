"""OMPL.app's rigid-body problems: the ``[problem]`` section of a ``.cfg`` file with its
COLLADA meshes, read as OMPL.app itself reads them.

The keys (OMPL.app's benchmark and GUI read the same ones): ``robot`` and ``world``
(mesh files relative to the .cfg), ``start.x/y/z``, ``start.theta`` (radians) about
``start.axis.x/y/z``, the same for ``goal``, and optionally ``volume.min.x/y/z`` and
``volume.max.x/y/z`` (the box the robot frame's origin stays in). OMPL.app passes any
other key of ``[problem]`` on to the planners, so it is ignored here too, as are the
other sections. Only SE(3) problems are read (a 2-D one has no ``start.z``).

OMPL.app's meshes go through assimp, and two of its steps decide where the parts are:

* assimp's COLLADA importer puts the file's ``<up_axis>`` on the scene root so that the
  scene is Y-up: Z_UP files are turned (x, y, z) -> (x, z, -y), X_UP files
  (x, y, z) -> (-y, x, z); a declared ``<unit meter="s">`` scales by s. This applies to
  the world and the robot alike.
* OMPL.app's geometry code subtracts the robot's centre, the mean of all the vertices
  of its scene (as assimp presents them: each primitive's corners, with corners of
  equal position, normal and texture coordinate joined), from the robot's triangles
  before applying a state: the robot frame's origin is that centre.

Coordinates carry no unit: they are read as mm (``unit`` says otherwise). The moving
part has no axis of symmetry (SE(3)); its mass is that of a nominal density. There is
no floor. Meshes are taken as they are (open surfaces, soups, overlapping closed boxes:
see :mod:`.meshes`).
"""

from __future__ import annotations

import io
import math
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import trimesh

from ..errors import InputError
from ..files import shown
from ..geometry import rotations
from ..limits import MAX_ANGLE_RAD, MAX_COORDINATE_MM, MAX_PROBLEM_FILE_BYTES, name_problem, safe_name
from ..model.assembly import Assembly, Box, MovingPart, Placement, StaticPart, Vec3
from .meshes import from_triangles, mass_properties, one_line, read_input, resolved, transformed, unit_scale, usable

NOMINAL_DENSITY = 1000.0
"""kg/m^3 of the robot: OMPL.app's problems have no mass."""

UP_AXIS_TO_Y_UP = {
    "Y_UP": np.eye(3),
    "Z_UP": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]),
    "X_UP": np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
}
"""The rotation assimp's COLLADA importer applies to a file of each ``<up_axis>``."""

POSE_KEYS = ("x", "y", "z", "theta", "axis.x", "axis.y", "axis.z")
VOLUME_KEYS = tuple(f"volume.{end}.{c}" for end in ("min", "max") for c in "xyz")
KNOWN_KEYS = ("name", "robot", "world", *(f"{w}.{k}" for w in ("start", "goal") for k in POSE_KEYS), *VOLUME_KEYS,
              "objective", "objective.threshold", "threshold", "solution_length", "control")
"""The ``[problem]`` keys OMPL.app declares."""


ENVIRONMENT_RGBA = (0.6, 0.6, 0.65, 0.3)
"""The environment's colour: see-through, so that pictures show the robot inside a room
or a tube (OMPL.app's environments mostly enclose it)."""


def parse_cfg(path: Path) -> dict[str, str]:
    """The ``[problem]`` section of a .cfg file as key -> value text, read like OMPL.app's
    config parser: ``key = value`` lines, ``#`` starts a comment, other sections skipped.
    A key given twice in ``[problem]`` is refused."""
    data = read_input(path, "problem file", MAX_PROBLEM_FILE_BYTES, record=False)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError(f"{shown(path)}: a problem file must be UTF-8 text") from None
    section: str | None = None
    values: dict[str, str] = {}
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if line.startswith("[") and line.endswith("]"):
            section = line[1:-1].strip()
            continue
        key, sep, value = line.partition("=")
        if not sep or not key.strip():
            got = raw.strip() if len(raw.strip()) <= 60 else raw.strip()[:57] + "..."
            raise InputError(f"{path}, line {number}: expected 'key = value' or '[section]', got {got!r}")
        if section != "problem":
            continue
        key = key.strip()
        if key in values:
            raise InputError(f"{path}, line {number}: [problem] {key} is given twice")
        values[key] = value.strip()
    if section is None and not values:
        raise InputError(f"{path}: no [problem] section")
    return values


class _Problem:
    """The [problem] values of one file, with typed getters naming the file."""

    def __init__(self, path: Path, values: dict[str, str]) -> None:
        self.path, self.values = path, values

    def text(self, key: str) -> str:
        value = self.values.get(key, "")
        if not value:
            raise InputError(f"{self.path}: [problem] {key} is missing")
        return value

    def number(self, key: str) -> float:
        text = self.text(key)
        shown_text = text if len(text) <= 40 else text[:37] + "..."
        try:
            value = float(text)
        except ValueError:
            raise InputError(f"{self.path}: [problem] {key} must be a number, got {shown_text!r}") from None
        if not math.isfinite(value):
            raise InputError(f"{self.path}: [problem] {key} must be finite, got {shown_text!r}")
        return value

    def vector(self, prefix: str) -> np.ndarray:
        return np.array([self.number(f"{prefix}.{c}") for c in "xyz"])

    def point(self, prefix: str, scale: float) -> np.ndarray:
        """``prefix.x/y/z`` in mm (``scale`` mm per unit), within the coordinate bound."""
        point: np.ndarray = self.vector(prefix) * scale
        if np.abs(point).max() > MAX_COORDINATE_MM:
            raise InputError(f"{self.path}: [problem] {prefix} has a coordinate of {np.abs(point).max():g} mm, beyond "
                             f"the limit of {MAX_COORDINATE_MM:g} mm")
        return point

    def placement(self, which: str, scale: float) -> Placement:
        """``start`` or ``goal``: position, and the turn by theta (rad) about the axis,
        as OMPL's SO3 setAxisAngle makes it (the axis normalised; a zero axis gives the
        identity)."""
        position = self.point(which, scale)
        axis, theta = self.vector(f"{which}.axis"), self.number(f"{which}.theta")
        if abs(theta) > MAX_ANGLE_RAD:
            raise InputError(f"{self.path}: [problem] {which}.theta is {theta:g} rad, beyond the limit of "
                             f"{MAX_ANGLE_RAD:g} rad")
        quat = rotations.from_axis_angle(axis, theta) if np.linalg.norm(axis) >= 1e-9 else np.array([1.0, 0, 0, 0])
        return Placement(_vec3(position), (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3])))


def _vec3(v: np.ndarray) -> Vec3:
    return (float(v[0]), float(v[1]), float(v[2]))


def _keys(prim: Any, index: np.ndarray) -> np.ndarray:
    """Per corner of a primitive: position, normal and first texture coordinate, (k, d)."""
    columns = [np.asarray(prim.vertex)[index].reshape(-1, 3)]
    if prim.normal is not None and prim.normal_index is not None:
        columns.append(np.asarray(prim.normal)[prim.normal_index].reshape(-1, 3))
    if prim.texcoordset and prim.texcoord_indexset:
        uv = np.asarray(prim.texcoordset[0])
        columns.append(uv[prim.texcoord_indexset[0]].reshape(-1, uv.shape[-1]))
    return np.hstack(columns)


def read_collada(path: Path) -> tuple[np.ndarray, np.ndarray, str, float]:
    """A COLLADA file's triangles as corner positions (m, 3, 3) in the file's frame with
    node transforms applied, the vertices assimp would list (n, 3), its ``<up_axis>``
    and its metres per unit."""
    import collada
    from collada.lineset import BoundLineSet
    from collada.polylist import BoundPolylist
    from collada.triangleset import BoundTriangleSet

    if path.suffix.lower() != ".dae":
        raise InputError(f"{path}: OMPL.app problems are read with COLLADA (.dae) meshes, got {path.suffix!r}")
    data = read_input(path)  # the bytes recorded are the bytes read
    ignore = [collada.common.DaeUnsupportedError, collada.common.DaeBrokenRefError]
    triangles, vertices = [], []
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore", PendingDeprecationWarning)  # pycollada's numpy.matrix
            doc = collada.Collada(io.BytesIO(data), ignore=ignore)
            for bound in doc.scene.objects("geometry") if doc.scene is not None else ():
                for prim in bound.primitives():
                    if isinstance(prim, BoundPolylist):  # polygons too
                        prim = prim.triangleset()
                    if not isinstance(prim, BoundTriangleSet | BoundLineSet) or prim.vertex is None:
                        continue
                    index = np.asarray(prim.vertex_index)
                    if index.size == 0:
                        continue
                    if isinstance(prim, BoundTriangleSet):
                        triangles.append(np.asarray(prim.vertex)[index])
                    vertices.append(np.unique(_keys(prim, index), axis=0)[:, :3])
        up, unit_text = _asset(doc)
    except Exception as exc:  # pycollada and its XML parser raise many types for a malformed file
        raise InputError(f"{path}: cannot read the COLLADA file ({one_line(exc)})") from exc
    if not triangles:
        raise InputError(f"{path}: the file's scene holds no triangles")
    if up not in UP_AXIS_TO_Y_UP:
        raise InputError(f"{path}: unknown <up_axis> {up[:40]!r}; COLLADA knows {', '.join(UP_AXIS_TO_Y_UP)}")
    try:
        unit = 1.0 if unit_text is None else float(unit_text)
    except ValueError:
        unit = math.nan
    if not (math.isfinite(unit) and unit > 0):
        raise InputError(f"{path}: <unit meter> must be a positive number, got {(unit_text or '')[:40]!r}")
    return np.concatenate(triangles), np.concatenate(vertices), up, unit


def _asset(doc: Any) -> tuple[str, str | None]:
    """The ``<up_axis>`` text (``Y_UP`` without one) and the ``<unit meter>`` attribute
    (None without one) as the file writes them: pycollada takes an unknown axis for Y_UP
    and drops a unit it cannot read, which would read the file in another frame."""
    import collada

    asset = doc.xmlnode.find(collada.tag("asset"))
    node = asset.find(collada.tag("up_axis")) if asset is not None else None
    up = (node.text or "").strip() if node is not None else "Y_UP"
    unit = asset.find(collada.tag("unit")) if asset is not None else None
    meter = unit.get("meter") if unit is not None else None
    return up, (meter.strip() if isinstance(meter, str) else None)


def ompl_mesh(path: Path, scale: float) -> tuple[trimesh.Trimesh, np.ndarray]:
    """A mesh file as OMPL.app sees it, in mm (``scale`` mm per OMPL unit): turned
    Y-up and scaled by its declared unit as assimp does, closed; and the mean of its
    vertices as OMPL.app computes a robot's centre (3,)."""
    corners, vertices, up, unit = read_collada(path)
    convert = UP_AXIS_TO_Y_UP[up] * unit * scale
    with np.errstate(all="ignore"):  # a huge or NaN coordinate is refused next, not warned about
        points, centre = corners.reshape(-1, 3) @ convert.T, vertices.mean(axis=0) @ convert.T
    try:
        mesh = from_triangles(points, np.arange(corners.shape[0] * 3).reshape(-1, 3))
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None
    if not np.isfinite(centre).all():
        raise InputError(f"{path}: the mean of the vertices is not a finite point")
    return usable(mesh, path), centre


def read_ompl_cfg(path: Path, unit: str = "mm") -> Assembly:
    """The assembly of an OMPL.app rigid-body problem (see the module docstring); its
    coordinates in ``unit`` (default mm). Raises :class:`InputError` with a one-line
    message on any mistake in the file or its meshes."""
    path = Path(path)
    scale = unit_scale(unit, f"{path}: the coordinates' unit")
    problem = _Problem(path, parse_cfg(path))
    if "control" in problem.values:
        raise InputError(f"{path}: a control problem (control = {problem.values['control']}); only geometric "
                         f"rigid-body problems are read")
    if "start.z" not in problem.values and "start.axis.x" not in problem.values and "start.theta" in problem.values:
        raise InputError(f"{path}: a 2-D (SE(2)) problem, without start.z; only SE(3) problems are read")
    start, goal = problem.placement("start", scale), problem.placement("goal", scale)
    world, _ = ompl_mesh(resolved(path.parent / problem.text("world")), scale)
    robot_file = resolved(path.parent / problem.text("robot"))
    robot, centre = ompl_mesh(robot_file, scale)
    robot = transformed(robot, np.eye(3), -centre)
    given = [k for k in VOLUME_KEYS if k in problem.values]
    if given and len(given) != len(VOLUME_KEYS):
        missing = [k for k in VOLUME_KEYS if k not in problem.values]
        raise InputError(f"{path}: [problem] gives part of the volume; missing {', '.join(missing)}")
    if given:
        lower, upper = problem.point("volume.min", scale), problem.point("volume.max", scale)
        if np.any(upper <= lower):
            raise InputError(f"{path}: [problem] volume.min must be below volume.max on every axis, got "
                             f"{_vec3(lower)} .. {_vec3(upper)}")
    else:
        # OMPL.app: the bounds of the environment, grown to hold the start and goal.
        points = np.vstack([world.bounds, [start.position, goal.position]])
        lower, upper = points.min(axis=0), points.max(axis=0)
    volume = Box(_vec3(lower), _vec3(upper))
    for what, placement in (("start", start), ("goal", goal)):
        if not volume.contains(np.asarray(placement.position)):
            raise InputError(f"{path}: the {what} position {placement.position} lies outside the volume "
                             f"{volume.lower} .. {volume.upper}")
    name = problem.values.get("name") or safe_name(path.stem)
    reason = name_problem(name)
    if reason is not None:
        raise InputError(f"{path}: [problem] name cannot be {name[:40]!r}: {reason}")
    try:
        mass = mass_properties(robot, density=NOMINAL_DENSITY)
    except InputError as exc:
        raise InputError(f"{robot_file}: the robot, at OMPL.app's nominal {NOMINAL_DENSITY:g} kg/m^3: {exc}") from None
    moving = MovingPart("robot", robot, mass)
    centre_text = ", ".join(f"{v:.6g}" for v in centre)
    return Assembly(
        name=name,
        static=(StaticPart("environment", world, rgba=ENVIRONMENT_RGBA),),
        moving=moving,
        start=start,
        goal=goal,
        volume=volume,
        notes=(("source", f"OMPL.app problem {path.name}: meshes turned Y-up as assimp does; the robot frame's "
                          f"origin is the mean of its vertices, ({centre_text}) mm in the world's frame"),),
        description=f"OMPL.app rigid-body problem {name}",
    )


__all__ = ["KNOWN_KEYS", "NOMINAL_DENSITY", "UP_AXIS_TO_Y_UP", "parse_cfg", "read_collada", "read_ompl_cfg"]
