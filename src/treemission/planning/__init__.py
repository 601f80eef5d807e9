"""Sampling-based planning on any state space with any validity check.

Planners are chosen by name from :data:`PLANNERS` (one line per planner) with options
as text: ``make_planner("rrt-connect:lazy=true")``. A new planner is a module with a
class that has the :class:`Planner` protocol's ``solve`` (and, if it needs them,
:class:`PlannerTraits`) plus one line here.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TypeVar

from ..errors import InputError
from ..options import from_options, parse_pairs
from .lazy_prm import LazyPRM, LazyPRMSettings
from .protocol import (
    SIMPLIFY_SECONDS,
    Budget,
    Planner,
    PlannerGraph,
    PlannerTraits,
    ProgressFn,
    Solution,
    SolveStats,
    StateSpace,
    ValidityChecker,
    empty_graph,
    planner_traits,
)
from .rrt_connect import RRTConnect, RRTConnectSettings
from .tree import Tree

S = TypeVar("S")


def _factory(make: Callable[[S], Planner], settings: type[S], name: str) -> Callable[[Mapping[str, str]], Planner]:
    """A :data:`PLANNERS` factory: ``make`` given the frozen ``settings`` read from the options."""
    return lambda options: make(from_options(settings, options, f"planner {name}"))


def _ompl_rrt_connect(options: Mapping[str, str]) -> Planner:
    # Imported when chosen: OMPL is an optional extra, whose absence is an InputError then.
    from .ompl_rrt_connect import OmplRRTConnect, OmplRRTConnectSettings

    given = {k: "none" if k == "range" and v.lower() == "default" else v for k, v in options.items()}
    return OmplRRTConnect(from_options(OmplRRTConnectSettings, given, "planner ompl-rrt-connect"))


PLANNERS: dict[str, Callable[[Mapping[str, str]], Planner]] = {
    "rrt-connect": _factory(RRTConnect, RRTConnectSettings, "rrt-connect"),
    "lazy-prm": _factory(LazyPRM, LazyPRMSettings, "lazy-prm"),
    "ompl-rrt-connect": _ompl_rrt_connect,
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


__all__ = ["DEFAULT_PLANNER", "PLANNERS", "SIMPLIFY_SECONDS", "Budget", "LazyPRM", "LazyPRMSettings", "Planner",
           "PlannerGraph", "PlannerTraits", "ProgressFn", "RRTConnect", "RRTConnectSettings", "Solution", "SolveStats",
           "StateSpace", "Tree", "ValidityChecker", "empty_graph", "make_planner", "planner_traits", "split_spec"]
