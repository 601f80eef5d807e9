"""``index.html``: what a run found, on one page.

The page states the verdict, a table of numbers (whether a path was found, the times of
each stage, the path's translation and rotation and the planner's metric, the minimum
clearance and the parts it is between, the verification's resolution and frames), then
shows every figure, the video and its stills, and links to ``path.json`` and
``verification.json``. Everything it refers to is a file in the page's own folder,
named by a relative link; it has no script and loads nothing from the network, so the
folder can be moved, zipped or served as it is.
"""

from __future__ import annotations

import html
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from urllib.parse import quote

import numpy as np

from ...errors import InputError
from ...files import write_bytes_atomic
from ...io.pathfile import PathFile
from ...spaces import MotionSpace, arc_lengths, path_length

PAGE_FILE = "index.html"

STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1300px; padding: 0 1em; color: #1b1f24; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
.verdict { font-size: 1.15em; padding: 0.6em 0.9em; border-radius: 6px; margin: 0.8em 0; }
.ok { background: #e3f4e6; border: 1px solid #7cc487; }
.bad { background: #fbe4e2; border: 1px solid #e0857c; }
.unknown { background: #eef0f3; border: 1px solid #b5bcc6; }
table { border-collapse: collapse; margin: 0.5em 0 1.2em; }
td, th { padding: 0.25em 0.8em; border-bottom: 1px solid #dde1e6; text-align: left; vertical-align: top; }
th { font-weight: 600; color: #444c56; }
figure { margin: 1.2em 0; }
figure img, video { max-width: 100%; height: auto; border: 1px solid #dde1e6; }
figcaption { color: #57606a; font-size: 0.9em; margin-top: 0.3em; }
.links a { margin-right: 1.2em; }
"""


@dataclass(frozen=True)
class Page:
    """What the page shows: a ``title``, the ``verdict`` line (``verdict_class`` one of
    ``ok``, ``bad``, ``unknown``), ``numbers`` as (label, value) rows, ``figures`` and
    ``stills`` as (file, caption), the ``video`` file and ``links`` as (label, file).
    Files are paths to the folder's own files."""

    title: str
    verdict: str
    verdict_class: str = "unknown"
    numbers: tuple[tuple[str, str], ...] = ()
    figures: tuple[tuple[Path, str], ...] = ()
    video: Path | None = None
    stills: tuple[tuple[Path, str], ...] = ()
    links: tuple[tuple[str, Path], ...] = field(default=())


def _href(file: Path, folder: Path) -> str:
    """The relative URL of ``file`` from ``folder`` (percent-encoded, forward slashes);
    :class:`InputError` for a file outside the folder (the page links only its own)."""
    rel = os.path.relpath(Path(file).absolute(), Path(folder).absolute())
    if rel.startswith(".."):
        raise InputError(f"{file}: the report page links only files in its own folder {folder}")
    return quote(Path(rel).as_posix())


def page_html(page: Page, folder: Path) -> str:
    """The HTML text of ``page`` for a file in ``folder``."""
    esc = html.escape
    rows = "\n".join(f"<tr><th>{esc(k)}</th><td>{esc(v)}</td></tr>" for k, v in page.numbers)
    parts = [
        "<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{esc(page.title)}</title>", f"<style>{STYLE}</style>", "</head>", "<body>",
        f"<h1>{esc(page.title)}</h1>",
        f'<p class="verdict {esc(page.verdict_class)}" id="verdict">{esc(page.verdict)}</p>',
    ]
    if page.links:
        links = " ".join(f'<a href="{_href(f, folder)}">{esc(label)}</a>' for label, f in page.links)
        parts.append(f'<p class="links">{links}</p>')
    if rows:
        parts += ["<h2>Numbers</h2>", f'<table id="numbers">{rows}</table>']
    if page.video is not None or page.stills:
        parts.append("<h2>Video</h2>")
    if page.video is not None:
        poster = f' poster="{_href(page.stills[0][0], folder)}"' if page.stills else ""
        parts.append(f'<video controls preload="auto" width="1280"{poster} id="video">'
                     f'<source src="{_href(page.video, folder)}" type="video/mp4">'
                     f'<a href="{_href(page.video, folder)}">the video</a></video>')
    for file, caption in page.stills:
        parts.append(f'<figure><img src="{_href(file, folder)}" alt="{esc(caption)}">'
                     f"<figcaption>{esc(caption)}</figcaption></figure>")
    if page.figures:
        parts.append("<h2>Figures</h2>")
    for file, caption in page.figures:
        parts.append(f'<figure><img src="{_href(file, folder)}" alt="{esc(caption)}">'
                     f"<figcaption>{esc(caption)}</figcaption></figure>")
    parts += ["</body>", "</html>", ""]
    return "\n".join(parts)


def write_page(page: Page, folder: Path) -> Path:
    """Write ``page`` as ``folder/index.html`` atomically; returns its path."""
    target = Path(folder) / PAGE_FILE
    return write_bytes_atomic(page_html(page, folder).encode("utf-8"), target)


FIGURE_CAPTIONS = {
    "overview.png": "The assembly with the part at the start, a third and two thirds of the way, and the goal.",
    "models.png": "The moving part's visual mesh (pictures, video) beside its collision mesh (the planner's).",
    "path.png": "The raw planner path and the smoothed one.",
    "trees.png": "Both RRT-Connect trees and the raw solution.",
    "sequence.png": "Eight frames of the removal along the smoothed path.",
    "clearance.png": "MuJoCo's clearance along the path, the tightest moment and the planner's kept margin.",
    "pose.png": "Position and rotation of the part along the path.",
}
"""Captions of the figures by file name (others get their file name)."""


def _seconds(value: object) -> str:
    return f"{float(value):.2f} s" if isinstance(value, int | float) and math.isfinite(float(value)) else "-"


def _numbers(path: PathFile, space: MotionSpace, verification: Mapping[str, Any] | None,
             timings: Mapping[str, float], tightest: str | None) -> list[tuple[str, str]]:
    s = path.stats
    smoothed = space.from_poses(np.asarray(path.smoothed, dtype=np.float64))
    raw = space.from_poses(np.asarray(path.raw, dtype=np.float64))
    travel, turn = arc_lengths(space, smoothed)
    raw_travel, raw_turn = arc_lengths(space, raw)
    rows = [("path found", f"yes: {s.get('iterations', '?')} RRT-Connect iterations, "
                           f"{s.get('plan_collision_checks', '?')} collision checks (seed {path.seed})"),
            ("smoothed path", f"{len(smoothed)} waypoints; translation {travel[-1]:.1f} mm, rotation "
                              f"{math.degrees(turn[-1]):.1f} deg"),
            ("raw path", f"{len(raw)} waypoints; translation {raw_travel[-1]:.1f} mm, rotation "
                         f"{math.degrees(raw_turn[-1]):.1f} deg"),
            ("planner's metric (raw -> smoothed)",
             f"{path_length(space, raw):.0f} -> {path_length(space, smoothed):.0f} (translation + "
             f"{space.settings.w_rot:.4g} mm/rad x rotation; not a distance)")]
    times = [("planning", s.get("plan_seconds")), ("smoothing", s.get("smooth_seconds"))]
    if verification is not None:
        times.append(("MuJoCo verification", verification.get("elapsed_s")))
    times += list(timings.items())
    rows.append(("times", ", ".join(f"{name} {_seconds(v)}" for name, v in times)))
    if verification is None:
        rows.append(("MuJoCo verification", "skipped"))
        return rows
    v = verification
    parts = v.get("min_clearance_parts") or v.get("min_clearance_geoms")
    where = f" between {' and '.join(parts)}" if parts else ""
    capped = " (nothing nearer than the search cutoff)" if v.get("min_clearance_capped") else ""
    rows += [("verdict", f"{v.get('verdict')}: {v.get('penetrating_contacts')} penetrating contacts in "
                         f"{v.get('frames')} frames"),
             ("minimum clearance", f"{float(v.get('min_clearance_mm', math.nan)):.2f} mm{where} at frame "
                                   f"{v.get('min_clearance_frame')}{capped}"),
             ("verification resolution", f"{v.get('resolution_mm')} mm of point travel between frames; "
                                         f"clearance searched up to {v.get('clearance_cutoff_mm')} mm "
                                         f"({v.get('capped_frames')} frames beyond it)"),
             ("collision pieces", "exact" if v.get("collision_pieces_exact")
              else f"within {v.get('decomposition_error_mm')} mm of the meshes")]
    if tightest:
        rows.append(("video close-up", tightest))
    return rows


def run_page(folder: Path, path: PathFile, space: MotionSpace, verdict: str, *,
             verification: Mapping[str, Any] | None = None, figures: Sequence[Path] = (),
             video: Path | None = None, stills: Sequence[tuple[Path, str]] = (),
             links: Sequence[tuple[str, Path]] = (), timings: Mapping[str, float] | None = None,
             tightest: str | None = None, part: str | None = None) -> Page:
    """The page of one run in ``folder``: ``path`` (planned in ``space``), the ``verdict``
    line, the ``verification`` report (``verification.json``'s document, None when
    skipped), the figure files, the video and its stills (file, caption), links (label,
    file), further stage ``timings`` (name -> s), a line on the video's close-up and the
    moving ``part``'s name for the title."""
    kind = "unknown" if verification is None else "ok" if verification.get("ok") else "bad"
    return Page(
        title=f"{part + ' removal' if part else 'treemission'}: {path.assembly.describe()}",
        verdict=verdict, verdict_class=kind,
        numbers=tuple(_numbers(path, space, verification, timings or {}, tightest)),
        figures=tuple((Path(f), FIGURE_CAPTIONS.get(Path(f).name, Path(f).name)) for f in figures),
        video=video, stills=tuple((Path(f), c) for f, c in stills), links=tuple((k, Path(f)) for k, f in links))


__all__ = ["FIGURE_CAPTIONS", "PAGE_FILE", "STYLE", "Page", "page_html", "run_page", "write_page"]
