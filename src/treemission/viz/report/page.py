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
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING
from urllib.parse import quote

import numpy as np

from ...errors import InputError
from ...planning.plan import Plan
from ...spaces import MotionSpace, arc_lengths, path_length

if TYPE_CHECKING:
    from ...sim.replay import VerificationReport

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
    Files are names of the folder's own files, relative to it."""

    title: str
    verdict: str
    verdict_class: str = "unknown"
    numbers: tuple[tuple[str, str], ...] = ()
    figures: tuple[tuple[str, str], ...] = ()
    video: str | None = None
    stills: tuple[tuple[str, str], ...] = ()
    links: tuple[tuple[str, str], ...] = field(default=())
    tables: tuple[Table, ...] = ()
    """Tables shown before the numbers (a sequence's steps)."""


@dataclass(frozen=True)
class Table:
    """A table of the page: its ``heading``, column ``headers`` and ``rows`` of text."""

    heading: str
    headers: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


def _href(name: str) -> str:
    """The relative URL of the folder's file ``name`` (percent-encoded, forward slashes);
    :class:`InputError` for a name that leaves the folder (the page links only its own)."""
    rel = Path(name)
    if rel.is_absolute() or ".." in rel.parts:
        raise InputError(f"{name}: the report page links only files in its own folder")
    return quote(rel.as_posix())


def page_html(page: Page) -> str:
    """The HTML text of ``page``."""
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
        links = " ".join(f'<a href="{_href(f)}">{esc(label)}</a>' for label, f in page.links)
        parts.append(f'<p class="links">{links}</p>')
    for k, table in enumerate(page.tables):
        head = "".join(f"<th>{esc(h)}</th>" for h in table.headers)
        body = "\n".join("<tr>" + "".join(f"<td>{esc(c)}</td>" for c in row) + "</tr>" for row in table.rows)
        parts += [f"<h2>{esc(table.heading)}</h2>", f'<table id="table{k}"><tr>{head}</tr>\n{body}</table>']
    if rows:
        parts += ["<h2>Numbers</h2>", f'<table id="numbers">{rows}</table>']
    if page.video is not None or page.stills:
        parts.append("<h2>Video</h2>")
    if page.video is not None:
        poster = f' poster="{_href(page.stills[0][0])}"' if page.stills else ""
        parts.append(f'<video controls preload="auto" width="1280"{poster} id="video">'
                     f'<source src="{_href(page.video)}" type="video/mp4">'
                     f'<a href="{_href(page.video)}">the video</a></video>')
    for file, caption in page.stills:
        parts.append(f'<figure><img src="{_href(file)}" alt="{esc(caption)}">'
                     f"<figcaption>{esc(caption)}</figcaption></figure>")
    if page.figures:
        parts.append("<h2>Figures</h2>")
    for file, caption in page.figures:
        parts.append(f'<figure><img src="{_href(file)}" alt="{esc(caption)}">'
                     f"<figcaption>{esc(caption)}</figcaption></figure>")
    parts += ["</body>", "</html>", ""]
    return "\n".join(parts)


FIGURE_CAPTIONS = {
    "overview.png": "The assembly with the part at the start, a third and two thirds of the way, and the goal.",
    "models.png": "The moving part's visual mesh (pictures, video) beside its collision mesh (the planner's).",
    "path.png": "The raw planner path and the smoothed one.",
    "trees.png": "The graph the planner grew (RRT-Connect: both trees) and the raw solution.",
    "sequence.png": "Eight frames of the removal along the smoothed path.",
    "clearance.png": "MuJoCo's clearance along the path, the tightest moment and the planner's kept margin.",
    "pose.png": "Position and rotation of the part along the path.",
}
"""Captions of the figures by file name (others get their file name)."""


def _seconds(value: object) -> str:
    return f"{float(value):.2f} s" if isinstance(value, int | float) and math.isfinite(float(value)) else "-"


