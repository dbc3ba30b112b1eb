"""Whether a map tiles: the jump across its wrap seams against the jumps inside it.

``surfmaps info`` reports it, and ``--edges auto`` (``normals.resolve_edges``) uses it to pick
wrap edges for a map that tiles and clamp edges for one that does not.
"""

from __future__ import annotations

import numpy as np

#: An edge seam counts as invisible when the jump across it is at most this many times the
#: typical jump between neighbouring texels inside the image (plus one 16-bit code of slack).
SEAM_TOLERANCE = 3.0


def seam_ratio(pixels: np.ndarray) -> tuple[float, float]:
    """(horizontal, vertical) seam ratios of an (H, W) or (H, W, C) array.

    Each is the mean absolute jump across the wrap seam (last column -> first column, last row ->
    first row) divided by the mean absolute jump between interior neighbours. About 1 for a map
    that tiles; much larger when the seam shows. A constant image gives 0.
    """
    data = np.asarray(pixels, dtype=np.float64)
    if data.ndim == 2:
        data = data[:, :, None]

    def ratio(axis: int) -> float:
        if data.shape[axis] < 2:
            return 0.0
        seam = np.abs(np.take(data, 0, axis) - np.take(data, -1, axis)).mean()
        interior = np.abs(np.diff(data, axis=axis)).mean()
        slack = 1.0 / 65535.0
        return float(seam / (interior + slack)) if seam > slack else 0.0

    return ratio(1), ratio(0)


def tiles(pixels: np.ndarray) -> bool:
    """Whether an (H, W) or (H, W, C) array tiles without a visible seam: both seam ratios at
    most SEAM_TOLERANCE."""
    horizontal, vertical = seam_ratio(pixels)
    return horizontal <= SEAM_TOLERANCE and vertical <= SEAM_TOLERANCE
