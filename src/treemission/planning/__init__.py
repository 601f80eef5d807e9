"""Sampling-based planning on any state space with any validity check."""

from .protocol import StateSpace, ValidityChecker
from .rrt_connect import PlannerSettings, PlanResult, ProgressFn, RRTConnect
from .tree import Tree

__all__ = [
    "PlanResult",
    "PlannerSettings",
    "ProgressFn",
    "RRTConnect",
    "StateSpace",
    "Tree",
    "ValidityChecker",
]
