"""OpenImageIO, the decoder of every image format we read and the encoder of those we write
with it (TIFF, EXR): opening a file for reading with the file checks first, writing an encoded
array, and keeping what C decoders print to fd 2 out of the user's terminal.

Linear data (docs/conventions.md): ``oiio:UnassociatedAlpha = 1`` on both the write spec and
the read config keeps alpha unpremultiplied, and ``oiio:ColorSpace = "Raw"`` on write keeps
sRGB/gAMA chunks out (docs/peers.md: without them packed RGBA loses up to 61,100 of 65,535
codes). Only surfmaps.files.images and the format table call this module.
"""

from __future__ import annotations

import contextlib
import os
import threading

import numpy as np

from surfmaps.errors import ImageReadError


def module():
    """The OpenImageIO module, imported on first use (``import surfmaps`` stays light)."""
    import OpenImageIO as oiio

    return oiio


#: OIIO base type name -> (our sample type, bits per sample as stored).
BASETYPE_NAMES = {
    "UINT8": ("uint8", 8),
    "UCHAR": ("uint8", 8),
    "UINT16": ("uint16", 16),
    "USHORT": ("uint16", 16),
    "UINT32": ("uint32", 32),
    "UINT": ("uint32", 32),
    "HALF": ("half", 16),
    "FLOAT": ("float", 32),
    "DOUBLE": ("float", 64),
}


_STDERR_LOCK = threading.Lock()


@contextlib.contextmanager
def quiet_native_stderr():
    """Silence what C decoders print straight to fd 2 (libpng: "libpng error: ..."), so a bad
    file gives exactly one line: ours. OIIO reports the same reason through geterror()."""
    with _STDERR_LOCK:
        try:
            saved = os.dup(2)
        except OSError:
            yield
            return
        try:
            with open(os.devnull, "wb") as devnull:
                os.dup2(devnull.fileno(), 2)
                yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def first_line(message: str) -> str:
    """The first non-blank line of an OIIO error message (one line per error for the user)."""
    lines = [line.strip() for line in (message or "").splitlines() if line.strip()]
    return lines[0] if lines else "unknown reason"


def open_input(path: str):
    """An open OIIO ImageInput for ``path`` (after the file checks); ImageReadError otherwise."""
    oiio = module()
    if not os.path.exists(path):
        raise ImageReadError("no such file", path=path)
    if os.path.isdir(path):
        raise ImageReadError("is a folder, not an image file", path=path)
    if not os.path.isfile(path):
        raise ImageReadError("not a regular file", path=path)
    if not os.access(path, os.R_OK):
        raise ImageReadError("permission denied", path=path)
    try:
        with open(path, "rb") as stream:  # os.access says yes to root on any file: really try
            first = stream.read(1)
    except OSError as error:
        raise ImageReadError(f"cannot open: {error.strerror or error}", path=path) from None
    if not first:
        raise ImageReadError("empty file (0 bytes)", path=path)
    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)
    with quiet_native_stderr():
        image_input = oiio.ImageInput.open(path, config)
    if image_input is None:
        raise ImageReadError(f"cannot decode: {first_line(oiio.geterror())}", path=path)
    return image_input


def write(path: str, data: np.ndarray, sample_type: str, srgb: bool = False) -> None:
    """Encode (H, W, C) ``data`` of ``sample_type`` ("uint8", "uint16", "half", "float") into
    ``path`` in the format its suffix names (EXR: zip compression), its colour space "sRGB"
    when ``srgb`` (a picture for people), else "Raw" (data). RuntimeError with OIIO's one-line
    reason when it fails."""
    oiio = module()
    height, width, channels = data.shape
    type_desc = {"uint8": oiio.UINT8, "uint16": oiio.UINT16, "half": oiio.HALF,
                 "float": oiio.FLOAT}[sample_type]
    spec = oiio.ImageSpec(width, height, channels, type_desc)
    spec.attribute("oiio:UnassociatedAlpha", 1)
    spec.attribute("oiio:ColorSpace", "sRGB" if srgb else "Raw")
    if path.lower().endswith(".exr"):
        spec.attribute("compression", "zip")
    output = oiio.ImageOutput.create(path)
    if output is None:
        raise RuntimeError(first_line(oiio.geterror()))
    if not output.open(path, spec):
        raise RuntimeError(first_line(output.geterror()))
    ok = output.write_image(np.ascontiguousarray(data))
    ok = output.close() and ok
    if not ok:
        raise RuntimeError(first_line(output.geterror()))
