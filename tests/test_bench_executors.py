"""The bench executors: one small job list on the SM-465 (RRT-Connect and Lazy PRM) gives
the same rows (timings aside; the planners' own figures included), in job order, in this
process, in a pool of local worker processes and on a real Dask cluster; a worker's
error reaches the caller with its traceback; bad executor specs and an unreachable
scheduler are refused at once."""

from __future__ import annotations

import math
import multiprocessing
import os
import signal
import socket
import sys
import threading
import time
from collections.abc import Iterator

import pytest

from treemission.bench.executors import (
    DaskExecutor,
    Executor,
    LocalPool,
    SerialExecutor,
    default_workers,
    executor_from_spec,
    max_workers,
    scheduler_address,
)
from treemission.bench.rows import BenchJob, BenchRow, is_timing
from treemission.errors import InputError
from treemission.model.source import AssemblySource

SOURCE = AssemblySource(builtin="sm465", settings=())
JOBS = [BenchJob(SOURCE, "rrt-connect", seed, verify=False) for seed in (1, 2, 3, 4)] + [
    BenchJob(SOURCE, "rrt-connect", 2, verify=True), BenchJob(SOURCE, "lazy-prm", 1, verify=False)]
BAD = BenchJob(SOURCE, "no-such-planner", 1, verify=False)


def untimed(row: BenchRow) -> dict[str, object]:
    """A row's fields without the ones that vary from run to run (NaN as text, so that
    two rows with NaN in the same field compare equal)."""
    return {k: "NaN" if isinstance(v, float) and math.isnan(v) else v
            for k, v in row.to_dict().items() if not is_timing(k)}


def run_recording(executor: Executor, jobs: list[BenchJob]) -> tuple[list[BenchRow], list[tuple[int, BenchRow]]]:
    calls: list[tuple[int, BenchRow]] = []
    rows = executor.run(jobs, on_row=lambda index, row: calls.append((index, row)))
    return rows, calls


def bench_children() -> list[str]:
    return [p.name for p in multiprocessing.active_children() if p.name.startswith("treemission-bench")]


@pytest.fixture(scope="module")
def serial_rows() -> list[BenchRow]:
    rows, calls = run_recording(SerialExecutor(), JOBS)
    assert [index for index, _ in calls] == list(range(len(JOBS)))  # in this process: in order
    assert [row for _, row in calls] == rows
    return rows


@pytest.fixture(scope="module")
def dask_address() -> Iterator[str]:
    """A real two-process Dask cluster, started with a MUJOCO_GL that cannot load: its
    workers must turn rendering off before they import MuJoCo."""
    distributed = pytest.importorskip("distributed")
    saved = os.environ.get("MUJOCO_GL")
    os.environ["MUJOCO_GL"] = "no-such-backend"
    try:
        cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                           dashboard_address=None, silence_logs=40)
    finally:
        if saved is None:
            del os.environ["MUJOCO_GL"]
        else:
            os.environ["MUJOCO_GL"] = saved
    with cluster:
        yield "dask://" + cluster.scheduler_address.removeprefix("tcp://")


def check_same_rows(rows: list[BenchRow], calls: list[tuple[int, BenchRow]], reference: list[BenchRow]) -> None:
    assert [untimed(r) for r in rows] == [untimed(r) for r in reference]
    assert sorted(index for index, _ in calls) == list(range(len(JOBS)))  # once per job
    assert all(rows[index] is row for index, row in calls)  # on_row saw the very rows returned


def test_serial_rows_are_the_jobs_in_order(serial_rows: list[BenchRow]) -> None:
    assert [(r.planner, r.seed, r.success) for r in serial_rows] == [
        ("rrt-connect", 1, True), ("rrt-connect", 2, True), ("rrt-connect", 3, True), ("rrt-connect", 4, True),
        ("rrt-connect", 2, True), ("lazy-prm", 1, True)]
    assert [r.verdict for r in serial_rows] == ["", "", "", "", "verified", ""]
    assert serial_rows[1].pose_checks == serial_rows[4].pose_checks  # the same seed, the same search
    assert serial_rows[1].figures == serial_rows[4].figures
    assert all(r.pose_checks > 0 and r.smoothed_waypoints >= 2 for r in serial_rows)
    assert set(serial_rows[0].figures) == {"start_tree_nodes", "goal_tree_nodes"}
    assert serial_rows[5].figures["roadmap_nodes"] > 2 and serial_rows[5].figures["edges_checked"] >= 1


