"""Benchmark report: CSV, summary, tables and plots of hand-made benchmark rows."""

from __future__ import annotations

import csv
import json
import math
import statistics
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

from treemission.bench.plots import (
    PLAN_TIMES_FILE,
    SUCCESS_FILE,
    SWEEP_FILE,
    PlotSettings,
    planner_colours,
    success_curve,
    write_plots,
)
from treemission.bench.report import read_csv, summarize, sweep_table, table, write_csv
from treemission.bench.rows import BenchRow
from treemission.errors import InputError

NAN = math.nan
PEER = "ompl-rrt-connect:range=60"


def solved(planner: str, seed: int, plan: float, smooth: float = 0.2, length: float = 800.0, clearance: float = 1.5,
           verdict: str = "verified", **extra: object) -> BenchRow:
    """A successful run with the given figures (s, mm)."""
    return BenchRow(planner, seed, True, plan, smooth, pose_checks=1000 + seed, motion_checks=200 + seed,
                    fcl_queries=3000 + 10 * seed, figures={"start_tree_nodes": 40 + seed, "goal_tree_nodes": 30 + seed},
                    raw_length_mm=length * 1.5, smoothed_length_mm=length, smoothed_travel_mm=length * 0.75,
                    smoothed_turn_deg=90.0 + seed, smoothed_waypoints=12, min_clearance_mm=clearance,
                    verdict=verdict, verify_seconds=0.1, **extra)


def failed(planner: str, seed: int, plan: float = 30.0, **extra: object) -> BenchRow:
    """A run that used its budget and found no path."""
    return BenchRow(planner, seed, False, plan, pose_checks=9000, fcl_queries=20000, **{"error": "budget", **extra})


OURS_PLAN = [0.050, 0.061, 0.070, 0.040, 0.090]
PEER_PLAN = [0.100, 0.145, 0.200, 0.130, 0.160]


@pytest.fixture
def rows() -> list[BenchRow]:
    """Five seeds of rrt-connect (all solved, one unverified) and six of a peer (one
    failed, one penetrating), ours first as the bench runs them: ours is the reference."""
    peer = [solved(PEER, s, t, smooth=0.1 + 0.01 * s, length=900.0 + s, verdict="penetration" if s == 2 else "verified")
            for s, t in enumerate(PEER_PLAN, start=1)]
    peer.append(failed(PEER, 6))
    ours = [solved("rrt-connect", s, t, smooth=0.2 + 0.01 * s, length=800.0 + 10 * s,
                   clearance=NAN if s == 3 else 1.0 + s, verdict="" if s == 3 else "verified")
            for s, t in enumerate(OURS_PLAN, start=1)]
    return ours + peer


def group(summary: dict, planner: str, value: str | None = None) -> dict:
    [g] = [g for g in summary["groups"] if g["planner"] == planner and g["sweep_value"] == value]
    return g


# --- CSV ----------------------------------------------------------------------------------

def test_csv_round_trip(rows: list[BenchRow], tmp_path: Path) -> None:
    odd = failed("ompl-rrt-connect:checker=fcl", 7, error='OMPL said "no", twice\nreally')
    target = write_csv([*rows, odd], tmp_path / "runs.csv")
    assert target == tmp_path / "runs.csv"
    assert target.stat().st_mode & 0o777 == 0o644
    assert [p.name for p in tmp_path.iterdir()] == ["runs.csv"]
    with open(target, newline="", encoding="utf-8") as fh:
        back = list(csv.reader(fh))
    columns = BenchRow.columns()
    assert tuple(back[0][:len(columns)]) == columns
    assert back[0][len(columns):] == ["start_tree_nodes", "goal_tree_nodes"]  # the planner's figures
    assert "figures" not in back[0]
    assert len(back) == 1 + len(rows) + 1
    for row, line in zip([*rows, odd], back[1:], strict=True):
        cells = dict(zip(back[0], line, strict=True))
        if not row.figures:  # a failed run has no figures: empty cells
            assert cells["start_tree_nodes"] == cells["goal_tree_nodes"] == ""
        for name, value in row.to_dict().items():
            if isinstance(value, bool):
                assert cells[name] == ("true" if value else "false")
            elif isinstance(value, float) and math.isnan(value):
                assert cells[name] == ""
            elif isinstance(value, float):
                assert float(cells[name]) == value
            else:
                assert cells[name] == str(value)
    again = read_csv(target)
    assert len(again) == len(rows) + 1
    for a, b in zip(again, [*rows, odd], strict=True):
        for (name, x), y in zip(a.to_dict().items(), b.to_dict().values(), strict=True):
            assert x == y or (isinstance(x, float) and math.isnan(x) and math.isnan(y)), name
            assert type(x) is type(y), name


