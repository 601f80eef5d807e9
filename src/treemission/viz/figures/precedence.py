"""Figure ``precedence.png``: the order a disassembly came apart in, and which part must
leave before which.

The parts stand left to right in the order they came out (a part that did not come out
last, in red). An arrow from A to B says A must leave before B: a solid arrow where B's
search failed while A was in place and ran into A, a dashed one where A blocks every
straight line out of B that the fixed parts leave open. Under each part: its step, the
time its removal took to plan, and the straight lines out of it when its turn came.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from matplotlib.figure import Figure
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

from .canvas import new_figure
from .settings import FigureSettings

FILENAME = "precedence.png"
OUT = (0.25, 0.55, 0.85)
STUCK = (0.85, 0.25, 0.2)
FONT = 10.0


@dataclass(frozen=True)
class PartNode:
    """One part of the figure: its name, its step (1-based; None when it did not come
    out), the seconds its removal's planning took, and a note (e.g. its straight lines)."""

    name: str
    step: int | None
    seconds: float | None
    note: str = ""


def precedence_figure(nodes: Sequence[PartNode], edges: Sequence[tuple[str, str, str]], title: str,
                      settings: FigureSettings) -> Figure:
    """The figure of ``nodes`` (in the order they came out, stuck ones last) and
    ``edges`` (before, after, ``"attempt"`` or ``"blocking"``)."""
    n = max(1, len(nodes))
    fig = new_figure((max(2.4, 0.75 * n), 1.2), settings)
    ax = fig.add_axes((0.01, 0.02, 0.98, 0.84))
    ax.set_xlim(-0.6, n - 0.4)
    ax.set_ylim(-1.25, 1.6)
    ax.axis("off")
    where = {node.name: i for i, node in enumerate(nodes)}
    for i, node in enumerate(nodes):
        colour = OUT if node.step is not None else STUCK
        ax.add_patch(FancyBboxPatch((i - 0.38, -0.22), 0.76, 0.44, boxstyle="round,pad=0.02,rounding_size=0.08",
                                    facecolor=(*colour, 0.18), edgecolor=colour, linewidth=1.5))
        ax.text(i, 0.0, node.name, ha="center", va="center", fontsize=FONT, weight="bold")
        lines = [f"step {node.step}" if node.step is not None else "did not come out"]
        if node.seconds is not None:
            lines.append(f"planned in {node.seconds:.2f} s")
        if node.note:
            lines.append(node.note)
        ax.text(i, -0.32, "\n".join(lines), ha="center", va="top", fontsize=FONT * 0.8,
                color=(0.2, 0.2, 0.2))
    for k, (before, after, why) in enumerate(edges):
        if before not in where or after not in where:
            continue
        a, b = where[before], where[after]
        bend = (0.3 + 0.08 * (k % 3)) / max(1.0, abs(b - a)) ** 0.5
        rad = -bend if a < b else bend
        arrow = FancyArrowPatch((a, 0.24), (b, 0.24), connectionstyle=f"arc3,rad={rad}", arrowstyle="-|>",
                                mutation_scale=12, linewidth=1.3, color=(0.15, 0.15, 0.15),
                                linestyle="-" if why == "attempt" else "--")
        ax.add_patch(arrow)
    fig.suptitle(title, fontsize=FONT * 1.05)
    fig.text(0.99, 0.01, "arrow A -> B: A must leave before B (solid: B's search ran into A; dashed: A blocks every "
             "straight line out of B)", ha="right", va="bottom", fontsize=FONT * 0.7,
             color=(0.35, 0.35, 0.35))
    return fig


__all__ = ["FILENAME", "PartNode", "precedence_figure"]
