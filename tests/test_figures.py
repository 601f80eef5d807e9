"""The report figures: real matplotlib PNGs from a small hand-made path and trees."""

from __future__ import annotations

import math
import os
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

import treemission.figures as figures
from treemission.errors import InputError
from treemission.figures import FigureSettings, draw_figures, draw_overview
from treemission.figures import models as models_fig
from treemission.figures import overview as overview_fig
from treemission.figures import path_figure as path_fig
from treemission.figures import sequence as sequence_fig
from treemission.figures import trees as trees_fig
from treemission.figures.along import states_at_fractions
from treemission.figures.canvas import new_figure, pixel_size, save_png
from treemission.figures.display import display_models, shaft_at
from treemission.figures.scene import lambert
from treemission.figures.trees import tree_edges
from treemission.assemblies.sm465.geometry import Transmission
from treemission.path import PathFile
from treemission.pose import to_axis_form

H = math.pi / 2
START = (80.0, 0.0, 237.5, H, 0.0)
GOAL = (0.0, 0.0, 500.0, 0.0, 0.0)
RAW = np.array([START, (60.0, 0.0, 260.0, H, 0.0), (40.0, 10.0, 320.0, 1.2, 0.1),
                (10.0, -5.0, 390.0, 0.8, 0.0), (5.0, 0.0, 450.0, 0.3, 0.0), GOAL])
SMOOTHED = RAW[[0, 2, 5]]
SETTINGS = FigureSettings(dpi=45, panel_inches=3.0)
MODULES = {m.FILENAME: m for m in (overview_fig, models_fig, path_fig, trees_fig, sequence_fig)}


def _path() -> PathFile:
    return PathFile(seed=7, start=START, goal=GOAL, raw=RAW.copy(), smoothed=SMOOTHED.copy())


