"""What runs on the workers: ``execute(job)`` converts one job and journals it; ``init_worker``
prepares a process-pool worker.
"""

from __future__ import annotations

import os
import signal
import time

from surfmaps import __version__, convert
from surfmaps.batch.jobs import DONE, FAILED, UP_TO_DATE, Job, JobResult, one_line, relative
from surfmaps.batch.manifest import JOURNAL_NAME, append_journal, file_sha256
from surfmaps.errors import SurfmapsError


def execute(job: Job, *, output_root: str, expected_sha256: str | None = None,
            journal: bool = True) -> JobResult:
    """Run one job: hash the input, convert it unless its content hash is ``expected_sha256``.

    Never raises for a bad input (returns status "failed" with a one-line reason naming the
    file); KeyboardInterrupt and SystemExit pass through. Output folders are created as needed
    and each output is written atomically. With ``journal``, a finished job appends its
    manifest entry to ``output_root``'s journal (so a kill right after still counts it).
    """
    start = time.perf_counter()
    result = JobResult(input=job.input, key=job.key, status=FAILED)
    try:
        hashed_at_ns = time.time_ns()
        stat = os.stat(job.input)
        sha256 = file_sha256(job.input)
        result.seconds["hash"] = time.perf_counter() - start
        params = job.params(output_root)
        if expected_sha256 is not None and sha256 == expected_sha256:
            result.status = UP_TO_DATE
            result.outputs = list(job.outputs)
        else:
            for path in job.outputs:
                os.makedirs(os.path.dirname(path), exist_ok=True)
            converted = convert.height_to_maps(
                job.input, normal_path=job.normal_path, packed_path=job.packed_path,
                options=job.options, bits=job.bits, nonfinite=job.nonfinite)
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


def init_worker(workers: int) -> None:
    """Process-pool worker initializer.

    Ctrl-C goes to the parent, which lets running jobs finish (so none is cut mid-write). With
    several workers each one filters on one thread: the processes already fill the cores.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if workers > 1:
        import cv2

        cv2.setNumThreads(1)

