"""Fast clearance between the moving body and every other colliding geom, frame by frame.

``mujoco.mj_geomDistance`` gives the exact signed distance of two convex geoms but costs
about a microsecond per pair, and a model may hold thousands of pairs (moving collision
geoms x other collision geoms). Pairs are pruned with cheap lower bounds: each moving
geom is enclosed in a capsule (along whichever of its body's axes or its own principal
axes gives the smallest one), each other geom in a world box and a sphere (a plane by
its half-space). Bounds are computed at anchor frames only: within a block of frames
the moving body moves at most ``block_motion``, measured from the frames themselves, so
a pair's bound at a later frame is the anchor bound minus the motion since the anchor.
Per frame, pairs are tried in increasing bound order until the bound exceeds the best
distance found. Distances are signed (negative: penetration depth), and so are the
bounds. All lengths in metres.

The other geoms must not move: every colliding geom off the moving body belongs to a
body welded to the world (static bodies and the floor).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise

import mujoco
import numpy as np
from numpy.typing import NDArray

from ...errors import ModelError
from ...spaces.base import Array
from .body import MovingBody, colliding, geom_reach_m


@dataclass(frozen=True)
class GeomSets:
    """Moving and other collision geoms of a model, with their bounding shapes.

    Moving geom j (``moving[j]``): capsule segment ``seg[j]`` (2, 3) in the body frame,
    radius ``rad[j]``. Other geom s (``other[s]``): world box ``lo[s]``..``hi[s]``, sphere
    ``centre[s]``, ``radius[s]``; ``is_plane[s]`` marks planes (normal ``normal[s]``).
    ``reach``: largest distance of a moving collision point from the body origin.
    """

    model: mujoco.MjModel
    body: MovingBody
    moving: list[int]
    other: list[int]
    seg: Array
    rad: Array
    reach: float
    lo: Array
    hi: Array
    centre: Array
    radius: Array
    is_plane: np.ndarray
    normal: Array

    @property
    def qpos_adr(self) -> int:
        """Where the moving body's free-joint qpos starts."""
        return self.body.qpos_adr


def _cube() -> Array:
    """The 8 corners of the cube [-1, 1]^3; (8, 3)."""
    return np.array(np.meshgrid([-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0])).reshape(3, -1).T


def _geom_points(model: mujoco.MjModel, g: int) -> Array:
    """Points whose convex hull contains geom ``g``, in its body frame; (k, 3)."""
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, model.geom_quat[g])
    if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
        mesh = model.geom_dataid[g]
        adr, num = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        local = model.mesh_vert[adr:adr + num].astype(np.float64)
    elif model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX:
        local = _cube() * model.geom_size[g]
    else:  # any other shape lies in its bounding sphere, so in this cube
        local = _cube() * model.geom_rbound[g]
    corners: Array = model.geom_pos[g] + local @ rot.reshape(3, 3).T
    return corners


def _capsule_along(points: Array, axis: Array) -> tuple[Array, float]:
    """Segment (2, 3) parallel to the unit ``axis`` and radius of a capsule holding ``points``."""
    t = points @ axis
    perp = points - t[:, None] * axis
    mid = 0.5 * (perp.min(axis=0) + perp.max(axis=0))  # a line through the middle of the points
    radius = float(np.max(np.linalg.norm(perp - mid, axis=1)))
    return np.stack([mid + t.min() * axis, mid + t.max() * axis]), radius


def _capsule(points: Array) -> tuple[Array, float]:
    """Segment (2, 3) and radius of a small capsule holding ``points`` (k, 3): the smallest
    of the capsules along the three body axes and the points' three principal axes."""
    centred = points - points.mean(axis=0)
    _, _, principal = np.linalg.svd(centred, full_matrices=False)
    axes = np.vstack([np.eye(3), principal])
    best: tuple[Array, float] | None = None
    best_volume = np.inf
    for axis in axes:
        norm = float(np.linalg.norm(axis))
        if norm < 1e-12:
            continue
        seg, radius = _capsule_along(points, axis / norm)
        length = float(np.linalg.norm(seg[1] - seg[0]))
        volume = np.pi * radius**2 * length + 4.0 / 3.0 * np.pi * radius**3
        if volume < best_volume:
            best, best_volume = (seg, radius), volume
    assert best is not None
    return best


