"""Describe an image file: size, channels, bit depth, value range, and whether it tiles."""

from __future__ import annotations

import numpy as np

from surfmaps.files.images import Image
from surfmaps.maps.seams import SEAM_TOLERANCE, seam_ratio


def describe(image: Image) -> dict:
    """A plain dict describing ``image`` (JSON-ready).

    Works on images read with NaN/Inf kept (``read_image(..., nonfinite="keep")``): min and max
    are per channel over the finite samples (None for a channel with none), ``nonfinite``
    counts NaN, +Inf and -Inf samples, and the seam ratio is measured with non-finite samples
    set to 0 (so it is not NaN; such a map's tiling is only indicative).
    """
    pixels = image.pixels
    finite = np.isfinite(pixels)
    counts = {"nan": int(np.isnan(pixels).sum()), "+inf": int(np.isposinf(pixels).sum()),
              "-inf": int(np.isneginf(pixels).sum())}
    if finite.all():
        low = [float(v) for v in pixels.min(axis=(0, 1))]
        high = [float(v) for v in pixels.max(axis=(0, 1))]
    else:
        low, high = [], []
        for channel in range(pixels.shape[2]):
            values = pixels[:, :, channel][finite[:, :, channel]]
            low.append(float(values.min()) if values.size else None)
            high.append(float(values.max()) if values.size else None)
        pixels = np.where(finite, pixels, np.float32(0.0))
    horizontal, vertical = seam_ratio(pixels)
    return {
        "path": image.path,
        "width": image.width,
        "height": image.height,
        "channels": image.channels,
        "sample_type": image.sample_type,
        "bits": image.bits,
        "min": low,
        "max": high,
        "nonfinite": {"total": sum(counts.values()), **counts},
        "seam_ratio": {"horizontal": horizontal, "vertical": vertical},
        "tiles_seamlessly": horizontal <= SEAM_TOLERANCE and vertical <= SEAM_TOLERANCE,
    }
