"""Unit quaternions (w, x, y, z): products, rotation matrices, angles, SLERP, sampling.

Written out in numpy so that batches (..., 4) and single quaternions (4,) take the same
path. A quaternion and its negative are the same rotation; :func:`canonical` picks the
one with w >= 0 (on a tie the first non-zero component positive).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


def normalise(q: ArrayLike) -> Array:
    """Unit quaternions of the same direction, (..., 4)."""
    a = np.asarray(q, dtype=np.float64)
    unit: Array = a / np.linalg.norm(a, axis=-1, keepdims=True)
    return unit


def canonical(q: ArrayLike) -> Array:
    """The sign of each quaternion (..., 4) that has w >= 0 (ties: first non-zero > 0)."""
    a = np.asarray(q, dtype=np.float64)
    if a.shape == (4,):
        w, x, y, z = a.tolist()
        return -a if _flips(w, x, y, z) else a.copy()
    w, x, y, z = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    # The first non-zero component decides on a tie (w = 0; -0.0 counts as zero; NaN
    # as non-zero, and never negative).
    flip = w < 0.0
    tie = w == 0.0
    if tie.any():
        flip = flip | (tie & ((x < 0.0) | ((x == 0.0) & ((y < 0.0) | ((y == 0.0) & (z < 0.0))))))
    out: Array = np.where(flip[..., None], -a, a)
    return out


def _flips(w: float, x: float, y: float, z: float) -> bool:
    """Does :func:`canonical` flip the quaternion (w, x, y, z)?"""
    if w != 0.0:
        return w < 0.0
    if x != 0.0:
        return x < 0.0
    if y != 0.0:
        return y < 0.0
    return z < 0.0


def multiply(p: ArrayLike, q: ArrayLike) -> Array:
    """Hamilton product p q, (..., 4): the rotation q followed by p."""
    a, b = np.asarray(p, dtype=np.float64), np.asarray(q, dtype=np.float64)
    w1, x1, y1, z1 = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    w2, x2, y2, z2 = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return np.stack([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ], axis=-1)


def to_matrix(q: ArrayLike) -> Array:
    """Rotation matrices (..., 3, 3) of unit quaternions (..., 4)."""
    a = np.asarray(q, dtype=np.float64)
    if a.shape == (4,):
        return matrix_one(*a.tolist())
    # The entries 1 - 2 (yy + zz), 2 (xy - wz), ... as the same products, sums and
    # doublings in a few calls: the products (xx, yy, zz, xy, xz, yz, wx, wy, wz), then
    # for each entry one product plus or minus another (adding a negated product is
    # subtracting it, exactly), doubled, and 1 minus that on the diagonal.
    p = a[..., _LEFT] * a[..., _RIGHT]
    r = 2 * (p[..., _FIRST] + _SIGNS * p[..., _SECOND])
    r[..., _DIAGONAL] = 1 - r[..., _DIAGONAL]
    out: Array = r.reshape(*a.shape[:-1], 3, 3)
    return out


_LEFT, _RIGHT = [1, 2, 3, 1, 1, 2, 0, 0, 0], [1, 2, 3, 2, 3, 3, 1, 2, 3]
"""Factors of the products xx, yy, zz, xy, xz, yz, wx, wy, wz."""
_FIRST, _SECOND = [1, 3, 4, 3, 0, 5, 4, 5, 0], [2, 8, 7, 8, 2, 6, 7, 6, 1]
_SIGNS = np.array([1.0, -1.0, 1.0, 1.0, 1.0, -1.0, -1.0, 1.0, 1.0])
_DIAGONAL = [0, 4, 8]


def matrix_one(w: float, x: float, y: float, z: float) -> Array:
    """:func:`to_matrix` of one quaternion given as floats: the same operations in plain
    floats (the same bits), (3, 3)."""
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def from_matrix(r: ArrayLike) -> Array:
    """Unit quaternions (..., 4), w >= 0, of rotation matrices (..., 3, 3).

    Shepperd's method: the largest of the four squared components comes from the
    diagonal and the others from off-diagonal sums, so no branch loses precision.
    """
    m = np.asarray(r, dtype=np.float64)
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    sq = np.stack([1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22], axis=-1)
    big = np.argmax(sq, axis=-1)
    s = 2.0 * np.sqrt(np.maximum(np.take_along_axis(sq, big[..., None], -1)[..., 0], 1e-300))
    d21, d02, d10 = m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]
    a01, a02, a12 = m[..., 0, 1] + m[..., 1, 0], m[..., 0, 2] + m[..., 2, 0], m[..., 1, 2] + m[..., 2, 1]
    candidates = np.stack([
        np.stack([s / 4, d21 / s, d02 / s, d10 / s], axis=-1),
        np.stack([d21 / s, s / 4, a01 / s, a02 / s], axis=-1),
        np.stack([d02 / s, a01 / s, s / 4, a12 / s], axis=-1),
        np.stack([d10 / s, a02 / s, a12 / s, s / 4], axis=-1),
    ], axis=-2)
    q = np.take_along_axis(candidates, big[..., None, None], -2)[..., 0, :]
    return canonical(normalise(q))


def angle_between(p: ArrayLike, q: ArrayLike) -> Array:
    """Rotation angle (rad, in [0, pi]) of the turn from p to q, (...,); accurate near 0
    and pi (from the norms of the sum and difference, not an arccos)."""
    a, b = np.asarray(p, dtype=np.float64), np.asarray(q, dtype=np.float64)
    dot = np.sum(a * b, axis=-1, keepdims=True)
    b = np.where(dot < 0.0, -b, b)  # the shorter of the two arcs
    # |a - b| = 2 sin(alpha / 2), |a + b| = 2 cos(alpha / 2) for the angle alpha between
    # the 4-vectors; the rotation angle is 2 alpha.
    angle: Array = 4.0 * np.arctan2(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))
    return angle


def angle_one(p: Array, q: Array) -> float:
    """:func:`angle_between` of two (4,) quaternions, in plain floats."""
    return angle_floats(p.tolist(), q.tolist())


def angle_floats(p: list[float], q: list[float]) -> float:
    """:func:`angle_one` of two quaternions given as lists of four floats."""
    p0, p1, p2, p3 = p
    q0, q1, q2, q3 = q
    d = p0 * q0 + p1 * q1 + p2 * q2 + p3 * q3
    if d < 0.0:
        diff = (p0 + q0) ** 2 + (p1 + q1) ** 2 + (p2 + q2) ** 2 + (p3 + q3) ** 2
        summ = (p0 - q0) ** 2 + (p1 - q1) ** 2 + (p2 - q2) ** 2 + (p3 - q3) ** 2
    else:
        diff = (p0 - q0) ** 2 + (p1 - q1) ** 2 + (p2 - q2) ** 2 + (p3 - q3) ** 2
        summ = (p0 + q0) ** 2 + (p1 + q1) ** 2 + (p2 + q2) ** 2 + (p3 + q3) ** 2
    return 4.0 * math.atan2(math.sqrt(diff), math.sqrt(summ))


def slerp(p: ArrayLike, q: ArrayLike, t: ArrayLike) -> Array:
    """Spherical linear interpolation on the shorter arc from p to q at fractions t.

    ``t`` scalar or (k,); returns (4,) or (k, 4) unit quaternions, exactly p at t = 0 and
    q at t = 1 (the sign of q is kept at t = 1).
    """
    a, b = np.asarray(p, dtype=np.float64), np.asarray(q, dtype=np.float64)
    ts = np.asarray(t, dtype=np.float64)
    if ts.ndim == 0 and a.shape == (4,) and b.shape == (4,):
        return np.array(slerp_floats(a, b, float(ts)))
    if ts.ndim == 1 and a.shape == (4,) and b.shape == (4,):
        return _slerp_many(a, b, ts)
    tt = ts[..., None]
    sign = -1.0 if float(np.dot(a, b)) < 0.0 else 1.0
    bb = sign * b
    omega = angle_one(a, b) / 2.0
    if omega < 1e-9:
        out = (1.0 - tt) * a + tt * bb
    else:
        so = math.sin(omega)
        out = (np.sin((1.0 - tt) * omega) * a + np.sin(tt * omega) * bb) / so
    out = out / np.linalg.norm(out, axis=-1, keepdims=True)
    out = np.where(tt == 0.0, a, out)
    pinned: Array = np.where(tt == 1.0, b, out)
    return pinned


def _slerp_many(a: Array, b: Array, ts: Array) -> Array:
    """:func:`slerp` of two (4,) quaternions at fractions ``ts`` (k,): the same
    operations with fewer numpy calls (one sine call for both weights; the norm as
    np.linalg.norm computes it)."""
    bb = -b if float(np.dot(a, b)) < 0.0 else b  # sign * b, exactly
    omega = angle_one(a, b) / 2.0
    tt = ts[:, None]
    if omega < 1e-9:
        out = (1.0 - tt) * a + tt * bb
    else:
        k = len(ts)
        sines = np.sin(np.concatenate([(1.0 - ts) * omega, ts * omega]))[:, None]
        out = (sines[:k] * a + sines[k:] * bb) / math.sin(omega)
    out = out / np.sqrt(np.add.reduce(out * out, axis=-1, keepdims=True))
    out[ts == 0.0] = a
    out[ts == 1.0] = b
    return out


def slerp_floats(a: Array, b: Array, t: float, angle: float | None = None) -> list[float]:
    """:func:`slerp` of two (4,) quaternions at one fraction ``t``, as four floats: the
    same operations as the general path, in plain floats, so the same bits. ``angle``:
    :func:`angle_one` (a, b), when the caller has it."""
    pa: list[float] = a.tolist()
    pb: list[float] = b.tolist()
    if t == 0.0:
        return pa
    if t == 1.0:
        return pb
    a0, a1, a2, a3 = pa
    if float(np.dot(a, b)) < 0.0:  # the same dot product as the general path
        b0, b1, b2, b3 = -pb[0], -pb[1], -pb[2], -pb[3]
    else:
        b0, b1, b2, b3 = pb
    omega = (angle_floats(pa, pb) if angle is None else angle) / 2.0
    u = 1.0 - t
    if omega < 1e-9:
        o0, o1, o2, o3 = u * a0 + t * b0, u * a1 + t * b1, u * a2 + t * b2, u * a3 + t * b3
    else:
        so = math.sin(omega)
        # numpy's sine, as the general path (math.sin may differ in the last bit)
        sa, sb = _sin_pair(u * omega, t * omega)
        o0, o1 = (sa * a0 + sb * b0) / so, (sa * a1 + sb * b1) / so
        o2, o3 = (sa * a2 + sb * b2) / so, (sa * a3 + sb * b3) / so
    n = math.sqrt(o0 * o0 + o1 * o1 + o2 * o2 + o3 * o3)
    return [o0 / n, o1 / n, o2 / n, o3 / n]


def _sin_pair(u: float, v: float) -> tuple[float, float]:
    """np.sin of two floats, as floats."""
    s = np.sin(np.array((u, v)))
    return float(s[0]), float(s[1])


def uniform(rng: np.random.Generator, n: int | None = None) -> Array:
    """Rotations uniform on SO(3): normalised Gaussian 4-vectors, canonical sign;
    (4,) or (n, 4)."""
    shape = (4,) if n is None else (n, 4)
    g = rng.standard_normal(shape)
    return canonical(g / np.maximum(np.linalg.norm(g, axis=-1, keepdims=True), 1e-300))


def from_axis_angle(axis: ArrayLike, angle: float) -> Array:
    """The quaternion (4,) of a turn by ``angle`` (rad) about the unit vector ``axis``."""
    u = np.asarray(axis, dtype=np.float64)
    u = u / np.linalg.norm(u)
    half = angle / 2.0
    return np.concatenate([[math.cos(half)], math.sin(half) * u])


__all__ = ["angle_between", "angle_floats", "angle_one", "canonical", "from_axis_angle", "from_matrix",
           "matrix_one", "multiply", "normalise", "slerp", "slerp_floats", "to_matrix", "uniform"]
