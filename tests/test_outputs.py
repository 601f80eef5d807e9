"""Output locations, the atomic writer and the run manifest (treemission.files)."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import pytest

from treemission.errors import InputError
from treemission.files import (
    FILE_MODE,
    atomic_file,
    check_file,
    check_folder,
    sha256_file,
    write_bytes_atomic,
    write_json_atomic,
)
from treemission.io.manifest import MANIFEST_FILE, MANIFEST_FORMAT, RunManifest, read_manifest, update_manifest


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


# --- locations ----------------------------------------------------------------------------

def test_a_folder_that_exists_or_can_be_made_passes_and_nothing_is_created(tmp_path: Path) -> None:
    assert check_folder(tmp_path) == tmp_path
    deep = tmp_path / "a" / "b" / "c"
    assert check_folder(deep) == deep
    assert list(tmp_path.iterdir()) == []  # neither the folders nor a probe file remain


def test_a_regular_file_is_no_folder(tmp_path: Path) -> None:
    f = tmp_path / "f"
    f.write_text("x")
    with pytest.raises(InputError, match="is a file, not a folder"):
        check_folder(f)
    with pytest.raises(InputError, match=f"cannot create the folder .*: {f} is a file"):
        check_folder(f / "sub")
    assert f.read_text() == "x"


def test_a_folder_nothing_can_be_written_in_is_refused() -> None:
    with pytest.raises(InputError, match="cannot create the folder /proc/x: nothing can be written in /proc"):
        check_folder(Path("/proc/x"))
    with pytest.raises(InputError, match="cannot write into the folder /proc"):
        check_folder(Path("/proc"))


def test_an_output_file_may_not_be_a_folder(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="is a folder, not a file"):
        check_file(tmp_path)
    assert check_file(tmp_path / "new" / "v.mp4") == tmp_path / "new" / "v.mp4"
    with pytest.raises(InputError, match="nothing can be written in /proc"):
        check_file(Path("/proc/x/v.mp4"))


def test_an_output_that_is_an_input_is_refused_however_it_is_spelled(tmp_path: Path,
                                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    src = tmp_path / "p.json"
    src.write_text("{}")
    link = tmp_path / "link.json"
    link.symlink_to(src)
    hard = tmp_path / "hard.json"
    os.link(src, hard)
    monkeypatch.chdir(tmp_path)
    for spelling in (src, Path("p.json"), Path("./sub/../p.json"), link, hard):
        with pytest.raises(InputError, match=r"is the input file .*; an input is never overwritten"):
            check_file(spelling, inputs=[Path("p.json")])
    check_file(tmp_path / "q.json", inputs=[src])


# --- writing ------------------------------------------------------------------------------

def test_every_file_written_is_mode_0644_whatever_the_umask(tmp_path: Path) -> None:
    old = os.umask(0o077)
    try:
        a = write_bytes_atomic(b"abc", tmp_path / "a.bin")
        b = write_json_atomic({"x": 1}, tmp_path / "deeper" / "b.json")
    finally:
        os.umask(old)
    assert _mode(a) == _mode(b) == FILE_MODE == 0o644
    assert json.loads(b.read_text()) == {"x": 1}
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["a.bin", "b.json", "deeper"]


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path: Path) -> None:
    target = tmp_path / "removal.mp4"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError), atomic_file(target) as tmp:
        assert tmp.parent == tmp_path and tmp.suffix == ".mp4" and tmp.name.startswith(".removal.mp4.")
        tmp.write_bytes(b"half")
        raise RuntimeError("encoder died")
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["removal.mp4"]
    with pytest.raises(ValueError):  # NaN is not JSON: refused before anything is written
        write_json_atomic({"x": float("nan")}, tmp_path / "n.json")
    assert [p.name for p in tmp_path.iterdir()] == ["removal.mp4"]


# --- the manifest -------------------------------------------------------------------------

def _run(folder: Path, files: dict[str, bytes], seed: int = 1) -> RunManifest:
    manifest = RunManifest(folder, "path.json", seed)
    manifest.begin()
    for name, data in files.items():
        manifest.add(write_bytes_atomic(data, folder / name))
    manifest.finish()
    return manifest


def test_a_run_lists_its_outputs_with_hashes(tmp_path: Path) -> None:
    _run(tmp_path, {"path.json": b"p1", "removal.mp4": b"v1"}, seed=7)
    doc = read_manifest(tmp_path)
    assert doc is not None and doc["format"] == MANIFEST_FORMAT and doc["complete"] is True
    assert doc["seed"] == 7 and doc["path"] == "path.json"
    assert doc["outputs"]["removal.mp4"] == {"sha256": sha256_file(tmp_path / "removal.mp4"), "bytes": 2}
    assert _mode(tmp_path / MANIFEST_FILE) == FILE_MODE


def test_a_new_run_removes_the_previous_set_but_nothing_else(tmp_path: Path) -> None:
    _run(tmp_path, {"path.json": b"p1", "removal.mp4": b"v1", "removal_still.png": b"s1", "overview.png": b"o1"})
    (tmp_path / "overview.png").write_bytes(b"edited by hand")  # no longer what the run wrote
    (tmp_path / "notes.txt").write_text("mine")
    manifest = RunManifest(tmp_path, "path.json", 2)
    removed = manifest.begin()
    assert sorted(p.name for p in removed) == ["path.json", "removal.mp4", "removal_still.png"]
    assert sorted(p.name for p in tmp_path.iterdir()) == [MANIFEST_FILE, "notes.txt", "overview.png"]
    doc = read_manifest(tmp_path)  # the new set's, written before the old set went
    assert doc is not None and doc["complete"] is False and doc["outputs"] == {} and doc["seed"] == 2
    # Interrupted after the path: the manifest says so, and lists only the path.
    manifest.add(write_bytes_atomic(b"p2", tmp_path / "path.json"))
    doc = read_manifest(tmp_path)
    assert doc is not None and doc["complete"] is False and list(doc["outputs"]) == ["path.json"]


def test_stage_outputs_join_the_set_of_their_own_path_only(tmp_path: Path) -> None:
    _run(tmp_path, {"path.json": b"p1", "removal.mp4": b"v1"})
    ours = sha256_file(tmp_path / "path.json")
    still = write_bytes_atomic(b"s2", tmp_path / "removal_still.png")
    update_manifest([still], ours)  # rendered from the run's own path: joins the set
    doc = read_manifest(tmp_path)
    assert doc is not None and doc["outputs"]["removal_still.png"]["sha256"] == sha256_file(still)
    video = write_bytes_atomic(b"v3", tmp_path / "removal.mp4")
    update_manifest([video, still], "0" * 64)  # rendered from another path: struck from the set
    doc = read_manifest(tmp_path)
    assert doc is not None and sorted(doc["outputs"]) == ["path.json"]


def test_a_folder_without_a_treemission_manifest_gets_none(tmp_path: Path) -> None:
    out = write_bytes_atomic(b"v", tmp_path / "removal.mp4")
    update_manifest([out], "0" * 64)
    assert not (tmp_path / MANIFEST_FILE).exists()
    (tmp_path / MANIFEST_FILE).write_text('{"name": "my web app"}')
    update_manifest([out], "0" * 64)
    RunManifest(tmp_path, "path.json", 1).begin()
    assert (tmp_path / MANIFEST_FILE).read_text() == '{"name": "my web app"}'
    assert out.exists()
