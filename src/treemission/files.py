"""Where treemission writes: output locations checked before the work, and one atomic
writer (the manifest that ties a run's outputs together is :mod:`treemission.io.manifest`).

- :func:`check_folder`, :func:`check_file`, :func:`check_not_inputs`: raise
  :class:`~treemission.errors.InputError` unless an output location can be used (a folder
  that exists or can be created and is writable; a file that is not a folder and is none
  of the command's inputs). Commands call them before they start any work.
- :func:`atomic_file`: the one way a file is written. The bytes go to a hidden temporary
  file in the target's folder, which gets mode :data:`FILE_MODE` and is renamed onto the
  target only when complete, so a reader never sees half a file and an interrupted write
  leaves nothing behind. A write that fails (a full disk) is a
  :class:`~treemission.errors.WriteError` naming the file, with nothing left behind.
  :func:`write_data` writes bytes to the temporary file; :func:`write_bytes_atomic` and
  :func:`write_json_atomic` are built on them.

Messages say what is wrong with the location; the CLI adds which option to change.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import json
import os
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import AbstractContextManager, contextmanager
from pathlib import Path
from typing import Any, Protocol

from .errors import InputError, WriteError

FILE_MODE = 0o644
"""Permission bits of every file treemission writes: results are for others to read."""

_PROBE_PREFIX = ".treemission-probe-"

NAME_MAX_BYTES = 255
"""Longest file or folder name (bytes) Linux file systems take."""

PATH_MAX_BYTES = 4095
"""Longest path (bytes) the Linux system calls take."""


# --- checking locations -------------------------------------------------------------------

def shown(path: Path | str) -> str:
    """A file name for a one-line message: as it is, or quoted with escapes when it holds
    a line break or another unprintable character."""
    text = str(path)
    return text if text.isprintable() else repr(text)


def _nearest_existing(path: Path) -> Path:
    """``path`` itself or its closest ancestor that exists (the root at worst)."""
    p = path
    while not p.exists() and p != p.parent:
        p = p.parent
    return p


def _probe_writable(folder: Path) -> str | None:
    """Create and remove a hidden file in ``folder``; the OS error text if that fails.

    A real attempt rather than ``os.access``: it answers truthfully for root, read-only
    file systems and pseudo file systems such as /proc.
    """
    try:
        fd, name = tempfile.mkstemp(prefix=_PROBE_PREFIX, dir=folder)
    except OSError as exc:
        return exc.strerror or str(exc)
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(name)
    return None


def _check_name(path: Path) -> None:
    """Raise :class:`InputError` when the operating system cannot take ``path`` as a
    name at all: too long, or not encodable as a file name."""
    try:
        encoded = os.fsencode(path)
        longest = max((len(part) for part in encoded.split(b"/")), default=0)
        if longest > NAME_MAX_BYTES or len(encoded) > PATH_MAX_BYTES:
            raise OSError(errno.ENAMETOOLONG, os.strerror(errno.ENAMETOOLONG))
        os.stat(path)
    except FileNotFoundError:
        pass
    except NotADirectoryError:
        pass
    except (OSError, UnicodeError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        raise InputError(f"{shown(path)} cannot be used as a file name ({reason})") from None


def check_folder(folder: Path) -> Path:
    """The absolute ``folder`` if it is a writable folder or can be created as one.

    Raises :class:`InputError` when it (or the part of it that exists) is a file, or
    when nothing can be written there. Creates nothing.
    """
    folder = Path(folder).absolute()
    _check_name(folder)
    existing = _nearest_existing(folder)
    if not existing.is_dir():
        if existing == folder:
            raise InputError(f"{shown(folder)} is a file, not a folder")
        raise InputError(f"cannot create the folder {shown(folder)}: {shown(existing)} is a file")
    reason = _probe_writable(existing)
    if reason is not None:
        if existing == folder:
            raise InputError(f"cannot write into the folder {shown(folder)} ({reason})")
        raise InputError(f"cannot create the folder {shown(folder)}: nothing can be written in {shown(existing)} "
                         f"({reason})")
    return folder


def same_file(a: Path, b: Path) -> bool:
    """True when ``a`` and ``b`` name one file: the same resolved path, or (both
    existing) the same inode, as a hard link or bind mount would make them."""
    if a.resolve() == b.resolve():
        return True
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False


def check_not_inputs(target: Path, inputs: Iterable[Path]) -> None:
    """Raise :class:`InputError` when ``target`` resolves to one of ``inputs``: an input
    file is never overwritten."""
    for source in inputs:
        if same_file(Path(target), Path(source)):
            raise InputError(f"{shown(target)} is the input file {shown(source)}; an input is never overwritten")


def check_file(target: Path, inputs: Iterable[Path] = ()) -> Path:
    """The absolute ``target`` if a file can be written there: it is no folder (nor
    any other non-regular file), its folder passes :func:`check_folder`, and it is none
    of ``inputs``. Raises :class:`InputError` otherwise; creates nothing."""
    target = Path(target).absolute()
    _check_name(target)
    if target.is_dir():
        raise InputError(f"{shown(target)} is a folder, not a file")
    if target.exists() and not target.is_file():
        raise InputError(f"{shown(target)} exists and is not a regular file")
    check_folder(target.parent)
    check_not_inputs(target, inputs)
    return target


# --- writing ------------------------------------------------------------------------------

@contextmanager
def atomic_file(target: Path, suffix: str | None = None) -> Iterator[Path]:
    """Context that yields a temporary path next to ``target`` ending in ``suffix``
    (default: the target's own, so writers that go by the extension work); whatever is
    written there becomes ``target`` with mode :data:`FILE_MODE` when the block ends
    normally, and is removed when it raises.

    The target's folder is created if missing. The temporary file exists (empty) when
    the block starts; a writer may replace or overwrite it. Atomic for readers and for
    interrupts; there is no fsync, so it promises nothing about a power cut.
    """
    target = Path(target)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        # The temporary name stays short enough for the file system, however long the target's.
        fd, name = tempfile.mkstemp(prefix=f".{target.name[:100]}.",
                                    suffix=f".partial{(target.suffix if suffix is None else suffix)[:20]}",
                                    dir=target.parent)
        os.close(fd)
    except OSError as exc:
        raise write_error(target, exc) from exc
    tmp = Path(name)
    try:
        try:
            yield tmp
            os.chmod(tmp, FILE_MODE)
            os.replace(tmp, target)
        except OSError as exc:  # whoever wrote the temporary file: a full disk, a folder gone
            raise write_error(target, exc) from exc
    finally:
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)


def write_error(target: Path, exc: OSError) -> WriteError:
    """The :class:`WriteError` for an ``OSError`` met writing ``target``, in one line."""
    reason = exc.strerror if exc.strerror else " ".join(str(exc).split()) or type(exc).__name__
    return WriteError(f"cannot write {shown(target)} ({reason[:200]})")


def _write_all(fd: int, data: memoryview) -> None:
    """Write all of ``data`` to the file descriptor ``fd`` (the system call may write less)."""
    while data:
        data = data[os.write(fd, data):]


def write_data(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` (created, or truncated), the one low-level write of
    treemission's own files (the temporary file of :func:`atomic_file`)."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    try:
        _write_all(fd, memoryview(data))
    finally:
        os.close(fd)


def write_bytes_atomic(data: bytes, target: Path) -> Path:
    """Write ``data`` to ``target`` through :func:`atomic_file`; returns ``target``."""
    target = Path(target)
    with atomic_file(target) as tmp:
        write_data(tmp, data)
    return target


def json_bytes(doc: Any) -> bytes:
    """``doc`` as the UTF-8 JSON treemission writes (indent 1, no NaN, final newline)."""
    return (json.dumps(doc, indent=1, allow_nan=False) + "\n").encode("utf-8")


def write_json_atomic(doc: Any, target: Path) -> Path:
    """Write ``doc`` as JSON (:func:`json_bytes`) to ``target`` atomically."""
    return write_bytes_atomic(json_bytes(doc), target)


class Sink(Protocol):
    """Where a stage writes its files, by name (``"path.json"``, ``"clearance.png"``):
    :meth:`open` yields a temporary path to write the file to; when the block ends
    normally it becomes the named file (atomically) and the sink records it."""

    folder: Path
    """The folder the names are relative to (for links between the files)."""

    def open(self, name: str) -> AbstractContextManager[Path]:
        """A temporary path (with the name's extension) that becomes ``name``."""
        ...


class FolderSink:
    """A :class:`Sink` into ``folder``: every file written atomically, the names kept
    (:attr:`written`) in the order they were finished."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)
        self.written: list[Path] = []

    def open(self, name: str) -> AbstractContextManager[Path]:
        """See :class:`Sink`."""
        return self._open(name)

    @contextmanager
    def _open(self, name: str) -> Iterator[Path]:
        target = self.folder / name
        with atomic_file(target) as tmp:
            yield tmp
        self.written.append(target)
        self.finished(target)

    def finished(self, target: Path) -> None:
        """Called with each file once it is in place (subclasses record it)."""


def sha256_file(path: Path) -> str:
    """Hex SHA-256 of the bytes of ``path``."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


__all__ = ["FILE_MODE", "FolderSink", "Sink", "atomic_file", "check_file", "check_folder", "check_not_inputs",
           "json_bytes", "same_file", "sha256_file", "shown", "write_bytes_atomic", "write_data", "write_error",
           "write_json_atomic"]
