"""How far a part sinks into the floor when dropped, with the model's contact settings
and with MuJoCo's defaults: the figure the README gives for the collision class's
solref and solimp."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ...model.assembly import Assembly
from ...units import m_to_mm, mm_to_m
from .spec import FLOOR_GEOM, build_spec, class_names, placement_qpos

DROP_SPEED = 0.44
"""m/s the part hits the floor with (a fall of about 10 mm)."""
DROP_TIME = 0.5
"""s simulated after the part first touches."""
DEFAULT_SOLREF = (0.02, 1.0)
"""MuJoCo's default solref."""


@dataclass(frozen=True)
class DropTest:
    """Deepest penetration (mm) of the moving part into the floor after hitting it at
    ``speed`` (m/s): with the model's contact settings and with MuJoCo's defaults."""

    speed: float
    sink_mm: float
    default_sink_mm: float
    fine_timestep: float
    fine_sink_mm: float


FINE_TIMESTEP = 0.0005
"""s: a timestep a host scene may choose for stiffer contacts (MuJoCo's default is 2 ms)."""


def _sink(assembly: Assembly, defaults: bool, speed: float, timestep: float | None = None) -> float:
    spec = build_spec(assembly, {})
    for part in assembly.static:
        spec.delete(spec.body(part.name))
    if defaults:
        for geom in spec.geoms:
            if geom.classname.name == class_names(assembly)[2]:
                geom.solref = DEFAULT_SOLREF
    spec.worldbody.add_geom(name=FLOOR_GEOM, type=mujoco.mjtGeom.mjGEOM_PLANE, size=(0.0, 0.0, 0.05))
    if timestep is not None:
        spec.option.timestep = timestep
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[:] = placement_qpos(assembly.start)
    mujoco.mj_kinematics(model, data)
    moving = model.body(assembly.moving.name).id
    lowest = min(float(np.min(_geom_z(model, data, g))) for g in range(model.ngeom)
                 if model.geom_bodyid[g] == moving and model.geom_contype[g])
    data.qpos[2] += float(mm_to_m(0.01)) - lowest  # 0.01 mm above the floor
    data.qvel[2] = -speed
    deepest = 0.0
    while data.time < DROP_TIME:
        mujoco.mj_step(model, data)
        if data.ncon:
            deepest = max(deepest, -float(np.min(data.contact.dist[:data.ncon])))
    return float(m_to_mm(deepest))


def _geom_z(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> np.ndarray:
    """World z (m) of a box's corners or a mesh's vertices."""
    if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX:
        local = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T * model.geom_size[g]
    else:
        mesh = model.geom_dataid[g]
        local = model.mesh_vert[model.mesh_vertadr[mesh]:model.mesh_vertadr[mesh] + model.mesh_vertnum[mesh]]
    z: np.ndarray = data.geom_xpos[g][2] + local @ data.geom_xmat[g].reshape(3, 3)[2]
    return z


def drop_test(assembly: Assembly, speed: float = DROP_SPEED) -> DropTest:
    """Drop the moving part, in its start orientation and alone with a floor plane at
    z = 0, so that it hits at ``speed`` (m/s); simulate :data:`DROP_TIME` and report the
    deepest penetration: with the default 2 ms timestep, with the model's contact
    settings and with MuJoCo's defaults, and with the model's settings at
    :data:`FINE_TIMESTEP` (deterministic)."""
    return DropTest(speed, _sink(assembly, False, speed), _sink(assembly, True, speed), FINE_TIMESTEP,
                    _sink(assembly, False, speed, FINE_TIMESTEP))


__all__ = ["DROP_SPEED", "FINE_TIMESTEP", "DropTest", "drop_test"]
