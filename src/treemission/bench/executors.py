"""Where benchmark jobs run: in this process, in a pool of local worker processes, or on
a Dask distributed cluster.

Every executor takes the jobs in list order (the caller interleaves the planners seed by
seed, so a drift of the machine's speed hits them alike), returns one :class:`BenchRow`
per job in job order, and calls ``on_row(index, row)`` in the calling process as each
job finishes (the progress bar). A job gives the same row on every executor except the
:data:`~treemission.bench.rows.TIMING_FIELDS` (s).

Each worker (process, or Dask worker) owns one :class:`~treemission.bench.worker.BenchWorker`
and runs one job at a time, pulling the next job when it is free: the worker's caches
(assembly, MuJoCo model) serve all its jobs, and no two jobs share a process at once, so
their timings are not skewed by each other. A worker's BenchWorker is a local of the
worker process's main function (:class:`LocalPool`) or an attribute of a Dask actor
(:class:`DaskExecutor`); this module holds no mutable state.

Bench renders nothing, so every worker imports MuJoCo with rendering off
(:func:`treemission.sim.gl.disable_rendering`, as the command line does for commands
that render nothing): benchmarking needs no OpenGL, whatever ``MUJOCO_GL`` says.
"""

from __future__ import annotations

import multiprocessing
import os
import pickle
import queue
import signal
import threading
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable
from urllib.parse import urlsplit

from ..errors import InputError
from ..limits import WORKERS_PER_CORE
from .rows import BenchJob, BenchRow

if TYPE_CHECKING:
    from multiprocessing.process import BaseProcess

    from distributed import Client

    from .worker import BenchWorker

OnRow = Callable[[int, BenchRow], None]
"""Called in the calling process as each job finishes: (index of the job in the list, its row)."""

ACCEPTED_SPECS = ("local", "local:N", "serial", "dask://HOST:PORT")
"""The forms :func:`executor_from_spec` takes."""

_SPEC_HELP = ("'local' (one worker process per core), 'local:N' (N worker processes), "
              "'serial' (every job in this process, one after another) or "
              "'dask://HOST:PORT' (the workers of a Dask distributed scheduler)")

STOP_TIMEOUT_S = 10.0
"""Seconds a worker process may take to exit once told to stop, before it is killed."""

DASK_CONNECT_TIMEOUT_S = 5.0
"""Seconds :class:`DaskExecutor` waits for its scheduler to answer (and for a first worker)."""

DASK_EXTRA_MESSAGE = ("running benchmark jobs on a Dask cluster needs the optional extra 'dask' "
                      "(pip install 'treemission[dask]')")


@runtime_checkable
class Executor(Protocol):
    """Runs benchmark jobs and returns their rows in job order."""

    def run(self, jobs: Sequence[BenchJob], on_row: OnRow | None = None) -> list[BenchRow]:
        """Run ``jobs``, dispatched in list order; return their rows in the same order.

        ``on_row(index, row)`` is called in the calling process once per job, as it
        finishes (in finishing order, which need not be list order). The first job that
        raises stops the run: its exception reaches the caller with the worker's
        traceback text in its notes, and no worker is left running.
        """
        ...

    def describe(self) -> str:
        """One line for the user: where the jobs run."""
        ...


def job_label(index: int, job: BenchJob) -> str:
    """E.g. ``job 3 (rrt-connect, seed 4)``: which job a message is about."""
    return f"job {index} ({job.label}, seed {job.seed})"


def default_workers() -> int:
    """The cores this process may run on (its CPU affinity, else ``os.cpu_count()``)."""
    try:
        count = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # not every platform has affinity
        count = os.cpu_count() or 1
    return max(1, count)


def max_workers() -> int:
    """Most worker processes a local pool starts: :data:`~treemission.limits.WORKERS_PER_CORE`
    per core this process may run on."""
    return WORKERS_PER_CORE * default_workers()


