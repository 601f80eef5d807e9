"""Build and query times of the winding-number solid against the ray-parity test in use.

Run: ``uv run python benchmarks/solids_speed.py``. For closed UV spheres of about 1k, 20k
and 200k triangles it builds the old :class:`~treemission.collision.containment.SolidInterior`
and the new ``MeshSolid`` side by side, then times point queries at random points of the
sphere's bounding box grown by a fifth:

* batch: one vectorised call for 20 000 points (the old test has no batch call: a loop);
  cold is the first batch after building, warm a second batch of new points;
* single: one call per point, 2 000 points, after the batches.

Both tests must agree on every point. Timings vary with the machine's load; the script
prints the load average so that a reader can judge.
"""

from __future__ import annotations

import importlib
import os
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import trimesh
from treemission.collision.containment import SolidInterior

MeshSolid = importlib.import_module("treemission.geometry.solids").MeshSolid

SIZES = {"1k": 16, "20k": 71, "200k": 224}
"""UV-sphere resolution (segments and rings) per label of triangle count."""

RADIUS = 100.0
BATCH = 20_000
SINGLES = 2_000


def timed(work: Callable[[], Any]) -> tuple[float, Any]:
    """Seconds ``work`` took, and what it returned."""
    start = time.perf_counter()
    out = work()
    return time.perf_counter() - start, out


def one_size(label: str, count: int, rng: np.random.Generator) -> None:
    mesh = trimesh.creation.uv_sphere(radius=RADIUS, count=[count, count])
    cold, warm = (rng.uniform(-1.2 * RADIUS, 1.2 * RADIUS, size=(BATCH, 3)) for _ in range(2))
    singles = rng.uniform(-1.2 * RADIUS, 1.2 * RADIUS, size=(SINGLES, 3))

    build_old, old = timed(lambda: SolidInterior(mesh))
    build_new, new = timed(lambda: MeshSolid.from_mesh(mesh))
    cold_old, old_cold = timed(lambda: np.array([old.contains(p) for p in cold]))
    cold_new, new_cold = timed(lambda: new.contains(cold))
    warm_old, old_warm = timed(lambda: np.array([old.contains(p) for p in warm]))
    warm_new, new_warm = timed(lambda: new.contains(warm))
    single_old, old_single = timed(lambda: [old.contains(p) for p in singles])
    single_new, new_single = timed(lambda: [bool(new.contains(p[None])[0]) for p in singles])
    assert np.array_equal(old_cold, new_cold) and np.array_equal(old_warm, new_warm), "the tests disagree"
    assert old_single == new_single, "the tests disagree"

    us = 1e6
    print(f"{label:>5} {len(mesh.faces):>7} | {build_old:7.2f} {build_new:7.2f} | "
          f"{us * cold_old / BATCH:7.1f} {us * cold_new / BATCH:6.2f} | {us * warm_old / BATCH:7.1f} "
          f"{us * warm_new / BATCH:6.2f} | {us * single_old / SINGLES:7.1f} {us * single_new / SINGLES:7.1f} | "
          f"{new.nbytes / len(mesh.faces):5.0f}")


def main() -> None:
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("                | build (s)       | batch cold      | batch warm      | single          | new")
    print("  mesh triangles|     old     new | us/pt old    new| us/pt old    new| us/call old  new| B/tri")
    rng = np.random.default_rng(1)
    for label, count in SIZES.items():
        one_size(label, count, rng)


if __name__ == "__main__":
    main()
