"""Plan time of SE(3) problems on the old code (a git revision) and the new (this tree).

Run: ``uv run python benchmarks/se3_speed.py [--base REV] [--seeds 1 2 3] [--problem FILE ...]``.

The old code is ``src/`` of ``REV`` (default ``ce77ac8``, before the SE(3) fast paths),
exported to a temporary folder and put first on ``PYTHONPATH`` of a worker process; the
new code is this tree's ``src/``. For each problem and seed the two run one after the
other in fresh processes, old and new alternating which goes first, so that the load of
a shared machine falls on both alike (never trust one absolute time). Each worker plans
one seed (``workflow.plan``, the CLI's defaults) and reports plan and smoothing seconds,
iterations, motion checks and a hash of the raw and smoothed paths. The script prints,
per problem, the medians of both and their ratio, the time per motion check (plan
seconds / motion checks), and whether old and new gave the same paths (bit for bit).

``--profile`` instead plans the seeds once on the new code under cProfile and prints the
top of the cumulative and own-time tables.
"""

from __future__ import annotations

import argparse
import hashlib
import json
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


def plan_once(problem_file: str, seed: int) -> dict[str, object]:
    """Plan ``seed`` on ``problem_file`` with the code on the path; figures and path hashes."""
    import numpy as np

    from treemission.assemblies.source import problem_source
    from treemission.workflow import load_problem
    from treemission.workflow.stages import plan

    problem = load_problem(problem_source(Path(problem_file)))
    t0 = time.perf_counter()
    planned = plan(problem, seed)
    wall = time.perf_counter() - t0
    s = planned.stats

    def digest(a: object) -> str:
        return hashlib.sha256(np.ascontiguousarray(a, dtype=np.float64).tobytes()).hexdigest()[:16]

    return {"plan_seconds": s.plan_seconds, "smooth_seconds": s.smooth_seconds, "wall": wall,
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
            print(f"{Path(problem).name}: medians over {len(seeds)} seeds (old -> new, new/old)")
            for key in ("plan_seconds", "smooth_seconds"):
                a, b = median(old, key), median(new, key)
                print(f"  {key:15s} {a:8.3f} -> {b:8.3f} s   x{b / a:.3f}")
            per_old = statistics.median(float(r["plan_seconds"]) / float(r["motion_checks"]) for r in old)  # type: ignore[arg-type]
            per_new = statistics.median(float(r["plan_seconds"]) / float(r["motion_checks"]) for r in new)  # type: ignore[arg-type]
            print(f"  per motion check {per_old * 1e3:8.3f} -> {per_new * 1e3:8.3f} ms  x{per_new / per_old:.3f}")
            print(f"  iterations {median(old, 'iterations'):.0f} -> {median(new, 'iterations'):.0f}, motion checks "
                  f"{median(old, 'motion_checks'):.0f} -> {median(new, 'motion_checks'):.0f}")
            same = sum(o["raw"] == n["raw"] and o["smoothed"] == n["smoothed"] for o, n in zip(old, new, strict=True))
            print(f"  identical paths: {same} of {len(seeds)} seeds")


def profile(problems: list[str], seeds: list[int]) -> None:
    import cProfile
    import pstats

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
    args = parser.parse_args()
    if args.worker:
        worker(args.worker[0], int(args.worker[1]))
        return
    problems = args.problem or list(DEFAULT_PROBLEMS)
    if args.profile:
        profile(problems, args.seeds)
    else:
        compare(args.base, problems, args.seeds)


if __name__ == "__main__":
    main()