def test_read_csv_rejects_what_it_did_not_write(tmp_path: Path) -> None:
    bad = tmp_path / "other.csv"
    bad.write_text("seed,planner\n1,x\n", encoding="utf-8")
    with pytest.raises(InputError, match="not a benchmark CSV"):
        read_csv(bad)
    good = write_csv([failed("rrt-connect", 1)], tmp_path / "good.csv")
    good.write_text(good.read_text(encoding="utf-8").replace(",false,", ",maybe,"), encoding="utf-8")
    with pytest.raises(InputError, match="line 2"):
        read_csv(good)
    header = ",".join(BenchRow.columns())
    for extra in (",seed", ",x,x", ","):  # a figure named like a column, twice, or not at all
        bad.write_text(header + extra + "\n", encoding="utf-8")
        with pytest.raises(InputError, match="not a benchmark CSV"):
            read_csv(bad)
    row = solved("rrt-connect", 1, 0.1)
    good = write_csv([row], tmp_path / "good.csv")
    good.write_text(good.read_text(encoding="utf-8").replace(",41,", ",many,"), encoding="utf-8")
    with pytest.raises(InputError, match="line 2"):
        read_csv(good)


def test_a_figure_named_like_a_column_is_refused() -> None:
    with pytest.raises(InputError, match="named like a bench column: seed"):
        BenchRow("x", 1, True, 0.1, figures={"seed": 3})


# --- summary ------------------------------------------------------------------------------

def test_summary_counts_and_order(rows: list[BenchRow]) -> None:
    s = summarize(rows, budget=30.0)
    assert s["planners"] == ["rrt-connect", PEER]
    assert s["sweep"] is None and s["budget_s"] == 30.0
    ours, peer = group(s, "rrt-connect"), group(s, PEER)
    assert (ours["runs"], ours["successes"], ours["certified"], ours["verified_runs"]) == (5, 5, 4, 4)
    assert (peer["runs"], peer["successes"], peer["certified"], peer["verified_runs"]) == (6, 5, 4, 5)
    assert peer["success_rate"] == pytest.approx(5 / 6)
    assert peer["verdicts"] == {"verified": 4, "penetration": 1}
    assert peer["errors"] == {"budget": 1}
    assert peer["seeds"] == [1, 2, 3, 4, 5, 6]
    assert s["units"]["plan_seconds"] == "s" and s["units"]["smoothed_turn_deg"].startswith("deg")


def test_summary_figures_over_successful_runs(rows: list[BenchRow]) -> None:
    s = summarize(rows, budget=30.0)
    for planner in ("rrt-connect", PEER):
        ok = [r for r in rows if r.planner == planner and r.success]
        for name in ("plan_seconds", "smooth_seconds", "fcl_queries", "smoothed_length_mm", "smoothed_turn_deg",
                     "start_tree_nodes", "min_clearance_mm"):
            values = [r.figure(name) for r in ok if not math.isnan(r.figure(name))]
            stats = group(s, planner)["figures"][name]
            deciles = statistics.quantiles(values, n=10, method="inclusive")
            assert stats["n"] == len(values)
            assert stats["median"] == pytest.approx(statistics.median(values))
            assert stats["p10"] == pytest.approx(deciles[0])
            assert stats["p90"] == pytest.approx(deciles[-1])
            assert stats["max"] == max(values)
    # the failed peer run's 30 s and 20 000 queries are in no figure
    assert group(s, PEER)["figures"]["plan_seconds"]["max"] == max(PEER_PLAN)
    assert group(s, "rrt-connect")["figures"]["min_clearance_mm"]["n"] == 4