def _numbers(plan: Plan, space: MotionSpace, report: VerificationReport | None,
             timings: Mapping[str, float], tightest: str | None) -> list[tuple[str, str]]:
    s = plan.stats
    smoothed, raw = plan.smoothed, plan.raw
    travel, turn = arc_lengths(space, smoothed)
    raw_travel, raw_turn = arc_lengths(space, raw)
    rows = [("path found", f"yes: {s.iterations} {s.planner or 'planner'} iterations, "
                           f"{s.plan_collision_checks} collision checks (seed {plan.seed})"),
            ("smoothed path", f"{len(smoothed)} waypoints; translation {travel[-1]:.1f} mm, rotation "
                              f"{math.degrees(turn[-1]):.1f} deg"),
            ("raw path", f"{len(raw)} waypoints; translation {raw_travel[-1]:.1f} mm, rotation "
                         f"{math.degrees(raw_turn[-1]):.1f} deg"),
            ("planner's metric (raw -> smoothed)",
             f"{path_length(space, raw):.0f} -> {path_length(space, smoothed):.0f} (translation + "
             f"{space.settings.w_rot:.4g} mm/rad x rotation; not a distance)")]
    times: list[tuple[str, object]] = [("planning", s.plan_seconds), ("smoothing", s.smooth_seconds)]
    if report is not None:
        times.append(("MuJoCo verification", report.elapsed))
    times += list(timings.items())
    rows.append(("times", ", ".join(f"{name} {_seconds(v)}" for name, v in times)))
    if report is None:
        rows.append(("MuJoCo verification", "skipped"))
        return rows
    parts = report.min_clearance_parts or report.min_clearance_geoms
    where = f" between {' and '.join(parts)}" if parts else ""
    capped = report.clearance_capped
    beyond = " (nothing nearer than the search cutoff)" if capped.size and capped[report.min_clearance_frame] else ""
    rows += [("verdict", f"{report.verdict}: {report.penetrating_contacts} penetrating contacts in "
                         f"{report.frames} frames"),
             ("minimum clearance", f"{report.min_clearance:.2f} mm{where} at frame "
                                   f"{report.min_clearance_frame}{beyond}"),
             ("verification resolution", f"{report.settings.resolution:g} mm of point travel between frames; "
                                         f"clearance searched up to {report.settings.clearance_cutoff:g} mm "
                                         f"({int(np.count_nonzero(capped))} frames beyond it)"),
             ("collision pieces", "exact" if report.decomposition_error == 0.0
              else f"within {report.decomposition_error:.3g} mm of the meshes")]
    if tightest:
        rows.append(("video close-up", tightest))
    return rows


def run_page(plan: Plan, space: MotionSpace, verdict: str, *, verification: VerificationReport | None = None,
             figures: Sequence[str] = (), video: str | None = None, stills: Sequence[tuple[str, str]] = (),
             links: Sequence[tuple[str, str]] = (), timings: Mapping[str, float] | None = None,
             tightest: str | None = None, part: str | None = None) -> Page:
    """The page of one run: ``plan`` (planned in ``space``), the ``verdict`` line, the
    replay's report (None when skipped), the figure files, the video and its stills
    (file, caption), links (label, file), further stage ``timings`` (name -> s), a line
    on the video's close-up and the moving ``part``'s name for the title. Files are
    names in the page's own folder."""
    kind = "unknown" if verification is None else "ok" if verification.ok else "bad"
    return Page(
        title=f"{part + ' removal' if part else 'treemission'}: {plan.source.describe()}",
        verdict=verdict, verdict_class=kind,
        numbers=tuple(_numbers(plan, space, verification, timings or {}, tightest)),
        figures=tuple((f, FIGURE_CAPTIONS.get(Path(f).name, Path(f).name)) for f in figures),
        video=video, stills=tuple(stills), links=tuple(links))


__all__ = ["FIGURE_CAPTIONS", "PAGE_FILE", "STYLE", "Page", "page_html", "run_page"]
