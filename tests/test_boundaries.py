"""Property-based tests of the command line's boundaries (issue 6, item 16).

The contract (README, "Exit codes"): whatever a user feeds any subcommand, the outcome
is exit 0, 1 or 2 with at most one line on stderr, never a traceback, and no input file
(nor any other file the user had) is changed or removed. Hypothesis writes arbitrary and
mutated JSON documents as path files and feeds them to ``verify``, ``render`` and
``figures``, and draws argument lists for every subcommand from known flags with good
and bad values, unknown flags and junk tokens.

Where the answer is known the tests also ask for it: a document that breaks
``treemission.path/1`` (a reference reading of the format, :func:`_verdict`) is refused
with exit 2, a document that still describes the original, free motion succeeds, an
unknown argument exits 2, an unknown command names the commands, a bench whose every
run failed exits 1. Each property first runs the issue's own defects as explicit
examples (``KNOWN_ARGUMENTS``, ``KNOWN_BAD_PATH_FILES``).

The CLI runs in-process (``treemission.cli.main``) with stdout and stderr captured at
the file descriptors, so C-level output counts; warnings and log records count as the
stderr lines a process would print for them. A few real processes check what a user
sees end to end (tracebacks, GL settings, file names that are not UTF-8). Every example
runs in a fresh folder (the current directory while it runs) holding the path file and
a few user files, so default outputs land there. Planning is kept cheap by a small
budget that an example may override, and an in-process call that runs past its time
limit fails as unbounded work.

``TREEMISSION_BOUNDARY_SCALE=N`` multiplies the example counts (a deeper search);
``TREEMISSION_BOUNDARY_SKIP_KNOWN=1`` skips the explicit examples, so a known failure
does not stop a property before it draws its own.
"""

from __future__ import annotations

import contextlib
import copy
import hashlib
import json
import logging
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import warnings
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, event, example, given, settings
from hypothesis import strategies as st
from hypothesis.control import currently_in_test_context

from treemission.cli import main
from treemission.geometry.sphere import interpolate, to_axis_form, to_pose

REPO = Path(__file__).resolve().parents[1]
SAMPLE_PATH = REPO / "renders" / "sample_path.json"
FORMAT = "treemission.path/2"
FORMAT_V1 = "treemission.path/1"
UNITS = {"length": "mm", "angle": "rad"}
SUBCOMMANDS = ("run", "plan", "verify", "render", "figures", "export", "bench")

# Two poses above the open top with a short free motion between them: a plan between
# them takes milliseconds, so examples that use them reach the writing stage quickly.
EASY_START = ["0", "0", "512.5", "0", "0"]
EASY_GOAL = ["0", "0", "552.5", "0.2", "0"]

CALL_LIMIT_S = 60.0
"""In-process calls running longer than this fail as unbounded work."""

TINY_VIDEO = ["--width", "64", "--height", "48", "--fps", "2"]


EXAMPLE_SCALE = float(os.environ.get("TREEMISSION_BOUNDARY_SCALE", "1"))
"""Multiplies every property's example count (a deeper search: ``TREEMISSION_BOUNDARY_SCALE=10``)."""
PHASES = tuple(p for p in Phase if not (p is Phase.explicit and os.environ.get("TREEMISSION_BOUNDARY_SKIP_KNOWN")))
"""All phases; ``TREEMISSION_BOUNDARY_SKIP_KNOWN=1`` skips the explicit examples (a known failing one
stops a property before it draws any)."""


def _settings(examples: int) -> settings:
    return settings(
        max_examples=max(1, round(examples * EXAMPLE_SCALE)), deadline=None, phases=PHASES, database=None,
        print_blob=False, derandomize=os.environ.get("CI") == "true",  # CI: the same examples every run
        suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                               HealthCheck.data_too_large, HealthCheck.filter_too_much],
    )


# ---------------------------------------------------------------------------------------
# Running the CLI and checking the contract


class WorkNotBoundedError(Exception):
    """An in-process call ran past its time limit."""


@contextlib.contextmanager
def _time_limit(seconds: float) -> Iterator[None]:
    def on_alarm(signum: int, frame: object) -> None:
        raise WorkNotBoundedError(f"still running after {seconds:g} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


@dataclass(frozen=True)
class Outcome:
    argv: tuple[str, ...]
    code: int
    out: str
    err: str


def _exit_code(value: object) -> int:
    """What the process would exit with for ``sys.exit(value)``."""
    if value is None:
        return 0
    if isinstance(value, int):
        return value
    print(value, file=sys.stderr)  # sys.exit("text") prints the text and exits 1
    return 1


SILENT_WARNINGS = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)
"""What a Python process does not print by default; every other warning it prints to
stderr (two lines: the message and the source line)."""


class _LastResort(logging.Handler):
    """Collects the log records a process without logging set up would print to stderr:
    WARNING and above from loggers with no handler of their own on the way to the root
    (Python's ``logging.lastResort``); pytest's capture handlers do not count."""

    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.lines: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        logger: logging.Logger | None = logging.getLogger(record.name)
        while logger is not None:
            if any(h is not self and not type(h).__module__.startswith("_pytest") for h in logger.handlers):
                return  # someone set up logging for it: not lastResort's business
            if not logger.propagate:
                break
            logger = logger.parent
        self.lines.append(record.getMessage() + "\n")


@contextlib.contextmanager
def _last_resort_logging() -> Iterator[_LastResort]:
    handler, root = _LastResort(), logging.getLogger()
    root.addHandler(handler)
    try:
        yield handler
    finally:
        root.removeHandler(handler)


def _call(argv: Sequence[str], capfd: pytest.CaptureFixture[str], limit: float = CALL_LIMIT_S) -> Outcome:
    """``main(argv)`` in-process; an exception other than SystemExit propagates (it is
    what a user would see as a traceback). Warnings and log records count as the stderr
    lines a process would print for them (pytest would otherwise swallow them)."""
    capfd.readouterr()
    with warnings.catch_warnings(record=True) as caught, _last_resort_logging() as logged:
        warnings.simplefilter("default")
        for category in SILENT_WARNINGS:
            warnings.filterwarnings("ignore", category=category)
        try:
            with _time_limit(limit):
                code = _exit_code(main(list(argv)))
        except SystemExit as exc:  # argparse: --help, bad arguments
            code = _exit_code(exc.code)
    out, err = capfd.readouterr()
    err += "".join(warnings.formatwarning(w.message, w.category, w.filename, w.lineno) for w in caught)
    err += "".join(logged.lines)
    return Outcome(tuple(argv), code, out, err)


