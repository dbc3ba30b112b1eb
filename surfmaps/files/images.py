"""Image file I/O: the functions every image read or write of surfmaps goes through.

Every map surfmaps reads or writes is linear data (docs/conventions.md): nothing is sRGB-converted
and alpha is never premultiplied (surfmaps.files.oiio says how OpenImageIO is told so).

Reading returns float32 in [0, 1] for integer files (code / (2^bits - 1)); float files are kept as
they are. Writing quantises with ``round(value * (2^bits - 1))``. All writes are atomic: a temporary
file in the target folder, renamed over the target only when it is complete.

What a format is (suffixes, sample types, encoder) is the table in surfmaps.files.formats; the
encoders write into the temporary file this module hands them, and surfmaps.files.atomic makes,
renames and removes that temporary.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from surfmaps.errors import (
    ImageFormatError,
    ImageReadError,
    ImageWriteError,
    NonFiniteError,
    UsageError,
)
from surfmaps.files import formats, oiio, png
from surfmaps.files.atomic import (
    _replace,
    _temporary_beside,
    atomic_path,
)
from surfmaps.files.formats import WRITE_FORMATS
from surfmaps.files.limits import DEFAULT_MAX_PIXELS, check_pixel_limit

_NONFINITE_POLICIES = ("reject", "clean", "keep")

#: PNG compression levels: 0 stores, 1-3 deflate with ISA-L (fast), 4-9 with zlib (smallest,
#: slow); see surfmaps/files/png.py. The default is fast and no larger than OpenImageIO's default PNG.
PNG_LEVELS = tuple(png.LEVELS)
PNG_DEFAULT_LEVEL = png.DEFAULT_LEVEL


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




@dataclass(frozen=True)
class ImageHeader:
    """What an image file's header declares, read without decoding a pixel.

    width, height, channels as stored; sample_type and bits as in ``Image``; path as given.
    """

    width: int
    height: int
    channels: int
    sample_type: str
    bits: int
    path: str

    @property
    def pixels(self) -> int:
        return self.width * self.height


def _header_of(image_input, path: str, max_pixels: int | None) -> ImageHeader:
    spec = image_input.spec()
    width, height, channels = spec.width, spec.height, spec.nchannels
    if width <= 0 or height <= 0:
        raise ImageFormatError(f"zero-size image ({width}x{height})", path=path)
    check_pixel_limit(width, height, max_pixels=max_pixels, path=path)
    if not 1 <= channels <= 4:
        raise ImageFormatError(
            f"unsupported channel count {channels} (1 to 4 accepted)", path=path
        )
    sample_type, bits = oiio.BASETYPE_NAMES.get(str(spec.format.basetype).split(".")[-1], (None, 0))
    if sample_type is None:
        raise ImageFormatError(f"unsupported sample type {spec.format}", path=path)
    return ImageHeader(width, height, channels, sample_type, bits, path)


def read_header(path: str | os.PathLike, *,
                max_pixels: int | None = DEFAULT_MAX_PIXELS) -> ImageHeader:
    """Size, channels and sample type of an image file, from its header alone (no decode).

    Raises what ``read_image`` raises before decoding: ImageReadError (missing, folder,
    unreadable, empty, undecodable), ImageFormatError (zero size, channels), ImageTooLargeError
    (over max_pixels).
    """
    path = os.fspath(path)
    image_input = oiio.open_input(path)
    try:
        return _header_of(image_input, path, max_pixels)
    finally:
        image_input.close()


def read_header_bytes(data: bytes, *, suffix: str, name: str,
                      max_pixels: int | None = DEFAULT_MAX_PIXELS) -> ImageHeader:
    """``read_header`` for an image held in memory (a glTF ``data:`` URI, a .glb buffer view).

    suffix: the format's file ending (".png", ".jpg"); name: what error messages call it. Only
    the header is parsed, so a decompression bomb costs its compressed size and nothing more.
    """
    handle, temp = tempfile.mkstemp(suffix=suffix)
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        header = read_header(temp, max_pixels=max_pixels)
    except (ImageReadError, ImageFormatError) as error:
        raise type(error)(error.reason, path=name) from None
    finally:
        os.remove(temp)
    return ImageHeader(header.width, header.height, header.channels, header.sample_type,
                       header.bits, name)


def read_image(path: str | os.PathLike, *, nonfinite: str = "reject",
               max_pixels: int | None = DEFAULT_MAX_PIXELS) -> Image:
    """Read an image file into float32 (H, W, C).

    Integer files map to [0, 1] by code / (2^bits - 1); half/float files keep their values.
    nonfinite: "reject" raises NonFiniteError naming the count and the first bad texel (row, col);
    "clean" replaces NaN by 0 and +/-Inf by the largest/smallest finite value of the image;
    "keep" returns them as they are (for describing a file, never for computing with it).
    max_pixels: the pixel limit, checked from the header before any pixel is decoded (None: no
    limit). Raises ImageReadError (missing, a folder, unreadable, corrupt, truncated, not enough
    memory), ImageFormatError (zero size, more than 4 channels), ImageTooLargeError (over the
    limit). Every message starts with the file's path.
    """
    if nonfinite not in _NONFINITE_POLICIES:
        raise UsageError(f"nonfinite must be one of {_NONFINITE_POLICIES}, not {nonfinite!r}")
    path = os.fspath(path)
    image_input = oiio.open_input(path)
    try:
        header = _header_of(image_input, path, max_pixels)
        sample_type, bits, channels = header.sample_type, header.bits, header.channels
        try:
            with oiio.quiet_native_stderr():
                native = image_input.read_image(0, 0, 0, channels, oiio.module().UNKNOWN)
        except MemoryError:
            raise ImageReadError(
                f"not enough memory to decode {header.width}x{header.height}x{channels}",
                path=path) from None
        # A truncated JPEG still returns pixels (libjpeg pads the rest with grey and warns):
        # OIIO then flags the error on the input, so the flag counts as much as a None.
        if native is None or image_input.has_error:
            raise ImageReadError(
                f"corrupt or truncated: {oiio.first_line(image_input.geterror())}", path=path
            )
    finally:
        image_input.close()
    native = np.asarray(native)
    if native.ndim == 2:
        native = native[:, :, None]
    pixels = _to_float32(native)
    if sample_type in ("half", "float") and nonfinite != "keep":
        pixels = _check_finite(pixels, path, nonfinite)
    return Image(pixels=pixels, sample_type=sample_type, bits=bits, path=path)


class ImageRows:
    """An image file opened to be read in row bands, top to bottom (a context manager).

    ``header`` is checked as ``read_image`` checks it (pixel limit included) when it opens;
    ``read(start, stop, channels)`` returns rows start..stop-1 of the first ``channels``
    channels as (rows, W, channels) float32, converted exactly as ``read_image`` converts
    them, so the bands of a file put together equal ``read_image(path).pixels``. Raises what
    read_image raises; a corrupt or truncated file raises ImageReadError at the band that
    fails. For pipelines that work on the rows a decoder has finished while it goes on
    (OpenImageIO releases the GIL while it decodes).
    """

    def __init__(self, path: str | os.PathLike, *, max_pixels: int | None = DEFAULT_MAX_PIXELS):
        self.path = os.fspath(path)
        self._input = oiio.open_input(self.path)
        try:
            self.header = _header_of(self._input, self.path, max_pixels)
        except BaseException:
            self._input.close()
            raise

    def read(self, start: int, stop: int, channels: int | None = None, *,
             out: np.ndarray | None = None) -> np.ndarray:
        """Rows start..stop-1, (rows, W, channels) float32; into ``out`` (a float32 array of
        that shape, such as a view of a whole map) when given, without a temporary copy."""
        channels = channels or self.header.channels
        try:
            with oiio.quiet_native_stderr():
                native = self._input.read_scanlines(0, 0, start, stop, 0, 0, channels,
                                                    oiio.module().UNKNOWN)
        except MemoryError:
            raise ImageReadError(f"not enough memory to decode rows {start}-{stop - 1}",
                                 path=self.path) from None
        if native is None or self._input.has_error:
            raise ImageReadError(
                f"corrupt or truncated: {oiio.first_line(self._input.geterror())}", path=self.path)
        native = np.asarray(native).reshape(stop - start, self.header.width, channels)
        if out is None:
            return _to_float32(native)
        if native.dtype in _UNIT_SCALES:  # what _to_float32 computes, written in place
            np.multiply(native, _UNIT_SCALES[native.dtype], out=out, dtype=np.float32)
        else:
            out[...] = _to_float32(native)
        return out

    def close(self) -> None:
        self._input.close()

    def __enter__(self) -> "ImageRows":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


#: Integer codes to [0, 1]: code (as float32) times the float32 of 1 / (2^bits - 1).
_UNIT_SCALES = {np.dtype(np.uint8): np.float32(1.0 / 255.0),
                np.dtype(np.uint16): np.float32(1.0 / 65535.0)}


def _to_float32(native: np.ndarray) -> np.ndarray:
    if native.dtype in _UNIT_SCALES:
        return native.astype(np.float32) * _UNIT_SCALES[native.dtype]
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


def read_image_bytes(data: bytes, *, suffix: str, name: str, nonfinite: str = "reject",
                     max_pixels: int | None = DEFAULT_MAX_PIXELS) -> Image:
    """Decode an image held in memory (e.g. embedded in a .glb) like ``read_image``.

    suffix: the format's file ending (".png"); name: what error messages call it (the asset and
    the image's name). The bytes go through a temporary file, removed again. max_pixels is
    checked from the header before decoding, as in ``read_image``.
    """
    handle, temp = tempfile.mkstemp(suffix=suffix)
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        image = read_image(temp, nonfinite=nonfinite, max_pixels=max_pixels)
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


def read_height(path: str | os.PathLike, *, nonfinite: str = "reject",
                max_pixels: int | None = DEFAULT_MAX_PIXELS) -> tuple[np.ndarray, Image]:
    """Read a height map: returns ((H, W) float32 heights, the Image it came from)."""
    image = read_image(path, nonfinite=nonfinite, max_pixels=max_pixels)
    return to_height(image), image


def quantize(values: np.ndarray, bits: int) -> np.ndarray:
    """Encode [0, 1] floats as unsigned integers: round(value * (2^bits - 1)), clipped.

    Returns uint8 for bits=8, uint16 for bits=16 (docs/conventions.md, Encodings).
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
    chain_format = formats.for_path(path)
    if ext not in WRITE_FORMATS and chain_format is not None and chain_format.encode_chain:
        raise UsageError(f"{path}: {chain_format.description} holds a whole mip chain, not one "
                         "image: the mips command writes one (and a bake can: its texture "
                         f"format {chain_format.name})")
    if ext not in WRITE_FORMATS:
        raise UsageError(
            f"{path}: cannot write '{ext}' files (supported: {', '.join(WRITE_FORMATS)})"
        )
    sample_type = {8: "uint8", 16: "uint16", 32: "float", "half": "half", "float": "float"}.get(bits)
    if sample_type is None or sample_type not in WRITE_FORMATS[ext]:
        allowed = ", ".join(WRITE_FORMATS[ext])
        raise UsageError(f"{path}: '{ext}' files take sample types {allowed}, not {bits!r}")
    return sample_type


