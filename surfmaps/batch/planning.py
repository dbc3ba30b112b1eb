"""Planning a batch: which files under the input folder are height maps, and where their
outputs go. ``plan(input, output, options)`` returns a ``BatchPlan`` and writes nothing.
"""

from __future__ import annotations

import fnmatch
import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path

from surfmaps.batch.inputs import open_regular, real_root, refusal
from surfmaps.batch.jobs import Job, Problem, one_line, relative
from surfmaps.errors import InputError, MissingInputError, SurfmapsError, UsageError
from surfmaps.files import formats, images, resources
from surfmaps.maps import normals
from surfmaps.material import records as materials
from surfmaps.material import toml_table
from surfmaps.material.records import AUTO_BITS
from surfmaps.material.surface import resolve_material_bits

#: Name endings (of the file name without its extension, case-insensitive) that mark height maps.
HEIGHT_HINTS = ("_height", "_disp", "_displacement", "_bump", "_h", "_depth")
#: Name endings that mark a depth map (white = deep, as bevy's ``*_depth`` maps): converted as
#: height = 1 - value without being asked. (``_disp`` stays a height: most sets' displacement
#: maps are white = high; give ``invert`` for those that are not.)
DEPTH_HINTS = ("_depth",)
#: Default output name: ``{stem}`` is the input's name without extension; see ``TEMPLATE_FIELDS``.
DEFAULT_TEMPLATE = "{stem}_normal.png"
#: Fields a template may use: stem (``rock_height``), name (stem without its hint: ``rock``),
#: ext (input ending without the dot: ``png``).
TEMPLATE_FIELDS = ("stem", "name", "ext")
_MATERIAL_ENDINGS = (".toml",)


@dataclass(frozen=True)
class BatchOptions:
    """What a batch makes of each height map it finds.

    template / packed_template: output names relative to the input's mirrored sub-folder, with
    fields ``TEMPLATE_FIELDS`` (e.g. ``{stem}_normal.png``, ``{name}_packed.png``); the ending
    picks the format. packed_template None: no packed map. At least one of the two is needed.
    include / exclude: glob patterns matched (case-sensitively) against the path relative to the
    input folder, '/'-separated, and against the bare file name; empty include = everything.
    hints: name endings that mark height maps; None = every readable image is a height map.
    materials: also bake the height maps named by material TOMLs (read with
    ``surfmaps.material.records.load_material``), with the material's scale, filter and bits.
    normal, bits, nonfinite, invert: as for ``convert.height_to_maps``; invert makes every
    height map a depth map (a ``DEPTH_HINTS`` name is one anyway). png_level: the PNG
    compression level of PNG outputs (images.PNG_LEVELS).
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
    invert: bool = False
    png_level: int = images.PNG_DEFAULT_LEVEL

    def __post_init__(self):
        if self.template is None and self.packed_template is None:
            raise UsageError("nothing to write: give a normal and/or a packed output template")
        for template in (self.template, self.packed_template):
            if template is not None:
                _check_template(template, self.bits)
        if self.hints is not None and not self.hints:
            raise UsageError("hints is empty: give at least one name ending, or None for all images")


@dataclass
class BatchPlan:
    """The jobs of one batch (what ``plan`` returns): ``jobs`` to run and ``problems`` (inputs
    that could not become jobs). root / output_root: absolute folders. ignored: files looked at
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
    if ext not in formats.WRITE_FORMATS:
        return f"cannot write '{ext}' files (supported: {', '.join(formats.WRITE_FORMATS)})"
    sample = {8: "uint8", 16: "uint16", "half": "half", "float": "float"}.get(bits)
    if sample not in formats.WRITE_FORMATS[ext]:
        return (f"'{ext}' files take sample types {', '.join(formats.WRITE_FORMATS[ext])}, "
                f"not bits={bits!r}")
    return None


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


def is_depth_hint(hint: str | None) -> bool:
    """Whether a matched name ending (``height_hint``) marks a depth map (DEPTH_HINTS)."""
    return hint is not None and re.match(
        f"(?:{'|'.join(re.escape(h) for h in DEPTH_HINTS)}){_RESOLUTION}$", hint,
        re.IGNORECASE) is not None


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
                yield relative(os.path.join(folder, filename), root)