MEMORY_CAP = 3 << 30
"""Bytes of address space a process started with ``cap_memory`` may use."""


def _cap_memory() -> None:
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


def _run_process(argv: Sequence[str], cwd: Path, env: dict[str, str | None] | None = None,
                 cap_memory: bool = False) -> Outcome:
    """``python -m treemission.cli argv`` in ``cwd``; ``env`` values override the
    environment (None removes a variable)."""
    environ = {**os.environ, **(env or {})}
    done = subprocess.run([sys.executable, "-m", "treemission.cli", *argv], cwd=cwd, capture_output=True,
                          text=True, timeout=300, env={k: v for k, v in environ.items() if v is not None},
                          check=False, preexec_fn=_cap_memory if cap_memory else None)
    return Outcome(tuple(argv), done.returncode, done.stdout, done.stderr)


def _assert_contract(o: Outcome) -> None:
    """Exit 0, 1 or 2; no traceback; at most one line on stderr."""
    assert "Traceback" not in o.err + o.out, f"traceback for {list(o.argv)}:\n{o.err[-3000:]}"
    assert o.code in (0, 1, 2), f"exit {o.code} for {list(o.argv)}; stderr: {o.err[-2000:]!r}"
    lines = o.err.strip().splitlines()
    assert len(lines) <= 1, f"{len(lines)} lines on stderr for {list(o.argv)}:\n{o.err[-2000:]}"


# ---------------------------------------------------------------------------------------
# A fresh folder per example, and what in it must not change


def _entry(p: Path) -> tuple[str, ...]:
    if p.is_symlink():
        return ("link", os.readlink(p))
    if p.is_dir():
        return ("dir",)
    return ("file", hashlib.sha256(p.read_bytes()).hexdigest())


@dataclass
class Sandbox:
    """A folder holding a path file ``in.json`` and things a user may have lying around:
    ``link.json`` (a symlink to ``in.json``), ``file.txt``, the user's own
    ``manifest.json`` (not a treemission manifest) here and in ``notes/`` next to
    ``notes/keep.txt``, and a stale model folder ``model/`` (``sm465.xml`` and a user's
    ``important.txt``)."""

    root: Path

    @property
    def path_json(self) -> Path:
        return self.root / "in.json"

    def snapshot(self, argv: Sequence[str], inputs: Sequence[str]) -> dict[str, tuple[str, ...]]:
        """Every file, folder and link present now except those the command may replace:
        the targets of ``--out`` that are not (and do not resolve to) an input, and the
        model file ``export`` regenerates. Inputs are never exempt."""
        with contextlib.chdir(self.root):
            resolved_inputs = {Path(i).resolve() for i in inputs if i}
            exempt = {(self.root / "model" / "sm465.xml").resolve()}
            for value in _flag_values(argv, "--out"):
                if not value:
                    continue
                target = Path(value)
                if target.resolve() in resolved_inputs:
                    continue
                absolute = Path(os.path.abspath(target))
                exempt |= {absolute, absolute.with_name(f"{absolute.stem}_still.png")}
            snap = {}
            for dirpath, dirnames, filenames in os.walk(self.root):
                for name in (*dirnames, *filenames):
                    p = Path(dirpath) / name
                    if Path(os.path.abspath(p)) in exempt or (p.resolve() in exempt and not p.is_symlink()):
                        continue
                    snap[str(p.relative_to(self.root))] = _entry(p)
            return snap


def _flag_values(argv: Sequence[str], flag: str) -> list[str]:
    values = []
    for i, tok in enumerate(argv):
        if tok == flag and i + 1 < len(argv):
            values.append(argv[i + 1])
        elif tok.startswith(flag + "="):
            values.append(tok[len(flag) + 1:])
    return values


@contextlib.contextmanager
def _sandbox(path_bytes: bytes) -> Iterator[Sandbox]:
    with tempfile.TemporaryDirectory(prefix="tm-boundary-") as tmp:
        root = Path(tmp).resolve()
        (root / "in.json").write_bytes(path_bytes)
        (root / "link.json").symlink_to("in.json")
        (root / "file.txt").write_text("not a path file\n")
        (root / "notes").mkdir()
        (root / "notes" / "keep.txt").write_text("keep me\n")
        for folder in (root, root / "notes"):
            (folder / "manifest.json").write_text('{"my": "own manifest"}\n')
        (root / "model").mkdir()
        (root / "model" / "sm465.xml").write_text("<mujoco/>\n")
        (root / "model" / "important.txt").write_text("a user's file\n")
        with contextlib.chdir(root):
            yield Sandbox(root)


def _check(argv: Sequence[str], inputs: Sequence[str], box: Sandbox,
           capfd: pytest.CaptureFixture[str], limit: float = CALL_LIMIT_S) -> Outcome:
    """Run ``argv`` in ``box`` and assert the whole contract."""
    before = box.snapshot(argv, inputs)
    o = _call(argv, capfd, limit)
    if currently_in_test_context():
        event(f"exit {o.code}")
    _assert_contract(o)
    after = box.snapshot(argv, inputs)
    changed = sorted(k for k in before if after.get(k) != before[k])
    assert not changed, f"{list(argv)} changed or removed {changed} (exit {o.code}, stderr {o.err!r})"
    return o


# ---------------------------------------------------------------------------------------
# The path files: a reference reading of the format, and documents to feed it


@pytest.fixture(scope="module")
def bases(tmp_path_factory: pytest.TempPathFactory) -> None:
    """Real, valid path files into ``_BASES``: the committed sample (seed 1, default
    problem) and a short path planned now between two poses above the case. (Returns
    nothing: hypothesis prints a failing test's arguments, fixtures included.)"""
    folder = tmp_path_factory.mktemp("bases")
    with contextlib.chdir(folder):
        code = main(["plan", "--start", *EASY_START, "--goal", *EASY_GOAL, "--seed", "1", "--smooth-attempts", "20",
                     "--out-dir", str(folder), "-q"])
    assert code == 0
    docs = {"sample": json.loads(SAMPLE_PATH.read_text()), "short": json.loads((folder / "path.json").read_text())}
    for name, doc in docs.items():
        assert _verdict(doc) == OK, f"the {name} base path no longer reads as valid"
    _BASES.update(docs)


_BASES: dict[str, dict[str, Any]] = {}

