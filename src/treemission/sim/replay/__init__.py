"""Verification in MuJoCo, for any assembly and any state space.

- :mod:`.body`: :class:`MovingBody`, the model's moving body (body id, free-joint qpos
  address, reach, states to qpos), shared by replay and rendering.
- :mod:`.clearance`: the pruned per-frame clearance search between the moving body's
  collision geoms and every other collision geom.
- :mod:`.kinematic`: :func:`verify_path` / :func:`verify_states`, the kinematic replay and
  its report.
- :mod:`.dynamic`: :func:`drive_path`, the driven replay (the part pulled along the path
  by the driven scene's mocap body, with gravity and contacts) and its report.
- :mod:`.kinematic` also gives :func:`report_of`, the report of any backend's
  :class:`FrameResults`.
"""

from __future__ import annotations

from .body import MovingBody, body_reach_mm, state_qpos
from .dynamic import DriveReport, DriveSettings, drive_path
from .kinematic import (
    REPORT_FORMAT,
    FrameResults,
    Penetration,
    ReplaySettings,
    VerificationReport,
    check_budget,
    decomposition_text,
    replay_frames,
    replay_space,
    replay_states,
    report_of,
    verify_path,
    verify_states,
)

__all__ = ["REPORT_FORMAT", "DriveReport", "DriveSettings", "FrameResults", "MovingBody", "Penetration",
           "ReplaySettings", "VerificationReport", "body_reach_mm", "check_budget", "decomposition_text", "drive_path",
           "replay_frames", "replay_space", "replay_states", "report_of", "state_qpos", "verify_path", "verify_states"]
