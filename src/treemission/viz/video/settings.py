"""Settings of a render and what a render reports back: frozen value types."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ...errors import InputError
from ...limits import MAX_FPS

if TYPE_CHECKING:
    from .closeup import Tightest

MAX_CRF = 51
"""Largest constant rate factor libx264 accepts (worst quality)."""
FRAMINGS = ("track", "camera")
"""How the camera frames the video: ``track`` looks the camera's way but places it so
the assembly fills the picture and the whole moving part stays in it; ``camera`` films
from the camera exactly as the model defines it."""
PRESETS = ("ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow")
"""libx264 presets accepted (speed against compression; the quality is set by ``crf``)."""
MULTISAMPLES = (0, 2, 4, 8)
"""Anti-aliasing samples per pixel of the offscreen buffer accepted (0: none)."""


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
    plus its reach times its turn, the bound of :func:`treemission.spaces.sweep_bound`),
    so turns take time too.
    ``hold_seconds``: still frames at the start and at the end. ``crf``: libx264
    constant rate factor, 0 (lossless) .. 51 (worst); 18-23 looks good. ``preset``: the
    libx264 preset (one of :data:`PRESETS`). The whole video is one group of pictures
    (a single keyframe), so a held picture never changes when a keyframe would refresh it.
    ``framing``: one of :data:`FRAMINGS`. ``margin``: fraction of the picture's width
    and height kept free at each side by the ``track`` framing (the caption's band at
    the top comes on top of it). ``smooth_seconds``: how long the tracking camera takes
    to follow. ``closeup_seconds``: length of the close-up of the tightest moment
    (0: none); two thirds of it are held at the tightest state, a sixth each approaches
    and leaves it, slowly. ``closeup_height``: how tall the close-up's picture is at the gap,
    in multiples of the gap (at least ``closeup_min_mm``). ``overlay``: draw the caption
    (progress, arc length, live clearance) and the progress bar.
    ``multisamples``: anti-aliasing samples per pixel (one of :data:`MULTISAMPLES`).
    ``path_width_px``/``path_rgba``: the line drawn along the path of the part frame's
    origin (pixels wide, RGBA in [0, 1]).
    ``shadows``/``reflections``: MuJoCo's shadow-map and floor-mirror passes. Each
    redraws the scene; on a software renderer (llvmpipe) shadows halve the frame rate
    and reflections cost another fifth, so both are off by default.
    """

    width: int = 1280
    height: int = 720
    fps: int = 24
    camera: str | None = None
    speed: float = 240.0
    hold_seconds: float = 1.0
    crf: int = 20
    preset: str = "veryfast"
    path_width_px: float = 3.0
    path_rgba: tuple[float, float, float, float] = (1.0, 0.45, 0.05, 1.0)
    shadows: bool = False
    reflections: bool = False
    framing: str = "track"
    margin: float = 0.04
    smooth_seconds: float = 1.0
    closeup_seconds: float = 2.0
    closeup_height: float = 12.0
    closeup_min_mm: float = 24.0
    overlay: bool = True
    multisamples: int = 4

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
        _require_float("smooth_seconds", self.smooth_seconds, allow_zero=True)
        _require_float("closeup_seconds", self.closeup_seconds, allow_zero=True)
        _require_float("closeup_height", self.closeup_height, allow_zero=False)
        _require_float("closeup_min_mm", self.closeup_min_mm, allow_zero=False)
        _require_float("margin", self.margin, allow_zero=True)
        if self.margin >= 0.3:
            raise InputError(f"render margin must be below 0.3 of the picture, got {self.margin}")
        for name, value, allowed in (("framing", self.framing, FRAMINGS), ("preset", self.preset, PRESETS),
                                     ("multisamples", self.multisamples, MULTISAMPLES)):
            if value not in allowed or isinstance(value, bool):
                raise InputError(f"render {name} must be one of {', '.join(map(str, allowed))}, got {value!r}")
        for name in ("shadows", "reflections", "overlay"):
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

    @property
    def closeup_frames(self) -> tuple[int, int]:
        """(frames of each slow approach to and departure from the tightest state, frames
        held at it) of the close-up; (0, 0) without one."""
        total = round(self.closeup_seconds * self.fps)
        if total <= 0:
            return 0, 0
        ramp = total // 6
        return ramp, max(total - 2 * ramp, 1)


@dataclass(frozen=True)
class RenderResult:
    """What :func:`render_video` produced.

    ``seconds``: length of the video; ``wall_seconds``: time the render took;
    ``fps_achieved``: frames rendered and encoded per second of wall time;
    ``rendered``: pictures drawn (a held picture is drawn once). ``mp4``, ``still``: the
    names the sink was given; ``closeup``: the PNG of
    the tightest moment seen across its gap, and ``tightest`` that moment (None when
    nothing comes within the clearance search's cutoff, or without a close-up).
    ``still_index``/``closeup_index``: the first video frame showing the still's and the
    close-up's picture.
    """

    mp4: str
    still: str
    frames: int
    seconds: float
    wall_seconds: float
    fps_achieved: float
    size_bytes: int
    rendered: int = 0
    closeup: str | None = None
    tightest: Tightest | None = None
    still_index: int = 0
    closeup_index: int | None = None
