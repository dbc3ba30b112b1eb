"""Whether a map tiles: the jump across its wrap seams against the jumps inside it.

``surfmaps info`` reports it, and ``--edges auto`` (``normals.resolve_edges``) uses it to pick
wrap edges for a map that tiles and clamp edges for one that does not.
"""

from __future__ import annotations

import numpy as np

#: An edge seam counts as invisible when the jump across it is at most this many times the
#: typical jump between neighbouring texels inside the image (plus one 16-bit code of slack).
SEAM_TOLERANCE = 3.0


#: Rows per chunk of the running sums: a chunk's float64 temporaries stay in cache.
CHUNK_ROWS = 16


class SeamSums:
    """The running sums behind ``seam_ratio``, fed with row chunks from top to bottom.

    ``add(rows)`` takes the next (n, W) or (n, W, C) rows; ``ratios()`` gives (horizontal,
    vertical) once every row was added. A pipeline that decodes a map band by band feeds it as
    the rows arrive; ``seam_ratio`` feeds whole maps in chunks of CHUNK_ROWS, so both give the
    same numbers when they feed the same chunks (``add_chunks``).
    """

    def __init__(self):
        self._sums = np.zeros(3)  # horizontal seam, horizontal interior, vertical interior
        self._counts = [0, 0, 0]
        self._first = self._last = None

    def add(self, rows: np.ndarray) -> None:
        data = np.asarray(rows)
        if data.ndim == 2:
            data = data[:, :, None]
        if not len(data):
            return
        if self._first is None:
            self._first = data[0].astype(np.float64)
        sums = self._sums
        sums[0] += _abs_sum(data[:, 0], data[:, -1])
        sums[1] += _abs_sum(data[:, 1:], data[:, :-1])
        self._counts[0] += data.shape[0] * data.shape[2]
        self._counts[1] += data.shape[0] * (data.shape[1] - 1) * data.shape[2]
        if self._last is not None:
            sums[2] += _abs_sum(data[0], self._last)
            self._counts[2] += data.shape[1] * data.shape[2]
        sums[2] += _abs_sum(data[1:], data[:-1])
        self._counts[2] += (data.shape[0] - 1) * data.shape[1] * data.shape[2]
        self._last = data[-1].astype(np.float64)

    def add_chunks(self, rows: np.ndarray) -> None:
        """``add`` the rows in chunks of CHUNK_ROWS counted from the map's first row (rows must
        start at a multiple of CHUNK_ROWS, or end the map)."""
        for start in range(0, len(rows), CHUNK_ROWS):
            self.add(rows[start:start + CHUNK_ROWS])

    def ratios(self) -> tuple[float, float]:
        slack = 1.0 / 65535.0

        def ratio(seam_sum, seam_count, interior_sum, interior_count):
            if not interior_count:
                return 0.0
            seam = seam_sum / seam_count
            interior = interior_sum / interior_count
            return float(seam / (interior + slack)) if seam > slack else 0.0

        width_seam = (_abs_sum(self._first, self._last) if self._first is not None else 0.0)
        width_count = self._first.size if self._first is not None else 0
        return (ratio(self._sums[0], self._counts[0], self._sums[1], self._counts[1]),
                ratio(width_seam, width_count, self._sums[2], self._counts[2]))


def _abs_sum(a: np.ndarray, b: np.ndarray) -> float:
    """sum |a - b| with the difference taken in float64 (exact for float32 inputs)."""
    difference = np.subtract(a, b, dtype=np.float64)
    return float(np.abs(difference, out=difference).sum())


def seam_ratio(pixels: np.ndarray) -> tuple[float, float]:
    """(horizontal, vertical) seam ratios of an (H, W) or (H, W, C) array.

    Each is the mean absolute jump across the wrap seam (last column -> first column, last row ->
    first row) divided by the mean absolute jump between interior neighbours. About 1 for a map
    that tiles; much larger when the seam shows. A constant image gives 0. The means are summed
    in float64 over chunks of CHUNK_ROWS rows (``SeamSums``).
    """
    sums = SeamSums()
    sums.add_chunks(np.asarray(pixels))
    return sums.ratios()


def tiles(pixels: np.ndarray) -> bool:
    """Whether an (H, W) or (H, W, C) array tiles without a visible seam: both seam ratios at
    most SEAM_TOLERANCE."""
    return ratios_tile(*seam_ratio(pixels))


def ratios_tile(horizontal: float, vertical: float) -> bool:
    """``tiles`` from the two seam ratios (``seam_ratio``)."""
    return horizontal <= SEAM_TOLERANCE and vertical <= SEAM_TOLERANCE
