"""Plan time of SE(3) problems on the old code (a git revision) and the new (this tree).

Run: ``uv run python benchmarks/se3_speed.py [--base REV] [--seeds 1 2 3] [--problem FILE ...]``.

The old code is ``src/`` of ``REV`` (default ``ce77ac8``, before the SE(3) fast paths),
exported to a temporary folder; the new code is this tree's ``src/``. Timings on a
shared machine vary with its load, so old and new always run side by side, alternating
which goes first (never trust one absolute time):

* by default in one process: the old package is imported under the name
  ``treemission_old`` (its imports are relative). Per problem and seed both plan
  (``workflow.plan``, the defaults of ``treemission plan``); the script prints the
  medians of plan and smoothing time, the median of the per-seed ratios, and whether
  the raw and smoothed paths are the same to the bit. Then every motion the new
  planner checked for the first seed is checked again, on a fresh checker of each,
  in interleaved rounds: the median time per motion check.
* ``--processes``: each plan in a fresh process (the old code first on
  ``PYTHONPATH``), for figures free of any sharing between the two packages.

``--profile`` instead plans the seeds once on the new code under cProfile and prints the
top of the cumulative and own-time tables.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib
import json
import math
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_PROBLEMS = ("problems/bent_rod/bent_rod.cfg", "problems/ring_on_hook/ring_on_hook.toml")
DEFAULT_BASE = "ce77ac8"


def plan_once(problem_file: str, seed: int, package: str = "treemission") -> dict[str, object]:
    """Plan ``seed`` on ``problem_file`` with ``package``; figures and path hashes."""
    import numpy as np

    problem_source = importlib.import_module(f"{package}.assemblies.source").problem_source
    load_problem = importlib.import_module(f"{package}.workflow").load_problem
    plan = importlib.import_module(f"{package}.workflow.stages").plan

    problem = load_problem(problem_source(Path(problem_file)))
    t0, c0 = time.perf_counter(), time.process_time()
    planned = plan(problem, seed)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    s = planned.stats

    def digest(a: object) -> str:
        return hashlib.sha256(np.ascontiguousarray(a, dtype=np.float64).tobytes()).hexdigest()[:16]

    return {"plan_seconds": s.plan_seconds, "smooth_seconds": s.smooth_seconds, "wall": wall, "cpu": cpu,
            "iterations": s.iterations, "motion_checks": s.plan_motion_checks,
            "collision_checks": s.plan_collision_checks, "fcl": s.plan_fcl_queries,
            "raw": digest(planned.raw), "smoothed": digest(planned.smoothed)}


def worker(problem_file: str, seed: int) -> None:
    import treemission

    out = plan_once(problem_file, seed)
    out["code"] = str(Path(treemission.__file__).resolve().parent)
    print(json.dumps(out))


def export(rev: str, into: Path) -> Path:
    """``src/`` of revision ``rev``, written under ``into``."""
    into.mkdir(parents=True, exist_ok=True)
    archive = into / "src.tar"
    with archive.open("wb") as f:
        subprocess.run(["git", "-C", str(ROOT), "archive", rev, "src"], stdout=f, check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(into, filter="data")
    return into / "src"


def run_worker(src: Path, problem_file: str, seed: int) -> dict[str, object]:
    env = dict(os.environ, PYTHONPATH=str(src))
    done = subprocess.run([sys.executable, __file__, "--worker", problem_file, str(seed)], env=env,
                          capture_output=True, text=True, check=True, cwd=ROOT)
    result: dict[str, object] = json.loads(done.stdout.strip().splitlines()[-1])
    if Path(str(result["code"])) != (src / "treemission").resolve():
        raise RuntimeError(f"the worker ran the code in {result['code']}, not {src}")
    return result


def export_as(rev: str, into: Path, name: str) -> None:
    """``src/treemission`` of ``rev`` as the package ``name`` under ``into``."""
    src = export(rev, into / "export")
    (src / "treemission").rename(into / name)


def motions_of(problem_file: str, seed: int) -> tuple[object, list[tuple[object, object]]]:
    """The new code's problem and every motion (a, b) its planner checks for ``seed``."""
    from treemission.assemblies.source import problem_source
    from treemission.collision.checker import AssemblyChecker
    from treemission.workflow import load_problem
    from treemission.workflow.stages import plan

    problem = load_problem(problem_source(Path(problem_file)))
    seen: list[tuple[object, object]] = []
    original = AssemblyChecker.is_motion_valid

    def record(self: AssemblyChecker, a: object, b: object) -> bool:
        seen.append((a.copy(), b.copy()))  # type: ignore[attr-defined]
        return original(self, a, b)  # type: ignore[arg-type]

    AssemblyChecker.is_motion_valid = record  # type: ignore[method-assign]
    try:
        plan(problem, seed)
    finally:
        AssemblyChecker.is_motion_valid = original  # type: ignore[method-assign]
    return problem, seen


