"""The manifest behind ``-u``: what earlier runs finished, kept in the output folder.

``Manifest.load(output)`` reads the manifest and the workers' journals; ``Manifest.check(job)``
says whether a job is already done without reading the input's bytes; ``compact`` folds the
journals into the manifest. ``append_journal`` is what a worker calls right after its outputs
are in place, so a kill of the parent right after still counts the job.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import socket
import threading
from stat import S_ISREG

from surfmaps import __version__
from surfmaps.batch.jobs import Job, relative
from surfmaps.errors import BatchLockedError, ResourceError
from surfmaps.files import resources
from surfmaps.files.atomic import atomic_path

#: The manifest file and the journal folder, both in the output folder.
MANIFEST_NAME = ".surfmaps-batch.json"
JOURNAL_NAME = ".surfmaps-batch.journal"
_LOCK_NAME = ".surfmaps-batch.lock"
#: Held for the whole of a run (see ``run_lock``); a different file from the compaction lock,
#: which a run takes and releases while it holds this one.
RUN_LOCK_NAME = ".surfmaps-batch.run.lock"
#: An input stamp (size, mtime) is trusted only if the file was last modified this long before it
#: was hashed; otherwise a same-size rewrite within the timestamp granularity could go unseen
#: (git's "racy clean" problem), so the content is hashed again.
_RACY_NS = 2_000_000_000


def file_sha256(path: str) -> str:
    """SHA-256 of a file's bytes, hex."""
    with open(path, "rb") as handle:
        return hashlib.file_digest(handle, "sha256").hexdigest()


class Manifest:
    """What earlier runs finished, kept in the output folder.

    ``MANIFEST_NAME`` is a JSON object {"tool", "version", "entries": {output key: entry}};
    each entry records the input (key, size, mtime_ns, sha256, hashed_at_ns), the job's
    parameters, the tool version and the outputs' sizes. Workers append entries as JSON lines
    to their own file in ``JOURNAL_NAME`` right after their outputs are in place; ``compact``
    folds the journals into the manifest (atomically, under a lock).
    """

    def __init__(self, output_root: str, entries: dict | None = None,
                 journals: tuple[str, ...] = ()):
        self.output_root = output_root
        self.entries = dict(entries or {})
        self._journals = journals

    @property
    def path(self) -> str:
        """The manifest file."""
        return os.path.join(self.output_root, MANIFEST_NAME)

    @property
    def journals(self) -> tuple[str, ...]:
        """The journal files read by ``load`` (entries not yet folded into the manifest)."""
        return self._journals

    @property
    def journal_dir(self) -> str:
        """The folder that workers append entries to."""
        return os.path.join(self.output_root, JOURNAL_NAME)

    @classmethod
    def load(cls, output_root: str | os.PathLike) -> Manifest:
        """Read the manifest and any journals (read-only). Unreadable parts count as empty, and
        so does anything there that is not a regular file (read without ever blocking on a
        FIFO: ``resources.read_bytes``; a journal must be a regular file, not a link)."""
        output_root = os.path.abspath(os.fspath(output_root))
        entries = {}
        with contextlib.suppress(OSError, ValueError, AttributeError, ResourceError):
            document = json.loads(resources.read_bytes(os.path.join(output_root, MANIFEST_NAME)))
            if isinstance(document.get("entries"), dict):
                entries.update(document["entries"])
        journals = []
        folder = os.path.join(output_root, JOURNAL_NAME)
        with contextlib.suppress(OSError):
            journals = sorted(os.path.join(folder, name) for name in os.listdir(folder)
                              if name.endswith(".jsonl") and _regular(os.path.join(folder, name)))
        journal_entries = []
        for journal in journals:
            with contextlib.suppress(ResourceError):
                for line in resources.read_bytes(journal).splitlines():
                    with contextlib.suppress(ValueError):  # a torn last line
                        record = json.loads(line)
                        if isinstance(record, dict) and "output" in record:
                            journal_entries.append(record)
        for record in sorted(journal_entries, key=lambda record: record.get("hashed_at_ns", 0)):
            entries[record.pop("output")] = record
        return cls(output_root, entries, tuple(journals))

    def key_for(self, job: Job) -> str:
        """The entry key of a job: its first output, relative to the output folder."""
        return relative(job.outputs[0], self.output_root)

    def check(self, job: Job) -> tuple[str, str | None]:
        """Is the job done? Returns (state, expected sha256) without reading the input's bytes.

        state: "current" (skip: outputs there, same parameters and version, input stamp
        unchanged), "verify" (only the input's stamp changed: hash it, skip if the content is
        the same; expected sha256 given), or what makes it necessary: "new", "parameters",
        "version", "output", "input".
        """
        entry = self.entries.get(self.key_for(job))
        if entry is None:
            return "new", None
        if entry.get("version") != __version__:
            return "version", None
        if entry.get("params") != job.params(self.output_root):
            return "parameters", None
        sizes = entry.get("outputs", {})
        for path in job.outputs:
            try:
                size = os.path.getsize(path)
            except OSError:
                return "output", None
            if sizes.get(relative(path, self.output_root)) != size:
                return "output", None
        try:
            stat = os.stat(job.input)
        except OSError:
            return "input", None
        if stat.st_size != entry.get("size"):
            return "input", None
        if stat.st_mtime_ns == entry.get("mtime_ns") and \
                stat.st_mtime_ns < entry.get("hashed_at_ns", 0) - _RACY_NS:
            return "current", entry.get("sha256")
        return "verify", entry.get("sha256")

    def compact(self) -> None:
        """Fold the journals into the manifest file (atomic replace, under a lock file)."""
        os.makedirs(self.output_root, exist_ok=True)
        with _locked(os.path.join(self.output_root, _LOCK_NAME)):
            current = Manifest.load(self.output_root)  # others may have compacted meanwhile
            self.entries.update(current.entries)
            document = {"tool": "surfmaps", "version": __version__,
                        "entries": dict(sorted(self.entries.items()))}
            # a signal or a full disk leaves no temporary; a manifest that is not a regular
            # file (a FIFO planted in an output folder inside the input) is refused, not replaced
            with atomic_path(self.path) as temp:
                with open(temp, "w", encoding="utf-8") as handle:
                    json.dump(document, handle, indent=1, sort_keys=True)
                    handle.write("\n")
            for journal_file in current.journals:
                with contextlib.suppress(OSError):
                    os.remove(journal_file)
            with contextlib.suppress(OSError):
                os.rmdir(self.journal_dir)


