"""Figure ``clearance.png``: the clearance along the path, as MuJoCo's replay measured it.

The clearance of a frame is the smallest signed distance between a collision geom of the
moving part and any other collision geom (``verification.json``, per frame). The replay
searches only up to its cutoff: frames with nothing nearer are drawn at the cutoff in a
hatched band that says so, never as a measured value. The planner's kept margin (its
collision check's fine margin: every path it accepts keeps at least that much from
every obstacle, at the planning meshes) is a band at the bottom; the tightest frame is
annotated with its value and the two parts (and geoms) it is measured between.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch
from numpy.typing import NDArray

from ...errors import InputError
from ...spaces import MotionSpace
from ...spaces.base import Array
from .arc import metric_axis, metric_fraction
from .canvas import new_figure
from .settings import FigureSettings

if TYPE_CHECKING:
    from ...sim.replay import VerificationReport

FILENAME = "clearance.png"
PANELS = (2.4, 1.1)
"""Figure size (width, height) in panels."""
CURVE = (0.1, 0.3, 0.75)
MARGIN = (0.9, 0.2, 0.15)
CAPPED = (0.55, 0.55, 0.6)


@dataclass(frozen=True)
class ClearanceData:
    """Per frame of a MuJoCo replay (arrays (n,)): cumulative ``travel_mm`` and
    ``turn_rad``, ``clearance_mm`` (the cutoff where ``capped``), ``nearest`` (index into
    ``pairs``/``parts``, -1 where capped); the replay's ``cutoff_mm``, ``resolution_mm``
    and ``decomposition_error_mm``, and its ``verdict``."""

    travel_mm: Array
    turn_rad: Array
    clearance_mm: Array
    capped: NDArray[np.bool_]
    nearest: NDArray[np.int64]
    pairs: tuple[tuple[str, str], ...]
    parts: tuple[tuple[str, str], ...]
    cutoff_mm: float
    resolution_mm: float
    decomposition_error_mm: float = 0.0
    verdict: str = ""

    @classmethod
    def from_json(cls, doc: Mapping[str, Any]) -> ClearanceData:
        """The data of a ``verification.json`` document (format 2, with ``per_frame``);
        :class:`InputError` when it has none."""
        frames = doc.get("per_frame")
        if not isinstance(frames, Mapping) or "clearance_mm" not in frames:
            raise InputError("the verification report has no per-frame clearances; verify the path again")
        pairs = tuple((str(p[0]), str(p[1])) for p in doc.get("nearest_pairs", []))
        parts = tuple((str(p[0]), str(p[1])) for p in doc.get("nearest_pair_parts", pairs))
        nearest = np.array([-1 if k is None else int(k) for k in frames["nearest_pair"]], dtype=np.int64)
        return cls(travel_mm=np.asarray(frames["travel_mm"], dtype=np.float64),
                   turn_rad=np.radians(np.asarray(frames["turn_deg"], dtype=np.float64)),
                   clearance_mm=np.asarray(frames["clearance_mm"], dtype=np.float64),
                   capped=np.asarray(frames["clearance_capped"], dtype=bool), nearest=nearest,
                   pairs=pairs, parts=parts,
                   cutoff_mm=float(doc["clearance_cutoff_mm"]), resolution_mm=float(doc["resolution_mm"]),
                   decomposition_error_mm=float(doc.get("decomposition_error_mm", 0.0)),
                   verdict=str(doc.get("verdict", "")))

    @classmethod
    def of(cls, report: VerificationReport) -> ClearanceData:
        """The data of a replay's report, as it is in memory."""
        return cls(travel_mm=np.asarray(report.travel, dtype=np.float64),
                   turn_rad=np.asarray(report.turn, dtype=np.float64),
                   clearance_mm=np.asarray(report.clearance_profile, dtype=np.float64),
                   capped=np.asarray(report.clearance_capped, dtype=bool),
                   nearest=np.asarray(report.nearest, dtype=np.int64), pairs=report.nearest_pairs,
                   parts=report.nearest_parts, cutoff_mm=report.settings.clearance_cutoff,
                   resolution_mm=report.settings.resolution, decomposition_error_mm=report.decomposition_error,
                   verdict=report.verdict)

    @property
    def tightest(self) -> int | None:
        """The frame of the smallest clearance that was measured (not capped), or None."""
        measured = np.flatnonzero(~self.capped)
        if measured.size == 0:
            return None
        return int(measured[np.argmin(self.clearance_mm[measured])])


