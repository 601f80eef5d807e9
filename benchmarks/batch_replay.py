"""Benchmark (not a CI test): frames per second of the C replay against MuJoCo Warp's batch.

For each problem it plans a path (seed 1), densifies it as ``run`` would replay it, and
checks the same frames with the C replay (:func:`treemission.sim.replay.verify_states`)
and as batches of worlds on Warp (:mod:`treemission.sim.batch`): Warp's first launch
(kernel compile, or loading Warp's kernel cache) is timed apart from the replay. Both run
at the clearance cutoffs given (``--cutoff``, mm: Warp reports every geom pair nearer
than the cutoff, so its work grows with it). Prints one line per (problem, model
variant, cutoff) and whether the verdicts agree::

    uv run python benchmarks/batch_replay.py [--problem sm465 --problem problems/peg_in_hole/peg.toml]
        [--variant main --variant mjx] [--cutoff 25 --cutoff 2] [--worlds 512] [--device cpu]

Warp's kernel cache lives in ``~/.cache/warp``; delete it to measure a cold compile.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_PROBLEMS = ("sm465", str(ROOT / "problems" / "peg_in_hole" / "peg.toml"))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problem", action="append", help="sm465 or a problem file (repeatable)")
    parser.add_argument("--variant", action="append", choices=["main", "mjx"], help="model variant (repeatable)")
    parser.add_argument("--cutoff", action="append", type=float, help="clearance cutoff, mm (repeatable)")
    parser.add_argument("--worlds", type=int, default=512, help="frames per Warp launch")
    parser.add_argument("--device", default="cpu", help="Warp device")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)

    from treemission.assemblies.source import problem_source
    from treemission.model.source import AssemblySource
    from treemission.sim import batch
    from treemission.sim.replay import ReplaySettings, replay_states, verify_states
    from treemission.workflow import load_problem, plan, replay_resolution

    for name in args.problem or DEFAULT_PROBLEMS:
        source = AssemblySource(builtin=name) if "/" not in name and "." not in name else problem_source(Path(name))
        problem = load_problem(source)
        planned = plan(problem, args.seed)
        resolution = replay_resolution(problem.collision_settings().clearance)
        for variant in args.variant or ["main", "mjx"]:
            model = problem.model if variant == "main" else problem.mjx_model
            error = problem.decomposition_error if variant == "main" else max(problem.mjx_piece_errors.values())
            states = replay_states(planned.smoothed, problem.space, model, resolution)
            for cutoff in args.cutoff or [25.0, 2.0]:
                settings = ReplaySettings(resolution=resolution, clearance_cutoff=cutoff)
                c = verify_states(states, problem.space, model, settings, decomposition_error_mm=error)
                t0 = time.perf_counter()
                replay = batch.WarpReplay(model, cutoff, settings=batch.WarpSettings(args.device, args.worlds))
                batch.verify_states(states[:1], problem.space, model, settings, warp=replay)
                first = time.perf_counter() - t0
                w = batch.verify_states(states, problem.space, model, settings, decomposition_error_mm=error,
                                        warp=replay)
                gap = float(abs(w.clearance_profile - c.clearance_profile).max())
                print(f"{problem.assembly.name} {variant} cutoff {cutoff:g} mm: {c.frames} frames, "
                      f"C {c.frames_per_second:.0f} frames/s; Warp ({args.device}, {args.worlds} worlds) first "
                      f"launch {first:.1f} s, then {w.frames_per_second:.0f} frames/s "
                      f"({replay.contacts_per_world} contacts/world); verdicts {c.verdict} / {w.verdict}"
                      f"{'' if c.verdict == w.verdict else ' DIFFER'}, largest clearance difference {gap:.4f} mm",
                      flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