INVALID, OK, UNKNOWN = "invalid", "ok", "unknown"
_FAR_MM = 1e9       # a coordinate this far (1000 km) is outside any working volume
_NEAR_MM = 1000.0   # within this the whole scene lies: surely inside the working volume


def _is_number(v: object) -> bool:
    if isinstance(v, bool) or not isinstance(v, int | float):
        return False
    try:
        return math.isfinite(float(v))
    except OverflowError:  # an integer beyond every float
        return False


def _is_pose(v: object) -> bool:
    return isinstance(v, list) and len(v) == 5 and all(_is_number(x) for x in v)


def _is_pose_list(v: object) -> bool:
    return isinstance(v, list) and len(v) >= 1 and all(_is_pose(p) for p in v)


def _axis(theta: float, phi: float) -> tuple[float, float, float]:
    return (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))


def _mismatch(a: list[float], b: list[float]) -> str:
    """INVALID when two poses clearly differ (position, or the axis direction seen at
    the shaft's 165 mm reach), UNKNOWN in the band a tolerance may forgive, OK when
    equal to rounding. Angles are compared as the axis they give, so (0, 0, z, 0, phi)
    is one pose for every phi (the pole) and theta + 2 pi is theta."""
    pos = max(abs(float(x) - float(y)) for x, y in zip(a[:3], b[:3], strict=True))
    ua, ub = _axis(float(a[3]), float(a[4])), _axis(float(b[3]), float(b[4]))
    turn = 165.0 * max(abs(x - y) for x, y in zip(ua, ub, strict=True))
    d = max(pos, turn)
    return INVALID if d > 1e-3 else UNKNOWN if d > 1e-9 else OK


def _verdict(doc: object) -> str:
    """The format as README and ``path.py`` describe it: INVALID for a document that
    breaks it, OK for one that follows it with poses inside the scene, UNKNOWN where the
    format leaves the answer to the implementation (seeds beyond the planner's, angles
    or coordinates beyond the scene but not absurd, extra keys)."""
    if not isinstance(doc, dict) or doc.get("format") not in (FORMAT, FORMAT_V1):
        return INVALID
    extra_v2 = {"space", "pose_layout", "assembly"} if doc["format"] == FORMAT else set()
    unknown_problem = False
    if extra_v2:
        if doc.get("space") not in ("R3xS2", "SE3"):
            return INVALID
        if doc["space"] == "SE3":
            return UNKNOWN  # the poses here are 5-number ones: the reference reads R3xS2 only
        if doc.get("pose_layout") != ["x", "y", "z", "theta", "phi"]:
            return INVALID
        source = doc.get("assembly")
        if not isinstance(source, dict):
            return INVALID
        if "problem" in source:
            unknown_problem = True  # a problem file: whether it exists is not the format's business
        elif not (isinstance(source.get("builtin"), str) and isinstance(source.get("settings", {}), dict)
                  and all(isinstance(k, str) and isinstance(v, str) for k, v in source.get("settings", {}).items())):
            return INVALID
        elif source != {"builtin": "sm465", "settings": {}}:
            unknown_problem = True
    units = doc.get("units")
    if not (isinstance(units, dict) and units.keys() == UNITS.keys()
            and all(isinstance(units[k], str) and units[k] == UNITS[k] for k in UNITS)):
        return INVALID
    if any(k not in doc for k in ("seed", "start", "goal", "raw", "smoothed")):
        return INVALID
    seed = doc["seed"]
    if isinstance(seed, bool) or not isinstance(seed, int):
        return INVALID
    if "stats" in doc and not isinstance(doc["stats"], dict):
        return INVALID
    start, goal, raw, smoothed = doc["start"], doc["goal"], doc["raw"], doc["smoothed"]
    if not (_is_pose(start) and _is_pose(goal) and _is_pose_list(raw) and _is_pose_list(smoothed)):
        return INVALID
    poses = [start, goal, *raw, *smoothed]
    reach = max(abs(float(x)) for p in poses for x in p[:3])
    if reach >= _FAR_MM:
        return INVALID
    ends = [_mismatch(start, smoothed[0]), _mismatch(goal, smoothed[-1])]
    if INVALID in ends:
        return INVALID
    verdict = OK
    if UNKNOWN in ends or reach > _NEAR_MM or not 0 <= seed < 2**63:
        verdict = UNKNOWN
    if any(abs(float(x)) > 100.0 for p in poses for x in p[3:]):
        verdict = UNKNOWN
    if set(doc) - {"format", "units", "seed", "start", "goal", "raw", "smoothed", "stats", *extra_v2}:
        verdict = UNKNOWN
    if unknown_problem:
        verdict = UNKNOWN
    return verdict


