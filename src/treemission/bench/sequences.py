"""The bench over disassembly sequences: seeds 1..N of a strategy (the problem's order,
``first``) against the random-order baseline (``random``), side by side in one run;
success rate, planning time in all and per step, attempts, and (optionally) whether
MuJoCo verified every step."""

from __future__ import annotations

import csv
import math
import statistics
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from ..files import atomic_file
from ..sim.replay import ReplaySettings
from ..workflow.sequence import DisassemblyProblem, SequenceSettings, plan_sequence
from ..workflow.teardown import verify_sequence

BASELINE = "random"


@dataclass(frozen=True)
class SequenceRow:
    """One sequence of the bench: its strategy and seed, whether every part came out,
    how many did, the planning's wall time in all and per step that came out (s), the
    attempts (and failed ones), the order, and MuJoCo's verdict on every step (None when
    not replayed)."""

    strategy: str
    seed: int
    success: bool
    parts_out: int
    parts: int
    seconds: float
    step_seconds: tuple[float, ...]
    attempts: int
    failed_attempts: int
    order: tuple[str, ...]
    verified: bool | None = None


def bench_sequences(dp: DisassemblyProblem, seeds: int, settings: SequenceSettings,
                    strategies: Sequence[str] = ("first", BASELINE), replay: ReplaySettings | None = None,
                    on_row: Callable[[SequenceRow], None] | None = None) -> list[SequenceRow]:
    """Plan ``dp``'s sequence for seeds 1..``seeds`` with each strategy, seed by seed
    (so load on the machine falls on both alike); with ``replay`` also replay every
    step."""
    rows = []
    for seed in range(1, seeds + 1):
        for strategy in strategies:
            result = plan_sequence(dp, seed, replace(settings, strategy=strategy), blocking=False)
            verified = None
            if replay is not None and result.steps:
                verified = all(r.verdict == "verified" for r in verify_sequence(dp, result.steps, replay))
            step_seconds = tuple(a.seconds for a in result.attempts if a.success)
            row = SequenceRow(strategy, seed, result.complete, len(result.steps), len(result.parts),
                              float(sum(a.seconds for a in result.attempts)), step_seconds, len(result.attempts),
                              sum(not a.success for a in result.attempts), result.order, verified)
            rows.append(row)
            if on_row is not None:
                on_row(row)
    return rows


def _median(values: Sequence[float]) -> float | None:
    return float(statistics.median(values)) if values else None


def summarize_sequences(rows: Sequence[SequenceRow]) -> dict[str, Any]:
    """Per strategy: runs, successes, median planning time in all and per step (s),
    median attempts, and the ratio of medians against the baseline."""
    out: dict[str, Any] = {}
    for strategy in dict.fromkeys(r.strategy for r in rows):
        mine = [r for r in rows if r.strategy == strategy]
        done = [r for r in mine if r.success]
        out[strategy] = {
            "runs": len(mine), "complete": len(done),
            "median_seconds": _median([r.seconds for r in done]),
            "median_step_seconds": _median([s for r in done for s in r.step_seconds]),
            "median_attempts": _median([float(r.attempts) for r in mine]),
            "verified": sum(bool(r.verified) for r in mine) if any(r.verified is not None for r in mine) else None,
            "orders": sorted({" -> ".join(r.order) for r in done}),
        }
    base = out.get(BASELINE, {}).get("median_seconds")
    for summary in out.values():
        mine = summary["median_seconds"]
        summary["ratio_to_baseline"] = mine / base if mine is not None and base else None
    return out


def sequence_table(summary: dict[str, Any]) -> str:
    """The summary as a text table, a strategy per line."""
    def show(v: float | None, unit: str = " s") -> str:
        return "-" if v is None or not math.isfinite(v) else f"{v:.2f}{unit}"

    lines = [f"{'strategy':<10} {'complete':>9} {'median all':>11} {'median step':>12} {'attempts':>9} "
             f"{'vs random':>10} {'verified':>9}"]
    for strategy, s in summary.items():
        verified = "-" if s["verified"] is None else f"{s['verified']}/{s['runs']}"
        ratio = "-" if s["ratio_to_baseline"] is None else f"x{s['ratio_to_baseline']:.2f}"
        lines.append(f"{strategy:<10} {s['complete']:>4}/{s['runs']:<4} {show(s['median_seconds']):>11} "
                     f"{show(s['median_step_seconds']):>12} {show(s['median_attempts'], ''):>9} {ratio:>10} "
                     f"{verified:>9}")
    return "\n".join(lines)


def write_sequence_rows(rows: Sequence[SequenceRow], target: Path) -> Path:
    """``rows`` as CSV (one line per sequence) to ``target``, atomically."""
    with atomic_file(target) as tmp, open(tmp, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        names = list(asdict(rows[0]).keys()) if rows else [f for f in SequenceRow.__dataclass_fields__]
        writer.writerow(names)
        for row in rows:
            values = asdict(row)
            writer.writerow([" -> ".join(v) if k == "order" else ";".join(f"{x:.4f}" for x in v)
                             if k == "step_seconds" else v for k, v in values.items()])
    return target


__all__ = ["BASELINE", "SequenceRow", "bench_sequences", "sequence_table", "summarize_sequences",
           "write_sequence_rows"]
