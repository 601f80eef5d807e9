"""The kinematic replay on MuJoCo Warp: many frames in one launch, one frame per world.

:class:`WarpReplay` puts a copy of a MuJoCo model on a Warp device (``"cpu"`` here, a
CUDA device where there is one: the same code) with every geom's and every explicit
pair's contact margin set to the replay's clearance cutoff, so that Warp's collision
detection reports, besides every penetrating contact, every pair of geoms nearer than
the cutoff with its signed distance. Per frame the contacts between the moving body and
anything else give what the C replay finds with ``mj_collision`` and
``mj_geomDistance``: the penetrating contacts (distance < 0) and the smallest signed
distance below the cutoff (the clearance) with its geom pair. Frames go to the device
``worlds`` at a time (the last batch padded with its own last frame); a batch whose
contacts or candidate pairs overflow the contact buffer is run again with a larger one,
(as is one that overflows Warp's own buffers of candidate pairs and CCD contacts), so
no contact is dropped; one that overflows a buffer of fixed size (EPA's horizon) is an
error.

The penetrating contacts and the verdict's inputs are the same as the C replay's, but the
numbers are Warp's: it computes in single precision, and the distance it reports for two
separated geoms within the margin comes from its own narrowphase, not from
``mj_geomDistance``, so a clearance of some mm may differ from the C replay's by more than
rounding (``benchmarks/batch_replay.py`` prints the largest difference of each run).
"""

from __future__ import annotations

import importlib
import time
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...errors import InputError, ModelError
from ...spaces import MotionSpace, densify
from ...spaces.base import Array
from ...units import mm_to_m
from ..replay import FrameResults, MovingBody, ReplaySettings, VerificationReport, check_budget, replay_space, report_of
from ..replay.clearance import geom_sets

EXTRA = "warp"
"""The optional extra that installs MuJoCo Warp."""
GROWTH = 1.5
"""How much room a contact buffer gets beyond the contacts that overflowed it."""


def _modules() -> tuple[Any, Any]:
    """``warp`` and ``mujoco_warp``, imported (Warp's per-kernel messages switched off);
    :class:`InputError` when they are not installed."""
    try:
        wp = importlib.import_module("warp")
        mjw = importlib.import_module("mujoco_warp")
    except ImportError as exc:
        raise InputError(f"batch verification on Warp needs MuJoCo Warp: install treemission's optional extra "
                         f"'{EXTRA}' (PyPI mujoco-warp and warp-lang) ({exc})") from exc
    wp.config.quiet = True  # no banner
    wp.config.log_level = wp.LOG_WARNING  # no line per kernel module loaded
    return wp, mjw


def check_warp() -> None:
    """:class:`InputError` (one line, naming the extra to install) unless MuJoCo Warp can
    be imported."""
    _modules()


def warp_available() -> bool:
    """True when MuJoCo Warp (``mujoco_warp`` and ``warp``) can be imported."""
    try:
        _modules()
    except InputError:
        return False
    return True


@dataclass(frozen=True)
class WarpSettings:
    """``device``: the Warp device (``"cpu"``, ``"cuda:0"``); ``worlds``: frames per launch
    (the batch's worlds); ``contacts_per_world``: the contact buffer's first size per
    world (it grows when a batch overflows it)."""

    device: str = "cpu"
    worlds: int = 512
    contacts_per_world: int = 64

    def __post_init__(self) -> None:
        if isinstance(self.worlds, bool) or not isinstance(self.worlds, int) or self.worlds < 1:
            raise InputError(f"a Warp batch needs at least 1 world, got {self.worlds!r}")
        if isinstance(self.contacts_per_world, bool) or not isinstance(self.contacts_per_world, int) \
                or self.contacts_per_world < 1:
            raise InputError("contacts_per_world must be a whole number of at least 1, "
                             f"got {self.contacts_per_world!r}")


