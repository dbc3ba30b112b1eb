"""The texture-format table: every image format surfmaps reads or writes, one row each.

A row says what a format is called, the file suffixes it goes by (the first is the one written),
its MIME type (what a glTF ``image.mimeType`` says), the bytes every file of it starts with, the
sample types it is written with, and its encoder: the function that writes an encoded array to a
file. Files are read with OpenImageIO (``decoder``), which also reads formats this table has no
row for. Everything else about formats (which suffixes a batch accepts, what MIME type a baked
texture gets, what an embedded image is) is derived from the table, so a new format is one row
plus its encoder (ARCHITECTURE.md, "Adding a texture format").
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from surfmaps.files import ktx2, oiio, png


@dataclass(frozen=True)
class TextureFormat:
    """One image format.

    name: its short name ("png"); suffixes: lower-case file endings, the written one first;
    mime_type: its media type; signatures: how its files begin, alternatives of (offset, bytes)
    pairs that must all match; sample_types: the sample types it is written with ("uint8", "uint16", "half",
    "float"), () when surfmaps only reads it (or copies its bytes); encode: ``encode(path,
    data, sample_type, png_level, srgb)`` writes (H, W, C) samples of ``sample_type`` into
    ``path``, marked as sRGB-encoded when ``srgb`` (pictures; maps are linear) (None when not
    written); decoder: the library that reads its pixels (None: surfmaps keeps
    and copies such files but reads no pixels from them).
    """

    name: str
    suffixes: tuple[str, ...]
    mime_type: str
    signatures: tuple[tuple[tuple[int, bytes], ...], ...]
    sample_types: tuple[str, ...] = ()
    encode: Callable[[str, np.ndarray, str, int, bool], None] | None = None
    encode_chain: Callable[[list, str], bytes] | None = None
    decoder: str | None = "OpenImageIO"
    #: What a person calls a file of it ("a PNG image"), for messages.
    description: str = ""

    def matches(self, data: bytes) -> bool:
        """Whether ``data`` (a file's first bytes) begins as a file of this format does."""
        return any(all(data[at:at + len(part)] == part for at, part in alternative)
                   for alternative in self.signatures)

    @property
    def suffix(self) -> str:
        """The suffix surfmaps writes files of this format with."""
        return self.suffixes[0]


def _encode_png(path: str, data: np.ndarray, _sample_type: str, level: int,
                srgb: bool) -> None:
    png.write_png(path, data, level=level, srgb=srgb)


def _encode_oiio(path: str, data: np.ndarray, sample_type: str, _level: int,
                 srgb: bool) -> None:
    with oiio.quiet_native_stderr():
        oiio.write(path, data, sample_type, srgb)


def _encode_ktx2_chain(levels: list, what: str) -> bytes:
    return ktx2.encode_levels_bytes(levels, what=what, name=what)


def _starts(magic: bytes) -> tuple[tuple[int, bytes], ...]:
    return ((0, magic),)


#: Every format, by name. JPEG is read (heights, base colours) and copied byte for byte into
#: bakes, never re-encoded; TGA is read only (it has no signature); WebP images of a user's glTF
#: are kept as they are. KTX2 holds a whole mip chain (UASTC, surfmaps.files.ktx2): it is
#: written from a chain (``surfmaps mips``, ``bake --texture-format ktx2``), never from one
#: image, and read by the transcoder, not OpenImageIO.
TEXTURE_FORMATS = {f.name: f for f in (
    TextureFormat("png", (".png",), "image/png", (_starts(png.SIGNATURE),),
                  ("uint8", "uint16"), _encode_png, description="a PNG image"),
    TextureFormat("tiff", (".tif", ".tiff"), "image/tiff",
                  (_starts(b"II*\x00"), _starts(b"MM\x00*")),
                  ("uint8", "uint16", "half", "float"), _encode_oiio, description="a TIFF image"),
    TextureFormat("exr", (".exr",), "image/x-exr", (_starts(b"v/1\x01"),), ("half", "float"),
                  _encode_oiio,
                  description="an OpenEXR image"),
    TextureFormat("jpeg", (".jpg", ".jpeg"), "image/jpeg", (_starts(b"\xff\xd8\xff"),),
                  description="a JPEG image"),
    TextureFormat("tga", (".tga",), "image/x-tga", (), description="a TGA image"),
    TextureFormat("ktx2", (".ktx2",), "image/ktx2", (_starts(b"\xabKTX 20\xbb"),),
                  ("uint8",), encode_chain=_encode_ktx2_chain, decoder=None,
                  description="a KTX2 texture"),
    TextureFormat("webp", (".webp",), "image/webp", (((0, b"RIFF"), (8, b"WEBP")),),
                  decoder=None, description="a WebP image"),
)}

#: The format surfmaps writes textures in.
PNG = TEXTURE_FORMATS["png"]

#: How many leading bytes decide every signature.
_SIGNATURE_BYTES = max(at + len(part) for f in TEXTURE_FORMATS.values()
                       for alternative in f.signatures for at, part in alternative)
_BY_SUFFIX = {suffix: f for f in TEXTURE_FORMATS.values() for suffix in f.suffixes}

#: File endings we write, and the sample types each accepts.
WRITE_FORMATS = {suffix: f.sample_types for suffix, f in _BY_SUFFIX.items() if f.encode}
#: File endings we read pixels from (anything OpenImageIO decodes works; these are the tested
#: ones).
READ_FORMATS = tuple(suffix for suffix, f in _BY_SUFFIX.items() if f.decoder)


def for_path(path: str | os.PathLike) -> TextureFormat | None:
    """The format a file name's suffix names (case-insensitive), None for any other suffix."""
    return _BY_SUFFIX.get(Path(path).suffix.lower())


def of_bytes(data: bytes) -> TextureFormat | None:
    """The format whose signature ``data`` starts with, None when none matches."""
    return next((f for f in TEXTURE_FORMATS.values() if f.matches(data)), None)


def of_file(path: str | os.PathLike) -> TextureFormat | None:
    """The format of the file at ``path`` by its first bytes (whatever its name); None when
    it matches no signature or cannot be read (the decoder then reports why)."""
    try:
        with open(path, "rb") as handle:
            return of_bytes(handle.read(_SIGNATURE_BYTES))
    except OSError:
        return None
