"""Batches: plan a folder of height maps into jobs, run them on any ``concurrent.futures.Executor``.

Three steps, each a function:

- ``plan(input, output, options)`` walks the input folder (sorted, recursive, include/exclude
  globs), recognises height maps by name hint (``_height``, ``_disp``, ``_displacement``,
  ``_bump``, ``_h``) or through material TOMLs, and returns a ``Plan``: one ``Job`` per height
  map with its output paths (a name template, sub-folders mirrored). Planning writes nothing.
- ``Manifest.load(output)`` reads what earlier runs finished (input SHA-256, parameters, tool
  version, output sizes); ``Manifest.check(job)`` says whether a job is already done, so
  ``run(..., update=True)`` does no work on a finished batch and redoes only what changed.
- ``run(plan, executor=...)`` runs ``execute(job)`` once per job, streams ``JobResult`` records
  to a callback and returns a ``Summary``. A bad input is a failed result, never an exception;
  outputs are written atomically (``io.atomic_path``), so an interrupted or killed batch leaves
  only complete files, and each finished job is journaled next to the manifest by the process
  that wrote it, so the next ``update`` run picks up exactly what is missing.

Distributed runs use the same ``execute``: any executor whose workers can import surfmaps and
reach the input and output paths (shared storage) works, e.g. ``dask.distributed``'s
``Client.get_executor()``; see ``executor_from_url``.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import fnmatch
import hashlib
import json
import os
import re
import shlex
import signal
import socket
import threading
import time
from collections import deque
from dataclasses import dataclass, field, replace
from pathlib import Path

from surfmaps import __version__, convert, io, materials, normals, resources
from surfmaps.errors import SurfmapsError, UsageError

#: Name endings (of the file name without its extension, case-insensitive) that mark height maps.
HEIGHT_HINTS = ("_height", "_disp", "_displacement", "_bump", "_h")
#: Default output name: ``{stem}`` is the input's name without extension; see ``TEMPLATE_FIELDS``.
DEFAULT_TEMPLATE = "{stem}_normal.png"
#: Fields a template may use: stem (``rock_height``), name (stem without its hint: ``rock``),
#: ext (input ending without the dot: ``png``).
TEMPLATE_FIELDS = ("stem", "name", "ext")
#: The manifest file and the journal folder, both in the output folder.
MANIFEST_NAME = ".surfmaps-batch.json"
JOURNAL_NAME = ".surfmaps-batch.journal"
_LOCK_NAME = ".surfmaps-batch.lock"
#: An input stamp (size, mtime) is trusted only if the file was last modified this long before it
#: was hashed; otherwise a same-size rewrite within the timestamp granularity could go unseen
#: (git's "racy clean" problem), so the content is hashed again.
_RACY_NS = 2_000_000_000
_MATERIAL_ENDINGS = (".toml",)

# Job statuses.
DONE, UP_TO_DATE, FAILED, CANCELLED = "done", "up-to-date", "failed", "cancelled"


# --------------------------------------------------------------------------------------------
# Planning


@dataclass(frozen=True)
class BatchOptions:
    """What a batch makes of each height map it finds.

    template / packed_template: output names relative to the input's mirrored sub-folder, with
    fields ``TEMPLATE_FIELDS`` (e.g. ``{stem}_normal.png``, ``{name}_packed.png``); the ending
    picks the format. packed_template None: no packed map. At least one of the two is needed.
    include / exclude: glob patterns matched (case-sensitively) against the path relative to the
    input folder, '/'-separated, and against the bare file name; empty include = everything.
    hints: name endings that mark height maps; None = every readable image is a height map.
    materials: also bake the height maps named by material TOMLs (needs
    ``surfmaps.materials.load_material``), with the material's scale, filter and bits.
    normal, bits, nonfinite: as for ``convert.height_to_maps``.
    """

    template: str | None = DEFAULT_TEMPLATE
    packed_template: str | None = None
    include: tuple[str, ...] = ()
    exclude: tuple[str, ...] = ()
    hints: tuple[str, ...] | None = HEIGHT_HINTS
    materials: bool = True
    normal: normals.NormalOptions = normals.NormalOptions()
    bits: int | str = 8
    nonfinite: str = "reject"

    def __post_init__(self):
        if self.template is None and self.packed_template is None:
            raise UsageError("nothing to write: give a normal and/or a packed output template")
        for template in (self.template, self.packed_template):
            if template is not None:
                _check_template(template, self.bits)
        if self.hints is not None and not self.hints:
            raise UsageError("hints is empty: give at least one name ending, or None for all images")


@dataclass(frozen=True)
class Job:
    """One height map to convert.

    input: absolute path. key: the input relative to the batch's input folder, '/'-separated
    (how reports and the manifest name it). normal_path / packed_path: absolute output paths (or
    None). material: the TOML the job came from, if any.
    """

    input: str
    key: str
    normal_path: str | None
    packed_path: str | None
    options: normals.NormalOptions
    bits: int | str
    nonfinite: str = "reject"
    material: str | None = None

    @property
    def outputs(self) -> tuple[str, ...]:
        """The output paths, normal first."""
        return tuple(path for path in (self.normal_path, self.packed_path) if path is not None)

    def params(self, output_root: str) -> dict:
        """Everything besides the input's content that decides the outputs' bytes."""
        return {
            "normal": dict(sorted(self.options.__dict__.items())),
            "bits": self.bits,
            "nonfinite": self.nonfinite,
            "outputs": [_relative(path, output_root) for path in self.outputs],
        }

    def as_dict(self) -> dict:
        """JSON-ready form."""
        return {"input": self.input, "key": self.key, "outputs": list(self.outputs),
                "options": dict(self.options.__dict__), "bits": self.bits,
                "nonfinite": self.nonfinite, "material": self.material}


@dataclass(frozen=True)
class Problem:
    """An input that could not become a job (a bad material TOML, an output claimed twice)."""

    path: str
    reason: str

    def as_dict(self) -> dict:
        """JSON-ready form."""
        return {"input": self.path, "reason": self.reason}


@dataclass
class Plan:
    """The jobs of one batch. root / output_root: absolute folders. ignored: files looked at
    that are not height maps (wrong ending, no hint, excluded)."""

    root: str
    output_root: str
    jobs: list[Job]
    problems: list[Problem] = field(default_factory=list)
    ignored: int = 0

    def as_dict(self) -> dict:
        """JSON-ready form."""
        return {"root": self.root, "output_root": self.output_root,
                "jobs": [job.as_dict() for job in self.jobs],
                "problems": [problem.as_dict() for problem in self.problems],
                "ignored": self.ignored}


def _check_template(template: str, bits) -> None:
    try:
        example = template.format(stem="rock_height", name="rock", ext="png")
    except (KeyError, IndexError, ValueError) as error:
        raise UsageError(
            f"output template {template!r}: bad field {error} (fields: {', '.join(TEMPLATE_FIELDS)})"
        ) from None
    if os.path.isabs(example) or ".." in Path(example).parts or example.endswith("/"):
        raise UsageError(f"output template {template!r} must name a file inside the output folder")
    if "{ext}" not in template:  # with {ext} the ending is checked per input, at planning
        problem = _format_problem(example, bits)
        if problem:
            raise UsageError(f"output template {template!r}: {problem}")


def _format_problem(output_name: str, bits) -> str | None:
    """Why ``bits`` cannot be written to a file of this name's ending, or None."""
    ext = Path(output_name).suffix.lower()
    if ext not in io.WRITE_FORMATS:
        return f"cannot write '{ext}' files (supported: {', '.join(io.WRITE_FORMATS)})"
    sample = {8: "uint8", 16: "uint16", "half": "half", "float": "float"}.get(bits)
    if sample not in io.WRITE_FORMATS[ext]:
        return (f"'{ext}' files take sample types {', '.join(io.WRITE_FORMATS[ext])}, "
                f"not bits={bits!r}")
    return None


