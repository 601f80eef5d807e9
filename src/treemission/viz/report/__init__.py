"""The run's report page, ``index.html``: one self-contained HTML file next to the run's
outputs (relative links only, no script, no network), see :mod:`.page`."""

from __future__ import annotations

from .page import PAGE_FILE, Page, Table, page_html, run_page

__all__ = ["PAGE_FILE", "Page", "Table", "page_html", "run_page"]
