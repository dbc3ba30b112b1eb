"""A fast writer of standard PNG files: filtered rows, deflated in bands on all cores.

The encoder of the PNG row of surfmaps.files.formats. Why it exists: PNG encoding dominated the file-to-file pipeline
(OpenImageIO's default settings and the zlib writer before this one: ARCHITECTURE.md, "How it runs fast").
Two things make it fast and small:

* Row filters (PNG spec §9). Every row gets one of the five PNG filter types (None, Sub, Up,
  Average, Paeth), chosen per group of ``_GROUP_ROWS`` rows by libpng's heuristic (the smallest
  sum of |byte as signed|) measured on one sampled row of the group (on every row at levels ≥ 4),
  computed with vectorised numpy passes over cache-sized tiles.
* The deflate engine. Levels 1-3 use Intel ISA-L (``isal.isal_zlib``, levels 1-3), ~10× faster
  than zlib level 1 at a ratio near zlib level 6 (level 1, the default, and 2 compress alike
  here; 3 is about 2× slower and seldom smaller); levels 4-9 use the standard library's zlib at
  that level with every row's filter chosen on the row itself, as libpng does (level 6 gives
  libpng's size; 9 the smallest, on very smooth maps ~5 % under it, ~10× slower than level 1);
  level 0 stores the rows uncompressed.

The deflate stream of a PNG may be built from independently compressed pieces (as pigz does):
each band of rows is filtered and deflated on its own thread (ISA-L, zlib and numpy release the
GIL), ended with a sync flush so the pieces concatenate into one valid stream, and the zlib
Adler-32 of the whole is combined from the bands'. The file is an ordinary PNG (8 or 16 bits,
gray/gray+alpha/RGB/RGBA, no interlace) that every decoder reads bit-exactly; tests read it back
through OpenImageIO (libpng), OpenCV's own libpng, Pillow and an independent unfilter.
"""

from __future__ import annotations

import os
import struct
import threading
import zlib
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from isal import isal_zlib

#: The eight bytes every PNG file starts with (PNG spec §5.2).
SIGNATURE = b"\x89PNG\r\n\x1a\n"
_COLOR_TYPES = {1: 0, 2: 4, 3: 2, 4: 6}  # channels -> PNG colour type
_BAND_BYTES = 8 << 20  # rows per band chosen so a band holds about this many bytes
_TILE_BYTES = 64 << 10  # filters run on tiles of about this size (they stay in the L2 cache)
_GROUP_ROWS = 16  # rows that share one filter type, chosen on one sampled row at levels 1-3
#: At levels 1-3 a sampled row longer than this is costed on _COST_WINDOWS evenly spaced windows
#: of these bytes in all (not the whole row): the choice costs a quarter of the time on an 8192²
#: RGBA8 map, where it was a fifth of the encode, and picks the same types on rows whose
#: statistics do not change along the row.
_COST_BYTES = 8 << 10
_COST_WINDOWS = 4
_ADLER_BASE = 65521

#: Filter type codes of the PNG specification, §9.2.
NONE, SUB, UP, AVERAGE, PAETH = range(5)
LEVELS = range(10)
DEFAULT_LEVEL = 1


def _crc(kind: bytes, payload: bytes) -> int:
    return isal_zlib.crc32(payload, isal_zlib.crc32(kind))


def _write_chunk(handle, kind: bytes, payload: bytes, crc: int | None = None) -> None:
    """One PNG chunk: length, type, data, CRC-32 of type + data (PNG spec §5.3)."""
    handle.write(struct.pack(">I", len(payload)) + kind)
    handle.write(payload)
    handle.write(struct.pack(">I", _crc(kind, payload) if crc is None else crc))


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