def copy_file(source: str | os.PathLike, target: str | os.PathLike) -> str:
    """Copy ``source``'s bytes unchanged to ``target`` atomically (temporary file beside it,
    then rename); returns the target path. Raises ImageReadError naming the source when it
    cannot be read, ImageWriteError naming the target when it cannot be written."""
    target = os.fspath(target)
    try:
        with open(source, "rb") as handle:
            data = handle.read()
    except OSError as error:
        raise ImageReadError(f"cannot read: {error.strerror or error}", path=source) from None
    try:
        with atomic_path(target) as temp:
            with open(temp, "wb") as handle:
                handle.write(data)
    except OSError as error:
        raise ImageWriteError(f"cannot write: {error.strerror or error}", path=target) from None
    return target


def same_file(first: str | os.PathLike, second: str | os.PathLike) -> bool:
    """Whether two paths name the same existing file (links and ``..`` resolved)."""
    try:
        return os.path.samefile(first, second)
    except OSError:
        return False


def _prepare(path: str, pixels: np.ndarray, bits: int | str,
             allow_nonfinite: bool = False) -> tuple[np.ndarray, str]:
    """Checked, encoded samples for write_image: (data (H, W, C), sample type)."""
    sample_type = _sample_type_for(path, bits)
    if os.path.isdir(path):  # found before any file is written, so write_images stays all-or-none
        raise ImageWriteError("cannot write: is a folder", path=path)
    array = np.asarray(pixels)
    if array.ndim == 2:
        array = array[:, :, None]  # OIIO misreads 2-D arrays (docs/peers.md): add the channel axis
    if array.ndim != 3 or not 1 <= array.shape[2] <= 4 or 0 in array.shape:
        raise ImageFormatError(f"cannot write an array of shape {np.shape(pixels)}", path=path)
    floats_out = sample_type in ("half", "float")
    if array.dtype.kind == "f" and not (allow_nonfinite and floats_out):
        _check_finite_output(array, path)
    data = _encode_samples(array, sample_type)
    if data is not array and data.dtype.kind == "f" and not allow_nonfinite:
        _check_finite_output(data, path, "the half-float range, |v| <= 65504")
    return data, sample_type


