"""How far a body's geometry reaches from its origin: bounds point travel when it turns."""

from __future__ import annotations

import mujoco
import numpy as np

from ..errors import ModelError
from ..units import m_to_mm
from .spec import MAINSHAFT_BODY


def body_reach_mm(model: mujoco.MjModel, body: str = MAINSHAFT_BODY) -> float:
    """Largest distance (mm) from the body origin of any point of the body's geoms.

    Mesh geoms use their vertices; other geoms their bounding sphere.
    """
    bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
    if bid < 0:
        raise ModelError(f"the model has no body '{body}'; build it with treemission.mjcf")
    reach = 0.0
    for g in np.flatnonzero(model.geom_bodyid == bid):
        pos = model.geom_pos[g]
        mesh = int(model.geom_dataid[g])
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH and mesh >= 0:
            start, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
            rot = np.empty(9)
            mujoco.mju_quat2Mat(rot, model.geom_quat[g])
            verts = model.mesh_vert[start : start + count] @ rot.reshape(3, 3).T + pos
            reach = max(reach, float(np.max(np.linalg.norm(verts, axis=1))))
        else:
            reach = max(reach, float(np.linalg.norm(pos) + model.geom_rbound[g]))
    return float(m_to_mm(reach))


__all__ = ["body_reach_mm"]
