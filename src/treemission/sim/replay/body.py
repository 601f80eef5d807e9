"""The moving body of a MuJoCo model: the one place where a space's states become qpos.

Every model :func:`treemission.sim.mjcf.build_model` makes has one moving body, named after
the assembly's moving part, with a free joint; its body frame is the part frame of the
state space. :class:`MovingBody` finds it (by name, or as the model's only body with a
free joint) and serves replay and rendering alike: the body id, the qpos address of its
free joint, how far its geoms reach from the body origin, and the qpos of states.

MuJoCo's free-joint qpos is the body origin in metres followed by the unit quaternion
(w, x, y, z) of the body's orientation; the space gives the quaternion
(:meth:`MotionSpace.quaternions`) and :mod:`treemission.units` the metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from ...errors import ModelError
from ...spaces import MotionSpace
from ...spaces.base import Array
from ...units import m_to_mm, mm_to_m


def colliding(model: mujoco.MjModel) -> np.ndarray:
    """(ngeom,) bool: the geoms that take part in collisions: contype or conaffinity set,
    or named in an explicit contact ``<pair>`` (the MJX variant's geoms collide through
    pairs alone)."""
    mask: np.ndarray = (model.geom_contype != 0) | (model.geom_conaffinity != 0)
    mask[model.pair_geom1] = True
    mask[model.pair_geom2] = True
    return mask


def geom_reach_m(model: mujoco.MjModel, geoms: ArrayLike) -> float:
    """Largest distance (m) from their body's origin of any point of ``geoms``: mesh geoms
    by their vertices, other geoms by their bounding sphere; 0 for no geoms."""
    reach = 0.0
    for g in np.asarray(geoms, dtype=np.int64).reshape(-1):
        pos = model.geom_pos[g]
        mesh = int(model.geom_dataid[g])
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH and mesh >= 0:
            start, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
            rot = np.empty(9)
            mujoco.mju_quat2Mat(rot, model.geom_quat[g])
            verts = model.mesh_vert[start:start + count].astype(np.float64) @ rot.reshape(3, 3).T + pos
            reach = max(reach, float(np.max(np.linalg.norm(verts, axis=1))))
        else:
            reach = max(reach, float(np.linalg.norm(pos) + model.geom_rbound[g]))
    return reach


def state_qpos(space: MotionSpace, states: ArrayLike) -> Array:
    """Free-joint qpos (n, 7) of states (n, dim) of ``space``: the part frame's origin in
    metres and its orientation (w, x, y, z), w >= 0."""
    q = np.asarray(states, dtype=np.float64)
    if q.ndim != 2 or q.shape[1] != space.dim:
        raise ValueError(f"expected {space.name} states of shape (n, {space.dim}), got {q.shape}")
    qpos: Array = np.concatenate([mm_to_m(q[:, :3]), space.quaternions(q)], axis=1)
    return qpos


@dataclass(frozen=True)
class MovingBody:
    """The free-jointed body of ``model`` that a path moves.

    ``body_id``: its body id; ``joint_id`` and ``qpos_adr``: its free joint and where that
    joint's 7 numbers start in ``qpos``; ``geoms``: all its geom ids, ``collision_geoms``
    those that collide; ``reach`` (mm): the farthest point of any of its geoms from the
    body origin, ``collision_reach`` (mm) the same over its collision geoms only.
    """

    model: mujoco.MjModel
    name: str
    body_id: int
    joint_id: int
    qpos_adr: int
    geoms: tuple[int, ...]
    collision_geoms: tuple[int, ...]
    reach: float
    collision_reach: float

    @classmethod
    def of(cls, model: mujoco.MjModel, name: str | None = None) -> MovingBody:
        """The body ``name`` of ``model`` (None: the model's only body with a free joint).
        Raises :class:`ModelError` when there is no such body, when it has no free joint
        of its own, or (``name`` None) when the model has no or several free joints."""
        if name is None:
            free = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
            if len(free) != 1:
                raise ModelError(f"the model has {len(free)} free joints; name the moving body "
                                 "(it needs exactly one to find it by itself)")
            body = int(model.jnt_bodyid[free[0]])
            name = model.body(body).name
        else:
            body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
            if body < 0:
                raise ModelError(f"the model has no body '{name}'; build it with treemission.sim.mjcf.build_model()")
        joints = [j for j in range(model.njnt)
                  if model.jnt_bodyid[j] == body and model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
        if len(joints) != 1 or model.body_jntnum[body] != 1:
            raise ModelError(f"body '{name}' must have one free joint and no other joint")
        ids = np.flatnonzero(model.geom_bodyid == body)
        hits = ids[colliding(model)[ids]]
        return cls(model=model, name=name, body_id=int(body), joint_id=joints[0],
                   qpos_adr=int(model.jnt_qposadr[joints[0]]),
                   geoms=tuple(int(g) for g in ids), collision_geoms=tuple(int(g) for g in hits),
                   reach=float(m_to_mm(geom_reach_m(model, ids))),
                   collision_reach=float(m_to_mm(geom_reach_m(model, hits))))

    def qpos(self, space: MotionSpace, states: ArrayLike) -> Array:
        """Free-joint qpos (n, 7) of states (n, dim) of ``space`` (see :func:`state_qpos`)."""
        return state_qpos(space, states)

    def place(self, data: mujoco.MjData, qpos: ArrayLike) -> None:
        """Write one free-joint qpos (7,) of this body into ``data`` (no kinematics run)."""
        data.qpos[self.qpos_adr:self.qpos_adr + 7] = qpos


def body_reach_mm(model: mujoco.MjModel, name: str | None = None) -> float:
    """:attr:`MovingBody.reach` of body ``name`` (None: the only free-jointed body), mm."""
    return MovingBody.of(model, name).reach


__all__ = ["MovingBody", "body_reach_mm", "colliding", "geom_reach_m", "state_qpos"]
