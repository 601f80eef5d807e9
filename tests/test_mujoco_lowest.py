"""The committed model folder with the lowest MuJoCo treemission supports.

Needs a Python whose venv holds that MuJoCo: ``TREEMISSION_LOWEST_MUJOCO_PYTHON``, else
``/tmp/mj336/bin/python`` (``uv venv /tmp/mj336 && uv pip install --python /tmp/mj336
mujoco==3.3.6``); skipped when there is none. :mod:`mujoco_lowest` does the work.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from treemission.sim.mjcf.readme import MUJOCO_NEEDED

HERE = Path(__file__).parent
COMMITTED = HERE.parent / "models" / "sm465"
DEFAULT_PYTHON = Path("/tmp/mj336/bin/python")


def _python() -> Path | None:
    given = os.environ.get("TREEMISSION_LOWEST_MUJOCO_PYTHON")
    path = Path(given) if given else DEFAULT_PYTHON
    return path if path.is_file() else None


def test_the_helper_passes_with_this_mujoco() -> None:
    """The helper itself, with the installed MuJoCo (so it runs wherever the tests do)."""
    done = subprocess.run([sys.executable, str(HERE / "mujoco_lowest.py"), str(COMMITTED)], capture_output=True,
                          text=True, check=False, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "ok " in done.stdout


def test_committed_folder_loads_and_steps_with_the_lowest_mujoco() -> None:
    python = _python()
    if python is None:
        pytest.skip(f"no venv with MuJoCo {MUJOCO_NEEDED}: set TREEMISSION_LOWEST_MUJOCO_PYTHON")
    done = subprocess.run([str(python), str(HERE / "mujoco_lowest.py"), str(COMMITTED)], capture_output=True,
                          text=True, check=False, timeout=600)
    assert done.stdout.splitlines()[0] == f"mujoco {MUJOCO_NEEDED}", done.stdout + done.stderr
    assert done.returncode == 0, done.stdout + done.stderr
    names = sorted(p.name for p in COMMITTED.glob("*.xml"))
    assert [line.split("/")[-1] for line in done.stdout.splitlines()[1:]] == names
