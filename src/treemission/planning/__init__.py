"""Sampling-based planning on any state space with any validity check.

Planners are chosen by name from :data:`PLANNERS` (one line per planner) with options
as text: ``make_planner("rrt-connect:lazy=true")``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from ..errors import InputError
from ..options import from_options, parse_pairs
from .protocol import (
    Budget,
    Planner,
    PlannerGraph,
    ProgressFn,
    Solution,
    SolveStats,
    StateSpace,
    ValidityChecker,
    empty_graph,
)
from .rrt_connect import RRTConnect, RRTConnectSettings
from .tree import Tree


def _rrt_connect(options: Mapping[str, str]) -> Planner:
    return RRTConnect(from_options(RRTConnectSettings, options, "planner rrt-connect"))


PLANNERS: dict[str, Callable[[Mapping[str, str]], Planner]] = {
    "rrt-connect": _rrt_connect,
}
"""Planner factories by name; each takes its options as text."""

DEFAULT_PLANNER = "rrt-connect"


def split_spec(spec: str) -> tuple[str, dict[str, str]]:
    """``"name:key=value,..."`` -> (name, options), the name checked against :data:`PLANNERS`."""
    name, _, rest = spec.partition(":")
    name = name.strip()
    if name not in PLANNERS:
        raise InputError(f"unknown planner {name!r}; planners: {', '.join(PLANNERS)}")
    return name, parse_pairs(rest, f"planner {name}")


def make_planner(spec: str = DEFAULT_PLANNER) -> Planner:
    """The planner ``spec`` names (``"name"`` or ``"name:key=value,..."``)."""
    name, options = split_spec(spec)
    return PLANNERS[name](options)


__all__ = ["DEFAULT_PLANNER", "PLANNERS", "Budget", "Planner", "PlannerGraph", "ProgressFn", "RRTConnect",
           "RRTConnectSettings", "Solution", "SolveStats", "StateSpace", "Tree", "ValidityChecker", "empty_graph",
           "make_planner", "split_spec"]