def _relative(path: str, root: str) -> str:
    return Path(os.path.relpath(path, root)).as_posix()


def _matches(key: str, patterns) -> bool:
    name = key.rsplit("/", 1)[-1]
    return any(fnmatch.fnmatchcase(key, p) or fnmatch.fnmatchcase(name, p) for p in patterns)


#: What may follow a hint at the end of a name: a resolution such as _2k, -4K, _1024.
_RESOLUTION = r"(?:[_-]?\d+k?)?"


def height_hint(stem: str, hints=HEIGHT_HINTS) -> str | None:
    """The end of ``stem`` (a file name without extension) that marks it a height map, or None.

    A hint matches at the end of the name, case-insensitively, optionally followed by a
    resolution (``rock_height``, ``Rock_Height_2K``, ``rock_disp-4k``); the longest match wins
    and something must stand before it. ``{name}`` in templates is the stem without this ending.
    """
    alternatives = "|".join(re.escape(hint) for hint in sorted(hints, key=len, reverse=True))
    match = re.search(f"(?:{alternatives}){_RESOLUTION}$", stem, re.IGNORECASE)
    if match is None or match.start() == 0:
        return None
    return stem[match.start():]


def _outputs_for(relative_input: str, options: BatchOptions, hint: str | None,
                 output_root: str) -> tuple[str | None, str | None]:
    folder, filename = os.path.split(relative_input)
    stem, ext = os.path.splitext(filename)
    name = stem[: len(stem) - len(hint)] if hint else stem
    fields = {"stem": stem, "name": name, "ext": ext.lstrip(".")}

    def build(template):
        if template is None:
            return None
        return os.path.normpath(os.path.join(output_root, folder, template.format(**fields)))

    return build(options.template), build(options.packed_template)