def _check_workers(workers: object) -> int:
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise InputError(f"the number of worker processes must be a whole number of at least 1, not {workers!r}")
    if workers > max_workers():
        raise InputError(f"{workers} worker processes are more than the {max_workers()} a local pool starts "
                         f"({WORKERS_PER_CORE} per core of the {default_workers()} here)")
    return workers


def _with_note(exc: BaseException, where: str, with_traceback: bool) -> BaseException:
    """``exc`` with a note saying where it was raised, and (``with_traceback``: it is
    about to leave its process, whose frames are lost on the way) its traceback text."""
    note = where
    if with_traceback:
        note += "; its traceback there:\n" + "".join(traceback.format_exception(exc)).rstrip()
    exc.add_note(note)
    return exc


def _portable(exc: BaseException) -> BaseException:
    """``exc`` if it survives pickling, else a RuntimeError naming its type and message
    and keeping its notes (so an exception of any kind can cross to the caller)."""
    try:
        pickle.loads(pickle.dumps(exc))
    except Exception:  # any failure to round-trip means: send a plain copy instead
        plain = RuntimeError(f"{type(exc).__qualname__}: {exc}")
        for note in getattr(exc, "__notes__", ()):
            plain.add_note(note)
        return plain
    return exc


def _run_noted(worker: BenchWorker, index: int, job: BenchJob, where: str, remote: bool) -> BenchRow:
    """``worker.run(job)``; an exception it raises gets a note naming ``where`` and the
    job, and (``remote``: it will cross to another process) its traceback text, and is
    made :func:`_portable`."""
    try:
        return worker.run(job)
    except BaseException as exc:
        _with_note(exc, f"raised {where} running {job_label(index, job)}", with_traceback=remote)
        if not remote:
            raise
        raise _portable(exc) from None


class SerialExecutor:
    """Every job in this process, one after another, with one :class:`BenchWorker`
    (kept by the executor, so its caches serve later runs too).

    No start-up cost beyond the first job's loading of its assembly. MuJoCo is imported
    with the process's own ``MUJOCO_GL``: the caller chooses it (the command line turns
    rendering off for bench).
    """

    def __init__(self) -> None:
        self._worker: BenchWorker | None = None

    def describe(self) -> str:
        """One line for the user."""
        return "in this process"

    def run(self, jobs: Sequence[BenchJob], on_row: OnRow | None = None) -> list[BenchRow]:
        """See :meth:`Executor.run`."""
        if self._worker is None:
            from .worker import BenchWorker

            self._worker = BenchWorker()
        rows = []
        for index, job in enumerate(jobs):
            row = _run_noted(self._worker, index, job, "in this process", remote=False)
            rows.append(row)
            if on_row is not None:
                on_row(index, row)
        return rows


# ----------------------------------------------------------------------------------------
# Local worker processes


def _exit_with_parent() -> None:
    """End this worker process the moment its parent dies (even by SIGKILL), so that no
    worker outlives the pool, also in the middle of a job."""
    parent = multiprocessing.parent_process()
    if parent is None or parent.sentinel is None:
        return
    sentinel = parent.sentinel

    def watch() -> None:
        wait([sentinel])
        os._exit(1)

    threading.Thread(target=watch, name="treemission-bench-parent-watch", daemon=True).start()


