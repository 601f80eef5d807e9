"""Figures without pyplot: an Agg canvas per figure, and atomic PNG writing."""

from __future__ import annotations

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ...files import Sink
from .settings import FigureSettings

Panels = tuple[float, float]
"""A figure's (width, height) in units of ``FigureSettings.panel_inches``."""


def size_inches(panels: Panels, settings: FigureSettings) -> tuple[float, float]:
    """(width, height) in inches of a figure ``panels`` panels in size."""
    return (panels[0] * settings.panel_inches, panels[1] * settings.panel_inches)


def pixel_size(panels: Panels, settings: FigureSettings) -> tuple[int, int]:
    """(width, height) in pixels of the PNG of a figure ``panels`` panels in size, as
    Agg will make it (it truncates fractional pixels after its own float arithmetic)."""
    return new_figure(panels, settings).canvas.get_width_height(physical=True)


def new_figure(panels: Panels, settings: FigureSettings) -> Figure:
    """An empty figure ``panels`` panels in size, attached to its own Agg canvas (no
    pyplot, so no global figure registry and no backend switch)."""
    fig = Figure(figsize=size_inches(panels, settings), dpi=settings.dpi)
    FigureCanvasAgg(fig)
    return fig


def save_png(fig: Figure, sink: Sink, name: str) -> str:
    """Write ``fig`` as the PNG ``name`` through ``sink`` (a temporary file renamed into
    place, so a reader never sees half an image). Returns ``name``."""
    with sink.open(name) as tmp, open(tmp, "wb") as fh:
        fig.savefig(fh, format="png", dpi=fig.dpi)
    return name
