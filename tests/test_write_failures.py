"""A disk that fills while a command writes (issue 16, item 9): one line, exit 1, and no
file half-written. A run folder keeps a manifest that lists exactly the files of the new
set that it holds, marked incomplete (or the folder is as it was, when not even the new
manifest could be written); an export folder is left as it was.

No real disk fills: the one low-level write of treemission's files
(:func:`treemission.files._write_all`) is made to write part of its bytes and then fail
with ENOSPC, at the k-th write of the command, for every k the command reaches.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
from collections.abc import Iterator
from pathlib import Path

import pytest

import treemission.files
from test_problem_inputs import write_box_problem
from treemission.cli import main
from treemission.files import sha256_file


class DiskFull:
    """Counts the low-level writes and makes the ``fail_at``-th (and every later) one
    write half its bytes and raise ENOSPC, as a filling disk does."""

    def __init__(self, fail_at: int) -> None:
        self.fail_at = fail_at
        self.calls = 0
        self.real = treemission.files._write_all

    def __call__(self, fd: int, data: memoryview) -> None:
        self.calls += 1
        if self.calls < self.fail_at:
            self.real(fd, data)
            return
        os.write(fd, data[: len(data) // 2])
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))


def _snapshot(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): ("dir" if p.is_dir() else hashlib.sha256(p.read_bytes()).hexdigest())
            for p in sorted(folder.rglob("*"))}


def _no_partial_files(folder: Path) -> Iterator[Path]:
    return (p for p in folder.parent.rglob("*") if ".partial" in p.name or p.name.startswith(f".{folder.name}."))


def _one_line_exit_1(capsys: pytest.CaptureFixture[str], args: list[str]) -> str:
    code = main(args)
    out, err = capsys.readouterr()
    assert code == 1, (code, out, err)
    assert err.count("\n") == 1 and "Traceback" not in err and "No space left on device" in err, err
    return err


@pytest.fixture(scope="module")
def box(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_box_problem(tmp_path_factory.mktemp("box"), pieces=True)


RUN_WRITES = 8
"""Writes of ``run --no-viz`` into a folder that held a set: the new (empty) manifest,
then path.json, verification.json and index.html, each followed by the manifest, and
the final manifest."""


@pytest.mark.parametrize("fail_at", range(1, RUN_WRITES + 1))
def test_a_run_that_fills_the_disk_leaves_a_true_manifest_and_no_partial_file(
        box: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch,
        fail_at: int) -> None:
    out = tmp_path / "out"
    assert main(["plan", "--problem", str(box), "--seed", "2", "--out-dir", str(out), "-q"]) == 0
    capsys.readouterr()
    (out / "notes.txt").write_text("a user's file\n")
    before = _snapshot(out)
    disk = DiskFull(fail_at)
    monkeypatch.setattr(treemission.files, "_write_all", disk)
    err = _one_line_exit_1(capsys, ["run", "--problem", str(box), "--seed", "1", "--no-viz", "--out-dir", str(out),
                                    "-q"])
    assert "cannot write" in err and str(out) in err
    monkeypatch.undo()
    assert disk.calls == fail_at  # the command stopped at the failed write
    assert not list(_no_partial_files(out))
    assert (out / "notes.txt").read_text() == "a user's file\n"
    if fail_at == 1:  # not even the new manifest: the folder is as it was
        assert _snapshot(out) == before
        return
    doc = json.loads((out / "manifest.json").read_text())
    assert doc["complete"] is False and doc["seed"] == 1
    present = sorted(p.name for p in out.iterdir() if p.name not in ("manifest.json", "notes.txt"))
    assert sorted(doc["outputs"]) == present  # exactly the files it holds ...
    for name, entry in doc["outputs"].items():  # ... whole, and of this run
        assert entry["sha256"] == sha256_file(out / name)
    assert len(present) == (fail_at - 2) // 2


def test_a_run_that_fills_the_disk_at_the_last_write_then_finishes(box: Path, tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str],
                                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """The count of writes above is the count a complete run makes."""
    disk = DiskFull(RUN_WRITES + 1)
    monkeypatch.setattr(treemission.files, "_write_all", disk)
    out = tmp_path / "out"
    assert main(["plan", "--problem", str(box), "--seed", "2", "--out-dir", str(out), "-q"]) == 0
    disk.calls = 0
    assert main(["run", "--problem", str(box), "--seed", "1", "--no-viz", "--out-dir", str(out), "-q"]) == 0
    assert disk.calls == RUN_WRITES
    assert json.loads((out / "manifest.json").read_text())["complete"] is True


@pytest.mark.parametrize("fail_at", [1, 3, 7])
def test_an_export_that_fills_the_disk_leaves_its_folder_as_it_was(box: Path, tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str],
                                                                  monkeypatch: pytest.MonkeyPatch,
                                                                  fail_at: int) -> None:
    out = tmp_path / "model"
    assert main(["export", "--problem", str(box), "--no-thumbnail", "--out-dir", str(out)]) == 0
    capsys.readouterr()
    before = _snapshot(out)
    monkeypatch.setattr(treemission.files, "_write_all", DiskFull(fail_at))
    err = _one_line_exit_1(capsys, ["export", "--problem", str(box), "--no-thumbnail", "--out-dir", str(out)])
    assert f"cannot write the model folder {out}" in err and "it is left as it was" in err
    assert _snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model"]  # nothing staged is left beside it


def test_a_bench_that_fills_the_disk_is_one_line(box: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(treemission.files, "_write_all", DiskFull(1))
    _one_line_exit_1(capsys, ["bench", "--problem", str(box), "--seeds", "1", "--no-verify", "--executor", "serial",
                              "--out-dir", str(tmp_path / "bench")])
    assert not list(_no_partial_files(tmp_path / "bench"))


@pytest.mark.parametrize("dies", [False, True])
def test_a_video_ffmpeg_could_not_finish_is_no_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                    dies: bool) -> None:
    """ffmpeg writes the video itself: on a full disk it fails writing the MP4's index,
    and imageio's writer took no notice, so a truncated video counted as written. An
    encoder that fails is a one-line WriteError, and the video does not appear. (An
    ffmpeg that says so and exits 1, at the end or at once.)"""
    import imageio_ffmpeg
    import numpy as np

    from treemission.errors import WriteError
    from treemission.files import atomic_file
    from treemission.viz.video.encode import mp4_writer

    fake = tmp_path / "ffmpeg"
    read = "head -c 10 > /dev/null" if dies else "cat > /dev/null"
    fake.write_text(f"#!/bin/sh\n{read}\necho '[out#0/mp4] Error writing trailer: No space left on device' >&2\n"
                    "exit 1\n")
    fake.chmod(0o755)
    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", lambda: str(fake))
    target = tmp_path / "out" / "v.mp4"
    frame = np.zeros((480, 640, 3), dtype=np.uint8)
    with pytest.raises(WriteError, match=r"cannot write .*v\.mp4 \(No space left on device\)") as caught, \
            atomic_file(target) as tmp, mp4_writer(tmp, 2, 23) as append:
        for _ in range(20):
            append(frame)
    assert "\n" not in str(caught.value)
    assert list(target.parent.iterdir()) == []
