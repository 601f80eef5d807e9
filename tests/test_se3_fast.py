"""The plain-float fast paths of the SE(3) space and its rotations give the same bits as
the general numpy paths they replace.

The ``_old_*`` functions are the implementations before the fast paths (commit ce77ac8),
copied verbatim: every fast path must equal them to the bit, on random inputs and on the
edge cases (qw = 0 and other zero components, -0.0, antipodal and equal quaternions,
t = 0 and t = 1, nearly equal orientations where SLERP turns linear).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from treemission.geometry import rotations as rot
from treemission.spaces import SE3Space, SpaceSettings

Array = np.ndarray


def _old_canonical(q: Array) -> Array:
    a = np.asarray(q, dtype=np.float64)
    first = np.take_along_axis(a, np.argmax(a != 0.0, axis=-1)[..., None], -1)
    flip = (a[..., :1] < 0.0) | ((a[..., :1] == 0.0) & (first < 0.0))
    return np.where(flip, -a, a)


def _old_to_matrix(q: Array) -> Array:
    a = np.asarray(q, dtype=np.float64)
    w, x, y, z = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    r = np.empty((*a.shape[:-1], 3, 3))
    r[..., 0, 0] = 1 - 2 * (y * y + z * z)
    r[..., 0, 1] = 2 * (x * y - w * z)
    r[..., 0, 2] = 2 * (x * z + w * y)
    r[..., 1, 0] = 2 * (x * y + w * z)
    r[..., 1, 1] = 1 - 2 * (x * x + z * z)
    r[..., 1, 2] = 2 * (y * z - w * x)
    r[..., 2, 0] = 2 * (x * z - w * y)
    r[..., 2, 1] = 2 * (y * z + w * x)
    r[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return r


def _old_angle_one(p: Array, q: Array) -> float:
    d = float(p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3])
    s = -1.0 if d < 0.0 else 1.0
    diff = sum((float(p[i]) - s * float(q[i])) ** 2 for i in range(4))
    summ = sum((float(p[i]) + s * float(q[i])) ** 2 for i in range(4))
    return 4.0 * math.atan2(math.sqrt(diff), math.sqrt(summ))


def _old_slerp(p: Array, q: Array, t: float | Array) -> Array:
    a, b = np.asarray(p, dtype=np.float64), np.asarray(q, dtype=np.float64)
    ts = np.asarray(t, dtype=np.float64)
    tt = ts[..., None]
    sign = -1.0 if float(np.dot(a, b)) < 0.0 else 1.0
    bb = sign * b
    omega = _old_angle_one(a, b) / 2.0
    if omega < 1e-9:
        out = (1.0 - tt) * a + tt * bb
    else:
        so = math.sin(omega)
        out = (np.sin((1.0 - tt) * omega) * a + np.sin(tt * omega) * bb) / so
    out = out / np.linalg.norm(out, axis=-1, keepdims=True)
    out = np.where(tt == 0.0, a, out)
    return np.where(tt == 1.0, b, out)


def _old_interpolate(a: Array, b: Array, t: float | Array) -> Array:
    ts = np.asarray(t, dtype=np.float64)
    pos = a[:3] + ts[..., None] * (b[:3] - a[:3])
    pos = np.where(ts[..., None] == 1.0, b[:3], pos)
    quat = _old_slerp(a[3:7], b[3:7], ts)
    inner = (ts[..., None] != 0.0) & (ts[..., None] != 1.0)
    quat = np.where(inner, _old_canonical(quat), quat)
    return np.concatenate([pos, quat], axis=-1)


def _old_rotation(q: Array) -> Array:
    return _old_to_matrix(q[3:7] / np.linalg.norm(q[3:7]))


def _same(a: object, b: object) -> bool:
    """Equal to the bit (the sign of zero included), shapes too."""
    x, y = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return x.shape == y.shape and x.tobytes() == y.tobytes()


def _quaternions(rng: np.random.Generator, n: int) -> list[Array]:
    """Random unit quaternions and the edge cases: zero components, -0.0, axes, near
    duplicates."""
    out = [q / np.linalg.norm(q) for q in rng.standard_normal((n, 4))]
    edges = [
        [0.0, 1.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [-0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, -1.0],
        [1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [-0.0, -0.0, -0.0, -0.0], [0.0, 0.0, 0.0, 0.0],
        [0.0, -0.6, 0.8, 0.0], [-0.0, 0.0, 0.6, -0.8], [0.5, -0.5, 0.5, -0.5], [-0.5, 0.5, -0.5, 0.5],
    ]
    out += [np.array(e) for e in edges]
    for q in out[:20]:
        w = q.copy()
        w[0] = 0.0
        out.append(w / np.linalg.norm(w))
    return out


def _pairs(rng: np.random.Generator, n: int) -> list[tuple[Array, Array]]:
    qs = [q for q in _quaternions(rng, n) if np.linalg.norm(q) > 0]
    pairs = [(qs[i], qs[(i * 7 + 3) % len(qs)]) for i in range(len(qs))]
    for p in qs[:40]:
        tiny = p + 1e-12 * rng.standard_normal(4)
        pairs += [(p, p.copy()), (p, -p), (p, tiny / np.linalg.norm(tiny)), (p, -tiny / np.linalg.norm(tiny))]
    return pairs


def test_canonical_fast_paths_equal_the_old_one() -> None:
    rng = np.random.default_rng(1)
    qs = _quaternions(rng, 300)
    qs += [np.array([np.nan, -1.0, 0.0, 0.0]), np.array([0.0, np.nan, -1.0, 0.0]), np.array([0.0, 0.0, 0.0, np.nan])]
    for q in qs:
        assert _same(rot.canonical(q), _old_canonical(q)), q
    batch = np.array(qs)
    assert _same(rot.canonical(batch), _old_canonical(batch))
    assert _same(rot.canonical(batch[:300]), _old_canonical(batch[:300]))  # no ties (w = 0)
    assert not (batch[:300, 0] == 0).any()
    stacked = batch[:330].reshape(-1, 3, 4)
    assert _same(rot.canonical(stacked), _old_canonical(stacked))


def test_canonical_of_one_quaternion_is_a_new_array() -> None:
    q = np.array([0.5, 0.5, 0.5, 0.5])
    out = rot.canonical(q)
    out[0] = 9.0
    assert q[0] == 0.5


def test_to_matrix_fast_path_equals_the_old_one() -> None:
    rng = np.random.default_rng(2)
    qs = _quaternions(rng, 300)
    for q in qs:
        assert _same(rot.to_matrix(q), _old_to_matrix(q))
    batch = np.array(qs)
    assert _same(rot.to_matrix(batch), _old_to_matrix(batch))


def test_angle_one_equals_the_old_one() -> None:
    rng = np.random.default_rng(3)
    for p, q in _pairs(rng, 300):
        assert _same(rot.angle_one(p, q), _old_angle_one(p, q)), (p, q)


@pytest.mark.parametrize("ts", [[0.0], [1.0], [0.5], [1e-17], [1.0 - 1e-16], [0.0, 0.25, 1.0]])
def test_slerp_scalar_path_equals_the_old_one_at_edges(ts: list[float]) -> None:
    rng = np.random.default_rng(4)
    for p, q in _pairs(rng, 80):
        for t in ts:
            assert _same(rot.slerp(p, q, t), _old_slerp(p, q, t)), (p, q, t)
        assert _same(rot.slerp(p, q, np.array(ts)), _old_slerp(p, q, np.array(ts)))


def test_slerp_scalar_path_equals_the_old_one_at_random_fractions() -> None:
    rng = np.random.default_rng(5)
    for p, q in _pairs(rng, 300):
        t = float(rng.uniform())
        assert _same(rot.slerp(p, q, t), _old_slerp(p, q, t)), (p, q, t)
        assert _same(rot.slerp_floats(p, q, t, rot.angle_one(p, q)), _old_slerp(p, q, t))


def test_slerp_scalar_path_equals_the_array_path() -> None:
    rng = np.random.default_rng(6)
    for p, q in _pairs(rng, 200):
        ts = np.concatenate([[0.0, 1.0], rng.uniform(size=5)])
        batch = rot.slerp(p, q, ts)
        for k, t in enumerate(ts):
            assert _same(rot.slerp(p, q, float(t)), batch[k])


SPACE = SE3Space(SpaceSettings(lower=(-100.0, -100.0, 0.0), upper=(100.0, 100.0, 200.0), step_size=20.0,
                               step_size_rot=0.15, w_rot=165.0), reach=166.0)


def _states(rng: np.random.Generator, n: int) -> list[tuple[Array, Array]]:
    out = []
    for p, q in _pairs(rng, n):
        a = np.concatenate([rng.uniform(-100, 100, 3), SPACE.from_poses(np.concatenate([[0, 0, 0], p])[None])[0, 3:]])
        b = np.concatenate([rng.uniform(-100, 100, 3), q])
        out.append((a, b))
        out.append((a, np.concatenate([a[:3], q])))  # a pure turn
    return out


def test_interpolate_scalar_path_equals_the_old_one() -> None:
    rng = np.random.default_rng(7)
    for a, b in _states(rng, 150):
        for t in (0.0, 1.0, 0.5, float(rng.uniform()), 1e-300):
            assert _same(SPACE.interpolate(a, b, t), _old_interpolate(a, b, t)), (a, b, t)
        ts = np.concatenate([[0.0, 1.0], rng.uniform(size=4)])
        assert _same(SPACE.interpolate(a, b, ts), _old_interpolate(a, b, ts))


def test_steer_equals_the_old_interpolation() -> None:
    rng = np.random.default_rng(8)
    s = SPACE.settings
    for a, b in _states(rng, 150):
        d = b[:3] - a[:3]
        dp, da = math.sqrt(float(d @ d)), _old_angle_one(a[3:7], b[3:7])
        t = 1.0
        if dp > s.step_size:
            t = s.step_size / dp
        if da > s.step_size_rot:
            t = min(t, s.step_size_rot / da)
        expected = b.copy() if t >= 1.0 else _old_interpolate(a, b, t)
        assert _same(SPACE.steer(a, b), expected)


def test_rotation_of_a_state_equals_the_old_one() -> None:
    rng = np.random.default_rng(9)
    for q in _quaternions(rng, 300):
        if np.linalg.norm(q) == 0:
            continue
        for scale in (1.0, 1.0 + 1e-9, 0.999):
            state = np.concatenate([rng.uniform(-5, 5, 3), scale * q])
            assert _same(SPACE.rotation(state), _old_rotation(state))


def test_distances_equal_the_old_ones() -> None:
    rng = np.random.default_rng(10)
    pairs = _states(rng, 100)
    states = np.array([a for a, _ in pairs] + [b for _, b in pairs])
    for q in states[::17]:
        dp = np.sqrt(np.sum((states[:, :3] - q[:3]) ** 2, axis=1))
        dot = np.clip(np.abs(states[:, 3:7] @ q[3:7]), 0.0, 1.0)
        assert _same(SPACE.distances(states, q), dp + SPACE.settings.w_rot * 2.0 * np.arccos(dot))


def test_interpolate_at_no_fractions_and_at_repeated_ends() -> None:
    rng = np.random.default_rng(11)
    for a, b in _states(rng, 20):
        assert SPACE.interpolate(a, b, np.zeros(0)).shape == (0, 7)
        ts = np.array([1.0, 0.0, 1.0, 0.0, 0.5])
        assert _same(SPACE.interpolate(a, b, ts), _old_interpolate(a, b, ts))
        assert _same(rot.slerp(a[3:7], b[3:7], np.zeros(0)), _old_slerp(a[3:7], b[3:7], np.zeros(0)))


def test_distances_kept_by_placement_are_what_fcl_answers() -> None:
    """A checker that keeps distances by placement answers every motion as a checker
    that keeps none: the same verdicts and the same distances."""
    from pathlib import Path

    from treemission.assemblies.source import problem_source
    from treemission.collision import checker as module
    from treemission.workflow import load_problem

    problem = load_problem(problem_source(Path(__file__).parent.parent / "problems/bent_rod/bent_rod.cfg"))
    keeping = problem.checker(problem.collision_settings())
    forgetting = keeping.fresh()
    forgetting._known = _Forgetful()
    rng = np.random.default_rng(12)
    space = problem.space
    nodes = [space.from_placement(problem.assembly.start)]
    for _ in range(120):
        a = nodes[int(rng.integers(len(nodes)))]
        b = space.steer(a, space.sample(rng))
        assert keeping.is_motion_valid(a, b) == forgetting.is_motion_valid(a, b)
        assert keeping._memo == forgetting._memo
        nodes.append(b)
    assert len(keeping._known) > 0 and len(keeping._known) < module.KNOWN_PLACEMENTS


class _Forgetful(dict):  # type: ignore[type-arg]
    """A store that keeps nothing."""

    def __setitem__(self, key: object, value: object) -> None:
        pass