def _walk(root: str, skip: str | None):
    """Files under root, sorted, '/'-separated relative paths; hidden entries and skip excluded."""
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if not d.startswith(".")
                         and os.path.join(folder, d) != skip)
        for filename in sorted(files):
            if not filename.startswith("."):
                yield _relative(os.path.join(folder, filename), root)


def plan(input_path: str | os.PathLike, output_root: str | os.PathLike,
         options: BatchOptions = BatchOptions(), *, only: tuple[str, ...] = ()) -> Plan:
    """Jobs for every height map under ``input_path`` (a folder, or one file); writes nothing.

    Outputs go to ``output_root`` with the input's sub-folders mirrored. Files are visited in
    sorted order; hidden files and folders (starting with '.') and, when it lies inside the
    input folder, the output folder are skipped, and so are files that are outputs of other jobs.
    only: relative paths (as in ``Job.key``) to plan by themselves, without walking the folder
    or looking at name hints (what ``emit_commands`` lines use).
    Raises UsageError for a missing input folder; inputs that cannot become jobs (bad material
    TOMLs, two inputs claiming one output, an output that would overwrite its input) are listed
    in ``Plan.problems``.
    """
    root = os.path.abspath(os.fspath(input_path))
    output_root = os.path.abspath(os.fspath(output_root))
    if not os.path.exists(root):
        raise UsageError(f"{root}: no such file or folder")
    if os.path.isfile(root):
        root, only = os.path.dirname(root), (os.path.basename(root),)
    skip = output_root if output_root != root else None

    candidates: list[tuple[str, str | None]] = []  # (key, hint)
    material_files: list[str] = []
    ignored = 0
    if only:
        keys, use_hints = [Path(key).as_posix() for key in only], False
        for key in keys:
            if os.path.isabs(key) or ".." in Path(key).parts:
                raise UsageError(f"{key}: only paths inside the input folder can be named")
    else:
        keys, use_hints = _walk(root, skip), True
    for key in keys:
        if use_hints and options.include and not _matches(key, options.include):
            ignored += 1
            continue
        if use_hints and options.exclude and _matches(key, options.exclude):
            ignored += 1
            continue
        ending = os.path.splitext(key)[1].lower()
        if use_hints and ending in _MATERIAL_ENDINGS and options.materials:
            material_files.append(key)
            continue
        if use_hints and ending not in io.READ_FORMATS:
            ignored += 1
            continue
        stem = os.path.splitext(key.rsplit("/", 1)[-1])[0]
        hint = height_hint(stem, options.hints or HEIGHT_HINTS)
        if use_hints and options.hints is not None and hint is None:
            ignored += 1
            continue
        candidates.append((key, hint))

    jobs: dict[str, Job] = {}  # input path -> job
    problems: list[Problem] = []
    for key, hint in candidates:
        normal_path, packed_path = _outputs_for(key, options, hint, output_root)
        jobs[os.path.join(root, key)] = Job(
            input=os.path.join(root, key), key=key, normal_path=normal_path,
            packed_path=packed_path, options=options.normal, bits=options.bits,
            nonfinite=options.nonfinite)
    for key in material_files:
        if not _plan_material(root, output_root, key, options, jobs, problems):
            ignored += 1

    # An output that is another job's input means an earlier run's output is being re-read.
    outputs_of = {path: job for job in jobs.values() for path in job.outputs}
    claimed: dict[str, Job] = {}
    planned = []
    for job in sorted(jobs.values(), key=lambda job: job.key):
        if job.input in outputs_of and outputs_of[job.input] is not job:
            ignored += 1
            continue
        clash = next((path for path in job.outputs if path in claimed), None)
        format_problem = next(filter(None, (_format_problem(path, job.bits)
                                            for path in job.outputs)), None)
        if job.input in job.outputs:
            problems.append(Problem(job.input, "the output template would overwrite the input"))
        elif format_problem:
            problems.append(Problem(job.input, f"output: {format_problem}"))
        elif clash is not None:
            problems.append(Problem(job.input, f"output {clash} is already planned for "
                                               f"{claimed[clash].input}"))
        else:
            claimed.update({path: job for path in job.outputs})
            planned.append(job)
    problems.sort(key=lambda problem: problem.path)
    return Plan(root=root, output_root=output_root, jobs=planned, problems=problems,
                ignored=ignored)


