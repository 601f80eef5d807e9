"""Bounds on the numbers a user can hand in, in one light module (no numpy, no mujoco),
so the command line can check them while it parses and the library where it works.

Each bound keeps the work a command may start finite and known before it starts: no
value inside them overflows a float or asks for more memory than a workstation has.
"""

from __future__ import annotations

MAX_COORDINATE_MM = 1_000_000.0
"""Largest coordinate of anything a problem places, mm (1 km; the SM-465's case is about
500 mm across): working volume corners, start, goal, goal boxes, cameras, the floor and
every mesh vertex, once scaled to mm. Every reader and writer uses this one bound, so a
path planned inside any problem's volume is a path every reader takes: a path file's
poses are held to it while it is read, and to the problem's own working volume once the
problem is known. Within it no distance, sweep or product with a metric weight overflows
a float, and single-precision mesh coordinates keep 0.06 mm."""

MAX_ANGLE_RAD = 1_000.0
"""Largest |angle| anywhere, rad: |theta| and |phi| of a path file's poses, a problem
file's turns (1000 rad is 57 296 degrees; any orientation needs only pi)."""

MIN_MASS_KG = 1e-6
MAX_MASS_KG = 1e6
"""The moving part's mass, kg (1 mg to 1000 t), given or made from its density."""

MIN_DENSITY = 1.0
MAX_DENSITY = 100_000.0
"""A moving part's density, kg/m^3 (below any foam's to above osmium's 22 590)."""

MIN_INERTIA_KG_M2 = 1e-14
"""Smallest principal moment of inertia of the moving part, kg m^2: a hundred times
MuJoCo's mjMINVAL (1e-15), below which it refuses a moving body (a 1 mm cube of 1 mg has
1.7e-13)."""

MIN_FOVY_DEG = 1.0
MAX_FOVY_DEG = 179.0
"""A camera's vertical field of view, degrees (MuJoCo takes less than 180)."""

MAX_NAME_CHARS = 64
"""Longest name of a problem, a part or a camera: names become MuJoCo names and file
names of a model folder."""

MAX_PARTS = 1_000
"""Most static parts of a problem."""

MAX_PIECES = 10_000
"""Most convex pieces a problem file may list for one part."""

MAX_CAMERAS = 100
"""Most cameras of a problem."""

MAX_PROBLEM_FILE_BYTES = 64 * 2**20
"""Largest problem file read (bytes): a file listing ten thousand pieces is under 1 MiB."""

MAX_MESH_FILE_BYTES = 2**30
"""Largest mesh file read (bytes): two million triangles (the mesh limit) take 100 MB as
binary STL and a few hundred MB as text."""

MAX_TRIANGLES = 2_000_000
"""Most triangles of one mesh, to bound memory (building its solid peaks at roughly 1.5
KB a triangle)."""

MAX_ITERATIONS = 10_000_000
"""Most iterations of a search (``--iterations``): a tree or roadmap of ten million states
takes about a gigabyte."""

MAX_NEIGHBOURS = 1_000
"""Most nearest neighbours a roadmap joins a node to (Lazy PRM's ``neighbours``)."""

MAX_SMOOTH_ATTEMPTS = 1_000_000
"""Most random shortcut attempts of the smoother (``--smooth-attempts``)."""

MAX_SEEDS = 100_000
"""Most seeds of a benchmark (``--seeds``): 100 000 runs of one planner at the default
30 s budget are a month of one core."""

MAX_BUDGET_S = 86_400.0
"""Longest planning budget of one benchmark run, s (a day)."""

WORKERS_PER_CORE = 4
"""A local benchmark pool may start at most this many worker processes per core (each
holds the problem's geometry, a few hundred MB for the SM-465)."""

MAX_REPLAY_FRAMES = 2_000_000
"""Frame budget of a MuJoCo replay: about 2.5 minutes at 13 000 frames/s and about 200 MB
of states. The count follows from the path's sweep and the resolution and is checked
before anything is allocated."""

MAX_DRIVE_STEPS = 1_000_000
"""Step budget of a driven replay (``treemission drive``): simulated steps of the driven
scene, each with its contacts and a clearance search. The count follows from the path's
sweep, the speed and the timestep and is checked before anything is allocated."""

MAX_DRIVE_SPEED = 1000.0
"""Fastest speed (mm/s of point travel) a drive may command: the driver's stated tracking
error (:func:`treemission.sim.mjcf.driver.tracking_bound_mm`) is measured up to it."""

MAX_RENDER_FRAMES = 100_000
"""Frame budget of a video: 55 minutes at 30 frames/s, over an hour of rendering on a
software renderer. Checked before anything is allocated."""

MAX_FPS = 240
"""Highest frame rate of a video, frames per second."""

OFFSCREEN_WIDTH = 1920
OFFSCREEN_HEIGHT = 1080
"""Size in pixels of the model's offscreen framebuffer (``<visual><global offwidth
offheight>``): the largest video MuJoCo can render from it (it refuses more)."""

def name_problem(name: str) -> str | None:
    """Why ``name`` cannot name a problem, a part or a camera, or None when it can: at
    most :data:`MAX_NAME_CHARS` characters, letters, digits, ``_``, ``-`` and ``.``, not
    starting with ``.`` or ``-`` (names become MuJoCo names in XML and file names)."""
    if not name:
        return "it is empty"
    if len(name) > MAX_NAME_CHARS:
        return f"it has {len(name)} characters, more than {MAX_NAME_CHARS}"
    bad = sorted({c for c in name if not (c.isalnum() or c in "_-.")})
    if bad:
        return f"it holds {bad[0]!r}; a name has letters, digits, '_', '-' and '.'"
    if name[0] in ".-":
        return f"it starts with {name[0]!r}"
    return None


def safe_name(text: str) -> str:
    """``text`` made a name :func:`name_problem` accepts (a file's stem as a default
    name): other characters become ``_``, cut to :data:`MAX_NAME_CHARS`."""
    name = "".join(c if c.isalnum() or c in "_-." else "_" for c in text)[:MAX_NAME_CHARS].lstrip(".-")
    return name or "problem"


def count_text(count: int) -> str:
    """A count for a message: exact below a million, else three digits ('7.78e+08')."""
    return str(count) if count < 1_000_000 else f"{count:.3g}"


__all__ = ["MAX_ANGLE_RAD", "MAX_BUDGET_S", "MAX_CAMERAS", "MAX_COORDINATE_MM", "MAX_DENSITY", "MAX_DRIVE_SPEED",
           "MAX_DRIVE_STEPS", "MAX_FOVY_DEG",
           "MAX_FPS", "MAX_ITERATIONS", "MAX_MASS_KG", "MAX_MESH_FILE_BYTES", "MAX_NAME_CHARS", "MAX_NEIGHBOURS",
           "MAX_PARTS", "MAX_PIECES", "MAX_PROBLEM_FILE_BYTES", "MAX_RENDER_FRAMES", "MAX_REPLAY_FRAMES",
           "MAX_SEEDS", "MAX_SMOOTH_ATTEMPTS", "MAX_TRIANGLES", "MIN_DENSITY", "MIN_FOVY_DEG", "MIN_INERTIA_KG_M2",
           "MIN_MASS_KG", "OFFSCREEN_HEIGHT", "OFFSCREEN_WIDTH", "WORKERS_PER_CORE", "count_text", "name_problem",
           "safe_name"]
