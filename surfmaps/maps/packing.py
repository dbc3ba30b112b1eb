"""Pack a normal map (RGB) and a height map (A) into one RGBA texture, and unpack it.

Encodings follow docs/conventions.md: normals ``round((n * 0.5 + 0.5) * (2^bits - 1))``, heights
``round(h * (2^bits - 1))``. Packed maps are linear data with unassociated alpha.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from surfmaps.errors import InputError, UsageError
from surfmaps.files.images import quantize
from surfmaps.maps import normals as normals_module


@dataclass(frozen=True)
class QuantizationReport:
    """What encoding cost: worst angle between each normal and its decoded code (degrees), and
    worst absolute height error (height units, the bound being 0.5 / (2^bits - 1))."""

    bits: int
    max_normal_error_deg: float
    mean_normal_error_deg: float
    max_height_error: float | None

    def as_dict(self) -> dict:
        return {
            "bits": self.bits,
            "max_normal_error_deg": self.max_normal_error_deg,
            "mean_normal_error_deg": self.mean_normal_error_deg,
            "max_height_error": self.max_height_error,
        }


def check_height_range(low: float, high: float, bits: int) -> None:
    """InputError unless heights in [low, high] fit a ``bits``-bit height channel.

    An integer channel holds [0, 1]; values within half a code of it round into range exactly as
    they would have. Anything further out would be clipped flat (heights -5..-4 would become an
    all-zero alpha), so it is refused, never silently clipped: rescale the map to [0, 1] or
    keep it in a float file.
    """
    slack = 0.5 / ((1 << bits) - 1)
    if not (low >= -slack and high <= 1.0 + slack):
        raise InputError(
            f"heights span [{low:.6g}, {high:.6g}], outside [0, 1], all that an integer "
            f"({bits}-bit) height channel holds: they would be clipped; rescale them to [0, 1] "
            f"or write a float file")


def pack(normal: np.ndarray, height: np.ndarray | None = None, *, bits: int = 8) -> np.ndarray:
    """Encode (H, W, 3) unit normals and optional (H, W) heights in [0, 1] as integer texels.

    Returns (H, W, 4) RGBA, or (H, W, 3) RGB when height is None (a method that needs no height
    gets no height channel). dtype uint8 for bits=8, uint16 for bits=16. Heights outside
    [0, 1] are refused (``check_height_range``), never clipped.
    """
    normal = np.asarray(normal, dtype=np.float32)
    if normal.ndim != 3 or normal.shape[2] != 3:
        raise UsageError(f"normal must be (H, W, 3), got shape {normal.shape}")
    channels = 3 if height is None else 4
    dtype = np.uint8 if bits == 8 else np.uint16
    if bits not in (8, 16):
        raise UsageError(f"bits must be 8 or 16, not {bits}")
    packed = np.empty(normal.shape[:2] + (channels,), dtype=dtype)
    packed[:, :, :3] = normals_module.encode(normal, bits)
    if height is not None:
        height = np.asarray(height, dtype=np.float32)
        if height.shape != normal.shape[:2]:
            raise UsageError(
                f"height shape {height.shape} does not match normal shape {normal.shape[:2]}"
            )
        low, high = float(height.min()), float(height.max())
        if not (np.isfinite(low) and np.isfinite(high)):
            raise UsageError("height holds NaN or Inf values")
        check_height_range(low, high, bits)
        packed[:, :, 3] = quantize(height, bits)
    return packed


def height_to_packed(height: np.ndarray, options: normals_module.NormalOptions =
                     normals_module.NormalOptions(), *, bits: int = 8,
                     include_height: bool = True) -> np.ndarray:
    """Height map straight to packed texels: the same codes as
    ``pack(normals.from_height(height, options), height, bits=bits)``, without the float normal
    map in memory: each row band is filtered, normalised and encoded while it is in cache, on
    all cores. Returns (H, W, 4) (or (H, W, 3) without height) uint8/uint16. Raises as
    ``normals.prepare_height`` does, and for heights outside [0, 1] when they are packed.
    """
    if bits not in (8, 16):
        raise UsageError(f"bits must be 8 or 16, not {bits}")
    height, (low, high), wide = normals_module.prepare_height(height, options)
    options = normals_module.resolve_edges(height, options)
    if include_height:
        check_height_range(low, high, bits)
    channels = 4 if include_height else 3
    packed = np.empty(height.shape + (channels,), dtype=np.uint8 if bits == 8 else np.uint16)

    normals_module.for_each_band(height, lambda first_row, end_row: packed_band(
        height, first_row, end_row, options, bits, packed[first_row:end_row], wide=wide))
    return packed


def packed_band(height: np.ndarray, first_row: int, end_row: int,
                options: normals_module.NormalOptions, bits: int, out: np.ndarray, *,
                wide: bool = False) -> None:
    """Rows first..end-1 of ``height_to_packed``'s result, written into ``out`` ((rows, W, 3)
    normal codes, or (rows, W, 4) with the height codes in A). height: the whole (H, W) float32
    map (the band's filter reads the rows around it); options with edges resolved (not
    "auto"); wide: as ``normals.prepare_height`` says. A long band is done in pieces of
    ``normals.cache_band_rows`` rows, so that its float32 temporaries stay in cache."""
    step = normals_module.cache_band_rows(height.shape[1])
    for start in range(first_row, end_row, step):
        stop = min(end_row, start + step)
        piece = out[start - first_row:stop - first_row]
        for channel, component in enumerate(
                normals_module.band_normals(height, start, stop, options, wide=wide)):
            piece[:, :, channel] = normals_module.encode(component, bits)
        if out.shape[2] == 4:
            piece[:, :, 3] = quantize(height[start:stop], bits)


def unpack(packed: np.ndarray, bits: int | None = None, *, renormalize: bool = True
           ) -> tuple[np.ndarray, np.ndarray | None]:
    """Decode an RGB(A) texture into (normals (H, W, 3) float32, heights (H, W) or None).

    packed: uint8/uint16 codes, or float32 in [0, 1] as read_image returns. bits defaults to
    the dtype's width. renormalize: make each decoded normal unit length (what a shader does);
    False keeps ``code / (2^bits - 1) * 2 - 1`` as is, so packing the result again gives back
    exactly the same codes.
    """
    packed = np.asarray(packed)
    if packed.ndim != 3 or packed.shape[2] not in (3, 4):
        raise UsageError(f"packed map must be (H, W, 3) or (H, W, 4), got shape {packed.shape}")
    normal = normals_module.decode(packed[:, :, :3], bits, renormalize=renormalize)
    if packed.shape[2] == 3:
        return normal, None
    alpha = packed[:, :, 3]
    if alpha.dtype.kind == "u":
        top = (1 << (bits or alpha.dtype.itemsize * 8)) - 1
        height = alpha.astype(np.float32) / np.float32(top)
    else:
        height = alpha.astype(np.float32)
    return normal, height


def angle_between_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle in degrees between vectors (..., 3), float64, accurate near 0 (atan2 of |a x b|, a.b)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    sine = np.linalg.norm(np.cross(a, b), axis=-1)
    cosine = np.einsum("...i,...i->...", a, b)
    return np.degrees(np.arctan2(sine, cosine))


def quantization_report(normal: np.ndarray, height: np.ndarray | None, packed: np.ndarray,
                        bits: int) -> QuantizationReport:
    """Measure the encoding error of ``packed`` against the float maps it was made from."""
    decoded_normal, decoded_height = unpack(packed, bits)
    angle = angle_between_deg(normal, decoded_normal)
    height_error = None
    if height is not None and decoded_height is not None:
        height_error = float(np.abs(decoded_height.astype(np.float64) - height).max())
    return QuantizationReport(bits, float(angle.max()), float(angle.mean()), height_error)