def _plan_material(root, output_root, key, options, jobs, problems) -> bool:
    """Add the job a material TOML asks for (its height map, its scale/filter/bits).

    Only TOMLs with a top-level ``height_map`` are materials to bake; others (scenes, which
    name material files, or unrelated TOMLs) are not used: returns False for them, and when
    material loading has not landed in this checkout.
    """
    import tomllib

    path = os.path.join(root, key)
    load_material = getattr(materials, "load_material", None)
    if load_material is None:  # materials TOML support has not landed in this checkout
        return False
    try:
        with open(path, "rb") as handle:
            if "height_map" not in tomllib.load(handle):
                return False
    except (OSError, tomllib.TOMLDecodeError) as error:
        problems.append(Problem(path, f"cannot read TOML: {_one_line(str(error))}"))
        return True
    try:
        material = load_material(path, resources.policy_for(path, root))  # root: the input folder
    except SurfmapsError as error:
        problems.append(Problem(path, error.reason if error.path else str(error)))
        return True
    except Exception as error:  # noqa: BLE001 - one bad TOML must not stop the batch
        problems.append(Problem(path, f"cannot load material: {type(error).__name__}: {error}"))
        return True
    if not getattr(material, "height_map", None):
        return False
    height = os.path.normpath(os.path.join(os.path.dirname(path), material.height_map))
    inside = os.path.commonpath([root, height]) == root
    height_key = _relative(height, root) if inside else \
        Path(os.path.dirname(key), os.path.basename(height)).as_posix()
    stem = os.path.splitext(os.path.basename(height))[0]
    hint = height_hint(stem, options.hints or HEIGHT_HINTS)
    try:
        normal_options = replace(options.normal, scale=float(material.scale),
                                 filter=getattr(material, "filter", options.normal.filter),
                                 edges=getattr(material, "edges", options.normal.edges))
        bits = getattr(material, "bits", options.bits)
        batch_options = replace(options, normal=normal_options, bits=bits)
    except SurfmapsError as error:
        problems.append(Problem(path, str(error)))
        return True
    normal_path, packed_path = _outputs_for(height_key, batch_options, hint, output_root)
    job = Job(input=height, key=height_key, normal_path=normal_path, packed_path=packed_path,
              options=normal_options, bits=bits, nonfinite=options.nonfinite, material=path)
    earlier = jobs.get(height)
    if earlier is not None and earlier.material is not None and \
            (earlier.options, earlier.bits) != (job.options, job.bits):
        problems.append(Problem(path, f"height map {height} is also baked by {earlier.material} "
                                      f"with other parameters"))
        return True
    jobs[height] = job
    return True