def _check_finite_output(array: np.ndarray, path: str, where: str = "") -> None:
    """ImageWriteError when an array about to be written holds NaN or Inf (two reductions, no
    temporary array: min/max are NaN when any sample is, +/-Inf when one is)."""
    low, high = float(array.min()), float(array.max())
    if not (np.isfinite(low) and np.isfinite(high)):
        count = int(array.size - np.count_nonzero(np.isfinite(array)))
        beyond = f" (values beyond {where})" if where else ""
        raise ImageWriteError(f"refusing to write {count} non-finite sample(s){beyond}",
                              path=path)


def write_image(
    path: str | os.PathLike,
    pixels: np.ndarray,
    *,
    bits: int | str = 8,
    png_compression: int = PNG_DEFAULT_LEVEL,
    allow_nonfinite: bool = False,
    srgb: bool = False,
) -> str:
    """Write (H, W) or (H, W, C) pixels atomically; returns the path written.

    pixels: float arrays in [0, 1] are quantised for 8/16-bit output (see ``quantize``); uint8 /
    uint16 arrays of the matching depth are written as they are. bits: 8 or 16 (PNG, TIFF),
    "half" or "float" (EXR, TIFF). Linear data: no colour-space conversion, unassociated alpha.
    PNG goes through a band-parallel encoder (standard PNG, see surfmaps/files/png.py) at level
    ``png_compression`` (one of PNG_LEVELS: 0 stored, 1-3 ISA-L deflate, 4-9 zlib; higher is
    smaller and slower); other formats through OpenImageIO. Float data holding NaN/Inf (or
    values that overflow half) is refused with ImageWriteError before anything is written,
    unless allow_nonfinite (float files only: for making test fixtures of broken files). Every
    write error names ``path``, never the temporary file. srgb: the pixels are already
    sRGB-encoded colour (a picture for display, not a map): the file says so (PNG: an sRGB
    chunk; other formats: OpenImageIO's colour space "sRGB"); nothing is converted here.
    """
    path = os.fspath(path)
    _check_png_level(png_compression)
    data, sample_type = _prepare(path, pixels, bits, allow_nonfinite)
    with atomic_path(path) as temp:
        _write_file(path, temp, data, sample_type, png_compression, srgb)
    return path


