"""The optional driver of the moving part: a mocap body welded to it.

The driven variant of a model (``{name}_driven.xml``, its scene ``scene_driven.xml``)
holds everything the model holds plus a mocap body ``{name}_driver`` (no geoms, in the
model's root frame, at the start) and a weld equality of the same name that holds the
moving part's frame on the mocap body's frame (``relpose`` the identity: the mocap pose
*is* the commanded pose of the part frame). Setting ``data.mocap_pos``/``mocap_quat``
(world frame, m and w, x, y, z) each step makes the part follow, against gravity and
against contacts, within a tracking error that grows with the commanded speed
(:func:`tracking_bound_mm`). Every keyframe of the driven variant places the mocap body
where it places the part, so a keyframe holds the part still.

The weld is as stiff as MuJoCo allows at the driven scene's timestep: its time constant
is twice the timestep (MuJoCo raises a smaller one to that). A mocap body has no
velocity, so the weld's damping pulls the part back against its motion: the part lags
the command by about ``2 d tau`` seconds of motion (``tau`` the time constant, ``d`` the
weld's impedance, at most ``solimp[1]``), which :data:`LAG_BOUND_S` bounds with room.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ...errors import InputError
from ...model.assembly import Assembly

DRIVER_SUFFIX = "_driver"
"""The mocap body and its weld are ``f"{assembly.name}{DRIVER_SUFFIX}"``."""
DRIVEN_SUFFIX = "_driven"
"""The driven variant's model is ``f"{assembly.name}{DRIVEN_SUFFIX}"`` (file ``NAME_driven.xml``)."""


@dataclass(frozen=True)
class Driver:
    """The driven scene's ``timestep`` (s) and the weld's ``solref`` (time constant s,
    damping ratio) and ``solimp`` (dmin, dmax, width m, midpoint, power: MuJoCo's solimp)."""

    timestep: float = 0.001
    solref: tuple[float, float] = (0.002, 1.0)
    solimp: tuple[float, float, float, float, float] = (0.9, 0.95, 0.001, 0.5, 2.0)

    def __post_init__(self) -> None:
        if not (math.isfinite(self.timestep) and self.timestep > 0.0):
            raise InputError(f"the driven scene's timestep must be more than 0 s, got {self.timestep}")
        if not all(math.isfinite(v) and v > 0.0 for v in self.solref):
            raise InputError(f"the driver's solref must be two numbers above 0, got {self.solref}")
        dmin, dmax, width, midpoint, power = self.solimp
        if not (0.0 < dmin < 1.0 and 0.0 < dmax < 1.0 and width > 0.0 and 0.0 < midpoint < 1.0 and power >= 1.0):
            raise InputError(f"the driver's solimp must be (dmin, dmax, width, midpoint, power) with dmin, dmax and "
                             f"midpoint in (0, 1), a width above 0 and a power of at least 1, got {self.solimp}")


DRIVER = Driver()
"""The driver every driven variant is written with."""

LAG_BOUND_S = 0.005
"""s: the stated tracking error of :data:`DRIVER` is at most the commanded speed times
this plus :data:`ERROR_FLOOR_MM` (:func:`tracking_bound_mm`). The lag it bounds is
``2 d tau`` (about 3.8 ms for :data:`DRIVER`) plus the overshoot where the path turns a
corner."""
ERROR_FLOOR_MM = 0.1
"""mm of the stated tracking error that do not grow with speed: the weld's sag under the
part's weight (the farthest point's, which grows with the part's reach)."""


def tracking_bound_mm(speed: float) -> float:
    """The stated tracking error (mm) of :data:`DRIVER` at ``speed`` (mm/s of point
    travel): how far any point of the part may lie from where the commanded pose puts it
    while the driver plays a path no faster than that."""
    return LAG_BOUND_S * float(speed) + ERROR_FLOOR_MM


def driver_name(assembly: Assembly) -> str:
    """The mocap body (and its weld) of the driven variant: ``f"{assembly.name}_driver"``."""
    return f"{assembly.name}{DRIVER_SUFFIX}"


__all__ = ["DRIVEN_SUFFIX", "DRIVER", "DRIVER_SUFFIX", "ERROR_FLOOR_MM", "LAG_BOUND_S", "Driver", "driver_name",
           "tracking_bound_mm"]
