"""What a benchmark measured, for people: the rows as CSV (:func:`write_csv`,
:func:`read_csv`), a JSON-ready summary per planner and sweep value (:func:`summarize`),
and fixed-width tables of that summary (:func:`table`, :func:`sweep_table`). The plots
are in :mod:`treemission.bench.plots`.

Rows and summary keep times in s, lengths in mm and turns in degrees (the summary's
``units`` block names each key's unit); the tables print times in ms. Every figure is
taken over a group's successful runs only, so a planner that solves fewer runs has its
medians over the runs it could solve: the tables print solved n/N next to them.

Planners are reported in the order their rows first appear (the bench runs them seed by
seed in its planner order: treemission's own first); the first is the reference, whose
medians the ratios divide by each other planner's.
"""

from __future__ import annotations

import csv
import math
from collections import Counter
from collections.abc import Sequence
from numbers import Real
from pathlib import Path
from types import MappingProxyType
from typing import Any, get_type_hints

import numpy as np

from ..errors import InputError
from ..files import atomic_file, shown
from ..limits import MAX_BUDGET_S
from .rows import BenchRow, figure_names

SUMMARY_FORMAT = "treemission.bench-summary/2"

FIGURES: tuple[str, ...] = (
    "plan_seconds", "smooth_seconds", "pose_checks", "motion_checks", "fcl_queries", "raw_length_mm",
    "smoothed_length_mm", "smoothed_travel_mm", "smoothed_turn_deg", "smoothed_waypoints", "min_clearance_mm",
    "verify_seconds")
"""The row fields :func:`summarize` gives median, p10, p90 and max of (successful runs),
before the planners' own figures."""

UNITS = MappingProxyType({
    "plan_seconds": "s", "smooth_seconds": "s", "verify_seconds": "s", "pose_checks": "count",
    "motion_checks": "count", "fcl_queries": "count", "start_tree_nodes": "count", "goal_tree_nodes": "count",
    "smoothed_waypoints": "count", "raw_length_mm": "mm (planner metric)", "*_seconds": "s",
    "*_mm": "mm (planner metric)", "planner figures": "as the planner reports them (counts unless named *_seconds "
    "or *_mm)",
    "smoothed_length_mm": "mm (planner metric)", "smoothed_travel_mm": "mm (travel of the reference point)",
    "smoothed_turn_deg": "deg (rotation)", "min_clearance_mm": "mm", "budget_s": "s",
    "success_rate": "fraction of runs", "*_ratio": "ours / theirs (of medians)", "*_median_s": "s",
    "metric_mm": "mm (planner metric)", "travel_mm": "mm", "turn_deg": "deg"})
"""Unit of each summary key (copied into every summary)."""


# --- CSV ----------------------------------------------------------------------------------