def _check_png_level(level) -> None:
    if level not in PNG_LEVELS:
        raise UsageError(f"PNG compression level must be 0 to 9, not {level!r}")


def write_images(items, *, png_compression: int = PNG_DEFAULT_LEVEL) -> list[str]:
    """Write several images all or none: items are (path, pixels, bits) as for ``write_image``.

    Every array is checked and encoded, every file written to its temporary, and only then are
    the temporaries renamed over their targets; a failure anywhere before the renames leaves
    every target as it was. Returns the paths written.
    """
    _check_png_level(png_compression)
    prepared = [(os.fspath(path), *_prepare(os.fspath(path), pixels, bits))
                for path, pixels, bits in items]
    return _all_or_none([
        (path, lambda temp, path=path, data=data, sample_type=sample_type:
         _write_file(path, temp, data, sample_type, png_compression))
        for path, data, sample_type in prepared])


@contextlib.contextmanager
def png_band_files(items):
    """Open PNGs that are written band by band as they are encoded (``png.PngBands.open``),
    all or none: items are (path, bands). Inside the block each file grows on a temporary
    file beside its path; leaving it normally ends every file and renames each over its path;
    leaving it with an exception removes the temporaries and leaves every path as it was. An
    OSError while the files are opened or ended is an ImageWriteError naming the path."""
    items = [(os.fspath(path), bands) for path, bands in items]
    with contextlib.ExitStack() as stack:
        temps = []
        for path, bands in items:
            temp = stack.enter_context(_temporary_beside(path))
            stack.callback(bands.abort)
            _naming(path, temp, lambda bands=bands, temp=temp: bands.open(temp))
            temps.append(temp)
        yield
        for (path, bands), temp in zip(items, temps):
            _naming(path, temp, bands.close)
        for (path, _), temp in zip(items, temps):
            _replace(temp, path)