def test_summary_is_json_without_nan(rows: list[BenchRow]) -> None:
    hopeless = [failed("ompl-rrt-connect:checker=fcl", s) for s in range(1, 4)]
    s = summarize([*rows, *hopeless], budget=30.0)
    text = json.dumps(s, allow_nan=False)
    assert json.loads(text) == s
    nothing = group(s, "ompl-rrt-connect:checker=fcl")
    assert nothing["successes"] == 0 and nothing["figures"]["plan_seconds"] == {
        "n": 0, "median": None, "p10": None, "p90": None, "max": None}
    [ratio] = [r for r in s["ratios"] if r["theirs"] == "ompl-rrt-connect:checker=fcl"]
    assert ratio["plan_time_ratio"] is None and ratio["ours_plan_median_s"] == pytest.approx(0.061)


def test_ratios(rows: list[BenchRow]) -> None:
    s = summarize(rows, budget=30.0)
    [r] = s["ratios"]
    assert (r["ours"], r["theirs"], r["sweep_value"]) == ("rrt-connect", PEER, None)
    assert r["ours_plan_median_s"] == pytest.approx(0.061)
    assert r["theirs_plan_median_s"] == pytest.approx(0.145)
    assert r["plan_time_ratio"] == pytest.approx(0.061 / 0.145)
    assert r["smooth_time_ratio"] == pytest.approx(0.23 / 0.13)
    assert r["smoothed_length"]["ours"] == pytest.approx({"metric_mm": 830.0, "travel_mm": 622.5, "turn_deg": 93.0})
    assert r["smoothed_length"]["theirs"] == pytest.approx({"metric_mm": 903.0, "travel_mm": 677.25,
                                                           "turn_deg": 93.0})
    assert (r["ours_successes"], r["ours_runs"], r["theirs_successes"], r["theirs_runs"]) == (5, 5, 5, 6)


def test_no_ratio_with_one_planner(rows: list[BenchRow]) -> None:
    s = summarize([r for r in rows if r.planner == PEER], budget=30.0)
    assert s["ratios"] == [] and s["planners"] == [PEER] and s["reference"] == PEER


def test_the_first_planner_is_the_reference(rows: list[BenchRow]) -> None:
    """Rows in another order (the peer's first) make the peer the reference."""
    s = summarize([r for r in rows if r.planner == PEER] + [r for r in rows if r.planner != PEER], budget=30.0)
    assert s["planners"] == [PEER, "rrt-connect"] and s["reference"] == PEER
    [r] = s["ratios"]
    assert (r["ours"], r["theirs"]) == (PEER, "rrt-connect")
    assert r["plan_time_ratio"] == pytest.approx(0.145 / 0.061)
    assert summarize([], budget=30.0)["reference"] is None


def test_planner_figures_are_summarized(rows: list[BenchRow]) -> None:
    """A figure only some planner reports is in every group; n counts the runs that have it."""
    lazy = [replace(solved("lazy-prm", seed, 0.3), figures={"edges_checked": n}) for seed, n in ((1, 7), (2, 9))]
    s = summarize([*rows, *lazy], budget=30.0)
    assert s["planner_figures"] == ["start_tree_nodes", "goal_tree_nodes", "edges_checked"]
    assert group(s, "lazy-prm")["figures"]["edges_checked"] == {"n": 2, "median": 8.0, "p10": 7.2, "p90": 8.8,
                                                                 "max": 9.0}
    assert group(s, "lazy-prm")["figures"]["start_tree_nodes"]["n"] == 0
    assert group(s, "rrt-connect")["figures"]["edges_checked"]["median"] is None
    assert group(s, "rrt-connect")["figures"]["start_tree_nodes"]["median"] == 43


@pytest.mark.parametrize("budget", [0.0, -1.0, math.nan, math.inf, "30", True])
def test_bad_budget(rows: list[BenchRow], budget: object) -> None:
    with pytest.raises(InputError, match="budget"):
        summarize(rows, budget)


def test_mixed_sweeps_are_refused() -> None:
    a = solved("rrt-connect", 1, 0.1, sweep_name="bearing_radius", sweep_value="26")
    b = solved("rrt-connect", 1, 0.1, sweep_name="resolution", sweep_value="5")
    with pytest.raises(InputError, match="one sweep at a time"):
        summarize([a, b], budget=30.0)


# --- tables -------------------------------------------------------------------------------

