"""Both model variants replay every proven path of every committed problem (issue 18,
item 2): a path treemission plans and the main model's replay verifies is replayed,
frame for frame, in the MJX variant (``scene_mjx.xml``: merged pieces, contacts through
explicit pairs only), and penetrates nowhere deeper than the MJX variant's stated piece
error. The maze's plan takes minutes, so the path treemission proved for it is committed
and replayed here. Each problem plans and replays twice, a few seconds or more: slow."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from treemission.assemblies.source import problem_source
from treemission.model.source import AssemblySource
from treemission.sim.replay import ReplaySettings, VerificationReport, replay_states, verify_states
from treemission.workflow import Problem, load_problem, plan, replay_resolution, verify

PROBLEMS = Path(__file__).resolve().parents[1] / "problems"
FILES = {
    "sm465": None,
    "peg_in_hole": "peg_in_hole/peg.toml",
    "ring_on_hook": "ring_on_hook/ring_on_hook.toml",
    "bent_rod": "bent_rod/bent_rod.cfg",
    **{name: f"{name}/{name}.cfg" for name in ("window", "cubicles", "twist", "tubes", "house")},
}
SEEDS = range(1, 5)
"""Seeds tried in turn until the main model proves the path (the bent rod keeps 0.22 mm of
clearance against collision pieces 0.33 mm off its meshes: most of its paths are
inconclusive in MuJoCo, seed 2's is verified)."""


def _proven(problem: Problem) -> tuple[np.ndarray, ReplaySettings, VerificationReport]:
    """The first proven path (smoothed waypoints) over :data:`SEEDS`, its replay settings
    (``run``'s spacing for the problem's clearance) and the main model's report."""
    settings = ReplaySettings(resolution=replay_resolution(problem.collision_settings().clearance))
    for seed in SEEDS:
        planned = plan(problem, seed)
        report = verify(problem, planned, settings)
        if report.ok:
            return np.asarray(planned.smoothed, dtype=np.float64), settings, report
    raise AssertionError(f"no seed of {list(SEEDS)} gives a path the main model verifies")


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(FILES))
def test_the_mjx_variant_replays_a_proven_path_within_its_stated_piece_error(name: str) -> None:
    file = FILES[name]
    problem = load_problem(AssemblySource(builtin=name) if file is None else problem_source(PROBLEMS / file))
    path, settings, main = _proven(problem)
    _replays_within_its_error(problem, path, settings, main)


@pytest.mark.slow
def test_the_mjx_variant_replays_the_maze_path_treemission_proved() -> None:
    """The maze's plan takes minutes, so its proven path is committed
    (``tests/data/maze_proven_path.json``, seed 1, 268 050 iterations): the main model
    verifies it here, and the MJX variant replays it within its stated error."""
    import dataclasses

    from treemission.io.pathfile import load_path

    recorded = load_path(Path(__file__).parent / "data" / "maze_proven_path.json").plan
    # the file names the problem where it was planned; its bytes and meshes are checked here
    source = dataclasses.replace(recorded.source, problem=PROBLEMS / "maze" / "maze.toml")
    problem = load_problem(source)
    settings = ReplaySettings(resolution=replay_resolution(recorded.clearance))
    main = verify(problem, dataclasses.replace(recorded, source=problem.source), settings)
    assert main.ok, main.failure_message()
    _replays_within_its_error(problem, np.asarray(recorded.smoothed, dtype=np.float64), settings, main)


def _replays_within_its_error(problem: Problem, path: np.ndarray, settings: ReplaySettings,
                              main: VerificationReport) -> None:
    model = problem.mjx_model
    assert not np.any(model.geom_contype | model.geom_conaffinity)  # pairs only
    if not problem.assembly.static and problem.assembly.floor is None:
        assert model.npair == 0  # the last step of a sequence with nothing left: nothing to collide with
        return
    assert model.npair > 0
    errors = problem.mjx_piece_errors
    stated = max(errors.values())
    states = replay_states(path, problem.space, problem.model, settings.resolution)
    assert np.array_equal(states, replay_states(path, problem.space, model, settings.resolution))
    mjx = verify_states(states, problem.space, model, settings, decomposition_error_mm=stated)
    assert mjx.frames == main.frames
    assert mjx.verdict != "penetration", mjx.failure_message()
    if mjx.deepest is not None:
        assert mjx.deepest.depth <= stated
    assert mjx.clearance_profile[0] > -stated  # the start overlaps nothing beyond the error either
    if stated == 0.0:
        assert mjx.ok, mjx.failure_message()
    # the MJX variant's contacts really are checked: a distance between its pieces lies
    # within the two parts' errors of the same distance between the main model's
    moving = problem.assembly.moving.name
    bound = errors[moving] + max(v for k, v in errors.items() if k != moving) + 2.0 * problem.decomposition_error
    both = ~(mjx.clearance_capped | main.clearance_capped)
    assert np.all(np.abs(mjx.clearance_profile[both] - main.clearance_profile[both]) <= bound + 1e-6)


SEQUENCES = ("box_lid_peg", "pin_brackets", "ring_stack", "burr")
"""The committed problems with several removable parts: every step of their sequence."""


@pytest.mark.slow
@pytest.mark.parametrize("name", SEQUENCES)
def test_the_mjx_variant_replays_every_step_of_a_committed_sequence(name: str) -> None:
    from treemission.workflow.sequence import load_disassembly, plan_sequence

    dp = load_disassembly(problem_source(PROBLEMS / name / f"{name}.toml"))
    result = plan_sequence(dp, 1, blocking=False)
    assert result.complete
    for step in result.steps:
        problem = dp.stage(step.part, step.present)
        settings = ReplaySettings(resolution=replay_resolution(problem.collision_settings().clearance))
        main = verify(problem, step.plan, settings)
        assert main.ok, f"{step.part}: {main.failure_message()}"
        _replays_within_its_error(problem, np.asarray(step.plan.smoothed, dtype=np.float64), settings, main)