# --------------------------------------------------------------------------------------------
# Manifest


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
    def journal_dir(self) -> str:
        """The folder that workers append entries to."""
        return os.path.join(self.output_root, JOURNAL_NAME)

    @classmethod
    def load(cls, output_root: str | os.PathLike) -> Manifest:
        """Read the manifest and any journals (read-only). Unreadable parts count as empty."""
        output_root = os.path.abspath(os.fspath(output_root))
        entries = {}
        with contextlib.suppress(OSError, ValueError):
            with open(os.path.join(output_root, MANIFEST_NAME), encoding="utf-8") as handle:
                document = json.load(handle)
            if isinstance(document.get("entries"), dict):
                entries.update(document["entries"])
        journals = []
        folder = os.path.join(output_root, JOURNAL_NAME)
        with contextlib.suppress(OSError):
            journals = sorted(os.path.join(folder, name) for name in os.listdir(folder)
                              if name.endswith(".jsonl"))
        journal_entries = []
        for journal in journals:
            with contextlib.suppress(OSError):
                with open(journal, encoding="utf-8") as handle:
                    for line in handle:
                        with contextlib.suppress(ValueError):  # a torn last line
                            record = json.loads(line)
                            if isinstance(record, dict) and "output" in record:
                                journal_entries.append(record)
        for record in sorted(journal_entries, key=lambda record: record.get("hashed_at_ns", 0)):
            entries[record.pop("output")] = record
        return cls(output_root, entries, tuple(journals))

    def key_for(self, job: Job) -> str:
        """The entry key of a job: its first output, relative to the output folder."""
        return _relative(job.outputs[0], self.output_root)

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
            if sizes.get(_relative(path, self.output_root)) != size:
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
            temp = f"{self.path}.{os.getpid()}.tmp"
            with open(temp, "w", encoding="utf-8") as handle:
                json.dump(document, handle, indent=1, sort_keys=True)
                handle.write("\n")
            os.replace(temp, self.path)
            for journal in current._journals:
                with contextlib.suppress(OSError):
                    os.remove(journal)
            with contextlib.suppress(OSError):
                os.rmdir(self.journal_dir)


