"""Mesh helpers for the MJCF writer: deterministic STL bytes."""

from __future__ import annotations

import numpy as np
import trimesh
from numpy.typing import NDArray

from ...units import mm_to_m

Array = NDArray[np.float64]


def stl_bytes(mesh_mm: trimesh.Trimesh) -> bytes:
    """Binary STL of a mesh given in mm, written in metres (deterministic bytes)."""
    metres = trimesh.Trimesh(vertices=mm_to_m(mesh_mm.vertices), faces=mesh_mm.faces, process=False)
    data = metres.export(file_type="stl")  # typed as dict | bytes | str: binary STL is bytes
    if not isinstance(data, bytes):
        raise TypeError(f"trimesh exported STL as {type(data).__name__}, not bytes")
    return data


__all__ = ["stl_bytes"]
