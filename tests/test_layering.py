"""The problem is data: only the SM-465's own package knows its part names."""

from __future__ import annotations

import re
from pathlib import Path

SRC = Path(__file__).parents[1] / "src" / "treemission"
OWN = SRC / "assemblies" / "sm465"
PART_NAMES = re.compile(r"mainshaft|countershaft|[\"']case[\"']|\bcase_\w+|\.case\b|\bcase (plate|wall|mesh)",
                        re.IGNORECASE)


def test_no_module_outside_the_sm465_package_names_its_parts() -> None:
    offenders = []
    for path in sorted(SRC.rglob("*.py")):
        if OWN in path.parents:
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
            if PART_NAMES.search(line):
                offenders.append(f"{path.relative_to(SRC)}:{number}: {line.strip()}")
    assert not offenders, "\n".join(offenders)


def test_no_module_outside_the_sm465_package_imports_its_geometry() -> None:
    offenders = [str(p.relative_to(SRC)) for p in sorted(SRC.rglob("*.py"))
                 if OWN not in p.parents and re.search(r"sm465\.geometry|from \.+geometry import|\.geometry\b",
                                                        p.read_text(encoding="utf-8"))]
    assert not offenders, offenders
