"""Write the model folder (Menagerie layout) without ever leaving it half written.

Everything is written into a temporary sibling folder, compiled from there as a check,
and then renamed into place. An existing folder is replaced only when it holds nothing
but what an export writes (:func:`foreign_entries` is empty), so no other file is lost.
"""

from __future__ import annotations

import os
import secrets
import shutil
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from pathlib import Path

import mujoco

from ..assembly.decompose import with_pieces
from ..assembly.record import Assembly, Placement
from ..errors import InputError, ModelError
from ..outputs import check_folder, shown, write_bytes_atomic
from .readme import readme_text
from .scene import SCENE_FILE, compile_files, model_file, model_files, scene_cameras
from .spec import MESHDIR
from .thumbnail import THUMBNAIL_FILE, render_thumbnail

README_FILE = "README.md"
FIXED_FILES = (SCENE_FILE, README_FILE, THUMBNAIL_FILE)
"""The files an export writes at the top of every folder, besides ``{assembly.name}.xml``;
the meshes go to ``assets/*.stl``."""
MESH_SUFFIX = ".stl"
_SHOWN = 5
"""How many foreign entries a refusal names."""


def _included_model(out_dir: Path) -> str | None:
    """The model file a previous export's ``scene.xml`` includes (a plain ``*.xml`` name
    in the folder), or None."""
    scene = out_dir / SCENE_FILE
    try:
        root = ET.parse(scene).getroot()
    except (OSError, ET.ParseError):
        return None
    include = root.find("include")
    name = include.get("file") if include is not None else None
    if not name or Path(name).name != name or not name.endswith(".xml") or name == SCENE_FILE:
        return None
    return name


def foreign_entries(out_dir: Path, model: str | None = None) -> list[str]:
    """Entries of ``out_dir`` an export would not write (sorted, relative, folders with a
    trailing ``/``): anything but the files of :data:`FIXED_FILES`, the model file (``model``,
    and the one the folder's ``scene.xml`` includes, a previous export's) and an ``assets``
    folder of ``.stl`` files. Empty for a previous model folder or an empty one."""
    out_dir = Path(out_dir)
    top = set(FIXED_FILES) | {m for m in (model, _included_model(out_dir)) if m}
    found: list[str] = []
    for entry in sorted(out_dir.iterdir()):
        if entry.name == MESHDIR and entry.is_dir() and not entry.is_symlink():
            found += [f"{MESHDIR}/{m.name}{'/' if m.is_dir() else ''}" for m in sorted(entry.iterdir())
                      if not (m.is_file() and m.suffix.lower() == MESH_SUFFIX)]
        elif not (entry.name in top and entry.is_file()):
            found.append(f"{entry.name}{'/' if entry.is_dir() else ''}")
    return found


def _refuse_foreign(out_dir: Path, model: str | None) -> None:
    foreign = foreign_entries(out_dir, model)
    if foreign:
        names = ", ".join(shown(f) for f in foreign[:_SHOWN])
        names += f" and {len(foreign) - _SHOWN} more" if len(foreign) > _SHOWN else ""
        raise InputError(f"{shown(out_dir)} holds files an export does not write ({names}); an export replaces the "
                         "whole folder and would delete them, so it leaves this one alone")


def check_export_folder(out_dir: Path, assembly: Assembly | None = None) -> Path:
    """The absolute ``out_dir`` if an export (of ``assembly``, when given) may write it: a
    writable folder (or one that can be created) whose parent is writable too (the new
    folder is staged beside it), holding nothing but a previous export. :class:`InputError`
    naming the problem otherwise (and, for a folder with other files, up to five of them).
    Creates nothing."""
    out_dir = check_folder(Path(out_dir).absolute())
    if out_dir.exists():
        check_folder(out_dir.parent)
        _refuse_foreign(out_dir, model_file(assembly) if assembly is not None else None)
    return out_dir


def _write(folder: Path, relative: str, data: bytes) -> Path:
    return write_bytes_atomic(data, folder / relative)


def _sibling(out_dir: Path, tag: str) -> Path:
    """A fresh hidden name next to ``out_dir`` (not created)."""
    return out_dir.parent / f".{out_dir.name[:100]}.{tag}.{os.getpid()}.{secrets.token_hex(4)}"


def _swap_into_place(staged: Path, out_dir: Path, model: str) -> None:
    """Rename ``staged`` to ``out_dir``, moving a previous ``out_dir`` aside first."""
    if not out_dir.exists():
        staged.rename(out_dir)
        return
    old = _sibling(out_dir, "old")
    _refuse_foreign(out_dir, model)  # again: something may have been put there since the first check
    out_dir.rename(old)
    try:
        staged.rename(out_dir)
    except BaseException:
        old.rename(out_dir)
        raise
    shutil.rmtree(old)


def export_model(out_dir: Path, assembly: Assembly, keyframes: Mapping[str, Placement],
                 thumbnail: bool = True) -> list[Path]:
    """Write ``{assembly.name}.xml``, ``scene.xml``, ``assets/*.stl``, ``README.md`` and
    (optionally) ``thumbnail.png`` into ``out_dir``; returns the written files (sorted).

    ``keyframes`` are placements of the moving part by name, e.g. ``{"start":
    assembly.start, "goal": assembly.goal}``. Parts without convex pieces are decomposed
    first (:func:`treemission.assembly.decompose.with_pieces`); the README states each
    part's decomposition error. The thumbnail shows the ``start`` keyframe from the
    scene's first camera.

    The folder is staged next to ``out_dir`` and the staged ``scene.xml`` is loaded with
    :func:`mujoco.MjModel.from_xml_path` before it replaces ``out_dir``. Raises
    :class:`ModelError` if the model does not load, and :class:`InputError` (before any
    work) if ``out_dir`` cannot be written or holds anything but a previous export
    (:func:`check_export_folder`).
    """
    out_dir = Path(out_dir).resolve()
    model_name = model_file(assembly)
    check_export_folder(out_dir, assembly)
    assembly = with_pieces(assembly)
    files = model_files(assembly, keyframes)
    model = compile_files(files)
    contents = dict(files.files)
    contents[README_FILE] = readme_text(model, assembly, keyframes).encode("utf-8")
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
            camera = scene_cameras(assembly)[0].name
            names.append(render_thumbnail(model, staged / THUMBNAIL_FILE, camera).relative_to(staged))
        _swap_into_place(staged, out_dir, model_name)
    except BaseException:
        shutil.rmtree(staged, ignore_errors=True)
        raise
    return sorted(out_dir / name for name in names)


__all__ = ["FIXED_FILES", "README_FILE", "check_export_folder", "export_model", "foreign_entries"]