def _world_box(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> Array:
    """World bounding box (2, 3) of a static geom; infinite for planes."""
    if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE:
        return np.array([[-np.inf] * 3, [np.inf] * 3])
    body = model.geom_bodyid[g]
    world = data.xpos[body] + _geom_points(model, g) @ data.xmat[body].reshape(3, 3).T
    return np.stack([world.min(axis=0), world.max(axis=0)])


def geom_sets(model: mujoco.MjModel, body: MovingBody | None = None) -> GeomSets:
    """Collision geoms of the moving body (default: the model's only free-jointed body)
    and every other collision geom, which must belong to bodies welded to the world."""
    body = MovingBody.of(model) if body is None else body
    if not body.collision_geoms:
        raise ModelError(f"body '{body.name}' has no collision geoms")
    ids = np.arange(model.ngeom)
    others = ids[colliding(model) & (model.geom_bodyid != body.body_id)]
    loose = [int(g) for g in others if model.body_weldid[model.geom_bodyid[g]] != 0]
    if loose:
        names = sorted({model.body(int(model.geom_bodyid[g])).name for g in loose})
        raise ModelError(f"only '{body.name}' may move, but body '{names[0]}' has joints too")
    moving = list(body.collision_geoms)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    caps = [_capsule(_geom_points(model, g)) for g in moving]
    boxes = np.array([_world_box(model, data, int(g)) for g in others]).reshape(-1, 2, 3)
    return GeomSets(
        model=model, body=body, moving=moving, other=others.tolist(),
        seg=np.stack([c[0] for c in caps]), rad=np.array([c[1] for c in caps]),
        reach=geom_reach_m(model, moving),
        lo=boxes[:, 0], hi=boxes[:, 1],
        centre=data.geom_xpos[others].copy(), radius=model.geom_rbound[others].copy(),
        is_plane=model.geom_type[others] == mujoco.mjtGeom.mjGEOM_PLANE,
        normal=data.geom_xmat[others].reshape(-1, 3, 3)[:, :, 2].copy(),
    )


def motion_bound(sets: GeomSets, qpos: Array) -> Array:
    """Cumulative bound (n,) on how far any moving collision point has moved since
    frame 0, along free-joint qpos (n, 7): translation plus reach times rotation angle."""
    step = np.linalg.norm(np.diff(qpos[:, :3], axis=0), axis=1)
    a, b = qpos[:-1, 3:7], qpos[1:, 3:7]
    sign = np.where(np.sum(a * b, axis=1) < 0.0, -1.0, 1.0)[:, None]
    chord = np.linalg.norm(a - sign * b, axis=1)  # = 2 sin(angle / 4)
    angle = 4.0 * np.arcsin(np.minimum(chord / 2.0, 1.0))
    return np.concatenate([[0.0], np.cumsum(step + sets.reach * angle)], dtype=np.float64)


def _segment_point_distance(a: Array, b: Array, p: Array) -> Array:
    """Distance from points p to segments ab, over leading axes (..., 3)."""
    ab = b - a
    t = np.clip(np.sum((p - a) * ab, axis=-1) / np.maximum(np.sum(ab * ab, axis=-1), 1e-30), 0.0, 1.0)
    distances: Array = np.linalg.norm(a + t[..., None] * ab - p, axis=-1)
    return distances


def _box_signed_distance(lo1: Array, hi1: Array, lo2: Array, hi2: Array) -> Array:
    """Signed distance of axis-aligned boxes, broadcasting over (..., 3): the gap when
    apart, minus the smallest overlap when they overlap (their penetration depth)."""
    axes = np.maximum(lo2 - hi1, lo1 - hi2)  # > 0: apart along the axis, < 0: overlap
    apart = np.linalg.norm(np.maximum(axes, 0.0), axis=-1)
    signed: Array = np.where(np.any(axes > 0.0, axis=-1), apart, np.max(axes, axis=-1))
    return signed


def _anchor_bounds(sets: GeomSets, qpos: Array,
                   limit: Array) -> tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.intp], Array]:
    """Pairs whose lower bound at anchor qpos (A, 7) is below ``limit`` (A,).

    Bounds are signed distances of enclosing shapes (capsule boxes against static boxes,
    capsules against static spheres or planes): enclosing shapes never penetrate less,
    so these bound the geoms' signed distance from below, penetrating or not.
    Returns (anchor, moving index, other index, bound), sorted by anchor then bound.
    """
    rot = np.empty((qpos.shape[0], 9))
    for i, quat in enumerate(qpos[:, 3:7]):
        mujoco.mju_quat2Mat(rot[i], quat)
    seg = qpos[:, None, None, :3] + np.einsum("aij,skj->aski", rot.reshape(-1, 3, 3), sets.seg)
    r = sets.rad[None, :, None]
    cap_lo, cap_hi = seg.min(axis=2) - r, seg.max(axis=2) + r  # (A, J, 3)
    gap = _box_signed_distance(cap_lo[:, :, None], cap_hi[:, :, None], sets.lo[None, None], sets.hi[None, None])
    anchor, j, s = np.nonzero(gap < limit[:, None, None])
    a_pts, b_pts, centre = seg[anchor, j, 0], seg[anchor, j, 1], sets.centre[s]
    sphere = _segment_point_distance(a_pts, b_pts, centre) - sets.rad[j] - sets.radius[s]
    height = np.minimum(np.sum((a_pts - centre) * sets.normal[s], axis=-1),
                        np.sum((b_pts - centre) * sets.normal[s], axis=-1)) - sets.rad[j]
    bound = np.maximum(gap[anchor, j, s], np.where(sets.is_plane[s], height, sphere))
    keep = bound < limit[anchor]
    anchor, j, s, bound = anchor[keep], j[keep], s[keep], bound[keep]
    order = np.lexsort((bound, anchor))
    return anchor[order], j[order], s[order], bound[order]


