"""The run's report page: its HTML, and a real browser (headless Chromium, Debian package
``chromium``) loading it with every image and the video, and a screenshot of it.

The browser is driven through the Chrome DevTools protocol over a pipe
(``--remote-debugging-pipe``: commands as JSON on fd 3, answers on fd 4, each ended by
a NUL byte), so nothing beyond the standard library is needed to talk to it.
"""

from __future__ import annotations

import base64
import contextlib
import json
import math
import os
import re
import shutil
import subprocess
import time
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from treemission.errors import InputError
from treemission.model.source import AssemblySource
from treemission.planning.plan import Plan, PlanStats
from treemission.sim.replay import Penetration, ReplaySettings, VerificationReport
from treemission.spaces import R3S2Space, SpaceSettings
from treemission.viz.report import PAGE_FILE, Page, page_html, run_page

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
H = math.pi / 2
POSES = np.array([(80.0, 0.0, 250.0, H, 0.0), (40.0, 10.0, 332.5, 1.2, 0.1), (0.0, 0.0, 512.5, 0.0, 0.0)])
SPACE = R3S2Space(SpaceSettings((-500.0,) * 3, (500.0,) * 3, 20.0, 0.15, 166.0), reach=170.0)


def _path() -> Plan:
    states = SPACE.from_poses(POSES)
    return Plan(source=AssemblySource(builtin="sm465"), space="R3xS2", seed=7, raw=states, smoothed=states.copy(),
                stats=PlanStats(iterations=12, plan_seconds=0.1, smooth_seconds=0.05))


def _penetrating_report() -> VerificationReport:
    """A replay of 100 frames: 3 penetrating contacts, -0.5 mm at frame 40 between peg and
    block, 10 frames beyond the search cutoff."""
    clearance = np.full(100, 3.0)
    clearance[40] = -0.5
    nearest = np.zeros(100, dtype=np.int64)
    nearest[90:] = -1
    clearance[90:] = 25.0
    hit = Penetration(40, 0.5, "peg_00", "block_00", (0.0, 0.0, 0.0, 0.0, 0.0))
    return VerificationReport(frames=100, penetrating_contacts=3, penetrating_frames=1, first=hit, deepest=hit,
                              min_clearance=-0.5, min_clearance_frame=40, min_clearance_geoms=("peg_00", "block_00"),
                              settings=ReplaySettings(), elapsed=0.2, clearance_profile=clearance,
                              travel=np.linspace(0, 100, 100), turn=np.zeros(100), nearest=nearest,
                              nearest_pairs=(("peg_00", "block_00"),), nearest_parts=(("peg", "block"),))


class _Links(HTMLParser):
    """Every src and href of a page."""

    def __init__(self) -> None:
        super().__init__()
        self.urls: list[str] = []
        self.tags: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append(tag)
        self.urls += [v for k, v in attrs if k in ("src", "href", "poster") and v is not None]


# --- the page on its own (no browser) ----------------------------------------------------------------


def test_the_page_links_only_relative_files_of_its_folder_and_escapes_text() -> None:
    page = Page(title="<part> removal", verdict="verified & fine", verdict_class="ok",
                numbers=(("min clearance", "1.86 mm <tight>"),), figures=(("a b.png", "fig <1>"),),
                links=(("path.json", "path.json"),))
    text = page_html(page)
    links = _Links()
    links.feed(text)
    assert sorted(links.urls) == ["a%20b.png", "path.json"]
    assert "script" not in links.tags and "http" not in text
    assert "&lt;part&gt; removal" in text and "verified &amp; fine" in text and "<tight>" not in text


@pytest.mark.parametrize("name", ["../elsewhere.png", "/tmp/elsewhere.png", "a/../../b.png"])
def test_a_file_outside_the_folder_is_refused(name: str) -> None:
    page = Page(title="t", verdict="v", figures=((name, "x"),))
    with pytest.raises(InputError, match="own folder"):
        page_html(page)


def test_run_page_states_translation_rotation_and_the_metric_by_name() -> None:
    report = _penetrating_report()
    page = run_page(_path(), SPACE, "MuJoCo found penetration", verification=report, part="peg")
    numbers = dict(page.numbers)
    assert page.verdict_class == "bad" and page.title.startswith("peg removal")
    assert "translation" in numbers["smoothed path"] and "rotation" in numbers["smoothed path"]
    assert "not a distance" in numbers["planner's metric (raw -> smoothed)"]
    assert numbers["minimum clearance"].startswith("-0.50 mm between peg and block at frame 40")
    assert "0.5 mm" in numbers["verification resolution"] and "(10 frames beyond it)" in numbers[
        "verification resolution"]
    assert numbers["verdict"] == "penetration: 3 penetrating contacts in 100 frames"
    skipped = run_page(_path(), SPACE, "MuJoCo check skipped")
    assert skipped.verdict_class == "unknown" and dict(skipped.numbers)["MuJoCo verification"] == "skipped"


# --- a real run's page in a real browser -------------------------------------------------------------


def _high(fd: int) -> int:
    """``fd`` moved to a number above 9, so that handing two pipes to the browser as its
    fds 3 and 4 can never overwrite one with the other."""
    import fcntl

    high = fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10)
    os.close(fd)
    return high


