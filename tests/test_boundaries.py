"""Property-based tests of the command line's boundaries (issue 6, item 16; issue 16).

The contract (README, "Exit codes"): whatever a user feeds any subcommand, the outcome
is exit 0, 1 or 2 with at most one line on stderr, never a traceback, and no input file
(nor any other file the user had) is changed or removed. Hypothesis writes arbitrary and
mutated JSON documents as path files and feeds them to ``verify``, ``render`` and
``figures``, draws argument lists for every subcommand from known flags with good
and bad values, unknown flags and junk tokens, and writes arbitrary and mutated problem
files (treemission's TOML and OMPL.app's ``.cfg``) with arbitrary small meshes (valid
and broken: soups, open, NaN, huge, degenerate, empty, garbage bytes) for ``plan`` and
``export``.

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
budget that an example may override. No test asserts on wall time: work that the
numbers alone refuse is shown to be refused before any collision checker or MuJoCo model
is built.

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
FORMAT = "treemission.path/3"
FORMAT_V2 = "treemission.path/2"
FORMAT_V1 = "treemission.path/1"
UNITS = {"length": "mm", "angle": "rad"}
SUBCOMMANDS = ("run", "plan", "verify", "render", "figures", "export", "bench")

# Two poses above the open top with a short free motion between them: a plan between
# them takes milliseconds, so examples that use them reach the writing stage quickly.
EASY_START = ["0", "0", "512.5", "0", "0"]
EASY_GOAL = ["0", "0", "552.5", "0.2", "0"]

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


def _call(argv: Sequence[str], capfd: pytest.CaptureFixture[str]) -> Outcome:
    """``main(argv)`` in-process; an exception other than SystemExit propagates (it is
    what a user would see as a traceback). Warnings and log records count as the stderr
    lines a process would print for them (pytest would otherwise swallow them)."""
    capfd.readouterr()
    with warnings.catch_warnings(record=True) as caught, _last_resort_logging() as logged:
        warnings.simplefilter("default")
        for category in SILENT_WARNINGS:
            warnings.filterwarnings("ignore", category=category)
        try:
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
                    if Path(os.path.abspath(p)) in exempt or (not p.is_symlink() and p.resolve() in exempt):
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
           capfd: pytest.CaptureFixture[str]) -> Outcome:
    """Run ``argv`` in ``box`` and assert the whole contract."""
    before = box.snapshot(argv, inputs)
    o = _call(argv, capfd)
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
    if not isinstance(doc, dict) or doc.get("format") not in (FORMAT, FORMAT_V2, FORMAT_V1):
        return INVALID
    extra_v2 = {"space", "pose_layout", "assembly"} if doc["format"] != FORMAT_V1 else set()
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
              Flag("--budget", ("0.5", "30"), ("0", "-1", "x", "", "inf", "nan", "1e308", "86401")),
              Flag("--executor", ("serial",), ("", "nosuch", "local:0", "local:x", "dask://", "local:100000")),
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
    # the issue's defects, run every time before the drawn examples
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
    "bench": [["bench", "--seeds", "2", "--iterations", "1", "--no-verify", "--executor", "serial"],  # all fail
              ["bench", "--seeds", "1", "--iterations", "1", "--no-verify", "--executor", "serial",
               "--budget", "1e308"],                                                            # issue 16, item 10
              ["bench", "--seeds", "1", "--iterations", "1", "--no-verify", "--executor", "local:100000"]],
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
@example(case=(["render", "in.json", "--out", "."], ["in.json"]))  # a folder with no name: its stills have none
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
# Numbers that ask for unbounded work: refused in one line, before any geometry


class GeometryBuiltError(AssertionError):
    """A collision checker or a MuJoCo model was built for a refusal the numbers decide."""


@pytest.fixture()
def no_geometry(monkeypatch: pytest.MonkeyPatch) -> None:
    """Building a collision checker or a MuJoCo model fails the test (issue 16, item 11:
    a 10 s alarm stood for this, and failed on a busy machine)."""
    import treemission.sim.mjcf
    import treemission.workflow.problem

    def never(*args: object, **kwargs: object) -> None:
        raise GeometryBuiltError("a collision checker or MuJoCo model was built before the refusal")

    monkeypatch.setattr(treemission.workflow.problem, "AssemblyChecker", never)
    monkeypatch.setattr(treemission.sim.mjcf, "build_model", never)


@pytest.mark.parametrize("argv", [
    ["plan", "--goal", "1e12", "0", "512.5", "0", "0"],
    ["plan", "--start", "1e308", "0", "0", "0", "0"],
    ["run", "--goal", "1e12", "0", "512.5", "0", "0", *TINY_VIDEO],
    ["plan", "--resolution", "1e-6"],
    ["verify", "sample.json", "--resolution", "1e-9"],
    ["render", "far.json", *TINY_VIDEO],
    ["bench", "--seeds", "1", "--executor", "serial", "--budget", "1e308"],
], ids=["goal-1e12", "start-1e308", "run-goal-1e12", "plan-resolution-1e-6", "verify-resolution-1e-9",
        "render-far-waypoint", "bench-budget-1e308"])
def test_numbers_asking_for_unbounded_work_are_refused(bases: None, capfd: pytest.CaptureFixture[str],
                                                       no_geometry: None, argv: list[str]) -> None:
    """A pose a million km out, a resolution a million times finer than the default, a
    path file's waypoint beyond its problem's volume, a budget of 1e308 s: refused (exit
    2, one line) where the number is beyond the working volume or the frames a replay may
    need, before any collision checker or MuJoCo model is built."""
    with _sandbox(json.dumps(_BASES["short"]).encode()) as box:
        (box.root / "sample.json").write_text(json.dumps(_BASES["sample"]))
        (box.root / "far.json").write_bytes(_sample_with(smoothed__3__0=9000.0))
        if argv[0] in ("plan", "run"):
            argv = [*argv[:1], *CHEAP_PLAN, *argv[1:]]
        o = _check(argv, ["sample.json", "far.json"], box, capfd)
    assert o.code == 2, f"exit {o.code}, stderr {o.err!r}"


# ---------------------------------------------------------------------------------------
# Problem files and meshes: arbitrary TOML and OMPL.app documents, arbitrary small meshes
#
# Every example runs ``plan`` (and now and then ``export``) on a problem file in a fresh
# folder that also holds a valid block and lid, the drawn meshes, and the user's files of
# the path-file sandbox; the contract is the same. Where the answer is known it is asked
# for: a document that is no TOML, or holds an unknown table or key, is refused with exit
# 2; the unchanged base problem plans (exit 0).

def _cube(size: float, centre: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """A closed cube's vertices (8, 3) and outward triangles (12, 3)."""
    v = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]) * size + centre
    f = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6],
                  [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return v, f


def _obj(v: np.ndarray, f: np.ndarray) -> bytes:
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in np.asarray(v, dtype=float).tolist()]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in np.asarray(f, dtype=np.int64)]
    return ("\n".join(lines) + "\n").encode()


