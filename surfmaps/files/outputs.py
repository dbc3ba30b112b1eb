"""What a job that writes an output folder needs (issue 16 items 4, 6, 7): the folder checked
for writability before any long computation (``check_output_folder``), several outputs written
all or none (``StagedFolder``), and JSON documents without bare NaN/Infinity (``finite_json``).

``StagedFolder`` writes every file into a hidden staging folder inside the output folder (the
same filesystem, so each move is an atomic ``rename``); ``commit`` then moves each file into
place, keeping what was there in the staging folder until all moves have succeeded. When one
fails, the files already moved are taken back out and what was there before is restored, so
the output folder holds either every new file or exactly what it held before. The staging
folder is removed either way.
"""

from __future__ import annotations

import contextlib
import math
import os
import shutil
import tempfile

from surfmaps.errors import OutputError
from surfmaps.files.atomic import check_replaceable


def check_output_folder(folder: str | os.PathLike) -> str:
    """``folder`` (absolute) when it is, or can be created as, a writable folder; else
    OutputError naming it. Creates nothing: for a folder that does not exist yet, its nearest
    existing ancestor must be a writable folder. Call before any long computation."""
    folder = os.path.abspath(os.fspath(folder))
    probe = folder
    while not os.path.lexists(probe):
        parent = os.path.dirname(probe)
        if parent == probe:
            break
        probe = parent
    if not os.path.isdir(probe):
        what = "output exists and is not a folder" if probe == folder else \
            f"{probe} is not a folder, so the output folder cannot be made"
        raise OutputError(what, path=folder)
    if not os.access(probe, os.W_OK | os.X_OK):
        what = "output folder is not writable" if probe == folder else \
            f"cannot create the output folder ({probe} is not writable)"
        raise OutputError(what, path=folder)
    return folder


@contextlib.contextmanager
def folder_for(path: str | os.PathLike):
    """Make the folder that will hold the output file ``path`` (and its missing parents), as a
    bake makes its output folder, for the body of the ``with``; when the body fails, the
    folders made here are removed again (those left empty). Yields the folder (absolute).
    OutputError naming it when it cannot be made (``check_output_folder``'s rules)."""
    folder = check_output_folder(os.path.dirname(os.path.abspath(os.fspath(path))))
    made, probe = [], folder
    while not os.path.lexists(probe):
        made.append(probe)  # innermost first
        probe = os.path.dirname(probe)
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as error:
        raise OutputError(f"cannot create the output folder ({error.strerror or error})",
                          path=folder) from None
    try:
        yield folder
    except BaseException:
        for made_folder in made:
            with _quiet():
                os.rmdir(made_folder)
        raise


def check_within(folder: str | os.PathLike, path: str | os.PathLike) -> None:
    """Refuse (OutputError naming ``folder``) to write ``path``, a path under the output folder
    ``folder``, when a folder on its way out is a link (or a dangling one) that leads out of
    ``folder``'s real path: what is written there must land inside the output folder. Folders
    not made yet count as inside (they will be made there); a link that stays inside is fine.
    Call before making the parent folders of ``path`` and before writing it."""
    folder = os.path.abspath(os.fspath(folder))
    real_root = os.path.realpath(folder)
    probe = os.path.dirname(os.path.abspath(os.fspath(path)))
    while probe != folder and not os.path.lexists(probe) and os.path.dirname(probe) != probe:
        probe = os.path.dirname(probe)
    real = os.path.realpath(probe)
    if probe == folder or real == real_root or real.startswith(real_root.rstrip(os.sep) + os.sep):
        return  # the output folder itself (made or not) or a folder that resolves inside it
    link, step = probe, probe
    while step != folder and os.path.dirname(step) != step:  # the outermost link on the way
        if os.path.islink(step):
            link = step
        step = os.path.dirname(step)
    where = os.path.relpath(link, folder)
    raise OutputError(f"{where if where != '.' else link} is a link that leads out of the "
                      f"output folder; nothing is written through it", path=folder)


