"""The records a batch passes around: a ``Job`` to run, a ``Problem`` that kept an input from
becoming one, the ``JobResult`` a worker sends back, and the job statuses.

Planning makes Jobs and Problems, workers turn Jobs into JobResults, the scheduler counts them.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from surfmaps.files import images
from surfmaps.maps import normals

# Job statuses.
DONE, UP_TO_DATE, FAILED, CANCELLED = "done", "up-to-date", "failed", "cancelled"


def relative(path: str, root: str) -> str:
    """``path`` relative to ``root``, '/'-separated (how keys and the manifest name files)."""
    return Path(os.path.relpath(path, root)).as_posix()


def one_line(message: str) -> str:
    """``message`` with every run of whitespace (newlines included) folded into one space."""
    return " ".join(message.split())


@dataclass(frozen=True)
class Job:
    """One height map to convert.

    input: absolute path. key: the input relative to the batch's input folder, '/'-separated
    (how reports and the manifest name it). normal_path / packed_path: absolute output paths (or
    None). material: the TOML the job came from, if any. root: the input folder with symbolic
    links resolved; the worker refuses an input that no longer resolves inside it (None: not
    checked; see ``surfmaps.batch.inputs``). invert: the input is a depth map (height =
    1 - value). png_level: the PNG compression level of PNG outputs.
    """

    input: str
    key: str
    normal_path: str | None
    packed_path: str | None
    options: normals.NormalOptions
    bits: int | str
    nonfinite: str = "reject"
    material: str | None = None
    root: str | None = None
    invert: bool = False
    png_level: int = images.PNG_DEFAULT_LEVEL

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
            "outputs": [relative(path, output_root) for path in self.outputs],
            "invert": self.invert,
            "png_level": self.png_level,
        }

    def as_dict(self) -> dict:
        """JSON-ready form."""
        return {"input": self.input, "key": self.key, "outputs": list(self.outputs),
                "options": dict(self.options.__dict__), "bits": self.bits,
                "nonfinite": self.nonfinite, "material": self.material, "invert": self.invert,
                "png_level": self.png_level}


@dataclass(frozen=True)
class Problem:
    """An input that could not become a job (a bad material TOML, an output claimed twice)."""

    path: str
    reason: str

    def as_dict(self) -> dict:
        """JSON-ready form."""
        return {"input": self.path, "reason": self.reason}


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