def plan(input_path: str | os.PathLike, output_root: str | os.PathLike,
         options: BatchOptions = BatchOptions(), *, only: tuple[str, ...] = ()) -> BatchPlan:
    """Jobs for every height map under ``input_path`` (a folder, or one file); writes nothing.

    Outputs go to ``output_root`` with the input's sub-folders mirrored. Files are visited in
    sorted order; hidden files and folders (starting with '.') and, when it lies inside the
    input folder, the output folder are skipped, and so are files that are outputs of other jobs.
    only: relative paths (as in ``Job.key``) to plan by themselves, without walking the folder
    or looking at name hints (what ``emit_commands`` lines use).
    Raises UsageError for a missing input folder; inputs that cannot become jobs (bad material
    TOMLs, two inputs claiming one output, an output that would overwrite its input, entries
    refused by ``inputs.refusal``: resolving outside the input folder, not regular files) are
    listed in ``BatchPlan.problems``.
    """
    root = os.path.abspath(os.fspath(input_path))
    output_root = os.path.abspath(os.fspath(output_root))
    if not os.path.exists(root):
        raise MissingInputError("no such file or folder", path=root)
    if os.path.isfile(root):
        root, only = os.path.dirname(root), (os.path.basename(root),)
    skip = output_root if output_root != root else None
    resolved_root = real_root(root)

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
        if use_hints and ending not in formats.READ_FORMATS:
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
        path = os.path.join(root, key)
        reason = refusal(path, resolved_root)
        if reason is not None:
            problems.append(Problem(path, reason))
            continue
        normal_path, packed_path = _outputs_for(key, options, hint, output_root)
        jobs[path] = Job(input=path, key=key, normal_path=normal_path, packed_path=packed_path,
                         options=options.normal, bits=options.bits,
                         nonfinite=options.nonfinite, root=resolved_root,
                         invert=options.invert or is_depth_hint(hint),
                         png_level=options.png_level)
    for key in material_files:
        if not _plan_material(root, resolved_root, output_root, key, options, jobs, problems):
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
    return BatchPlan(root=root, output_root=output_root, jobs=planned, problems=problems,
                     ignored=ignored)


def _plan_material(root, resolved_root, output_root, key, options, jobs, problems) -> bool:
    """Add the job a material TOML asks for (its height map, its scale/filter/bits).

    Only TOMLs with a top-level ``height_map`` are materials to bake; others (scenes, which
    name material files, or unrelated TOMLs) are not used: returns False for them. The TOML and
    its height map are entries like any other (``inputs.refusal``); a TOML that cannot be read
    (not UTF-8, invalid, refused) is a problem of that TOML only.
    """
    path = os.path.join(root, key)
    try:
        handle = open_regular(path, resolved_root)
        with os.fdopen(handle, "rb") as stream:
            if "height_map" not in toml_table.parse_toml(stream.read(), path):
                return False
    except InputError as error:  # refused, not UTF-8, invalid TOML, nested too deeply
        problems.append(Problem(path, error.reason))
        return True
    except OSError as error:
        problems.append(Problem(path, f"cannot read TOML: {one_line(str(error))}"))
        return True
    try:
        material = materials.load_material(path, resources.policy_for(path, resolved_root))
    except SurfmapsError as error:
        problems.append(Problem(path, error.reason if error.path else str(error)))
        return True
    except Exception as error:  # noqa: BLE001 - one bad TOML must not stop the batch
        problems.append(Problem(path, f"cannot load material: {type(error).__name__}: {error}"))
        return True
    if not getattr(material, "height_map", None):
        return False
    height = os.path.normpath(os.path.join(os.path.dirname(path), material.height_map))
    reason = refusal(height, resolved_root)
    if reason is not None:
        problems.append(Problem(path, f"height_map {height}: {reason}"))
        return True
    inside = os.path.commonpath([root, height]) == root
    height_key = relative(height, root) if inside else \
        relative(os.path.realpath(height), resolved_root)
    stem = os.path.splitext(os.path.basename(height))[0]
    hint = height_hint(stem, options.hints or HEIGHT_HINTS)
    try:
        normal_options = replace(options.normal, scale=float(material.scale),
                                 filter=getattr(material, "filter", options.normal.filter),
                                 edges=getattr(material, "edges", options.normal.edges))
        if getattr(material, "bits", None) == AUTO_BITS:
            material, _ = resolve_material_bits(material)
        bits = getattr(material, "bits", options.bits)
        batch_options = replace(options, normal=normal_options, bits=bits)
    except SurfmapsError as error:
        problems.append(Problem(path, str(error)))
        return True
    normal_path, packed_path = _outputs_for(height_key, batch_options, hint, output_root)
    job = Job(input=height, key=height_key, normal_path=normal_path, packed_path=packed_path,
              options=normal_options, bits=bits, nonfinite=options.nonfinite, material=path,
              root=resolved_root, invert=bool(getattr(material, "invert", False)),
              png_level=options.png_level)
    earlier = jobs.get(height)
    if earlier is not None and earlier.material is not None and \
            (earlier.options, earlier.bits) != (job.options, job.bits):
        problems.append(Problem(path, f"height map {height} is also baked by {earlier.material} "
                                      f"with other parameters"))
        return True
    jobs[height] = job
    return True


