"""What each integer encoding of a normal (+ height) texture costs, and the smallest that is good
enough.

A baked texture stores normals as ``round((n * 0.5 + 0.5) * (2^bits - 1))`` and heights as
``round(h * (2^bits - 1))`` (docs/conventions.md). 16 bits are exact for any viewer but double
the file; 8 bits round each normal by up to half a code per component. :func:`measure_encodings`
reports, per bit depth, the angular error of the normals (mean / p95 / max, degrees), the height
error, the PNG file size and encode time, and how much a lit picture changes: the structural
similarity (SSIM, Wang et al. 2004, via scikit-image) between a Lambert rendering of the float
normals and of the decoded ones. :func:`choose_bits` picks the smallest depth whose p95 normal
error meets a tolerance in degrees.
"""

from __future__ import annotations

import os
import tempfile
import time
from dataclasses import dataclass

import numpy as np
from skimage.metrics import structural_similarity

from surfmaps.errors import UsageError
from surfmaps.files import images
from surfmaps.maps import packing

#: Bit depths a packed PNG texture can take, smallest first.
BIT_DEPTHS = (8, 16)

#: The light of the SSIM rendering: 45° above the surface, from the upper left (azimuth 135°),
#: where every tilt direction changes the shading (a head-on light hides sideways errors).
RENDER_LIGHT = np.array([np.cos(np.radians(45)) * np.cos(np.radians(135)),
                         np.cos(np.radians(45)) * np.sin(np.radians(135)),
                         np.sin(np.radians(45))])


@dataclass(frozen=True)
class EncodingCost:
    """The error and size of one bit depth. Angles in degrees; height errors in height units
    (the map's [0, 1] range); bytes of the PNG file and seconds to encode it (None when not
    written); ssim of the lit rendering (1 = identical)."""

    bits: int
    mean_normal_error_deg: float
    p95_normal_error_deg: float
    max_normal_error_deg: float
    max_height_error: float | None
    file_bytes: int | None
    encode_seconds: float | None
    ssim: float

    def as_dict(self) -> dict:
        return dict(self.__dict__)


def lambert_render(normal: np.ndarray) -> np.ndarray:
    """(H, W) float64 image max(0, n · L) of (H, W, 3) normals under RENDER_LIGHT, in [0, 1]."""
    return np.clip(np.asarray(normal, np.float64) @ RENDER_LIGHT, 0.0, 1.0)


def measure_encodings(normal: np.ndarray, height: np.ndarray | None = None, *,
                      bit_depths: tuple[int, ...] = BIT_DEPTHS,
                      write_files: bool = True) -> list[EncodingCost]:
    """Cost of packing ``normal`` (+ ``height``) at each of ``bit_depths``.

    normal: (H, W, 3) float32 unit normals; height: (H, W) float32 in [0, 1] or None. With
    write_files, the PNG is written to a temporary folder with surfmaps' own writer (so sizes
    and times are what a bake gets) and removed; without, file_bytes and encode_seconds are
    None. Returns one EncodingCost per depth, in the order given.
    """
    reference = lambert_render(normal)
    costs = []
    with tempfile.TemporaryDirectory(prefix="surfmaps-bits-") as scratch:
        for bits in bit_depths:
            if bits not in BIT_DEPTHS:
                raise UsageError(f"bits must be one of {BIT_DEPTHS}, not {bits!r}")
            packed = packing.pack(normal, height, bits=bits)
            decoded_normal, decoded_height = packing.unpack(packed, bits)
            angle = packing.angle_between_deg(normal, decoded_normal)
            height_error = None
            if height is not None:
                height_error = float(np.abs(decoded_height.astype(np.float64) - height).max())
            size = seconds = None
            if write_files:
                path = os.path.join(scratch, f"packed{bits}.png")
                start = time.perf_counter()
                images.write_image(path, packed, bits=bits)
                seconds = time.perf_counter() - start
                size = os.path.getsize(path)
            ssim = structural_similarity(reference, lambert_render(decoded_normal),
                                         data_range=1.0)
            costs.append(EncodingCost(
                bits=bits, mean_normal_error_deg=float(angle.mean()),
                p95_normal_error_deg=float(np.percentile(angle, 95)),
                max_normal_error_deg=float(angle.max()), max_height_error=height_error,
                file_bytes=size, encode_seconds=seconds,
                ssim=float(ssim) if np.isfinite(ssim) else 1.0))
    return costs


def choose_bits(costs: list[EncodingCost], tolerance_deg: float) -> EncodingCost:
    """The smallest bit depth whose p95 normal error is at most ``tolerance_deg``; the deepest
    one when none meets it (16 bits is the best a PNG can do)."""
    if not (np.isfinite(tolerance_deg) and tolerance_deg > 0):
        raise UsageError(f"the bits tolerance must be a number of degrees > 0, not {tolerance_deg}")
    ordered = sorted(costs, key=lambda cost: cost.bits)
    for cost in ordered:
        if cost.p95_normal_error_deg <= tolerance_deg:
            return cost
    return ordered[-1]
