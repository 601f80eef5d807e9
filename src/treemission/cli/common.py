"""What the commands share: output checks, advice on library errors, the problem's
source from the arguments, the seed, the video's settings, and the names of a run's
files (spelled here so that the module stays light to import)."""

from __future__ import annotations

import argparse
from collections.abc import Callable, Collection, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

from ..errors import InputError

if TYPE_CHECKING:
    from ..model.source import AssemblySource
    from ..viz.video import RenderSettings

T = TypeVar("T")

PATH_FILE = "path.json"
VERIFICATION_FILE = "verification.json"
DRIVE_FILE = "drive.json"
VIDEO_FILE = "removal.mp4"
PAGE_FILE = "index.html"
MANIFEST_NAME = "manifest.json"
"""File names of a run's set (spelled here so that this module stays light to import)."""
RUNS_FILE = "runs.csv"
SUMMARY_FILE = "summary.json"
"""The bench's tables."""


def say(args: argparse.Namespace, text: str) -> None:
    """Print ``text`` unless ``-q``."""
    if not getattr(args, "quiet", False):
        print(text, flush=True)


def advised(work: Callable[[], T], advice: str) -> T:
    """Run a library call and return its result; an :class:`InputError` it raises gets
    ``advice`` appended."""
    try:
        return work()
    except InputError as exc:
        raise InputError(f"{exc}; {advice}") from None


def check_outputs(option: str, folder: Path | None = None, files: Sequence[Path] = (),
                  inputs: Sequence[Path] = (), own: Collection[str] | None = None) -> None:
    """Every output location of a command, before its work starts
    (:mod:`treemission.files`): the library says what is wrong, this adds the option.
    ``own``: the names of a run set this command makes (a stage command; None for
    ``run``/``plan``, which make the whole set): any other file of a run set, and its
    manifest, is refused (:func:`~treemission.io.manifest.check_set_slot`)."""
    from ..files import check_file, check_folder
    from ..io.manifest import check_set_slot

    def check() -> None:
        if folder is not None:
            check_folder(folder)
        for file in files:
            target = check_file(file, inputs)
            if own is not None:
                check_set_slot(target, own)

    advised(check, f"choose another {option}")


def problem_inputs(source: AssemblySource) -> list[Path]:
    """The files a problem's source is known to read (its problem file, meshes, pieces,
    visuals): inputs a command never overwrites."""
    from ..assemblies.source import input_files

    return list(input_files(source))


def check_manifest_slot(folder: Path) -> None:
    """:func:`treemission.io.manifest.check_manifest_slot`, imported when used."""
    from ..io.manifest import check_manifest_slot as check

    advised(lambda: check(folder), "choose another --out-dir")


def problem_source(args: argparse.Namespace) -> AssemblySource:
    """Where the arguments' problem comes from: a problem file, or a built-in assembly
    with its ``--set`` values."""
    from ..assemblies import parse_settings
    from ..assemblies.source import problem_source as file_source
    from ..model.source import AssemblySource

    if args.problem is not None:
        if args.settings or args.assembly != "sm465":
            raise InputError("--problem takes the whole problem from its file; drop --assembly and --set")
        return file_source(args.problem)
    settings = advised(lambda: parse_settings(args.settings), "write each --set as KEY=VALUE")
    return AssemblySource(builtin=args.assembly, settings=tuple(sorted(settings.items())))


def seed_of(args: argparse.Namespace) -> int:
    """``--seed``, or a random one."""
    import numpy as np

    return args.seed if args.seed is not None else int(np.random.SeedSequence().generate_state(1)[0])


def render_settings(args: argparse.Namespace) -> RenderSettings:
    """The video's settings from ``--width`` and the rest."""
    from ..viz.video import RenderSettings

    return RenderSettings(width=args.width, height=args.height, fps=args.fps, camera=args.camera,
                          multisamples=args.antialias)


__all__ = ["DRIVE_FILE", "MANIFEST_NAME", "PAGE_FILE", "PATH_FILE", "RUNS_FILE", "SUMMARY_FILE", "VERIFICATION_FILE",
           "VIDEO_FILE", "advised", "check_manifest_slot", "check_outputs", "problem_inputs", "problem_source",
           "render_settings", "say", "seed_of"]
