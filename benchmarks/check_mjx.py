"""Check script (not a CI test): how MJX takes a model folder's scenes.

For each scene it measures, in a fresh subprocess, ``mjx.put_model`` and the first jitted
``mjx.step`` from the scene's first keyframe (compile and run): wall time (s) and the
process's peak resident memory (GB), plus the candidate geom pairs and contact slots
MJX allocates. A watchdog ends a measurement whose resident memory passes the limit
(default 8 GB) and reports it as stopped.

Needs MJX and JAX, which treemission does not depend on::

    uv run --with mujoco-mjx --with 'jax[cpu]' python benchmarks/check_mjx.py [FOLDER] [--scene NAME ...]

FOLDER defaults to ``models/sm465``; scenes default to ``scene_mjx.xml`` and ``scene.xml``;
``--batch N`` measures a step ``jax.vmap``-ed over N worlds instead.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

GB = 1024**3
_PAGE = os.sysconf("SC_PAGE_SIZE")


def _rss() -> int:
    """Resident memory of this process, bytes."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * _PAGE


def _watch(limit: int, peak: list[int]) -> None:
    """Poll the resident memory every 50 ms; past ``limit`` print a stop record and exit."""
    while True:
        rss = _rss()
        peak[0] = max(peak[0], rss)
        if rss > limit:
            print(json.dumps({"stopped": f"resident memory passed {limit / GB:.1f} GB"}), flush=True)
            os._exit(3)
        time.sleep(0.05)


def measure(scene: Path, limit: int, batch: int = 0) -> dict[str, object]:
    """Measure one scene in this process (run by the subprocess); with ``batch`` > 0 the
    jitted step is ``jax.vmap``-ed over that many copies of the data (a batch of worlds)."""
    peak = [0]
    threading.Thread(target=_watch, args=(limit, peak), daemon=True).start()
    import jax
    import mujoco
    from mujoco import mjx

    model = mujoco.MjModel.from_xml_path(str(scene))
    data = mujoco.MjData(model)
    if model.nkey:
        mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    out: dict[str, object] = {"scene": scene.name, "ngeom": model.ngeom, "npair": model.npair,
                              "rss_before_gb": _rss() / GB}
    t0 = time.perf_counter()
    mx = mjx.put_model(model)
    dx = mjx.put_data(model, data)
    jax.block_until_ready(mx)
    out["put_model_s"] = time.perf_counter() - t0
    out["peak_after_put_model_gb"] = max(peak[0], _rss()) / GB
    out["contact_slots"] = int(dx._impl.contact.dist.shape[0]) if hasattr(dx, "_impl") else int(dx.ncon)
    step = jax.jit(mjx.step)
    if batch:
        dx = jax.tree_util.tree_map(lambda x: jax.numpy.stack([x] * batch), dx)
        step = jax.jit(jax.vmap(mjx.step, in_axes=(None, 0)))
    out["batch"] = batch
    t0 = time.perf_counter()
    dx = step(mx, dx)
    jax.block_until_ready(dx)
    out["first_step_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    dx = step(mx, dx)
    jax.block_until_ready(dx)
    out["second_step_s"] = time.perf_counter() - t0
    out["peak_gb"] = max(peak[0], _rss()) / GB
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", nargs="?", type=Path, default=Path("models/sm465"))
    parser.add_argument("--scene", action="append", help="scene file in the folder (repeatable)")
    parser.add_argument("--limit-gb", type=float, default=8.0, help="stop a measurement above this resident memory")
    parser.add_argument("--batch", type=int, default=0, help="vmap the step over this many worlds (0: no vmap)")
    parser.add_argument("--one", type=Path, help=argparse.SUPPRESS)  # the subprocess's own scene
    args = parser.parse_args(argv)
    limit = int(args.limit_gb * GB)
    if args.one:
        print(json.dumps(measure(args.one, limit, args.batch)), flush=True)
        return 0
    failed = False
    for name in args.scene or ["scene_mjx.xml", "scene.xml"]:
        scene = args.folder / name
        proc = subprocess.run([sys.executable, __file__, "--one", str(scene), "--limit-gb", str(args.limit_gb),
                               "--batch", str(args.batch)], capture_output=True, text=True)
        lines = [line for line in proc.stdout.splitlines() if line.startswith("{")]
        if proc.returncode or not lines:
            failed = True
            detail = json.loads(lines[-1]).get("stopped") if lines else proc.stderr.strip().splitlines()[-1:]
            print(f"{name}: failed ({detail})")
            continue
        r = json.loads(lines[-1])
        worlds = f", a vmapped batch of {r['batch']}" if r["batch"] else ""
        print(f"{name}{worlds}: {r['ngeom']} geoms, {r['npair']} explicit pairs, {r['contact_slots']} contact slots; "
              f"put_model {r['put_model_s']:.2f} s (peak {r['peak_after_put_model_gb']:.2f} GB); first jitted step "
              f"{r['first_step_s']:.1f} s, second {r['second_step_s'] * 1e3:.1f} ms; "
              f"peak resident {r['peak_gb']:.2f} GB")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
