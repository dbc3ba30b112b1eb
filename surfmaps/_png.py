"""A fast writer of standard PNG files that compresses row bands on all cores.

Private to surfmaps.io. Why it exists: PNG encoding dominates the file-to-file pipeline (peers.md:
OpenImageIO's default settings take ~16 s for an 8192² RGBA8 map here). The deflate stream of a
PNG may be built from independently compressed pieces (as pigz does): each band of rows is
deflated on its own thread (zlib releases the GIL), ended with a sync flush so the pieces
concatenate into one valid stream, and the zlib Adler-32 of the whole is combined from the bands'.
The file is an ordinary PNG (filter type 0 on every row, 8 or 16 bits, gray/gray+alpha/RGB/RGBA)
that every decoder reads bit-exactly; tests read it back through OpenImageIO.
"""

from __future__ import annotations

import os
import struct
import zlib
from concurrent.futures import ThreadPoolExecutor

import numpy as np

_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_COLOR_TYPES = {1: 0, 2: 4, 3: 2, 4: 6}  # channels -> PNG colour type
_BAND_BYTES = 8 << 20  # rows per band chosen so a band holds about this many bytes
_ADLER_BASE = 65521


def _chunk(kind: bytes, payload: bytes) -> bytes:
    crc = zlib.crc32(payload, zlib.crc32(kind))
    return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", crc)


def adler32_combine(adler1: int, adler2: int, length2: int) -> int:
    """Adler-32 of A+B from adler32(A), adler32(B) and len(B) (zlib's adler32_combine)."""
    remainder = length2 % _ADLER_BASE
    sum1 = adler1 & 0xFFFF
    sum2 = (remainder * sum1) % _ADLER_BASE
    sum1 += (adler2 & 0xFFFF) + _ADLER_BASE - 1
    sum2 += ((adler1 >> 16) & 0xFFFF) + ((adler2 >> 16) & 0xFFFF) + _ADLER_BASE - remainder
    sum1 %= _ADLER_BASE
    sum2 %= _ADLER_BASE
    return sum1 | (sum2 << 16)


def _compress_band(raw: np.ndarray, level: int, last: bool) -> tuple[bytes, int, int]:
    data = memoryview(np.ascontiguousarray(raw)).cast("B")
    compressor = zlib.compressobj(level, zlib.DEFLATED, -15)
    body = compressor.compress(data) + compressor.flush(zlib.Z_FINISH if last else zlib.Z_SYNC_FLUSH)
    return body, zlib.adler32(data), len(data)


def write_png(path: str, samples: np.ndarray, *, level: int = 1, workers: int | None = None) -> None:
    """Write (H, W, C) uint8 or uint16 samples as a PNG file at ``path`` (not atomic by itself).

    level: zlib compression level 0..9. workers: threads (default: all cores).
    """
    if samples.dtype not in (np.uint8, np.uint16) or samples.ndim != 3:
        raise ValueError(f"PNG takes (H, W, C) uint8/uint16, not {samples.dtype} {samples.shape}")
    height, width, channels = samples.shape
    bit_depth = 8 if samples.dtype == np.uint8 else 16
    row_bytes = width * channels * (bit_depth // 8)
    # Each row is a filter-type byte (0 = None) followed by the big-endian samples.
    rows = np.zeros((height, 1 + row_bytes), dtype=np.uint8)
    if bit_depth == 8:
        rows[:, 1:] = samples.reshape(height, row_bytes)
    else:
        rows[:, 1:] = samples.astype(">u2").view(np.uint8).reshape(height, row_bytes)
    rows_per_band = max(1, _BAND_BYTES // (1 + row_bytes))
    starts = list(range(0, height, rows_per_band))
    workers = workers or os.cpu_count() or 1
    with ThreadPoolExecutor(max_workers=workers) as pool:
        pieces = list(pool.map(
            lambda start: _compress_band(rows[start:start + rows_per_band], level,
                                         start == starts[-1]),
            starts,
        ))
    adler = 1
    for _, band_adler, band_length in pieces:
        adler = adler32_combine(adler, band_adler, band_length)
    header = struct.pack(">IIBBBBB", width, height, bit_depth, _COLOR_TYPES[channels], 0, 0, 0)
    with open(path, "wb") as handle:
        handle.write(_SIGNATURE)
        handle.write(_chunk(b"IHDR", header))
        # zlib header: deflate, 32 KiB window, "fastest" flag; checked with FCHECK.
        handle.write(_chunk(b"IDAT", b"\x78\x01"))
        for body, _, _ in pieces:
            handle.write(_chunk(b"IDAT", body))
        handle.write(_chunk(b"IDAT", struct.pack(">I", adler)))
        handle.write(_chunk(b"IEND", b""))