def pool_worker_main(conn: Connection) -> None:
    """The main function of a :class:`LocalPool` worker process.

    Receives ``(index, job)`` tuples on ``conn`` and answers each with ``("row", index,
    row)``; ``None`` (or the parent closing its end) ends it. A job that raises is answered
    with ``("error", index, pickled exception)``, its traceback text in its notes, and the
    process ends. The worker ignores SIGINT and SIGTERM (a Ctrl-C reaches the whole
    process group; ignored from the process's start, :func:`_start_worker`, so that not
    even its start-up sees them): its parent alone ends it, by message or by killing it, and it exits
    by itself when the parent dies. Its BenchWorker is a local of this function.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    _exit_with_parent()
    from ..sim.gl import disable_rendering

    disable_rendering()  # before anything imports mujoco: bench renders nothing
    from .worker import BenchWorker

    worker = BenchWorker()
    where = f"in bench worker process {os.getpid()}"
    while True:
        try:
            item = conn.recv()
        except EOFError:
            return
        if item is None:
            return
        index, job = item
        try:
            row = _run_noted(worker, index, job, where, remote=True)
        except BaseException as exc:  # reported to the parent, which raises it
            conn.send(("error", index, pickle.dumps(exc)))
            return
        try:
            answer = pickle.dumps(("row", index, row))
        except Exception as exc:  # a row that cannot be sent is an error of the job
            failure = _with_note(exc, f"raised {where} sending the row of {job_label(index, job)}", with_traceback=True)
            conn.send(("error", index, pickle.dumps(_portable(failure))))
            return
        conn.send_bytes(answer)


_STOP_SIGNALS = {signal.SIGINT, signal.SIGTERM}
"""The signals a Ctrl-C (or a ``kill``) of the command sends its whole process group."""


def _start_worker(process: BaseProcess) -> None:
    """Start a worker process that ignores SIGINT and SIGTERM from its first instruction
    (an ignored signal stays ignored across ``exec``, and Python keeps it so): a Ctrl-C
    while the fresh interpreter starts up would otherwise end it with a traceback of its
    own on the terminal. Here the two are blocked while it forks (from the main thread;
    Linux keeps a blocked signal pending even while it is ignored), so a Ctrl-C then
    reaches this process's own handler when they are unblocked."""
    if threading.current_thread() is not threading.main_thread():  # no handlers to swap there
        process.start()
        return
    previous_mask = signal.pthread_sigmask(signal.SIG_BLOCK, _STOP_SIGNALS)
    handlers = {signum: signal.signal(signum, signal.SIG_IGN) for signum in _STOP_SIGNALS}
    try:
        process.start()
    finally:
        for signum, handler in handlers.items():
            signal.signal(signum, handler if handler is not None else signal.SIG_DFL)
        signal.pthread_sigmask(signal.SIG_SETMASK, previous_mask)


@dataclass
class _Slot:
    """One worker process of a running pool, and the job it is running (None: idle)."""

    process: BaseProcess
    conn: Connection
    index: int | None = None


def _exit_reason(code: int | None) -> str:
    if code is not None and code < 0:
        try:
            return f"was killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"was killed by signal {-code}"
    return f"exited with code {code}"


