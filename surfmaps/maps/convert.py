"""File-to-file jobs: a height map file in, normal / packed map files out.

These are what the ``normal`` and ``pack`` commands (and batches) run; each returns a result
record with what was written and how long each stage took (decode, compute, encode).
"""

from __future__ import annotations

import dataclasses
import math
import os
import time
from dataclasses import dataclass, field

import numpy as np

from surfmaps.errors import ImageFormatError, ImageWriteError, InputError, UsageError
from surfmaps.files import atomic, formats, images, limits, outputs
from surfmaps.maps import normals, packing, seams, streaming


@dataclass
class ConvertResult:
    """What one conversion read and wrote, with stage timings in seconds."""

    input: str
    outputs: list[str]
    width: int
    height: int
    bits: int
    options: dict
    quantization: dict | None = None
    warnings: list[str] = field(default_factory=list)
    seconds: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        return dict(self.__dict__)


def height_to_maps(
    height_path: str | os.PathLike,
    *,
    normal_path: str | os.PathLike | None = None,
    packed_path: str | os.PathLike | None = None,
    options: normals.NormalOptions = normals.NormalOptions(),
    bits: int | str = 8,
    existing_normal_path: str | os.PathLike | None = None,
    nonfinite: str = "reject",
    measure_error: bool = False,
    max_pixels: int | None = limits.DEFAULT_MAX_PIXELS,
    invert: bool = False,
    png_compression: int = images.PNG_DEFAULT_LEVEL,
    stream: bool | None = None,
) -> ConvertResult:
    """Read a height map, compute its normal map, write an RGB normal and/or an RGBA packed map.

    bits: 8 or 16 for PNG/TIFF outputs, "half"/"float" for EXR. existing_normal_path: take the
    normal map from this file instead of computing it (packing only). invert: the file is a
    depth map (white = deep): height = 1 - value, for the normals and the packed A channel
    alike (docs/conventions.md, "Height, depth and scale"). Nothing is written when
    anything fails; each output is written atomically. measure_error: also decode what was
    encoded and report the quantisation error (costs about one more pass over the map).
    max_pixels: the pixel limit of the inputs, checked from their headers before decoding.
    png_compression: the PNG level of PNG outputs (``images.write_image``).
    stream: overlap decode, normals and encode (``surfmaps.maps.streaming``: the same pixels, on a
    large map most of the decode's time saved); None (default) does so for maps of at least
    ``streaming.MIN_PIXELS`` pixels where it applies, True wherever it applies, False never.

    Before anything is decoded, every output is checked to be writable and to be none of the
    inputs (InputError: writing it would destroy the source). Errors name the file they are
    about; a scale too large for the map names the height map.
    """
    if normal_path is None and packed_path is None:
        raise UsageError("nothing to write: give a normal and/or a packed output path")
    outputs = [os.fspath(p) for p in (normal_path, packed_path) if p is not None]
    inputs = [os.fspath(p) for p in (height_path, existing_normal_path) if p is not None]
    if len(outputs) == 2 and (outputs[0] == outputs[1] or images.same_file(*outputs)):
        raise UsageError(f"{outputs[0]}: the normal and the packed map cannot be the same file")
    for output in outputs:
        for source in inputs:
            if images.same_file(output, source):
                raise InputError("is also an input: writing it would destroy the source",
                                 path=output)
        atomic.check_output(output)
    if stream is not False and existing_normal_path is None and not measure_error:
        header = images.read_header(height_path, max_pixels=max_pixels)
        if streaming.applies(header, options, outputs, bits,
                             min_pixels=0 if stream else streaming.MIN_PIXELS):
            return _streamed(header, normal_path, packed_path, options, bits, invert,
                             png_compression, max_pixels)
    timings = {}
    start = time.perf_counter()
    height, image = images.read_height(height_path, nonfinite=nonfinite, max_pixels=max_pixels)
    if invert:
        height = np.float32(1.0) - height
    existing = None
    if existing_normal_path is not None:
        existing = images.read_image(existing_normal_path, max_pixels=max_pixels)
        if existing.channels < 3:
            raise ImageFormatError(f"a normal map needs 3 channels, this has {existing.channels}",
                                   path=existing.path)
        if existing.pixels.shape[:2] != height.shape:
            raise ImageFormatError(
                f"size {existing.width}x{existing.height} differs from the height map's "
                f"{height.shape[1]}x{height.shape[0]}", path=existing.path)
    timings["decode"] = time.perf_counter() - start
    try:
        result = _convert(height, image, existing, normal_path, packed_path, options, bits,
                          measure_error, timings, png_compression)
    except InputError as error:
        if error.path is None:  # a problem of the height map itself (its scale or range)
            raise type(error)(error.reason, path=image.path) from None
        raise
    result.options["invert"] = invert
    return result


