"""Pose maths for an axially symmetric shaft: R^3 x S^2.

A pose is (x, y, z, theta, phi): the world position of the shaft axis midpoint (mm)
and the axis direction u = (sin theta cos phi, sin theta sin phi, cos theta) (rad),
pointing from the start face to the far end. Internally the planner works on the
*axis form* (x, y, z, ux, uy, uz), shape (6,) or (n, 6): no trigonometry in the hot
loop and nothing singular at the poles (theta = 0 is the upright goal).

Distance: ||p1 - p2|| + w_rot * angle(u1, u2), w_rot in mm/rad (165 = half the shaft
length). Interpolation: linear in position, SLERP on the axis.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]

W_ROT = 165.0
"""Default weight of the great-circle angle in the distance, mm/rad."""

_EPS = 1e-12

_POLE = 1e-150
"""Below this distance from the z axis an axis counts as a pole (phi taken as 0): far
above the subnormal range, where (ux, uy) / st loses precision, and far below any
tolerance, so the rotation still maps +z onto the axis to rounding."""


def axis_from_angles(theta: ArrayLike, phi: ArrayLike) -> Array:
    """Unit axis vectors for spherical angles (rad); shape (..., 3)."""
    th, ph = np.asarray(theta, dtype=np.float64), np.asarray(phi, dtype=np.float64)
    s = np.sin(th)
    return np.stack([s * np.cos(ph), s * np.sin(ph), np.cos(th)], axis=-1)


def angles_from_axis(u: ArrayLike) -> tuple[Array, Array]:
    """Spherical angles (theta in [0, pi], phi in (-pi, pi]) of axis vectors (..., 3).

    At the poles phi is returned as 0: the axis is fully given by theta there.
    """
    v = np.asarray(u, dtype=np.float64)
    rho = np.hypot(v[..., 0], v[..., 1])
    theta = np.arctan2(rho, v[..., 2])
    phi = np.where(rho > _EPS, np.arctan2(v[..., 1], v[..., 0]), 0.0)
    return theta, phi


def to_axis_form(pose: ArrayLike) -> Array:
    """(…, 5) poses (x, y, z, theta, phi) -> (…, 6) axis form (x, y, z, ux, uy, uz)."""
    p = np.asarray(pose, dtype=np.float64)
    if p.shape[-1] != 5:
        raise ValueError(f"a pose has 5 numbers (x, y, z, theta, phi), got shape {p.shape}")
    return np.concatenate([p[..., :3], axis_from_angles(p[..., 3], p[..., 4])], axis=-1)


def to_pose(q: ArrayLike) -> Array:
    """(…, 6) axis form -> (…, 5) poses (x, y, z, theta, phi)."""
    a = np.asarray(q, dtype=np.float64)
    theta, phi = angles_from_axis(a[..., 3:6])
    return np.concatenate([a[..., :3], theta[..., None], phi[..., None]], axis=-1)


def rotation_from_axis(u: ArrayLike) -> Array:
    """Rotation matrices R = Rz(phi) Ry(theta) that map local +z to the axis u.

    ``u``: (3,) or (n, 3) unit vectors; returns (3, 3) or (n, 3, 3). Written without
    angles: at the poles (u = +-z) phi is taken as 0, so theta = 0 gives the identity.
    """
    v = np.asarray(u, dtype=np.float64)
    if v.shape == (3,):
        return _rotation_one(float(v[0]), float(v[1]), float(v[2]))
    ux, uy, uz = v[..., 0], v[..., 1], v[..., 2]
    st = np.hypot(ux, uy)
    pole = st <= _POLE  # (ux, uy) / st is a unit vector to full precision above it
    safe = np.where(pole, 1.0, st)
    cp = np.where(pole, 1.0, ux / safe)
    sp = np.where(pole, 0.0, uy / safe)
    ct = uz
    # Rz(phi) @ Ry(theta)
    r = np.empty((*v.shape[:-1], 3, 3))
    r[..., 0, 0] = cp * ct
    r[..., 0, 1] = -sp
    r[..., 0, 2] = cp * st
    r[..., 1, 0] = sp * ct
    r[..., 1, 1] = cp
    r[..., 1, 2] = sp * st
    r[..., 2, 0] = -st
    r[..., 2, 1] = 0.0
    r[..., 2, 2] = ct
    return r


def _rotation_one(ux: float, uy: float, uz: float) -> Array:
    """:func:`rotation_from_axis` for one axis, in plain floats (the collision hot path)."""
    st = math.hypot(ux, uy)
    cp, sp = (ux / st, uy / st) if st > _POLE else (1.0, 0.0)
    return np.array([[cp * uz, -sp, cp * st], [sp * uz, cp, sp * st], [-st, 0.0, uz]])


def rotation_from_angles(theta: float, phi: float) -> Array:
    """R = Rz(phi) Ry(theta), (3, 3): local +z goes to the axis of (theta, phi)."""
    ct, st, cp, sp = np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
    rz = np.array([[cp, -sp, 0.0], [sp, cp, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[ct, 0.0, st], [0.0, 1.0, 0.0], [-st, 0.0, ct]])
    rotation: Array = rz @ ry
    return rotation


def great_circle_angle(u: ArrayLike, v: ArrayLike) -> Array:
    """Angle (rad) between unit vectors, broadcasting over (..., 3); accurate near 0 and pi."""
    a, b = np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64)
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    c0, c1, c2 = a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0
    cross = np.sqrt(c0 * c0 + c1 * c1 + c2 * c2)
    return np.arctan2(cross, a0 * b0 + a1 * b1 + a2 * b2)


def axis_angle(u: Array, v: Array) -> float:
    """:func:`great_circle_angle` of two (3,) unit vectors as a float, without array overhead."""
    a0, a1, a2 = float(u[0]), float(u[1]), float(u[2])
    b0, b1, b2 = float(v[0]), float(v[1]), float(v[2])
    c0, c1, c2 = a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0
    return math.atan2(math.sqrt(c0 * c0 + c1 * c1 + c2 * c2), a0 * b0 + a1 * b1 + a2 * b2)


def distance(q1: ArrayLike, q2: ArrayLike, w_rot: float = W_ROT) -> Array:
    """Distance between axis-form states (mm), broadcasting over (..., 6)."""
    a, b = np.asarray(q1, dtype=np.float64), np.asarray(q2, dtype=np.float64)
    dp = np.linalg.norm(a[..., :3] - b[..., :3], axis=-1)
    total: Array = dp + w_rot * great_circle_angle(a[..., 3:6], b[..., 3:6])
    return total


def pose_distance(p1: Sequence[float], p2: Sequence[float], w_rot: float = W_ROT) -> float:
    """Distance (mm) between two 5-number poses."""
    return float(distance(to_axis_form(p1), to_axis_form(p2), w_rot))


def _perpendicular(u: Array) -> Array:
    """A unit vector perpendicular to the unit vector u (deterministic)."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    w = np.cross(u, helper)
    unit: Array = w / np.linalg.norm(w)
    return unit


