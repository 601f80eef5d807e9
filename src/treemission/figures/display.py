"""Decimated display meshes of the transmission, built once per set of figures."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..assemblies.sm465.geometry import Transmission, case_mesh, planning_shaft
from ..pose import Array, rotation_from_axis, to_axis_form
from .scene import feature_edges, mesh_triangles, place


@dataclass(frozen=True)
class DisplayModels:
    """World-frame ``case`` triangles (n, 3, 3) and their crease ``case_edges``
    (m, 2, 3), the ``countershaft`` triangles at its world pose, and the planning
    ``mainshaft`` triangles in the shaft frame (axis +z, origin at the midpoint). mm."""

    case: Array
    case_edges: Array
    countershaft: Array
    mainshaft: Array

    @property
    def bounds(self) -> Array:
        """Corners (2, 3) of the box holding the case and the countershaft, mm."""
        pts = np.concatenate([self.case.reshape(-1, 3), self.countershaft.reshape(-1, 3)])
        return np.stack([pts.min(axis=0), pts.max(axis=0)])


def display_models(transmission: Transmission, segments: int) -> DisplayModels:
    """The planning meshes rebuilt with ``segments``-gon circles, for fast drawing.

    Same solids as the planner's (holes stay inscribed, shafts circumscribed), only
    coarser: the case still shows its bearing holes and PTO windows.
    """
    spec = transmission.spec
    tess = replace(spec.tessellation, shaft_segments=segments, hole_segments=segments)
    case = case_mesh(spec.case, tess)
    counter_q = to_axis_form(spec.countershaft_pose)
    counter = place(mesh_triangles(planning_shaft(spec.countershaft, tess)),
                    rotation_from_axis(counter_q[3:6]), counter_q[:3])
    return DisplayModels(
        case=mesh_triangles(case),
        case_edges=feature_edges(case),
        countershaft=counter,
        mainshaft=mesh_triangles(planning_shaft(spec.mainshaft, tess)),
    )


def shaft_at(models: DisplayModels, state: Array) -> Array:
    """Mainshaft triangles (n, 3, 3) at an axis-form state (6,), world mm."""
    q = np.asarray(state, dtype=np.float64)
    return place(models.mainshaft, rotation_from_axis(q[3:6]), q[:3])