def _stl_ascii(v: np.ndarray, f: np.ndarray) -> bytes:
    v = np.asarray(v, dtype=float).tolist()
    out = ["solid drawn"]
    for tri in np.asarray(f, dtype=np.int64):
        out += ["facet normal 0 0 0", "outer loop"]
        out += [f"vertex {v[i][0]!r} {v[i][1]!r} {v[i][2]!r}" if 0 <= i < len(v) else "vertex 0 0 0"
                for i in tri.tolist()]
        out += ["endloop", "endfacet"]
    return ("\n".join([*out, "endsolid drawn"]) + "\n").encode()


def _stl_binary(v: np.ndarray, f: np.ndarray) -> bytes:
    f = np.asarray(f, dtype=np.int64)
    ok = f[(f >= 0).all(axis=1) & (f < len(v)).all(axis=1)] if len(v) else f[:0]
    record = np.zeros(len(ok), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    with np.errstate(all="ignore"):
        record["v"] = np.asarray(v, dtype=np.float64)[ok] if len(ok) else np.zeros((0, 3, 3))
    return b"\0" * 80 + np.uint32(len(ok)).tobytes() + record.tobytes()


def _ply(v: np.ndarray, f: np.ndarray) -> bytes:
    head = (f"ply\nformat ascii 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\n"
            f"property float z\nelement face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n")
    body = [f"{x!r} {y!r} {z!r}" for x, y, z in np.asarray(v, dtype=float).tolist()]
    body += [f"3 {a} {b} {c}" for a, b, c in np.asarray(f, dtype=np.int64)]
    return (head + "\n".join(body) + "\n").encode()


def _dae(v: np.ndarray, f: np.ndarray, up: str = "Z_UP", unit: str | None = None) -> bytes:
    """A COLLADA file of one triangle set (written by hand, so anything can go in)."""
    floats = " ".join(repr(float(x)) for x in np.asarray(v, dtype=float).ravel())
    index = " ".join(str(int(i)) for i in np.asarray(f, dtype=np.int64).ravel())
    unit_xml = "" if unit is None else f'<unit meter="{unit}"/>'
    return f"""<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset>{unit_xml}<up_axis>{up}</up_axis></asset>
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count="{3 * len(v)}">{floats}</float_array>
<technique_common><accessor source="#pa" count="{len(v)}" stride="3"><param name="X" type="float"/>
<param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="{len(f)}"><input semantic="VERTEX" source="#v" offset="0"/><p>{index}</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
</library_visual_scenes><scene><instance_visual_scene url="#s"/></scene></COLLADA>
""".encode()


MESH_WRITERS = {".obj": _obj, ".stl": _stl_ascii, ".ply": _ply}
MESH_KINDS = ("closed", "closed", "soup", "open", "nan", "huge", "tiny", "degenerate", "flat", "empty",
              "random", "bad-index", "two-shells", "garbage")


@st.composite
def small_meshes(draw: st.DrawFn) -> tuple[str, bytes, str]:
    """(kind, file bytes, suffix) of a small mesh, valid or broken."""
    kind = draw(st.sampled_from(MESH_KINDS))
    suffix = draw(st.sampled_from([".obj", ".stl", ".ply", ".stl-binary"]))
    size = draw(st.sampled_from([2.0, 8.0, 30.0]))
    v, f = _cube(size, (0.0, 0.0, draw(st.sampled_from([0.0, 3.0]))))
    if kind == "soup":  # every triangle its own corners
        v, f = v[f.reshape(-1)], np.arange(len(f) * 3).reshape(-1, 3)
    elif kind == "open":
        f = f[: draw(st.integers(1, len(f) - 1))]
    elif kind == "nan":
        v = v.copy()
        v[draw(st.integers(0, len(v) - 1)), draw(st.integers(0, 2))] = draw(st.sampled_from([math.nan, math.inf,
                                                                                              -math.inf]))
    elif kind == "huge":
        v = v * draw(st.sampled_from([1e5, 1e7, 1e30, 1e300]))
    elif kind == "tiny":
        v = v * draw(st.sampled_from([1e-3, 1e-6, 1e-12, 0.0]))
    elif kind == "degenerate":  # every corner on one line
        v = np.outer(np.linspace(0.0, 1.0, len(v)), [1.0, 2.0, 3.0])
    elif kind == "flat":
        v = v.copy()
        v[:, 2] = 0.0
    elif kind == "empty":
        f = f[:0]
    elif kind == "random":
        n = draw(st.integers(3, 9))
        v = np.asarray(draw(st.lists(st.tuples(*[st.floats(-20, 20)] * 3), min_size=n, max_size=n)))
        f = np.asarray(draw(st.lists(st.tuples(*[st.integers(0, n - 1)] * 3), min_size=1, max_size=12)))
    elif kind == "bad-index":
        f = f.copy()
        # -2: OBJ reads "f -1" as the last vertex (a relative index), PLY as no vertex
        f[draw(st.integers(0, len(f) - 1)), 0] = draw(st.sampled_from([len(v), len(v) + 100, -2]))
    elif kind == "two-shells":
        v2, f2 = _cube(size, (size * draw(st.sampled_from([0.5, 2.0])), 0.0, 0.0))
        v, f = np.vstack([v, v2]), np.vstack([f, f2 + len(v)])
    if kind == "garbage":
        data = draw(st.binary(max_size=200) | st.sampled_from([b"", b"solid\nendsolid\n", b"ply\n", b"v 1 2\nf 1\n"]))
        return kind, data, suffix.replace("-binary", "")
    if suffix == ".stl-binary":
        return kind, _stl_binary(v, f), ".stl"
    return kind, MESH_WRITERS[suffix](v, f), suffix


def _toml_key(key: str) -> str:
    return key if re.fullmatch(r"[A-Za-z0-9_-]+", key) else json.dumps(key, ensure_ascii=False)


def _toml_value(value: Any) -> str:
    """``value`` as a TOML value (inline tables for tables)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf") if math.isinf(value) else repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(type(value))


def toml_text(doc: dict[str, Any]) -> str:
    """A TOML document of ``doc``: its scalars first, then a ``[table]`` per table and
    ``[[table]]`` per table of a list of tables."""
    lines = [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in doc.items()
             if not isinstance(v, dict) and not (isinstance(v, list) and v and all(isinstance(x, dict) for x in v))]
    for key, value in doc.items():
        tables = [value] if isinstance(value, dict) else value if (
            isinstance(value, list) and value and all(isinstance(x, dict) for x in value)) else []
        for table in tables:
            lines += ["", f"[[{_toml_key(key)}]]" if not isinstance(value, dict) else f"[{_toml_key(key)}]"]
            lines += [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in table.items()]
    return "\n".join(lines) + "\n"


def _base_toml() -> dict[str, Any]:
    return {
        "problem": {"name": "box", "unit": "mm", "description": "a lid off a block"},
        "static": [{"name": "block", "mesh": "block.stl", "rgba": [0.4, 0.5, 0.7, 1.0]}],
        "moving": {"name": "lid", "mesh": "lid.stl", "density": 1000},
        "start": {"position": [0, 0, 40]},
        "goal": {"position": [0, 0, 80]},
        "volume": {"lower": [-60, -60, 20], "upper": [60, 60, 160]},
        "floor": {"height": -10},
        "camera": [{"name": "overview", "position": [200, -200, 150], "target": [0, 0, 40]}],
    }


NUMBER_JUNK: list[Any] = [0, -1, 1, 0.0, -0.0, 1e-300, 5e-324, 1e-12, 1e6, 1e7, 1e12, 1e30, 1e300, -1e300, math.nan,
                          math.inf, -math.inf, 10**30, -(10**30), 2**63, 360, 720, 180, 179.9, True]
VALUE_JUNK: list[Any] = [*NUMBER_JUNK, "", " ", "x", "mm", "m", "inch", "furlong", "block.stl", "../in.json",
                         "notes", "loop.stl", "missing.stl", "drawn.obj", "lid.stl", "a\nb", "\u00e9", "a\"b",
                         "../../x", "n" * 300, [], [1], [1, 2], [0, 0, 40], [1, 2, 3, 4], [[0, 0, 40]],
                         ["block.stl"], ["lid.stl", "drawn.obj"], {}, {"a": 1}, {"axis": [0, 0, 1], "angle": 1e300},
                         {"lower": [0, 0, 0], "upper": [1, 1, 1]}, [math.nan, 0, 0], [1e308, 0, 0]]
toml_junk = st.one_of(
    st.sampled_from(VALUE_JUNK),
    st.recursive(st.booleans() | st.integers() | st.floats() | st.text(st.characters(blacklist_categories=("Cs",)),
                                                                       max_size=8),
                 lambda inner: st.lists(inner, max_size=4) | st.dictionaries(
                     st.text(st.characters(blacklist_categories=("Cs",)), max_size=6), inner, max_size=3),
                 max_leaves=8),
)
TOML_KEYS = {"problem": ("name", "description", "unit"),
             "static": ("name", "mesh", "visual", "pieces", "position", "quaternion", "rotation", "rgba"),
             "moving": ("name", "mesh", "visual", "pieces", "density", "mass", "axis", "rgba"),
             "start": ("position", "quaternion", "rotation", "note"),
             "goal": ("position", "quaternion", "rotation", "outside", "note"),
             "volume": ("lower", "upper"), "floor": ("height",), "camera": ("name", "position", "target", "fovy"),
             "planning": ("resolution", "clearance")}
TOML_MUTATIONS = (["set"] * 6 + ["shift"] * 2 + ["drawn_mesh"] * 4 + [
    "none", "none", "drop", "drop_table", "unknown_key", "unknown_table", "list_of_tables", "one_table",
    "many_parts", "deep", "rotation", "axis"])


def _table(doc: dict[str, Any], name: str) -> dict[str, Any]:
    """The table ``name`` of ``doc`` (the first of a list of tables), made if missing."""
    value = doc.setdefault(name, {} if name not in ("static", "camera") else [{}])
    if isinstance(value, list):
        if not value or not isinstance(value[0], dict):
            doc[name] = value = [{}]
        return value[0]
    if not isinstance(value, dict):
        doc[name] = value = {}
    return value


@st.composite
def toml_problems(draw: st.DrawFn) -> tuple[bytes, dict[str, bytes], str]:
    """(problem file bytes, other files, what is known): a base problem with one thing
    changed, and the meshes it may name. Known: "ok" (unchanged), "invalid" (no TOML,
    or an unknown table or key) or "unknown"."""
    doc = _base_toml()
    files: dict[str, bytes] = {}
    known = "unknown"
    kind = draw(st.sampled_from(TOML_MUTATIONS))
    table = draw(st.sampled_from(sorted(TOML_KEYS)))
    if kind == "none":
        known = "ok"
    elif kind == "set":
        _table(doc, table)[draw(st.sampled_from(TOML_KEYS[table]))] = draw(toml_junk)
    elif kind == "shift":
        vectors = [(t, k) for t in ("start", "goal", "volume", "camera") for k, v in _table(doc, t).items()
                   if isinstance(v, list)]
        t, k = draw(st.sampled_from(vectors))
        vector = _table(doc, t)[k]
        vector[draw(st.integers(0, len(vector) - 1))] += draw(st.sampled_from([1e-9, 0.5, 25.0, -100.0, 1e6, 1e300]))
    elif kind == "drawn_mesh":
        mesh_kind, data, suffix = draw(small_meshes())
        event(f"mesh {mesh_kind}")
        name = f"drawn{suffix}"
        files[name] = data
        where = draw(st.sampled_from(["moving", "static", "visual", "pieces", "moving-mass"]))
        if where in ("moving", "moving-mass"):
            doc["moving"]["mesh"] = name
            if where == "moving-mass":
                del doc["moving"]["density"]
                doc["moving"]["mass"] = draw(st.sampled_from([1e-6, 0.01, 1.0, 1e6]))
        elif where == "static":
            doc["static"][0]["mesh"] = name
        elif where == "visual":
            _table(doc, draw(st.sampled_from(["moving", "static"])))["visual"] = name
        else:
            _table(doc, draw(st.sampled_from(["moving", "static"])))["pieces"] = [name]
    elif kind == "drop":
        t = _table(doc, table)
        if t:
            del t[draw(st.sampled_from(sorted(t)))]
    elif kind == "drop_table":
        doc.pop(table, None)
    elif kind == "unknown_key":
        _table(doc, table)[draw(st.sampled_from(["densty", "positon", "x", "Name"]))] = 1
        known = "invalid"
    elif kind == "unknown_table":
        doc[draw(st.sampled_from(["lid", "Problem", "cameras"]))] = {"a": 1}
        known = "invalid"
    elif kind == "list_of_tables":
        doc["moving"] = [doc["moving"]]
    elif kind == "one_table":
        doc["static"] = doc["static"][0]
    elif kind == "many_parts":
        doc["static"] = [dict(doc["static"][0], name=draw(st.sampled_from(["block", "b2", "lid", "world", "floor"])))
                         for _ in range(draw(st.sampled_from([2, 3])))]
    elif kind == "deep":
        depth = draw(st.sampled_from([10, 200, 2000]))
        inner: Any = draw(st.sampled_from([1, "x", []]))
        for _ in range(depth):
            inner = [inner] if draw(st.booleans()) else {"a": inner}
        _table(doc, table)["note" if table in ("start", "goal") else TOML_KEYS[table][0]] = inner
    elif kind == "rotation":
        _table(doc, draw(st.sampled_from(["start", "goal", "static"])))[draw(st.sampled_from(
            ["rotation", "quaternion"]))] = draw(st.sampled_from([
                {"axis": [0, 0, 1], "angle": 90}, {"axis": [0, 0, 0], "angle": 10}, [1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5],
                [1, 1, 0, 0], [0, 0, 0, 0], {"axis": [1, 0, 0], "angle": 1e6}]))
    elif kind == "axis":
        doc["moving"]["axis"] = draw(st.sampled_from([[0, 0, 1], [1, 0, 0], [0, 0, 0], [1e-12, 0, 0], [1, 1, 1]]))
    try:
        text = toml_text(doc)
    except RecursionError:
        text = "x = " + "[" * 5000 + "]" * 5000 + "\n"
        known = "invalid"
    data = text.encode("utf-8")
    damage = draw(st.sampled_from(["none"] * 10 + ["truncate", "insert", "bom", "binary"]))
    if damage == "truncate":
        data = data[: draw(st.integers(0, max(0, len(data) - 1)))]
    elif damage == "insert":
        at = draw(st.integers(0, len(data)))
        data = data[:at] + draw(st.sampled_from([b"[", b"]", b"=", b"\x00", b"\xff", b'"', b"\n[x]\n"])) + data[at:]
    elif damage == "bom":
        data = b"\xef\xbb\xbf" + data
    elif damage == "binary":
        data = draw(st.binary(max_size=64))
    if damage != "none":
        known = "unknown"
    return data, files, known


def _base_cfg() -> str:
    return ("[problem]\nname = rod\nworld = world.dae\nrobot = robot.dae\n"
            "start.x = 0\nstart.y = 0\nstart.z = 40\nstart.theta = 0\nstart.axis.x = 0\nstart.axis.y = 0\n"
            "start.axis.z = 1\ngoal.x = 0\ngoal.y = 0\ngoal.z = 80\ngoal.theta = 0.5\ngoal.axis.x = 0\n"
            "goal.axis.y = 0\ngoal.axis.z = 1\nvolume.min.x = -60\nvolume.min.y = -60\nvolume.min.z = 20\n"
            "volume.max.x = 60\nvolume.max.y = 60\nvolume.max.z = 160\n\n[planner]\nrrtconnect=\n")


CFG_JUNK = ["", " ", "nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "abc", "0x10", "1_000", "9" * 400, "1e6",
            "2e6", "3.14", "-0", "robot.dae", "world.dae", "drawn.dae", "missing.dae", "loop.dae", "in.json",
            "notes", "../in.json", "a<b", "n" * 300, "1 2", "=", "#"]


@st.composite
def cfg_problems(draw: st.DrawFn) -> tuple[bytes, dict[str, bytes], str]:
    """(.cfg bytes, other files, what is known) of an OMPL.app problem with one thing
    changed: a value, a line, or a mesh (drawn, with any up axis and unit)."""
    lines = _base_cfg().splitlines()
    files: dict[str, bytes] = {}
    known = "unknown"
    keyed = [i for i, line in enumerate(lines) if "=" in line and not line.startswith("[")]
    kind = draw(st.sampled_from(["value"] * 5 + ["mesh"] * 4 + ["none", "drop", "twice", "garbage", "section",
                                                                 "control", "2d"]))
    if kind == "none":
        known = "ok"
    elif kind == "value":
        i = draw(st.sampled_from(keyed))
        lines[i] = lines[i].split("=")[0] + "= " + draw(st.sampled_from(CFG_JUNK) | st.text(max_size=8).filter(
            lambda t: "\n" not in t and "\r" not in t))
    elif kind == "mesh":
        mesh_kind, _, _ = draw(small_meshes())
        v, f = _cube(draw(st.sampled_from([4.0, 20.0])))
        if mesh_kind == "nan":
            v = v.copy()
            v[0, 0] = math.nan
        elif mesh_kind == "huge":
            v = v * 1e30
        elif mesh_kind == "open":
            f = f[:5]
        elif mesh_kind == "bad-index":
            f = f.copy()
            f[0, 0] = 99
        elif mesh_kind in ("tiny", "empty"):
            v = v * 1e-9 if mesh_kind == "tiny" else v
            f = f if mesh_kind == "tiny" else f[:0]
        up = draw(st.sampled_from(["Z_UP", "Y_UP", "X_UP", "W_UP", "", " Z_UP "]))
        unit = draw(st.sampled_from([None, None, "1", "0.001", "0", "-1", "abc", "1e300", "nan"]))
        data = _dae(v, f, up, unit) if mesh_kind != "garbage" else draw(st.binary(max_size=100))
        files["drawn.dae"] = data
        event(f"dae {mesh_kind} {up!r} {unit}")
        which = draw(st.sampled_from(["robot", "world"]))
        lines = [f"{which} = drawn.dae" if line.startswith(f"{which} =") else line for line in lines]
    elif kind == "drop":
        del lines[draw(st.sampled_from(keyed))]
    elif kind == "twice":
        i = draw(st.sampled_from(keyed))
        lines.insert(i, lines[i])
    elif kind == "garbage":
        lines.insert(draw(st.integers(0, len(lines))), draw(st.sampled_from(["junk", "[", "x y", "\x00", "=1"])))
    elif kind == "section":
        lines[0] = draw(st.sampled_from(["[Problem]", "[planner]", "", "[problem"]))
    elif kind == "control":
        lines.insert(1, "control = kinematic_car")
    elif kind == "2d":
        lines = [line for line in lines if not line.startswith(("start.z", "start.axis", "goal.z", "goal.axis"))]
    return ("\n".join(lines) + "\n").encode("utf-8"), files, known


@contextlib.contextmanager
def _problem_sandbox(name: str, data: bytes, files: dict[str, bytes]) -> Iterator[Sandbox]:
    """The path-file sandbox with the problem file ``name``, a block and a lid (as STL
    and COLLADA), a loop of symbolic links named like a mesh, and ``files``."""
    import trimesh

    with _sandbox(json.dumps(_BASES["short"]).encode() if _BASES else b"{}") as box:
        v, f = _cube(20.0)
        block = trimesh.Trimesh(v, f, process=False)
        lid = trimesh.Trimesh(*_cube(10.0), process=False)
        block.export(box.root / "block.stl")
        lid.export(box.root / "lid.stl")
        (box.root / "world.dae").write_bytes(_dae(v, f, "Y_UP"))
        (box.root / "robot.dae").write_bytes(_dae(*_cube(10.0), "Y_UP"))
        for loop in ("loop.stl", "loop.dae"):
            (box.root / loop).symlink_to(loop)
        for file, content in files.items():
            (box.root / file).write_bytes(content)
        (box.root / name).write_bytes(data)
        yield box


PROBLEM_INPUTS = ("p.toml", "p.cfg", "block.stl", "lid.stl", "world.dae", "robot.dae", "drawn.obj", "drawn.stl",
                  "drawn.ply", "drawn.dae", "in.json")


def _check_problem(name: str, data: bytes, files: dict[str, bytes], known: str, command: str,
                   capfd: pytest.CaptureFixture[str]) -> Outcome:
    argv = (["plan", "--problem", name, "--iterations", "30", "--smooth-attempts", "2", "--seed", "1",
             "--out-dir", "out", "-q"] if command == "plan" else
            ["export", "--problem", name, "--no-thumbnail", "--out-dir", "exported"])
    with _problem_sandbox(name, data, files) as box:
        o = _check(argv, PROBLEM_INPUTS, box, capfd)
    if known == "invalid":
        assert o.code == 2, f"a broken problem file was not refused: exit {o.code}, stderr {o.err!r}"
    elif known == "ok":
        assert o.code == 0, f"the base problem failed: exit {o.code}, stderr {o.err!r}"
    return o


def _known_problems() -> list[tuple[str, str, tuple[bytes, dict[str, bytes], str], int]]:
    """The issue's problem files: (id, command, (bytes, files, known), exit code)."""
    base = toml_text(_base_toml())

    def swap(old: str, new: str) -> str:
        assert old in base, old
        return base.replace(old, new, 1)

    huge = _obj(*_cube(10.0)).replace(b"v -5.0", b"v -1e+30", 1)
    assert b"v -1e+30" in huge
    camera = '\n[[camera]]\nname = "{}"\nposition = [200, 0, 100]\ntarget = [0, 0, 0]\nfovy = {}\n'
    cfg = _base_cfg()
    return [
        ("base", "plan", (base.encode(), {}, "ok"), 0),
        ("vertex-1e30", "plan", (swap('mesh = "block.stl"', 'mesh = "drawn.obj"').encode(), {"drawn.obj": huge},
                                 "unknown"), 2),
        ("corner-1e308", "plan", (swap("upper = [60, 60, 160]", "upper = [1e308, 60, 160]").encode(), {}, "unknown"),
         2),
        ("mass-1e-12", "plan", (swap("density = 1000", "mass = 1e-12").encode(), {}, "unknown"), 2),
        ("density-1e30", "plan", (swap("density = 1000", "density = 1e30").encode(), {}, "unknown"), 2),
        ("symlink-loop", "plan", (swap('mesh = "lid.stl"', 'mesh = "loop.stl"').encode(), {}, "unknown"), 2),
        ("deep-arrays", "plan", (swap("[start]\n", "[start]\nnote = " + "[" * 3000 + "]" * 3000 + "\n").encode(), {},
                                 "invalid"), 2),
        ("deep-tables", "plan", (swap("[start]\n", "[start]\nnote = " + "{a=" * 3000 + "1" + "}" * 3000 + "\n"
                                      ).encode(), {}, "invalid"), 2),
        ("deep-mixed", "plan", (swap("position = [0, 0, 40]", "position = " + "[{a=" * 1500 + "1" + "}]" * 1500
                                     ).encode(), {}, "invalid"), 2),
        ("fovy-720", "export", ((base + camera.format("c", 720)).encode(), {}, "unknown"), 2),
        ("two-cameras", "export", ((base + camera.format("c", 45) + camera.format("c", 30)).encode(), {}, "unknown"),
         2),
        ("soup", "plan", (swap('mesh = "lid.stl"', 'mesh = "drawn.obj"').encode(),
                          {"drawn.obj": _obj(_cube(10.0)[0][_cube(10.0)[1].reshape(-1)], np.arange(36).reshape(-1, 3))},
                          "unknown"), 0),
        ("nan-vertex", "plan", (swap('mesh = "lid.stl"', 'mesh = "drawn.stl"').encode(),
                                {"drawn.stl": _stl_binary(np.vstack([_cube(10.0)[0][:7], [[math.nan, 0, 0]]]),
                                                          _cube(10.0)[1])}, "unknown"), 2),
        ("empty-mesh", "plan", (swap('mesh = "lid.stl"', 'mesh = "drawn.ply"').encode(), {"drawn.ply": b""},
                                "unknown"), 2),
        ("garbage-mesh", "plan", (swap('mesh = "block.stl"', 'mesh = "drawn.stl"').encode(),
                                  {"drawn.stl": b"\x00\xffsolid"}, "unknown"), 2),
        ("cfg-base", "plan", (cfg.encode(), {}, "ok"), 0),
        ("cfg-w-up", "plan", (cfg.replace("robot = robot.dae", "robot = drawn.dae").encode(),
                              {"drawn.dae": _dae(*_cube(10.0), "W_UP")}, "unknown"), 2),
        ("cfg-unit", "plan", (cfg.replace("world = world.dae", "world = drawn.dae").encode(),
                              {"drawn.dae": _dae(*_cube(20.0), "Y_UP", "abc")}, "unknown"), 2),
        ("cfg-volume-1e308", "plan", (cfg.replace("volume.max.x = 60", "volume.max.x = 1e308").encode(), {},
                                      "unknown"), 2),
    ]


@pytest.mark.parametrize(("command", "case", "code"), [c[1:] for c in _known_problems()],
                         ids=[c[0] for c in _known_problems()])
def test_the_issues_problem_files_are_one_line_before_any_work(bases: None, capfd: pytest.CaptureFixture[str],
                                                               command: str, case: tuple, code: int) -> None:
    """Issue 16, item 10: each of these ended in a traceback (or, for the COLLADA up axis,
    named the wrong cause), or passed the reader and failed in MuJoCo."""
    data, files, known = case
    name = "p.cfg" if data.startswith(b"[problem]\nname = rod") else "p.toml"
    o = _check_problem(name, data, files, known, command, capfd)
    assert o.code == code, f"exit {o.code}, stderr {o.err!r}"


@pytest.mark.slow
@_settings(40)
@given(case=toml_problems())
def test_plan_reads_any_toml_problem(bases: None, capfd: pytest.CaptureFixture[str],
                                     case: tuple[bytes, dict[str, bytes], str]) -> None:
    _check_problem("p.toml", *case, "plan", capfd)


@pytest.mark.slow
@_settings(15)
@given(case=toml_problems())
def test_export_reads_any_toml_problem(bases: None, capfd: pytest.CaptureFixture[str],
                                       case: tuple[bytes, dict[str, bytes], str]) -> None:
    data, files, known = case
    if any(k.startswith("drawn") for k in files):  # a drawn mesh may need CoACD's pieces: plan tests those
        files = {}
        data = toml_text(_base_toml()).encode()
        known = "ok"
    _check_problem("p.toml", data, files, known, "export", capfd)


def _base_removable_toml() -> dict[str, Any]:
    """A problem of two parts that may leave: a lid on the block, and a second lid above
    it that only translates."""
    doc = _base_toml()
    del doc["moving"], doc["start"]
    doc["removable"] = [{"name": "lid", "mesh": "lid.stl", "density": 1000, "position": [0, 0, 40]},
                        {"name": "cap", "mesh": "lid.stl", "mass": 0.1, "position": [0, 0, 70], "space": "R3",
                         "goal": {"position": [30, 0, 120]}, "clearance": 0.5, "resolution": 2, "note": "on top"}]
    return doc


REMOVABLE_KEYS = ("name", "mesh", "visual", "pieces", "density", "mass", "axis", "rgba", "position", "quaternion",
                  "rotation", "goal", "space", "clearance", "resolution", "note")
REMOVABLE_MUTATIONS = (["set"] * 6 + ["goal"] * 3 + ["drop"] * 2 + ["drawn_mesh"] * 2 + [
    "none", "single_too", "one_table", "rename", "no_default_goal", "many", "axis", "empty"])


@st.composite
def removable_problems(draw: st.DrawFn) -> tuple[bytes, dict[str, bytes]]:
    """(problem file bytes, other files): the base disassembly with one thing changed."""
    doc = _base_removable_toml()
    files: dict[str, bytes] = {}
    part = doc["removable"][draw(st.integers(0, 1))]
    kind = draw(st.sampled_from(REMOVABLE_MUTATIONS))
    event(f"removable {kind}")
    if kind == "set":
        part[draw(st.sampled_from(REMOVABLE_KEYS))] = draw(toml_junk)
    elif kind == "goal":
        goal = part.setdefault("goal", {})
        if not isinstance(goal, dict):
            goal = part["goal"] = {}
        goal[draw(st.sampled_from(["position", "quaternion", "rotation", "outside", "note"]))] = draw(toml_junk)
    elif kind == "drop":
        del part[draw(st.sampled_from(sorted(part)))]
    elif kind == "drawn_mesh":
        _kind, data, suffix = draw(small_meshes())
        files[f"drawn{suffix}"] = data
        part[draw(st.sampled_from(["mesh", "visual"]))] = f"drawn{suffix}"
        if draw(st.booleans()):
            part["pieces"] = [f"drawn{suffix}"]
    elif kind == "single_too":
        doc[draw(st.sampled_from(["moving", "start"]))] = _base_toml()[draw(st.sampled_from(["moving", "start"]))]
    elif kind == "one_table":
        doc["removable"] = part
    elif kind == "rename":
        part["name"] = draw(st.sampled_from(["lid", "cap", "block", "floor", "world", "", "a b"]))
    elif kind == "no_default_goal":
        doc.pop("goal")
    elif kind == "many":
        doc["removable"] = [dict(part, name=f"p{i}", position=[0, 0, 30 + 12 * i])
                            for i in range(draw(st.sampled_from([3, 6])))]
    elif kind == "axis":
        part["axis"] = draw(st.sampled_from([[0, 0, 1], [1, 0, 0], [0, 0, 0]]))
    elif kind == "empty":
        doc["removable"] = [{}]
    return toml_text(doc).encode("utf-8"), files


@_settings(40)
@given(case=removable_problems())
def test_any_file_of_removable_parts_reads_or_is_one_line(case: tuple[bytes, dict[str, bytes]]) -> None:
    """A file of [[removable]] parts, the base one with anything changed, reads as a
    disassembly whose every step is a single-part problem, or is refused with one
    line: never another exception."""
    import trimesh

    from treemission.assemblies.toml_problem import read_toml_disassembly
    from treemission.errors import InputError

    data, files = case
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        trimesh.Trimesh(*_cube(20.0), process=False).export(root / "block.stl")
        trimesh.Trimesh(*_cube(10.0), process=False).export(root / "lid.stl")
        for name, content in files.items():
            (root / name).write_bytes(content)
        (root / "p.toml").write_bytes(data)
        try:
            d = read_toml_disassembly(root / "p.toml")
            for name in d.part_names:
                d.stage(name)
        except InputError as exc:
            assert "\n" not in str(exc) and str(exc), repr(str(exc))


@pytest.mark.slow
@_settings(30)
@given(case=cfg_problems())
def test_plan_reads_any_ompl_problem(bases: None, capfd: pytest.CaptureFixture[str],
                                     case: tuple[bytes, dict[str, bytes], str]) -> None:
    _check_problem("p.cfg", *case, "plan", capfd)


FLAT_BOX_OBJ = b"".join([
    *(f"v {x} {y} 0.0\nv {x} {y} 0.0\n".encode() for x in (-1.0, 1.0) for y in (-1.0, 1.0)),
    b"f 1 2 4\nf 1 4 3\nf 5 7 8\nf 5 8 6\nf 1 5 6\nf 1 6 2\nf 3 4 8\nf 3 8 7\nf 1 3 7\nf 1 7 5\nf 2 6 8\nf 2 8 4\n"])
"""A closed box whose top and bottom vertices coincide: no volume."""


@pytest.mark.slow
@_settings(40)
@given(mesh=small_meshes(), where=st.sampled_from(["mesh", "static", "pieces", "visual"]))
@example(mesh=("flat", FLAT_BOX_OBJ, ".obj"), where="mesh")  # a closed box of no height: numpy warned
def test_plan_reads_any_small_mesh(bases: None, capfd: pytest.CaptureFixture[str], mesh: tuple[str, bytes, str],
                                   where: str) -> None:
    kind, data, suffix = mesh
    event(f"mesh {kind}")
    doc = _base_toml()
    name = f"drawn{suffix}"
    if where == "mesh":
        doc["moving"]["mesh"] = name
    elif where == "static":
        doc["static"][0]["mesh"] = name
    else:
        doc["moving"][where] = [name] if where == "pieces" else name
    o = _check_problem("p.toml", toml_text(doc).encode(), {name: data}, "unknown", "plan", capfd)
    # STL holds corners, not indices: a bad index cannot be written there (its writer
    # keeps the triangles it can), and OBJ's negative indices are relative ones
    indexed = suffix == ".ply" or (suffix == ".obj" and b"f -" not in data)
    broken = kind in ("nan", "empty") or (kind == "bad-index" and indexed)
    if broken and where in ("mesh", "static"):
        assert o.code == 2, f"a {kind} mesh was not refused: exit {o.code}, stderr {o.err!r}"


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