def _tree(root: tuple[float, ...], n: int,
          rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A random tree of n nodes around ``root``: each node hangs off an earlier one."""
    nodes = np.repeat(to_axis_form(root)[None, :], n, axis=0)
    nodes[1:, :3] += rng.normal(0.0, 60.0, (n - 1, 3))
    parents = np.array([-1, *(rng.integers(0, k) for k in range(1, n))])
    return nodes, parents


@pytest.fixture(scope="module")
def transmission() -> Transmission:
    return Transmission()


@pytest.fixture(scope="module")
def drawn(tmp_path_factory: pytest.TempPathFactory, transmission: Transmission) -> list[Path]:
    rng = np.random.default_rng(3)
    trees = (_tree(START, 15, rng), _tree(GOAL, 40, rng))
    out = tmp_path_factory.mktemp("figs")
    return draw_figures(out, _path(), transmission, trees, SETTINGS)


def _rgb(png: Path) -> np.ndarray:
    img = imread(png)
    assert img.dtype == np.float32 and img.ndim == 3 and img.shape[2] in (3, 4)
    return img[:, :, :3]


def test_every_figure_is_written_as_a_png_of_its_size(drawn: list[Path]) -> None:
    assert [p.name for p in drawn] == ["overview.png", "models.png", "path.png", "trees.png",
                                       "sequence.png"]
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
    # The start lies in the case (z 237.5), the goal stands above it (z 500): the green
    # shaft's pixels sit lower in the picture than the red one's (rows grow downwards).
    rows = np.arange(rgb.shape[0])[:, None]
    assert (rows * green).sum() / green.sum() > (rows * red).sum() / red.sum() + 20


def test_overview_red_comes_from_the_goal_pose(tmp_path: Path,
                                               transmission: Transmission) -> None:
    """Recolour the goal pose blue and the red pixels go: they are the goal shaft."""
    path = _path()
    png = draw_overview(tmp_path, path, transmission, SETTINGS)
    assert _mask(_rgb(png), "red").mean() > 0.005
    blue_goal = FigureSettings(dpi=SETTINGS.dpi, panel_inches=SETTINGS.panel_inches,
                               palette=figures.Palette(goal=(0.2, 0.2, 0.9)))
    png = draw_overview(tmp_path, path, transmission, blue_goal)
    assert _mask(_rgb(png), "red").mean() < 0.0005


def test_without_trees_the_trees_figure_is_skipped(tmp_path: Path,
                                                   transmission: Transmission) -> None:
    written = draw_figures(tmp_path, _path(), transmission, None, SETTINGS)
    assert [p.name for p in written] == ["overview.png", "models.png", "path.png", "sequence.png"]
    assert not (tmp_path / "trees.png").exists()


def test_out_dir_that_is_a_file_is_an_input_error(tmp_path: Path) -> None:
    target = tmp_path / "not_a_dir"
    target.write_text("x")
    with pytest.raises(InputError, match="not a directory"):
        draw_figures(target, _path(), settings=SETTINGS)


def test_states_at_fractions_follow_arc_length_in_the_metric() -> None:
    # Segment 1: 100 mm of pure translation; segment 2: a quarter turn = 165 * pi/2 mm.
    poses = np.array([(0.0, 0.0, 0.0, H, 0.0), (100.0, 0.0, 0.0, H, 0.0),
                      (100.0, 0.0, 0.0, 0.0, 0.0)])
    turn = 165.0 * H
    total = 100.0 + turn
    q = states_at_fractions(poses, [0.0, 50.0 / total, (100.0 + turn / 3) / total, 1.0], 165.0)
    np.testing.assert_allclose(q[0], to_axis_form(poses[0]), atol=1e-12)
    np.testing.assert_allclose(q[1, :3], [50.0, 0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(q[1, 3:], [1.0, 0.0, 0.0], atol=1e-12)
    angle = np.arccos(np.clip(q[2, 3:] @ np.array([1.0, 0.0, 0.0]), -1, 1))
    assert angle == pytest.approx(H / 3, abs=1e-9)
    np.testing.assert_allclose(q[3], to_axis_form(poses[2]), atol=1e-12)


def test_states_at_fractions_of_a_single_pose_repeat_it() -> None:
    q = states_at_fractions(np.array([START]), [0.0, 0.5, 1.0], 165.0)
    np.testing.assert_allclose(q, np.repeat(to_axis_form(START)[None], 3, axis=0))


def test_shaft_at_places_the_mesh_on_its_axis(transmission: Transmission) -> None:
    shown = display_models(transmission, 12)
    q = to_axis_form(GOAL)
    pts = shaft_at(shown, q).reshape(-1, 3)
    # Upright at (0, 0, 500): the 330 mm shaft spans z 335..665 and stays within r 65.
    assert pts[:, 2].min() == pytest.approx(335.0) and pts[:, 2].max() == pytest.approx(665.0)
    assert np.hypot(pts[:, 0], pts[:, 1]).max() < 65.0 / math.cos(math.pi / 12) + 1e-9


def test_display_case_keeps_the_holes(transmission: Transmission) -> None:
    shown = display_models(transmission, 16)
    edges = shown.case_edges.reshape(-1, 3)
    # Rims of the bearing holes: crease points at radius 40 around (y, z) = (0, 227.5).
    rim = np.abs(np.hypot(edges[:, 1], edges[:, 2] - 227.5) - 40.0) < 1e-6
    assert rim.sum() >= 4 * 16
    # The PTO window's corners are creases too.
    assert np.any(np.all(np.isclose(edges, [-119.0, -105.0, 35.0]), axis=1))


def test_lambert_is_brightest_facing_the_light_and_two_sided() -> None:
    tri = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]])  # normal +z
    flipped = tri[:, [0, 2, 1]]
    up, side = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])
    assert lambert(tri, up, 0.3)[0] == pytest.approx(1.0)
    assert lambert(flipped, up, 0.3)[0] == pytest.approx(1.0)
    assert lambert(tri, side, 0.3)[0] == pytest.approx(0.3)


def test_tree_edges_join_children_to_parents() -> None:
    nodes = np.arange(18, dtype=float).reshape(3, 6)
    edges = tree_edges((nodes, np.array([-1, 0, 1])))
    np.testing.assert_array_equal(edges[:, 0], nodes[1:, :3])
    np.testing.assert_array_equal(edges[:, 1], nodes[:2, :3])
    with pytest.raises(InputError, match="parent"):
        tree_edges((nodes, np.array([-1, 0, 5])))
    with pytest.raises(InputError, match="shapes"):
        tree_edges((nodes, np.array([-1, 0])))


def test_settings_are_validated() -> None:
    with pytest.raises(InputError, match="dpi"):
        FigureSettings(dpi=5)
    with pytest.raises(InputError, match="alpha"):
        FigureSettings(case_alpha=1.5)


def test_public_names_exist() -> None:
    for name in figures.__all__:
        assert hasattr(figures, name), name


def test_a_one_pose_path_and_root_only_trees_still_draw(tmp_path: Path,
                                                        transmission: Transmission) -> None:
    one = np.array([START])
    path = PathFile(seed=0, start=START, goal=START, raw=one, smoothed=one)
    root = (to_axis_form(one), np.array([-1]))
    written = draw_figures(tmp_path, path, transmission, (root, root), SETTINGS)
    assert len(written) == 5 and all(_rgb(p).std() > 0.05 for p in written)


def test_pngs_get_ordinary_file_permissions(tmp_path: Path, transmission: Transmission) -> None:
    old = os.umask(0o077)  # the one rule of treemission.outputs: 0644 whatever the umask
    try:
        png = draw_overview(tmp_path, _path(), transmission, SETTINGS)
    finally:
        os.umask(old)
    assert stat.S_IMODE(png.stat().st_mode) == 0o644


def test_a_failed_write_leaves_neither_target_nor_temporary(tmp_path: Path) -> None:
    fig = new_figure((1.0, 1.0), SETTINGS)

    def broken(fh: object, **_: object) -> None:
        fh.write(b"\x89PNG half")  # type: ignore[attr-defined]
        raise OSError("disk full")

    fig.savefig = broken  # type: ignore[method-assign]
    with pytest.raises(OSError, match="disk full"):
        save_png(fig, tmp_path / "x.png")
    assert list(tmp_path.iterdir()) == []


def test_drawing_does_not_load_pyplot() -> None:
    code = ("import sys; from pathlib import Path; import tempfile; import numpy as np; "
            "import treemission.figures as f; from treemission.path import PathFile; "
            "p = np.array([[80, 0, 237.5, 1.5708, 0], [0, 0, 500, 0, 0]], float); "
            "d = tempfile.mkdtemp(); "
            "f.draw_path(Path(d), PathFile(0, tuple(p[0]), tuple(p[1]), p, p), "
            "settings=f.FigureSettings(dpi=30, panel_inches=2)); "
            "print('matplotlib.pyplot' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
