"""Commands for render farms: ``emit_commands(plan)`` gives one self-contained shell command per
job (``surfmaps batch ROOT -o OUT --only KEY ...``)."""

from __future__ import annotations

import os
import shlex

from surfmaps.batch.jobs import relative
from surfmaps.batch.manifest import Manifest
from surfmaps.batch.planning import BatchPlan


def emit_commands(plan: BatchPlan, *, update: bool = False) -> list[str]:
    """One self-contained shell command per job: ``surfmaps batch ROOT -o OUT --only KEY ...``.

    Each runs that one job with exactly the batch's parameters (so outputs are byte-identical and
    land in the same manifest), creates its output folder, and can run on any machine that sees
    the same paths, in any order or all at once (OpenCue, Deadline, OpenJD, GNU parallel).
    With update, jobs already done are left out and each command carries ``-u``.
    """
    manifest = Manifest.load(plan.output_root) if update else None
    lines = []
    for job in plan.jobs:
        if manifest is not None and manifest.check(job)[0] == "current":
            continue
        folder = os.path.dirname(job.key)
        args = ["surfmaps", "batch", plan.root, "-o", plan.output_root, "--only", job.key]
        mirrored = os.path.join(plan.output_root, folder)
        if job.normal_path:  # the literal output name, braces escaped for str.format
            args += ["--template", _literal(relative(job.normal_path, mirrored))]
        else:
            args += ["--no-normal"]
        if job.packed_path:
            args += ["--packed-template", _literal(relative(job.packed_path, mirrored))]
        options = job.options
        args += ["--scale", repr(options.scale), "--filter", options.filter, "--edges",
                 options.edges, "--convention", options.convention, "--bits", str(job.bits)]
        if job.nonfinite == "clean":
            args.append("--clean-nonfinite")
        if update:
            args.append("-u")
        args.append("-q")
        lines.append(shlex.join(args))
    return lines


def _literal(name: str) -> str:
    return name.replace("{", "{{").replace("}", "}}")
