"""A run's output folder as the workflow's sink: the path file first, the report, the
figures, the video and the page, each written atomically and entered in the folder's
manifest as soon as it is in place (:mod:`.manifest`)."""

from __future__ import annotations

from collections.abc import Sequence
from contextlib import AbstractContextManager
from pathlib import Path

from ..files import FolderSink
from ..planning.plan import Plan
from ..sim.replay import VerificationReport
from .manifest import RunManifest
from .pathfile import PathFile, plan_document
from .verification import VERIFICATION_FILE, verification_document

PATH_FILE = "path.json"


class ManifestFolder(FolderSink):
    """A folder of one command's set of files, listed in its manifest (one instance per
    command), ``main`` its first file. The previous set is removed
    (:meth:`RunManifest.begin`) just before the first file is written, so a command that
    fails before writing leaves the folder as it was; :meth:`finish` marks the new set
    complete. ``keep``: files never removed with the previous set (the command's inputs)."""

    def __init__(self, folder: Path, main: str, seed: int, keep: Sequence[Path] = ()) -> None:
        super().__init__(folder)
        self.manifest = RunManifest(folder, main, seed)
        self.keep = tuple(keep)
        self._begun = False

    def open(self, name: str) -> AbstractContextManager[Path]:
        """See :class:`~treemission.files.Sink`; the first call removes the previous set."""
        if not self._begun:
            self.manifest.begin(self.keep)
            self._begun = True
        return super().open(name)

    def finished(self, target: Path) -> None:
        """Record ``target`` in the manifest; when the manifest cannot be written, remove
        ``target`` again (a file the manifest does not list is no file of the set), so the
        folder holds exactly the files its manifest lists."""
        try:
            self.manifest.add(target)
        except BaseException:
            target.unlink(missing_ok=True)
            raise

    def finish(self) -> Path:
        """Mark the set complete; returns the manifest's path."""
        if not self._begun:
            self.manifest.begin(self.keep)
            self._begun = True
        return self.manifest.finish()


class RunFolder(ManifestFolder):
    """The folder of one ``run``/``plan``: ``path.json`` first
    (:class:`ManifestFolder`); ``path`` is the written path file, once there is one."""

    def __init__(self, folder: Path, seed: int, keep: Sequence[Path] = ()) -> None:
        super().__init__(folder, PATH_FILE, seed, keep)
        self.path: PathFile | None = None

    def plan(self, plan: Plan) -> str:
        """Write ``path.json``."""
        from ..files import json_bytes, sha256_file, write_data

        data = json_bytes(plan_document(plan))
        with self.open(PATH_FILE) as tmp:
            write_data(tmp, data)
        target = self.folder / PATH_FILE
        self.path = PathFile(plan, target, sha256_file(target))
        return PATH_FILE

    def verification(self, report: VerificationReport) -> str:
        """Write ``verification.json`` for the path written last."""
        from ..files import json_bytes, write_data

        data = json_bytes(verification_document(report, self.path, self.folder))
        with self.open(VERIFICATION_FILE) as tmp:
            write_data(tmp, data)
        return VERIFICATION_FILE


__all__ = ["PATH_FILE", "ManifestFolder", "RunFolder"]
