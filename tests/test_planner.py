"""RRT-Connect, Lazy PRM and shortcutting on a 2-D toy world, without FCL."""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest

from treemission.errors import InputError
from treemission.planning import Budget, LazyPRM, LazyPRMSettings, RRTConnect, RRTConnectSettings, Solution, Tree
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


# --- Lazy PRM -------------------------------------------------------------------------------

class CountingWall(WallWorld):
    """The wall world, counting the motions it checks."""

    motions: int = 0

    def is_motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
        self.motions += 1
        return super().is_motion_valid(a, b)


def _lazy(world: Any, seed: int, iterations: int = 5000, space: Any = None, **settings: Any) -> Solution:
    """Lazy PRM from START to GOAL on the plane (or ``space``) with ``settings``."""
    return LazyPRM(LazyPRMSettings(**settings)).solve(
        space or Plane(), world, START, GOAL, np.random.default_rng(seed), Budget(iterations=iterations))


@pytest.mark.parametrize("seed", range(5))
def test_lazy_prm_finds_a_free_path_through_the_gap(seed: int) -> None:
    world = WallWorld()
    result = _lazy(world, seed)
    assert result.success
    path = result.path
    assert np.array_equal(path[0], START) and np.array_equal(path[-1], GOAL)
    assert _dense_free(world, path)
    crossing = path[(path[:, 0] > 0.45) & (path[:, 0] < 0.55)]
    assert len(crossing) == 0 or np.all((crossing[:, 1] >= 0.8) & (crossing[:, 1] <= 0.9))
    # the path's states are roadmap nodes of the one component that holds start and goal
    graph = result.graph
    assert graph.component_names[0] == "start and goal component"
    on_path = [int(np.flatnonzero(np.all(graph.vertices == q, axis=1))[0]) for q in path]
    assert np.all(graph.component[on_path] == 0)


def test_lazy_prm_checks_edges_only_on_candidate_paths() -> None:
    """Every motion checked is a candidate path's edge, passed or removed; far fewer than
    the roadmap has."""
    world = CountingWall()
    result = _lazy(world, 3)
    extra = result.stats.extra
    assert result.success and world.motions == extra["edges_checked"] + extra["edges_removed"]
    assert world.motions < extra["roadmap_edges"] / 4
    assert extra["roadmap_nodes"] == len(result.graph.vertices) and extra["roadmap_edges"] == len(result.graph.edges)


def test_lazy_prm_same_seed_same_path_and_roadmap() -> None:
    runs = [_lazy(WallWorld(), 7) for _ in range(2)]
    assert np.array_equal(runs[0].path, runs[1].path)
    assert np.array_equal(runs[0].graph.vertices, runs[1].graph.vertices)
    assert np.array_equal(runs[0].graph.edges, runs[1].graph.edges)
    assert runs[0].stats.extra == runs[1].stats.extra
    other = _lazy(WallWorld(), 8)
    assert not np.array_equal(runs[0].graph.vertices, other.graph.vertices)


@pytest.mark.parametrize("iterations", [150, 151])
def test_lazy_prm_closed_wall_fails_within_budget(iterations: int) -> None:
    """No way through: the budget ends the search; the roadmap's nodes are all valid and
    its components are consistent with its edges. Start and goal share a component only
    while an unchecked edge across the wall is left (the search stopped before
    refuting it)."""
    world = WallWorld(gap_lo=2.0, gap_hi=2.0)
    result = _lazy(world, 0, iterations, samples=30)
    assert not result.success and result.path is None and result.stats.iterations == iterations
    graph = result.graph
    assert result.stats.extra["enhancements"] > 0 and result.stats.extra["edges_removed"] > 30
    assert all(world.is_valid(q) for q in graph.vertices)
    assert all(graph.component[a] == graph.component[b] for a, b in graph.edges.tolist())
    if graph.component_names[0] == "start component":
        assert graph.component_names[1] == "goal component"
        assert np.all(graph.vertices[graph.component == 0][:, 0] < 0.45)
        assert np.all(graph.vertices[graph.component == 1][:, 0] > 0.55)
    else:
        assert graph.component_names[0] == "start and goal component"
        across = [(a, b) for a, b in graph.edges.tolist() if graph.component[a] == 0
                  and min(graph.vertices[a][0], graph.vertices[b][0]) < 0.45 < 0.55
                  < max(graph.vertices[a][0], graph.vertices[b][0])]
        assert across and not any(world.is_motion_valid(graph.vertices[a], graph.vertices[b]) for a, b in across)


def test_lazy_prm_open_world_connects_at_once() -> None:
    class Free:
        def is_valid(self, q: np.ndarray) -> bool:
            return True

        def is_motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
            return True

    result = _lazy(Free(), 0)
    assert result.success and result.stats.iterations == 1
    assert result.stats.extra["edges_removed"] == 0


def test_lazy_prm_start_equal_to_goal() -> None:
    result = LazyPRM().solve(Plane(), WallWorld(), START, START, np.random.default_rng(0), Budget(iterations=10))
    assert result.success and np.array_equal(result.path, [START, START])


def test_lazy_prm_settings_are_validated_and_read_from_text() -> None:
    from treemission.planning import make_planner

    for bad in ({"samples": 0}, {"neighbours": 0}, {"expand": 1.5}, {"tries": 0}):
        with pytest.raises(InputError):
            LazyPRMSettings(**bad)  # type: ignore[arg-type]
    planner = make_planner("lazy-prm:samples=50,neighbours=8,expand=0.25")
    assert isinstance(planner, LazyPRM)
    assert planner.settings == LazyPRMSettings(samples=50, neighbours=8, expand=0.25)
    with pytest.raises(InputError, match="planner lazy-prm: unknown option 'radius'; options: samples, neighbours"):
        make_planner("lazy-prm:radius=3")


@pytest.mark.slow
def test_lazy_prm_plans_the_sm465_and_mujoco_certifies_the_path(sm465_problem: Any) -> None:
    """A real problem end to end: Lazy PRM through the workflow's plan, the smoothed path
    replayed in MuJoCo; the same seed, the same roadmap."""
    from treemission.workflow import PlanSettings, plan, verify

    planned = plan(sm465_problem, 1, PlanSettings(planner="lazy-prm"))
    assert planned.stats.planner == "lazy-prm" and planned.graph is not None
    assert planned.graph.component_names[0] == "start and goal component"
    assert planned.stats.extra["roadmap_nodes"] == len(planned.graph.vertices)
    assert planned.stats.extra["edges_checked"] < planned.stats.extra["roadmap_edges"] / 10
    assert verify(sm465_problem, planned).verdict == "verified"
    again = plan(sm465_problem, 1, PlanSettings(planner="lazy-prm"))
    assert np.array_equal(again.raw, planned.raw) and again.stats.extra == planned.stats.extra
