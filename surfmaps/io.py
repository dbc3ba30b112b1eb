"""Image file I/O: the only module that touches image files (OpenImageIO).

Every map surfmaps reads or writes is linear data (conventions.md): nothing is sRGB-converted and
alpha is never premultiplied. OpenImageIO needs ``oiio:UnassociatedAlpha = 1`` on BOTH the write
spec and the read config for that, and ``oiio:ColorSpace = "Raw"`` on write so PNGs carry no
sRGB/gAMA chunks (peers.md: without them packed RGBA loses up to 61,100 of 65,535 codes).

Reading returns float32 in [0, 1] for integer files (code / (2^bits - 1)); float files are kept as
they are. Writing quantises with ``round(value * (2^bits - 1))``. All writes are atomic: a temporary
file in the target folder, renamed over the target only when it is complete.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from surfmaps import _png
from surfmaps.errors import (
    ImageFormatError,
    ImageReadError,
    ImageWriteError,
    NonFiniteError,
    UsageError,
)

#: File endings we write, and the sample types each accepts.
WRITE_FORMATS = {
    ".png": ("uint8", "uint16"),
    ".tif": ("uint8", "uint16", "half", "float"),
    ".tiff": ("uint8", "uint16", "half", "float"),
    ".exr": ("half", "float"),
}
#: File endings we read (anything OpenImageIO decodes works; these are the tested ones).
READ_FORMATS = (".png", ".tif", ".tiff", ".exr", ".tga", ".jpg", ".jpeg")

_NONFINITE_POLICIES = ("reject", "clean")

#: PNG compression levels: 0 stores, 1-3 deflate with ISA-L (fast), 4-9 with zlib (smallest,
#: slow); see surfmaps/_png.py. The default is fast and no larger than OpenImageIO's default PNG.
PNG_LEVELS = tuple(_png.LEVELS)
PNG_DEFAULT_LEVEL = _png.DEFAULT_LEVEL


@dataclass(frozen=True)
class Image:
    """Pixels of one image file.

    pixels: (H, W, C) float32, C in 1..4, channel-last, row 0 = the file's top row.
    sample_type: the file's stored type: "uint8", "uint16", "uint32", "half" or "float".
    bits: bits per sample as stored (8, 16, 32; 16 for half).
    path: where it was read from.
    """

    pixels: np.ndarray
    sample_type: str
    bits: int
    path: str

    @property
    def height(self) -> int:
        return self.pixels.shape[0]

    @property
    def width(self) -> int:
        return self.pixels.shape[1]

    @property
    def channels(self) -> int:
        return self.pixels.shape[2]

    @property
    def is_float(self) -> bool:
        return self.sample_type in ("half", "float")


def _oiio():
    import OpenImageIO as oiio  # imported lazily: `import surfmaps` stays light

    return oiio


_BASETYPE_NAMES = {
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


def read_image(path: str | os.PathLike, *, nonfinite: str = "reject") -> Image:
    """Read an image file into float32 (H, W, C).

    Integer files map to [0, 1] by code / (2^bits - 1); half/float files keep their values.
    nonfinite: "reject" raises NonFiniteError naming the count and the first bad texel (row, col);
    "clean" replaces NaN by 0 and +/-Inf by the largest/smallest finite value of the image.
    Raises ImageReadError (missing, unreadable, corrupt, truncated), ImageFormatError (zero size,
    more than 4 channels). Every message starts with the file's path.
    """
    if nonfinite not in _NONFINITE_POLICIES:
        raise UsageError(f"nonfinite must be one of {_NONFINITE_POLICIES}, not {nonfinite!r}")
    oiio = _oiio()
    path = os.fspath(path)
    if not os.path.exists(path):
        raise ImageReadError("no such file", path=path)
    if os.path.isdir(path):
        raise ImageReadError("is a folder, not an image file", path=path)
    if not os.access(path, os.R_OK):
        raise ImageReadError("permission denied", path=path)
    if os.path.getsize(path) == 0:
        raise ImageReadError("empty file (0 bytes)", path=path)
    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)
    image_input = oiio.ImageInput.open(path, config)
    if image_input is None:
        raise ImageReadError(f"cannot decode: {_first_line(oiio.geterror())}", path=path)
    try:
        spec = image_input.spec()
        width, height, channels = spec.width, spec.height, spec.nchannels
        if width <= 0 or height <= 0:
            raise ImageFormatError(f"zero-size image ({width}x{height})", path=path)
        if not 1 <= channels <= 4:
            raise ImageFormatError(
                f"unsupported channel count {channels} (1 to 4 accepted)", path=path
            )
        sample_type, bits = _BASETYPE_NAMES.get(str(spec.format.basetype).split(".")[-1], (None, 0))
        if sample_type is None:
            raise ImageFormatError(f"unsupported sample type {spec.format}", path=path)
        with _quiet_native_stderr():
            native = image_input.read_image(0, 0, 0, channels, oiio.UNKNOWN)
        # A truncated JPEG still returns pixels (libjpeg pads the rest with grey and warns):
        # OIIO then flags the error on the input, so the flag counts as much as a None.
        if native is None or image_input.has_error:
            raise ImageReadError(
                f"corrupt or truncated: {_first_line(image_input.geterror())}", path=path
            )
    finally:
        image_input.close()
    native = np.asarray(native)
    if native.ndim == 2:
        native = native[:, :, None]
    pixels = _to_float32(native)
    if sample_type in ("half", "float"):
        pixels = _check_finite(pixels, path, nonfinite)
    return Image(pixels=pixels, sample_type=sample_type, bits=bits, path=path)


_STDERR_LOCK = threading.Lock()


@contextlib.contextmanager
def _quiet_native_stderr():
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


def _first_line(message: str) -> str:
    lines = [line.strip() for line in (message or "").splitlines() if line.strip()]
    return lines[0] if lines else "unknown reason"


def _to_float32(native: np.ndarray) -> np.ndarray:
    if native.dtype == np.uint8:
        return native.astype(np.float32) * np.float32(1.0 / 255.0)
    if native.dtype == np.uint16:
        return native.astype(np.float32) * np.float32(1.0 / 65535.0)
    if native.dtype == np.uint32:
        return (native.astype(np.float64) / 4294967295.0).astype(np.float32)
    return native.astype(np.float32, copy=False)


def _check_finite(pixels: np.ndarray, path: str, policy: str) -> np.ndarray:
    finite = np.isfinite(pixels)
    if finite.all():
        return pixels
    bad = ~finite
    count = int(bad.sum())
    if policy == "reject":
        row, col, channel = (int(i) for i in np.argwhere(bad)[0])
        raise NonFiniteError(
            f"{count} non-finite sample(s) (NaN/Inf); first at row {row}, column {col}, "
            f"channel {channel}; use the clean option to replace them",
            path=path,
        )
    cleaned = pixels.copy()
    finite_values = pixels[finite]
    high = float(finite_values.max()) if finite_values.size else 0.0
    low = float(finite_values.min()) if finite_values.size else 0.0
    cleaned[np.isnan(pixels)] = 0.0
    cleaned[np.isposinf(pixels)] = high
    cleaned[np.isneginf(pixels)] = low
    return cleaned


def read_image_bytes(data: bytes, *, suffix: str, name: str,
                     nonfinite: str = "reject") -> Image:
    """Decode an image held in memory (e.g. embedded in a .glb) like ``read_image``.

    suffix: the format's file ending (".png"); name: what error messages call it (the asset and
    the image's name). The bytes go through a temporary file, removed again.
    """
    handle, temp = tempfile.mkstemp(suffix=suffix)
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        image = read_image(temp, nonfinite=nonfinite)
    except (ImageReadError, ImageFormatError, NonFiniteError) as error:
        raise type(error)(error.reason, path=name) from None
    finally:
        os.remove(temp)
    return Image(pixels=image.pixels, sample_type=image.sample_type, bits=image.bits, path=name)


def to_height(image: Image) -> np.ndarray:
    """The height channel of an image, (H, W) float32.

    One channel (or gray + alpha): that channel. RGB/RGBA: red when R = G = B (a gray map saved
    as colour), otherwise the Rec. 709 luminance of RGB.
    """
    pixels = image.pixels
    if pixels.shape[2] <= 2:
        return np.ascontiguousarray(pixels[:, :, 0])
    rgb = pixels[:, :, :3]
    if np.array_equal(rgb[:, :, 0], rgb[:, :, 1]) and np.array_equal(rgb[:, :, 0], rgb[:, :, 2]):
        return np.ascontiguousarray(rgb[:, :, 0])
    weights = np.array([0.2126, 0.7152, 0.0722], dtype=np.float32)
    return np.ascontiguousarray(rgb @ weights)


def read_height(path: str | os.PathLike, *, nonfinite: str = "reject") -> tuple[np.ndarray, Image]:
    """Read a height map: returns ((H, W) float32 heights, the Image it came from)."""
    image = read_image(path, nonfinite=nonfinite)
    return to_height(image), image


def quantize(values: np.ndarray, bits: int) -> np.ndarray:
    """Encode [0, 1] floats as unsigned integers: round(value * (2^bits - 1)), clipped.

    Returns uint8 for bits=8, uint16 for bits=16 (conventions.md, Encodings).
    """
    if bits not in (8, 16):
        raise UsageError(f"bits must be 8 or 16, not {bits}")
    top = (1 << bits) - 1
    dtype = np.uint8 if bits == 8 else np.uint16
    scaled = np.multiply(values, np.float32(top), dtype=np.float32)
    np.clip(scaled, 0.0, float(top), out=scaled)
    return np.rint(scaled, out=scaled).astype(dtype)


def _sample_type_for(path: str, bits: int | str) -> str:
    ext = Path(path).suffix.lower()
    if ext not in WRITE_FORMATS:
        raise UsageError(
            f"{path}: cannot write '{ext}' files (supported: {', '.join(WRITE_FORMATS)})"
        )
    sample_type = {8: "uint8", 16: "uint16", 32: "float", "half": "half", "float": "float"}.get(bits)
    if sample_type is None or sample_type not in WRITE_FORMATS[ext]:
        allowed = ", ".join(WRITE_FORMATS[ext])
        raise UsageError(f"{path}: '{ext}' files take sample types {allowed}, not {bits!r}")
    return sample_type


def _current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike):
    """Yield a temporary path beside ``target`` (same ending); rename it over ``target`` on success.

    On any exception the temporary file is removed and ``target`` is left untouched, so a reader
    never sees a half-written file.
    """
    target = os.fspath(target)
    folder = os.path.dirname(os.path.abspath(target))
    if not os.path.isdir(folder):
        raise ImageWriteError("output folder does not exist", path=target)
    stem, ext = os.path.splitext(os.path.basename(target))
    handle, temp = tempfile.mkstemp(prefix=f".{stem}.", suffix=f".tmp{ext}", dir=folder)
    os.close(handle)
    try:
        # mkstemp makes the file 0600; give it the mode a plain open() would (0666 & ~umask).
        os.chmod(temp, 0o666 & ~_current_umask())
        yield temp
        os.replace(temp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.remove(temp)
        raise


def write_image(
    path: str | os.PathLike,
    pixels: np.ndarray,
    *,
    bits: int | str = 8,
    png_compression: int = PNG_DEFAULT_LEVEL,
) -> str:
    """Write (H, W) or (H, W, C) pixels atomically; returns the path written.

    pixels: float arrays in [0, 1] are quantised for 8/16-bit output (see ``quantize``); uint8 /
    uint16 arrays of the matching depth are written as they are. bits: 8 or 16 (PNG, TIFF),
    "half" or "float" (EXR, TIFF). Linear data: no colour-space conversion, unassociated alpha.
    PNG goes through a band-parallel encoder (standard PNG, see surfmaps/_png.py) at level
    ``png_compression`` (one of PNG_LEVELS: 0 stored, 1-3 ISA-L deflate, 4-9 zlib; higher is
    smaller and slower); other formats through OpenImageIO.
    """
    path = os.fspath(path)
    if png_compression not in PNG_LEVELS:
        raise UsageError(f"PNG compression level must be 0 to 9, not {png_compression!r}")
    sample_type = _sample_type_for(path, bits)
    array = np.asarray(pixels)
    if array.ndim == 2:
        array = array[:, :, None]  # OIIO misreads 2-D arrays (peers.md): add the channel axis
    if array.ndim != 3 or not 1 <= array.shape[2] <= 4 or 0 in array.shape:
        raise ImageFormatError(f"cannot write an array of shape {np.shape(pixels)}", path=path)
    data = _encode_samples(array, sample_type)
    ext = Path(path).suffix.lower()
    try:
        with atomic_path(path) as temp:
            if ext == ".png":
                _png.write_png(temp, data, level=png_compression)
            else:
                _write_with_oiio(temp, data, sample_type)
    except (OSError, RuntimeError) as error:
        raise ImageWriteError(str(error), path=path) from error
    return path


def _encode_samples(array: np.ndarray, sample_type: str) -> np.ndarray:
    if sample_type == "uint8":
        return array if array.dtype == np.uint8 else quantize(array, 8)
    if sample_type == "uint16":
        return array if array.dtype == np.uint16 else quantize(array, 16)
    if sample_type == "half":
        return array.astype(np.float16)
    return array.astype(np.float32)


def _write_with_oiio(path: str, data: np.ndarray, sample_type: str) -> None:
    oiio = _oiio()
    height, width, channels = data.shape
    type_desc = {"uint8": oiio.UINT8, "uint16": oiio.UINT16, "half": oiio.HALF,
                 "float": oiio.FLOAT}[sample_type]
    spec = oiio.ImageSpec(width, height, channels, type_desc)
    spec.attribute("oiio:UnassociatedAlpha", 1)
    spec.attribute("oiio:ColorSpace", "Raw")
    if path.lower().endswith(".exr"):
        spec.attribute("compression", "zip")
    output = oiio.ImageOutput.create(path)
    if output is None:
        raise ImageWriteError(_first_line(oiio.geterror()), path=path)
    if not output.open(path, spec):
        raise ImageWriteError(_first_line(output.geterror()), path=path)
    ok = output.write_image(np.ascontiguousarray(data))
    output.close()
    if not ok:
        raise ImageWriteError(_first_line(output.geterror()), path=path)