def _verdict_of_bytes(data: bytes, keeps_motion: bool) -> str:
    """Verdict of a file's bytes: INVALID unless it is UTF-8 JSON holding an object that
    reads as OK; OK only when the mutation kept the original (free) motion."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return INVALID
    if text.startswith("\ufeff"):
        return UNKNOWN  # a BOM: readers differ
    try:
        doc = json.loads(text, object_pairs_hook=_no_duplicates)
    except _DuplicateKeyError:
        return UNKNOWN
    except (ValueError, RecursionError):
        return INVALID
    verdict = _verdict(doc)
    return UNKNOWN if verdict == OK and not keeps_motion else verdict


class _DuplicateKeyError(ValueError):
    pass


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    keys = [k for k, _ in pairs]
    if len(keys) != len(set(keys)):
        raise _DuplicateKeyError("duplicate key")
    return dict(pairs)


JUNK: list[Any] = [
    None, True, False, 0, 1, -1, 0.5, -0.0, "12.5", "1", "", "x", "NaN", "nan", "Infinity", "-inf", "1e308",
    math.nan, math.inf, -math.inf, 1e308, -1e308, 1e12, -1e12, 10**400, 2**63, 2**64, -(2**63),
    [], {}, [[]], [None], [1, 2, 3], [1, 2, 3, 4, 5, 6], [[1, 2, 3, 4, 5]], [[0, 0, 512.5, 0, 0]] * 2,
    [0, 0, 512.5, 0, 0], {"a": 1}, [["0", "0", "512.5", "0", "0"]], [True, False, True, False, True],
    "treemission.path/1", {"length": "mm", "angle": "rad"}, {"length": "m", "angle": "rad"},
    {"length": "mm", "angle": "deg"},
]

json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=6) | st.dictionaries(st.text(max_size=8), inner, max_size=4),
    max_leaves=16,
)
junk = st.one_of(st.sampled_from(JUNK), json_values)
TOP_KEYS = ("format", "units", "seed", "start", "goal", "raw", "smoothed", "stats", "space", "pose_layout",
            "assembly")
POSE_KEYS = ("start", "goal", "raw", "smoothed")


def _rows(doc: dict[str, Any], key: str) -> list[list[Any]]:
    """The pose rows of ``doc[key]`` (start and goal are one row)."""
    return [doc[key]] if key in ("start", "goal") else doc[key]


def _densified(poses: list[list[float]], extra: int) -> list[list[float]]:
    """``extra`` waypoints inserted along the longest segment: the same motion."""
    q = to_axis_form(np.asarray(poses, dtype=np.float64))
    gaps = np.linalg.norm(np.diff(q[:, :3], axis=0), axis=1) + 165.0 * np.linalg.norm(np.diff(q[:, 3:], axis=0),
                                                                                       axis=1)
    i = int(np.argmax(gaps))
    inner = to_pose(interpolate(q[i], q[i + 1], np.arange(1, extra + 1) / (extra + 1))).tolist()
    return [*poses[: i + 1], *inner, *poses[i + 1:]]


POSE_JUNK: list[Any] = ["12.5", "0", "", "NaN", True, False, None, math.nan, math.inf, -math.inf, 1e308, -1e308,
                        1e12, -1e12, 1e4, -1e4, 10**400, 2**63, [], [1.0], {}, 1e-320]
SHIFTS = [1e-12, 1e-6, 0.5, 2.0, -3.0, 50.0, 1e4, 1e12, 1e308]
MUTATIONS = (["set_number"] * 4 + ["shift_number"] * 3 + ["set_key"] * 2 + [
    "none", "drop_key", "pose_length", "nest", "drop_row", "empty", "densify", "duplicate_row", "seed", "stats",
    "extra_key", "wrap"])


@st.composite
def mutated_documents(draw: st.DrawFn) -> tuple[bytes, bool]:
    """A real path file with one thing changed; returns (bytes, keeps_motion): whether
    the document still describes the original (free) motion."""
    doc = copy.deepcopy(_BASES[draw(st.sampled_from(sorted(_BASES)))])
    keeps_motion = False
    kind = draw(st.sampled_from(MUTATIONS))
    key = draw(st.sampled_from(POSE_KEYS))
    if kind == "none":
        keeps_motion = True
    elif kind == "drop_key":
        del doc[draw(st.sampled_from([k for k in TOP_KEYS if k in doc]))]
        keeps_motion = "stats" not in doc  # only stats is optional
    elif kind == "set_key":
        doc[draw(st.sampled_from(TOP_KEYS))] = draw(junk)
    elif kind in ("set_number", "shift_number", "pose_length"):
        rows = _rows(doc, key)
        row = rows[draw(st.sampled_from([0, -1]) | st.integers(0, len(rows) - 1))]
        col = draw(st.integers(0, 4))
        if kind == "set_number":
            row[col] = draw(st.sampled_from(POSE_JUNK) | junk)
        elif kind == "shift_number":
            row[col] = row[col] + draw(st.sampled_from(SHIFTS))
        elif draw(st.booleans()):
            row.append(draw(st.sampled_from([0, 0.0, 1.5, "x", None])))
        else:
            del row[col]
    elif kind == "nest":
        if key in ("start", "goal"):
            doc[key] = draw(st.sampled_from([[doc[key]], [doc[key], doc[key]], [[doc[key]]]]))
        else:
            doc[key] = draw(st.sampled_from([doc[key][0], [doc[key]], [[p] for p in doc[key]]]))
    elif kind == "drop_row":
        rows = doc["raw" if key == "raw" else "smoothed"]
        del rows[draw(st.sampled_from([0, -1]) | st.integers(0, len(rows) - 1))]
    elif kind == "empty":
        doc[key] = draw(st.sampled_from([[], [[]], {}, ""]))
    elif kind == "densify":
        doc["smoothed"] = _densified(doc["smoothed"], draw(st.sampled_from([1, 9, 10_050])))
        keeps_motion = True
    elif kind == "duplicate_row":
        rows = doc["smoothed"]
        i = draw(st.integers(0, len(rows) - 1))
        rows.insert(i, list(rows[i]))
        keeps_motion = True
    elif kind == "seed":
        doc["seed"] = draw(st.integers(0, 1000) | st.integers(-(2**70), 2**70))
        keeps_motion = True
    elif kind == "stats":
        doc["stats"] = draw(st.sampled_from([{}, {"x": 1}]) | st.dictionaries(st.text(max_size=8), json_values,
                                                                              max_size=3))
        keeps_motion = True
    elif kind == "extra_key":
        doc[draw(st.text(min_size=1, max_size=8).filter(lambda k: k not in TOP_KEYS))] = draw(junk)
    elif kind == "wrap":
        doc = draw(st.sampled_from([[doc], {"path": doc}]))
    text = json.dumps(doc, allow_nan=True, indent=draw(st.sampled_from([None, 1])),
                      sort_keys=draw(st.booleans()))
    data = text.encode("utf-8")
    damage = draw(st.sampled_from(["none"] * 12 + ["truncate", "insert", "bom", "latin1"]))
    if damage == "truncate":
        data = data[: draw(st.integers(0, max(0, len(data) - 1)))]
    elif damage == "insert":
        at = draw(st.integers(0, len(data)))
        data = data[:at] + draw(st.sampled_from([b",", b"]", b"}", b"\x00", b"\xff", b"NaN", b'"'])) + data[at:]
    elif damage == "bom":
        data = b"\xef\xbb\xbf" + data
    elif damage == "latin1":
        data = text.replace('"mm"', '"\u00b5m"').encode("latin-1", errors="replace")
    if damage != "none":
        keeps_motion = False
    return data, keeps_motion


def _nested(depth: int, kind: str) -> bytes:
    if kind == "list":
        return b"[" * depth + b"]" * depth
    return b'{"a":' * depth + b"1" + b"}" * depth


broken_bytes = st.one_of(
    st.binary(max_size=48),
    st.text(max_size=48).map(lambda t: t.encode("utf-8")),
    st.sampled_from([b"", b"{", b"[]", b"null", b"NaN", b"1e999", b'"treemission.path/1"', b"{}",
                     b'{"format": "treemission.path/1"}']),
    st.builds(_nested, st.sampled_from([10, 1_000, 100_000]), st.sampled_from(["list", "dict"])),
    json_values.map(lambda v: json.dumps(v, allow_nan=True).encode()),
    st.dictionaries(st.sampled_from(TOP_KEYS), junk, max_size=8).map(
        lambda d: json.dumps({"format": FORMAT, "units": UNITS, **d}, allow_nan=True).encode()),
)

path_files = st.one_of(
    mutated_documents(), mutated_documents(), mutated_documents(), mutated_documents(),  # deep into validation
    broken_bytes.map(lambda b: (b, False)),
)


def _check_path_file(argv: list[str], data: bytes, keeps_motion: bool, capfd: pytest.CaptureFixture[str]) -> None:
    verdict = _verdict_of_bytes(data, keeps_motion)
    with _sandbox(data) as box:
        o = _check(argv, ["in.json"], box, capfd)
    if verdict == INVALID:
        assert o.code == 2, f"a broken path file was not refused: exit {o.code}, stderr {o.err!r}"
    elif verdict == OK:
        assert o.code == 0, f"a valid path file of a free motion failed: exit {o.code}, stderr {o.err!r}"


def _sample_with(**changes: Any) -> bytes:
    """The committed sample path file (15 waypoints) with ``changes`` as bytes: ``key=v``
    replaces a field, ``key__i=v`` number i of start or goal, ``key__row__col=v`` one
    number of a waypoint of raw or smoothed."""
    doc = json.loads(SAMPLE_PATH.read_text())
    for dotted, value in changes.items():
        key, *index = dotted.split("__")
        if not index:
            doc[key] = value
        elif key in ("start", "goal"):
            doc[key][int(index[0])] = value
        else:
            doc[key][int(index[0])][int(index[1])] = value
    return json.dumps(doc, allow_nan=True).encode()


KNOWN_BAD_PATH_FILES = [
    _nested(100_000, "list"),                        # RecursionError in the JSON reader
    _sample_with(smoothed__3__0=1e308),              # OverflowError (item 11)
    _sample_with(smoothed__3__0=1e12),               # 14.6 TiB of replay states (item 11)
    _sample_with(start__2=260.0),                    # start disagrees with smoothed[0] (item 3)
    _sample_with(smoothed__3__2="313"),            # a numeric string as a pose number (item 13)
    _sample_with(smoothed__3__3=True),               # true as a pose number (item 13)
    _sample_with(start=[[80.0, 0.0, 250.0, 1.5707963267948966, 0.0]]),  # start as a list of poses
]


def _path_file_examples(test: Any) -> Any:
    for data in KNOWN_BAD_PATH_FILES:
        test = example(case=(data, False))(test)
    return example(case=(SAMPLE_PATH.read_bytes(), True))(test)


@pytest.mark.slow
@_settings(40)
@_path_file_examples
@given(case=path_files)
def test_verify_reads_any_path_file(bases: None, capfd: pytest.CaptureFixture[str], case: tuple[bytes, bool]) -> None:
    _check_path_file(["verify", "in.json"], *case, capfd)


@pytest.mark.slow
@_settings(20)
@_path_file_examples
@given(case=path_files)
def test_render_reads_any_path_file(bases: None, capfd: pytest.CaptureFixture[str], case: tuple[bytes, bool]) -> None:
    _check_path_file(["render", "in.json", *TINY_VIDEO], *case, capfd)


@pytest.mark.slow
@_settings(15)
@_path_file_examples
@given(case=path_files)
def test_figures_reads_any_path_file(bases: None, capfd: pytest.CaptureFixture[str],
                                     case: tuple[bytes, bool]) -> None:
    _check_path_file(["figures", "in.json"], *case, capfd)


# ---------------------------------------------------------------------------------------
# Argument lists

@dataclass(frozen=True)
class Flag:
    """A flag of a subcommand: values that should be taken and values that should not
    (nargs 0: a switch; a pose's value is its five tokens in one string)."""

    name: str
    good: tuple[str, ...] = ()
    bad: tuple[str, ...] = ()


POSE_GOOD = ("80 0 250 1.5707963 0", "0 0 512.5 0 0", " ".join(EASY_GOAL), "2000 0 512.5 0 0", "-0 -0 512.5 -0 -0")
POSE_BAD = ("80 0 240 1.5707963 0",   # gears in the countershaft
            "0 92 212.5 0 0",             # in the side wall
            "0 0 -287.5 0 0",             # below the floor
            "0 250 52.5 1.5708 0",        # grazing the floor
            "0 0 512.5 1e6 0",            # a huge but finite angle
            "nan 0 0 0 0", "0 inf 0 0 0", "1 2", "a b c d e", "0 0 512.5 0", "0 0 512.5 0 0 0", "0 0 1e308 0 0")
LONG_NAME = "n" * 300
"""A file name longer than any file system allows (255 bytes)."""
NEAR_LIMIT = "m" * 245
"""A legal file name that leaves no room for a longer temporary name next to it."""
OUT_DIR_GOOD = ("out", "out/a/b", "notes", ".", "missing/sub", NEAR_LIMIT)
OUT_DIR_BAD = ("file.txt", "in.json", "link.json", "/proc/x", "/proc/x/y", "", "notes/keep.txt", "model", " ",
               LONG_NAME, f"out/{LONG_NAME}/sub", "manifest.json")
OUT_FILE_GOOD = ("out/v.json", "v.mp4", "out.json", "missing/sub/v.mp4", f"{NEAR_LIMIT}.json", f"{NEAR_LIMIT}.mp4")
OUT_FILE_BAD = ("in.json", "./in.json", "notes/../in.json", "link.json", "file.txt", "notes", "/proc/x/v.json",
                "/proc/x/v.mp4", "", ".", "model", "out/", f"{LONG_NAME}.mp4", f"out/{LONG_NAME}/v.json",
                "manifest.json")
PLAN_FLAGS = (
    Flag("--seed", ("0", "1", "7", "12345", "9223372036854775807"),
         ("-1", "x", "1.5", "", "nan", "1e3", "9223372036854775808", str(10**30))),
    Flag("--iterations", ("1", "2", "20", "50", " 7", "+5", "\u0663"),
         ("0", "-1", "-7", "2.5", "1e3", "ten", "", "inf", "nan", "0x10")),
    Flag("--start", POSE_GOOD, POSE_BAD), Flag("--goal", POSE_GOOD, POSE_BAD),
    Flag("--smooth-attempts", ("0", "1", "5", "20"), ("-1", "x", "2.5", "", "nan", "inf")),
    Flag("--resolution", ("1", "2.5", "5", "10", "36"),
         ("0", "-1", "-0", "0.5", "37", "1000", "1e308", "1e309", "inf", "-inf", "nan", "abc", "", "1e-300")),
    Flag("--out-dir", OUT_DIR_GOOD, OUT_DIR_BAD), Flag("-v"), Flag("-q"),
)
VIDEO_FLAGS = (
    Flag("--width", ("2", "48", "64"), ("1", "0", "-2", "63", "4000", "100000", "abc", "", "2.5", "nan", "1e2")),
    Flag("--height", ("2", "48", "64"), ("1", "0", "-2", "63", "4000", "100000", "abc", "", "2.5", "nan")),
    Flag("--fps", ("1", "2"), ("0", "-1", "abc", "2.5", "", "nan", "241")),
    Flag("--camera", ("overview", "side"), ("nosuch", "", "OVERVIEW", " overview", "-1")),
)
FLAGS: dict[str, tuple[Flag, ...]] = {
    "run": (*PLAN_FLAGS, *VIDEO_FLAGS, Flag("--no-verify"), Flag("--no-viz")),
    "plan": PLAN_FLAGS,
    "verify": (Flag("--resolution", ("0.05", "0.5", "1", "5"),
                    ("0", "-1", "1000", "1e308", "1e309", "inf", "nan", "abc", "", "1e-9")),
               Flag("--out", OUT_FILE_GOOD, OUT_FILE_BAD)),
    "render": (*VIDEO_FLAGS, Flag("--out", OUT_FILE_GOOD, OUT_FILE_BAD)),
    "figures": (Flag("--out-dir", OUT_DIR_GOOD, OUT_DIR_BAD),),
    "export": (Flag("--out-dir", OUT_DIR_GOOD, OUT_DIR_BAD), Flag("--no-thumbnail")),
    "bench": (Flag("--seeds", ("1", "2"), ("0", "-1", "ten", "2.5", "", "inf", "nan")),
              Flag("--iterations", ("1", "20", "50", "2000"), ("0", "-5", "x", "2.5", "")),
              Flag("--budget", ("0.5", "30"), ("0", "-1", "x", "", "inf", "nan")),
              Flag("--executor", ("serial",), ("", "nosuch", "local:0", "local:x", "dask://")),
              Flag("--sweep", ("bearing_radius=40",), ("", "x", "bearing_radius=", "=40", "nosuch=1",
                                                       "bearing_radius=abc", "bearing_radius=40,40")),
              Flag("--out-dir", OUT_DIR_GOOD, OUT_DIR_BAD)),
}
POSITIONAL_AS_OUTPUT = ("verification.json", "removal.mp4", "removal_still.png", "overview.png", "sequence.png")
"""Names under which ``in.json`` is copied when drawn as the positional: a path file named
like an output its command writes next to it by default."""
POSITIONAL_BAD = ("link.json", "./in.json", "missing.json", "notes", "file.txt", "", "/proc/x/p.json", LONG_NAME,
                  "manifest.json",
                  "model/sm465.xml", "-", "model")
JUNK_TOKENS = ("--bogus", "-x", "--", "nosuch", "-", "--seed=3", "--width=0", "--out-dir=out", "-vq", "-v", "-q",
               "--help", "--no-viz", "--verify", "--no-thumbnail", "--out", "--start", "--resolution")

junk_tokens = st.one_of(
    st.sampled_from(JUNK_TOKENS),
    st.text(st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00"), max_size=6),
).map(lambda t: [t])


@st.composite
def flag_uses(draw: st.DrawFn, flag: Flag) -> list[str]:
    """``flag`` with a good or a bad value, as ``--flag v`` (mostly) or ``--flag=v``, or
    bare (its value missing)."""
    if not flag.good:
        return [flag.name]
    value = draw(st.sampled_from(flag.good if draw(st.booleans()) else flag.bad))
    form = draw(st.sampled_from(["split"] * 8 + ["equals", "bare"]))
    if form == "bare":
        return [flag.name]
    if form == "equals" and len(value.split()) <= 1:
        return [f"{flag.name}={value}"]
    return [flag.name, *(value.split() if flag.name in ("--start", "--goal") else [value])]


CHEAP_PLAN = ["--iterations", "50", "--smooth-attempts", "5"]


@st.composite
def argument_lists(draw: st.DrawFn, command: str) -> tuple[list[str], list[str]]:
    """(argv, input files named in it) for ``command``: safe defaults first (an example
    may override them: the last use of a flag wins), then one to three flags, now and
    then a junk token, and the positional (usually the valid ``in.json``) anywhere."""
    prefix: list[str] = []
    if command in ("run", "plan"):
        prefix += CHEAP_PLAN
        if draw(st.booleans()):
            prefix += ["--start", *EASY_START, "--goal", *EASY_GOAL]
    if command == "run":
        prefix += TINY_VIDEO
        if draw(st.integers(0, 9)) < 7:
            prefix.append("--no-viz")
    if command == "render":
        prefix += TINY_VIDEO
    if command == "bench":
        prefix += ["--seeds", "1", "--iterations", "50", "--no-verify", "--executor", "serial"]
    if command == "export" and draw(st.booleans()):
        prefix.append("--no-thumbnail")
    flags = st.sampled_from(FLAGS[command]).flatmap(flag_uses)
    parts = draw(st.lists(flags, min_size=1, max_size=3))
    if draw(st.integers(0, 5)) == 0:
        parts.insert(draw(st.integers(0, len(parts))), draw(junk_tokens))
    inputs: list[str] = []
    if command in ("verify", "render", "figures") and draw(st.integers(0, 19)) > 0:
        which = draw(st.integers(0, 9))
        positional = ("in.json" if which < 7 else draw(st.sampled_from(POSITIONAL_AS_OUTPUT)) if which == 7
                      else draw(st.sampled_from(POSITIONAL_BAD)))
        parts.insert(draw(st.integers(0, len(parts))), [positional])
        inputs.append(positional)
    return [command, *prefix, *(tok for part in parts for tok in part)], inputs


EASY_PAIR = ["--start", *EASY_START, "--goal", *EASY_GOAL]
KNOWN_ARGUMENTS: dict[str, list[list[str]]] = {
    # the defects, run every time before the drawn examples
    "run": [
        ["run", *CHEAP_PLAN, *EASY_PAIR, *TINY_VIDEO, "--camera", "nosuch"],        # item 8
        ["run", *CHEAP_PLAN, *EASY_PAIR, *TINY_VIDEO, "--width", "4000"],           # item 8
        ["run", *CHEAP_PLAN, "--no-viz", "--goal", "0", "250", "52.5", "1.5708", "0"],  # item 2: into the floor
    ],
    "plan": [
        ["plan", *CHEAP_PLAN, *EASY_PAIR, "--out-dir", "file.txt"],                 # item 7
        ["plan", *CHEAP_PLAN, *EASY_PAIR, "--out-dir", "/proc/x"],                  # item 7
        ["plan", *CHEAP_PLAN, *EASY_PAIR, "--out-dir", "in.json"],
        ["plan", *CHEAP_PLAN, "--seed", "1", "--resolution", "1000"],               # item 1
        ["plan", *CHEAP_PLAN, "--goal", "0", "0", "-287.5", "0", "0"],                # item 2
        ["plan", *CHEAP_PLAN, *EASY_PAIR, "--out-dir", LONG_NAME],                  # a name too long
        ["plan", *CHEAP_PLAN, *EASY_PAIR, "--out-dir", f"out/{LONG_NAME}/sub"],     # ... below a new folder
        ["plan", *CHEAP_PLAN, *EASY_PAIR, "--out-dir", "."],                        # a user's manifest.json
    ],
    "verify": [["verify", "in.json", *extra] for extra in (
        ["--out", "in.json"], ["--out", "link.json"], ["--out", "notes/../in.json"],  # item 4
        ["--out", "notes"], ["--out", "/proc/x/v.json"], ["--out", ""],             # item 7
        ["--resolution", "1e-9"],                                                    # item 11
        ["--out", f"{LONG_NAME}.json"], ["--out", f"out/{LONG_NAME}.json"], ["--out", f"{NEAR_LIMIT}.json"],
    )] + [["verify", name] for name in POSITIONAL_AS_OUTPUT[:1]],
    "render": [["render", "in.json", *TINY_VIDEO, *extra] for extra in (
        ["--out", "in.json"], ["--out", "./in.json"],                                # item 4
        ["--out", "/proc/x/v.mp4"], ["--out", ""], ["--out", "."], ["--out", "notes"], ["--out", "out/v.json"],
        ["--camera", "nosuch"], ["--width", "1"],                                    # items 8, 13
        ["--out", f"{LONG_NAME}.mp4"], ["--out", f"out/{LONG_NAME}.mp4"], ["--out", f"{NEAR_LIMIT}.mp4"],
    )] + [["render", name, *TINY_VIDEO] for name in POSITIONAL_AS_OUTPUT[1:3]],
    "figures": [["figures", "in.json", "--out-dir", d] for d in ("/proc/x", "file.txt", "in.json", LONG_NAME,
                                                                   f"out/{LONG_NAME}")]
    + [["figures", "overview.png"]],
    "export": [["export", "--no-thumbnail", "--out-dir", d]
               for d in ("model", "/proc/foo", "notes", "file.txt", LONG_NAME, f"out/{LONG_NAME}", NEAR_LIMIT)],
    "bench": [["bench", "--seeds", "2", "--iterations", "1", "--no-verify", "--executor", "serial"]],  # all fail
}


def _known_arguments(command: str) -> Any:
    """Decorator: the KNOWN_ARGUMENTS of ``command`` as explicit examples."""
    def apply(test: Any) -> Any:
        for argv in KNOWN_ARGUMENTS[command]:
            inputs = [argv[1]] if command in ("verify", "render", "figures") else []
            test = example(case=(argv, inputs))(test)
        return test

    return apply


def _asks_help(argv: Sequence[str]) -> bool:
    """Whether argparse would print help for a token of ``argv`` (``-h``, ``-vh``,
    ``--help`` or a prefix of it) before it sees the rest."""
    for tok in argv:
        if tok == "--":
            return False
        if tok.startswith("--h") and "--help".startswith(tok):
            return True
        if tok.startswith("-") and not tok.startswith("--") and "h" in tok and set(tok[1:]) <= set("hvq"):
            return True
    return False


def _check_arguments(command: str, case: tuple[list[str], list[str]], base: dict[str, Any],
                     capfd: pytest.CaptureFixture[str]) -> Outcome:
    argv, inputs = case
    with _sandbox(json.dumps(base).encode()) as box:
        for name in set(inputs) & set(POSITIONAL_AS_OUTPUT):
            (box.root / name).write_bytes(box.path_json.read_bytes())
        o = _check(argv, inputs, box, capfd)
    if any(t in ("--bogus", "-x") for t in argv[1:]) and not _asks_help(argv):
        assert o.code == 2, f"an unknown argument was not refused: exit {o.code}"
    return o


@pytest.mark.slow
@_settings(15)
@_known_arguments("run")
@given(case=argument_lists("run"))
def test_run_takes_any_arguments(bases: None, capfd: pytest.CaptureFixture[str], case: tuple) -> None:
    _check_arguments("run", case, _BASES["short"], capfd)


@pytest.mark.slow
@_settings(30)
@_known_arguments("plan")
@given(case=argument_lists("plan"))
def test_plan_takes_any_arguments(bases: None, capfd: pytest.CaptureFixture[str], case: tuple) -> None:
    _check_arguments("plan", case, _BASES["short"], capfd)


@pytest.mark.slow
@_settings(25)
@_known_arguments("verify")
@given(case=argument_lists("verify"))
def test_verify_takes_any_arguments(bases: None, capfd: pytest.CaptureFixture[str], case: tuple) -> None:
    _check_arguments("verify", case, _BASES["short"], capfd)


@pytest.mark.slow
@_settings(15)
@_known_arguments("render")
@given(case=argument_lists("render"))
def test_render_takes_any_arguments(bases: None, capfd: pytest.CaptureFixture[str], case: tuple) -> None:
    _check_arguments("render", case, _BASES["short"], capfd)


@pytest.mark.slow
@_settings(12)
@_known_arguments("figures")
@given(case=argument_lists("figures"))
def test_figures_takes_any_arguments(bases: None, capfd: pytest.CaptureFixture[str], case: tuple) -> None:
    _check_arguments("figures", case, _BASES["short"], capfd)


@pytest.mark.slow
@_settings(15)
@_known_arguments("export")
@given(case=argument_lists("export"))
def test_export_takes_any_arguments(bases: None, capfd: pytest.CaptureFixture[str], case: tuple) -> None:
    _check_arguments("export", case, _BASES["short"], capfd)


@pytest.mark.slow
@_settings(15)
@_known_arguments("bench")
@given(case=argument_lists("bench"))
def test_bench_takes_any_arguments(bases: None, capfd: pytest.CaptureFixture[str], case: tuple) -> None:
    o = _check_arguments("bench", case, _BASES["short"], capfd)
    if re.search(r"^treemission +0/", o.out, re.M):
        assert o.code == 1, f"bench exited {o.code} although every run failed"


@_settings(25)
@example(word="nosuch", rest=[])
@given(word=st.one_of(st.sampled_from(["nosuch", "plna", "RUN", "Plan", "verfy", "exports", "path.json"]),
                      st.text(st.characters(whitelist_categories=("Ll", "Lu", "Nd")), min_size=1, max_size=8)),
       rest=st.lists(st.sampled_from(PLAN_FLAGS).flatmap(flag_uses) | junk_tokens, max_size=3))
def test_an_unknown_command_names_the_commands(bases: None, capfd: pytest.CaptureFixture[str], word: str,
                                               rest: list[list[str]]) -> None:
    if word in SUBCOMMANDS:
        return
    argv = [word, *CHEAP_PLAN, "--no-viz", *(t for part in rest for t in part)]
    with _sandbox(json.dumps(_BASES["short"]).encode()) as box:
        o = _check(argv, [], box, capfd)
    if not _asks_help(argv):
        assert o.code == 2 and all(c in o.err for c in SUBCOMMANDS), (
            f"unknown command {word!r}: exit {o.code}, stderr {o.err!r}")


# ---------------------------------------------------------------------------------------
# Numbers that ask for unbounded work: refused in one line, quickly


@pytest.mark.parametrize(("argv", "codes"), [
    (["plan", "--goal", "1e12", "0", "512.5", "0", "0"], {2}),
    (["plan", "--start", "1e308", "0", "0", "0", "0"], {2}),
    (["plan", "--resolution", "1e-6"], {0, 1, 2}),
    (["verify", "sample.json", "--resolution", "1e-9"], {2}),
], ids=["goal-1e12", "start-1e308", "plan-resolution-1e-6", "verify-resolution-1e-9"])
def test_numbers_asking_for_unbounded_work_are_refused(bases: None, capfd: pytest.CaptureFixture[str],
                                                       argv: list[str], codes: set[int]) -> None:
    """A pose a million km out, or a resolution a million times finer than the
    default, ends within seconds: refused (exit 2) where the number is beyond any
    working volume or the frames a replay may need."""
    with _sandbox(json.dumps(_BASES["short"]).encode()) as box:
        (box.root / "sample.json").write_text(json.dumps(_BASES["sample"]))
        if argv[0] == "plan":
            argv = [*argv[:1], *CHEAP_PLAN, *argv[1:]]
        o = _check(argv, ["sample.json"], box, capfd, limit=10.0)
    assert o.code in codes, f"exit {o.code}, stderr {o.err!r}"


# ---------------------------------------------------------------------------------------
# Real processes: what a user sees


def _subprocess_cases() -> list[tuple[str, list[str], dict[str, str | None], set[int]]]:
    plan_easy = ["plan", "--start", *EASY_START, "--goal", *EASY_GOAL, "--seed", "1", "--smooth-attempts", "5"]
    return [
        ("deep-json", ["verify", "deep.json"], {}, {2}),
        ("huge-number", ["verify", "huge.json"], {}, {2}),
        ("plan-out-dir-file", [*plan_easy, "--out-dir", "file.txt"], {}, {2}),
        ("render-out-proc", ["render", "in.json", "--out", "/proc/x/v.mp4", *TINY_VIDEO], {}, {2}),
        ("export-out-proc", ["export", "--no-thumbnail", "--out-dir", "/proc/foo"], {}, {2}),
        ("verify-without-gl", ["verify", "in.json", "--out", "out/v.json"], {"MUJOCO_GL": "nosuch"}, {0}),
        ("endless-input", ["verify", "/dev/zero"], {}, {2}),            # read under a 3 GB cap
        ("non-utf8-name", ["verify", "in.json", "--out", "\udcff.json"], {"PYTHONIOENCODING": "utf-8"}, {0, 2}),
        ("render-gl-nosuch", ["render", "in.json", *TINY_VIDEO], {"MUJOCO_GL": "nosuch"}, {1, 2}),
        ("render-glfw-no-display", ["render", "in.json", *TINY_VIDEO], {"MUJOCO_GL": "glfw", "DISPLAY": None,
                                                                        "WAYLAND_DISPLAY": None}, {1, 2}),
    ]


@pytest.mark.slow
@pytest.mark.parametrize(("argv", "env", "codes"), [c[1:] for c in _subprocess_cases()],
                         ids=[c[0] for c in _subprocess_cases()])
def test_a_real_process_shows_no_traceback(bases: None, argv: list[str], env: dict[str, str | None],
                                           codes: set[int]) -> None:
    """Bad places, odd files and a broken GL setting, end to end: one line, the right
    exit code (verification needs no OpenGL, so it succeeds without one)."""
    with _sandbox(json.dumps(_BASES["short"]).encode()) as box:
        (box.root / "deep.json").write_bytes(_nested(100_000, "list"))
        (box.root / "huge.json").write_bytes(_sample_with(smoothed__3__0=1e308))  # a middle waypoint
        before = box.snapshot(argv, ["in.json", "deep.json", "huge.json"])
        o = _run_process(argv, box.root, env, cap_memory="/dev/zero" in argv)
        _assert_contract(o)
        after = box.snapshot(argv, ["in.json", "deep.json", "huge.json"])
        assert not [k for k in before if after.get(k) != before[k]]
    assert o.code in codes, f"exit {o.code}, stderr {o.err!r}"


def test_sandbox_bookkeeping_sees_a_lost_file(bases: None) -> None:
    """The snapshot notices a removed user file and an overwritten input, and exempts
    only the --out target that is not an input."""
    with _sandbox(b"{}") as box:
        argv = ["verify", "in.json", "--out", "file.txt"]
        before = box.snapshot(argv, ["in.json"])
        assert "file.txt" not in before and "in.json" in before and "model/important.txt" in before
        assert {"manifest.json", "notes/manifest.json", "notes/keep.txt", "link.json"} <= set(before)
        (box.root / "model" / "important.txt").unlink()
        (box.root / "in.json").write_text("[]")
        after = box.snapshot(argv, ["in.json"])
        assert "model/important.txt" not in after and after["in.json"] != before["in.json"]
        assert "link.json" in box.snapshot(["verify", "in.json", "--out", "link.json"], ["in.json"])