class WarpReplay:
    """``model`` put on a Warp device, ready to check batches of frames of its moving body
    (``body``; None: the model's only free-jointed body) with clearances resolved up to
    ``cutoff_mm``. Building it compiles nothing; the first :meth:`frames` call compiles
    Warp's kernels (cached on disk by Warp for later processes)."""

    def __init__(self, model: mujoco.MjModel, cutoff_mm: float, body: str | None = None,
                 settings: WarpSettings | None = None) -> None:
        self.settings = settings or WarpSettings()
        self._wp, self._mjw = _modules()
        if model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT:
            raise ModelError("contacts are disabled in the model (option/flag contact); cannot verify")
        self.model = model
        self.moving = MovingBody.of(model, body)
        sets = geom_sets(model, self.moving)  # checks that only the moving body moves
        self.cutoff = float(mm_to_m(cutoff_mm))
        ours = np.zeros(model.ngeom, dtype=bool)
        ours[list(self.moving.collision_geoms)] = True
        self._ours = ours
        self._others = np.zeros(model.ngeom, dtype=bool)
        self._others[sets.other] = True
        host = model.__copy__()
        host.geom_margin[:] = self.cutoff
        host.geom_gap[:] = 0.0
        host.pair_margin[:] = self.cutoff
        host.pair_gap[:] = 0.0
        self._host = host
        try:
            self._device = self._wp.get_device(self.settings.device)
        except (ValueError, RuntimeError) as exc:
            raise InputError(f"Warp has no device {self.settings.device!r} here ({exc})") from exc
        with self._wp.ScopedDevice(self._device):
            self._m = self._mjw.put_model(host)
        self._per_world = self.settings.contacts_per_world
        kinds = self._mjw.OverflowType
        self._growable = int(kinds.BROADPHASE | kinds.NARROWPHASE | kinds.CCD)
        self._fixed = int(kinds.EPA_HORIZON | kinds.HFIELD)
        self._data: Any = None
        self._qpos = np.tile(host.qpos0, (self.settings.worlds, 1))

    @property
    def contacts_per_world(self) -> int:
        """The contact buffer's current size per world."""
        return self._per_world

    def _make_data(self) -> Any:
        with self._wp.ScopedDevice(self._device):
            return self._mjw.make_data(self._host, nworld=self.settings.worlds, nconmax=self._per_world)

    def _launch(self, qpos: Array) -> tuple[Array, NDArray[np.int64], NDArray[np.int64]]:
        """Contacts (dist m, geom pairs (k, 2), world) of one batch of up to ``worlds``
        free-joint qpos (b, 7), growing the buffer until nothing overflows."""
        b, adr = qpos.shape[0], self.moving.qpos_adr
        self._qpos[:b, adr:adr + 7] = qpos
        self._qpos[b:, adr:adr + 7] = qpos[-1]
        while True:
            if self._data is None:
                self._data = self._make_data()
            d = self._data
            with self._wp.ScopedDevice(self._device):
                d.qpos.assign(self._qpos.astype(np.float32))
                d.overflow.zero_()
                self._mjw.kinematics(self._m, d)
                self._mjw.collision(self._m, d)
                found = int(d.nacon.numpy()[0])
                candidates = int(d.ncollision.numpy()[0])
                flags = int(np.bitwise_or.reduce(d.overflow.numpy()))
            if flags & self._fixed:
                raise ModelError(f"MuJoCo Warp's collision detection overflowed a buffer of fixed size "
                                 f"({self._mjw.OverflowType(flags & self._fixed).name}); its contacts are not "
                                 "complete: use the C replay")
            if max(found, candidates) <= d.naconmax and not flags & self._growable:
                break
            need = max(found, candidates) / self.settings.worlds
            self._per_world = int(np.ceil(max(need * GROWTH, 2 * self._per_world)))
            self._data = None
        dist = d.contact.dist.numpy()[:found].astype(np.float64)
        geom = d.contact.geom.numpy()[:found].astype(np.int64)
        world = d.contact.worldid.numpy()[:found].astype(np.int64)
        keep = world < b
        return dist[keep], geom[keep], world[keep]

    def frames(self, qpos: ArrayLike) -> FrameResults:
        """Per-frame results of the moving body's free-joint qpos (n, 7): clearance (m,
        capped at the cutoff) and its pair, and the penetrating contacts."""
        qpos = np.asarray(qpos, dtype=np.float64)
        n = qpos.shape[0]
        clearance = np.full(n, self.cutoff)
        nearest: list[tuple[int, int] | None] = [None] * n
        hits: dict[int, list[tuple[float, int, int]]] = {}
        step = self.settings.worlds
        for start in range(0, n, step):
            dist, geom, world = self._launch(qpos[start:start + step])
            g1, g2 = geom[:, 0], geom[:, 1]
            flip = ~self._ours[g1]
            mine, other = np.where(flip, g2, g1), np.where(flip, g1, g2)
            keep = self._ours[mine] & self._others[other] & (dist < self.cutoff)
            dist, mine, other, frame = dist[keep], mine[keep], other[keep], world[keep] + start
            order = np.lexsort((other, mine, dist, frame))
            dist, mine, other, frame = dist[order], mine[order], other[order], frame[order]
            first = np.flatnonzero(np.diff(frame, prepend=-1))
            for k in first:
                i = int(frame[k])
                clearance[i], nearest[i] = dist[k], (int(mine[k]), int(other[k]))
            for k in np.flatnonzero(dist < 0.0):
                hits.setdefault(int(frame[k]), []).append((-float(dist[k]), int(mine[k]), int(other[k])))
        return FrameResults(clearance, tuple(nearest), hits)


