"""Ctrl-C always ends a command with exit 130, ``treemission: interrupted`` and no
half-written file, also when a library swallows the KeyboardInterrupt."""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from treemission.cli import app as cli
from treemission.cli import commands
from treemission.cli.interrupt import EXIT_CODE, InterruptGuard
from treemission.io.pathfile import load_path

DELAYS_S = (0.3, 0.8, 1.3, 1.8, 2.5)
"""When SIGINT is sent after the start: in the imports (trimesh swallows it there), in
building the collision models, in planning, and around the end of the command."""


def _plan_interrupted_after(delay: float, out: Path, sig: int = signal.SIGINT) -> subprocess.CompletedProcess[str]:
    proc = subprocess.Popen([sys.executable, "-m", "treemission.cli", "plan", "--seed", "1", "--out-dir", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(delay)
    proc.send_signal(sig)  # does nothing if the command has already finished
    stdout, stderr = proc.communicate(timeout=300)
    return subprocess.CompletedProcess(proc.args, proc.returncode, stdout, stderr)


@pytest.mark.slow
@pytest.mark.parametrize("delay", DELAYS_S)
def test_sigint_at_any_moment_ends_plan_with_130(delay: float, tmp_path: Path) -> None:
    out = tmp_path / "out"
    done = _plan_interrupted_after(delay, out)
    files = sorted(p.name for p in out.iterdir()) if out.exists() else []
    assert "Traceback" not in done.stderr, done.stderr
    if done.returncode == 0:  # it had finished before the signal came: a complete path file
        assert files == ["manifest.json", "path.json"]
        assert load_path(out / "path.json").plan.smoothed.shape[0] >= 2
        return
    assert done.returncode == EXIT_CODE, done.stderr
    assert done.stderr.strip().splitlines()[-1] == "treemission: interrupted"
    assert set(files) <= {"manifest.json", "path.json"}, files  # never a temporary or partial file
    if "path.json" in files:
        load_path(out / "path.json")


def test_sigterm_ends_plan_with_143_and_cleans_up(tmp_path: Path) -> None:
    out = tmp_path / "out"
    done = _plan_interrupted_after(0.8, out, signal.SIGTERM)
    files = sorted(p.name for p in out.iterdir()) if out.exists() else []
    assert "Traceback" not in done.stderr, done.stderr
    if done.returncode == 0:
        assert files == ["manifest.json", "path.json"]
        return
    assert done.returncode == 128 + signal.SIGTERM, done.stderr
    assert done.stderr.strip().splitlines()[-1] == "treemission: terminated"
    assert set(files) <= {"manifest.json", "path.json"}, files


def _swallowing_command(args: argparse.Namespace) -> int:
    """A command whose library swallows the Ctrl-C, as trimesh's optional imports do."""
    try:
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)  # the handler raises here at once
    except BaseException:  # what the third-party code does
        pass
    return 0


def test_a_swallowed_interrupt_still_ends_the_command(monkeypatch: pytest.MonkeyPatch,
                                                      capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    before = signal.getsignal(signal.SIGINT)
    monkeypatch.setitem(commands.COMMANDS, "plan", _swallowing_command)
    assert cli.main(["plan", "--out-dir", str(tmp_path)]) == EXIT_CODE
    assert capsys.readouterr().err.strip() == "treemission: interrupted"
    assert signal.getsignal(signal.SIGINT) is before  # main() put the caller's handler back


def test_an_interrupt_caught_in_a_string_exec_still_exits_130_under_python_m(tmp_path: Path) -> None:
    # CPython remembers a KeyboardInterrupt that ended an exec(<str>) (dataclasses builds
    # __init__ that way) and `python -m` then exits by SIGINT (-2) instead of with 130.
    (tmp_path / "interrupted_cli.py").write_text(textwrap.dedent("""
        import sys
        from treemission import cli
        from treemission.cli import commands
        def command(args):
            exec("raise KeyboardInterrupt", {})
        commands.COMMANDS["plan"] = command
        sys.exit(cli.main(sys.argv[1:]))
    """))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, "-m", "interrupted_cli", "plan", "--out-dir", str(tmp_path / "o")],
                          capture_output=True, text=True, env=env, timeout=300, check=False)
    assert done.returncode == EXIT_CODE, done.stderr
    assert done.stderr.strip() == "treemission: interrupted"


def test_guard_records_raises_and_releases() -> None:
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    guard = InterruptGuard().install()
    try:
        guard.check()  # nothing yet
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(5)
        assert guard.received and guard.exit_code == EXIT_CODE and guard.outcome == "interrupted"
        with pytest.raises(KeyboardInterrupt):
            guard.check()
        guard.disarm()
        os.kill(os.getpid(), signal.SIGINT)  # recorded, raises nothing
        time.sleep(0)
    finally:
        guard.release()
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before