@contextlib.contextmanager
def _locked(path: str):
    import fcntl

    with open(path, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _journal(journal_dir: str, record: dict) -> None:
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


# --------------------------------------------------------------------------------------------
# Running one job (this is what runs on the workers)


@dataclass
class JobResult:
    """What happened to one job.

    status: "done" (converted), "up-to-date" (skipped, nothing written), "failed" (reason says
    why, starting with the file), "cancelled" (not run: fail-fast or interrupted).
    seconds: stage timings (hash, decode, compute, encode, total). bytes: size of the outputs.
    """

    input: str
    key: str
    status: str
    outputs: list[str] = field(default_factory=list)
    reason: str | None = None
    error: str | None = None
    width: int | None = None
    height: int | None = None
    bytes: int = 0
    seconds: dict = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    check: str | None = None

    def as_dict(self) -> dict:
        """JSON-ready form (one line of ``--json`` output)."""
        return {"type": "job", **{k: v for k, v in self.__dict__.items()}}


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
            _journal(os.path.join(output_root, JOURNAL_NAME), {
                "output": _relative(job.outputs[0], output_root), "input": job.key,
                "size": stat.st_size, "mtime_ns": stat.st_mtime_ns, "sha256": sha256,
                "hashed_at_ns": hashed_at_ns, "params": params, "version": __version__,
                "outputs": {_relative(path, output_root): os.path.getsize(path)
                            for path in job.outputs},
            })
    except SurfmapsError as error:
        result.reason = _one_line(str(error) if error.path else f"{job.input}: {error}")
        result.error = type(error).__name__
    except OSError as error:
        result.reason = _one_line(f"{job.input}: {error.strerror or error}")
        result.error = type(error).__name__
    except Exception as error:  # noqa: BLE001 - a decoder bug on one file must not stop a batch
        result.reason = _one_line(f"{job.input}: {type(error).__name__}: {error}")
        result.error = type(error).__name__
    result.seconds["total"] = time.perf_counter() - start
    return result


def _one_line(message: str) -> str:
    return " ".join(message.split())


def _init_worker(workers: int) -> None:
    """Process-pool worker initializer.

    Ctrl-C goes to the parent, which lets running jobs finish (so none is cut mid-write). With
    several workers each one filters on one thread: the processes already fill the cores.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if workers > 1:
        import cv2

        cv2.setNumThreads(1)


# --------------------------------------------------------------------------------------------
# Running a plan


@dataclass
class Summary:
    """The outcome of a batch: counts, failures with reasons, bytes, seconds.

    seconds: wall time of the run; stage_seconds: the jobs' summed hash/decode/compute/encode.
    interrupted: stopped by Ctrl-C; stopped: "fail-fast" when --fail-fast stopped it.
    """

    planned: int = 0
    done: int = 0
    up_to_date: int = 0
    failed: int = 0
    cancelled: int = 0
    failures: list[dict] = field(default_factory=list)
    bytes: int = 0
    seconds: float = 0.0
    stage_seconds: dict = field(default_factory=dict)
    interrupted: bool = False
    stopped: str | None = None

    @property
    def exit_code(self) -> int:
        """0 all good, 1 any job failed, 130 interrupted."""
        if self.interrupted:
            return 130
        return 1 if self.failed else 0

    def as_dict(self) -> dict:
        """JSON-ready form (the last line of ``--json`` output)."""
        return {"type": "summary", **self.__dict__, "exit_code": self.exit_code}


def default_workers(jobs: int = 0) -> int:
    """Worker count for ``-j``: 0 means every core this process may run on."""
    if jobs < 0:
        raise UsageError(f"jobs must be >= 0 (0 = all cores), not {jobs}")
    if jobs:
        return jobs
    if hasattr(os, "sched_getaffinity"):  # the cores of this container / taskset, not the host's
        return len(os.sched_getaffinity(0)) or 1
    return os.cpu_count() or 1


def executor_from_url(url: str):
    """An executor for ``--executor``: ``dask://HOST:PORT`` (or ``tcp://``) connects a
    dask.distributed Client and returns ``(client.get_executor(), client)``.

    Needs the optional extra ``surfmaps[distributed]``; the workers must reach the same paths.
    """
    scheme, _, rest = url.partition("://")
    if scheme not in ("dask", "tcp", "tls") or not rest:
        raise UsageError(f"executor {url!r}: expected dask://HOST:PORT")
    try:
        from dask.distributed import Client
    except ImportError:
        raise UsageError("executor dask://: dask.distributed is not installed "
                         "(pip install 'surfmaps[distributed]')") from None
    address = f"{'tcp' if scheme == 'dask' else scheme}://{rest}"
    try:
        client = Client(address, timeout=10)
    except (OSError, TimeoutError) as error:
        raise UsageError(f"executor {url}: cannot connect to the Dask scheduler: {error}") from None
    return client.get_executor(), client


def run(plan: Plan, *, executor: cf.Executor | None = None, jobs: int = 0,
        update: bool = False, fail_fast: bool = False, on_result=None,
        max_in_flight: int | None = None, compact: bool = True) -> Summary:
    """Run a plan; returns its Summary (plan problems count as failures).

    executor: any concurrent.futures.Executor whose workers can import surfmaps (it is not shut
    down here); None: a process pool of ``default_workers(jobs)`` processes, replaced if a worker
    dies (the jobs it held are retried one at a time; one that kills a worker again fails).
    update: skip jobs whose manifest entry says they are done (see ``Manifest.check``).
    fail_fast: stop submitting after the first failure. on_result: called in this process
    with each JobResult as it finishes (up-to-date skips included). Ctrl-C cancels what has not
    started, lets running jobs finish, and returns with ``interrupted`` set.
    compact: fold the journals into the manifest before and after (False for the many small
    ``--only`` runs of a render farm, which would otherwise each rewrite the whole manifest;
    their journal entries count all the same and the next full run folds them in).
    """
    started = time.perf_counter()
    summary = Summary(planned=len(plan.jobs) + len(plan.problems))
    results: list[JobResult] = []

    def finish(result: JobResult) -> None:
        results.append(result)
        if on_result is not None:
            on_result(result)

    for problem in plan.problems:
        finish(JobResult(input=problem.path, key=_relative(problem.path, plan.root),
                         status=FAILED, reason=_one_line(f"{problem.path}: {problem.reason}"),
                         error="PlanError"))

    manifest = Manifest.load(plan.output_root)
    os.makedirs(plan.output_root, exist_ok=True)
    if compact and manifest._journals:
        manifest.compact()  # fold in what an interrupted run finished
    _remove_stale_temporaries(plan.jobs)
    queue = deque()
    for job in plan.jobs:
        state, expected = manifest.check(job) if update else ("forced", None)
        if state == "current":
            finish(JobResult(input=job.input, key=job.key, status=UP_TO_DATE,
                             outputs=list(job.outputs), check=state))
        else:
            queue.append((job, expected if state == "verify" else None, state))

    own_pool = executor is None
    workers = default_workers(jobs) if own_pool else None
    window = max_in_flight or (2 * workers if own_pool else 256)
    pool = _new_pool(workers) if own_pool and queue else executor
    suspects: deque = deque()  # jobs that were in a pool when a worker died
    in_flight: dict = {}
    stop = fail_fast and any(r.status == FAILED for r in results)
    try:
        while (queue or suspects or in_flight) and not stop:
            if suspects:
                if not in_flight:
                    item = suspects.popleft()
                    in_flight[_submit(pool, item, plan.output_root)] = (item, True)
            else:
                while queue and len(in_flight) < window:
                    item = queue.popleft()
                    in_flight[_submit(pool, item, plan.output_root)] = (item, False)
            done, _ = cf.wait(in_flight, return_when=cf.FIRST_COMPLETED)
            broken = False
            for future in sorted(done, key=lambda f: in_flight[f][0][0].key):
                (job, expected, state), isolated = in_flight.pop(future)
                try:
                    result = future.result()
                except cf.BrokenExecutor:
                    broken = True
                    if own_pool and not isolated:
                        suspects.append((job, expected, state))
                        continue
                    result = JobResult(input=job.input, key=job.key, status=FAILED,
                                       error="WorkerDied", reason=f"{job.input}: the worker "
                                       "process died (killed, or out of memory) converting it")
                except cf.CancelledError:
                    result = JobResult(input=job.input, key=job.key, status=CANCELLED)
                except Exception as error:  # noqa: BLE001 - executor/transport failures
                    result = JobResult(input=job.input, key=job.key, status=FAILED,
                                       error=type(error).__name__,
                                       reason=_one_line(f"{job.input}: {type(error).__name__}: "
                                                        f"{error}"))
                result.check = state
                finish(result)
                if result.status == FAILED and fail_fast:
                    stop = True
            if broken and own_pool:
                # Every job still in the dead pool fails with it: collect them, start afresh.
                for future, (item, isolated) in list(in_flight.items()):
                    with contextlib.suppress(Exception):
                        finish(_checked(future.result(), item[2]))
                        continue
                    if isolated:
                        continue
                    suspects.append(item)
                in_flight.clear()
                pool.shutdown(wait=False, cancel_futures=True)
                pool = _new_pool(workers)
            elif broken:
                stop = True
                summary.stopped = "executor broken"
        if stop and fail_fast and summary.stopped is None:
            summary.stopped = "fail-fast"
    except KeyboardInterrupt:
        summary.interrupted = True
    finally:
        for future in in_flight:
            future.cancel()
        for future, (item, _) in in_flight.items():
            try:  # running jobs finish (workers ignore Ctrl-C); a second Ctrl-C gets out now
                finish(_checked(future.result(), item[2]))
            except (cf.CancelledError, Exception):
                finish(JobResult(input=item[0].input, key=item[0].key, status=CANCELLED))
        for job, _, _ in list(queue) + list(suspects):
            finish(JobResult(input=job.input, key=job.key, status=CANCELLED))
        if own_pool and pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)
        if compact:
            with contextlib.suppress(OSError):
                Manifest.load(plan.output_root).compact()

    for result in sorted(results, key=lambda result: result.key):
        if result.status == DONE:
            summary.done += 1
        elif result.status == UP_TO_DATE:
            summary.up_to_date += 1
        elif result.status == CANCELLED:
            summary.cancelled += 1
        else:
            summary.failed += 1
            summary.failures.append({"input": result.input, "reason": result.reason})
        summary.bytes += result.bytes
        for stage, seconds in result.seconds.items():
            summary.stage_seconds[stage] = summary.stage_seconds.get(stage, 0.0) + seconds
    summary.seconds = time.perf_counter() - started
    return summary


def _checked(result: JobResult, state: str) -> JobResult:
    result.check = state
    return result


def _submit(pool: cf.Executor, item, output_root: str):
    job, expected, _ = item
    return pool.submit(execute, job, output_root=output_root, expected_sha256=expected)


def _new_pool(workers: int) -> cf.ProcessPoolExecutor:
    return cf.ProcessPoolExecutor(max_workers=workers, initializer=_init_worker,
                                  initargs=(workers,))


def _remove_stale_temporaries(jobs) -> None:
    """Delete temporary files (``io.atomic_path``'s ``.STEM.*.tmpEXT``) that a killed run left."""
    by_folder: dict[str, list[tuple[str, str]]] = {}
    for job in jobs:
        for path in job.outputs:
            stem, ext = os.path.splitext(os.path.basename(path))
            by_folder.setdefault(os.path.dirname(path), []).append((f".{stem}.", f".tmp{ext}"))
    for folder, patterns in by_folder.items():
        try:
            names = [name for name in os.listdir(folder) if name.startswith(".")]
        except OSError:
            continue
        wanted = set(patterns)
        for name in names:
            for prefix, suffix in wanted:
                middle = name[len(prefix):len(name) - len(suffix)]
                # mkstemp's random part: 8 characters, no dot (so .a.v2.* is not .a.*'s)
                if name.startswith(prefix) and name.endswith(suffix) and len(middle) == 8 \
                        and "." not in middle:
                    with contextlib.suppress(OSError):
                        os.remove(os.path.join(folder, name))


# --------------------------------------------------------------------------------------------
# Commands for render farms


def emit_commands(plan: Plan, *, update: bool = False) -> list[str]:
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
            args += ["--template", _literal(_relative(job.normal_path, mirrored))]
        else:
            args += ["--no-normal"]
        if job.packed_path:
            args += ["--packed-template", _literal(_relative(job.packed_path, mirrored))]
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