def check_rounds(problem_file: str, seed: int, rounds: int) -> None:
    """Median seconds per motion check, old and new, over the motions of one plan."""
    old_source = importlib.import_module("treemission_old.assemblies.source")
    old_problem = importlib.import_module("treemission_old.workflow").load_problem(
        old_source.problem_source(Path(problem_file)))
    problem, motions = motions_of(problem_file, seed)
    checkers = {"old": old_problem.checker(old_problem.collision_settings()),
                "new": problem.checker(problem.collision_settings())}  # type: ignore[attr-defined]
    times: dict[str, list[float]] = {"old": [], "new": []}
    answers: dict[str, list[bool]] = {}
    for r in range(rounds):
        for which in (("old", "new") if r % 2 == 0 else ("new", "old")):
            checker = checkers[which].fresh()
            if hasattr(checker, "_known"):
                checker._known = {}  # each round starts with no distances kept, as a plan does
            t0 = time.process_time()
            answers[which] = [checker.is_motion_valid(a, b) for a, b in motions]
            times[which].append((time.process_time() - t0) / len(motions))
    a, b = min(times["old"]), min(times["new"])
    same = "the same answers" if answers["old"] == answers["new"] else "DIFFERENT ANSWERS"
    print(f"  {len(motions)} motion checks of seed {seed}, {rounds} rounds each, best: {a * 1e3:.3f} -> "
          f"{b * 1e3:.3f} ms CPU per check  x{b / a:.3f} ({same})", flush=True)
    space_calls(problem.space, old_problem.space, motions)  # type: ignore[attr-defined]


def space_calls(new: object, old: object, motions: list[tuple[object, object]]) -> None:
    """CPU microseconds per call of the space's operations, old and new, best of 7
    interleaved repeats over the first 300 motions."""
    import numpy as np

    pairs = motions[:300]
    ts = np.arange(9) / 8
    work = {
        "steer": lambda sp: [sp.steer(a, b) for a, b in pairs],
        "interpolate (9 fractions)": lambda sp: [sp.interpolate(a, b, ts) for a, b in pairs],
        "interpolate (one fraction)": lambda sp: [sp.interpolate(a, b, 0.3) for a, b in pairs],
        "turn": lambda sp: [sp.turn(a, b) for a, b in pairs],
        "rotation": lambda sp: [sp.rotation(a) for a, _ in pairs],
        "rotations (9 states)": lambda sp: [sp.rotations(np.stack([a] * 9)) for a, _ in pairs],
    }
    for name, fn in work.items():
        best = {"old": math.inf, "new": math.inf}
        for r in range(7):
            for which, sp in (("old", old), ("new", new)) if r % 2 == 0 else (("new", new), ("old", old)):
                t0 = time.process_time()
                fn(sp)
                best[which] = min(best[which], (time.process_time() - t0) / len(pairs))
        o, n = best["old"], best["new"]
        print(f"    {name:27s} {o * 1e6:7.1f} -> {n * 1e6:7.1f} us  x{n / o:.3f}")


def in_process(base: str, problems: list[str], seeds: list[int], rounds: int) -> None:
    print(f"load average {os.getloadavg()[0]:.2f}; old = {base} (as treemission_old), new = this tree; one process")
    with tempfile.TemporaryDirectory() as tmp:
        export_as(base, Path(tmp), "treemission_old")
        sys.path.insert(0, tmp)
        import treemission.workflow.stages  # noqa: F401
        importlib.import_module("treemission_old.workflow.stages")
        for problem in problems:
            old: list[dict[str, object]] = []
            new: list[dict[str, object]] = []
            for k, seed in enumerate(seeds):
                order = (("treemission_old", old), ("treemission", new))
                for package, rows in (order if k % 2 == 0 else order[::-1]):
                    rows.append(plan_once(problem, seed, package))
                o, n = old[-1], new[-1]
                same = o["raw"] == n["raw"] and o["smoothed"] == n["smoothed"]
                print(f"  {Path(problem).name} seed {seed}: plan {o['plan_seconds']:.2f} -> {n['plan_seconds']:.2f} s, "
                      f"{n['iterations']} iterations, {n['motion_checks']} motion checks, paths "
                      f"{'identical' if same else 'DIFFER'}", flush=True)
            summary(problem, old, new)
            check_rounds(problem, seeds[0], rounds)


