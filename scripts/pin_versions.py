"""Pin every package version the tests ran with in pyproject.toml.

Run ``uv run python scripts/pin_versions.py`` after a change of dependencies, once the
tests pass: it reads the versions installed in the project's environment (``uv pip
freeze``) and rewrites the ``constraint-dependencies`` list of ``[tool.uv]`` between the
``# pins: begin`` and ``# pins: end`` lines. A lock file would record registry download
addresses; these pins record only names and versions.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BEGIN, END = "# pins: begin", "# pins: end"


def frozen() -> list[str]:
    """``name==version`` of every installed distribution but the project itself, sorted."""
    out = subprocess.run(["uv", "pip", "freeze", "--exclude-editable"], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout
    return sorted((line.strip() for line in out.splitlines() if "==" in line), key=str.lower)


def pinned(text: str, pins: list[str]) -> str:
    """``text`` (pyproject.toml) with the pins between the markers replaced."""
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    body = "constraint-dependencies = [\n" + "".join(f'  "{pin}",\n' for pin in pins) + "]\n"
    return f"{head}{BEGIN}\n{body}{END}{tail}"


def main() -> int:
    target = ROOT / "pyproject.toml"
    pins = frozen()
    target.write_text(pinned(target.read_text(encoding="utf-8"), pins), encoding="utf-8")
    print(f"pinned {len(pins)} packages in {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
