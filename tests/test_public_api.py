"""Every name a module exports can be imported (a stale ``__all__`` fails here)."""

from __future__ import annotations

import importlib

import pytest

MODULES = ["treemission.assemblies", "treemission.assemblies.sm465", "treemission.assemblies.sm465.geometry",
           "treemission.assembly.source", "treemission.assembly.toml_problem",
           "treemission.assembly.ompl_cfg", "treemission.assembly.meshes", "treemission.assembly.examples",
           "treemission.space", "treemission.space.rotations", "treemission.collision",
           "treemission.collision.containment", "treemission.planner", "treemission.path", "treemission.mjcf",
           "treemission.render", "treemission.figures", "treemission.verify", "treemission.outputs",
           "treemission.limits", "treemission.problem"]


@pytest.mark.parametrize("name", MODULES)
def test_all_names_exist(name: str) -> None:
    module = importlib.import_module(name)
    for public in module.__all__:
        assert hasattr(module, public), f"{name}.{public}"
