"""The one resource policy: which files an input may make surfmaps read (issue 16.1).

Every file an input refers to — glTF buffer and image URIs, paths in materials and scenes,
batch entries — is resolved here, never by joining strings at the call site. A reference must
resolve, after percent-decoding, ``..`` and symlinks, to a **regular file inside the root**:

- the root is the folder given explicitly (``root=``), else the current working directory when
  the named input lies inside it, else the named input's own folder (``policy_for``);
- ``file:`` and every other URI scheme, absolute paths and ``..`` escapes that leave the root, and
  symlinks whose target leaves it are refused with one message, ``refers outside the root``,
  computed from the path text and ``realpath`` alone: the message is the same whether the target
  exists or not, so a hostile file cannot probe the disk;
- inside the root, a missing target is "not found" and a FIFO, device, socket or kernel
  pseudo-file (anything under /proc, /sys, /dev, or not S_ISREG) is "not a regular file". The
  type is checked with ``os.stat`` (which never opens, so a FIFO cannot block), and files are
  opened with ``O_NONBLOCK`` and checked again with ``fstat`` on the open descriptor, so a
  file swapped for a FIFO between the two checks cannot hang the reader either;
- ``allow_outside=True`` (trusted work) lifts the root check only: non-regular files are still
  refused, because reading one can hang or read without end.

``data:`` URIs are size-checked from their length before any base64 decoding
(``check_data_uri``), and every read is bounded (``read_bytes``).
"""

from __future__ import annotations

import base64
import binascii
import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote_to_bytes

from surfmaps.errors import ReferenceNotFoundError, ResourceError

#: The most bytes one referenced file or data: URI may hold (a glTF buffer is limited to
#: 2^32 − 1 bytes by the GLB container; 2 GiB is far above any real asset and below memory here).
MAX_RESOURCE_BYTES = 2 * 1024**3

#: Kernel pseudo-filesystems: their files claim S_ISREG (``/proc/self/environ``) but are not data.
_PSEUDO_ROOTS = ("/proc", "/sys", "/dev")
_SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.\-]*:")
_OUTSIDE = "refers outside the root (nothing outside the input folder is read)"


@dataclass(frozen=True)
class ResourcePolicy:
    """Where references may point. root: an absolute, symlink-resolved folder; allow_outside:
    True lifts the inside-the-root rule (regular files only still holds)."""

    root: Path
    allow_outside: bool = False

    def inside(self, path: str) -> bool:
        """Whether an absolute, normalised path lies in the root (the root itself included)."""
        root = str(self.root)
        return path == root or path.startswith(root.rstrip(os.sep) + os.sep)


def policy_for(named_input: str | os.PathLike, root: str | os.PathLike | None = None,
               allow_outside: bool = False) -> ResourcePolicy:
    """The policy for the references of one named input file.

    root: the folder given by the user, else the current working directory when ``named_input``
    lies inside it, else the folder of ``named_input``. The root is resolved (symlinks) once here.
    """
    if root is not None:
        return ResourcePolicy(Path(os.path.realpath(root)), allow_outside)
    cwd = os.path.realpath(os.getcwd())
    folder = os.path.dirname(os.path.realpath(named_input))
    policy = ResourcePolicy(Path(cwd), allow_outside)
    if policy.inside(folder):
        return policy
    return ResourcePolicy(Path(folder), allow_outside)


def _printable(uri: str, limit: int = 60) -> str:
    """The reference as the user wrote it, safe for one line: control characters escaped,
    cut to ``limit`` characters. It is the input's own text, never bytes of a target file."""
    text = uri.encode("unicode_escape").decode("ascii")
    return repr(text if len(text) <= limit else text[:limit] + "…")