def filter_tile(kind: int, cur: np.ndarray, left: np.ndarray, up: np.ndarray,
                upleft: np.ndarray, out: np.ndarray) -> None:
    """Apply PNG filter ``kind`` to a tile of row bytes (PNG spec §9.2), writing ``out``.

    All arguments are (n, w) uint8 views of the same shape: ``cur`` the bytes x being filtered,
    ``left`` the byte one pixel to the left (a), ``up`` the byte above (b), ``upleft`` (c);
    bytes outside the image are 0. Arithmetic is modulo 256 as the spec requires:
    Sub x - a, Up x - b, Average x - floor((a + b) / 2), Paeth x - PaethPredictor(a, b, c).
    """
    if kind == NONE:
        np.copyto(out, cur)
    elif kind == SUB:
        np.subtract(cur, left, out=out)
    elif kind == UP:
        np.subtract(cur, up, out=out)
    elif kind == AVERAGE:
        # floor((a + b) / 2) without overflow: (a & b) + ((a ^ b) >> 1).
        mean = np.bitwise_xor(left, up)
        mean >>= 1
        mean += np.bitwise_and(left, up)
        np.subtract(cur, mean, out=out)
    else:
        np.subtract(cur, _paeth_predictor(left, up, upleft), out=out)


def _paeth_predictor(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """PaethPredictor(a, b, c) of PNG spec §9.4 in 8-bit arithmetic, bit-exact.

    With p = a + b - c the spec compares pa = |p - a| = |b - c|, pb = |p - b| = |a - c| and
    pc = |p - c| = |(a - c) + (b - c)|, and picks a if pa <= pb and pa <= pc, else b if
    pb <= pc, else c. When a - c and b - c have the same sign, pc = pa + pb is never the
    smallest, so pa <= pc and pb <= pc hold; otherwise pc = |pa - pb|, which fits in 8 bits.
    """
    pa = np.maximum(b, c)
    pa -= np.minimum(b, c)
    pb = np.maximum(a, c)
    pb -= np.minimum(a, c)
    pc = np.maximum(pa, pb)
    pc -= np.minimum(pa, pb)
    same_sign = np.greater_equal(a, c) == np.greater_equal(b, c)
    take_b = np.less_equal(pb, pc)
    take_b |= same_sign
    take_a = np.less_equal(pa, pc)
    take_a |= same_sign
    take_a &= np.less_equal(pa, pb)
    predicted = np.where(take_b, b, c)
    np.copyto(predicted, a, where=take_a)
    return predicted


def _copy_samples(target: np.ndarray, samples: np.ndarray) -> None:
    """Samples (..., C) uint8/uint16 into the row bytes ``target`` (16 bits big-endian)."""
    if samples.dtype == np.uint8:
        np.copyto(target, samples.reshape(target.shape))
    else:
        np.copyto(target.view(">u2").reshape(samples.shape), samples)


class _Rows:
    """The image's row bytes with a zero row above and ``bpp`` zero bytes on the left, so that
    the left, up and up-left neighbours of any tile are plain views (no edge cases)."""

    def __init__(self, samples: np.ndarray, first_row: int = 0):
        height, width, channels = samples.shape
        self.first_row = first_row  # the image row of row 0 (for tests that follow image rows)
        self.bpp = channels * samples.dtype.itemsize
        self.row_bytes = width * self.bpp
        self.height = height
        self.padded = np.zeros((height + 1, self.bpp + self.row_bytes), np.uint8)

    def fill(self, samples: np.ndarray, start: int, stop: int) -> None:
        """Copy rows start..stop of the samples in (big-endian for 16 bits, PNG spec §7.1)."""
        _copy_samples(self.padded[1 + start:1 + stop, self.bpp:], samples[start:stop])

    def fill_above(self, row: np.ndarray) -> None:
        """Set the row above the first one (a (W, C) row of samples; zeros by default)."""
        _copy_samples(self.padded[0, self.bpp:], row)

    def tiles(self, start: int, stop: int):
        """(row0, row1, col0, col1) tiles of about _TILE_BYTES covering rows start..stop."""
        rows = max(1, _TILE_BYTES // self.row_bytes)
        cols = self.row_bytes if rows > 1 else _TILE_BYTES
        for row0 in range(start, stop, rows):
            row1 = min(stop, row0 + rows)
            for col0 in range(0, self.row_bytes, cols):
                yield row0, row1, col0, min(self.row_bytes, col0 + cols)

    def views(self, row0: int, row1: int, col0: int, col1: int):
        """cur, left, up, upleft views of the tile (rows row0..row1, byte columns col0..col1)."""
        p, bpp = self.padded, self.bpp
        return (p[1 + row0:1 + row1, bpp + col0:bpp + col1], p[1 + row0:1 + row1, col0:col1],
                p[row0:row1, bpp + col0:bpp + col1], p[row0:row1, col0:col1])


def choose_filters(rows: _Rows, start: int, stop: int, every_row: bool) -> np.ndarray:
    """Filter type per row of rows start..stop, (stop - start,) uint8.

    Rows are taken in groups of _GROUP_ROWS; each group gets the type whose output has the
    smallest cost on one sampled row of it (its middle row), or, with every_row, each row its
    own best type (libpng's adaptive filtering). The cost is libpng's heuristic: the sum of
    |byte read as a signed 8-bit number| = min(v, 256 - v). Ties go to the lower type number.
    """
    count = stop - start
    group = 1 if every_row else _GROUP_ROWS
    firsts = np.arange(0, count, group)
    samples = start + np.minimum(count - 1, firsts + group // 2)
    costs = np.zeros((5, len(samples)), np.uint64)
    windows = _cost_windows(rows.row_bytes, every_row)
    per_block = max(1, _TILE_BYTES // sum(col1 - col0 for col0, col1 in windows))
    padded, bpp = rows.padded, rows.bpp
    for first in range(0, len(samples), per_block):
        picked = samples[first:first + per_block]
        for col0, col1 in windows:
            # Copies of the sampled rows' tile and its neighbours (fancy indexing).
            views = (padded[1 + picked, bpp + col0:bpp + col1], padded[1 + picked, col0:col1],
                     padded[picked, bpp + col0:bpp + col1], padded[picked, col0:col1])
            out = np.empty_like(views[0])
            for kind in range(5):
                filter_tile(kind, *views, out)
                costs[kind, first:first + len(picked)] += _filter_cost(out)
    best = np.argmin(costs, axis=0).astype(np.uint8)  # argmin takes the first of equal costs
    return np.repeat(best, group)[:count]


def _filter_cost(filtered: np.ndarray) -> np.ndarray:
    """libpng's cost of each row of filtered bytes (n, w): the sum of |byte as int8|, uint64."""
    return np.minimum(filtered, np.negative(filtered)).sum(axis=1, dtype=np.uint64)


def _cost_windows(row_bytes: int, every_row: bool) -> list[tuple[int, int]]:
    """Byte ranges of a sampled row that the filter choice is costed on: the whole row in
    tiles of at most _TILE_BYTES, or (sampled rows longer than _COST_BYTES) _COST_WINDOWS
    evenly spaced windows of _COST_BYTES in all."""
    if every_row or row_bytes <= _COST_BYTES:
        cols = min(row_bytes, _TILE_BYTES)
        return [(col0, min(row_bytes, col0 + cols)) for col0 in range(0, row_bytes, cols)]
    width = _COST_BYTES // _COST_WINDOWS
    spacing = (row_bytes - width) / (_COST_WINDOWS - 1)
    return [(round(k * spacing), round(k * spacing) + width) for k in range(_COST_WINDOWS)]


def _deflater(level: int):
    if level == 0:
        return zlib.compressobj(0, zlib.DEFLATED, -15), zlib.Z_SYNC_FLUSH, zlib.Z_FINISH
    if level <= 3:
        return (isal_zlib.compressobj(level, isal_zlib.DEFLATED, -15), isal_zlib.Z_SYNC_FLUSH,
                isal_zlib.Z_FINISH)
    return zlib.compressobj(level, zlib.DEFLATED, -15), zlib.Z_SYNC_FLUSH, zlib.Z_FINISH


def _encode_band(samples: np.ndarray, above: np.ndarray | None, level: int,
                 last: bool, first_row: int = 0) -> tuple[bytes, int, int, int]:
    """Filter and deflate one band of rows: (deflate piece, CRC-32 of it as an IDAT chunk,
    Adler-32 of the filtered bytes, their count).

    samples: (n, W, C) the band's rows; above: the image row just above them, (W, C) (zeros
    for the image's first row, as the PNG spec defines it), or None when that row is not known
    yet (a band encoded before the one above it, ``PngBands``): the band's first row then takes
    filter None or Sub, which do not read the row above. last: the final band (Z_FINISH).
    first_row: the image row of the band's first row.
    """
    rows = _Rows(samples, first_row)
    rows.fill(samples, 0, len(samples))
    if above is not None:
        rows.fill_above(above)
    count = len(samples)
    if level == 0:
        band = _unfiltered(rows)
    else:
        band = np.empty((count, 1 + rows.row_bytes), np.uint8)
        kinds = choose_filters(rows, 0, count, every_row=level >= 4)
        if above is None and kinds[0] not in (NONE, SUB):
            kinds[0] = _cheaper_of(rows, 0, (NONE, SUB))
        band[:, 0] = kinds
        # Runs of rows that share a type: the one-pass types filter a run at once, Average and
        # Paeth (several passes each) go tile by tile so their temporaries stay in cache.
        edges = [0, *(np.flatnonzero(np.diff(kinds)) + 1).tolist(), len(kinds)]
        for first, end in zip(edges[:-1], edges[1:]):
            kind = int(kinds[first])
            tiles = ([(first, end, 0, rows.row_bytes)] if kind <= UP else rows.tiles(first, end))
            for row0, row1, col0, col1 in tiles:
                filter_tile(kind, *rows.views(row0, row1, col0, col1),
                            band[row0:row1, 1 + col0:1 + col1])
    data = memoryview(band).cast("B")
    compressor, sync, finish = _deflater(level)
    body = compressor.compress(data) + compressor.flush(finish if last else sync)
    return body, _crc(b"IDAT", body), isal_zlib.adler32(data), len(data)


def _unfiltered(rows: "_Rows") -> np.ndarray:
    """Every row of ``rows`` with filter type None: (n, 1 + row bytes) uint8."""
    band = np.empty((rows.height, 1 + rows.row_bytes), np.uint8)
    band[:, 0] = NONE
    band[:, 1:] = rows.padded[1:, rows.bpp:]
    return band


def _cheaper_of(rows: "_Rows", row: int, kinds: tuple[int, ...]) -> int:
    """The filter type among ``kinds`` with the smallest libpng cost on one row."""
    views = rows.views(row, row + 1, 0, rows.row_bytes)
    out = np.empty_like(views[0])
    costs = []
    for kind in kinds:
        filter_tile(kind, *views, out)
        costs.append(int(_filter_cost(out)[0]))
    return kinds[int(np.argmin(costs))]


def rows_per_band(width: int, channels: int, dtype) -> int:
    """Rows in each independently deflated band of a (., width, channels) image: about
    _BAND_BYTES of row bytes (at least one row)."""
    return max(1, _BAND_BYTES // (1 + width * channels * np.dtype(dtype).itemsize))


def _check_samples(samples: np.ndarray) -> None:
    if samples.dtype not in (np.uint8, np.uint16) or samples.ndim != 3:
        raise ValueError(f"PNG takes (H, W, C) uint8/uint16, not {samples.dtype} {samples.shape}")


def _check_level(level: int) -> None:
    if level not in LEVELS:
        raise ValueError(f"PNG level must be 0..9, not {level!r}")


def write_png(path: str, samples: np.ndarray, *, level: int = DEFAULT_LEVEL,
              workers: int | None = None, srgb: bool = False) -> None:
    """Write (H, W, C) uint8 or uint16 samples as a PNG file at ``path`` (not atomic by itself).

    level: 0 (stored) .. 9; 1-3 deflate with ISA-L, 4-9 with zlib (see the module docstring).
    workers: threads (default: all cores). srgb: the samples are sRGB-encoded colour (a picture
    for display): the file says so with an sRGB chunk and the gAMA chunk the PNG spec (§11.3.3.5)
    asks to go with it; without, no colour chunk (maps are linear data).
    """
    _check_samples(samples)
    _check_level(level)
    height, width, channels = samples.shape
    step = rows_per_band(width, channels, samples.dtype)
    bands = [(start, min(height, start + step)) for start in range(0, height, step)]
    top = np.zeros(samples.shape[1:], samples.dtype)  # the zero row above the image (spec §9.2)

    def encode(band):
        start, stop = band
        return _encode_band(samples[start:stop], samples[start - 1] if start else top, level,
                            stop == height, start)

    with ThreadPoolExecutor(max_workers=workers or os.cpu_count() or 1) as pool, \
            open(path, "wb") as handle:
        _write_stream(handle, samples.shape, samples.dtype, level, pool.map(encode, bands),
                      srgb)


def _write_stream(handle, shape, dtype, level: int, pieces, srgb: bool = False) -> None:
    """Signature, IHDR, the zlib stream from band pieces (in order; an iterator may still be
    producing later ones while earlier ones are written), its Adler-32, IEND."""
    _write_head(handle, shape, dtype, level, srgb)
    written = []
    for body, crc, band_adler, band_length in pieces:
        _write_chunk(handle, b"IDAT", body, crc)
        written.append((b"", crc, band_adler, band_length))
    _write_tail(handle, written)


#: sRGB chunk data: rendering intent 0 (perceptual); gAMA: 1/2.2 × 100000, the value the PNG
#: spec (§11.3.3.5) gives for an sRGB image.
SRGB_INTENT = b"\x00"
SRGB_GAMMA = 45455


def _write_head(handle, shape, dtype, level: int, srgb: bool = False) -> None:
    """Signature, IHDR (then sRGB and gAMA when ``srgb``) and the zlib stream's header (its own
    IDAT chunk)."""
    height, width, channels = shape
    bit_depth = 8 if np.dtype(dtype) == np.uint8 else 16
    header = struct.pack(">IIBBBBB", width, height, bit_depth, _COLOR_TYPES[channels], 0, 0, 0)
    handle.write(SIGNATURE)
    _write_chunk(handle, b"IHDR", header)
    if srgb:
        _write_chunk(handle, b"sRGB", SRGB_INTENT)
        _write_chunk(handle, b"gAMA", struct.pack(">I", SRGB_GAMMA))
    _write_chunk(handle, b"IDAT", _zlib_header(level))


def _write_tail(handle, pieces) -> None:
    """The zlib stream's Adler-32 (combined from the pieces' own, in order) and IEND."""
    adler = 1
    for _, _, band_adler, band_length in pieces:
        adler = adler32_combine(adler, band_adler, band_length)
    _write_chunk(handle, b"IDAT", struct.pack(">I", adler))
    _write_chunk(handle, b"IEND", b"")


class PngBands:
    """A PNG encoded band by band in any order, on any threads, written as it goes.

    For pipelines that produce an image's row bands out of order (a band whose rows need the
    whole map, such as the first one of a wrapped filter, comes last). ``band_ranges`` are the
    (start, stop) rows of each band; ``encode(index, samples)`` filters and deflates band
    ``index`` (samples (stop - start, W, C) of the writer's dtype; safe to call from several
    threads for different bands). Each band's first row takes filter None or Sub (the row above
    may not exist yet), except the image's first row, so the bytes do not depend on the order
    bands finish in.

    Writing: ``write(path)`` once every band is encoded; or ``open(path)`` first, and each band
    goes to the file as soon as it and the bands before it are encoded, and ``close()`` ends
    the file. ``lead_rows``: band 0 is the first lead_rows rows alone, stored (deflate's
    uncompressed blocks, filter None), so its size is known before it is encoded and the file
    leaves a hole of that size for it: everything after it can be written while it waits
    (a wrapped filter's first rows read the map's last rows).
    """

    def __init__(self, height: int, width: int, channels: int, dtype, *,
                 level: int = DEFAULT_LEVEL, band_rows: int | None = None, lead_rows: int = 0):
        _check_level(level)
        if channels not in _COLOR_TYPES or np.dtype(dtype) not in (np.uint8, np.uint16):
            raise ValueError(f"PNG takes 1-4 channels of uint8/uint16, not {channels} {dtype}")
        self.shape = (height, width, channels)
        self.dtype = np.dtype(dtype)
        self.level = level
        step = band_rows or rows_per_band(width, channels, dtype)
        self._lead = lead_rows if 0 < lead_rows < height else 0
        starts = ([0] if self._lead else []) + list(range(self._lead, height, step))
        self.band_ranges = list(zip(starts, starts[1:] + [height]))
        self._pieces: list = [None] * len(self.band_ranges)
        self._lock = threading.Lock()
        self._handle = None
        self._hole = self._body = self._next = 0

    def encode(self, index: int, samples: np.ndarray) -> None:
        start, stop = self.band_ranges[index]
        expected = (stop - start,) + self.shape[1:]
        if samples.shape != expected or samples.dtype != self.dtype:
            raise ValueError(f"band {index} must be {expected} {self.dtype}, not "
                             f"{samples.shape} {samples.dtype}")
        if index == 0 and self._lead:
            piece = _stored_band(samples)
        else:
            above = np.zeros(self.shape[1:], self.dtype) if start == 0 else None
            piece = _encode_band(samples, above, self.level, stop == self.shape[0], start)
        with self._lock:
            self._pieces[index] = piece
            self._write_ready()

    def open(self, path: str) -> None:
        """Start the file at ``path`` (not atomic by itself); bands are written as they come."""
        self._handle = open(path, "wb")
        _write_head(self._handle, self.shape, self.dtype, self.level)
        self._hole = self._handle.tell()
        if self._lead:
            lead_bytes = self._lead * (1 + self.shape[1] * self.shape[2] * self.dtype.itemsize)
            self._handle.seek(self._hole + 12 + _stored_size(lead_bytes))
        self._body = self._handle.tell()
        self._next = 1 if self._lead else 0
        with self._lock:
            self._write_ready()

    def reset(self) -> None:
        """Forget every band (to encode them all again): the open file goes back to its head."""
        with self._lock:
            self._pieces = [None] * len(self.band_ranges)
            if self._handle is not None:
                self._handle.seek(self._body)
                self._handle.truncate()
                self._next = 1 if self._lead else 0

    def close(self) -> None:
        """End the open file: the stored lead band into its hole, the Adler-32, IEND."""
        handle = self._handle
        with self._lock:
            self._write_ready()
            self._check_complete()
            if self._lead:
                handle.seek(self._hole)
                _write_chunk(handle, b"IDAT", self._pieces[0][0], self._pieces[0][1])
                handle.seek(0, os.SEEK_END)
            _write_tail(handle, self._pieces)
            self._handle = None
        handle.close()

    def abort(self) -> None:
        """Close the open file, unfinished (its caller removes it)."""
        if self._handle is not None:
            self._handle.close()
            self._handle = None

    def write(self, path: str) -> None:
        """Write the PNG file at ``path`` (not atomic by itself); every band must be encoded."""
        self._check_complete()
        self.open(path)
        self.close()

    def _check_complete(self) -> None:
        missing = [k for k, piece in enumerate(self._pieces) if piece is None]
        if missing:
            raise ValueError(f"bands {missing[:5]} of {len(self._pieces)} are not encoded")

    def _write_ready(self) -> None:
        """Write the encoded bands that follow the ones written (the lock is held)."""
        if self._handle is None:
            return
        while self._next < len(self._pieces) and self._pieces[self._next] is not None:
            body, crc, adler, length = self._pieces[self._next]
            _write_chunk(self._handle, b"IDAT", body, crc)
            self._pieces[self._next] = (b"", crc, adler, length)  # the bytes are in the file
            self._next += 1
        self._handle.flush()  # to the OS now, not when a buffer fills


def _stored_size(length: int) -> int:
    """Bytes of ``length`` bytes in deflate's stored blocks (RFC 1951 §3.2.4): 5 per block."""
    return length + 5 * -(-length // _STORED_BLOCK)


_STORED_BLOCK = 65535


def _stored_band(samples: np.ndarray) -> tuple[bytes, int, int, int]:
    """A band as _encode_band returns it, in stored (uncompressed, non-final) deflate blocks,
    filter None on every row: its size depends only on its shape (``_stored_size``)."""
    rows = _Rows(samples)
    rows.fill(samples, 0, len(samples))
    data = _unfiltered(rows).tobytes()
    blocks = []
    for start in range(0, len(data), _STORED_BLOCK):
        block = data[start:start + _STORED_BLOCK]
        blocks.append(struct.pack("<BHH", 0, len(block), len(block) ^ 0xFFFF) + block)
    body = b"".join(blocks)
    return body, _crc(b"IDAT", body), isal_zlib.adler32(data), len(data)


def _zlib_header(level: int) -> bytes:
    """CMF/FLG of RFC 1950: deflate with a 32 KiB window; FLEVEL says fastest/fast/default/best
    (informative only); FCHECK makes the 16-bit value a multiple of 31."""
    flevel = 0 if level <= 1 else 1 if level <= 5 else 2 if level == 6 else 3
    cmf = 0x78
    flg = flevel << 6
    flg += (31 - ((cmf << 8) + flg) % 31) % 31
    return bytes((cmf, flg))