class LocalPool:
    """Worker processes on this machine, one per core by default, each owning one
    :class:`BenchWorker` and pulling the next job when it is free.

    ``workers``: how many processes (default :func:`default_workers`; never more than
    there are jobs). Each run starts its processes and stops them before it returns; a
    worker's start-up (interpreter, imports, the first assembly) is paid once per run,
    by all workers at once.

    Workers are started with "spawn": each is a fresh, single-threaded interpreter that
    inherits this process's environment as it is when the run starts (``MUJOCO_GL``
    included), never a fork of this process, whose MuJoCo, FCL or OpenMP state a fork
    would copy half-made. (A forkserver is as safe, but its children inherit the
    environment the server was started with, and without preloading it starts no faster.)
    """

    def __init__(self, workers: int | None = None) -> None:
        self.workers = default_workers() if workers is None else _check_workers(workers)

    def describe(self) -> str:
        """One line for the user."""
        return f"{self.workers} local worker process{'es' if self.workers != 1 else ''}"

    def run(self, jobs: Sequence[BenchJob], on_row: OnRow | None = None) -> list[BenchRow]:
        """See :meth:`Executor.run`. A worker that raises, or dies, stops the pool (every
        other worker is killed, its job abandoned) and the error is raised here; so does
        KeyboardInterrupt (Ctrl-C, or SIGTERM under the command line's guard)."""
        jobs = list(jobs)
        if not jobs:
            return []
        context = multiprocessing.get_context("spawn")
        rows: list[BenchRow | None] = [None] * len(jobs)
        slots: list[_Slot] = []
        following = 0
        finished = False
        try:
            for k in range(min(self.workers, len(jobs))):
                parent_end, child_end = context.Pipe(duplex=True)
                process = context.Process(target=pool_worker_main, args=(child_end,),
                                          name=f"treemission-bench-{k}", daemon=True)
                _start_worker(process)
                child_end.close()
                slots.append(_Slot(process, parent_end))
            for slot in slots:  # each worker gets its first job at once: it starts it when up
                slot.conn.send((following, jobs[following]))
                slot.index, following = following, following + 1
            done = 0
            while done < len(jobs):
                busy = [s for s in slots if s.index is not None]
                ready = set(wait([s.conn for s in busy] + [s.process.sentinel for s in busy]))
                for slot in busy:
                    if slot.conn not in ready and slot.process.sentinel not in ready:
                        continue
                    index, row = self._receive(slot, jobs)
                    rows[index] = row
                    done += 1
                    if following < len(jobs):
                        slot.conn.send((following, jobs[following]))
                        slot.index, following = following, following + 1
                    else:
                        slot.conn.send(None)
                        slot.index = None
                    if on_row is not None:
                        on_row(index, row)
            finished = True
        finally:
            _stop(slots, kill=not finished)
        return [row for row in rows if row is not None]

    @staticmethod
    def _receive(slot: _Slot, jobs: list[BenchJob]) -> tuple[int, BenchRow]:
        """The answer of a worker that is ready: its row, or raise its job's error."""
        index = slot.index
        assert index is not None
        message: Any = None
        try:
            if slot.conn.poll():
                message = slot.conn.recv()
        except (EOFError, OSError):  # the worker died (a reset if it left our job unread)
            message = None
        if message is None:
            slot.process.join(STOP_TIMEOUT_S)
            raise RuntimeError(f"bench worker process {slot.process.pid} {_exit_reason(slot.process.exitcode)} "
                               f"while running {job_label(index, jobs[index])}")
        kind, got = message[0], message[1]
        if kind == "error":
            raise pickle.loads(message[2])
        if kind != "row" or got != index:  # the protocol itself broke: a bug
            raise RuntimeError(f"bench worker process {slot.process.pid} answered {kind!r} for job {got} "
                               f"while running {job_label(index, jobs[index])}")
        row: BenchRow = message[2]
        return index, row


def _stop(slots: list[_Slot], kill: bool) -> None:
    """End every worker process: told to stop and joined, or (``kill``, after an error or
    an interrupt) killed at once; a process that does not end in time is killed too."""
    for slot in slots:
        if kill and slot.process.is_alive():
            slot.process.kill()
    for slot in slots:
        slot.process.join(STOP_TIMEOUT_S)
        if slot.process.is_alive():
            slot.process.kill()
            slot.process.join()
        slot.conn.close()
        slot.process.close()


# ----------------------------------------------------------------------------------------
# Dask


def _require_distributed() -> None:
    try:
        import distributed  # noqa: F401
    except ImportError as exc:
        raise InputError(DASK_EXTRA_MESSAGE) from exc


def scheduler_address(address: str) -> str:
    """The scheduler address Dask connects to: ``dask://HOST:PORT`` (or ``tcp://HOST:PORT``)
    -> ``tcp://HOST:PORT`` (IPv6 hosts in brackets). Raises :class:`InputError` otherwise."""
    text = address.strip()
    try:
        parts = urlsplit(text)
        port = parts.port
    except ValueError:
        parts, port = None, None
    if (parts is None or parts.scheme not in ("dask", "tcp") or not parts.hostname or port is None
            or port == 0 or parts.path not in ("", "/") or parts.query or parts.fragment
            or parts.username is not None):
        raise InputError(f"a Dask scheduler address has the form dask://HOST:PORT (PORT 1 to 65535), not {address!r}")
    host = f"[{parts.hostname}]" if ":" in parts.hostname else parts.hostname
    return f"tcp://{host}:{port}"