@dataclass(frozen=True)
class PairSchedule:
    """Candidate pairs per block of frames: block b covers frames
    ``edges[b]..edges[b+1]-1``; ``pairs[b]`` = (moving indices, other indices, anchor
    bounds) sorted by bound; ``motion[i]``: motion bound of frame i since its anchor."""

    edges: NDArray[np.int64]
    pairs: list[tuple[list[int], list[int], list[float]]]
    motion: Array


def schedule(sets: GeomSets, qpos: Array, cutoff: float, block_motion: float,
             chunk: int = 256) -> PairSchedule:
    """Blocks of frames moving at most ``block_motion`` from their first frame, and the
    pairs that may come closer than ``cutoff`` within each block."""
    cumulative = motion_bound(sets, qpos)
    block = np.floor(cumulative / block_motion).astype(np.int64)
    starts = np.flatnonzero(np.diff(block, prepend=-1))
    edges = np.append(starts, qpos.shape[0])
    motion = cumulative - np.repeat(cumulative[starts], np.diff(edges))
    spread = np.maximum.reduceat(motion, starts)
    pairs: list[tuple[list[int], list[int], list[float]]] = []
    for c in range(0, starts.size, chunk):
        anchors = starts[c:c + chunk]
        found = _anchor_bounds(sets, qpos[anchors], cutoff + spread[c:c + chunk])
        cuts = np.searchsorted(found[0], np.arange(anchors.size + 1))
        pairs += [(found[1][lo:hi].tolist(), found[2][lo:hi].tolist(), found[3][lo:hi].tolist())
                  for lo, hi in pairwise(cuts)]
    return PairSchedule(edges, pairs, motion)


def frame_clearance(sets: GeomSets, data: mujoco.MjData, pairs: tuple[list[int], list[int], list[float]],
                    motion: float, cutoff: float) -> tuple[float, tuple[int, int] | None]:
    """Smallest signed distance (capped at ``cutoff``) and its geom pair (moving, other),
    for ``data`` after kinematics; ``pairs`` from the frame's block, ``motion`` since its
    anchor. The pair is None when no pair comes closer than ``cutoff``."""
    best, best_pair = cutoff, None
    for j, s, bound in zip(*pairs, strict=True):
        if bound - motion >= best:
            break
        g1, g2 = sets.moving[j], sets.other[s]
        dist = mujoco.mj_geomDistance(sets.model, data, g1, g2, best, None)
        if dist < best:
            best, best_pair = dist, (g1, g2)
    return best, best_pair


__all__ = ["GeomSets", "PairSchedule", "frame_clearance", "geom_sets", "motion_bound", "schedule"]
