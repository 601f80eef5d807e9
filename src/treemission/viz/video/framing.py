"""Where the video's camera looks from: a view direction, and per frame a look-at point
and a distance that keep given points inside the picture.

A :class:`View` is a free camera without roll (MuJoCo's ``mjCAMERA_FREE``): it looks along
``forward`` from ``lookat - distance * forward`` with world z up. Its picture spans the
tangents ``x / z`` in ``[-tan_x, tan_x]`` and ``y / z`` in ``[-tan_y, tan_y]`` (camera
right, up and depth coordinates). :func:`fit` finds the look-at shift and the smallest
distance at which every point lies in a sub-rectangle of the picture; it is exact, since
each bound is linear in the shift and the distance. :func:`track` fits every frame and
then smooths the camera so that it glides, without ever cutting a point off.

Lengths are whatever the points are in (the callers use metres, as MuJoCo does).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from ...spaces.base import Array

MAX_ELEVATION_DEG = 89.0
"""A free camera cannot look straight up or down (its right axis would be undefined)."""


@dataclass(frozen=True)
class View:
    """A roll-free view direction and field of view.

    ``azimuth_deg``/``elevation_deg``: MuJoCo's free-camera angles, forward =
    (cos e cos a, cos e sin a, sin e). ``fovy_deg``: vertical field of view;
    ``aspect``: width / height of the picture.
    """

    azimuth_deg: float
    elevation_deg: float
    fovy_deg: float
    aspect: float

    @classmethod
    def looking(cls, forward: ArrayLike, fovy_deg: float, aspect: float) -> View:
        """The view along ``forward`` (3,), its elevation kept within +-89 degrees."""
        f = np.asarray(forward, dtype=np.float64)
        f = f / np.linalg.norm(f)
        elevation = math.degrees(math.asin(float(np.clip(f[2], -1.0, 1.0))))
        elevation = float(np.clip(elevation, -MAX_ELEVATION_DEG, MAX_ELEVATION_DEG))
        azimuth = math.degrees(math.atan2(float(f[1]), float(f[0]))) if abs(f[2]) < 1.0 - 1e-12 else 90.0
        return cls(azimuth, elevation, float(fovy_deg), float(aspect))

    @property
    def axes(self) -> tuple[Array, Array, Array]:
        """Unit (right, up, forward), each (3,), as MuJoCo's free camera has them."""
        a, e = math.radians(self.azimuth_deg), math.radians(self.elevation_deg)
        forward = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
        up = np.array([-math.sin(e) * math.cos(a), -math.sin(e) * math.sin(a), math.cos(e)])
        return np.cross(forward, up), up, forward

    @property
    def tan_y(self) -> float:
        """Tangent of half the vertical field of view."""
        return math.tan(math.radians(self.fovy_deg) / 2.0)

    @property
    def tan_x(self) -> float:
        """Tangent of half the horizontal field of view."""
        return self.tan_y * self.aspect

    def camera(self, lookat: ArrayLike, distance: float) -> mujoco.MjvCamera:
        """A MuJoCo free camera of this view at ``lookat`` (3,) and ``distance``."""
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        cam.lookat[:] = np.asarray(lookat, dtype=np.float64)
        cam.distance = float(distance)
        cam.azimuth = self.azimuth_deg
        cam.elevation = self.elevation_deg
        return cam


@dataclass(frozen=True)
class Window:
    """The part of the picture the points must stay in, in fractions of its width and
    height measured from the left and from the top: ``left < right``, ``top < bottom``."""

    left: float = 0.05
    right: float = 0.95
    top: float = 0.05
    bottom: float = 0.95

    def bounds(self, view: View) -> tuple[float, float, float, float]:
        """(x low, x high, y low, y high) as tangents x / z and y / z (y up)."""
        return ((2.0 * self.left - 1.0) * view.tan_x, (2.0 * self.right - 1.0) * view.tan_x,
                (1.0 - 2.0 * self.bottom) * view.tan_y, (1.0 - 2.0 * self.top) * view.tan_y)


def _terms(points: Array, origin: Array, view: View, window: Window) -> Array:
    """The four maxima (A, B, C, D) of the bounds of :func:`fit` for points (n, 3)."""
    right, up, forward = view.axes
    rel = points - origin
    pr, pv, pf = rel @ right, rel @ up, rel @ forward
    xl, xh, yl, yh = window.bounds(view)
    return np.array([np.max(pr - xh * pf), np.max(xl * pf - pr), np.max(pv - yh * pf), np.max(yl * pf - pv)])


