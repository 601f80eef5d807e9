"""The report figures: real matplotlib PNGs of the SM-465 (the sample path, a small hand-made
path, random trees) and of a small SE(3) assembly built in the tests."""

from __future__ import annotations

import math
import os
import stat
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

import treemission.viz.figures as figures
from treemission.errors import InputError, WriteError
from treemission.files import FolderSink
from treemission.io.pathfile import load_path
from treemission.model.assembly import Assembly
from treemission.model.source import AssemblySource
from treemission.planning import PlannerGraph
from treemission.planning.plan import Plan
from treemission.spaces import MotionSpace, R3S2Space, SE3Space, SpaceSettings, space_for
from treemission.viz.figures import ClearanceData, FigureSettings, draw_figures, draw_overview
from treemission.viz.figures import clearance as clearance_fig
from treemission.viz.figures import models as models_fig
from treemission.viz.figures import overview as overview_fig
from treemission.viz.figures import path_figure as path_fig
from treemission.viz.figures import pose as pose_fig
from treemission.viz.figures import sequence as sequence_fig
from treemission.viz.figures import trees as trees_fig
from treemission.viz.figures.along import along_path, states_at_fractions
from treemission.viz.figures.arc import metric_fraction
from treemission.viz.figures.canvas import new_figure, pixel_size, save_png
from treemission.viz.figures.display import display_models, part_at
from treemission.viz.figures.panels import distinct_colours
from treemission.viz.figures.scene import lambert, reduce_faces
from treemission.viz.figures.trees import graph_edges
from treemission.workflow import Problem, verify

H = math.pi / 2
START = (80.0, 0.0, 250.0, H, 0.0)
GOAL = (0.0, 0.0, 512.5, 0.0, 0.0)
RAW = np.array([START, (60.0, 0.0, 272.5, H, 0.0), (40.0, 10.0, 332.5, 1.2, 0.1),
                (10.0, -5.0, 402.5, 0.8, 0.0), (5.0, 0.0, 462.5, 0.3, 0.0), GOAL])
SMOOTHED = RAW[[0, 2, 5]]
SETTINGS = FigureSettings(dpi=45, panel_inches=3.0)
MODULES = {m.FILENAME: m for m in (overview_fig, models_fig, path_fig, trees_fig, sequence_fig, clearance_fig,
                                   pose_fig)}
SAMPLE = Path(__file__).parents[1] / "renders" / "sample_path.json"


def _plan(raw: np.ndarray, smoothed: np.ndarray | None = None, seed: int = 7, space: str = "R3xS2",
          graph: PlannerGraph | None = None, source: AssemblySource | None = None) -> Plan:
    """A plan of ``raw`` and ``smoothed`` poses (the path file's layout of ``space``)."""
    from treemission.spaces import SPACES

    codec = SPACES[space]
    smoothed = raw if smoothed is None else smoothed
    return Plan(source=source or AssemblySource(builtin="sm465"), space=space, seed=seed, raw=codec.from_poses(raw),
                smoothed=codec.from_poses(smoothed), graph=graph)


def _path() -> Plan:
    return _plan(RAW.copy(), SMOOTHED.copy())


def _graph(*trees: tuple[np.ndarray, np.ndarray]) -> PlannerGraph:
    """Trees (nodes, parents) as one planner graph: start tree, goal tree."""
    vertices, edges, component, offset = [], [], [], 0
    for k, (nodes, parents) in enumerate(trees):
        vertices.append(nodes)
        child = np.flatnonzero(parents >= 0)
        edges.append(np.column_stack([parents[child] + offset, child + offset]))
        component.append(np.full(len(nodes), k))
        offset += len(nodes)
    return PlannerGraph(np.vstack(vertices), np.vstack(edges).astype(np.int64).reshape(-1, 2),
                        np.concatenate(component).astype(np.int64), ("start tree", "goal tree")[:len(trees)])


def _draw(out: Path, *args: object, **kwargs: object) -> list[Path]:
    """draw_figures into the folder ``out``; the written files."""
    out.mkdir(parents=True, exist_ok=True)
    names = draw_figures(args[0], args[1], args[2], FolderSink(out), *args[3:], **kwargs)  # type: ignore[arg-type]
    return [out / name for name in names]