def summary(problem: str, old: list[dict[str, object]], new: list[dict[str, object]]) -> None:
    print(f"{Path(problem).name}: medians over {len(old)} seeds (old -> new, new/old)")
    for key in ("plan_seconds", "cpu", "smooth_seconds"):
        a, b = median(old, key), median(new, key)
        print(f"  {key:15s} {a:8.3f} -> {b:8.3f} s   x{b / a:.3f}")
    per_old = statistics.median(float(r["plan_seconds"]) / float(r["motion_checks"]) for r in old)  # type: ignore[arg-type]
    per_new = statistics.median(float(r["plan_seconds"]) / float(r["motion_checks"]) for r in new)  # type: ignore[arg-type]
    print(f"  plan seconds per motion check {per_old * 1e3:8.3f} -> {per_new * 1e3:8.3f} ms  x{per_new / per_old:.3f}")
    ratios = [float(n["plan_seconds"]) / float(o["plan_seconds"]) for o, n in zip(old, new, strict=True)]  # type: ignore[arg-type]
    print(f"  median of the per-seed ratios of plan time (new/old): x{statistics.median(ratios):.3f}")
    print(f"  iterations {median(old, 'iterations'):.0f} -> {median(new, 'iterations'):.0f}, motion checks "
          f"{median(old, 'motion_checks'):.0f} -> {median(new, 'motion_checks'):.0f}")
    same = sum(o["raw"] == n["raw"] and o["smoothed"] == n["smoothed"] for o, n in zip(old, new, strict=True))
    print(f"  identical paths: {same} of {len(old)} seeds")


def median(rows: list[dict[str, object]], key: str) -> float:
    return statistics.median(float(r[key]) for r in rows)  # type: ignore[arg-type]


def compare(base: str, problems: list[str], seeds: list[int]) -> None:
    print(f"load average {os.getloadavg()[0]:.2f}; old = {base}, new = this tree")
    with tempfile.TemporaryDirectory() as tmp:
        old_src, new_src = export(base, Path(tmp)), ROOT / "src"
        for problem in problems:
            old: list[dict[str, object]] = []
            new: list[dict[str, object]] = []
            for k, seed in enumerate(seeds):
                order = ((old_src, old), (new_src, new)) if k % 2 == 0 else ((new_src, new), (old_src, old))
                for src, rows in order:
                    rows.append(run_worker(src, problem, seed))
                o, n = old[-1], new[-1]
                same = o["raw"] == n["raw"] and o["smoothed"] == n["smoothed"]
                print(f"  {Path(problem).name} seed {seed}: plan {o['plan_seconds']:.2f} -> {n['plan_seconds']:.2f} s, "
                      f"{n['iterations']} iterations, {n['motion_checks']} motion checks, paths "
                      f"{'identical' if same else 'DIFFER'}", flush=True)
            summary(problem, old, new)


def profile(problems: list[str], seeds: list[int]) -> None:
    import cProfile
    import pstats

    import treemission.workflow.stages  # noqa: F401  (imports are not what is profiled)

    prof = cProfile.Profile()
    for problem in problems:
        for seed in seeds:
            prof.enable()
            plan_once(problem, seed)
            prof.disable()
    stats = pstats.Stats(prof)
    stats.sort_stats("cumulative").print_stats(35)
    stats.sort_stats("tottime").print_stats(25)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worker", nargs=2, metavar=("PROBLEM", "SEED"), help=argparse.SUPPRESS)
    parser.add_argument("--base", default=DEFAULT_BASE, help="git revision of the old code")
    parser.add_argument("--problem", action="append", help="SE(3) problem file (repeatable)")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    parser.add_argument("--profile", action="store_true", help="profile the new code instead")
    parser.add_argument("--processes", action="store_true", help="each plan in a process of its own")
    parser.add_argument("--rounds", type=int, default=5, help="rounds of the motion-check replay")
    args = parser.parse_args()
    if args.worker:
        worker(args.worker[0], int(args.worker[1]))
        return
    problems = args.problem or list(DEFAULT_PROBLEMS)
    if args.profile:
        profile(problems, args.seeds)
    elif args.processes:
        compare(args.base, problems, args.seeds)
    else:
        in_process(args.base, problems, args.seeds, args.rounds)


if __name__ == "__main__":
    main()