def _streamed(header, normal_path, packed_path, options, bits, invert, png_compression,
              max_pixels) -> ConvertResult:
    try:
        streamed = streaming.height_to_pngs(
            header.path, normal_path=normal_path and os.fspath(normal_path),
            packed_path=packed_path and os.fspath(packed_path), options=options, bits=bits,
            invert=invert, png_compression=png_compression, max_pixels=max_pixels)
    except InputError as error:
        if error.path is None:
            raise type(error)(error.reason, path=header.path) from None
        raise
    warnings = []
    if options.edges == "auto" and streamed.options.edges == "clamp":
        warnings.append(_clamped_warning(header.path, streamed.seam_ratios))
    warning = normals.banding_warning(header.bits, False, options.filter)
    if warning:
        warnings.append(f"{header.path}: {warning}")
    options_record = dict(streamed.options.__dict__)
    options_record["invert"] = invert
    return ConvertResult(
        input=header.path, outputs=streamed.written, width=header.width, height=header.height,
        bits=bits, options=options_record, warnings=warnings, seconds=streamed.seconds)


def _clamped_warning(path: str, ratios: tuple[float, float]) -> str:
    horizontal, vertical = ratios
    return (f"{path}: the map does not tile (seam ratio h {horizontal:.1f}, v {vertical:.1f}; "
            f"at most {seams.SEAM_TOLERANCE:g} tiles): edges clamped, choose wrap edges to tile "
            f"it anyway")


def _convert(height, image, existing, normal_path, packed_path, options, bits, measure_error,
             timings, png_compression) -> ConvertResult:
    start = time.perf_counter()
    warnings = []
    if existing is None and options.edges == "auto":
        ratios = seams.seam_ratio(height)
        options = dataclasses.replace(options, edges=normals.edges_for_seams(*ratios))
        if options.edges == "clamp":
            warnings.append(_clamped_warning(image.path, ratios))
    integer_bits = bits if bits in (8, 16) else None
    normal = None
    if existing is not None:
        normal = normals.decode(existing.pixels[:, :, :3])
        if options.convention == "directx":
            normal = normals.flip_green(normal)
    arrays = {}
    if integer_bits and normal is None:
        # Fused path: filter, normalise and encode band by band, no float normal map in memory.
        packed = packing.height_to_packed(height, options, bits=integer_bits,
                                          include_height=packed_path is not None)
        rgb = packed[:, :, :3]
    elif integer_bits:
        packed = packing.pack(normal, height if packed_path is not None else None,
                              bits=integer_bits)
        rgb = packed[:, :, :3]
    else:
        normal = normals.from_height(height, options) if normal is None else normal
        rgb = normal  # encoded in place: no second full-size float map
        rgb *= np.float32(0.5)
        rgb += np.float32(0.5)
        normal = None
        packed = np.dstack([rgb, height]) if packed_path is not None else rgb
    if normal_path is not None:
        arrays[os.fspath(normal_path)] = rgb
    if packed_path is not None:
        arrays[os.fspath(packed_path)] = packed
    quantization = None
    if integer_bits and measure_error:
        reference = normal if normal is not None else normals.from_height(height, options)
        quantization = packing.quantization_report(
            reference, height if packed.shape[2] == 4 else None, packed, integer_bits).as_dict()
    timings["compute"] = time.perf_counter() - start

    start = time.perf_counter()
    written = images.write_images([(path, array, bits) for path, array in arrays.items()],
                              png_compression=png_compression)
    timings["encode"] = time.perf_counter() - start

    if existing is None:
        warning = normals.banding_warning(image.bits, image.is_float, options.filter)
        if warning:
            warnings.append(f"{image.path}: {warning}")
    return ConvertResult(
        input=image.path, outputs=written, width=image.width, height=image.height, bits=bits,
        options=dict(options.__dict__), quantization=quantization, warnings=warnings,
        seconds=timings,
    )


