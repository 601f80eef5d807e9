"""The layout shows the architecture: each package imports only from the layers below it,
and only the SM-465's own package knows its part names."""

from __future__ import annotations

import ast
import re
from pathlib import Path

SRC = Path(__file__).parents[1] / "src" / "treemission"
OWN = SRC / "assemblies" / "sm465"
PART_NAMES = re.compile(r"mainshaft|countershaft|[\"']case[\"']|\bcase_\w+|\.case\b|\bcase (plate|wall|mesh)",
                        re.IGNORECASE)

LAYERS = (
    ("errors", "limits", "units", "files", "options"),
    ("model",),
    ("geometry",),
    ("assemblies",),
    ("spaces",),
    ("collision",),
    ("planning",),
    ("sim",),
    ("viz",),
    ("workflow",),
    ("io",),
    ("bench",),
    ("cli",),
)
"""Bottom up: records -> geometry -> (built-in and file assemblies) -> spaces -> collision
-> planning -> MuJoCo (model export, replay) -> pictures -> workflow -> io -> bench ->
cli. A module may import its own package and anything below it, never above."""


def _layer(top: str) -> int:
    for index, names in enumerate(LAYERS):
        if top in names:
            return index
    raise AssertionError(f"{top} is in no layer: add it to LAYERS")


def _imports(path: Path, root: Path) -> list[tuple[int, list[str]]]:
    """(line, absolute module parts) of every treemission import in ``path`` (a module
    of the package at ``root``)."""
    rel = path.relative_to(root)
    module = ["treemission", *rel.with_suffix("").parts]
    here = module[:-1]  # the package a relative import starts from (for __init__ too)
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - (node.level - 1)]
                found.append((node.lineno, base + (node.module.split(".") if node.module else [])))
            elif node.module and node.module.split(".")[0] == "treemission":
                found.append((node.lineno, node.module.split(".")))
        elif isinstance(node, ast.Import):
            found += [(node.lineno, a.name.split(".")) for a in node.names if a.name.split(".")[0] == "treemission"]
    return found


def _upward(root: Path) -> list[str]:
    """Every import of the package at ``root`` that reaches a layer above its own."""
    upward = []
    for path in sorted(root.rglob("*.py")):
        top = path.relative_to(root).parts[0].removesuffix(".py")
        if top == "__init__":
            continue
        for line, target in _imports(path, root):
            if len(target) > 1 and target[1] != top and _layer(target[1]) > _layer(top):
                upward.append(f"{path.relative_to(root)}:{line}: {top} imports {'.'.join(target)}")
    return upward


def test_every_package_imports_only_from_the_layers_below() -> None:
    assert len(list(SRC.rglob("*.py"))) > 50
    upward = _upward(SRC)
    assert not upward, "\n".join(upward)


def test_the_layer_check_finds_an_upward_import(tmp_path: Path) -> None:
    root = tmp_path / "treemission"
    (root / "spaces").mkdir(parents=True)
    (root / "spaces" / "fine.py").write_text("from ..geometry import rotations\nfrom . import base\n")
    (root / "spaces" / "bad.py").write_text("import numpy\n\ndef f():\n    from ..workflow import plan\n")
    (root / "files.py").write_text("from treemission.cli import main\n")
    assert _upward(root) == ["files.py:1: files imports treemission.cli",
                             "spaces/bad.py:4: spaces imports treemission.workflow"]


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
                 if OWN not in p.parents and re.search(r"sm465\.geometry|sm465 import geometry",
                                                        p.read_text(encoding="utf-8"))]
    assert not offenders, offenders
