"""Writing a ``gltf_document.GltfDocument`` back to .glb or .gltf (+ .bin), all or none.

All input buffers are merged into one output buffer (a GLB holds one binary chunk), each input
buffer starting on a 4-byte boundary so every accessor keeps its alignment; buffer-view offsets
move with them and nothing else changes. Data added by ``accessors.add_accessor`` follows.
Image bytes are never re-encoded: a .glb embeds external images as buffer views (MIME type from
the image or sniffed from its magic bytes); a .gltf keeps external images where they are when
it is written beside its input, and copies them beside itself otherwise.
"""

from __future__ import annotations

import contextlib
import json
import os
import struct
import tempfile
from pathlib import Path
from urllib.parse import quote, unquote

from surfmaps.errors import MeshError, UsageError
from surfmaps.files import formats, resources
from surfmaps.files.atomic import check_replaceable
from surfmaps.files.outputs import check_within, folder_for
from surfmaps.gltf.accessors import GltfDocument

_GLB_MAGIC, _JSON_CHUNK, _BIN_CHUNK = 0x46546C67, 0x4E4F534A, 0x004E4942




def save(doc: GltfDocument, path: str | os.PathLike) -> list[str]:
    """Write the document to ``path`` (.glb or .gltf + ``<stem>.bin``); returns the files written.

    .glb: one binary chunk holding every buffer and every external image (embedded with its
    MIME type, bytes unchanged). .gltf: the buffers in one .bin beside it; external images are
    kept where they are when the output sits in the input's folder, else copied beside the
    output (same relative path when it has no ``..``, else the file name). The output's folder
    is made when it does not exist (``outputs.folder_for``: removed again if the save fails).
    All or none: every file goes to a temporary name first and is renamed into place only when
    all are written.
    """
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".glb", ".gltf"):
        raise UsageError(f"unsupported output format '{ext or path}' (expected .glb or .gltf)",
                         path=path)
    with folder_for(path) as folder:
        return _save(doc, path, ext, folder)


def _save(doc: GltfDocument, path: str, ext: str, folder: str) -> list[str]:
    document = json.loads(json.dumps(doc.json))  # the saved copy; doc itself is not changed
    merged = bytearray()
    starts = []
    for data in doc.buffers:
        merged.extend(b"\0" * (-len(merged) % 4))
        starts.append(len(merged))
        merged.extend(data)
    input_length = sum(map(len, doc.buffers))
    for index, view in enumerate(document.get("bufferViews") or []):
        if index in doc._appended_views:  # offsets counted from the unpadded input length
            view["byteOffset"] = view["byteOffset"] - input_length + _padded(len(merged))
        else:
            view["byteOffset"] = view.get("byteOffset", 0) + starts[view["buffer"]]
        view["buffer"] = 0
        if view["byteOffset"] == 0:
            del view["byteOffset"]
    if doc.appended:
        merged.extend(b"\0" * (-len(merged) % 4))
        merged.extend(doc.appended)
    files: dict[str, bytes | Path] = {}  # final path -> bytes or a file to copy
    kept: set[str] = set()  # images left where they are (the output beside the input)
    copies: list[tuple[int, str, Path]] = []  # (image index, relative name, source file)
    images = document.get("images") or []
    for index, source in doc.image_files.items():
        if ext == ".glb":
            data = resources.read_bytes(source, name=doc.path)
            mime = images[index].get("mimeType") or _sniff_mime(data)
            if mime is None:
                raise MeshError(f"images[{index}]: unknown image type, cannot embed it in a GLB "
                                "(write .gltf instead)", path=doc.path)
            merged.extend(b"\0" * (-len(merged) % 4))
            document.setdefault("bufferViews", []).append(
                {"buffer": 0, "byteOffset": len(merged), "byteLength": len(data)})
            merged.extend(data)
            images[index].pop("uri")
            images[index].update(bufferView=len(document["bufferViews"]) - 1, mimeType=mime)
        else:
            relative = _relative_target(unquote(images[index]["uri"]))
            target = os.path.normpath(os.path.join(folder, relative))
            if os.path.realpath(target) == str(source):
                kept.add(target)  # the output sits beside the input: the reference still holds
            else:
                copies.append((index, relative, source))
    buffers = document.get("buffers") or []
    if merged:
        first = {k: v for k, v in (buffers[0] if buffers else {}).items() if k not in ("uri", "byteLength")}
        first["byteLength"] = len(merged)
        document["buffers"] = [first]
    else:
        document.pop("buffers", None)
    # Every written URI names its own file: the document, its .bin, the images kept in place
    # and the copied ones never share a name (an image called <stem>.bin is renamed, not lost).
    taken = {os.path.abspath(path), *kept}
    if ext == ".gltf" and merged:
        bin_name = _unused(os.path.splitext(os.path.basename(path))[0] + ".bin", folder, taken,
                           "buffer")
        taken.add(os.path.normpath(os.path.join(folder, bin_name)))
        document["buffers"][0]["uri"] = quote(bin_name)
        files[os.path.join(folder, bin_name)] = bytes(merged)
    for index, relative, source in copies:
        relative = _unused(relative, folder, taken, str(index))
        target = os.path.normpath(os.path.join(folder, relative))
        taken.add(target)
        files[target] = source
        images[index]["uri"] = quote(relative.replace(os.sep, "/"))
    if ext == ".glb":
        files[os.path.abspath(path)] = _glb_bytes(document, bytes(merged))
    else:
        files[os.path.abspath(path)] = (json.dumps(document, indent=2, ensure_ascii=False) + "\n").encode()
    _write_all(files, doc.path, folder)
    return list(files)