class DevTools:
    """A headless Chromium driven over ``--remote-debugging-pipe``."""

    def __init__(self, profile: Path) -> None:
        assert CHROMIUM is not None
        to_browser_r, self._to_browser = (_high(fd) for fd in os.pipe())
        self._from_browser, from_browser_w = (_high(fd) for fd in os.pipe())

        # bash (dash takes one-digit fds only) hands the pipes to the browser as the protocol's
        # fds 3 (commands) and 4 (answers).
        self.proc = subprocess.Popen(
            ["/bin/bash", "-c", f'exec "$@" 3<&{to_browser_r} 4>&{from_browser_w}', "bash",
             CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
             "--autoplay-policy=no-user-gesture-required", f"--user-data-dir={profile}", "--no-first-run",
             "--window-size=1300,2400", "about:blank"],
            pass_fds=(to_browser_r, from_browser_w), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next = 0
        self.session: str | None = None

    def call(self, method: str, params: dict[str, Any] | None = None, timeout: float = 60.0,
             session: bool = True) -> dict[str, Any]:
        self._next += 1
        message: dict[str, Any] = {"id": self._next, "method": method, "params": params or {}}
        if session and self.session is not None:
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" not in self._buffer:
                if time.monotonic() > deadline:
                    raise TimeoutError(f"no answer to {method}")
                chunk = os.read(self._from_browser, 1 << 20)
                if not chunk:
                    raise RuntimeError("the browser closed the pipe")
                self._buffer += chunk
            raw, self._buffer = self._buffer.split(b"\0", 1)
            answer = json.loads(raw)
            if answer.get("id") == self._next:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                result: dict[str, Any] = answer["result"]
                return result

    def open(self, url: str) -> None:
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True},
                                 session=False)["sessionId"]
        self.call("Page.enable")
        self.call("Page.navigate", {"url": url})

    def evaluate(self, expression: str, timeout: float = 60.0) -> Any:
        result = self.call("Runtime.evaluate", {"expression": expression, "awaitPromise": True,
                                                "returnByValue": True}, timeout=timeout)
        if "exceptionDetails" in result:
            raise RuntimeError(f"page script failed: {result['exceptionDetails']}")
        return result["result"]["value"]

    def close(self) -> None:
        with contextlib.suppress(RuntimeError, TimeoutError, OSError):
            self.call("Browser.close", session=False, timeout=10.0)
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._to_browser)
        os.close(self._from_browser)


PROBE = """
new Promise((resolve) => {
  const settle = (el, events) => new Promise((done) => {
    for (const e of events) el.addEventListener(e, () => done(e), {once: true});
  });
  const ready = document.readyState === "complete" ? Promise.resolve() : settle(window, ["load"]);
  ready.then(async () => {
    const images = [...document.images];
    await Promise.all(images.map((img) => img.complete ? null : settle(img, ["load", "error"])));
    const video = document.querySelector("video");
    if (video && video.readyState < 2 && !video.error) {
      await Promise.race([settle(video, ["loadeddata", "error"]),
                         new Promise((t) => setTimeout(t, 20000))]);
    }
    resolve({
      verdict: (document.getElementById("verdict") || {}).textContent || null,
      images: images.map((img) => ({src: img.getAttribute("src"), width: img.naturalWidth,
                                     height: img.naturalHeight})),
      video: video ? {src: video.currentSrc, readyState: video.readyState,
                      error: video.error ? video.error.code : null, duration: video.duration,
                      width: video.videoWidth, height: video.videoHeight} : null,
      links: [...document.links].map((a) => a.getAttribute("href")),
    });
  });
})
"""


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A whole default-settings run of a small problem file (the peg in its hole), with
    figures, video and page, made by the real command."""
    out = tmp_path_factory.mktemp("run")
    problem = Path(__file__).parents[1] / "problems" / "peg_in_hole" / "peg.toml"
    done = subprocess.run(["uv", "run", "treemission", "run", "--problem", str(problem), "--seed", "3",
                           "--out-dir", str(out), "--width", "640", "--height", "360", "-q"],
                          capture_output=True, text=True, timeout=600, cwd=Path(__file__).parents[1])
    assert done.returncode == 0, done.stderr
    return out


def test_every_run_writes_its_page_into_the_manifest(run_folder: Path) -> None:
    manifest = json.loads((run_folder / "manifest.json").read_text())
    assert manifest["complete"] and PAGE_FILE in manifest["outputs"]
    links = _Links()
    links.feed((run_folder / PAGE_FILE).read_text(encoding="utf-8"))
    assert links.urls and all(not re.match(r"[a-z]+:", u) and not u.startswith("/") for u in links.urls)
    for url in links.urls:
        assert (run_folder / url).is_file(), url
    for name in ("path.json", "verification.json", "removal.mp4", "clearance.png", "pose.png", "removal_still.png"):
        assert name in links.urls, name


@pytest.mark.skipif(CHROMIUM is None, reason="needs headless Chromium (Debian package chromium)")
def test_chromium_loads_the_page_every_image_and_the_video(run_folder: Path, tmp_path: Path) -> None:
    browser = DevTools(tmp_path / "profile")
    try:
        browser.open((run_folder / PAGE_FILE).as_uri())
        seen = browser.evaluate(PROBE)
        shot = base64.b64decode(browser.call("Page.captureScreenshot", {"format": "png"})["data"])
    finally:
        browser.close()
    assert seen["verdict"].startswith("verified in MuJoCo")
    names = {Path(img["src"]).name for img in seen["images"]}
    assert {"overview.png", "clearance.png", "pose.png", "removal_still.png"} <= names
    broken = [img["src"] for img in seen["images"] if not img["width"] > 0]
    assert not broken, f"images that did not load: {broken}"
    video = seen["video"]
    assert video is not None and video["error"] is None, video
    assert video["readyState"] >= 2 and video["width"] == 640 and video["height"] == 360
    assert video["duration"] > 1.0
    assert {"path.json", "verification.json"} <= set(seen["links"])
    (run_folder / "browser_screenshot.png").write_bytes(shot)
    assert shot[:8] == b"\x89PNG\r\n\x1a\n" and len(shot) > 10_000