class DaskBenchActor:
    """The Dask actor that runs jobs on one Dask worker: it owns that worker's
    :class:`BenchWorker`, created with the actor and freed with it. Dask runs an actor's
    methods on the worker's single actor thread, so the worker runs one job at a time."""

    def __init__(self, address: str) -> None:
        from ..sim.gl import disable_rendering

        disable_rendering()  # a no-op if the Dask worker has imported mujoco already
        from .worker import BenchWorker

        self._address = address
        self._worker = BenchWorker()

    def run(self, index: int, job: BenchJob) -> BenchRow:
        """The row of ``job``, number ``index`` of the run (for messages)."""
        return _run_noted(self._worker, index, job, f"on Dask worker {self._address}", remote=True)


class DaskExecutor:
    """The workers of a Dask distributed scheduler at ``address`` (``dask://HOST:PORT``).

    Each Dask worker gets one :class:`DaskBenchActor` (one BenchWorker) for the run and
    runs one job at a time; the next job goes to whichever worker is free, in list order.
    So a machine's cores are used by starting one Dask worker per core (``dask worker
    ADDRESS --nworkers auto --nthreads 1``); a worker's extra threads stay idle. The
    workers must have treemission installed (the same version as here).

    Constructing checks the address and that Dask is installed (:class:`InputError`
    saying it needs the optional extra 'dask'); :meth:`check` and :meth:`run` connect, and
    a scheduler that does not answer within ``connect_timeout`` s raises InputError naming
    the address before any job is sent. A Dask worker lost mid-job loses its actor: the
    run raises (the jobs are not retried elsewhere). On an error or an interrupt the jobs
    in flight finish on their workers, unobserved, and their actors are then released.
    """

    def __init__(self, address: str, connect_timeout: float = DASK_CONNECT_TIMEOUT_S) -> None:
        self.address = scheduler_address(address)
        if not connect_timeout > 0:
            raise InputError(f"the time to wait for a Dask scheduler must be positive, not {connect_timeout!r} s")
        self.connect_timeout = float(connect_timeout)
        _require_distributed()

    def describe(self) -> str:
        """One line for the user."""
        return f"the workers of the Dask scheduler at {self.address}"

    def _connect(self) -> Client:
        from distributed import Client

        try:
            return Client(self.address, timeout=self.connect_timeout, set_as_default=False)
        except (OSError, TimeoutError) as exc:  # distributed raises OSError on a refused or timed-out connect
            raise InputError(f"cannot reach the Dask scheduler at {self.address} within "
                             f"{self.connect_timeout:g} s ({exc})") from exc

    def _workers(self, client: Client) -> list[str]:
        """The addresses of the scheduler's workers, after waiting a little for a first one."""
        workers = sorted(client.scheduler_info(n_workers=-1)["workers"])
        if not workers:
            try:
                client.wait_for_workers(1, timeout=self.connect_timeout)
            except TimeoutError as exc:
                raise InputError(f"the Dask scheduler at {self.address} has no workers "
                                 f"(none joined within {self.connect_timeout:g} s)") from exc
            workers = sorted(client.scheduler_info(n_workers=-1)["workers"])
        return workers

    def check(self) -> int:
        """Connect, count the scheduler's workers and disconnect: raises :class:`InputError`
        if the scheduler cannot be reached or has no workers. Returns the worker count."""
        client = self._connect()
        try:
            return len(self._workers(client))
        finally:
            client.close()

    def run(self, jobs: Sequence[BenchJob], on_row: OnRow | None = None) -> list[BenchRow]:
        """See :meth:`Executor.run`."""
        jobs = list(jobs)
        client = self._connect()
        try:
            if not jobs:
                return []
            workers = self._workers(client)[: len(jobs)]
            with client.as_current():  # actor handles talk through the client current when they are made
                creating = [client.submit(DaskBenchActor, address, workers=[address], allow_other_workers=False,
                                          actor=True, pure=False) for address in workers]
                try:
                    actors = [future.result() for future in creating]
                except Exception as exc:
                    exc.add_note(f"raised while starting treemission's bench actors on the Dask workers of "
                                 f"{self.address} (they must have treemission installed)")
                    raise
                return _dispatch(client, list(zip(workers, actors, strict=True)), jobs, on_row)
        finally:
            client.close()


