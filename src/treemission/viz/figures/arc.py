"""The x axis the along-the-path figures share: the fraction of the path in the
planner's metric, with the translation (mm) and rotation (degrees) travelled so far
written under chosen ticks, so that neither is mistaken for the metric itself.

The planner's metric of a motion is its translation (of the part frame's origin, mm)
plus ``w_rot`` (mm/rad) times its rotation: a weighted sum, not a distance anything
travels. The figures put it on the axis only as a fraction (both translation and
rotation then take room on it) and label the two real quantities.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.axes import Axes

from ...spaces.base import Array

TICKS = (0.0, 0.25, 0.5, 0.75, 1.0)
"""Fractions of the path that get translation and rotation written under them."""


def metric_fraction(travel_mm: Array, turn_rad: Array, w_rot: float) -> Array:
    """Fraction (n,) in [0, 1] of the path's length in the planner's metric reached at
    each of the cumulative translations (n,) mm and rotations (n,) rad."""
    metric = np.asarray(travel_mm, dtype=np.float64) + w_rot * np.asarray(turn_rad, dtype=np.float64)
    end = float(metric[-1]) if metric.size else 0.0
    if end <= 0.0:
        out: Array = np.linspace(0.0, 1.0, metric.size) if metric.size > 1 else np.zeros(metric.size)
        return out
    fraction: Array = metric / end
    return fraction


def metric_axis(ax: Axes, fraction: Array, travel_mm: Array, turn_rad: Array, w_rot: float,
                labels: bool = True) -> None:
    """Put the fraction of the path (0..100 %) on the x axis of ``ax``, and under each
    tick of :data:`TICKS` the translation (mm) and rotation (degrees) travelled up to it
    (interpolated from the per-point ``fraction``, ``travel_mm``, ``turn_rad``, each (n,))."""
    f = np.asarray(fraction, dtype=np.float64)
    ax.set_xlim(0.0, 1.0)
    ax.set_xticks(TICKS)
    if not labels:
        ax.set_xticklabels([])
        return
    texts = []
    for t in TICKS:
        tr = float(np.interp(t, f, travel_mm)) if f.size else 0.0
        rot = math.degrees(float(np.interp(t, f, turn_rad))) if f.size else 0.0
        texts.append(f"{100 * t:.0f} %\n{tr:.0f} mm\n{rot:.0f}\N{DEGREE SIGN}")
    ax.set_xticklabels(texts, fontsize=7)
    ax.set_xlabel(f"fraction of the path in the planner's metric (translation + {w_rot:.4g} mm/rad "
                  "\N{MULTIPLICATION SIGN} rotation); under each tick: translation and rotation so far",
                  fontsize=8)


__all__ = ["TICKS", "metric_axis", "metric_fraction"]
