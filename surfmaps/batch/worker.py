"""What runs on the workers: ``execute(job)`` converts one job and journals it; ``init_worker``
prepares a process-pool worker.
"""

from __future__ import annotations

import contextlib
import ctypes
import hashlib
import os
import select
import signal
import sys
import threading
import time

from surfmaps import __version__
from surfmaps.batch.inputs import open_regular
from surfmaps.batch.jobs import DONE, FAILED, UP_TO_DATE, Job, JobResult, one_line, relative
from surfmaps.batch.manifest import JOURNAL_NAME, append_journal
from surfmaps.errors import SurfmapsError
from surfmaps.files.outputs import check_within
from surfmaps.maps import convert


def execute(job: Job, *, output_root: str, expected_sha256: str | None = None,
            journal: bool = True) -> JobResult:
    """Run one job: hash the input, convert it unless its content hash is ``expected_sha256``.

    Never raises for a bad input (returns status "failed" with a one-line reason naming the
    file); KeyboardInterrupt and SystemExit pass through. Output folders are created as needed
    (never through a link that leads out of ``output_root``: the job fails) and each output is
    written atomically. With ``journal``, a finished job appends its
    manifest entry to ``output_root``'s journal (so a kill right after still counts it).
    """
    start = time.perf_counter()
    result = JobResult(input=job.input, key=job.key, status=FAILED)
    try:
        hashed_at_ns = time.time_ns()
        with os.fdopen(open_regular(job.input, job.root), "rb") as stream:  # never a FIFO
            stat = os.fstat(stream.fileno())
            sha256 = hashlib.file_digest(stream, "sha256").hexdigest()
        result.seconds["hash"] = time.perf_counter() - start
        params = job.params(output_root)
        if expected_sha256 is not None and sha256 == expected_sha256:
            result.status = UP_TO_DATE
            result.outputs = list(job.outputs)
        else:
            for path in job.outputs:
                check_within(output_root, path)
                os.makedirs(os.path.dirname(path), exist_ok=True)
            converted = convert.height_to_maps(
                job.input, normal_path=job.normal_path, packed_path=job.packed_path,
                options=job.options, bits=job.bits, nonfinite=job.nonfinite,
                invert=job.invert, png_compression=job.png_level)
            result.status = DONE
            result.outputs = list(converted.outputs)
            result.width, result.height = converted.width, converted.height
            result.warnings = list(converted.warnings)
            result.seconds.update(converted.seconds)
            result.bytes = sum(os.path.getsize(path) for path in converted.outputs)
        if journal:
            append_journal(os.path.join(output_root, JOURNAL_NAME), {
                "output": relative(job.outputs[0], output_root), "input": job.key,
                "size": stat.st_size, "mtime_ns": stat.st_mtime_ns, "sha256": sha256,
                "hashed_at_ns": hashed_at_ns, "params": params, "version": __version__,
                "outputs": {relative(path, output_root): os.path.getsize(path)
                            for path in job.outputs},
            })
    except SurfmapsError as error:
        result.reason = one_line(str(error) if error.path else f"{job.input}: {error}")
        result.error = type(error).__name__
    except OSError as error:
        result.reason = one_line(f"{job.input}: {error.strerror or error}")
        result.error = type(error).__name__
    except Exception as error:  # noqa: BLE001 - a decoder bug on one file must not stop a batch
        result.reason = one_line(f"{job.input}: {type(error).__name__}: {error}")
        result.error = type(error).__name__
    result.seconds["total"] = time.perf_counter() - start
    return result


def init_worker(workers: int, parent_pid: int | None = None) -> None:
    """Process-pool worker initializer.

    Ctrl-C and SIGTERM go to the parent, which lets running jobs finish (so none is cut
    mid-write); the workers ignore both. With ``parent_pid`` (the batch process), the worker
    dies with it: Linux's PR_SET_PDEATHSIG sends SIGKILL when its parent ends, and a watchdog
    thread (the fallback where prctl is missing or the parent is a fork server) ends it when
    that process ends. Its stdout and stderr (file descriptors 1 and 2) are pointed at
    /dev/null, so a worker never holds the pipes of whoever waits on the batch's output; results
    go back through the pool. With several workers each one filters on one thread: the
    processes already fill the cores.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    if parent_pid is not None:
        _die_with_parent(parent_pid)
        _detach_output()
    if workers > 1:
        import cv2

        cv2.setNumThreads(1)


_PR_SET_PDEATHSIG = 1  # linux/prctl.h
#: How often the watchdog looks at the parent where it cannot wait on a pidfd (seconds).
_POLL_SECONDS = 0.5


def _die_with_parent(parent_pid: int) -> None:
    """Arrange to be killed when the batch process ends (see ``init_worker``)."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
    forked = os.getppid() == parent_pid  # else a fork server or spawn started us
    watched = None
    with contextlib.suppress(AttributeError, OSError):
        watched = os.pidfd_open(parent_pid)
    # The parent may have ended before prctl or pidfd_open: then we were re-parented (fork) or
    # the pid is gone; a forked worker checks its parent once more now that the pidfd is open.
    if (forked and os.getppid() != parent_pid) or not _alive(parent_pid):
        os._exit(1)
    threading.Thread(target=_watch, args=(parent_pid, watched, forked), daemon=True,
                     name="surfmaps-parent-watchdog").start()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _watch(parent_pid: int, watched: int | None, forked: bool) -> None:
    """Watchdog thread: ``os._exit`` as soon as the parent has ended."""
    if watched is not None:
        select.select([watched], [], [])  # a pidfd turns readable when its process ends
        os._exit(1)
    while (os.getppid() == parent_pid) if forked else _alive(parent_pid):
        time.sleep(_POLL_SECONDS)
    os._exit(1)


def _detach_output() -> None:
    """Point file descriptors 1 and 2 at /dev/null (the inherited pipes are let go)."""
    sys.stdout.flush()
    sys.stderr.flush()
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
    finally:
        os.close(null)
