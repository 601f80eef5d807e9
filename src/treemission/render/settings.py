"""Settings of a render and what a render reports back: frozen value types."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError
from ..limits import MAX_FPS

MAX_CRF = 51
"""Largest constant rate factor libx264 accepts (worst quality)."""


def _require_int(name: str, value: object, low: int, high: int | None = None) -> None:
    if not isinstance(value, int) or isinstance(value, bool):
        raise InputError(f"render {name} must be an integer, got {value!r}")
    if value < low or (high is not None and value > high):
        bound = f"at least {low}" if high is None else f"from {low} to {high}"
        raise InputError(f"render {name} must be {bound}, got {value}")


def _require_float(name: str, value: object, *, allow_zero: bool) -> None:
    if not isinstance(value, int | float) or isinstance(value, bool) or not math.isfinite(value):
        raise InputError(f"render {name} must be a finite number, got {value!r}")
    if value < 0 or (value == 0 and not allow_zero):
        bound = ">= 0" if allow_zero else "> 0"
        raise InputError(f"render {name} must be {bound}, got {value}")


@dataclass(frozen=True)
class RenderSettings:
    """How to render a path to MP4.

    ``width``/``height``: pixels, even (H.264 yuv420p halves the chroma planes).
    ``fps``: frames per second of the video, 1 to :data:`treemission.limits.MAX_FPS`.
    ``camera``: name of a camera in the model (the assembly's cameras); None films with
    the model's first camera, or a free camera framing the model if it has none.
    ``speed``: mm/s of the fastest-moving point of the part (travel of its frame origin
    plus its reach times its turn, the bound of :func:`treemission.space.sweep_bound`),
    so turns take time too.
    ``hold_seconds``: still frames at the start and at the end. ``crf``: libx264
    constant rate factor, 0 (lossless) .. 51 (worst); 18-23 looks good.
    ``path_width_px``/``path_rgba``: the line drawn along the path of the part frame's
    origin (pixels wide, RGBA in [0, 1]).
    ``shadows``/``reflections``: MuJoCo's shadow-map and floor-mirror passes. Each
    redraws the scene; on a software renderer (llvmpipe) shadows halve the frame rate
    and reflections cost another fifth, so both are off by default.
    """

    width: int = 1280
    height: int = 720
    fps: int = 30
    camera: str | None = None
    speed: float = 120.0
    hold_seconds: float = 1.0
    crf: int = 20
    path_width_px: float = 3.0
    path_rgba: tuple[float, float, float, float] = (1.0, 0.45, 0.05, 1.0)
    shadows: bool = False
    reflections: bool = False

    def __post_init__(self) -> None:
        _require_int("width", self.width, 2)
        _require_int("height", self.height, 2)
        for name, size in (("width", self.width), ("height", self.height)):
            if size % 2:
                raise InputError(f"render {name} must be even for H.264 yuv420p, got {size}")
        _require_int("fps", self.fps, 1, MAX_FPS)
        _require_int("crf", self.crf, 0, MAX_CRF)
        _require_float("speed", self.speed, allow_zero=False)
        _require_float("hold_seconds", self.hold_seconds, allow_zero=True)
        _require_float("path_width_px", self.path_width_px, allow_zero=False)
        for name in ("shadows", "reflections"):
            if not isinstance(getattr(self, name), bool):
                raise InputError(f"render {name} must be True or False, got {getattr(self, name)!r}")
        if self.camera is not None and (not isinstance(self.camera, str) or not self.camera):
            raise InputError(f"render camera must be a camera name, got {self.camera!r}")
        rgba = tuple(self.path_rgba)
        if len(rgba) != 4 or not all(isinstance(c, int | float) and 0 <= c <= 1 for c in rgba):
            raise InputError(f"render path_rgba must be 4 numbers in [0, 1], got {rgba!r}")

    @property
    def hold_frames(self) -> int:
        """Frames held still at each end of the video."""
        return round(self.hold_seconds * self.fps)

    @property
    def step_mm(self) -> float:
        """Largest travel of any point of the part between consecutive frames, mm."""
        return self.speed / self.fps


@dataclass(frozen=True)
class RenderResult:
    """What :func:`render_video` produced.

    ``seconds``: length of the video; ``wall_seconds``: time the render took;
    ``fps_achieved``: frames rendered and encoded per second of wall time.
    """

    mp4: Path
    still: Path
    frames: int
    seconds: float
    wall_seconds: float
    fps_achieved: float
    size_bytes: int
