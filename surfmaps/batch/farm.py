"""Commands for render farms: ``emit_commands(plan)`` gives one self-contained shell command per
job (``surfmaps batch ROOT -o OUT --only KEY ...``), one line each whatever the file names hold
(``shell_quote``)."""

from __future__ import annotations

import os
import shlex

from surfmaps.batch.jobs import relative
from surfmaps.batch.manifest import Manifest
from surfmaps.batch.planning import BatchPlan
from surfmaps.files import images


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
        if job.invert:
            args.append("--invert")
        if job.png_level != images.PNG_DEFAULT_LEVEL:
            args += ["--png-level", str(job.png_level)]
        if update:
            args.append("-u")
        args.append("-q")
        lines.append(" ".join(shell_quote(arg) for arg in args))
    return lines


def _needs_escape(char: str) -> bool:
    # C0 and C1 controls, DEL, what str.splitlines also breaks at (U+2028/9), and the bytes of
    # a file name that is not valid UTF-8 (held as surrogate escapes, PEP 383)
    code = ord(char)
    return code < 0x20 or 0x7F <= code <= 0x9F or code in (0x2028, 0x2029) or \
        0xDC80 <= code <= 0xDCFF


def shell_quote(word: str) -> str:
    """``word`` as one shell word, on one line, that bash reads back as exactly ``word``.

    ``shlex.quote`` when the word has no control characters; otherwise ANSI-C quoting
    (``$'...'``: bash, zsh, ksh), with backslash and quote escaped and every control character,
    line separator or undecodable byte written as ``\\ooo`` octal escapes of its bytes (UTF-8,
    or the original byte), so a file name holding a newline does not split the command in two.
    """
    if not any(_needs_escape(char) for char in word):
        return shlex.quote(word)
    parts = []
    for char in word:
        if char in "\\'":
            parts.append("\\" + char)
        elif _needs_escape(char):
            parts.extend(f"\\{byte:03o}" for byte in os.fsencode(char))
        else:
            parts.append(char)
    return "$'" + "".join(parts) + "'"


def _literal(name: str) -> str:
    return name.replace("{", "{{").replace("}", "}}")
