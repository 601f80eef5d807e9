"""Load and step every model XML of model folders with whatever MuJoCo this Python has.

Run with the Python of a venv that holds the lowest supported MuJoCo (and numpy) and
nothing of treemission, e.g.::

    uv venv /tmp/mj336 && uv pip install --python /tmp/mj336 mujoco==3.3.6
    /tmp/mj336/bin/python tests/mujoco_lowest.py models/sm465

For each folder: every ``*.xml`` loads, and steps 20 times from qpos0 and from each
keyframe with finite results; every body of the model file (not a scene) without a joint
(a mocap body aside: it can take none), given a free joint, still compiles and steps (its
mass and inertia are MuJoCo's to move).
Prints ``mujoco VERSION`` and one ``ok FILE`` line per file; exits 1 at the first failure.
"""

from __future__ import annotations

import sys
from pathlib import Path

import mujoco
import numpy as np

STEPS = 20


def _step(model: mujoco.MjModel, what: str) -> None:
    data = mujoco.MjData(model)
    for key in range(-1, model.nkey):
        if key < 0:
            mujoco.mj_resetData(model, data)
        else:
            mujoco.mj_resetDataKeyframe(model, data, key)
        for _ in range(STEPS):
            mujoco.mj_step(model, data)
        if not (np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()):
            raise RuntimeError(f"{what}: not finite after {STEPS} steps from keyframe {key}")


def _freed(path: Path) -> mujoco.MjModel:
    """The model file with a free joint on every top-level body that has none (but a mocap body)."""
    spec = mujoco.MjSpec.from_file(str(path))
    for body in spec.worldbody.bodies:
        if not body.joints and not body.mocap:
            body.add_freejoint()
    return spec.compile()


def check(folder: Path) -> list[str]:
    done = []
    for path in sorted(folder.glob("*.xml")):
        _step(mujoco.MjModel.from_xml_path(str(path)), path.name)
        if not path.name.startswith("scene"):
            _step(_freed(path), f"{path.name} with its static bodies freed")
        done.append(path.name)
    if not done:
        raise RuntimeError(f"{folder} holds no XML")
    return done


def main(argv: list[str]) -> int:
    print(f"mujoco {mujoco.__version__}")
    try:
        for folder in argv or ["models/sm465"]:
            for name in check(Path(folder)):
                print(f"ok {Path(folder) / name}")
    except (ValueError, RuntimeError) as exc:
        print(f"FAILED: {exc}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