def resolve(policy: ResourcePolicy, referring_file: str | os.PathLike, uri: str,
            *, what: str = "reference", is_uri: bool = True) -> Path:
    """The regular file a relative reference names, or ResourceError (one line, naming
    ``referring_file`` and ``what``, e.g. ``buffers[0].uri``).

    uri: with ``is_uri`` (glTF), a relative URI reference: percent-decoded, any scheme but
    ``data:`` refused. Without (paths in material, scene and batch files), a plain path, taken
    literally (``a%20b.png`` is that file), where only ``file:`` and ``scheme://`` forms are
    refused. Resolved against the folder of ``referring_file`` (symlinks resolved); absolute
    paths are checked like any other. Does not open the file.
    """
    where = f"{what} {_printable(uri)}"
    if not isinstance(uri, str) or not uri:
        raise ResourceError(f"{what}: empty or not a string", path=referring_file)
    if uri.startswith("data:"):
        raise ResourceError(f"{what}: a data: URI is not a file", path=referring_file)
    if (_SCHEME.match(uri) if is_uri else (uri.lower().startswith("file:") or "://" in uri)):
        raise ResourceError(f"{where}: URI schemes other than data: are not read "
                            "(file:, http: …); use a relative path", path=referring_file)
    try:
        decoded = unquote_to_bytes(uri).decode("utf-8") if is_uri else uri
    except UnicodeDecodeError:
        raise ResourceError(f"{where}: not valid UTF-8 after percent-decoding",
                            path=referring_file) from None
    if "\0" in decoded:
        raise ResourceError(f"{where}: holds a NUL character", path=referring_file)
    base = os.path.dirname(os.path.realpath(referring_file))
    lexical = os.path.normpath(os.path.join(base, decoded))  # an absolute decoded path wins
    real = os.path.realpath(lexical)
    if not policy.allow_outside and not (policy.inside(lexical) and policy.inside(real)):
        raise ResourceError(f"{where}: {_OUTSIDE}", path=referring_file)
    if any(real == p or real.startswith(p + os.sep) for p in _PSEUDO_ROOTS):
        raise ResourceError(f"{where}: not a regular file", path=referring_file)
    try:
        info = os.stat(real)
    except FileNotFoundError:
        raise ReferenceNotFoundError(f"{where}: not found", path=referring_file) from None
    except OSError as error:
        raise ResourceError(f"{where}: cannot be read ({error.strerror})",
                            path=referring_file) from None
    if not stat.S_ISREG(info.st_mode):
        raise ResourceError(f"{where}: not a regular file", path=referring_file)
    return Path(real)


def read_bytes(path: str | os.PathLike, *, limit: int = MAX_RESOURCE_BYTES,
               name: str | os.PathLike | None = None) -> bytes:
    """All bytes of a regular file, at most ``limit`` of them, without ever blocking on a FIFO.

    Opens with O_NONBLOCK and checks the open descriptor with fstat (S_ISREG, size ≤ limit)
    before reading. Use for the named input itself and for every path ``resolve`` returned.
    Raises ResourceError naming ``name`` (default ``path``).
    """
    label = os.fspath(name if name is not None else path)
    try:
        descriptor = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0)
                             | getattr(os, "O_NOCTTY", 0))
    except FileNotFoundError:
        raise ResourceError("file not found", path=label) from None
    except IsADirectoryError:
        raise ResourceError("not a regular file", path=label) from None
    except OSError as error:
        raise ResourceError(f"cannot be read ({error.strerror})", path=label) from None
    try:
        info = os.fstat(descriptor)
        if not stat.S_ISREG(info.st_mode):
            raise ResourceError("not a regular file", path=label)
        if info.st_size > limit:
            raise ResourceError(f"{info.st_size} bytes, more than the {limit} allowed", path=label)
        chunks, total = [], 0
        while True:
            chunk = os.read(descriptor, min(1 << 24, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > limit:
                raise ResourceError(f"more than the {limit} bytes allowed", path=label)
        return b"".join(chunks)
    finally:
        os.close(descriptor)


def check_data_uri(uri: str, *, limit: int = MAX_RESOURCE_BYTES,
                   referring_file: str | os.PathLike | None = None,
                   what: str = "data URI") -> tuple[str, bytes]:
    """Decode a ``data:[<mime>][;base64],<payload>`` URI: (mime type, bytes).

    The decoded size is computed from the payload length (3 bytes per 4 base64 characters)
    and checked against ``limit`` before anything is decoded. Invalid base64 is refused
    (``validate=True``), not skipped. Raises ResourceError naming ``referring_file``.
    """
    head, comma, payload = uri.partition(",")
    if not head.startswith("data:") or not comma:
        raise ResourceError(f"{what}: not a data: URI", path=referring_file)
    meta = head[5:].split(";")
    mime = meta[0] or "text/plain"
    is_base64 = "base64" in meta[1:]
    estimate = (len(payload) * 3) // 4 if is_base64 else len(payload)
    if estimate > limit:
        raise ResourceError(f"{what}: about {estimate} bytes, more than the {limit} allowed",
                            path=referring_file)
    try:
        data = base64.b64decode(payload, validate=True) if is_base64 else unquote_to_bytes(payload)
    except (binascii.Error, ValueError):
        raise ResourceError(f"{what}: invalid base64 payload", path=referring_file) from None
    return mime, data