def _annotate(ax: Any, x: float, data: ClearanceData, k: int, top: float) -> None:
    pair = int(data.nearest[k])
    parts = data.parts[pair] if 0 <= pair < len(data.parts) else ("?", "?")
    geoms = data.pairs[pair] if 0 <= pair < len(data.pairs) else ("?", "?")
    value = float(data.clearance_mm[k])
    text = (f"tightest: {value:.2f} mm at frame {k}\n{parts[0]} \N{LEFT RIGHT ARROW} {parts[1]}\n"
            f"({geoms[0]} / {geoms[1]})")
    ax.annotate(text, xy=(x, value), xytext=(min(max(x, 0.22), 0.78), 0.62 * top),
                ha="center", fontsize=8, arrowprops={"arrowstyle": "->", "lw": 0.9},
                bbox={"boxstyle": "round", "fc": "white", "ec": "0.6"})


def clearance_figure(data: ClearanceData, space: MotionSpace, margin_mm: float | None, title: str,
                     settings: FigureSettings) -> Figure:
    """Clearance (mm) against the fraction of the path (:mod:`.arc`), with the planner's
    kept margin ``margin_mm`` (None: not known) as a band, capped frames shown as such and
    the tightest frame annotated."""
    if data.clearance_mm.size == 0:
        raise InputError("the verification report has no frames")
    w_rot = space.settings.w_rot
    x = metric_fraction(data.travel_mm, data.turn_rad, w_rot)
    fig = new_figure(PANELS, settings)
    ax = fig.add_axes((0.07, 0.25, 0.9, 0.62))
    cutoff = data.cutoff_mm
    top = cutoff * 1.12
    shown = np.where(data.capped, np.nan, data.clearance_mm)
    ax.plot(x, shown, color=CURVE, lw=1.4, label="clearance (MuJoCo replay)")
    capped = np.where(data.capped, cutoff, np.nan)
    ax.plot(x, capped, color=CAPPED, lw=1.4, ls=(0, (2, 1.5)))
    ax.axhspan(cutoff, top, facecolor=(0.93, 0.93, 0.95), hatch="//", edgecolor=(0.75, 0.75, 0.8), lw=0)
    handles = [ax.lines[0], Patch(facecolor=(0.93, 0.93, 0.95), hatch="//", edgecolor=(0.75, 0.75, 0.8),
                                  label=f"over {cutoff:g} mm: beyond the replay's search cutoff "
                                        f"({int(np.count_nonzero(data.capped))} of {x.size} frames), not resolved")]
    if margin_mm is not None and margin_mm > 0:
        ax.axhspan(0.0, margin_mm, color=(*MARGIN, 0.18), lw=0)
        ax.axhline(margin_mm, color=MARGIN, lw=0.8)
        handles.append(Patch(color=(*MARGIN, 0.3), label=f"planner's kept margin: {margin_mm:g} mm "
                                                          "(its collision check's fine margin)"))
    if data.decomposition_error_mm > 0:
        ax.axhline(data.decomposition_error_mm, color="k", lw=0.8, ls=":")
        handles.append(Patch(color="k", label=f"collision pieces' decomposition error "
                                              f"{data.decomposition_error_mm:.3g} mm"))
    k = data.tightest
    if k is not None:
        ax.plot([x[k]], [data.clearance_mm[k]], "o", color=MARGIN, ms=5)
        _annotate(ax, float(x[k]), data, k, top)
    low = min(0.0, float(np.nanmin(data.clearance_mm)) * 1.1)
    ax.set_ylim(low, top)
    ax.set_ylabel("clearance (mm)", fontsize=9)
    ax.tick_params(labelsize=8)
    ax.grid(alpha=0.3)
    metric_axis(ax, x, data.travel_mm, data.turn_rad, w_rot)
    ax.legend(handles=handles, loc="upper left", fontsize=7, framealpha=0.9, bbox_to_anchor=(0.0, 1.0))
    fig.suptitle(f"{title}: clearance along the path; MuJoCo replay, {x.size} frames, no point moving more than "
                 f"{data.resolution_mm:g} mm between two", fontsize=10, y=0.97)
    return fig


__all__ = ["FILENAME", "ClearanceData", "clearance_figure"]
