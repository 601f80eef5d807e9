"""A sequence's output folder as the workflow's sink: the sequence file first, each
step's verification, the figures, the videos and the page, each written atomically and
entered in the folder's manifest as soon as it is in place (:mod:`.manifest`)."""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from contextlib import AbstractContextManager
from pathlib import Path
from typing import Any

from ..files import FolderSink, json_bytes, write_data
from ..sim.replay import VerificationReport
from ..workflow.sequence import SequenceResult, Step
from ..workflow.teardown import step_name
from .manifest import RunManifest
from .sequencefile import SequenceFile, sequence_document

SEQUENCE_FILE = "sequence.json"


class SequenceFolder(FolderSink):
    """The folder of one ``sequence`` command. As a run's folder
    (:class:`~treemission.io.runfolder.RunFolder`): the previous set is removed just
    before the first file is written and :meth:`finish` marks the new set complete;
    ``keep`` are files never removed (the command's inputs)."""

    def __init__(self, folder: Path, seed: int, keep: Sequence[Path] = ()) -> None:
        super().__init__(folder)
        self.manifest = RunManifest(folder, SEQUENCE_FILE, seed)
        self.keep = tuple(keep)
        self.file: SequenceFile | None = None
        self._begun = False

    def open(self, name: str) -> AbstractContextManager[Path]:
        """See :class:`~treemission.files.Sink`; the first call removes the previous set."""
        if not self._begun:
            self.manifest.begin(self.keep)
            self._begun = True
        return super().open(name)

    def finished(self, target: Path) -> None:
        """Record ``target`` in the manifest (removing it again when that fails)."""
        try:
            self.manifest.add(target)
        except BaseException:
            target.unlink(missing_ok=True)
            raise

    def sequence(self, result: SequenceResult) -> str:
        """Write ``sequence.json``."""
        doc = sequence_document(result)
        data = json_bytes(doc)
        with self.open(SEQUENCE_FILE) as tmp:
            write_data(tmp, data)
        self.file = SequenceFile(result.source, result.name, result.seed, result.steps, result.stuck, doc,
                                 self.folder / SEQUENCE_FILE, hashlib.sha256(data).hexdigest())
        return SEQUENCE_FILE

    def step_verification(self, index: int, step: Step, report: VerificationReport) -> str:
        """Write ``stepN_PART_verification.json``, naming the sequence file and the step."""
        doc: dict[str, Any] = report.to_json()
        if self.file is not None:
            doc["sequence"] = {"file": SEQUENCE_FILE, "sha256": self.file.sha256, "step": index + 1,
                               "part": step.part}
        name = f"{step_name(index, step.part)}_verification.json"
        with self.open(name) as tmp:
            write_data(tmp, json_bytes(doc))
        return name

    def finish(self) -> Path:
        """Mark the set complete; returns the manifest's path."""
        if not self._begun:
            self.manifest.begin(self.keep)
            self._begun = True
        return self.manifest.finish()


__all__ = ["SEQUENCE_FILE", "SequenceFolder"]