def verify_states(states: ArrayLike, space: MotionSpace, model: mujoco.MjModel,
                  settings: ReplaySettings | None = None, decomposition_error_mm: float = 0.0,
                  body: str | None = None, warp: WarpSettings | WarpReplay | None = None) -> VerificationReport:
    """:func:`treemission.sim.replay.verify_states` on MuJoCo Warp: check states (n, dim)
    of ``space`` as they are, all frames of a batch in one launch. ``warp``: the device
    and batch settings, or a :class:`WarpReplay` already built for ``model`` (its cutoff
    must be ``settings.clearance_cutoff``)."""
    settings = ReplaySettings() if settings is None else settings
    states = np.asarray(states, dtype=np.float64)
    if states.ndim != 2 or states.shape[0] == 0:
        raise ValueError("no states to verify")
    replay = warp if isinstance(warp, WarpReplay) else WarpReplay(model, settings.clearance_cutoff, body, warp)
    if replay.model is not model or replay.cutoff != float(mm_to_m(settings.clearance_cutoff)):
        raise ValueError("the WarpReplay was built for another model or clearance cutoff")
    start = time.perf_counter()
    found = replay.frames(replay.moving.qpos(space, states))
    return report_of(found, states, space, model, settings, time.perf_counter() - start, decomposition_error_mm,
                     replay.moving.name, backend=f"warp:{replay.settings.device}")


def verify_path(waypoints: Array, space: MotionSpace, model: mujoco.MjModel,
                settings: ReplaySettings | None = None, decomposition_error_mm: float = 0.0,
                body: str | None = None, warp: WarpSettings | WarpReplay | None = None) -> VerificationReport:
    """:func:`treemission.sim.replay.verify_path` on MuJoCo Warp: the waypoint path (k,
    dim) densified as the C replay densifies it, then :func:`verify_states`."""
    settings = ReplaySettings() if settings is None else settings
    moving = MovingBody.of(model, body)
    waypoints = np.asarray(waypoints, dtype=np.float64)
    check_budget(waypoints, space, settings, model, moving.name)
    states = densify(replay_space(space, moving), waypoints, settings.resolution)
    return verify_states(states, space, model, settings, decomposition_error_mm, moving.name, warp)


__all__ = ["EXTRA", "WarpReplay", "WarpSettings", "check_warp", "verify_path", "verify_states", "warp_available"]