def _naming(path: str, temp: str, action) -> None:
    """Run ``action``; an OSError becomes an ImageWriteError naming ``path``, not ``temp``."""
    try:
        action()
    except OSError as error:
        raise ImageWriteError(
            f"cannot write: {(error.strerror or str(error)).replace(temp, path)}",
            path=path) from None


def _all_or_none(jobs) -> list[str]:
    """Run each (path, write(temp)) job on a temporary file beside its path, then rename every
    temporary over its path; nothing is renamed unless every write succeeded."""
    with contextlib.ExitStack() as stack:
        temps = []
        for path, write in jobs:
            temp = stack.enter_context(_temporary_beside(path))
            write(temp)
            temps.append(temp)
        for (path, _), temp in zip(jobs, temps):
            _replace(temp, path)
    return [path for path, _ in jobs]


def _write_file(path: str, temp: str, data: np.ndarray, sample_type: str,
                png_compression: int, srgb: bool = False) -> None:
    """Encode ``data`` into the file ``temp``; errors name ``path`` (the real output)."""
    try:
        formats.for_path(path).encode(temp, data, sample_type, png_compression, srgb)
    except MemoryError:
        raise ImageWriteError("not enough memory to encode it", path=path) from None
    except (OSError, RuntimeError, ImageWriteError) as error:
        reason = getattr(error, "reason", None) or getattr(error, "strerror", None) or str(error)
        raise ImageWriteError(f"cannot write: {reason.replace(temp, path)}",
                              path=path) from None


def _encode_samples(array: np.ndarray, sample_type: str) -> np.ndarray:
    if sample_type == "uint8":
        return array if array.dtype == np.uint8 else quantize(array, 8)
    if sample_type == "uint16":
        return array if array.dtype == np.uint16 else quantize(array, 16)
    if sample_type == "half":
        with np.errstate(over="ignore"):  # beyond 65504 becomes Inf, which _prepare refuses
            return array.astype(np.float16)
    return array.astype(np.float32, copy=False)  # a float32 map is written as it is, no copy