class StagedFolder:
    """Stage a job's files under ``folder`` and move them into place all or none.

    ``path(relative)`` is where to write ``folder/relative`` while staging (its parent folders
    are made); ``final(staged)`` the final path of a staged one; ``commit()`` moves every staged
    file into place (restoring the previous files when a move fails, then raising OutputError);
    ``discard()`` drops the staging folder. Use as a context manager: leaving it by an
    exception discards; leaving it normally without ``commit`` discards too. An output folder
    that did not exist and ends up empty is removed again.
    """

    def __init__(self, folder: str | os.PathLike, prefix: str = ".surfmaps-"):
        self.folder = check_output_folder(folder)
        self._created = not os.path.isdir(self.folder)
        try:
            os.makedirs(self.folder, exist_ok=True)
            self.stage = tempfile.mkdtemp(prefix=prefix, suffix=".tmp", dir=self.folder)
        except OSError as error:
            raise OutputError(f"cannot write ({error.strerror or error})",
                              path=self.folder) from None
        self._done = False

    def path(self, relative: str) -> str:
        """The staging path of ``folder/relative`` (parent folders made)."""
        staged = os.path.join(self.stage, relative)
        os.makedirs(os.path.dirname(staged), exist_ok=True)
        return staged

    def final(self, staged: str) -> str:
        """The path in the output folder of a path under the staging folder."""
        return os.path.join(self.folder, os.path.relpath(staged, self.stage))

    def _staged_files(self) -> list[str]:
        found = []
        for top, _, names in os.walk(self.stage):
            found.extend(os.path.relpath(os.path.join(top, n), self.stage) for n in names)
        return sorted(found)

    def commit(self) -> list[str]:
        """Move every staged file into place; returns the final paths. All or none: on a
        failed move the moved files are removed, the previous ones restored, OutputError."""
        backup = os.path.join(self.stage, ".previous")
        relatives = self._staged_files()
        for relative in relatives:  # before anything moves: a link out refuses the whole commit
            try:
                check_within(self.folder, os.path.join(self.folder, relative))
            except OutputError:
                self.discard()
                raise
        moved, saved, made = [], [], []
        try:
            for relative in relatives:
                target = os.path.join(self.folder, relative)
                parent = os.path.dirname(target)
                missing = []
                while not os.path.isdir(parent):
                    missing.append(parent)
                    parent = os.path.dirname(parent)
                for folder in reversed(missing):
                    os.mkdir(folder)
                    made.append(folder)
                if os.path.lexists(target):
                    if os.path.isdir(target) and not os.path.islink(target):
                        raise OutputError(f"{relative} exists and is a folder", path=self.folder)
                    check_replaceable(target, OutputError)
                    keep = os.path.join(backup, relative)
                    os.makedirs(os.path.dirname(keep), exist_ok=True)
                    os.replace(target, keep)
                    saved.append((keep, target))
                os.replace(os.path.join(self.stage, relative), target)
                moved.append(target)
        except (OSError, OutputError) as error:
            for target in reversed(moved):
                with _quiet():
                    os.remove(target)
            for keep, target in reversed(saved):
                with _quiet():
                    os.replace(keep, target)
            for folder in reversed(made):
                with _quiet():
                    os.rmdir(folder)
            self.discard()
            if isinstance(error, OutputError):
                raise
            raise OutputError(f"cannot write ({error.strerror or error}); what was there "
                              f"before is kept", path=self.folder) from None
        self._done = True
        self.discard()
        return [os.path.join(self.folder, r) for r in relatives]

    def discard(self) -> None:
        """Remove the staging folder (and the output folder when this made it and it is
        empty)."""
        shutil.rmtree(self.stage, ignore_errors=True)
        if self._created and not self._done:
            with _quiet():
                os.rmdir(self.folder)

    def __enter__(self) -> StagedFolder:
        return self

    def __exit__(self, kind, value, traceback) -> None:
        if not self._done:
            self.discard()


class _quiet:
    """Suppress OSError (best-effort clean-up)."""

    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        return kind is not None and issubclass(kind, OSError)


def finite_json(value):
    """``value`` (plain JSON data: dicts, lists, numbers, strings) with every NaN/±Infinity
    float replaced by None, flagged in the dict that held it: its key ``nonfinite_fields``
    maps each replaced key (``key``, or ``key[i]`` for an element of a list value) to
    ``"NaN"``, ``"Infinity"`` or ``"-Infinity"``. The result always passes
    ``json.dumps(..., allow_nan=False)`` (RFC 8259 has no NaN)."""
    if isinstance(value, dict):
        out, flags = {}, {}
        for key, item in value.items():
            if isinstance(item, float) and not math.isfinite(item):
                out[key], flags[str(key)] = None, _name(item)
            elif isinstance(item, list):
                cleaned = []
                for i, element in enumerate(item):
                    if isinstance(element, float) and not math.isfinite(element):
                        cleaned.append(None)
                        flags[f"{key}[{i}]"] = _name(element)
                    else:
                        cleaned.append(finite_json(element))
                out[key] = cleaned
            else:
                out[key] = finite_json(item)
        if flags:
            out["nonfinite_fields"] = {**out.get("nonfinite_fields", {}), **flags} \
                if isinstance(out.get("nonfinite_fields"), dict) else flags
        return out
    if isinstance(value, (list, tuple)):
        return [None if isinstance(v, float) and not math.isfinite(v) else finite_json(v)
                for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _name(number: float) -> str:
    return "NaN" if math.isnan(number) else ("Infinity" if number > 0 else "-Infinity")
