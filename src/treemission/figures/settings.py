"""Settings of the report figures, as one frozen dataclass."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from ..pose import W_ROT

RGB = tuple[float, float, float]


@dataclass(frozen=True)
class Palette:
    """Colours (RGB in 0..1) of the figures."""

    case: RGB = (0.25, 0.45, 0.85)
    countershaft: RGB = (1.0, 0.55, 0.1)
    mainshaft: RGB = (0.85, 0.1, 0.1)
    start: RGB = (0.1, 0.7, 0.2)
    goal: RGB = (0.9, 0.05, 0.05)
    third: RGB = (0.95, 0.75, 0.05)
    two_thirds: RGB = (0.95, 0.45, 0.0)
    ghost: RGB = (0.55, 0.55, 0.6)
    start_tree: RGB = (0.15, 0.35, 0.95)
    goal_tree: RGB = (0.1, 0.65, 0.25)
    solution: RGB = (0.9, 0.05, 0.05)
    detail: RGB = (0.7, 0.72, 0.78)


@dataclass(frozen=True)
class FigureSettings:
    """How the figures are drawn.

    ``dpi`` and ``panel_inches`` fix the pixel size: each figure is a fixed number of
    panels wide and high (its module's ``PANELS``), a panel being ``panel_inches``
    square, so a figure is ``PANELS * panel_inches * dpi`` pixels. ``display_segments``
    is the polygon count of circles in the display meshes (decimated; the models figure
    shows the real planning mesh). ``w_rot`` (mm/rad) is the metric weight used to place
    poses along a path by arc length. Alphas are the opacities of the see-through bodies.
    """

    dpi: int = 120
    panel_inches: float = 4.0
    display_segments: int = 32
    case_alpha: float = 0.12
    countershaft_alpha: float = 0.35
    context_alpha: float = 0.06
    edge_alpha: float = 0.45
    ambient: float = 0.35
    w_rot: float = W_ROT
    elev_deg: float = 18.0
    azim_deg: float = -70.0
    palette: Palette = Palette()

    def __post_init__(self) -> None:
        if self.dpi < 20 or self.panel_inches <= 0:
            raise InputError(f"dpi must be >= 20 and panel_inches > 0, got dpi {self.dpi}, "
                             f"panel_inches {self.panel_inches}")
        if self.display_segments < 6:
            raise InputError(f"display_segments must be >= 6, got {self.display_segments}")
        alphas = (self.case_alpha, self.countershaft_alpha, self.context_alpha, self.edge_alpha)
        if not all(0.0 <= a <= 1.0 for a in (*alphas, self.ambient)):
            raise InputError("alphas and ambient must lie in [0, 1]")