def _dispatch(client: Client, actors: list[tuple[str, Any]], jobs: list[BenchJob],
              on_row: OnRow | None) -> list[BenchRow]:
    """Run ``jobs`` on ``actors`` ((worker address, actor handle) pairs: one job in flight
    per actor, the next in list order to whichever is free); the rows in job order."""
    finished: queue.Queue[tuple[int, int, BenchRow | None, BaseException | None]] = queue.Queue()
    loop = client.loop
    if loop is None:  # a synchronous client always has its loop: a bug
        raise RuntimeError("the Dask client has no event loop")

    def send(slot: int, index: int) -> None:
        pending = actors[slot][1].run(index, jobs[index])  # an ActorFuture, awaited on the client's loop

        async def watch() -> None:
            try:
                row = await pending
            except BaseException as exc:  # handed to the calling thread, which raises it
                finished.put((slot, index, None, exc))
            else:
                finished.put((slot, index, row, None))

        loop.add_callback(watch)

    rows: list[BenchRow | None] = [None] * len(jobs)
    following = len(actors)
    for slot in range(len(actors)):
        send(slot, slot)
    for _ in range(len(jobs)):
        slot, index, row, error = finished.get()
        if error is not None:
            if not getattr(error, "__notes__", None):  # not the job's own error (noted by the actor): Dask's
                error.add_note(f"raised by Dask while {job_label(index, jobs[index])} ran on worker {actors[slot][0]}")
            raise error
        assert row is not None
        rows[index] = row
        if following < len(jobs):
            send(slot, following)
            following += 1
        if on_row is not None:
            on_row(index, row)
    return [row for row in rows if row is not None]


# ----------------------------------------------------------------------------------------


def executor_from_spec(spec: str = "local", workers: int | None = None) -> Executor:
    """The executor ``spec`` names: ``"local"`` (one worker process per core, or
    ``workers``), ``"local:N"`` (N processes), ``"serial"`` (this process) or
    ``"dask://HOST:PORT"`` (a Dask scheduler; nothing is connected yet). ``workers`` is a
    process count for the local pool only. Raises :class:`InputError` for anything else."""
    text = spec.strip()
    if text == "serial" or text.startswith("dask://"):
        if workers is not None:
            raise InputError(f"a number of worker processes applies to the local pool only, not to {spec!r}")
        return SerialExecutor() if text == "serial" else DaskExecutor(text)
    if text == "local":
        return LocalPool(workers)
    if text.startswith("local:"):
        count = text.removeprefix("local:")
        digits = count.lstrip("0")
        if not (count.isascii() and count.isdigit()) or not digits:
            raise InputError(f"in {spec[:40]!r} the number of worker processes must be a whole number of at least 1")
        most = max_workers()
        if len(digits) > 20 or int(digits) > most:
            raise InputError(f"{spec[:40]!r} asks for {digits[:20]} worker processes; at most {most} "
                             f"({WORKERS_PER_CORE} per core of the {default_workers()} here)")
        if workers is not None and workers != int(count):
            raise InputError(f"{spec!r} asks for {int(count)} worker processes and the count given is {workers}")
        return LocalPool(int(count))
    raise InputError(f"unknown executor {spec!r}; it is one of {_SPEC_HELP}")


__all__ = [
    "ACCEPTED_SPECS",
    "DASK_CONNECT_TIMEOUT_S",
    "DaskBenchActor",
    "DaskExecutor",
    "Executor",
    "LocalPool",
    "OnRow",
    "SerialExecutor",
    "default_workers",
    "executor_from_spec",
    "job_label",
    "max_workers",
    "pool_worker_main",
    "scheduler_address",
]
