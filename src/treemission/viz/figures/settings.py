"""Settings of the report figures, as one frozen dataclass."""

from __future__ import annotations

from dataclasses import dataclass

from ...errors import InputError

RGB = tuple[float, float, float]

MESHES = ("visual", "collision")
"""Which mesh of a part the scene figures draw."""


@dataclass(frozen=True)
class Palette:
    """Colours (RGB in 0..1) of what is not a part (parts have their own ``rgba``)."""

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
    square, so a figure is ``PANELS * panel_inches * dpi`` pixels. ``mesh``: the scenes
    show each part's ``"visual"`` mesh (its collision mesh where it has none) or its
    ``"collision"`` mesh. ``max_faces``: a part's mesh with more triangles is drawn
    decimated to at most that many (matplotlib sorts every triangle in Python), the
    models figure allows four times as many; ``panel_faces``: the same bound for the
    figures of many small panels (path, sequence), whose panels cannot show more.
    Static parts are drawn see-through: their
    colour's alpha times ``static_alpha`` (times ``faint_alpha`` in the diagram figures
    that put them in the background); see-through parts (alpha below 1) are outlined by
    the creases of their collision mesh, edges where faces meet at more than
    ``crease_deg``, drawn at ``edge_alpha``. ``ambient``: the darkest a face gets from
    the light. ``elev_deg``/``azim_deg``: the 3-D view.
    """

    dpi: int = 120
    panel_inches: float = 4.0
    mesh: str = "visual"
    max_faces: int = 6000
    panel_faces: int = 4000
    static_alpha: float = 0.35
    faint_alpha: float = 0.15
    edge_alpha: float = 0.45
    crease_deg: float = 30.0
    ambient: float = 0.35
    elev_deg: float = 18.0
    azim_deg: float = -70.0
    palette: Palette = Palette()

    def __post_init__(self) -> None:
        if self.dpi < 20 or self.panel_inches <= 0:
            raise InputError(f"dpi must be >= 20 and panel_inches > 0, got dpi {self.dpi}, "
                             f"panel_inches {self.panel_inches}")
        if self.mesh not in MESHES:
            raise InputError(f"mesh must be one of {', '.join(MESHES)}, got {self.mesh!r}")
        for name in ("max_faces", "panel_faces"):
            value = getattr(self, name)
            if not isinstance(value, int) or isinstance(value, bool) or value < 100:
                raise InputError(f"{name} must be an integer >= 100, got {value!r}")
        if not 0.0 < self.crease_deg < 180.0:
            raise InputError(f"crease_deg must lie between 0 and 180, got {self.crease_deg}")
        alphas = (self.static_alpha, self.faint_alpha, self.edge_alpha)
        if not all(0.0 <= a <= 1.0 for a in (*alphas, self.ambient)):
            raise InputError("alphas and ambient must lie in [0, 1]")
