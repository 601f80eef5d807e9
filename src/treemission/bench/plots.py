"""Benchmark plots: matplotlib on Agg canvases (no pyplot, so no global figure state),
each PNG written atomically through :func:`treemission.files.atomic_file`.

- :func:`plot_plan_times` (``plan_time_distribution.png``): each planner's plan times of
  its solved runs on a log ms axis, as a strip of runs over a box (quartiles, whiskers
  p10 to p90), the median marked and labelled.
- :func:`plot_success_vs_budget` (``success_vs_budget.png``): the fraction of a
  planner's runs solved within t, for t on a log ms axis up to the budget.
- :func:`plot_sweep` (``sweep.png``): success rate and median plan time against the
  swept parameter, one line per planner, a ring where a planner first fails a run.

:func:`write_plots` writes those that apply. Every planner keeps one colour in all of
them (:func:`planner_colours`). Plots over a sweep's rows pool all its values, except
the sweep plot.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle
from matplotlib.ticker import FuncFormatter

from ..errors import InputError
from ..files import atomic_file
from .report import check_budget, planner_order, summarize
from .rows import BenchRow

PLAN_TIMES_FILE = "plan_time_distribution.png"
SUCCESS_FILE = "success_vs_budget.png"
SWEEP_FILE = "sweep.png"

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class PlotSettings:
    """Size of every benchmark plot: ``width_in`` x ``height_in`` inches at ``dpi``, so
    a PNG of ``round(width_in * dpi)`` x ``round(height_in * dpi)`` pixels."""

    width_in: float = 9.0
    height_in: float = 4.5
    dpi: int = 100

    def __post_init__(self) -> None:
        if not (self.width_in > 0 and self.height_in > 0 and self.dpi > 0):
            raise InputError(f"a plot needs a positive size and resolution, not {self.width_in} x "
                             f"{self.height_in} in at {self.dpi} dpi")

    def pixel_size(self) -> tuple[int, int]:
        """(width, height) in pixels of the PNGs, as Agg makes them."""
        return _figure(self).canvas.get_width_height(physical=True)


def planner_colours(planners: Sequence[str]) -> dict[str, RGBA]:
    """A distinct colour per planner label, in the given order (tab10, tab20 beyond ten)."""
    cmap = colormaps["tab10" if len(planners) <= 10 else "tab20"]
    colours = {}
    for i, p in enumerate(planners):
        r, g, b, a = cmap(i % cmap.N)
        colours[p] = (float(r), float(g), float(b), float(a))
    return colours


def _figure(settings: PlotSettings) -> Figure:
    fig = Figure(figsize=(settings.width_in, settings.height_in), dpi=settings.dpi, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, target: Path) -> Path:
    target = Path(target)
    with atomic_file(target) as tmp, open(tmp, "wb") as fh:
        fig.savefig(fh, format="png", dpi=fig.dpi)
    return target


def _ms_label(ms: float) -> str:
    return f"{ms:.0f}" if ms >= 10 else f"{ms:.1f}" if ms >= 1 else f"{ms:.2f}"


def _log_ms(ax: Axes, axis: str) -> None:
    """Make ``axis`` (``"x"`` or ``"y"``) of ``ax`` logarithmic with ticks that read as
    plain ms numbers; call once the axis limits are final. Minor ticks are labelled
    when the axis spans little more than a decade (all of them) or 2.5 decades (2s
    and 5s), so a narrow range still has numbers on it."""
    target = ax.xaxis if axis == "x" else ax.yaxis
    (ax.set_xscale if axis == "x" else ax.set_yscale)("log")
    lo, hi = sorted(ax.get_xlim() if axis == "x" else ax.get_ylim())
    decades = math.log10(hi / lo) if lo > 0 else math.inf

    def minor(value: float, _pos: int | None) -> str:
        if value <= 0 or decades > 2.5:
            return ""
        mantissa = round(value / 10 ** math.floor(math.log10(value)), 6)
        return f"{value:g}" if decades <= 1.2 or mantissa in (2, 5) else ""

    target.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
    target.set_minor_formatter(FuncFormatter(minor))


def _solved_ms(rows: Sequence[BenchRow]) -> np.ndarray:
    """Sorted plan times (ms, shape (k,)) of the successful rows."""
    return np.sort(np.asarray([r.plan_seconds * 1e3 for r in rows if r.success], dtype=float))


def _pooled(rows: Sequence[BenchRow]) -> str:
    return " (all sweep values pooled)" if any(r.sweep_name for r in rows) else ""


def plot_plan_times(rows: Sequence[BenchRow], budget: float, target: Path, title: str,
                    settings: PlotSettings | None = None) -> Path:
    """Write ``plan_time_distribution.png`` to ``target``: per planner (one row each,
    labelled with solved n/N), its solved runs' plan times in ms on a log axis, a box
    from the 25th to the 75th percentile with whiskers from p10 to p90, the median as a
    thick labelled tick; a dashed line at the ``budget`` (s). ``title`` names the
    problem and the seeds. Returns ``target``."""
    budget_ms = check_budget(budget) * 1e3
    planners = planner_order(rows)
    colours = planner_colours(planners)
    fig = _figure(settings or PlotSettings())
    ax = fig.add_subplot()
    every = _solved_ms(rows)
    every = every[every > 0]
    lo = every[0] / 1.6 if every.size else budget_ms / 1e3
    hi = max(budget_ms, every[-1] if every.size else 0.0) * 1.6
    labels = []
    for i, p in enumerate(planners):
        y = len(planners) - 1 - i
        runs = [r for r in rows if r.planner == p]
        times = np.maximum(_solved_ms(runs), lo)
        labels.append(f"{p}\n{times.size}/{len(runs)} solved")
        if times.size == 0:
            ax.text(lo * 1.2, y, "no run solved", va="center", fontsize=9, color=colours[p])
            continue
        p10, p25, p50, p75, p90 = np.percentile(times, [10, 25, 50, 75, 90])
        ax.hlines(y, p10, p90, color=colours[p], linewidth=1.5, zorder=2)
        ax.add_patch(Rectangle((p25, y - 0.18), p75 - p25, 0.36, facecolor=(*colours[p][:3], 0.25),
                               edgecolor=colours[p], zorder=2))
        ax.vlines(p50, y - 0.26, y + 0.26, color=colours[p], linewidth=3.5, zorder=4)
        ax.annotate(f"median {_ms_label(p50)} ms", (p50, y + 0.28), ha="center", va="bottom", fontsize=8)
        offsets = ((np.arange(times.size) * 0.6180339887) % 1.0 - 0.5) * 0.3
        ax.scatter(times, y + offsets, s=12, color=colours[p], alpha=0.75, edgecolors="none", zorder=3)
    ax.axvline(budget_ms, color="0.4", linestyle="--", linewidth=1)
    ax.annotate(f"budget {budget:g} s", (budget_ms, len(planners) - 0.45), ha="right", va="top", fontsize=8,
                color="0.3", xytext=(-3, 0), textcoords="offset points")
    ax.set_xlim(lo, hi)
    _log_ms(ax, "x")
    ax.set_ylim(-0.6, len(planners) - 0.4)
    ax.set_yticks(range(len(planners)), labels[::-1])
    ax.set_xlabel("plan time of solved runs (ms, log scale)")
    ax.grid(axis="x", which="major", alpha=0.3)
    ax.set_title(f"{title}: plan time per planner{_pooled(rows)}")
    return _save(fig, target)


def success_curve(runs: Sequence[BenchRow], budget: float, start: float) -> tuple[np.ndarray, np.ndarray]:
    """The step curve of :func:`plot_success_vs_budget` for one planner's ``runs``:
    times t (s, shape (k + 2,)) from ``start`` through each solved run's plan time to
    ``budget``, and the fraction of ``runs`` that succeeded with a plan time of at most
    t (shape (k + 2,), held until the next time). Plan times below ``start`` are put at
    ``start``; successes after the budget never count; failed runs count in the
    denominator only."""
    times = np.sort([r.plan_seconds for r in runs if r.success and r.plan_seconds <= budget])
    times = np.maximum(times, start)
    xs = np.concatenate([[start], times, [budget]])
    ys = np.concatenate([[0.0], np.arange(1, times.size + 1), [times.size]]) / max(len(runs), 1)
    return xs, ys


def plot_success_vs_budget(rows: Sequence[BenchRow], budget: float, target: Path, title: str,
                           settings: PlotSettings | None = None) -> Path:
    """Write ``success_vs_budget.png`` to ``target``: per planner, the fraction of its
    runs that succeeded with a plan time of at most t, a step line for t (ms, log axis)
    up to the ``budget`` (s). ``title`` names the problem and the seeds. Returns
    ``target``."""
    budget_ms = check_budget(budget) * 1e3
    planners = planner_order(rows)
    colours = planner_colours(planners)
    fig = _figure(settings or PlotSettings())
    ax = fig.add_subplot()
    within = _solved_ms(rows)
    within = within[(within > 0) & (within <= budget_ms)]
    lo = min(within[0] / 1.6, budget_ms / 10) if within.size else budget_ms / 1e3
    for p in planners:
        runs = [r for r in rows if r.planner == p]
        xs, ys = success_curve(runs, budget, lo / 1e3)
        ax.step(xs * 1e3, ys, where="post", color=colours[p], linewidth=1.8,
                label=f"{p} ({round(ys[-1] * len(runs))}/{len(runs)} within {budget:g} s)")
    ax.set_xlim(lo, budget_ms)
    _log_ms(ax, "x")
    ax.set_ylim(0.0, 1.03)
    ax.set_xlabel("planning time t (ms, log scale)")
    ax.set_ylabel("fraction of runs solved within t")
    ax.grid(which="major", alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(f"{title}: runs solved within t{_pooled(rows)}")
    return _save(fig, target)


def _sweep_positions(values: Sequence[str]) -> tuple[np.ndarray, bool]:
    """x positions (shape (n,)) of the sweep values: the numbers, or 0..n-1 (False)."""
    try:
        return np.asarray([float(v) for v in values]), True
    except ValueError:
        return np.arange(len(values), dtype=float), False


def plot_sweep(rows: Sequence[BenchRow], budget: float, target: Path, title: str,
               settings: PlotSettings | None = None) -> Path:
    """Write ``sweep.png`` to ``target``: left, each planner's success rate against the
    swept parameter; right, its median plan time of solved runs (ms, log axis). A ring
    and a dotted line mark the first value at which a planner left a run unsolved
    within the ``budget`` (s). Raises :class:`InputError` when the rows are no sweep."""
    summary = summarize(rows, budget)
    sweep = summary["sweep"]
    if sweep is None:
        raise InputError("the runs sweep no parameter, so there is no sweep to plot")
    name, values, planners = sweep["name"], sweep["values"], summary["planners"]
    colours = planner_colours(planners)
    xs, numeric = _sweep_positions(values)
    where = dict(zip(values, xs, strict=True))
    fig = _figure(settings or PlotSettings())
    rate_ax, time_ax = fig.subplots(1, 2, sharex=True)
    timed = False
    for p in planners:
        groups: list[dict[str, Any]] = [g for g in summary["groups"] if g["planner"] == p]
        x = np.asarray([where[g["sweep_value"]] for g in groups])
        rate = np.asarray([g["success_rate"] for g in groups])
        median = np.asarray([np.nan if g["figures"]["plan_seconds"]["median"] is None
                             else g["figures"]["plan_seconds"]["median"] * 1e3 for g in groups])
        rate_ax.plot(x, rate, marker="o", color=colours[p], label=p)
        if np.isfinite(median).any():
            time_ax.plot(x, median, marker="o", color=colours[p], label=p)
            timed = True
        misses = [i for i, g in enumerate(groups) if g["solved_within_budget"] < g["runs"]]
        if misses:
            first = misses[0]
            rate_ax.plot([x[first]], [rate[first]], marker="o", markersize=14, markerfacecolor="none",
                         markeredgewidth=2, color=colours[p], linestyle="none")
            for ax in (rate_ax, time_ax):
                ax.axvline(x[first], color=colours[p], linestyle=":", linewidth=1.2, alpha=0.8)
    ring = Line2D([], [], marker="o", markersize=11, markerfacecolor="none", color="0.4", linestyle=":",
                  label="first value with a run unsolved")
    rate_ax.legend(handles=[*rate_ax.get_legend_handles_labels()[0], ring], fontsize=8, loc="lower left")
    rate_ax.set_ylim(-0.03, 1.05)
    rate_ax.set_ylabel("success rate (fraction of runs)")
    rate_ax.set_title("success rate")
    if timed:
        _log_ms(time_ax, "y")
    else:
        time_ax.text(0.5, 0.5, "no run solved", transform=time_ax.transAxes, ha="center", va="center")
    time_ax.set_ylabel("median plan time of solved runs (ms, log scale)")
    time_ax.set_title("median plan time")
    for ax in (rate_ax, time_ax):
        ax.set_xlabel(name)
        ax.grid(alpha=0.3)
        if not numeric:
            ax.set_xticks(xs, values)
    fig.suptitle(f"{title}: {name} sweep (budget {budget:g} s per run)")
    return _save(fig, target)


def write_plots(rows: Sequence[BenchRow], folder: Path, budget: float, title: str,
                settings: PlotSettings | None = None) -> list[Path]:
    """Write :data:`PLAN_TIMES_FILE`, :data:`SUCCESS_FILE` and, when the rows are a
    sweep, :data:`SWEEP_FILE` into ``folder`` (created if missing); returns their paths."""
    folder = Path(folder)
    settings = settings or PlotSettings()
    paths = [plot_plan_times(rows, budget, folder / PLAN_TIMES_FILE, title, settings),
             plot_success_vs_budget(rows, budget, folder / SUCCESS_FILE, title, settings)]
    if any(r.sweep_name for r in rows):
        paths.append(plot_sweep(rows, budget, folder / SWEEP_FILE, title, settings))
    return paths


__all__ = ["PLAN_TIMES_FILE", "SUCCESS_FILE", "SWEEP_FILE", "PlotSettings", "planner_colours", "plot_plan_times",
           "plot_success_vs_budget", "plot_sweep", "success_curve", "write_plots"]