def _unused(relative: str, folder: str, taken: set[str], tag: str) -> str:
    """``relative``, or ``STEM_TAG.EXT`` (then ``STEM_TAG_2.EXT`` …) when its path in ``folder``
    is already ``taken`` by another written or kept file."""
    stem, suffix = os.path.splitext(relative)
    candidate, count = relative, 1
    while os.path.normpath(os.path.join(folder, candidate)) in taken:
        candidate = f"{stem}_{tag}{suffix}" if count == 1 else f"{stem}_{tag}_{count}{suffix}"
        count += 1
    return candidate


def _padded(length: int) -> int:
    return length + (-length % 4)


def _relative_target(decoded: str) -> str:
    parts = decoded.replace("\\", "/").split("/")
    if decoded.startswith("/") or ".." in parts or not all(parts):
        return os.path.basename(decoded.replace("\\", "/")) or "image"
    return os.path.join(*parts)


def _sniff_mime(data: bytes) -> str | None:
    texture_format = formats.of_bytes(data)
    return texture_format.mime_type if texture_format else None


def _glb_bytes(document: dict, binary: bytes) -> bytes:
    text = json.dumps(document, separators=(",", ":"), ensure_ascii=False).encode()
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), _JSON_CHUNK) + text
    if binary:
        binary += b"\0" * (-len(binary) % 4)
        chunks += struct.pack("<II", len(binary), _BIN_CHUNK) + binary
    return struct.pack("<III", _GLB_MAGIC, 2, 12 + len(chunks)) + chunks


def _write_all(files: dict[str, bytes | Path], source_name: str, folder: str) -> None:
    """Write every file to a temporary name in its folder, then rename them all in order (the
    document, inserted last, is renamed last). Every file lands inside ``folder`` (the
    document's): a sub-folder that is a link out of it is refused before anything is written.
    On failure no temporary file and no newly created output is left behind."""
    for target in files:
        check_within(folder, target)
    temps: list[tuple[str, str]] = []
    placed: list[str] = []
    try:
        for target, content in files.items():
            check_replaceable(target)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            handle, temp = tempfile.mkstemp(prefix=f".{os.path.basename(target)}.", suffix=".tmp",
                                            dir=os.path.dirname(target))
            temps.append((temp, target))
            with os.fdopen(handle, "wb") as stream:
                stream.write(content if isinstance(content, bytes)
                             else resources.read_bytes(content, name=source_name))
            os.chmod(temp, 0o666 & ~_umask())
        for temp, target in temps:  # the document (inserted last) is renamed last
            check_replaceable(target)
            existed = os.path.exists(target)
            os.replace(temp, target)
            if not existed:
                placed.append(target)
    except BaseException:
        for temp, _ in temps:
            with contextlib.suppress(FileNotFoundError):
                os.remove(temp)
        for target in placed:
            with contextlib.suppress(FileNotFoundError):
                os.remove(target)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