def test_table_shows_the_figures(rows: list[BenchRow]) -> None:
    text = table(summarize(rows, budget=30.0))
    lines = text.splitlines()
    [ours] = [ln for ln in lines if ln.startswith("rrt-connect ")]
    [peer] = [ln for ln in lines if ln.startswith(PEER)]
    assert ours.split()[1:8] == ["5/5", "4/5", "61", "44", "82", "90", "230"]
    assert peer.split()[1:3] == ["5/6", "4/6"]
    assert "3030" in ours and "830 mm (622 mm travel, 93 deg turn)" in ours
    assert (f"plan time: rrt-connect / {PEER} = 0.42 (median 61 ms vs 145 ms; solved 5/5 vs 5/6)"
            in lines)
    assert "smoothing time: rrt-connect / ompl-rrt-connect:range=60 = 1.77 (median 230 ms vs 130 ms)" in lines
    assert any(ln.startswith("smoothed length (median): rrt-connect 830 mm") for ln in lines)
    # fixed width: each number column ends where its header does
    for column, cell_ours, cell_peer in (("solved", "5/5", "5/6"), ("FCL queries", "3030", "3030")):
        end = lines[1].index(column) + len(column)
        assert ours.index(cell_ours) + len(cell_ours) == end
        assert peer.index(cell_peer, len(PEER)) + len(cell_peer) == end


def test_table_without_verification_says_so() -> None:
    s = summarize([solved("rrt-connect", 1, 0.1, verdict="")], budget=30.0)
    [line] = [ln for ln in table(s).splitlines() if ln.startswith("rrt-connect")]
    assert line.split()[1:3] == ["1/1", "-"]
    assert sweep_table(s) == ""


def sweep_rows() -> list[BenchRow]:
    """bearing_radius 22..30 (in the order given, which the report keeps), 4 seeds: treemission solves all up to
    24, half at 26, none from 28; the peer solves all at every value but 30, where one
    run is solved; a third planner solves nothing at 24 but everything again at 26."""
    out = []
    for value in ("22", "24", "26", "28", "30"):
        v = float(value)
        for seed in range(1, 5):
            kw = {"sweep_name": "bearing_radius", "sweep_value": value}
            ours_ok = v <= 24 or (v == 26 and seed <= 2)
            ours = solved("rrt-connect", seed, 0.05 * v / 22, **kw) if ours_ok else failed("rrt-connect", seed, **kw)
            out.append(ours)
            peer_ok = v < 30 or seed == 1
            out.append(solved(PEER, seed, 0.1 * v / 22, **kw) if peer_ok else failed(PEER, seed, **kw))
            odd_ok = v != 24
            out.append(solved("odd", seed, 0.2, **kw) if odd_ok else failed("odd", seed, **kw))
    return out


def test_sweep_summary_and_table() -> None:
    s = summarize(sweep_rows(), budget=30.0)
    assert s["sweep"] == {"name": "bearing_radius", "values": ["22", "24", "26", "28", "30"]}
    assert len(s["groups"]) == 15 and len(s["ratios"]) == 10
    assert group(s, "rrt-connect", "26")["successes"] == 2
    assert group(s, "rrt-connect", "26")["figures"]["plan_seconds"]["median"] == pytest.approx(0.05 * 26 / 22)
    text = sweep_table(s)
    lines = text.splitlines()
    [row26] = [ln for ln in lines if ln.startswith("26 ")]
    assert row26.split()[:4] == ["26", "2/4", "50%", "59"]
    assert "bearing_radius 26: plan time: rrt-connect / ompl-rrt-connect:range=60 = 0.50" in table(s)
    [ours] = [ln for ln in lines if ln.startswith("rrt-connect:")]
    assert ("every run solved within 30 s from bearing_radius 22 through 24; first value with an unsolved run: "
            "26 (2/4 solved)") in ours
    assert "solvable (at least one run solved) through 26, stops being solvable at 28 (0/4 solved)" in ours
    [peer] = [ln for ln in lines if ln.startswith(PEER + ":")]
    assert "first value with an unsolved run: 30 (1/4 solved)" in peer
    assert "at least one run solved at every value" in peer
    [odd] = [ln for ln in lines if ln.startswith("odd:")]
    assert "at bearing_radius 22; first value with an unsolved run: 24 (0/4 solved)" in odd
    assert "every run is solved again at 26, 28, 30" in odd
    assert "stops being solvable at 24" in odd and "some runs are solved again at 26, 28, 30" in odd


