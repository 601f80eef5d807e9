"""Every name a module exports can be imported (a stale ``__all__`` fails here)."""

from __future__ import annotations

import importlib

import pytest

MODULES = ["treemission.assemblies.sm465.geometry", "treemission.planner", "treemission.path", "treemission.mjcf",
           "treemission.render", "treemission.figures", "treemission.replay", "treemission.outputs",
           "treemission.limits"]


@pytest.mark.parametrize("name", MODULES)
def test_all_names_exist(name: str) -> None:
    module = importlib.import_module(name)
    for public in module.__all__:
        assert hasattr(module, public), f"{name}.{public}"
