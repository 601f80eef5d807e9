"""Session set-up shared by all tests.

MuJoCo reads MUJOCO_GL when it is first imported, so the headless GL backend is chosen
here, at import, before any test module imports mujoco. mujoco is then imported at once,
so the process's GL backend is fixed: an in-process ``main()`` of a command that renders
nothing (which switches rendering off in a process that has not imported mujoco yet)
leaves it, and ``MUJOCO_GL`` for the subprocesses the tests start, alone.
"""

from __future__ import annotations

from treemission.sim.gl import choose_gl_backend

choose_gl_backend()

import os  # noqa: E402
import signal  # noqa: E402
import sys  # noqa: E402
from typing import TYPE_CHECKING  # noqa: E402

import mujoco  # noqa: E402, F401  (after the backend is chosen, on purpose)
import pytest  # noqa: E402

# The suite's own processes (pytest-xdist's workers, the commands the tests start) keep
# the bytecode they compile in the project's venv, even where PYTHONDONTWRITEBYTECODE is
# set (as in containers): otherwise each of them compiles trimesh, SciPy and the rest anew.
os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
sys.dont_write_bytecode = False

if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    # A pytest-xdist worker may ignore SIGINT, and the processes a test starts would
    # inherit that: tests that interrupt a command need the default a terminal gives.
    signal.signal(signal.SIGINT, signal.default_int_handler)

if TYPE_CHECKING:
    from treemission.collision import AssemblyChecker
    from treemission.model.assembly import Assembly
    from treemission.spaces import MotionSpace
    from treemission.workflow import Problem


@pytest.fixture(scope="session")
def sm465_problem() -> Problem:
    """The built-in SM-465 as a workflow problem, prepared once per run (its checkers,
    model and piece error are built when first used and shared)."""
    from treemission.model.source import AssemblySource
    from treemission.workflow import load_problem

    return load_problem(AssemblySource(builtin="sm465"))


@pytest.fixture(scope="session")
def sm465(sm465_problem: Problem) -> Assembly:
    """The built-in SM-465 assembly at its reference geometry, built once per run."""
    return sm465_problem.assembly


@pytest.fixture(scope="session")
def sm465_space(sm465_problem: Problem) -> MotionSpace:
    """The SM-465 mainshaft's state space (R3xS2)."""
    return sm465_problem.space


@pytest.fixture(scope="session")
def sm465_checker(sm465_problem: Problem) -> AssemblyChecker:
    """A collision checker of the SM-465 at the default settings (its counters are
    shared across tests: do not assert on them)."""
    return sm465_problem.checker()


def _extruded(outline: list[tuple[float, float]], depth: float):  # type: ignore[no-untyped-def]
    """A closed mesh: the polygon ``outline`` in the x-z plane, ``depth`` mm thick in y,
    centred on y = 0."""
    import numpy as np
    import trimesh
    from shapely.geometry import Polygon

    mesh = trimesh.creation.extrude_polygon(Polygon(outline), depth)
    turn = trimesh.transformations.rotation_matrix(np.pi / 2, (1.0, 0.0, 0.0))  # polygon y -> world z
    mesh.apply_transform(turn)
    mesh.apply_translation((0.0, depth / 2.0, 0.0))
    return mesh


@pytest.fixture(scope="session")
def slot() -> Assembly:
    """A small SE(3) problem built in the tests: a 120 x 10 x 60 mm wall with a 16 mm slot
    open at the top, and an L-shaped part (a 30 mm bar with a 12 mm foot), which has no
    axis of symmetry. Convex pieces are given exactly (boxes)."""
    import trimesh

    from treemission.model.assembly import (
        Assembly,
        Box,
        Camera,
        ConvexPiece,
        Decomposition,
        Floor,
        MassProperties,
        MovingPart,
        Placement,
        StaticPart,
    )

    def boxes(prefix: str, bounds: list[tuple[tuple[float, ...], tuple[float, ...]]]) -> Decomposition:
        return Decomposition(tuple(ConvexPiece(f"{prefix}_{k}", trimesh.creation.box(bounds=b), is_box=True)
                                   for k, b in enumerate(bounds)), exact=True)

    wall = _extruded([(-60, 0), (60, 0), (60, 60), (8, 60), (8, 10), (-8, 10), (-8, 60), (-60, 60)], 10.0)
    wall_pieces = boxes("wall", [((-60, -5, 0), (-8, 5, 60)), ((8, -5, 0), (60, 5, 60)), ((-8, -5, 0), (8, 5, 10))])
    ell = _extruded([(-3, -10), (15, -10), (15, -4), (3, -4), (3, 20), (-3, 20)], 6.0)
    ell_pieces = boxes("ell", [((-3, -3, -10), (3, 3, 20)), ((3, -3, -10), (15, 3, -4))])
    half = 0.5 ** 0.5
    return Assembly(
        name="slot",
        static=(StaticPart("wall", wall, pieces=wall_pieces, rgba=(0.3, 0.5, 0.85, 0.4)),),
        moving=MovingPart("ell", ell, MassProperties(0.02, (1.8, 0.0, 1.4), (2e-6, 2e-6, 1e-6)),
                          pieces=ell_pieces, rgba=(0.8, 0.25, 0.2, 1.0)),
        start=Placement((0.0, -30.0, 40.0)),
        goal=Placement((0.0, 30.0, 40.0), (half, 0.0, 0.0, half)),
        volume=Box((-80.0, -80.0, 10.0), (80.0, 80.0, 100.0)),
        floor=Floor(0.0),
        cameras=(Camera("front", position=(85.0, -115.0, 80.0), target=(0.0, 0.0, 35.0)),),
        description="test problem: an L-shaped part through a slot in a wall",
    )
