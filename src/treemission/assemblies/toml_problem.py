"""treemission's own problem files: an assembly from mesh files, described in TOML.

The README's section "Problem files" documents the format with a complete example. In
short: ``[problem]`` (name, description, the file's ``unit``), one ``[[static]]`` table
per fixed part, ``[moving]`` (the part to take out, with its density or mass and
optionally its axis of symmetry), ``[start]``, ``[goal]`` (a placement, or
``outside = {lower, upper}``), ``[volume]``, optionally ``[floor]``, ``[[camera]]`` and
``[planning]`` (the problem's default collision ``resolution`` and ``clearance``). A part may list
``pieces``: convex mesh files that together make up its solid, MuJoCo's collision
pieces for it; they count as exact only when manifold booleans prove their union is the
part's solid, and otherwise carry a rigorous bound of their error
(:func:`treemission.geometry.pieces.proven`).

A file with several parts that may leave (a disassembly) gives, instead of ``[moving]``
and ``[start]``, one ``[[removable]]`` table per such part, in the order a sequence
tries them: the keys of ``[moving]`` plus its place in the assembly (``position``,
``quaternion`` | ``rotation``), optionally its own ``goal`` (the forms of ``[goal]``, as
an inline table), ``space`` (e.g. ``"R3"``: translation only), ``clearance``,
``resolution`` and ``note``; the top-level ``[goal]`` is then the default goal of the
parts that bring none. :func:`read_toml_disassembly` reads both kinds of file;
:func:`read_toml_problem` only the single-part kind.

Every length in the file and in its meshes is in the file's unit and is stored in mm;
angles are degrees; mesh paths are relative to the file. Every mistake (a missing key,
an unknown one, a wrong type, an unreadable or open mesh) is an :class:`InputError` with
a one-line message naming the file and the table.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import trimesh

from ..errors import InputError
from ..files import shown
from ..geometry import rotations
from ..geometry.pieces import fills_box, hull_volume, is_convex, proven
from ..geometry.revolution import revolution_hull
from ..geometry.sphere import minimal_rotation
from ..limits import (
    MAX_ANGLE_RAD,
    MAX_CAMERAS,
    MAX_COORDINATE_MM,
    MAX_DENSITY,
    MAX_FOVY_DEG,
    MAX_MASS_KG,
    MAX_PARTS,
    MAX_PIECES,
    MAX_PROBLEM_FILE_BYTES,
    MIN_DENSITY,
    MIN_FOVY_DEG,
    MIN_MASS_KG,
    name_problem,
    safe_name,
)
from ..model.assembly import (
    RGBA,
    Assembly,
    Box,
    Camera,
    ConvexPiece,
    Decomposition,
    Floor,
    Goal,
    MovingPart,
    OutsideBox,
    Placement,
    Quat,
    StaticPart,
    Vec3,
)
from ..model.disassembly import Disassembly, RemovablePart
from .meshes import closed, mass_properties, read_input, read_mesh, resolved, symmetry_error, transformed, unit_scale

T = TypeVar("T")

TABLES = ("problem", "static", "moving", "start", "removable", "goal", "volume", "floor", "camera", "planning")
"""The top-level tables of a problem file."""

SPACE_NAMES = ("R3xS2", "SE3", "R3")
"""The state spaces a removable part's ``space`` may name: the names of
``treemission.spaces.SPACES`` (a layer above this one; a test holds the two equal)."""

KEYS = {
    "problem": ("name", "description", "unit"),
    "static": ("name", "mesh", "visual", "pieces", "position", "quaternion", "rotation", "rgba", "density"),
    "moving": ("name", "mesh", "visual", "pieces", "density", "mass", "axis", "rgba"),
    "removable": ("name", "mesh", "visual", "pieces", "density", "mass", "axis", "rgba", "position", "quaternion",
                  "rotation", "goal", "space", "clearance", "resolution", "note"),
    "part_goal": ("position", "quaternion", "rotation", "outside"),
    "start": ("position", "quaternion", "rotation", "note"),
    "goal": ("position", "quaternion", "rotation", "outside", "note"),
    "volume": ("lower", "upper"),
    "floor": ("height",),
    "camera": ("name", "position", "target", "fovy"),
    "planning": ("resolution", "clearance"),
    "rotation": ("axis", "angle"),
    "outside": ("lower", "upper"),
}
"""The keys each table may hold."""

SYMMETRY_TOLERANCE = (0.1, 0.02)
"""A declared axis of symmetry is accepted when turning the part about it moves its
surface by at most 0.1 mm + 2 % of its reach (room for a faceted round part)."""

CONVEX_RTOL = 1e-6
"""A listed piece is convex when trimesh says so or its volume is its hull's to this
relative tolerance."""

QUAT_TOLERANCE = 1e-3
"""A quaternion whose length is this close to 1 is normalised; any other is refused."""


class _Table:
    """One TOML table with the file and table it came from, for messages."""

    def __init__(self, data: object, where: str, kind: str) -> None:
        if not isinstance(data, dict):
            raise InputError(f"{where} must be a table")
        self.data: dict[str, Any] = data
        self.where = where
        unknown = sorted(set(data) - set(KEYS[kind]))
        if unknown:
            raise InputError(f"{where}: unknown key {unknown[0]!r}; known keys: {', '.join(sorted(KEYS[kind]))}")

    def has(self, key: str) -> bool:
        return key in self.data

    def _get(self, key: str, default: T | None, check: Callable[[Any], T], what: str) -> T:
        if key not in self.data:
            if default is None:
                raise InputError(f"{self.where}: {key!r} is missing ({what})")
            return default
        try:
            return check(self.data[key])
        except (TypeError, ValueError, OverflowError):  # OverflowError: an integer beyond every float
            raise InputError(f"{self.where}: {key!r} must be {what}, got {_brief(self.data[key])}") from None

    def text(self, key: str, default: str | None = None) -> str:
        def check(v: Any) -> str:
            if not isinstance(v, str) or not v.strip():
                raise TypeError
            return v.strip()
        return self._get(key, default, check, "a non-empty string")

    def number(self, key: str, default: float | None = None, positive: bool = False,
               within: tuple[float, float] | None = None, unit: str = "") -> float:
        """A number; ``positive``: above 0; ``within``: from low to high (the bounds in
        the message, with ``unit``)."""
        def check(v: Any) -> float:
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or (positive and v <= 0):
                raise ValueError
            if within is not None and not within[0] <= v <= within[1]:
                raise ValueError
            return float(v)
        what = "a positive number" if positive else "a finite number"
        if within is not None:
            what = f"a number from {within[0]:g} to {within[1]:g}{unit}"
        return self._get(key, default, check, what)

    def vector(self, key: str, n: int = 3, default: tuple[float, ...] | None = None) -> tuple[float, ...]:
        def check(v: Any) -> tuple[float, ...]:
            if not isinstance(v, list) or len(v) != n:
                raise ValueError
            if not all(not isinstance(x, bool) and isinstance(x, int | float) and math.isfinite(x) for x in v):
                raise ValueError
            return tuple(float(x) for x in v)
        return self._get(key, default, check, f"a list of {n} finite numbers")

    def lengths(self, key: str, scale: float, default: tuple[float, ...] | None = None) -> Vec3:
        """A point (3 lengths in the file's unit) in mm, within the coordinate bound."""
        values = self.vector(key, 3, default)
        point = _vec3(values, scale)
        if max(abs(v) for v in point) > MAX_COORDINATE_MM:
            raise InputError(f"{self.where}: {key!r} holds a coordinate of {max(abs(v) for v in point):g} mm, beyond "
                             f"the limit of {MAX_COORDINATE_MM:g} mm")
        return point

    def length(self, key: str, scale: float, default: float | None = None, positive: bool = False) -> float:
        """A length in the file's unit, in mm, within the coordinate bound."""
        value = self.number(key, default, positive) * scale
        if abs(value) > MAX_COORDINATE_MM:
            raise InputError(f"{self.where}: {key!r} is {value:g} mm, beyond the limit of {MAX_COORDINATE_MM:g} mm")
        return value

    def name(self, key: str = "name", default: str | None = None) -> str:
        """A name of a problem, part or camera (:func:`~treemission.limits.name_problem`)."""
        value = self.text(key, default)
        reason = name_problem(value)
        if reason is not None:
            raise InputError(f"{self.where}: {key!r} cannot be {_brief(value)}: {reason}")
        return value

    def table(self, key: str, kind: str) -> _Table:
        return _Table(self.data[key], f"{self.where} {key}", kind)


def _brief(value: object) -> str:
    """A value for a one-line message: its repr, cut to 60 characters."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _vec3(values: tuple[float, ...], scale: float = 1.0) -> Vec3:
    return (values[0] * scale, values[1] * scale, values[2] * scale)


def _quat(values: Any) -> Quat:
    q = np.asarray(values, dtype=np.float64)
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]))


def _rotation(table: _Table) -> Quat:
    """The orientation a table gives as ``quaternion = [w, x, y, z]`` or as
    ``rotation = {axis = [x, y, z], angle = degrees}``; the identity if neither."""
    if table.has("quaternion") and table.has("rotation"):
        raise InputError(f"{table.where}: give the orientation as 'quaternion' or as 'rotation', not both")
    if table.has("quaternion"):
        q = np.asarray(table.vector("quaternion", 4))
        norm = float(np.linalg.norm(q))
        if abs(norm - 1.0) > QUAT_TOLERANCE:
            raise InputError(f"{table.where}: 'quaternion' must be a unit quaternion [w, x, y, z], got "
                             f"{table.data['quaternion']} (length {norm:.6g})")
        return _quat(q / norm)
    if table.has("rotation"):
        turn = table.table("rotation", "rotation")
        axis = np.asarray(turn.vector("axis"))
        if not np.linalg.norm(axis) > 1e-9:
            raise InputError(f"{turn.where}: 'axis' must not be zero")
        limit = math.degrees(MAX_ANGLE_RAD)
        angle = turn.number("angle", within=(-limit, limit), unit=" degrees")
        return _quat(rotations.from_axis_angle(axis, math.radians(angle)))
    return (1.0, 0.0, 0.0, 0.0)


def _placement(table: _Table, scale: float, required: bool = True) -> Placement:
    """``position`` (required, or the origin) and orientation of a table."""
    position = table.lengths("position", scale, default=None if required else (0.0, 0.0, 0.0))
    return Placement(position, _rotation(table))


def _rgba(table: _Table, default: RGBA) -> RGBA:
    values = table.vector("rgba", 4, default)
    if not all(0.0 <= v <= 1.0 for v in values):
        raise InputError(f"{table.where}: 'rgba' must be 4 numbers from 0 to 1, got {list(values)}")
    return (values[0], values[1], values[2], values[3])


def _box(table: _Table, scale: float) -> Box:
    lower, upper = table.lengths("lower", scale), table.lengths("upper", scale)
    if any(hi <= lo for lo, hi in zip(lower, upper, strict=True)):
        raise InputError(f"{table.where}: 'lower' must be below 'upper' on every axis, got "
                         f"{table.data['lower']} .. {table.data['upper']}")
    return Box(lower, upper)


class _Reader:
    """Reads one problem file; holds its directory and unit."""

    def __init__(self, path: Path) -> None:
        self.path = path
        data = read_input(path, "problem file", MAX_PROBLEM_FILE_BYTES, record=False)
        try:
            doc = tomllib.loads(data.decode("utf-8"))
        except UnicodeDecodeError:
            raise InputError(f"{shown(path)}: a problem file must be UTF-8 text") from None
        except tomllib.TOMLDecodeError as exc:
            raise InputError(f"{shown(path)}: not valid TOML ({' '.join(str(exc).split())[:200]})") from None
        except RecursionError:
            raise InputError(f"{shown(path)}: not valid TOML (arrays or tables nested too deeply)") from None
        except ValueError as exc:  # an integer of more digits than Python converts
            raise InputError(f"{shown(path)}: not valid TOML ({' '.join(str(exc).split())[:120]})") from None
        unknown = sorted(set(doc) - set(TABLES))
        if unknown:
            raise InputError(f"{path}: unknown table [{unknown[0]}]; tables: {', '.join(TABLES)}")
        self.doc = doc
        problem = self._table("problem")
        self.name = problem.name("name", safe_name(path.stem))
        self.description = problem.data.get("description", "")
        if not isinstance(self.description, str):
            raise InputError(f"{problem.where}: 'description' must be a string")
        if not problem.has("unit"):
            raise InputError(f"{problem.where}: 'unit' is missing; units: mm, cm, m, inch")
        self.scale = unit_scale(problem.data["unit"], f"{problem.where} unit")

    def several(self) -> bool:
        """True for a file of ``[[removable]]`` parts, False for one of ``[moving]`` and
        ``[start]``; :class:`InputError` for a file that mixes the two or has neither."""
        single = [t for t in ("moving", "start") if t in self.doc]
        if "removable" in self.doc:
            if single:
                raise InputError(f"{self.path.name}: give either [moving] and [start] (one part to take out) or "
                                 f"[[removable]] tables (several), not both; [{single[0]}] is given too")
            return True
        if "moving" not in self.doc:
            raise InputError(f"{self.path}: the table [moving] is missing (or give [[removable]] tables, one per "
                             f"part that may be taken out)")
        return False

    def _table(self, name: str) -> _Table:
        if name not in self.doc:
            raise InputError(f"{self.path}: the table [{name}] is missing")
        if isinstance(self.doc[name], list):
            raise InputError(f"{self.path}: [{name}] is one table, written [{name}], not [[{name}]]")
        return _Table(self.doc[name], f"{self.path.name} [{name}]", name)

    def _tables(self, name: str) -> list[_Table]:
        items = self.doc.get(name, [])
        if not isinstance(items, list):
            raise InputError(f"{self.path}: [[{name}]] is a list of tables, written [[{name}]]")
        return [_Table(item, f"{self.path.name} [[{name}]] #{i + 1}", name) for i, item in enumerate(items)]

    def _file(self, table: _Table, key: str) -> Path:
        return resolved(self.path.parent / table.text(key))

    def _mesh(self, table: _Table, key: str = "mesh") -> trimesh.Trimesh:
        return read_mesh(self._file(table, key), self.scale)

    def _visual(self, table: _Table) -> trimesh.Trimesh | None:
        return read_mesh(self._file(table, "visual"), self.scale) if table.has("visual") else None

    def _piece_files(self, table: _Table) -> list[Path] | None:
        """The files of a part's ``pieces`` list, or None without one."""
        if not table.has("pieces"):
            return None
        files = table.data["pieces"]
        if not isinstance(files, list) or not files or not all(isinstance(f, str) and f.strip() for f in files):
            raise InputError(f"{table.where}: 'pieces' must be a non-empty list of mesh file names, "
                             f"got {_brief(files)}")
        if len(files) > MAX_PIECES:
            raise InputError(f"{table.where}: 'pieces' lists {len(files)} files, more than the limit of {MAX_PIECES}")
        return [resolved(self.path.parent / f.strip()) for f in files]

    def _pieces(self, table: _Table, name: str, mesh: trimesh.Trimesh,
                align: np.ndarray | None = None) -> Decomposition | None:
        """A part's listed convex pieces (in its mesh's frame, turned by ``align`` as its
        mesh was), each checked closed and convex, with their measured fidelity."""
        files = self._piece_files(table)
        if files is None:
            return None
        width = max(2, len(str(len(files) - 1)))
        pieces = []
        for i, file in enumerate(files):
            piece = closed(read_mesh(file, self.scale), file)
            if not _convex(piece):
                raise InputError(f"{table.where}: the piece {file.name} is not convex (its volume "
                                 f"{float(piece.volume):.6g} mm^3 is less than its hull's "
                                 f"{hull_volume(piece):.6g}); a piece must be one convex solid")
            if align is not None and not np.array_equal(align, np.eye(3)):
                piece = transformed(piece, align)
            pieces.append(ConvexPiece(f"{name}_{i:0{width}d}", piece, is_box=fills_box(piece, CONVEX_RTOL)))
        return proven(mesh, tuple(pieces))

    def static(self) -> tuple[StaticPart, ...]:
        parts = []
        tables = self._tables("static")
        if len(tables) > MAX_PARTS:
            raise InputError(f"{self.path.name}: {len(tables)} [[static]] parts, more than the limit of {MAX_PARTS}")
        for table in tables:
            name, mesh = table.name(), self._mesh(table)
            parts.append(StaticPart(
                name=name, collision=mesh, visual=self._visual(table), pieces=self._pieces(table, name, mesh),
                placement=_placement(table, self.scale, required=False),
                rgba=_rgba(table, (0.6, 0.6, 0.65, 1.0)),
                density=(table.number("density", within=(MIN_DENSITY, MAX_DENSITY), unit=" kg/m^3")
                         if table.has("density") else None)))
        return tuple(parts)

    def moving(self) -> tuple[MovingPart, np.ndarray]:
        """The moving part, and the rotation (3, 3) that turned its mesh so that a
        declared axis became +z (identity without one): placements are corrected by it."""
        return self._part(self._table("moving"))

    def _part(self, table: _Table) -> tuple[MovingPart, np.ndarray]:
        """The part a ``[moving]`` or ``[[removable]]`` table describes, and the rotation
        (3, 3) that turned its mesh (:meth:`moving`)."""
        mesh, visual = self._mesh(table), self._visual(table)
        align = np.eye(3)
        axis: Vec3 | None = None
        if table.has("axis"):
            a = np.asarray(table.vector("axis"))
            if not np.linalg.norm(a) > 1e-9:
                raise InputError(f"{table.where}: 'axis' must not be zero")
            align = minimal_rotation(a / np.linalg.norm(a), np.array([0.0, 0.0, 1.0]))
            mesh = transformed(mesh, align)
            visual = transformed(visual, align) if visual is not None else None
            axis = (0.0, 0.0, 1.0)
        if table.has("density") == table.has("mass"):
            raise InputError(f"{table.where}: give 'density' (kg/m^3) or 'mass' (kg), exactly one")
        name = table.name()
        try:
            if table.has("density"):
                density = table.number("density", within=(MIN_DENSITY, MAX_DENSITY), unit=" kg/m^3")
                mass = mass_properties(mesh, density=density)
            else:
                mass = mass_properties(mesh, mass=table.number("mass", within=(MIN_MASS_KG, MAX_MASS_KG), unit=" kg"))
        except InputError as exc:
            if str(exc).startswith(table.where):
                raise
            raise InputError(f"{table.where}: {exc}") from None
        part = MovingPart(name=name, collision=mesh, mass=mass, visual=visual, axis=axis,
                          pieces=self._pieces(table, name, mesh, align), rgba=_rgba(table, (0.78, 0.22, 0.2, 1.0)))
        if axis is not None:
            error, allowed = symmetry_error(mesh), SYMMETRY_TOLERANCE[0] + SYMMETRY_TOLERANCE[1] * part.reach
            if error > allowed:
                raise InputError(f"{table.where}: {part.name} is not symmetric about its 'axis' through its mesh "
                                 f"origin: turning it about the axis moves its surface by up to {error:.3g} mm "
                                 f"(at most {allowed:.3g} mm allowed); leave 'axis' out for a part without one")
            part = spun(part)
        return part, align

    def placement(self, name: str, align: np.ndarray) -> tuple[Placement, str | None]:
        table = self._table(name)
        return _aligned(_placement(table, self.scale), align), _note(table)

    def goal(self, align: np.ndarray) -> tuple[Goal, str | None]:
        table = self._table("goal")
        return self._goal_of(table, align), _note(table)

    def _goal_of(self, table: _Table, align: np.ndarray) -> Goal:
        """The goal a ``[goal]`` table (or a part's ``goal``) gives: a placement of the
        part as its file gives it, corrected by ``align``, or a box to be outside of."""
        if table.has("outside"):
            if any(table.has(k) for k in ("position", "quaternion", "rotation")):
                raise InputError(f"{table.where}: give a placement (position, rotation) or 'outside', not both")
            return OutsideBox(_box(table.table("outside", "outside"), self.scale))
        if not table.has("position"):
            raise InputError(f"{table.where}: give the goal as 'position' (and a rotation) or as "
                             f"'outside = {{ lower = [...], upper = [...] }}'")
        return _aligned(_placement(table, self.scale), align)

    def cameras(self) -> tuple[Camera, ...]:
        tables = self._tables("camera")
        if len(tables) > MAX_CAMERAS:
            raise InputError(f"{self.path.name}: {len(tables)} [[camera]] tables, more than the limit of {MAX_CAMERAS}")
        cameras: list[Camera] = []
        for t in tables:
            camera = Camera(t.name(), t.lengths("position", self.scale), t.lengths("target", self.scale),
                            t.number("fovy", 45.0, within=(MIN_FOVY_DEG, MAX_FOVY_DEG), unit=" degrees"))
            if any(c.name == camera.name for c in cameras):
                raise InputError(f"{t.where}: a camera named {camera.name!r} is given twice; camera names are unique")
            if camera.position == camera.target:
                raise InputError(f"{t.where}: 'target' is the camera's own 'position'; a camera looks elsewhere")
            cameras.append(camera)
        return tuple(cameras)

    def planning(self, key: str) -> float | None:
        """``[planning] resolution`` or ``clearance`` (the file's unit) in mm; None
        without it (the record's default, a fraction of the part's reach)."""
        if "planning" not in self.doc:
            return None
        return self._setting(self._table("planning"), key)

    def _setting(self, table: _Table, key: str) -> float | None:
        """A table's ``resolution`` (above 0) or ``clearance`` (at least 0), file's unit,
        in mm; None without it."""
        if not table.has(key):
            return None
        if key == "clearance":
            value = table.length(key, self.scale)
            if value < 0:
                raise InputError(f"{table.where}: 'clearance' must be at least 0, got {table.data[key]!r}")
            return value
        return table.length(key, self.scale, positive=True)

    def removable(self, volume: Box, default: tuple[Goal, bool] | None, static: tuple[StaticPart, ...]
                  ) -> tuple[RemovablePart, ...]:
        """The ``[[removable]]`` parts, in the file's order, each placed, with its goal
        (its own, else ``default``: the ``[goal]`` table's goal and whether that table
        gives an orientation), checked in ``volume``; their names unique among
        themselves and the ``static`` parts'."""
        tables = self._tables("removable")
        if len(tables) > MAX_PARTS:
            raise InputError(f"{self.path.name}: {len(tables)} [[removable]] parts, more than the limit of "
                             f"{MAX_PARTS}")
        taken = {part.name for part in static}
        parts = []
        for table in tables:
            name = table.name()
            if name in taken:
                raise InputError(f"{table.where}: a part named {name!r} is given twice; part names are unique")
            if name in ("floor", "world"):
                raise InputError(f"{table.where}: a part may not be named {name!r}")
            taken.add(name)
            space = table.text("space") if table.has("space") else None
            if space is not None and space not in SPACE_NAMES:
                raise InputError(f"{table.where}: 'space' must be one of {', '.join(SPACE_NAMES)}, got {space!r}")
            if space == "R3" and table.has("axis"):
                raise InputError(f"{table.where}: a part in the translation-only space R3 keeps its orientation, so "
                                 f"it has no use for an 'axis' (which plans it spinning freely); leave one out")
            if space == "R3xS2" and not table.has("axis"):
                raise InputError(f"{table.where}: space R3xS2 needs the part's 'axis' of symmetry")
            part, align = self._part(table)
            placement = _aligned(_placement(table, self.scale), align)
            _inside(volume, placement, "part's", table.where)
            goal = self._part_goal(table, align, placement, space, default)
            if isinstance(goal, Placement):
                _inside(volume, goal, "goal", table.where)
            parts.append(RemovablePart(part=part, placement=placement, goal=goal,
                                       resolution=self._setting(table, "resolution"),
                                       clearance=self._setting(table, "clearance"), space=space,
                                       note=_note(table) or ""))
        return tuple(parts)

    def _part_goal(self, table: _Table, align: np.ndarray, placement: Placement, space: str | None,
                   default: tuple[Goal, bool] | None) -> Goal | None:
        """A removable part's goal: its own ``goal``, else the file's ``[goal]`` (a
        placement turned as the part's mesh was, so that every part gets its own copy;
        None for a region, the disassembly's default). A part in R3 keeps its
        orientation: a goal placement without one takes the part's, one with another is
        refused."""
        if table.has("goal"):
            inner = table.table("goal", "part_goal")
            goal = self._goal_of(inner, align)
            oriented, where = inner.has("quaternion") or inner.has("rotation"), inner.where
        elif default is None:
            raise InputError(f"{table.where}: 'goal' is missing and the file has no [goal] table to take it from; "
                             f"give the part 'goal = {{ position = [...] }}' or 'goal = {{ outside = {{ lower = "
                             f"[...], upper = [...] }} }}', or the file a [goal]")
        elif isinstance(default[0], OutsideBox):
            return None
        else:
            goal, oriented, where = _aligned(default[0], align), default[1], f"{self.path.name} [goal]"
        if space != "R3" or not isinstance(goal, Placement):
            return goal
        if not oriented:
            return Placement(goal.position, placement.quat)
        turn = rotations.angle_between(np.asarray(goal.quat), np.asarray(placement.quat))
        if float(turn) > 1e-6:
            raise InputError(f"{where}: the goal of {table.data.get('name')!r} turns it by "
                             f"{math.degrees(float(turn)):.4g} degrees, but a part in space R3 keeps its orientation; "
                             f"leave the goal's rotation out")
        return Placement(goal.position, placement.quat)

    def floor(self) -> Floor | None:
        if "floor" not in self.doc:
            return None
        return Floor(self._table("floor").length("height", self.scale))


def spun(part: MovingPart) -> MovingPart:
    """A part with an axis as the planner and MuJoCo must move it: its state has no roll,
    so between two states it may turn about its axis by any amount, and what it then
    occupies is its solid of revolution. Its collision mesh becomes the hull of that solid
    (:func:`~treemission.geometry.revolution.revolution_hull`), whose stacked prisms are
    its exact convex pieces; its own mesh stays what pictures show. (Pieces listed for the
    part describe the mesh, not the hull, and are not used.)"""
    hull = revolution_hull(part.collision)
    width = max(2, len(str(len(hull.prisms) - 1)))
    pieces = Decomposition(tuple(ConvexPiece(f"{part.name}_{i:0{width}d}", prism)
                                 for i, prism in enumerate(hull.prisms)), exact=True)
    return dataclasses.replace(part, collision=hull.mesh, visual=part.visual or part.collision, pieces=pieces,
                               spin_growth=hull.growth)


def _convex(mesh: trimesh.Trimesh) -> bool:
    """True when a closed mesh is convex: trimesh says so, or its volume is its hull's
    within :data:`CONVEX_RTOL` (:func:`~treemission.geometry.pieces.is_convex`)."""
    return bool(mesh.is_convex) or is_convex(mesh, CONVEX_RTOL)


def _aligned(placement: Placement, align: np.ndarray) -> Placement:
    """The placement of the realigned part frame that puts the part where ``placement``
    put the part as its file gives it: world = R v = R align^T (align v)."""
    if np.array_equal(align, np.eye(3)):
        return placement
    return Placement(placement.position, _quat(rotations.from_matrix(placement.rotation() @ align.T)))


def _note(table: _Table) -> str | None:
    return table.text("note") if table.has("note") else None


def _inside(volume: Box, placement: Placement, what: str, where: str) -> None:
    if not volume.contains(np.asarray(placement.position)):
        raise InputError(f"{where}: the {what} position {tuple(round(v, 6) for v in placement.position)} mm lies "
                         f"outside the working volume {volume.lower} .. {volume.upper} mm")


def read_toml_problem(path: Path) -> Assembly:
    """The assembly a TOML problem file describes (see the module docstring and the
    README); raises :class:`InputError` with a one-line message on any mistake in it,
    and for a file with ``[[removable]]`` parts (:func:`read_toml_disassembly` reads it)."""
    path = Path(path)
    reader = _Reader(path)
    if reader.several():
        count = len(reader.doc["removable"]) if isinstance(reader.doc["removable"], list) else 1
        raise InputError(f"{path.name} has {count} removable part{'s' if count != 1 else ''} ([[removable]]), not "
                         f"one [moving] part: take it apart with 'treemission sequence'")
    return _single(path, reader)


def _single(path: Path, reader: _Reader) -> Assembly:
    """The single-part assembly of a file with ``[moving]`` and ``[start]``."""
    static = reader.static()
    moving, align = reader.moving()
    start, start_note = reader.placement("start", align)
    goal, goal_note = reader.goal(align)
    volume = _box(reader._table("volume"), reader.scale)
    resolution, clearance = reader.planning("resolution"), reader.planning("clearance")
    _inside(volume, start, "start", path.name)
    if isinstance(goal, Placement):
        _inside(volume, goal, "goal", path.name)
    notes = tuple((topic, text) for topic, text in (("start", start_note), ("goal", goal_note)) if text)
    try:
        return Assembly(name=reader.name, static=static, moving=moving, start=start, goal=goal, volume=volume,
                        floor=reader.floor(), cameras=reader.cameras(), notes=notes,
                        description=reader.description.strip(), resolution=resolution,
                        clearance=clearance)
    except InputError as exc:
        raise InputError(f"{path.name}: {exc}") from None


def read_toml_disassembly(path: Path) -> Disassembly:
    """The disassembly a TOML problem file describes: its ``[[removable]]`` parts, or a
    single-part file's ``[moving]`` part as a disassembly of that one part; raises
    :class:`InputError` with a one-line message on any mistake in it."""
    path = Path(path)
    reader = _Reader(path)
    if not reader.several():
        return Disassembly.of(_single(path, reader))
    static = reader.static()
    volume = _box(reader._table("volume"), reader.scale)
    default: tuple[Goal, bool] | None = None
    goal_note = None
    if "goal" in reader.doc:
        table = reader._table("goal")
        default = reader._goal_of(table, np.eye(3)), table.has("quaternion") or table.has("rotation")
        goal_note = _note(table)
        if isinstance(default[0], Placement):
            _inside(volume, default[0], "goal", path.name)
    removable = reader.removable(volume, default, static)
    notes = (("goal", goal_note),) if goal_note else ()
    try:
        return Disassembly(name=reader.name, fixed=static, removable=removable, volume=volume,
                           goal=default[0] if default is not None else None, floor=reader.floor(),
                           cameras=reader.cameras(), notes=notes, description=reader.description.strip(),
                           resolution=reader.planning("resolution"), clearance=reader.planning("clearance"))
    except InputError as exc:
        raise InputError(f"{path.name}: {exc}") from None


__all__ = ["KEYS", "SPACE_NAMES", "TABLES", "read_toml_disassembly", "read_toml_problem"]
