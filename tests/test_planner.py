"""RRT-Connect and shortcutting on a 2-D toy world, without FCL."""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest

from treemission.errors import InputError
from treemission.planning import Budget, RRTConnect, RRTConnectSettings, Solution, Tree
from treemission.planning.smoothing import SmoothingSettings, shortcut


class Plane:
    """The unit square with Euclidean distance and a fixed step."""

    dim = 2

    def __init__(self, step: float = 0.05) -> None:
        self.step = step

    def sample(self, rng: np.random.Generator) -> np.ndarray:
        return rng.random(2)

    def distances(self, states: np.ndarray, q: np.ndarray) -> np.ndarray:
        return np.linalg.norm(states - q, axis=1)

    def steer(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        d = float(np.linalg.norm(b - a))
        return b.copy() if d <= self.step else a + (b - a) * (self.step / d)

    def interpolate(self, a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
        return a + t * (b - a)


@dataclass
class WallWorld:
    """A wall at x in [0.45, 0.55] with a gap at y in [gap_lo, gap_hi]; dense edge checks."""

    gap_lo: float = 0.8
    gap_hi: float = 0.9
    checks: int = 0

    def is_valid(self, q: np.ndarray) -> bool:
        self.checks += 1
        in_wall = 0.45 <= q[0] <= 0.55
        return not in_wall or self.gap_lo <= q[1] <= self.gap_hi

    def is_motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
        n = max(2, int(np.ceil(np.linalg.norm(b - a) / 0.005)))
        return all(self.is_valid(a + (b - a) * i / n) for i in range(1, n + 1))


START, GOAL = np.array([0.1, 0.1]), np.array([0.9, 0.1])


def _solve(world: Any, seed: int, iterations: int = 30_000, space: Any = None, **settings: Any) -> Solution:
    """RRT-Connect from START to GOAL on the plane (or ``space``) with ``settings``."""
    return RRTConnect(RRTConnectSettings(**settings)).solve(
        space or Plane(), world, START, GOAL, np.random.default_rng(seed), Budget(iterations=iterations))


def _dense_free(world: WallWorld, path: np.ndarray) -> bool:
    return all(world.is_motion_valid(a, b) for a, b in itertools.pairwise(path))


@pytest.mark.parametrize("seed", range(5))
def test_finds_a_free_path_through_the_gap(seed: int) -> None:
    world = WallWorld()
    result = _solve(world, seed, 5000, connect_radius=0.1)
    assert result.success
    path = result.path
    assert np.array_equal(path[0], START) and np.array_equal(path[-1], GOAL)
    assert _dense_free(world, path)
    # the only way across is through the gap
    crossing = path[(path[:, 0] > 0.45) & (path[:, 0] < 0.55)]
    assert len(crossing) == 0 or np.all((crossing[:, 1] >= 0.8) & (crossing[:, 1] <= 0.9))


def test_same_seed_same_path_and_trees() -> None:
    runs = [_solve(WallWorld(), 7) for _ in range(2)]
    assert np.array_equal(runs[0].path, runs[1].path)
    assert np.array_equal(runs[0].graph.vertices, runs[1].graph.vertices)
    other = _solve(WallWorld(), 8)
    assert not np.array_equal(runs[0].path, other.path)


def test_trees_are_consistent() -> None:
    result = _solve(WallWorld(), 1)
    for (nodes, parents), root in ((result.graph.subtree("start tree"), START),
                                   (result.graph.subtree("goal tree"), GOAL)):
        assert np.array_equal(nodes[0], root) and parents[0] == -1
        assert np.all(parents[1:] < np.arange(1, len(parents)))  # parents come first
        steps = np.linalg.norm(nodes[1:] - nodes[parents[1:]], axis=1)
        assert np.all(steps <= 0.05 + 1e-12)


def test_closed_wall_fails_within_budget() -> None:
    world = WallWorld(gap_lo=2.0, gap_hi=2.0)
    result = _solve(world, 0, 300)
    assert not result.success and result.path is None and result.stats.iterations == 300


def test_open_world_connects_at_once() -> None:
    class Free:
        def is_valid(self, q: np.ndarray) -> bool:
            return True

        def is_motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
            return True

    result = _solve(Free(), 0, space=Plane(step=2.0))
    assert result.success and result.stats.iterations == 1


def test_tree_grows_past_its_capacity_and_finds_nearest() -> None:
    tree = Tree(np.zeros(2), capacity=2)
    for i in range(1, 50):
        tree.add(np.array([i, 0.0]), i - 1)
    assert tree.size == 50
    i, d = tree.nearest(Plane(), np.array([20.2, 0.0]))
    assert i == 20 and np.isclose(d, 0.2)
    assert np.array_equal(tree.path_to_root(3)[:, 0], [3, 2, 1, 0])


def test_settings_are_validated() -> None:
    with pytest.raises(InputError):
        Budget(iterations=0)
    with pytest.raises(InputError):
        SmoothingSettings(attempts=-1)


def _length(path: np.ndarray) -> float:
    return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))