def _tree(space: MotionSpace, root: np.ndarray, n: int, spread: float,
          rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A random tree of n states around ``root``: each node hangs off an earlier one."""
    nodes = np.repeat(np.asarray(root, dtype=float)[None, :], n, axis=0)
    nodes[1:, :3] += rng.normal(0.0, spread, (n - 1, 3))
    parents = np.array([-1, *(rng.integers(0, k) for k in range(1, n))])
    return nodes, parents


def _metric_space(w_rot: float) -> R3S2Space:
    """An R3xS2 space whose metric weighs a turn by ``w_rot`` mm/rad."""
    return R3S2Space(SpaceSettings((-500.0,) * 3, (500.0,) * 3, 20.0, 0.15, w_rot), reach=170.0)


@pytest.fixture(scope="module")
def sample() -> Plan:
    return load_path(SAMPLE).plan


@pytest.fixture(scope="module")
def replayed(sm465_problem: Problem, sample: Plan) -> dict:
    """verification.json's document of the sample path, from a real MuJoCo replay."""
    return verify(sm465_problem, sample).to_json()


@pytest.fixture(scope="module")
def drawn(tmp_path_factory: pytest.TempPathFactory, sm465: Assembly, sm465_space: MotionSpace,
          sample: Plan, replayed: dict) -> list[Path]:
    rng = np.random.default_rng(3)
    ends = np.array([sample.start, sample.goal])
    graph = _graph(_tree(sm465_space, ends[0], 15, 60.0, rng), _tree(sm465_space, ends[1], 40, 60.0, rng))
    out = tmp_path_factory.mktemp("figs")
    return _draw(out, sm465, sm465_space, replace(sample, graph=graph), SETTINGS,
                 clearance=ClearanceData.from_json(replayed))


def _rgb(png: Path) -> np.ndarray:
    img = imread(png)
    assert img.dtype == np.float32 and img.ndim == 3 and img.shape[2] in (3, 4)
    return img[:, :, :3]


def test_every_figure_is_written_as_a_png_of_its_size(drawn: list[Path]) -> None:
    assert [p.name for p in drawn] == ["overview.png", "models.png", "path.png", "trees.png",
                                       "sequence.png", "clearance.png", "pose.png"] == figures.figure_files(True)
    for png in drawn:
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        rgb = _rgb(png)
        width, height = pixel_size(MODULES[png.name].PANELS, SETTINGS)
        assert rgb.shape[:2] == (height, width), png.name
        assert rgb.std() > 0.05, f"{png.name} is (nearly) blank"
        # Some content must be more than white paper and grey axes: coloured pixels.
        saturation = rgb.max(axis=2) - rgb.min(axis=2)
        assert np.mean(saturation > 0.3) > 0.005, f"{png.name} has almost no coloured pixels"


def test_no_temporary_files_are_left_behind(drawn: list[Path]) -> None:
    assert sorted(p.name for p in drawn[0].parent.iterdir()) == sorted(p.name for p in drawn)


def _mask(rgb: np.ndarray, colour: str) -> np.ndarray:
    """Pixels of the shaded start green or goal red (hue kept, brightness scaled)."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    if colour == "green":
        return (g > 0.3) & (g > 2.0 * r) & (g > 2.0 * b)
    return (r > 0.3) & (r > 4.0 * g) & (r > 4.0 * b)


def test_overview_shows_green_start_below_red_goal(drawn: list[Path]) -> None:
    rgb = _rgb(drawn[0])
    green, red = _mask(rgb, "green"), _mask(rgb, "red")
    assert green.mean() > 0.005 and red.mean() > 0.005
    # The start lies in the case (z 250), the goal stands above it (z 512.5): the green
    # part's pixels sit lower in the picture than the red one's (rows grow downwards).
    rows = np.arange(rgb.shape[0])[:, None]
    assert (rows * green).sum() / green.sum() > (rows * red).sum() / red.sum() + 20


def test_overview_red_comes_from_the_goal_pose(tmp_path: Path, sm465: Assembly,
                                               sm465_space: MotionSpace) -> None:
    """Recolour the goal pose blue and the red pixels go: they are the part at the goal."""
    path = _path()
    png = tmp_path / draw_overview(sm465, sm465_space, path, FolderSink(tmp_path), SETTINGS)
    assert _mask(_rgb(png), "red").mean() > 0.005
    blue_goal = FigureSettings(dpi=SETTINGS.dpi, panel_inches=SETTINGS.panel_inches,
                               palette=figures.Palette(goal=(0.2, 0.2, 0.9)))
    png = tmp_path / draw_overview(sm465, sm465_space, path, FolderSink(tmp_path), blue_goal)
    assert _mask(_rgb(png), "red").mean() < 0.0005


def test_without_trees_the_trees_figure_is_skipped(tmp_path: Path, sm465: Assembly,
                                                   sm465_space: MotionSpace) -> None:
    written = _draw(tmp_path, sm465, sm465_space, _path(), SETTINGS)
    assert [p.name for p in written] == ["overview.png", "models.png", "path.png", "sequence.png", "pose.png"]
    assert [p.name for p in written] == figures.figure_files(False, clearance=False)
    assert not (tmp_path / "trees.png").exists()


def test_a_path_of_another_space_is_an_input_error(tmp_path: Path, sm465: Assembly) -> None:
    with pytest.raises(InputError, match="R3xS2 path but the part moves in SE3"):
        draw_figures(sm465, space_for(sm465, kind="SE3"), _path(), FolderSink(tmp_path), settings=SETTINGS)
    assert list(tmp_path.iterdir()) == []


def test_states_at_fractions_follow_arc_length_in_the_metric() -> None:
    # Segment 1: 100 mm of pure translation; segment 2: a quarter turn = 165 * pi/2 mm.
    space = _metric_space(165.0)
    poses = space.from_poses(np.array([(0.0, 0.0, 0.0, H, 0.0), (100.0, 0.0, 0.0, H, 0.0),
                                       (100.0, 0.0, 0.0, 0.0, 0.0)]))
    turn = 165.0 * H
    total = 100.0 + turn
    along = along_path(space, poses, [0.0, 50.0 / total, (100.0 + turn / 3) / total, 1.0])
    q = along.states
    np.testing.assert_allclose(q[0], poses[0], atol=1e-12)
    np.testing.assert_allclose(q[1, :3], [50.0, 0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(q[1, 3:], [1.0, 0.0, 0.0], atol=1e-12)
    angle = np.arccos(np.clip(q[2, 3:] @ np.array([1.0, 0.0, 0.0]), -1, 1))
    assert angle == pytest.approx(H / 3, abs=1e-9)
    np.testing.assert_allclose(q[3], poses[2], atol=1e-12)
    # Travel and turn up to each point, and the metric they make.
    np.testing.assert_allclose(along.travel, [0.0, 50.0, 100.0, 100.0], atol=1e-9)
    np.testing.assert_allclose(along.turn, [0.0, 0.0, H / 3, H], atol=1e-9)
    np.testing.assert_allclose(along.metric, along.travel + 165.0 * along.turn, atol=1e-9)
    assert along.metric[-1] == pytest.approx(total)


def test_states_at_fractions_in_se3_turn_at_the_metric_rate() -> None:
    space = SE3Space(SpaceSettings((-500.0,) * 3, (500.0,) * 3, 20.0, 0.15, 50.0), reach=60.0)
    quarter = (math.cos(math.pi / 4), 0.0, 0.0, math.sin(math.pi / 4))  # 90 degrees about z
    poses = space.from_poses(np.array([(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, *quarter)]))
    along = along_path(space, poses, [0.5])
    assert along.turn[0] == pytest.approx(math.pi / 4)
    np.testing.assert_allclose(space.rotations(along.states)[0][:, 0],
                               [math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0], atol=1e-12)


def test_states_at_fractions_of_a_single_pose_repeat_it() -> None:
    space = _metric_space(165.0)
    one = space.from_poses(np.array([START]))
    q = states_at_fractions(space, one, [0.0, 0.5, 1.0])
    np.testing.assert_allclose(q, np.repeat(one, 3, axis=0))


def test_the_part_is_placed_on_its_axis(sm465: Assembly, sm465_space: MotionSpace) -> None:
    shown = display_models(sm465, FigureSettings(mesh="collision"))
    q = sm465_space.from_poses(np.array([GOAL]))[0]
    pts = part_at(shown, sm465_space, q).reshape(-1, 3)
    # Upright at (0, 0, 512.5): the 330 mm shaft spans z 347.5..677.5 and stays within r 65
    # (its planning mesh circumscribes the circles).
    assert pts[:, 2].min() == pytest.approx(347.5) and pts[:, 2].max() == pytest.approx(677.5)
    assert np.hypot(pts[:, 0], pts[:, 1]).max() < 65.0 / math.cos(math.pi / 12) + 1e-9


def test_static_parts_are_shown_at_their_placements_in_their_colours(sm465: Assembly) -> None:
    shown = display_models(sm465, SETTINGS)
    assert [p.name for p in shown.static] == [p.name for p in sm465.static]
    for part, drawn in zip(sm465.static, shown.static, strict=True):
        assert drawn.rgba == part.rgba
        mesh = part.visual if part.visual is not None else part.collision
        world = mesh.vertices @ part.placement.rotation().T + np.asarray(part.placement.position)
        lo, hi = drawn.triangles.reshape(-1, 3).min(axis=0), drawn.triangles.reshape(-1, 3).max(axis=0)
        span = np.ptp(world, axis=0)
        # within the grid cells of the display decimation
        np.testing.assert_allclose(lo, world.min(axis=0), atol=0.02 * span.max())
        np.testing.assert_allclose(hi, world.max(axis=0), atol=0.02 * span.max())
    # The view box holds every static part and lies within where the part can reach.
    assert np.all(shown.view[0] >= np.asarray(sm465.volume.lower) - sm465.moving.reach - 1e-9)
    assert np.all(shown.view[1] <= np.asarray(sm465.volume.upper) + sm465.moving.reach + 1e-9)


def test_see_through_parts_keep_their_creases(sm465: Assembly) -> None:
    shown = display_models(sm465, FigureSettings(max_faces=20_000))
    see_through = [p for p in shown.static if p.see_through]
    assert see_through, "the SM-465 has a see-through part (its case)"
    radius = 40.0  # the reference bearing hole
    edges = np.concatenate([p.edges for p in see_through]).reshape(-1, 3)
    # Rims of the bearing holes: crease points at radius 40 around (y, z) = (0, 240).
    rim = np.abs(np.hypot(edges[:, 1], edges[:, 2] - 240.0) - radius) < 1e-6
    assert rim.sum() >= 4 * 16
    # The PTO window's corners are creases too.
    assert np.any(np.all(np.isclose(edges, [-119.0, -105.0, 47.5]), axis=1))


def test_a_large_mesh_is_decimated_within_the_budget(sm465: Assembly) -> None:
    mesh = sm465.moving.visual
    assert mesh is not None and len(mesh.faces) > 6000
    small = reduce_faces(mesh, 3000)
    assert 0 < len(small.faces) <= 3000
    np.testing.assert_allclose(small.bounds, mesh.bounds, atol=0.02 * float(np.ptp(mesh.bounds, axis=0).max()))
    assert reduce_faces(small, 3000) is small


def test_lambert_is_brightest_facing_the_light_and_two_sided() -> None:
    tri = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]])  # normal +z
    flipped = tri[:, [0, 2, 1]]
    up, side = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])
    assert lambert(tri, up, 0.3)[0] == pytest.approx(1.0)
    assert lambert(flipped, up, 0.3)[0] == pytest.approx(1.0)
    assert lambert(tri, side, 0.3)[0] == pytest.approx(0.3)


def test_graph_edges_join_each_components_ends() -> None:
    nodes = np.arange(21, dtype=float).reshape(3, 7)  # any state width: SE3 here
    graph = _graph((nodes, np.array([-1, 0, 1])))
    edges = graph_edges(graph, 0)
    np.testing.assert_array_equal(edges[:, 1], nodes[1:, :3])
    np.testing.assert_array_equal(edges[:, 0], nodes[:2, :3])
    assert graph_edges(graph, 1).shape == (0, 2, 3)
    with pytest.raises(InputError, match="past its last vertex"):
        graph_edges(replace(graph, edges=np.array([[0, 5]])), 0)
    with pytest.raises(InputError, match="shapes"):
        graph_edges(replace(graph, component=np.zeros(2, dtype=np.int64)), 0)


def test_settings_are_validated() -> None:
    with pytest.raises(InputError, match="dpi"):
        FigureSettings(dpi=5)
    with pytest.raises(InputError, match="alpha"):
        FigureSettings(static_alpha=1.5)
    with pytest.raises(InputError, match="mesh"):
        FigureSettings(mesh="detailed")
    with pytest.raises(InputError, match="max_faces"):
        FigureSettings(max_faces=10)


def test_public_names_exist() -> None:
    for name in figures.__all__:
        assert hasattr(figures, name), name


def test_a_one_pose_path_and_root_only_trees_still_draw(tmp_path: Path, sm465: Assembly,
                                                        sm465_space: MotionSpace) -> None:
    one = np.array([START])
    root = (sm465_space.from_poses(one), np.array([-1]))
    path = _plan(one, seed=0, graph=_graph(root, root))
    written = _draw(tmp_path, sm465, sm465_space, path, SETTINGS)
    assert len(written) == 6 and all(_rgb(p).std() > 0.05 for p in written)


def test_pngs_get_ordinary_file_permissions(tmp_path: Path, sm465: Assembly, sm465_space: MotionSpace) -> None:
    old = os.umask(0o077)  # the one rule of treemission.files: 0644 whatever the umask
    try:
        png = tmp_path / draw_overview(sm465, sm465_space, _path(), FolderSink(tmp_path), SETTINGS)
    finally:
        os.umask(old)
    assert stat.S_IMODE(png.stat().st_mode) == 0o644


def test_a_failed_write_leaves_neither_target_nor_temporary(tmp_path: Path) -> None:
    fig = new_figure((1.0, 1.0), SETTINGS)

    def broken(fh: object, **_: object) -> None:
        fh.write(b"\x89PNG half")  # type: ignore[attr-defined]
        raise OSError("disk full")

    fig.savefig = broken  # type: ignore[method-assign]
    with pytest.raises(WriteError, match="disk full"):
        save_png(fig, FolderSink(tmp_path), "x.png")
    assert list(tmp_path.iterdir()) == []


def test_drawing_does_not_load_pyplot() -> None:
    code = ("import sys; from pathlib import Path; import tempfile; import numpy as np; "
            "import treemission.viz.figures as f; from treemission.planning.plan import Plan; "
            "from treemission.files import FolderSink; from treemission.model.source import AssemblySource; "
            "from treemission.assemblies import builtin; from treemission.spaces import space_for; "
            "a = builtin('sm465'); s = space_for(a); "
            "p = s.from_poses(np.array([[80, 0, 250, 1.5708, 0], [0, 0, 512.5, 0, 0]], float)); "
            "d = tempfile.mkdtemp(); "
            "f.draw_path(a, s, Plan(AssemblySource(builtin='sm465'), 'R3xS2', 0, p, p), FolderSink(Path(d)), "
            "settings=f.FigureSettings(dpi=30, panel_inches=2, max_faces=500)); "
            "print('matplotlib.pyplot' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


# --- any assembly, any space (issue 7) -------------------------------------------------------

def test_every_figure_of_an_se3_assembly_is_drawn(tmp_path: Path, slot: Assembly) -> None:
    space = space_for(slot)
    assert space.name == "SE3"
    ends = np.stack([space.from_placement(slot.start), space.from_placement(slot.goal)])
    poses = space.to_poses(ends)
    rng = np.random.default_rng(5)
    graph = _graph(_tree(space, ends[0], 8, 10.0, rng), _tree(space, ends[1], 8, 10.0, rng))
    path = _plan(poses, seed=0, space="SE3", graph=graph, source=AssemblySource(problem=Path("slot.toml")))
    written = _draw(tmp_path, slot, space, path, SETTINGS)
    assert [p.name for p in written] == figures.figure_files(True, clearance=False)
    for png in written:
        rgb = _rgb(png)
        assert rgb.shape[:2] == pixel_size(MODULES[png.name].PANELS, SETTINGS)[::-1], png.name
        assert rgb.std() > 0.05, f"{png.name} is (nearly) blank"
        saturation = rgb.max(axis=2) - rgb.min(axis=2)
        assert np.mean(saturation > 0.3) > 0.005, f"{png.name} has almost no coloured pixels"
    # The part at the goal is the SE(3) state turned a quarter about z, not an axis pose.
    shown = display_models(slot, SETTINGS)
    foot = part_at(shown, space, ends[1]).reshape(-1, 3)
    assert foot[:, 1].max() == pytest.approx(30.0 + 15.0) and foot[:, 0].max() == pytest.approx(3.0)


# --- issue 9: clearance and pose figures, honest labels, the fixes ----------------------------------


def _texts(fig: object) -> str:
    """Every text of a figure (titles, labels, legends, annotations, tick labels), joined."""
    from matplotlib.text import Text

    return "\n".join(t.get_text() for t in fig.findobj(Text))  # type: ignore[attr-defined]


def test_the_replay_record_gives_the_clearance_data(replayed: dict) -> None:
    data = ClearanceData.from_json(replayed)
    n = replayed["frames"]
    assert data.clearance_mm.shape == data.travel_mm.shape == data.capped.shape == (n,)
    assert int(data.capped.sum()) == replayed["capped_frames"]
    assert np.all(data.clearance_mm[data.capped] == replayed["clearance_cutoff_mm"])
    k = data.tightest
    assert k == replayed["min_clearance_frame"]
    assert data.parts[data.nearest[k]] == tuple(replayed["min_clearance_parts"])
    with pytest.raises(InputError, match="per-frame"):
        ClearanceData.from_json({"format": "treemission.verification/1"})


def test_the_clearance_figure_names_the_tightest_moment_the_margin_and_the_cutoff(
        replayed: dict, sm465_space: MotionSpace) -> None:
    data = ClearanceData.from_json(replayed)
    fig = clearance_fig.clearance_figure(data, sm465_space, 1.0, "part", SETTINGS)
    text = _texts(fig)
    k = data.tightest
    moving, other = replayed["min_clearance_parts"]
    assert f"tightest: {data.clearance_mm[k]:.2f} mm at frame {k}" in text
    assert f"{moving} \N{LEFT RIGHT ARROW} {other}" in text
    assert "planner's kept margin: 1 mm" in text
    assert f"beyond the replay's search cutoff ({int(data.capped.sum())} of {data.capped.size} frames)" in text
    assert "translation" in text and "rotation" in text and "planner's metric" in text
    # Capped frames are drawn at the cutoff as their own (dashed) line, never in the measured curve.
    measured, capped = fig.axes[0].lines[0].get_ydata(), fig.axes[0].lines[1].get_ydata()
    assert np.all(np.isnan(measured[data.capped])) and np.all(capped[data.capped] == data.cutoff_mm)
    assert np.all(np.isnan(capped[~data.capped]))


def test_without_anything_measured_there_is_no_tightest_moment(sm465_space: MotionSpace) -> None:
    n = 5
    data = ClearanceData(np.linspace(0, 50, n), np.zeros(n), np.full(n, 25.0), np.ones(n, bool),
                         np.full(n, -1), (), (), 25.0, 0.5)
    assert data.tightest is None
    text = _texts(clearance_fig.clearance_figure(data, sm465_space, None, "part", SETTINGS))
    assert "tightest" not in text and "kept margin" not in text and "(5 of 5 frames)" in text


def test_the_kept_margin_is_the_paths_fine_margin(sample: Plan) -> None:
    assert sample.clearance == sample.settings["collision"]["fine_margin"] == 1.0  # a file of format 2, old key
    assert _path().clearance is None


def test_the_metric_fraction_weighs_rotation_by_w_rot() -> None:
    f = metric_fraction(np.array([0.0, 10.0, 10.0]), np.array([0.0, 0.0, 0.1]), 100.0)
    assert np.allclose(f, [0.0, 0.5, 1.0])


def test_the_pose_figure_plots_position_and_rotation_from_the_start(sm465_space: MotionSpace) -> None:
    path = _path()
    fig = pose_fig.pose_figure(path, sm465_space, "part", SETTINGS)
    top, bottom = fig.axes
    z = top.lines[2].get_ydata()
    assert z[0] == pytest.approx(START[2]) and z[-1] == pytest.approx(GOAL[2])
    from_start, turned = bottom.lines[0].get_ydata(), bottom.lines[1].get_ydata()
    assert from_start[0] == pytest.approx(0.0) and from_start[-1] == pytest.approx(90.0)  # horizontal -> upright
    assert np.all(np.diff(turned) >= -1e-9) and turned[-1] >= from_start[-1] - 1e-9
    assert "rotation" in _texts(fig)


def test_labels_say_translation_and_rotation_and_name_the_metric(sm465: Assembly, sm465_space: MotionSpace,
                                                                sample: Plan) -> None:
    shown = display_models(sm465, SETTINGS)
    seq = _texts(sequence_fig.sequence_figure(sample, sm465_space, shown, SETTINGS, "lifted 10 mm"))
    assert "translation" in seq and "rotation" in seq and "planner's metric" in seq
    assert "travel" not in seq and "turn" not in seq
    assert "Frame 1, the start: lifted 10 mm" in seq
    text = _texts(path_fig.path_figure(sample, sm465_space, shown, SETTINGS))
    assert text.count("planner's metric") >= 3 and "not a distance travelled" in text


def test_the_sequence_explains_the_start_only_when_the_path_starts_there(
        tmp_path: Path, sm465: Assembly, sm465_space: MotionSpace, sample: Plan) -> None:
    from treemission.viz.figures.draw import _start_note

    assert sm465.note("start") and _start_note(sm465, sm465_space, sample) == sm465.note("start")
    moved = RAW.copy()
    moved[0, 0] += 5.0
    other = _plan(moved, seed=0)
    assert _start_note(sm465, sm465_space, other) is None


def test_intermediate_colours_keep_away_from_every_part_colour(sm465: Assembly) -> None:
    avoid = [p.rgba[:3] for p in sm465.static] + [(0.1, 0.7, 0.2), (0.9, 0.05, 0.05)]
    chosen = distinct_colours(avoid, 2)
    assert chosen[0] != chosen[1]
    for c in chosen:
        assert min(float(np.linalg.norm(np.subtract(c, a))) for a in avoid) > 0.25


def test_the_trees_figure_draws_the_start_tree_on_top_with_nodes_in_equal_panels(
        sm465: Assembly, sm465_space: MotionSpace, sample: Plan) -> None:
    rng = np.random.default_rng(1)
    ends = np.array([sample.start, sample.goal])
    graph = _graph(_tree(sm465_space, ends[0], 6, 30.0, rng), _tree(sm465_space, ends[1], 20, 30.0, rng))
    fig = trees_fig.trees_figure(sample, sm465_space, graph, display_models(sm465, SETTINGS), SETTINGS)
    flat = fig.axes[1:3]
    sizes = {tuple(np.round(ax.get_position().size, 3)) for ax in flat}
    assert len(sizes) == 1, sizes
    for ax in flat:
        from matplotlib.collections import LineCollection, PathCollection, PolyCollection

        lines = [c for c in ax.collections if isinstance(c, LineCollection)]
        start = max(lines, key=lambda c: c.get_zorder())
        assert np.allclose(start.get_colors()[0][:3], SETTINGS.palette.start_tree)  # the start tree is on top
        nodes = [c for c in ax.collections if isinstance(c, PathCollection)]
        assert nodes and nodes[0].get_offsets().shape[0] == 6
        assert any(isinstance(c, PolyCollection) and not isinstance(c, PathCollection) for c in ax.collections)


def test_the_models_figure_has_a_scale_bar(sm465: Assembly) -> None:
    assert models_fig.scale_length(330.0) == 50.0 and models_fig.scale_length(9.0) == 2.0
    assert "50 mm" in _texts(models_fig.models_figure(sm465.moving, SETTINGS))
