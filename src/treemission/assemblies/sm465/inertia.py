"""Mass and inertia of a shaft from its detailed mesh (steel, SI units)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from ...units import STEEL_DENSITY, mm_to_m


@dataclass(frozen=True)
class ShaftInertia:
    """Mass (kg), centre of mass on the axis (m, shaft frame z) and the principal moments
    (kg m^2) about the centre of mass: ``transverse`` about any axis across the shaft,
    ``axial`` about the shaft axis."""

    mass: float
    com_z: float
    transverse: float
    axial: float

    @property
    def diaginertia(self) -> tuple[float, float, float]:
        """Principal moments in the body frame order (x, y, z), kg m^2."""
        return (self.transverse, self.transverse, self.axial)


def _round(value: float, digits: int = 9) -> float:
    """Round to ``digits`` significant digits, so the written model does not depend on
    the last bits of a floating-point sum."""
    return float(f"{value:.{digits}g}")


def shaft_inertia(mesh_mm: trimesh.Trimesh, density: float = STEEL_DENSITY) -> ShaftInertia:
    """Inertia of a watertight shaft mesh in the shaft frame (axis +z), mm in, SI out.

    Every part of a shaft repeats itself around the axis (n-fold, n >= 3), so the inertia
    tensor is exactly symmetric about the axis and the centre of mass lies on it: the
    two transverse moments are averaged and the tiny x, y offsets of the computed centre
    of mass (rounding noise) are dropped. This keeps the principal frame aligned with the
    body frame instead of letting rounding noise pick it.
    """
    if not mesh_mm.is_watertight:
        raise ValueError("shaft mesh must be watertight to compute its inertia")
    metres = trimesh.Trimesh(vertices=mm_to_m(mesh_mm.vertices), faces=mesh_mm.faces, process=False)
    props = metres.mass_properties
    mass = float(props.volume) * density
    tensor = np.asarray(props.inertia) * density  # about the centre of mass, frame axes
    return ShaftInertia(
        mass=_round(mass),
        com_z=_round(float(props.center_mass[2])),
        transverse=_round(0.5 * float(tensor[0, 0] + tensor[1, 1])),
        axial=_round(float(tensor[2, 2])),
    )


__all__ = ["ShaftInertia", "shaft_inertia"]