@pytest.mark.parametrize("seed", range(4))
def test_shortcutting_never_lengthens_and_stays_free(seed: int) -> None:
    world = WallWorld()
    result = _solve(world, seed)
    smooth = shortcut(Plane(), world, result.path, np.random.default_rng(seed), SmoothingSettings(200))
    assert _length(smooth.path) <= _length(result.path) + 1e-12
    assert _length(smooth.path) < 0.9 * _length(result.path)
    assert np.array_equal(smooth.path[0], START) and np.array_equal(smooth.path[-1], GOAL)
    assert _dense_free(world, smooth.path)


def test_shortcutting_checks_every_new_edge() -> None:
    """A checker that rejects every motion leaves the path untouched."""

    class Never(WallWorld):
        def is_motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
            return False

    path = np.array([[0.1, 0.1], [0.3, 0.5], [0.6, 0.5], [0.9, 0.1]])
    smooth = shortcut(Plane(), Never(), path, np.random.default_rng(0))
    assert np.array_equal(smooth.path, path) and smooth.shortcuts == 0


def test_shortcutting_straightens_a_detour_in_free_space() -> None:
    class Free(WallWorld):
        def is_valid(self, q: np.ndarray) -> bool:
            return True

    path = np.array([[0.0, 0.0], [0.5, 0.5], [1.0, 0.0]])
    smooth = shortcut(Plane(), Free(), path, np.random.default_rng(0), SmoothingSettings(100))
    assert _length(smooth.path) < 1.05 < _length(path)


def test_shortcutting_a_loop_collapses_it_to_its_ends() -> None:
    """Start equal to goal: the path out and back becomes the zero-length motion, instead
    of gaining waypoints that creep towards the start (4 became 5 before)."""

    class Free(WallWorld):
        def is_valid(self, q: np.ndarray) -> bool:
            return True

    loop = np.array([[0.1, 0.1], [0.4, 0.6], [0.4 + 1e-15, 0.6], [0.1, 0.1]])
    for settings in (SmoothingSettings(200), SmoothingSettings(200, reduce=False), SmoothingSettings(0)):
        smooth = shortcut(Plane(), Free(), loop, np.random.default_rng(5), settings)
        assert np.array_equal(smooth.path, loop[[0, -1]]) and smooth.shortcuts == 1, settings
    off = SmoothingSettings(0, reduce=False)
    assert shortcut(Plane(), Free(), loop, np.random.default_rng(5), off).path.shape == (4, 2)


def test_vertex_reduction_keeps_the_farthest_reachable_waypoint() -> None:
    """Around a wall, the reduction keeps only the corner waypoints a straight motion needs."""

    class Wall(WallWorld):
        """Blocked where 0.4 < x < 0.6 and y < 0.8."""

        def is_valid(self, q: np.ndarray) -> bool:
            return not (0.4 < q[0] < 0.6 and q[1] < 0.8)

    xs = np.linspace(0.0, 1.0, 11)
    detour = np.array([[0.0, 0.0], *[[x, 0.9] for x in xs[1:-1]], [1.0, 0.0]])
    smooth = shortcut(Plane(), Wall(), detour, np.random.default_rng(0), SmoothingSettings(0))
    kept = {tuple(np.round(p, 6)) for p in smooth.path}
    assert len(smooth.path) < len(detour) and (0.0, 0.0) in kept and (1.0, 0.0) in kept
    checker = Wall()
    assert all(checker.is_motion_valid(a, b) for a, b in zip(smooth.path[:-1], smooth.path[1:], strict=True))
    assert _length(smooth.path) < _length(detour)


@pytest.mark.parametrize("seed", range(4))
def test_shortcutting_adds_no_degenerate_segment(seed: int) -> None:
    from treemission.planning.smoothing import SNAP

    world = WallWorld()
    result = _solve(world, seed)
    smooth = shortcut(Plane(), world, result.path, np.random.default_rng(seed), SmoothingSettings(400))
    steps = np.linalg.norm(np.diff(smooth.path, axis=0), axis=1)
    assert steps.min() > SNAP * max(1.0, _length(result.path))


@pytest.mark.parametrize("lazy", [True, False])
def test_lazy_and_eager_searches_both_return_free_paths(lazy: bool) -> None:
    """A lazy search checks tree edges only on a joining path; what it returns is free."""
    for seed in range(3):
        world = WallWorld()
        result = _solve(world, seed, 5000, connect_radius=0.1, lazy=lazy)
        assert result.success and _dense_free(world, result.path)


def test_removing_a_subtree_takes_its_descendants_only() -> None:
    tree = Tree(np.zeros(2))
    a = tree.add(np.array([1.0, 0.0]), 0)
    b = tree.add(np.array([2.0, 0.0]), a)
    c = tree.add(np.array([0.0, 1.0]), 0)
    tree.add(np.array([3.0, 0.0]), b)
    assert tree.remove_subtree(b) == 2 and tree.live == 3
    assert tree.nearest(Plane(), np.array([3.0, 0.0]))[0] == a  # b and d are gone
    assert tree.nearest(Plane(), np.array([0.0, 2.0]))[0] == c
    assert tree.remove_subtree(a) == 1 and tree.live == 2  # b, d were already gone
    with pytest.raises(ValueError):
        tree.remove_subtree(0)
