"""Batches: plan a folder of height maps into jobs, run them on any ``concurrent.futures.Executor``.

Three steps, each a function:

- ``plan(input, output, options)`` walks the input folder (sorted, recursive, include/exclude
  globs), recognises height maps by name hint (``_height``, ``_disp``, ``_displacement``,
  ``_bump``, ``_h``) or through material TOMLs, and returns a ``BatchPlan``: one ``Job`` per
  height map with its output paths (a name template, sub-folders mirrored). Planning writes
  nothing. (``planning``)
- ``Manifest.load(output)`` reads what earlier runs finished (input SHA-256, parameters, tool
  version, output sizes); ``Manifest.check(job)`` says whether a job is already done, so
  ``run(..., update=True)`` does no work on a finished batch and redoes only what changed.
  (``manifest``)
- ``run(plan, executor=...)`` runs ``execute(job)`` once per job, streams ``JobResult`` records
  to a callback and returns a ``Summary``. A bad input is a failed result, never an exception;
  outputs are written atomically (``io.atomic_path``), so an interrupted or killed batch leaves
  only complete files, and each finished job is journaled next to the manifest by the process
  that wrote it, so the next ``update`` run picks up exactly what is missing. (``scheduler``
  runs, ``worker`` is what runs on the workers)

Distributed runs use the same ``execute``: any executor whose workers can import surfmaps and
reach the input and output paths (shared storage) works, e.g. ``dask.distributed``'s
``Client.get_executor()``; see ``executor_from_url`` (``executors``). ``emit_commands``
(``farm``) gives one shell command per job for render farms. ``jobs`` holds the records;
``inputs`` the rules for untrusted input folders (symbolic links out, FIFOs and devices).
"""

from __future__ import annotations

from surfmaps.batch.executors import executor_from_url
from surfmaps.batch.farm import emit_commands
from surfmaps.batch.jobs import CANCELLED, DONE, FAILED, UP_TO_DATE, Job, JobResult, Problem
from surfmaps.batch.manifest import (
                                     JOURNAL_NAME,
                                     MANIFEST_NAME,
                                     RUN_LOCK_NAME,
                                     Manifest,
                                     file_sha256,
)
from surfmaps.batch.planning import (
                                     DEFAULT_TEMPLATE,
                                     DEPTH_HINTS,
                                     HEIGHT_HINTS,
                                     TEMPLATE_FIELDS,
                                     BatchOptions,
                                     BatchPlan,
                                     height_hint,
                                     plan,
)
from surfmaps.batch.scheduler import Summary, default_workers, run
from surfmaps.batch.worker import execute

__all__ = [
    "CANCELLED", "DEFAULT_TEMPLATE", "DEPTH_HINTS", "DONE", "FAILED", "HEIGHT_HINTS", "JOURNAL_NAME",
    "MANIFEST_NAME", "RUN_LOCK_NAME", "TEMPLATE_FIELDS", "UP_TO_DATE",
    "BatchOptions", "BatchPlan", "Job", "JobResult", "Manifest", "Problem", "Summary",
    "default_workers", "emit_commands", "execute",
    "executor_from_url", "file_sha256", "height_hint", "plan", "run",
]
