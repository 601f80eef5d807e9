"""Parametric geometry of the idealised SM-465: specs, meshes and their assembly."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import trimesh

from .case import PLATE_LABELS, ConvexPiece, case_mesh, case_pieces, lid_opening, plate_boxes
from .floor import FLOOR_DEPTH, FLOOR_HALF_EXTENT, floor_slab
from .shafts import detailed_shaft, planning_shaft
from .spec import (
    COUNTERSHAFT,
    MAINSHAFT,
    CaseSpec,
    PartKind,
    ShaftPart,
    ShaftSpec,
    Tessellation,
    TransmissionSpec,
)

__all__ = [
    "COUNTERSHAFT",
    "FLOOR_DEPTH",
    "FLOOR_HALF_EXTENT",
    "MAINSHAFT",
    "PLATE_LABELS",
    "CaseSpec",
    "ConvexPiece",
    "PartKind",
    "ShaftPart",
    "ShaftSpec",
    "Tessellation",
    "Transmission",
    "TransmissionSpec",
    "case_mesh",
    "case_pieces",
    "detailed_shaft",
    "floor_slab",
    "lid_opening",
    "planning_shaft",
    "plate_boxes",
]


@dataclass(frozen=True)
class Transmission:
    """The built transmission: meshes are made on first use and then kept.

    Shaft meshes are in the shaft frame (axis +z, origin at the axis midpoint);
    case meshes are in the world frame; the countershaft's world pose is
    ``spec.countershaft_pose``. All mm.
    """

    spec: TransmissionSpec = field(default_factory=TransmissionSpec)

    @cached_property
    def case(self) -> trimesh.Trimesh:
        """Case as one watertight boolean-built mesh (world frame)."""
        return case_mesh(self.spec.case, self.spec.tessellation)

    @cached_property
    def floor(self) -> trimesh.Trimesh:
        """The floor the case stands on, as a solid slab (world frame): top face the
        plane z = ``spec.case.bottom``, ``FLOOR_DEPTH`` deep, ``FLOOR_HALF_EXTENT`` to
        each side of the origin in x and y, far beyond anywhere the shaft can go."""
        return floor_slab(self.spec.case.bottom)

    @cached_property
    def case_pieces(self) -> list[ConvexPiece]:
        """Case as boxes whose union is its solid (world frame), :func:`case_pieces`."""
        return case_pieces(self.spec.case, self.spec.tessellation)

    @cached_property
    def mainshaft(self) -> trimesh.Trimesh:
        """Planning (cylinder) model of the mainshaft, shaft frame."""
        return planning_shaft(self.spec.mainshaft, self.spec.tessellation)

    @cached_property
    def countershaft(self) -> trimesh.Trimesh:
        """Planning (cylinder) model of the countershaft, shaft frame."""
        return planning_shaft(self.spec.countershaft, self.spec.tessellation)

    @cached_property
    def mainshaft_reach(self) -> float:
        """Largest distance (mm) of any mainshaft mesh point from the axis midpoint.

        A turn of the axis by an angle a moves no shaft point more than reach * a.
        """
        return float(np.max(np.linalg.norm(self.mainshaft.vertices, axis=1)))

    @cached_property
    def mainshaft_detailed(self) -> trimesh.Trimesh:
        """Detailed model of the mainshaft, shaft frame."""
        return detailed_shaft(self.spec.mainshaft, self.spec)

    @cached_property
    def countershaft_detailed(self) -> trimesh.Trimesh:
        """Detailed model of the countershaft, shaft frame."""
        return detailed_shaft(self.spec.countershaft, self.spec)
