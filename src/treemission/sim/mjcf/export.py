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
from collections.abc import Mapping, Sequence
from pathlib import Path

import mujoco

from ...errors import InputError, ModelError, WriteError
from ...files import check_folder, shown, write_bytes_atomic, write_error
from ...geometry.pieces import with_pieces
from ...model.assembly import Assembly, Placement
from .driver import DRIVEN_SUFFIX
from .readme import changelog_text, license_text, readme_text
from .scene import (
    DRIVEN_SCENE_FILE,
    LEGACY_MJX_PREFIX,
    MJX_SCENE_FILE,
    SCENE_FILE,
    compile_files,
    model_file,
    model_files,
    scene_cameras,
)
from .spec import MESHDIR, MJX_SUFFIX, key_name
from .thumbnail import THUMBNAIL_FILE, THUMBNAIL_KEY, render_thumbnail, thumbnail_file

README_FILE = "README.md"
LICENSE_FILE = "LICENSE"
CHANGELOG_FILE = "CHANGELOG.md"
FIXED_FILES = (SCENE_FILE, MJX_SCENE_FILE, DRIVEN_SCENE_FILE, README_FILE, LICENSE_FILE, CHANGELOG_FILE)
"""The files an export writes at the top of every folder, besides ``{assembly.name}.xml``,
``{assembly.name}_mjx.xml``, ``{assembly.name}_driven.xml`` and the thumbnail
``{assembly.name}.png``; the meshes go to ``assets/*.stl``."""
LEGACY_FILES = (THUMBNAIL_FILE, f"{LEGACY_MJX_PREFIX}{SCENE_FILE}")
"""Files earlier exports wrote, which a new export may replace."""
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
    trailing ``/``): anything but the files of :data:`FIXED_FILES` and :data:`LEGACY_FILES`,
    the model files and thumbnail of ``model`` (``NAME.xml``) and of the model the folder's
    ``scene.xml`` includes (a previous export's), and an ``assets`` folder of ``.stl``
    files. Empty for a previous model folder or an empty one."""
    out_dir = Path(out_dir)
    names = {m[:-len(".xml")] for m in (model, _included_model(out_dir)) if m}
    top = set(FIXED_FILES) | set(LEGACY_FILES)
    top |= {f for n in names
            for f in (f"{n}.xml", f"{n}{MJX_SUFFIX}.xml", f"{n}{DRIVEN_SUFFIX}.xml", f"{LEGACY_MJX_PREFIX}{n}.xml",
                      thumbnail_file(n))}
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


def check_export_folder(out_dir: Path, assembly: Assembly | None = None, inputs: Sequence[Path] = ()) -> Path:
    """The absolute ``out_dir`` if an export (of ``assembly``, when given) may write it: a
    writable folder (or one that can be created) whose parent is writable too (the new
    folder is staged beside it), holding nothing but a previous export and none of
    ``inputs`` (the files the problem was read from: the export replaces the whole
    folder). :class:`InputError` naming the problem otherwise (and, for a folder with
    other files, up to five of them). Creates nothing."""
    out_dir = check_folder(Path(out_dir).absolute())
    for source in inputs:
        if Path(os.path.realpath(source)).is_relative_to(os.path.realpath(out_dir)):
            raise InputError(f"{shown(source)} is an input of the problem and lies in {shown(out_dir)}, which an "
                             "export replaces whole")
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
                 thumbnail: bool = True, inputs: Sequence[Path] = (),
                 densities: Mapping[str, float] | None = None) -> list[Path]:
    """Write ``{assembly.name}.xml``, ``scene.xml``, their MJX variants
    ``{assembly.name}_mjx.xml`` and ``scene_mjx.xml``, their driven variants
    ``{assembly.name}_driven.xml`` and ``scene_driven.xml`` (:mod:`.driver`), ``assets/*.stl``, ``README.md``,
    ``LICENSE``, ``CHANGELOG.md`` and (optionally) the thumbnail ``{assembly.name}.png``
    into ``out_dir``; returns the written files (sorted).

    ``keyframes`` are placements of the moving part by name, e.g. ``{"start":
    assembly.start, "goal": assembly.goal}``; the model names them ``{assembly.name}_start``
    and so on. ``densities``: kg/m^3 of static parts by name (default
    :data:`.spec.STATIC_DENSITY`), which their mass is made from. Parts without convex pieces are decomposed
    first (:func:`treemission.geometry.pieces.with_pieces`); the README states each
    part's decomposition error. The thumbnail shows the ``start`` keyframe from the
    scene's first camera.

    The folder is staged next to ``out_dir`` and both staged scenes are loaded with
    :func:`mujoco.MjModel.from_xml_path` before it replaces ``out_dir``. Raises
    :class:`ModelError` if the model does not load, and :class:`InputError` (before any
    work) if ``out_dir`` cannot be written, holds anything but a previous export or holds
    one of ``inputs`` (:func:`check_export_folder`).
    """
    out_dir = Path(out_dir).resolve()
    model_name = model_file(assembly)
    check_export_folder(out_dir, assembly, inputs)
    assembly = with_pieces(assembly)
    files = model_files(assembly, keyframes, densities=densities)
    model = compile_files(files)
    contents = dict(files.files)
    mjx_model = compile_files(files, MJX_SCENE_FILE)
    contents[README_FILE] = readme_text(model, mjx_model, assembly, keyframes, densities).encode("utf-8")
    contents[LICENSE_FILE] = license_text().encode("utf-8")
    contents[CHANGELOG_FILE] = changelog_text().encode("utf-8")
    staged = _sibling(out_dir, "new")
    try:
        out_dir.parent.mkdir(parents=True, exist_ok=True)
        staged.mkdir()  # default permissions (umask), unlike tempfile.mkdtemp
    except OSError as exc:
        raise write_error(out_dir, exc) from exc
    try:
        names = [_write(staged, rel, data).relative_to(staged) for rel, data in contents.items()]
        for scene in (SCENE_FILE, MJX_SCENE_FILE, DRIVEN_SCENE_FILE):
            try:
                mujoco.MjModel.from_xml_path(str(staged / scene))
            except ValueError as exc:
                raise ModelError(f"the written {scene} does not load ({exc}); this is a bug in the exporter") from exc
        if thumbnail:
            camera = scene_cameras(assembly)[0].name
            target = staged / thumbnail_file(assembly.name)
            key = key_name(assembly, THUMBNAIL_KEY)
            names.append(render_thumbnail(model, target, camera, key).relative_to(staged))
        _swap_into_place(staged, out_dir, model_name)
    except (OSError, WriteError) as exc:  # a full disk: the folder stays as it was
        shutil.rmtree(staged, ignore_errors=True)
        cause = exc if isinstance(exc, OSError) else exc.__cause__
        reason = cause.strerror if isinstance(cause, OSError) and cause.strerror else str(exc)
        raise WriteError(f"cannot write the model folder {shown(out_dir)} ({reason}); it is left as it "
                         "was") from exc
    except BaseException:
        shutil.rmtree(staged, ignore_errors=True)
        raise
    return sorted(out_dir / name for name in names)


__all__ = ["CHANGELOG_FILE", "FIXED_FILES", "LICENSE_FILE", "README_FILE", "check_export_folder", "export_model",
           "foreign_entries"]
