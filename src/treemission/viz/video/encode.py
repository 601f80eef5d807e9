"""Writing frames to H.264 MP4 and a still to PNG.

Both write to the temporary file a sink (:class:`treemission.files.Sink`) hands out,
which the sink renames into place only when it is complete, so an interrupted render
leaves no partial MP4 or PNG under the target name.
"""

from __future__ import annotations

import errno
import os
import subprocess
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

import imageio.v3 as iio
import numpy as np
from numpy.typing import NDArray

Frame = NDArray[np.uint8]
"""An RGB image, (height, width, 3) uint8."""


@contextmanager
def mp4_writer(target: Path, fps: int, crf: int, keyint: int = 250,
               preset: str = "medium") -> Iterator[Callable[[Frame], None]]:
    """Context giving a function that appends one frame to the MP4 written to ``target``
    (a sink's temporary file: the sink makes it appear whole or not at all).

    H.264 (libx264), yuv420p, constant rate factor ``crf``, libx264 ``preset``; frame
    sizes must be even. ``keyint``: most frames between keyframes (pass at least the
    video's length for a single one: a keyframe inside a held picture re-codes it and
    shows as a jump in its noise). Browsers play it (``+faststart``: the index first).

    The frames go to ffmpeg's standard input; its messages are kept, not printed, and a
    failure of ffmpeg (a full disk while it writes the index) is an ``OSError`` with its
    last message, so a video ffmpeg could not finish never counts as written.
    """
    import imageio_ffmpeg  # type: ignore[import-untyped]

    encoder: _Encoder | None = None

    def append(frame: Frame) -> None:
        nonlocal encoder
        image = np.ascontiguousarray(frame, dtype=np.uint8)
        if image.ndim != 3 or image.shape[2] != 3:
            raise ValueError(f"a frame is an RGB image (h, w, 3), not of shape {image.shape}")
        if encoder is None:
            height, width = image.shape[:2]
            cmd = [imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-v", "error", "-f", "rawvideo", "-vcodec", "rawvideo",
                   "-s", f"{width}x{height}", "-pix_fmt", "rgb24", "-r", f"{fps}", "-i", "-", "-an",
                   "-vcodec", "libx264", "-pix_fmt", "yuv420p", "-crf", str(crf), "-preset", preset,
                   "-g", str(max(int(keyint), 1)), "-movflags", "+faststart", "-f", "mp4", str(target)]
            encoder = _Encoder(cmd, image.shape)
        encoder.write(image)

    try:
        yield append
    except BaseException:
        if encoder is not None:
            encoder.kill()
        raise
    if encoder is None:
        raise ValueError("a video needs at least one frame")
    encoder.finish()


class _Encoder:
    """One ffmpeg process reading raw RGB frames of one ``shape`` on its standard input
    (in a process group of its own, so a Ctrl-C reaches only treemission, which ends it);
    its messages go to a temporary file, read when it fails."""

    def __init__(self, cmd: list[str], shape: tuple[int, ...]) -> None:
        self.shape = shape
        self.log = tempfile.TemporaryFile()  # noqa: SIM115 (open while ffmpeg runs; closed by finish or kill)
        try:
            self.process = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=self.log,
                                            process_group=0)
        except BaseException:
            self.log.close()
            raise

    def write(self, image: Frame) -> None:
        if image.shape != self.shape:
            raise ValueError(f"every frame of a video has one size, {self.shape}, not {image.shape}")
        stdin = self.process.stdin
        assert stdin is not None
        try:
            stdin.write(image.tobytes())
        except BrokenPipeError:  # ffmpeg stopped: say why
            self.process.wait()
            raise self._failure() from None

    def finish(self) -> None:
        """Close the input and wait; ``OSError`` unless ffmpeg wrote the whole file."""
        stdin = self.process.stdin
        assert stdin is not None
        with suppress(BrokenPipeError):
            stdin.close()
        try:
            if self.process.wait() != 0:
                raise self._failure()
        finally:
            self.log.close()

    def kill(self) -> None:
        self.process.kill()
        self.process.wait()
        self.log.close()

    def _failure(self) -> OSError:
        self.log.seek(0)
        lines = [line.strip() for line in self.log.read().decode("utf-8", "replace").splitlines() if line.strip()]
        reason = lines[-1] if lines else f"ffmpeg exited with code {self.process.returncode}"
        full = any("No space left on device" in line for line in lines)
        return OSError(errno.ENOSPC if full else errno.EIO, os.strerror(errno.ENOSPC) if full else
                       f"ffmpeg: {reason[:160]}")


def write_png(image: Frame, target: Path) -> Path:
    """Write an RGB image (h, w, 3) uint8 to ``target`` as PNG (a sink's temporary file)."""
    iio.imwrite(Path(target), image, extension=".png")
    return Path(target)
