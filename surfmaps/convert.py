"""File-to-file jobs: a height map file in, normal / packed map files out.

These are what the ``normal`` and ``pack`` commands (and batches) run; each returns a result
record with what was written and how long each stage took (decode, compute, encode).
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field

import numpy as np

from surfmaps import info, io, normals, packing
from surfmaps.errors import UsageError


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
    png_compression: int = io.PNG_DEFAULT_LEVEL,
) -> ConvertResult:
    """Read a height map, compute its normal map, write an RGB normal and/or an RGBA packed map.

    bits: 8 or 16 for PNG/TIFF outputs, "half"/"float" for EXR. existing_normal_path: take the
    normal map from this file instead of computing it (packing only). Nothing is written when
    anything fails; each output is written atomically. measure_error: also decode what was
    encoded and report the quantisation error (costs about one more pass over the map).
    png_compression: the PNG level of PNG outputs (``io.write_image``).
    """
    if normal_path is None and packed_path is None:
        raise UsageError("nothing to write: give a normal and/or a packed output path")
    timings = {}
    start = time.perf_counter()
    height, image = io.read_height(height_path, nonfinite=nonfinite)
    existing = None
    if existing_normal_path is not None:
        existing = io.read_image(existing_normal_path)
        if existing.channels < 3:
            raise UsageError(f"{existing.path}: a normal map needs 3 channels, has {existing.channels}")
        if existing.pixels.shape[:2] != height.shape:
            raise UsageError(
                f"{existing.path}: size {existing.width}x{existing.height} differs from the "
                f"height map's {height.shape[1]}x{height.shape[0]}"
            )
    timings["decode"] = time.perf_counter() - start

    start = time.perf_counter()
    warnings = []
    if existing is None and options.edges == "auto":
        options = normals.resolve_edges(height, options)
        if options.edges == "clamp":
            horizontal, vertical = info.seam_ratio(height)
            warnings.append(
                f"{image.path}: the map does not tile (seam ratio h {horizontal:.1f}, "
                f"v {vertical:.1f}; at most {info.SEAM_TOLERANCE:g} tiles): edges clamped, "
                f"choose wrap edges to tile it anyway")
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
        rgb = normal * np.float32(0.5) + np.float32(0.5)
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
    written = []
    try:
        for path, array in arrays.items():
            written.append(io.write_image(path, array, bits=bits,
                                            png_compression=png_compression))
    except BaseException:
        for path in written:  # all outputs or none
            os.remove(path)
        raise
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