def test_a_descending_sweep_reads_from_its_first_value() -> None:
    """A sweep given from easy to hard (bearing radius 40 down to 22) keeps that order."""
    rows = [r for r in sweep_rows() if r.planner == "rrt-connect"][::-1]
    s = summarize(rows, budget=30.0)
    assert s["sweep"]["values"] == ["30", "28", "26", "24", "22"]
    [ours] = [ln for ln in sweep_table(s).splitlines() if ln.startswith("rrt-connect:")]
    assert "not every run solved within 30 s even at bearing_radius 30 (0/4)" in ours
    assert "every run is solved again at 24, 22" in ours and "some runs are solved again at 26, 24, 22" in ours


def test_sweep_sentences_at_the_extremes() -> None:
    kw = {"sweep_name": "resolution", "sweep_value": "5"}
    s = summarize([solved("rrt-connect", 1, 0.1, **kw), failed(PEER, 1, **kw),
                   solved("late", 1, 40.0, **kw)], budget=30.0)
    text = sweep_table(s)
    assert "rrt-connect: every run solved within 30 s at every resolution value (5)." in text
    assert "ompl-rrt-connect:range=60: no run solved within 30 s at any resolution value." in text
    # a success that took longer than the budget does not count as solved within it
    assert "late: no run solved within 30 s at any resolution value." in text
    assert "1 successful run took longer than the 30 s budget" in text


# --- plots --------------------------------------------------------------------------------

def read_png(path: Path) -> np.ndarray:
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return np.asarray(imread(path))


def has_colour(image: np.ndarray, rgba: tuple[float, float, float, float], tolerance: float = 0.02) -> int:
    """How many pixels of ``image`` (h, w, 4) have the colour ``rgba``."""
    return int(np.sum(np.all(np.abs(image[..., :3] - np.asarray(rgba[:3])) < tolerance, axis=-1)))


def test_plots_are_written(rows: list[BenchRow], tmp_path: Path) -> None:
    settings = PlotSettings()
    paths = write_plots(rows, tmp_path / "plots", budget=30.0, title="sm465, seeds 1-6")
    assert [p.name for p in paths] == [PLAN_TIMES_FILE, SUCCESS_FILE]
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == sorted(p.name for p in paths)
    width, height = settings.pixel_size()
    assert (width, height) == (900, 450)
    colours = planner_colours(["rrt-connect", PEER])
    for path in paths:
        image = read_png(path)
        assert image.shape == (height, width, 4)
        assert path.stat().st_mode & 0o777 == 0o644
        assert len(np.unique(image.reshape(-1, 4), axis=0)) > 50  # text, lines, markers: not a blank canvas
        for rgba in colours.values():
            assert has_colour(image, rgba) > 100


def test_sweep_plot(tmp_path: Path) -> None:
    settings = PlotSettings(width_in=8.0, height_in=3.5, dpi=80)
    paths = write_plots(sweep_rows(), tmp_path, budget=30.0, title="sm465, seeds 1-4", settings=settings)
    assert [p.name for p in paths] == [PLAN_TIMES_FILE, SUCCESS_FILE, SWEEP_FILE]
    image = read_png(paths[-1])
    assert image.shape == (280, 640, 4) and settings.pixel_size() == (640, 280)
    for rgba in planner_colours(["rrt-connect", PEER, "odd"]).values():
        assert has_colour(image, rgba) > 100


def test_success_curve_counts_runs_solved_by_t() -> None:
    runs = [solved("rrt-connect", 1, 0.3), solved("rrt-connect", 2, 0.1), failed("rrt-connect", 3, plan=30.0),
            solved("rrt-connect", 4, 45.0)]  # a success past the 30 s budget is never "within t"
    xs, ys = success_curve(runs, budget=30.0, start=0.01)
    assert xs.tolist() == [0.01, 0.1, 0.3, 30.0]
    assert ys.tolist() == [0.0, 0.25, 0.5, 0.5]


def test_planner_colours_are_distinct() -> None:
    labels = [f"p{i}" for i in range(14)]
    colours = planner_colours(labels)
    assert len(set(colours.values())) == 14
    assert len(set(planner_colours(["a", "b", "c"]).values())) == 3


def test_bad_plot_settings() -> None:
    with pytest.raises(InputError):
        PlotSettings(dpi=0)
