"""Compiled forms of the R3 x S2 space's hot loops (numba, cached on disk).

They compute what :func:`treemission.geometry.sphere.interpolate` computes, with the same
formulas and the same exact end states; the results agree to rounding (a test bounds the
difference). Imported by the space when first used, so that modules that never
interpolate do not load numba.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]


@numba.njit(cache=True, nogil=True)
def interpolate_axis_form(a: Array, b: Array, ts: Array) -> Array:
    """States (k, 6) at fractions ``ts`` (k,) of the motion a -> b (6,): linear in
    position, SLERP on the unit axis; exactly ``a`` at t = 0 and ``b`` at t = 1."""
    k = ts.shape[0]
    out = np.empty((k, 6))
    u0, u1, u2 = a[3], a[4], a[5]
    v0, v1, v2 = b[3], b[4], b[5]
    c0, c1, c2 = u1 * v2 - u2 * v1, u2 * v0 - u0 * v2, u0 * v1 - u1 * v0
    dot = u0 * v0 + u1 * v1 + u2 * v2
    omega = math.atan2(math.sqrt(c0 * c0 + c1 * c1 + c2 * c2), dot)
    w0, w1, w2 = v0 - dot * u0, v1 - dot * u1, v2 - dot * u2
    nw = math.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
    if omega >= 1e-9:
        if nw < 1e-9:
            # Antipodal: turn about a fixed perpendicular (as treemission.geometry.sphere does).
            if abs(u0) < 0.9:
                h0, h1, h2 = 1.0, 0.0, 0.0
            else:
                h0, h1, h2 = 0.0, 1.0, 0.0
            w0, w1, w2 = u1 * h2 - u2 * h1, u2 * h0 - u0 * h2, u0 * h1 - u1 * h0
            nw = math.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
        w0, w1, w2 = w0 / nw, w1 / nw, w2 / nw
    for i in range(k):
        t = ts[i]
        for d in range(3):
            out[i, d] = a[d] + t * (b[d] - a[d])
        if t == 1.0:
            for d in range(3):
                out[i, d] = b[d]
        if t == 0.0:
            out[i, 3], out[i, 4], out[i, 5] = u0, u1, u2
            continue
        if t == 1.0:
            out[i, 3], out[i, 4], out[i, 5] = v0, v1, v2
            continue
        if omega < 1e-9:
            x0, x1, x2 = (1.0 - t) * u0 + t * v0, (1.0 - t) * u1 + t * v1, (1.0 - t) * u2 + t * v2
        else:
            ca, sa = math.cos(t * omega), math.sin(t * omega)
            x0, x1, x2 = ca * u0 + sa * w0, ca * u1 + sa * w1, ca * u2 + sa * w2
        n = math.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
        out[i, 3], out[i, 4], out[i, 5] = x0 / n, x1 / n, x2 / n
    return out


__all__ = ["interpolate_axis_form"]
