"""Atomic writes: a temporary file beside the target (its name within the file system's
limit, the mode a plain open() would give), renamed over the target only when complete, and
removed on any failure. Every file surfmaps writes goes through ``atomic_path`` (images through
``surfmaps.files.images``); it opens no image file itself.

Only a regular file (or a link to one, which the rename replaces as it replaces any name) or
nothing is ever replaced: a target that exists as a device, FIFO or socket is refused before a
temporary is made and again just before the rename (``check_replaceable``, which the other
writers that rename into place call too), so ``-o /dev/null`` run as root cannot replace the
system's.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile

from surfmaps.errors import ImageWriteError


def _current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: Longest file name most file systems take (NAME_MAX); temporary names are kept within it.
_NAME_MAX = 255
#: mkstemp's random part: 8 characters.
_RANDOM_CHARS = 8


def temporary_affixes(target: str | os.PathLike) -> tuple[str, str]:
    """(prefix, suffix) of the temporary names ``atomic_path`` makes for ``target``: the name is
    prefix + 8 random characters + suffix, in target's folder, ``.STEM.XXXXXXXX.tmpEXT``.

    The stem is shortened (from its end) when the whole name would pass the file system's name
    limit, so an output whose own name fits always gets a temporary that fits. A batch that
    sweeps up a killed run's leftovers matches exactly these.
    """
    name = os.path.basename(os.fspath(target))
    stem, ext = os.path.splitext(name)
    suffix = f".tmp{ext}"
    room = _NAME_MAX - len(suffix.encode()) - _RANDOM_CHARS - 2  # the two dots around the stem
    encoded = stem.encode()
    if len(encoded) > room:
        stem = encoded[:max(room, 0)].decode("utf-8", "ignore")
    return f".{stem}.", suffix


def check_replaceable(target: str | os.PathLike, error=ImageWriteError) -> None:
    """Raise ``error`` naming ``target`` when it exists and is neither a regular file nor a
    folder (whose own message is the caller's): a device, FIFO or socket, also behind a link.
    Nothing there, a regular file, a link to one or a dangling link may be replaced."""
    try:
        mode = os.stat(target).st_mode
    except (FileNotFoundError, NotADirectoryError):
        return
    except OSError as problem:
        raise error(f"cannot write: {problem.strerror or problem}", path=target) from None
    if not (stat.S_ISREG(mode) or stat.S_ISDIR(mode)):
        raise error("exists and is not a regular file (a device, FIFO or socket is never "
                    "replaced)", path=target)


@contextlib.contextmanager
def _temporary_beside(target: str):
    """A fresh temporary file path in target's folder (same ending), removed on exit unless it
    was renamed away. A target that is not a regular file is refused first."""
    check_replaceable(target)
    folder = os.path.dirname(os.path.abspath(target))
    if not os.path.isdir(folder):
        raise ImageWriteError("output folder does not exist", path=target)
    prefix, suffix = temporary_affixes(target)
    try:
        handle, temp = tempfile.mkstemp(prefix=prefix, suffix=suffix, dir=folder)
    except OSError as error:
        raise ImageWriteError(f"cannot write into its folder: {error.strerror or error}",
                              path=target) from None
    os.close(handle)
    try:
        # mkstemp makes the file 0600; give it the mode a plain open() would (0666 & ~umask).
        os.chmod(temp, 0o666 & ~_current_umask())
        yield temp
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.remove(temp)


def _replace(temp: str, target: str) -> None:
    check_replaceable(target)  # again: it may have been swapped while the file was computed
    try:
        os.replace(temp, target)
    except OSError as error:
        reason = "is a folder" if os.path.isdir(target) else (error.strerror or str(error))
        raise ImageWriteError(f"cannot write: {reason}", path=target) from None


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike):
    """Yield a temporary path beside ``target`` (same ending); rename it over ``target`` on success.

    On any exception the temporary file is removed and ``target`` is left untouched, so a reader
    never sees a half-written file. Temporary names follow ``temporary_affixes``.
    """
    target = os.fspath(target)
    with _temporary_beside(target) as temp:
        yield temp
        _replace(temp, target)


def check_output(path: str | os.PathLike) -> str:
    """Check, before any long computation, that ``path`` can be written: its folder exists and
    takes a new file (tried for real: a temporary file is made and removed), and path is not a
    folder. Returns the path; raises ImageWriteError naming it otherwise.
    """
    path = os.fspath(path)
    if os.path.isdir(path):
        raise ImageWriteError("is a folder, not a file name", path=path)
    with _temporary_beside(path):
        pass
    return path
