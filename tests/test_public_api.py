"""Every name a module exports can be imported (a stale ``__all__`` fails here)."""

from __future__ import annotations

import importlib

import pytest

MODULES = ["treemission.assemblies", "treemission.assemblies.sm465", "treemission.assemblies.sm465.geometry",
           "treemission.assemblies.source", "treemission.assemblies.toml_problem",
           "treemission.assemblies.ompl_cfg", "treemission.assemblies.meshes",
           "treemission.spaces", "treemission.geometry.rotations", "treemission.collision",
           "treemission.planning", "treemission.io.pathfile",
           "treemission.sim.mjcf", "treemission.viz.video", "treemission.viz.figures", "treemission.sim.replay",
           "treemission.files", "treemission.io.manifest", "treemission.limits", "treemission.workflow.endpoints",
           "treemission.io.drive", "treemission.sim.replay.dynamic", "treemission.sim.mjcf.driver",
           "treemission.workflow", "treemission.workflow.sequence", "treemission.workflow.teardown",
           "treemission.io.sequencefile", "treemission.io.sequencefolder", "treemission.collision.blocking",
           "treemission.bench.sequences", "treemission.model.disassembly", "treemission.spaces.r3"]


@pytest.mark.parametrize("name", MODULES)
def test_all_names_exist(name: str) -> None:
    module = importlib.import_module(name)
    for public in module.__all__:
        assert hasattr(module, public), f"{name}.{public}"