def _unit_tolerance(bits: int | str) -> float:
    """How far from 1 the length of a stored unit normal may be at ``bits`` (8, 16, "half",
    "float"): a code c = round((n + 1) / 2 · (2^bits − 1)) moves each component of n by at most
    1 / (2^bits − 1), so the length by at most √3 times that; half floats store (n + 1) / 2 in
    [0.5, 1] to within 2^-12 (2^-11 in n), float32 to within 2^-24 (slack for a writer that
    computed in float32: 1e-5)."""
    step = {"half": 2.0 ** -11, "float": 1e-5 / math.sqrt(3)}.get(bits)
    if step is None:
        step = 1.0 / ((1 << int(bits)) - 1)
    return math.sqrt(3) * step + 1e-6


def _check_unit_normals(rgb: np.ndarray, bits: int | str, path: str) -> None:
    """ImageFormatError naming ``path`` unless every texel of ``rgb`` (H, W, 3; values in
    [0, 1] as read_image returns them) decodes (``v · 2 − 1``) to a normal of unit length
    within ``_unit_tolerance(bits)``: RGB 0 is (−1, −1, −1), of length √3, and unpacking copies
    codes as stored, so it would write it."""
    signed = rgb.astype(np.float32) * np.float32(2) - np.float32(1)
    length = np.sqrt(np.einsum("...i,...i->...", signed, signed))
    bad = np.abs(length - 1) > _unit_tolerance(bits)
    if bad.any():
        row, column = (int(i) for i in np.argwhere(bad)[0])
        raise ImageFormatError(f"RGB is not a unit normal at {int(bad.sum())} texels (first: row "
                               f"{row}, column {column}, length {length[row, column]:.3g}): not "
                               f"a packed normal map", path=path)


def packed_to_maps(packed_path: str | os.PathLike, folder: str | os.PathLike, *,
                   max_pixels: int | None = limits.DEFAULT_MAX_PIXELS,
                   png_compression: int = images.PNG_DEFAULT_LEVEL) -> list[str]:
    """Split a packed RGBA file into ``FOLDER/STEM_normal.EXT`` (RGB) and ``STEM_height.EXT`` (A).

    The codes are copied as stored (no decode and re-encode, so unpacking is lossless), at the
    packed file's sample type; EXT is the packed file's own ending when surfmaps writes it at
    that type, else .png (8/16-bit) or .exr (half/float). The folder is created if missing.
    Both files are written or neither (``images.write_images``); a folder this call created is
    removed again when the writes fail. png_compression: the level of PNG outputs
    (images.PNG_LEVELS). A file whose RGB is not a unit normal at every texel (within its
    codes' rounding) is refused (ImageFormatError), so no non-unit normal is written.
    Returns [normal path, height path].
    """
    packed_path, folder = os.fspath(packed_path), os.fspath(folder)
    if os.path.exists(folder) and not os.path.isdir(folder):
        raise ImageWriteError("exists and is not a folder", path=folder)
    header = images.read_header(packed_path, max_pixels=max_pixels)
    if header.channels != 4:
        raise ImageFormatError(f"a packed map has 4 channels (RGBA), this has {header.channels}",
                               path=packed_path)
    if header.sample_type in ("uint8", "uint16"):
        bits, fallback = header.bits, ".png"
    elif header.sample_type == "uint32":
        raise ImageFormatError("32-bit integer samples cannot be unpacked losslessly",
                               path=packed_path)
    else:
        bits, fallback = header.sample_type, ".exr"
    stem, ext = os.path.splitext(os.path.basename(packed_path))
    sample_type = {8: "uint8", 16: "uint16"}.get(bits, bits)
    if sample_type not in formats.WRITE_FORMATS.get(ext.lower(), ()):
        ext = fallback
    targets = [os.path.join(folder, f"{stem}_normal{ext}"),
               os.path.join(folder, f"{stem}_height{ext}")]
    for target in targets:
        if images.same_file(target, packed_path):
            raise InputError("is also the input: writing it would destroy the source",
                             path=target)
        if os.path.isdir(folder):
            atomic.check_output(target)  # before decoding (a missing folder is made below)
    with outputs.folder_for(targets[0]):  # made, and removed again if the unpack fails
        image = images.read_image(packed_path, max_pixels=max_pixels)
        _check_unit_normals(image.pixels[:, :, :3], bits, packed_path)
        return images.write_images([(targets[0], image.pixels[:, :, :3], bits),
                                    (targets[1], image.pixels[:, :, 3], bits)],
                                   png_compression=png_compression)