def _solve(terms: Array, view: View, window: Window) -> tuple[float, float, float]:
    """Shift (a right, b up) and the least distance for the four maxima."""
    xl, xh, yl, yh = window.bounds(view)
    a_max, b_max, c_max, d_max = terms
    distance = max((a_max + b_max) / (xh - xl), (c_max + d_max) / (yh - yl))
    # Centre within the slack the limiting direction leaves to the other one.
    a = 0.5 * ((a_max - xh * distance) + (-b_max - xl * distance))
    b = 0.5 * ((c_max - yh * distance) + (-d_max - yl * distance))
    return a, b, distance


def fit(points: ArrayLike, view: View, window: Window = Window()) -> tuple[Array, float]:
    """Look-at point (3,) and the least distance at which every point (n, 3) projects
    into ``window`` of the picture of ``view``.

    In camera coordinates (right r, up v, forward f) with the look-at point shifted by
    a along r and b along v from the points' centroid, a point at (p_r, p_v, p_f) has
    x = p_r - a and depth z = p_f + d; the bound x <= x_hi z is a + x_hi d >= p_r - x_hi p_f
    and x >= x_lo z is -a - x_lo d >= x_lo p_f - p_r (likewise in y): linear in (a, d),
    so the least d meets the largest of each pair's sum exactly.
    """
    pts = np.atleast_2d(np.asarray(points, dtype=np.float64))
    origin = pts.mean(axis=0)
    a, b, distance = _solve(_terms(pts, origin, view, window), view, window)
    right, up, _ = view.axes
    return origin + a * right + b * up, float(distance)


def _moving_average(values: Array, half: int) -> Array:
    """Mean over the window i - half .. i + half (cut at the ends); (n,)."""
    if half < 1 or values.size < 2:
        return values.copy()
    padded = np.concatenate([np.full(half, values[0]), values, np.full(half, values[-1])])
    kernel = np.ones(2 * half + 1) / (2 * half + 1)
    out: Array = np.convolve(padded, kernel, mode="valid")
    return out


def _running_max(values: Array, half: int) -> Array:
    """Max over the window i - half .. i + half (cut at the ends); (n,)."""
    if half < 1:
        return values.copy()
    n = values.size
    padded = np.concatenate([np.full(half, -np.inf), values, np.full(half, -np.inf)])
    windows = np.lib.stride_tricks.sliding_window_view(padded, 2 * half + 1)
    out: Array = windows.max(axis=1)[:n]
    return out


def track(static: ArrayLike, moving: list[Array], view: View, window: Window = Window(),
          smooth_frames: int = 24) -> tuple[Array, Array]:
    """Look-at points (n, 3) and distances (n,) of a camera that keeps ``static`` points
    (k, 3) and, at frame i, the points ``moving[i]`` (m_i, 3) in ``window``.

    Each frame is fitted (:func:`fit`), then the shifts are averaged over about
    ``smooth_frames`` frames; the distance each frame then needs is taken as the largest
    over ``smooth_frames`` frames around it and averaged over half as many, so every
    averaged distance is at least what its own frame needs: the camera starts to pull
    back before the part would leave the picture and never cuts it off.
    """
    still = np.atleast_2d(np.asarray(static, dtype=np.float64))
    origin = still.mean(axis=0)
    terms = np.array([_terms(np.vstack([still, pts]), origin, view, window) for pts in moving])
    shifts = np.array([_solve(t, view, window)[:2] for t in terms])
    half = max(smooth_frames // 2, 0)
    a, b = _moving_average(shifts[:, 0], half), _moving_average(shifts[:, 1], half)
    xl, xh, yl, yh = window.bounds(view)
    need = np.maximum.reduce([(terms[:, 0] - a) / xh, (terms[:, 1] + a) / -xl,
                              (terms[:, 2] - b) / yh, (terms[:, 3] + b) / -yl])
    distance = _moving_average(_running_max(need, half), half // 2)
    distance = np.maximum(distance, need)  # exact already; guards rounding
    right, up, _ = view.axes
    lookat = origin + a[:, None] * right + b[:, None] * up
    return lookat, distance


__all__ = ["View", "Window", "fit", "track"]
