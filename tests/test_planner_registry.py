"""Planners by name: the registry, traits, and that a new planner is one module plus one
registry line: a tiny planner registered here runs through the workflow's ``plan`` and a
serial bench, its own figures carried into the rows and the CSV."""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from treemission.bench.campaign import BenchSettings, Variant, bench_jobs
from treemission.bench.executors import SerialExecutor
from treemission.bench.report import read_csv, summarize, write_csv
from treemission.bench.rows import BenchJob
from treemission.errors import InputError
from treemission.model.source import AssemblySource
from treemission.options import from_options
from treemission.planning import (
    PLANNERS,
    Budget,
    LazyPRM,
    PlannerGraph,
    PlannerTraits,
    ProgressFn,
    RRTConnect,
    Solution,
    SolveStats,
    StateSpace,
    ValidityChecker,
    make_planner,
    planner_traits,
)
from treemission.planning.protocol import Array
from treemission.workflow import PlanSettings, Problem, plan

SM465 = AssemblySource(builtin="sm465")


# --- the "module" of a new planner ------------------------------------------------------

@dataclass(frozen=True)
class TwoTreesSettings:
    """Settings read from the spec's text."""

    label: str = "ours"


class TwoTrees:
    """RRT-Connect under new component names, with a figure of its own."""

    def __init__(self, settings: TwoTreesSettings) -> None:
        self.settings = settings

    def solve(self, space: StateSpace, checker: ValidityChecker, start: Array, goal: Array,
              rng: np.random.Generator, budget: Budget, progress: ProgressFn | None = None) -> Solution:
        found = RRTConnect().solve(space, checker, start, goal, rng, budget, progress)
        g = found.graph
        names = tuple(f"{self.settings.label} {k}" for k in range(len(g.component_names)))
        graph = PlannerGraph(g.vertices, g.edges, g.component, names)
        return Solution(found.path, graph, SolveStats(found.stats.iterations, found.stats.seconds,
                                                      {"waypoints_found": 0 if found.path is None else
                                                       len(found.path)}))


def _two_trees(options: dict[str, str]) -> TwoTrees:  # the one registry line's factory
    return TwoTrees(from_options(TwoTreesSettings, options, "planner two-trees"))


@pytest.fixture
def registered(monkeypatch: pytest.MonkeyPatch) -> str:
    monkeypatch.setitem(PLANNERS, "two-trees", _two_trees)  # the one registry line
    return "two-trees"


# --- the tests ------------------------------------------------------------------------------

def test_the_registry_names_every_planner() -> None:
    assert list(PLANNERS) == ["rrt-connect", "lazy-prm", "ompl-rrt-connect"]
    assert isinstance(make_planner(), RRTConnect) and isinstance(make_planner("lazy-prm"), LazyPRM)
    assert planner_traits(make_planner("rrt-connect:lazy=true")) == PlannerTraits()
    assert planner_traits(make_planner("lazy-prm")) == PlannerTraits(space=None, simplifies=False,
                                                                     library="treemission")
    with pytest.raises(InputError, match="unknown planner 'rrt'; planners: rrt-connect, lazy-prm, ompl-rrt-connect"):
        make_planner("rrt")
    with pytest.raises(InputError, match="planner rrt-connect: an option must be written key=value"):
        make_planner("rrt-connect:lazy")


def test_ompl_is_listed_without_ompl_and_choosing_it_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ompl.base", None)  # as if the extra were not installed
    assert "ompl-rrt-connect" in PLANNERS
    with pytest.raises(InputError, match=r"install treemission's optional extra 'ompl'") as caught:
        make_planner("ompl-rrt-connect")
    assert "\n" not in str(caught.value)
    with pytest.raises(InputError, match="optional extra 'ompl'"):
        BenchSettings(planners=("rrt-connect", "ompl-rrt-connect:checker=fcl"))


def test_a_registered_planner_plans_through_the_workflow(registered: str, sm465_problem: Problem) -> None:
    planned = plan(sm465_problem, 1, PlanSettings(planner=f"{registered}:label=tree"))
    assert planned.stats.planner == registered and planned.settings["planner"] == "two-trees:label=tree"
    assert planned.graph is not None and planned.graph.component_names == ("tree 0", "tree 1")
    assert planned.stats.extra == {"waypoints_found": len(planned.raw)}
    assert planned.stats.smoothed_length_mm < planned.stats.raw_length_mm  # smoothed, as every plan
    with pytest.raises(InputError, match="planner two-trees: unknown option 'size'; options: label"):
        plan(sm465_problem, 1, PlanSettings(planner=f"{registered}:size=3"))


def test_a_registered_planner_runs_in_a_serial_bench(registered: str, tmp_path: Path) -> None:
    settings = BenchSettings(seeds=2, verify=False, planners=("two-trees", "rrt-connect"))
    jobs = bench_jobs([Variant(SM465, 5.0)], settings)
    assert [(j.planner, j.seed) for j in jobs] == [("two-trees", 1), ("rrt-connect", 1), ("two-trees", 2),
                                                    ("rrt-connect", 2)]
    rows = SerialExecutor().run(jobs)
    assert [(r.planner, r.success) for r in rows] == [(j.planner, True) for j in jobs]
    ours, theirs = rows[0], rows[1]
    assert ours.figures == {"waypoints_found": ours.figures["waypoints_found"]} and ours.figures["waypoints_found"] > 2
    assert set(theirs.figures) == {"start_tree_nodes", "goal_tree_nodes"}
    # the same search (RRT-Connect from the same seed) under another name: the same counts
    assert (ours.pose_checks, ours.raw_length_mm) == (theirs.pose_checks, theirs.raw_length_mm)
    back = read_csv(write_csv(rows, tmp_path / "runs.csv"))
    assert [r.figures for r in back] == [r.figures for r in rows]
    header = (tmp_path / "runs.csv").read_text(encoding="utf-8").splitlines()[0].split(",")
    assert header[-3:] == ["waypoints_found", "start_tree_nodes", "goal_tree_nodes"]
    summary = summarize(rows, settings.budget)
    assert summary["reference"] == "two-trees" and summary["planner_figures"] == header[-3:]
    assert summary["groups"][0]["figures"]["waypoints_found"]["n"] == 2
    assert summary["groups"][0]["figures"]["start_tree_nodes"]["n"] == 0


def test_bench_planners_are_checked_and_ordered_before_any_run(registered: str) -> None:
    with pytest.raises(InputError, match="unknown planner 'nosuch'"):
        BenchSettings(planners=("rrt-connect", "nosuch"))
    with pytest.raises(InputError, match="planner 'rrt-connect' is given twice"):
        BenchSettings(planners=("rrt-connect", " rrt-connect"))
    with pytest.raises(InputError, match="at least one planner"):
        BenchSettings(planners=())
    assert BenchSettings().planners == ("rrt-connect",)
    job = BenchJob(SM465, " lazy-prm:samples=50 ")
    assert job.label == "lazy-prm:samples=50"
