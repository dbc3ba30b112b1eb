"""Hostile-input rules for batch entries (docs/batch.md, "Untrusted input folders").

A batch may bake a folder that users uploaded. Every entry (a height map, a material TOML, the
height map a material names) must resolve, after ``..`` and symbolic links, to a path inside the
input folder, and must be a regular file: a FIFO would block the reader forever, a device could
be anything. ``refusal`` says why an entry is refused without opening it (planning uses it);
``open_regular`` re-checks and opens it without blocking (the workers use it right before they
read, in case the folder changed since planning).
"""

from __future__ import annotations

import os
import stat

from surfmaps.errors import InputError

_KINDS = ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
          (stat.S_ISSOCK, "a socket"))


def real_root(root: str) -> str:
    """The input folder with every symbolic link resolved (what entries must resolve inside)."""
    return os.path.realpath(root)


def _kind(mode: int) -> str:
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def refusal(path: str, resolved_root: str) -> str | None:
    """Why the entry at ``path`` is refused, or None; never opens it.

    resolved_root: ``real_root(input folder)``. Refused: an entry whose real path (``..`` and
    symbolic links resolved) lies outside resolved_root, and one that is not a regular file
    (folder, FIFO, device, socket). An entry that cannot be examined (missing, a symbolic-link
    loop, a folder nobody may enter) is not refused here: reading it reports the OS error.
    """
    resolved = os.path.realpath(path)
    if os.path.commonpath([resolved_root, resolved]) != resolved_root:
        return "resolves outside the input folder (a symbolic link or '..'): refused"
    try:
        mode = os.stat(resolved).st_mode
    except OSError:
        return None
    if not stat.S_ISREG(mode):
        return f"not a regular file ({_kind(mode)}): refused"
    return None


def open_regular(path: str, resolved_root: str | None) -> int:
    """Open an entry for reading after checking it as ``refusal`` does; returns the descriptor.

    resolved_root None: only the regular-file rule (no containment check). The file is opened
    with O_NONBLOCK (a FIFO swapped in after the check cannot block) and checked again with
    fstat on the open descriptor. Raises InputError (refused) or OSError (cannot be read).
    """
    if resolved_root is not None:
        reason = refusal(path, resolved_root)
    else:
        mode = os.stat(path).st_mode
        reason = None if stat.S_ISREG(mode) else f"not a regular file ({_kind(mode)}): refused"
    if reason is not None:
        raise InputError(reason, path=path)
    handle = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    mode = os.fstat(handle).st_mode
    if not stat.S_ISREG(mode):
        os.close(handle)
        raise InputError(f"not a regular file ({_kind(mode)}): refused", path=path)
    return handle
