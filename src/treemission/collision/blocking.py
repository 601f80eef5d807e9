"""Which part blocks which along straight-line translations: the directional blocking
relation of an assembly, in the manner of the non-directional blocking graph (Wilson &
Latombe 1994), sampled over a fixed set of directions.

Part ``i`` is blocked by part ``j`` in direction ``d`` when translating ``i`` along ``d``
from where it sits brings it within 1.5 times ``clearance`` (:data:`BLOCKED_FACTOR`, plus
:data:`MARCH_STEP`) of ``j`` before their bounding boxes
part. The test marches along ``d`` by FCL's distance between the two meshes: a pure
translation by ``s`` moves no point of the part more than ``s``, so a step no longer
than the distance cannot pass through ``j``, and "free" is proved, not sampled. Lengths
mm; directions are unit vectors (world).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import fcl
import numpy as np
import trimesh
from numpy.typing import NDArray

from ..geometry.directions import direction_name, directions26

Array = NDArray[np.float64]

MARCH_STEP = 0.01
"""mm: with :data:`BLOCKED_FACTOR`, how near a part may come to another along a direction
before it counts as blocked by it (the least step of the march)."""

BLOCKED_FACTOR = 1.5
"""A part that comes within this many times the clearance (plus :data:`MARCH_STEP`) of
another along a direction counts as blocked by it: each step of the march then moves it
at least half the clearance (a step moves it by its distance less the clearance)."""

MAX_MARCH_STEPS = 100_000
"""Distance steps along one direction before the march gives up and calls it blocked
(a part gliding along a surface at just above the clearance)."""


@dataclass(frozen=True)
class Blocking:
    """The blocking relation: ``directions`` (k, 3) and, per part that may move, per
    direction, the parts that block it there (``blocked[part][i]``)."""

    parts: tuple[str, ...]
    directions: Array
    blocked: Mapping[str, tuple[frozenset[str], ...]]
    clearance: float

    def free_directions(self, part: str, gone: Sequence[str] = ()) -> list[str]:
        """Names of the directions ``part`` translates out along once ``gone`` have left."""
        return [direction_name(d) for d, by in zip(self.directions, self.blocked[part], strict=True)
                if not by - set(gone)]

    def blockers(self, part: str) -> dict[str, int]:
        """Per other part, in how many directions it blocks ``part``."""
        counts: dict[str, int] = {}
        for by in self.blocked[part]:
            for name in by:
                counts[name] = counts.get(name, 0) + 1
        return dict(sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])))

    def to_json(self) -> dict[str, object]:
        """JSON-ready: per part, per direction name, the blocking parts (sorted)."""
        return {"clearance_mm": self.clearance, "directions": [direction_name(d) for d in self.directions],
                "blocked_by": {part: {direction_name(d): sorted(by) for d, by in
                                      zip(self.directions, rows, strict=True)}
                               for part, rows in self.blocked.items()}}


def _bvh(mesh: trimesh.Trimesh) -> fcl.CollisionObject:
    model = fcl.BVHModel()
    model.beginModel(len(mesh.vertices), len(mesh.faces))
    model.addSubModel(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int32))
    model.endModel()
    return fcl.CollisionObject(model, fcl.Transform())


def _exit_travel(lo: Array, hi: Array, olo: Array, ohi: Array, d: Array) -> float:
    """mm of travel along ``d`` after which the box lo..hi, swept along ``d``, no longer
    overlaps olo..ohi; 0 when the swept box never meets it."""
    enter, leave = 0.0, np.inf
    for a in range(3):
        if abs(d[a]) <= 1e-12:
            if hi[a] < olo[a] or lo[a] > ohi[a]:
                return 0.0
            continue
        t1, t2 = (olo[a] - hi[a]) / d[a], (ohi[a] - lo[a]) / d[a]
        enter, leave = max(enter, min(t1, t2)), min(leave, max(t1, t2))
    return float(leave) if leave >= enter and leave > 0.0 else 0.0


def _blocked_along(part: fcl.CollisionObject, other: fcl.CollisionObject, d: Array, travel: float,
                   clearance: float) -> bool:
    """True when translating ``part`` (placed at the identity: world coordinates) along
    ``d`` for ``travel`` mm comes within ``clearance`` of ``other``."""
    request = fcl.DistanceRequest()
    t = 0.0
    for _ in range(MAX_MARCH_STEPS):
        part.setTransform(fcl.Transform(np.eye(3), d * t))
        dist = float(fcl.distance(part, other, request, fcl.DistanceResult()))
        if dist <= BLOCKED_FACTOR * clearance + MARCH_STEP:
            return True
        if t >= travel:
            return False
        t = min(travel, t + dist - clearance)
    return True


def blocking_relation(meshes: Mapping[str, trimesh.Trimesh], movable: Sequence[str], clearance: float,
                      directions: Array | None = None) -> Blocking:
    """The blocking relation of parts placed in the world (``meshes``, mm) for the parts
    ``movable``: for each, along each direction (default :func:`directions26`), which
    other parts (every key of ``meshes``) it cannot translate past, keeping
    ``clearance`` mm. A part that is free at its start keeps clearance there; a part
    sitting within the clearance of another is blocked by it in every direction."""
    dirs = directions26() if directions is None else np.asarray(directions, dtype=np.float64)
    objects = {name: _bvh(m) for name, m in meshes.items()}
    bounds = {name: (np.asarray(m.bounds[0]), np.asarray(m.bounds[1])) for name, m in meshes.items()}
    blocked: dict[str, tuple[frozenset[str], ...]] = {}
    for name in movable:
        lo, hi = bounds[name]
        moving = _bvh(meshes[name])
        rows = []
        for d in dirs:
            by = set()
            for other, obj in objects.items():
                if other == name:
                    continue
                olo, ohi = bounds[other]
                margin = clearance + 1e-6
                travel = _exit_travel(lo - margin, hi + margin, olo, ohi, d)
                if travel <= 0.0:
                    continue
                if _blocked_along(moving, obj, d, travel, clearance):
                    by.add(other)
            rows.append(frozenset(by))
        blocked[name] = tuple(rows)
    return Blocking(tuple(movable), dirs, blocked, float(clearance))


__all__ = ["Blocking", "blocking_relation", "direction_name", "directions26"]
