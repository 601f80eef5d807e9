"""Batch verification: a replay's frames checked many at a time, as a batch of worlds.

The kinematic replay (:mod:`treemission.sim.replay`) checks one frame after another with
MuJoCo's C library. Here the same frames (the same densified states, the same free-joint
qpos) go to MuJoCo Warp as a batch of worlds, one frame per world; Warp runs kinematics
and collision detection only (nothing is integrated) and the contacts it reports become
the same per-frame results and, through :func:`treemission.sim.replay.report_of`, the
same report and verdict as the C replay's.

- :mod:`.warp`: :class:`WarpReplay` (a model put on a Warp device) and
  :func:`verify_states` / :func:`verify_path` (the replay on it).

MuJoCo Warp (``mujoco-warp``, ``warp-lang``) is the optional extra ``warp``; it is
imported when first used, and its absence is an :class:`~treemission.errors.InputError`.
"""

from __future__ import annotations

from .warp import WarpReplay, WarpSettings, check_warp, verify_path, verify_states, warp_available

__all__ = ["WarpReplay", "WarpSettings", "check_warp", "verify_path", "verify_states", "warp_available"]