def slerp(u: ArrayLike, v: ArrayLike, t: ArrayLike) -> Array:
    """Spherical linear interpolation between unit vectors u, v (3,) at fractions t.

    ``t`` scalar or (k,); returns (3,) or (k, 3) unit vectors, exactly u at t = 0 and v
    at t = 1. Antipodal inputs turn about a fixed perpendicular axis.
    """
    a, b = np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64)
    ts = np.asarray(t, dtype=np.float64)
    omega = axis_angle(a, b)
    tt = ts[..., None]
    if omega < 1e-9:
        out = (1.0 - tt) * a + tt * b
    else:
        # Orthonormal pair (a, w) spanning the great circle from a to b.
        w = b - np.dot(a, b) * a
        nw = np.linalg.norm(w)
        w = _perpendicular(a) if nw < 1e-9 else w / nw
        ang = tt * omega
        out = np.cos(ang) * a + np.sin(ang) * w
    out = out / np.linalg.norm(out, axis=-1, keepdims=True)
    # Pin the end points so that a path's waypoints are reproduced exactly.
    out = np.where(tt == 0.0, a, out)
    return np.where(tt == 1.0, b, out)


def interpolate(q1: ArrayLike, q2: ArrayLike, t: ArrayLike) -> Array:
    """Axis-form states along the motion from q1 to q2 at fractions t in [0, 1].

    Linear in position, SLERP on the axis; returns (6,) for scalar t, else (k, 6).
    """
    a, b = np.asarray(q1, dtype=np.float64), np.asarray(q2, dtype=np.float64)
    ts = np.asarray(t, dtype=np.float64)
    pos = a[:3] + ts[..., None] * (b[:3] - a[:3])
    pos = np.where(ts[..., None] == 1.0, b[:3], pos)
    return np.concatenate([pos, slerp(a[3:6], b[3:6], ts)], axis=-1)


def sample_axes(rng: np.random.Generator, n: int | None = None) -> Array:
    """Axes uniform on the sphere (normalised Gaussian vectors); (3,) or (n, 3)."""
    shape = (3,) if n is None else (n, 3)
    g = rng.standard_normal(shape)
    norm = np.linalg.norm(g, axis=-1, keepdims=True)
    axes: Array = g / np.maximum(norm, _EPS)
    return axes


def minimal_rotation(u: ArrayLike, v: ArrayLike) -> Array:
    """The smallest rotation (3, 3) taking unit vector u to unit vector v."""
    a, b = np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64)
    k = np.cross(a, b)
    s, c = float(np.linalg.norm(k)), float(np.dot(a, b))
    if s < 1e-12:
        if c > 0:
            return np.eye(3)
        k = _perpendicular(a)
        kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        half: Array = np.eye(3) + 2.0 * kx @ kx  # the half turn about k
        return half
    k = k / s
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    rotation: Array = np.eye(3) + s * kx + (1.0 - c) * (kx @ kx)
    return rotation


def transported_rotations(axes: ArrayLike, first: ArrayLike | None = None) -> Array:
    """Rotations (n, 3, 3) that follow a sequence of axes (n, 3) without spinning.

    Each frame is the previous one turned by the minimal rotation between consecutive
    axes (parallel transport), starting from ``first`` (default
    :func:`rotation_from_axis` of the first axis). Local +z always maps to the axis;
    the roll about it changes only as the axis itself turns. For showing a shaft that
    is not symmetric (the detailed model) moving along a path.
    """
    ax = np.asarray(axes, dtype=np.float64)
    out = np.empty((ax.shape[0], 3, 3))
    out[0] = rotation_from_axis(ax[0]) if first is None else np.asarray(first)
    for i in range(1, ax.shape[0]):
        out[i] = minimal_rotation(ax[i - 1], ax[i]) @ out[i - 1]
    return out
