"""Write the model folder (Menagerie layout) without ever leaving it half written.

Everything is written into a temporary sibling folder, compiled from there as a check,
and then renamed into place; an existing model folder is replaced whole.
"""

from __future__ import annotations

import os
import secrets
import shutil
from pathlib import Path

import mujoco

from ..errors import ModelError
from ..geometry import Transmission
from .readme import readme_text
from .scene import MODEL_FILE, SCENE_FILE, compile_files, model_files
from .thumbnail import THUMBNAIL_FILE, render_thumbnail

README_FILE = "README.md"


def _check_replaceable(out_dir: Path) -> None:
    """Refuse to replace anything but a previous model folder (or an empty one)."""
    if not out_dir.exists():
        return
    if not out_dir.is_dir():
        raise ModelError(f"{out_dir} exists and is not a folder; choose another output folder")
    if any(out_dir.iterdir()) and not (out_dir / MODEL_FILE).is_file():
        raise ModelError(f"{out_dir} is not empty and holds no {MODEL_FILE}; it will not be replaced, "
                         "choose a new or empty folder")


def _write(folder: Path, relative: str, data: bytes) -> Path:
    path = folder / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return path


def _sibling(out_dir: Path, tag: str) -> Path:
    """A fresh hidden name next to ``out_dir`` (not created)."""
    return out_dir.parent / f".{out_dir.name}.{tag}.{os.getpid()}.{secrets.token_hex(4)}"


def _swap_into_place(staged: Path, out_dir: Path) -> None:
    """Rename ``staged`` to ``out_dir``, moving a previous ``out_dir`` aside first."""
    if not out_dir.exists():
        staged.rename(out_dir)
        return
    old = _sibling(out_dir, "old")
    out_dir.rename(old)
    try:
        staged.rename(out_dir)
    except BaseException:
        old.rename(out_dir)
        raise
    shutil.rmtree(old)


def export_model(out_dir: Path, transmission: Transmission | None = None,
                 thumbnail: bool = True) -> list[Path]:
    """Write ``sm465.xml``, ``scene.xml``, ``assets/*.stl``, ``README.md`` and (optionally)
    ``thumbnail.png`` into ``out_dir``; returns the written files (sorted).

    The folder is staged next to ``out_dir`` and the staged ``scene.xml`` is loaded with
    :func:`mujoco.MjModel.from_xml_path` before it replaces ``out_dir``. Raises
    :class:`ModelError` if the model does not load, or if ``out_dir`` is something other
    than a previous model folder.
    """
    out_dir = Path(out_dir).resolve()
    tr = Transmission() if transmission is None else transmission
    _check_replaceable(out_dir)
    files = model_files(tr)
    model = compile_files(files)
    contents = dict(files.files)
    contents[README_FILE] = readme_text(model, tr).encode("utf-8")
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    staged = _sibling(out_dir, "new")
    staged.mkdir()  # default permissions (umask), unlike tempfile.mkdtemp
    try:
        names = [_write(staged, rel, data).relative_to(staged) for rel, data in contents.items()]
        try:
            mujoco.MjModel.from_xml_path(str(staged / SCENE_FILE))
        except ValueError as exc:
            raise ModelError(f"the written model does not load ({exc}); this is a bug in the exporter") from exc
        if thumbnail:
            names.append(render_thumbnail(model, staged / THUMBNAIL_FILE).relative_to(staged))
        _swap_into_place(staged, out_dir)
    except BaseException:
        shutil.rmtree(staged, ignore_errors=True)
        raise
    return sorted(out_dir / name for name in names)