def _regular(path: str) -> bool:
    try:
        return S_ISREG(os.lstat(path).st_mode)
    except OSError:
        return False


@contextlib.contextmanager
def _locked(path: str):
    import fcntl

    # O_RDWR | O_NONBLOCK: opening never blocks, even where a FIFO was planted under the name
    handle = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NONBLOCK | os.O_CLOEXEC, 0o644)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
    finally:
        os.close(handle)


@contextlib.contextmanager
def run_lock(output_root: str, *, shared: bool = False):
    """Hold the output folder's run lock (``RUN_LOCK_NAME``, ``flock``) for one run.

    A whole batch takes it exclusively; farm tasks (``--only`` runs, many at once by design)
    take it shared. A run that cannot have it at once raises BatchLockedError: it neither waits
    nor touches anything (two batches into one folder would delete each other's temporary
    files). The lock goes with the process (and the pool workers it forked), so a killed batch
    never leaves a stale lock; the file itself stays. Creates the output folder.
    """
    import fcntl

    os.makedirs(output_root, exist_ok=True)
    handle = os.open(os.path.join(output_root, RUN_LOCK_NAME),
                     os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    try:
        try:
            fcntl.flock(handle, (fcntl.LOCK_SH if shared else fcntl.LOCK_EX) | fcntl.LOCK_NB)
        except BlockingIOError:
            raise BatchLockedError("another batch is running into this output folder (it holds "
                                   f"{RUN_LOCK_NAME}); wait for it to end",
                                   path=output_root) from None
        yield
    finally:
        os.close(handle)


def append_journal(journal_dir: str, record: dict) -> None:
    """Append one entry to this worker's journal (one write of one line, O_APPEND)."""
    os.makedirs(journal_dir, exist_ok=True)
    name = f"{socket.gethostname()}-{os.getpid()}-{threading.get_ident()}.jsonl"
    line = (json.dumps(record, sort_keys=True) + "\n").encode("utf-8")
    handle = os.open(os.path.join(journal_dir, name), os.O_WRONLY | os.O_APPEND | os.O_CREAT,
                     0o644)
    try:
        os.write(handle, line)
    finally:
        os.close(handle)