@pytest.mark.slow
def test_local_pool_gives_the_serial_rows_in_job_order(serial_rows: list[BenchRow],
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    # The workers inherit this environment; bench renders nothing, so they import MuJoCo
    # with rendering off and a MUJOCO_GL that cannot load does not stop the verification.
    monkeypatch.setenv("MUJOCO_GL", "no-such-backend")
    rows, calls = run_recording(LocalPool(2), JOBS)
    check_same_rows(rows, calls, serial_rows)
    assert rows[4].verdict == "verified"
    assert not bench_children()


@pytest.mark.slow
def test_dask_gives_the_serial_rows_in_job_order(serial_rows: list[BenchRow], dask_address: str) -> None:
    rows, calls = run_recording(DaskExecutor(dask_address), JOBS)
    check_same_rows(rows, calls, serial_rows)
    assert rows[4].verdict == "verified"


@pytest.mark.slow
@pytest.mark.parametrize("where", ["serial", "local", "dask"])
def test_a_job_that_raises_reaches_the_caller_with_its_traceback(where: str, request: pytest.FixtureRequest) -> None:
    executor: Executor = {"serial": SerialExecutor, "local": lambda: LocalPool(2),
                          "dask": lambda: DaskExecutor(request.getfixturevalue("dask_address"))}[where]()
    calls: list[int] = []
    jobs = [BAD, *JOBS[:1]] if where == "local" else [BAD]
    with pytest.raises(InputError, match="unknown planner 'no-such-planner'") as caught:
        executor.run(jobs, on_row=lambda index, row: calls.append(index))
    notes = "\n".join(getattr(caught.value, "__notes__", []))
    assert "job 0 (no-such-planner, seed 1)" in notes
    if where != "serial":  # the worker's frames, as text
        assert "Traceback (most recent call last)" in notes and "bench/worker.py" in notes
    assert 0 not in calls
    assert not bench_children()  # the pool stopped: no worker left behind


def test_a_worker_that_dies_is_an_error_naming_its_job() -> None:
    def kill_the_worker() -> None:  # from outside, while it starts or runs its job
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            children = [p for p in multiprocessing.active_children() if p.name.startswith("treemission-bench")]
            if children and children[0].pid is not None:
                time.sleep(0.3)
                os.kill(children[0].pid, signal.SIGKILL)
                return
            time.sleep(0.02)

    killer = threading.Thread(target=kill_the_worker, daemon=True)
    killer.start()
    calls: list[int] = []
    with pytest.raises(RuntimeError, match=r"bench worker process \d+ was killed by SIGKILL while running job 0 "):
        LocalPool(1).run(JOBS[:1], on_row=lambda index, row: calls.append(index))
    killer.join()
    assert not calls and not bench_children()


FORMS = "'local' (one worker process per core), 'local:N' (N worker processes), 'serial'"


@pytest.mark.parametrize(("spec", "says"), [
    ("", FORMS), ("locl", FORMS), ("LOCAL", FORMS), ("serial:2", FORMS), ("tcp://host:8786", FORMS),
    ("local:", "whole number of at least 1"), ("local:0", "whole number of at least 1"),
    ("local:-1", "whole number of at least 1"), ("local:two", "whole number of at least 1"),
    ("local:\u00b2", "whole number of at least 1"),
    ("dask://", "form dask://HOST:PORT"), ("dask://host", "form dask://HOST:PORT"),
    ("dask://host:port", "form dask://HOST:PORT"), ("dask://host:0", "form dask://HOST:PORT"),
    ("dask://host:99999", "form dask://HOST:PORT"), ("dask://host:8786/path", "form dask://HOST:PORT"),
])
def test_bad_specs_are_refused_with_what_is_accepted(spec: str, says: str) -> None:
    with pytest.raises(InputError) as caught:
        executor_from_spec(spec)
    assert says in str(caught.value) and repr(spec) in str(caught.value)


def test_specs_make_their_executors() -> None:
    assert isinstance(executor_from_spec(), LocalPool)
    for spec, workers, expected in (("local", None, default_workers()), ("local:3", None, 3), ("local", 4, 4),
                                    ("local:2", 2, 2)):
        pool = executor_from_spec(spec, workers)
        assert isinstance(pool, LocalPool) and pool.workers == expected
    assert default_workers() == len(os.sched_getaffinity(0))
    assert isinstance(executor_from_spec("serial"), SerialExecutor)
    dask = executor_from_spec("dask://127.0.0.1:8786")  # nothing connects yet
    assert isinstance(dask, DaskExecutor) and dask.address == "tcp://127.0.0.1:8786"
    assert scheduler_address("dask://[::1]:8786") == "tcp://[::1]:8786"
    for spec, workers in (("serial", 2), ("dask://127.0.0.1:8786", 2), ("local:3", 2)):
        with pytest.raises(InputError, match="worker processes"):
            executor_from_spec(spec, workers=workers)
    with pytest.raises(InputError, match="at least 1"):
        LocalPool(0)


def test_an_unreachable_scheduler_is_refused_quickly_before_any_work() -> None:
    pytest.importorskip("distributed")
    with socket.socket() as probe:  # a port nobody listens on
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    executor = DaskExecutor(f"dask://127.0.0.1:{port}", connect_timeout=2.0)
    calls: list[int] = []
    with pytest.raises(InputError, match=rf"Dask scheduler at tcp://127\.0\.0\.1:{port} within 2 s"):
        executor.run(JOBS, on_row=lambda index, row: calls.append(index))
    assert not calls  # refused before any job (the wait is the connect timeout's: no wall time is asserted)


def test_without_the_dask_extra_the_message_names_it(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "distributed", None)  # makes `import distributed` fail
    with pytest.raises(InputError, match="optional extra 'dask'"):
        executor_from_spec("dask://127.0.0.1:8786")


def test_a_local_pool_is_bounded_to_four_workers_a_core() -> None:
    """``--executor local:N`` had no upper bound (issue 16, item 10)."""
    most = 4 * default_workers()
    assert max_workers() == most and executor_from_spec(f"local:{most}").workers == most  # type: ignore[attr-defined]
    for spec in (f"local:{most + 1}", "local:" + "9" * 5000):
        with pytest.raises(InputError, match=rf"worker processes; at most {most} \(4 per core of the "
                                             rf"{default_workers()} here\)") as caught:
            executor_from_spec(spec)
        assert len(str(caught.value)) < 200
    with pytest.raises(InputError, match=rf"more than the {most} a local pool starts"):
        LocalPool(most + 1)


def test_a_worker_ignores_ctrl_c_from_its_first_instruction() -> None:
    """Issue 16, item 10: Ctrl-C of ``bench --executor local:16`` while its workers'
    interpreters started printed a worker's KeyboardInterrupt traceback (SIGINT reaches
    the whole process group before a worker ignores it). A worker is started ignoring
    it: a process that raises SIGINT at itself first thing ends normally. This process
    keeps its own handler."""
    from treemission.bench import executors

    handler = signal.getsignal(signal.SIGINT)
    # As in a terminal: a test runner's worker process may ignore SIGINT, and its children
    # would inherit that.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        context = multiprocessing.get_context("spawn")
        plain = context.Process(target=signal.raise_signal, args=(signal.SIGINT,))
        plain.start()
        plain.join()
        assert plain.exitcode != 0  # as a fresh interpreter takes it by default: KeyboardInterrupt
        worker = context.Process(target=signal.raise_signal, args=(signal.SIGINT,))
        executors._start_worker(worker)
        worker.join()
        assert worker.exitcode == 0
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # the caller's, kept
    finally:
        signal.signal(signal.SIGINT, handler)


def test_no_jobs_no_rows() -> None:
    assert SerialExecutor().run([]) == [] and LocalPool(2).run([]) == []
    assert not bench_children()