def _cell(value: object) -> str:
    """A CSV cell: NaN is empty, booleans ``true``/``false``, floats exact (repr)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return str(value)


def write_csv(rows: Sequence[BenchRow], target: Path) -> Path:
    """Write ``rows`` to ``target`` as CSV, atomically: header :meth:`BenchRow.columns`
    then one column per planner figure found in any row (:func:`figure_names`), one line
    per run. NaN and a figure a row does not have are empty cells, booleans are
    ``true``/``false``, floats are written exactly. Returns ``target``."""
    target = Path(target)
    extra = figure_names(list(rows))
    with atomic_file(target) as tmp, open(tmp, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow([*BenchRow.columns(), *extra])
        for row in rows:
            values = row.to_dict()
            writer.writerow([_cell(values[name]) for name in BenchRow.columns()]
                            + [_cell(row.figures[name]) if name in row.figures else "" for name in extra])
    return target


def _parse(kind: type, text: str) -> object:
    if kind is bool:
        if text not in ("true", "false"):
            raise ValueError(f"{text!r} is not true or false")
        return text == "true"
    if kind is float:
        return math.nan if text == "" else float(text)
    return int(text) if kind is int else text


def _figure(text: str) -> float:
    """A figure cell: a whole number as int, else a float."""
    try:
        return int(text)
    except ValueError:
        return float(text)


def read_csv(source: Path) -> list[BenchRow]:
    """The rows of a CSV file :func:`write_csv` wrote. Raises :class:`InputError` when
    the file cannot be read, its header differs or a cell does not parse."""
    source = Path(source)
    kinds = get_type_hints(BenchRow)
    columns = BenchRow.columns()
    try:
        with open(source, newline="", encoding="utf-8") as fh:
            lines = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(f"cannot read the benchmark rows {shown(source)}: {exc}") from None
    header = tuple(lines[0]) if lines else ()
    extra = header[len(columns):]
    if header[:len(columns)] != columns or len(set(extra)) != len(extra) or set(extra) & set(columns) \
            or not all(extra):
        raise InputError(f"{shown(source)} is not a benchmark CSV: its header is not {','.join(columns)} followed "
                         "by the planners' figures")
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        if len(line) != len(header):
            raise InputError(f"{shown(source)} line {number}: {len(line)} cells, the header has {len(header)}")
        try:
            values = {name: _parse(kinds[name], text) for name, text in zip(columns, line, strict=False)}
            figures = {name: _figure(text) for name, text in zip(extra, line[len(columns):], strict=True) if text}
        except ValueError as exc:
            raise InputError(f"{shown(source)} line {number}: {exc}") from None
        rows.append(BenchRow(**values, figures=figures))  # type: ignore[arg-type]
    return rows


# --- summary ------------------------------------------------------------------------------

def planner_order(rows: Sequence[BenchRow]) -> list[str]:
    """Planner labels in order of first appearance; the first is the reference."""
    return list(dict.fromkeys(r.planner for r in rows))


def sweep_values(rows: Sequence[BenchRow]) -> list[str]:
    """The sweep values of ``rows`` in the order they were run (the order the sweep
    gave them, usually from easy to hard, which is how "stops being solvable" reads);
    ``[""]`` when there is no sweep."""
    return list(dict.fromkeys(r.sweep_value for r in rows))


def _sweep_name(rows: Sequence[BenchRow]) -> str:
    names = sorted({r.sweep_name for r in rows})
    if len(names) > 1:
        raise InputError("the runs mix " + (" and ".join(repr(n) if n else "runs outside any sweep" for n in names))
                         + "; summarize one sweep at a time")
    return names[0] if names else ""


def _number(value: float) -> float | None:
    """A float for JSON: None for NaN or infinity."""
    return float(value) if math.isfinite(value) else None


def figure_stats(values: Sequence[float]) -> dict[str, float | int | None]:
    """``n`` (finite values), ``median``, ``p10``, ``p90`` (linear interpolation) and
    ``max`` of ``values``, ignoring NaN; None for each when no value is finite."""
    finite = np.asarray([v for v in values if math.isfinite(v)], dtype=float)
    if finite.size == 0:
        return {"n": 0, "median": None, "p10": None, "p90": None, "max": None}
    p10, median, p90 = np.percentile(finite, [10, 50, 90])
    return {"n": int(finite.size), "median": float(median), "p10": float(p10), "p90": float(p90),
            "max": float(finite.max())}


def _group(planner: str, value: str | None, runs: Sequence[BenchRow], budget: float,
           names: Sequence[str]) -> dict[str, Any]:
    ok = [r for r in runs if r.success]
    return {
        "planner": planner,
        "sweep_value": value,
        "runs": len(runs),
        "seeds": sorted({r.seed for r in runs}),
        "successes": len(ok),
        "success_rate": len(ok) / len(runs),
        "solved_within_budget": sum(r.plan_seconds <= budget for r in ok),
        "certified": sum(r.certified for r in runs),
        "verified_runs": sum(r.verdict != "" for r in runs),
        "verdicts": dict(Counter(r.verdict for r in runs if r.verdict)),
        "errors": dict(Counter(r.error for r in runs if r.error)),
        "figures": {name: figure_stats([r.figure(name) for r in ok]) for name in names},
    }


def _median(group: dict[str, Any], name: str) -> float | None:
    value = group["figures"][name]["median"]
    return None if value is None else float(value)


def _ratio(ours: float | None, theirs: float | None) -> float | None:
    return None if ours is None or theirs is None or theirs == 0 else ours / theirs


def _lengths(group: dict[str, Any]) -> dict[str, float | None]:
    return {"metric_mm": _median(group, "smoothed_length_mm"), "travel_mm": _median(group, "smoothed_travel_mm"),
            "turn_deg": _median(group, "smoothed_turn_deg")}


def _ratios(ours: dict[str, Any], theirs: dict[str, Any]) -> dict[str, Any]:
    plan = (_median(ours, "plan_seconds"), _median(theirs, "plan_seconds"))
    smooth = (_median(ours, "smooth_seconds"), _median(theirs, "smooth_seconds"))
    return {
        "ours": ours["planner"], "theirs": theirs["planner"], "sweep_value": ours["sweep_value"],
        "ours_successes": ours["successes"], "ours_runs": ours["runs"],
        "theirs_successes": theirs["successes"], "theirs_runs": theirs["runs"],
        "plan_time_ratio": _ratio(*plan), "ours_plan_median_s": plan[0], "theirs_plan_median_s": plan[1],
        "smooth_time_ratio": _ratio(*smooth), "ours_smooth_median_s": smooth[0], "theirs_smooth_median_s": smooth[1],
        "smoothed_length": {"ours": _lengths(ours), "theirs": _lengths(theirs)},
    }


def check_budget(budget: float) -> float:
    """``budget`` (s) as a float; :class:`InputError` unless it is a positive number of
    at most :data:`~treemission.limits.MAX_BUDGET_S`."""
    value = float(budget) if isinstance(budget, Real) and not isinstance(budget, bool) else math.nan
    if not (math.isfinite(value) and 0 < value <= MAX_BUDGET_S):
        raise InputError(f"the time budget must be a positive number of seconds, at most {MAX_BUDGET_S:g}, "
                         f"not {budget!r}")
    return value


def summarize(rows: Sequence[BenchRow], budget: float) -> dict[str, Any]:
    """A JSON-ready summary of ``rows`` (format :data:`SUMMARY_FORMAT`; no NaN, missing
    figures are None) for runs that had ``budget`` s of planning time each.

    ``groups``: one per planner (and sweep value, when the rows are a sweep), planners
    in :func:`planner_order`, values in :func:`sweep_values`: runs, seeds, successes,
    success_rate, solved_within_budget (successes whose plan_seconds <= budget),
    certified (verdict "verified"), verified_runs, verdicts and errors (counts), and
    ``figures``: for each of :data:`FIGURES` and then each planner figure found in any
    row (``planner_figures``), n/median/p10/p90/max over the successful runs (NaN
    values, such as clearances of unverified runs, and figures a run does not have, left
    out). ``reference``: the first planner. ``ratios``: per sweep value, for each other
    planner, the reference's ("ours") over theirs of the median plan and smoothing
    times, and both medians of the smoothed lengths (metric mm, travel mm, turn deg); a
    ratio is None when either side solved nothing. Raises :class:`InputError` for a
    budget that is not a positive number of seconds, or rows that mix several sweeps.
    """
    budget = check_budget(budget)
    name = _sweep_name(rows)
    planners = planner_order(rows)
    reference = planners[0] if planners else None
    values = sweep_values(rows)
    extra = figure_names(list(rows))
    groups: list[dict[str, Any]] = []
    ratios: list[dict[str, Any]] = []
    for value in values:
        here = {p: [r for r in rows if r.planner == p and r.sweep_value == value] for p in planners}
        made = {p: _group(p, value if name else None, runs, budget, (*FIGURES, *extra))
                for p, runs in here.items() if runs}
        groups.extend(made.values())
        if reference in made:
            ratios.extend(_ratios(made[reference], g) for p, g in made.items() if p != reference)
    return {"format": SUMMARY_FORMAT, "budget_s": budget, "units": dict(UNITS),
            "sweep": {"name": name, "values": values} if name else None,
            "planners": planners, "reference": reference, "planner_figures": extra, "groups": groups,
            "ratios": ratios}


# --- tables -------------------------------------------------------------------------------

def _ms(seconds: float | None) -> str:
    """Seconds as ms text: three significant digits or so; ``-`` for None."""
    if seconds is None:
        return "-"
    ms = seconds * 1e3
    return f"{ms:.0f}" if abs(ms) >= 10 else f"{ms:.1f}" if abs(ms) >= 1 else f"{ms:.2f}"


def _ms_unit(seconds: float | None) -> str:
    """``61 ms``, or ``-`` for None."""
    return "-" if seconds is None else f"{_ms(seconds)} ms"


def _plain(value: float | None, digits: int = 0) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _length_text(lengths: dict[str, float | None]) -> str:
    if lengths["metric_mm"] is None:
        return "-"
    return (f"{_plain(lengths['metric_mm'])} mm ({_plain(lengths['travel_mm'])} mm travel, "
            f"{_plain(lengths['turn_deg'])} deg turn)")


def _fixed_width(header: Sequence[str], lines: Sequence[Sequence[str]], left: Sequence[int] = (0,)) -> list[str]:
    """Columns padded to their widest cell: those numbered in ``left`` left-aligned, the
    others right-aligned."""
    widths = [max(len(r[i]) for r in [header, *lines]) for i in range(len(header))]

    def one(cells: Sequence[str]) -> str:
        return "  ".join(c.ljust(w) if i in left else c.rjust(w)
                         for i, (c, w) in enumerate(zip(cells, widths, strict=True))).rstrip()

    return [one(header), *(one(cells) for cells in lines)]


def _ratio_text(value: float | None) -> str:
    if value is None:
        return "n/a"
    return f"{value:.2f}" if 0.01 <= abs(value) < 100 else f"{value:.3g}"


def ratio_lines(summary: dict[str, Any]) -> list[str]:
    """One line each for plan time, smoothing time and smoothed length, per planner
    other than the reference."""
    lines = []
    sweep = summary["sweep"]
    for r in summary["ratios"]:
        where = f"{sweep['name']} {r['sweep_value']}: " if sweep else ""
        pair = f"{r['ours']} / {r['theirs']}"
        solved = (f"solved {r['ours_successes']}/{r['ours_runs']} vs "
                  f"{r['theirs_successes']}/{r['theirs_runs']}")
        lines.append(f"{where}plan time: {pair} = {_ratio_text(r['plan_time_ratio'])} (median "
                     f"{_ms_unit(r['ours_plan_median_s'])} vs {_ms_unit(r['theirs_plan_median_s'])}; {solved})")
        lines.append(f"{where}smoothing time: {pair} = {_ratio_text(r['smooth_time_ratio'])} (median "
                     f"{_ms_unit(r['ours_smooth_median_s'])} vs {_ms_unit(r['theirs_smooth_median_s'])})")
        lengths = r["smoothed_length"]
        lines.append(f"{where}smoothed length (median): {r['ours']} {_length_text(lengths['ours'])} vs "
                     f"{r['theirs']} {_length_text(lengths['theirs'])}")
    return lines


def table(summary: dict[str, Any]) -> str:
    """The summary as a fixed-width table, one line per planner (and sweep value): solved
    n/N, certified n/N (``-`` when no run was verified), plan time median/p10/p90/max
    and smoothing median in ms, median FCL queries while planning, median smoothed
    length; then the ratio lines of :func:`ratio_lines`."""
    sweep = summary["sweep"]
    header = [*([sweep["name"]] if sweep else []), "planner", "solved", "certified", "plan ms median", "p10",
              "p90", "max", "smooth ms median", "FCL queries", "smoothed length (median)"]
    lines = []
    for g in summary["groups"]:
        plan = g["figures"]["plan_seconds"]
        fcl = g["figures"]["fcl_queries"]["median"]
        lines.append([*([g["sweep_value"]] if sweep else []), g["planner"], f"{g['successes']}/{g['runs']}",
                      f"{g['certified']}/{g['runs']}" if g["verified_runs"] else "-",
                      _ms(plan["median"]), _ms(plan["p10"]), _ms(plan["p90"]), _ms(plan["max"]),
                      _ms(_median(g, "smooth_seconds")), _plain(fcl), _length_text(_lengths(g))])
    head = (f"budget {summary['budget_s']:g} s per run; times, counts and lengths are over solved runs"
            + ("" if lines else "; no runs"))
    out = [head, *_fixed_width(header, lines, left=(0, 1, len(header) - 1) if sweep else (0, len(header) - 1))]
    ratios = ratio_lines(summary)
    return "\n".join([*out, *([""] if ratios else []), *ratios])


def _solvability(planner: str, name: str, budget: float, cells: list[tuple[str, dict[str, Any]]]) -> str:
    """The sentence of :func:`sweep_table` for one planner over its (value, group) cells."""
    every = [g["solved_within_budget"] == g["runs"] for _, g in cells]
    some = [g["solved_within_budget"] > 0 for _, g in cells]
    values = [v for v, _ in cells]

    def count(i: int) -> str:
        return f"{cells[i][1]['solved_within_budget']}/{cells[i][1]['runs']}"

    def again(flags: list[bool], start: int) -> list[str]:
        return [values[i] for i in range(start, len(cells)) if flags[i]]

    head = f"{planner}: "
    if not any(some):
        return head + f"no run solved within {budget:g} s at any {name} value."
    if all(every):
        span = values[0] if len(values) == 1 else f"{values[0]} to {values[-1]}"
        return head + f"every run solved within {budget:g} s at every {name} value ({span})."
    miss = every.index(False)
    if miss == 0:
        part = f"not every run solved within {budget:g} s even at {name} {values[0]} ({count(0)})"
    else:
        span = f"at {name} {values[0]}" if miss == 1 else f"from {name} {values[0]} through {values[miss - 1]}"
        part = (f"every run solved within {budget:g} s {span}; "
                f"first value with an unsolved run: {values[miss]} ({count(miss)} solved)")
    if back := again(every, miss + 1):
        part += f", though every run is solved again at {', '.join(back)}"
    if all(some):
        return head + part + "; at least one run solved at every value, so solvable throughout."
    gone = some.index(False)
    if gone == 0:
        part += f"; not solvable (no run solved) even at {values[0]} ({count(0)})"
    else:
        part += (f"; solvable (at least one run solved) through {values[gone - 1]}, stops being solvable at "
                 f"{values[gone]} ({count(gone)} solved)")
    if back := again(some, gone + 1):
        part += f", though some runs are solved again at {', '.join(back)}"
    return head + part + "."


def sweep_table(summary: dict[str, Any]) -> str:
    """Sweep value x planner: solved n/N, success rate and median plan time (ms) of each
    cell, then a sentence per planner: the values through which every run was solved
    within the budget, the first with an unsolved run, and where it stops being
    solvable (no run solved). "Solved" here means a success whose plan time is within
    the budget. Empty text when the summary is no sweep."""
    sweep = summary["sweep"]
    if not sweep:
        return ""
    name, budget, planners = sweep["name"], summary["budget_s"], summary["planners"]
    cell = {(g["planner"], g["sweep_value"]): g for g in summary["groups"]}
    lines = []
    for value in sweep["values"]:
        row = [value]
        for p in planners:
            g = cell.get((p, value))
            row.append("-" if g is None else f"{g['successes']}/{g['runs']} {g['success_rate']:4.0%} "
                       f"{_ms_unit(_median(g, 'plan_seconds')):>9}")
        lines.append(row)
    out = [f"{name} sweep: solved n/N, success rate, median plan time of solved runs (budget {budget:g} s)",
           *_fixed_width([name, *planners], lines)]
    over = sum(g["successes"] - g["solved_within_budget"] for g in summary["groups"])
    if over:
        runs = "run took" if over == 1 else "runs took"
        out.append(f"note: {over} successful {runs} longer than the {budget:g} s budget; the sentences below "
                   "count them as unsolved")
    out.append("")
    for p in planners:
        cells = [(v, cell[(p, v)]) for v in sweep["values"] if (p, v) in cell]
        out.append(_solvability(p, name, budget, cells))
    return "\n".join(out)


__all__ = ["FIGURES", "SUMMARY_FORMAT", "UNITS", "check_budget", "figure_stats", "planner_order",
           "ratio_lines", "read_csv", "summarize", "sweep_table", "sweep_values", "table", "write_csv"]
