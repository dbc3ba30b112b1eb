"""The PNG band encoder writes standard PNGs every decoder reads bit-exactly, with filters and
levels that make it smaller than the unfiltered writer it replaced."""

from __future__ import annotations

import os
import zlib

import cv2
import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import UsageError
from surfmaps.files import images, png
from surfmaps.maps import normals, packing

from conftest import SAMPLES


def test_adler32_combine_matches_zlib():
    rng = np.random.default_rng(0)
    a = rng.integers(0, 256, 100_000, dtype=np.uint8).tobytes()
    b = rng.integers(0, 256, 77_777, dtype=np.uint8).tobytes()
    combined = png.adler32_combine(zlib.adler32(a), zlib.adler32(b), len(b))
    assert combined == zlib.adler32(a + b)


def _spec_filter(kind: int, x: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray):
    """PNG spec §9.2-9.4 written out literally in int32 (p = a + b - c and its three distances)."""
    x, a, b, c = (v.astype(np.int32) for v in (x, a, b, c))
    p = a + b - c
    pa, pb, pc = np.abs(p - a), np.abs(p - b), np.abs(p - c)
    paeth = np.where((pa <= pb) & (pa <= pc), a, np.where(pb <= pc, b, c))
    predictor = [0 * x, a, b, (a + b) // 2, paeth][kind]
    return ((x - predictor) % 256).astype(np.uint8)


@pytest.mark.parametrize("kind", range(5))
def test_each_filter_follows_the_spec(kind):
    rng = np.random.default_rng(kind)
    x, a, b, c = (rng.integers(0, 256, (6, 5000), dtype=np.uint8) for _ in range(4))
    # Ties between the Paeth distances, equal neighbours and extremes are where orders matter.
    b[:, ::3] = c[:, ::3]
    a[:, 1::4] = c[:, 1::4]
    a[:, 2::5] = b[:, 2::5]
    x[0], a[1], b[2], c[3] = 0, 255, 0, 255
    out = np.empty_like(x)
    png.filter_tile(kind, x, a, b, c, out)
    assert np.array_equal(out, _spec_filter(kind, x, a, b, c))


def _unfilter(raw: bytes, height: int, row_bytes: int, bpp: int) -> np.ndarray:
    """Independent decoder of filtered rows (PNG spec §9), one byte at a time."""
    rows = np.frombuffer(raw, np.uint8).reshape(height, 1 + row_bytes)
    out = np.zeros((height + 1, bpp + row_bytes), np.int64)  # zero row above, zero bytes left
    for r in range(height):
        kind = int(rows[r, 0])
        for i in range(row_bytes):
            x = int(rows[r, 1 + i])
            a, b, c = int(out[r + 1, i]), int(out[r, bpp + i]), int(out[r, i])
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            paeth = a if pa <= pb and pa <= pc else b if pb <= pc else c
            out[r + 1, bpp + i] = (x + [0, a, b, (a + b) // 2, paeth][kind]) % 256
    return out[1:, bpp:].astype(np.uint8)


def _idat_stream(data: bytes) -> tuple[bytes, bytes]:
    """(IHDR payload, concatenated IDAT payloads); every chunk's CRC is checked."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    header, stream, position = b"", b"", 8
    while position < len(data):
        length = int.from_bytes(data[position:position + 4], "big")
        kind = data[position + 4:position + 8]
        payload = data[position + 8:position + 8 + length]
        crc = int.from_bytes(data[position + 8 + length:position + 12 + length], "big")
        assert zlib.crc32(kind + payload) == crc
        if kind == b"IHDR":
            header = payload
        elif kind == b"IDAT":
            stream += payload
        position += 12 + length
    return header, stream


def _decoded_by_every_reader(path, shape):
    """The samples as OpenImageIO (libpng), OpenCV (its own libpng) and Pillow decode them."""
    channels = shape[2]
    oiio = images.read_image(path)
    yield "oiio", images.quantize(oiio.pixels, oiio.bits)
    cv = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)  # BGR(A); gray+alpha comes as BGRA
    cv = cv.reshape(shape[0], shape[1], -1)
    order = {1: [0], 2: [0, 3], 3: [2, 1, 0], 4: [2, 1, 0, 3]}[channels]
    yield "opencv", cv[..., order]
    image_module = pytest.importorskip("PIL.Image")
    with image_module.open(path) as pil:
        if oiio.bits == 8:  # Pillow keeps 16-bit files only as one gray channel
            yield "pillow", np.asarray(pil).reshape(shape)


@pytest.fixture
def cycling_filters(monkeypatch):
    """Rows take the five filter types in turn (0, 1, 2, 3, 4, 0, ...), tiles are tiny and split
    rows, bands are short: every type, every switch between types, every tile edge is written."""
    monkeypatch.setattr(png, "choose_filters",
                        lambda rows, start, stop, every_row:
                        ((rows.first_row + np.arange(start, stop)) % 5).astype(np.uint8))
    monkeypatch.setattr(png, "_TILE_BYTES", 40)
    monkeypatch.setattr(png, "_BAND_BYTES", 700)


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
@pytest.mark.parametrize("channels", [1, 2, 3, 4])
def test_every_filter_type_decodes_bit_exactly(tmp_path, cycling_filters, dtype, channels):
    top = np.iinfo(dtype).max
    rng = np.random.default_rng(channels)
    codes = rng.integers(0, top + 1, (23, 19, channels)).astype(dtype)
    codes[5:12, :8] = codes[5:6, :8]  # smooth patches where the predictors differ from noise
    path = tmp_path / "f.png"
    png.write_png(str(path), codes, level=2)
    header, stream = _idat_stream(path.read_bytes())
    raw = zlib.decompress(stream)  # one valid zlib stream: header check, Adler-32 of the whole
    bpp = channels * codes.itemsize
    assert list(np.frombuffer(raw, np.uint8)[::1 + 19 * bpp]) == [r % 5 for r in range(23)]
    big_endian = codes.astype(f">u{codes.itemsize}").view(np.uint8).reshape(23, -1)
    assert np.array_equal(_unfilter(raw, 23, 19 * bpp, bpp), big_endian)
    for reader, decoded in _decoded_by_every_reader(path, codes.shape):
        assert np.array_equal(decoded, codes), reader


@pytest.mark.parametrize("level", png.LEVELS)
def test_every_level_decodes_bit_exactly(tmp_path, monkeypatch, level):
    monkeypatch.setattr(png, "_BAND_BYTES", 1000)  # dozens of independently deflated bands
    rng = np.random.default_rng(level)
    codes = rng.integers(0, 65536, (97, 61, 4)).astype(np.uint16)
    codes[:, 30:] = codes[:, 30:31] + np.arange(31, dtype=np.uint16)[:, None]  # smooth half
    path = tmp_path / "l.png"
    png.write_png(str(path), codes, level=level)
    _, stream = _idat_stream(path.read_bytes())
    zlib.decompress(stream)
    for reader, decoded in _decoded_by_every_reader(path, codes.shape):
        assert np.array_equal(decoded, codes), reader


def test_level_zero_stores_the_rows_unfiltered(tmp_path):
    codes = np.random.default_rng(3).integers(0, 256, (40, 30, 3)).astype(np.uint8)
    path = tmp_path / "z.png"
    png.write_png(str(path), codes, level=0)
    rows = np.frombuffer(zlib.decompress(_idat_stream(path.read_bytes())[1]), np.uint8)
    rows = rows.reshape(40, 1 + 30 * 3)
    assert (rows[:, 0] == png.NONE).all() and np.array_equal(rows[:, 1:].reshape(codes.shape),
                                                              codes)


def _libpng_cost(filtered: np.ndarray) -> int:
    """Sum of |byte as a signed 8-bit number|, computed here in int64."""
    values = filtered.astype(np.int64)
    return int(np.minimum(values, 256 - values).sum())


@pytest.mark.parametrize("every_row", [False, True])
def test_each_group_gets_the_cheapest_type_of_its_sampled_row(monkeypatch, every_row):
    monkeypatch.setattr(png, "_TILE_BYTES", 64)  # costs summed over several column tiles
    rng = np.random.default_rng(6)
    row, col = np.mgrid[0:70, 0:50]
    codes = np.stack([(row * 3 + col) % 256, rng.integers(0, 256, row.shape),
                      np.where(row < 35, col, 7)], -1).astype(np.uint8)
    codes[40:55] = codes[40:41]  # identical rows
    rows = png._Rows(codes)
    rows.fill(codes, 0, 70)
    choice = png.choose_filters(rows, 10, 70, every_row)
    group = 1 if every_row else png._GROUP_ROWS
    padded = rows.padded
    for first in range(0, 60, group):
        sample = 10 + min(59, first + group // 2)
        x, a = padded[1 + sample, 3:], padded[1 + sample, :-3]
        b, c = padded[sample, 3:], padded[sample, :-3]
        costs = [_libpng_cost(_spec_filter(kind, x, a, b, c)) for kind in range(5)]
        assert (choice[first:first + group] == int(np.argmin(costs))).all(), (first, costs)


@pytest.mark.parametrize("every_row", [False, True])
def test_mixed_stripes_get_paeth_and_repeated_rows_get_up(every_row):
    # Left half: each row one random value (Sub's case); right half: every row the same noise
    # (Up's case). Paeth picks the left neighbour on the left and the upper one on the right, so
    # only it leaves zeros across the whole row.
    rng = np.random.default_rng(7)
    plane = np.empty((64, 200, 1), np.uint8)
    plane[:, :100] = rng.integers(0, 256, (64, 1, 1))
    plane[:, 100:] = rng.integers(0, 256, (1, 100, 1))
    # Identical noisy rows: Up and Paeth both leave zeros; ties go to the lower type (Up).
    repeated = np.repeat(np.random.default_rng(4).integers(0, 256, (1, 200, 1)), 64, axis=0)
    for codes, expected in ((plane, png.PAETH), (repeated.astype(np.uint8), png.UP)):
        rows = png._Rows(codes)
        rows.fill(codes, 0, 64)
        # Row 0 lies under the zero row, where Up equals None and Paeth equals Sub: skip it.
        assert (png.choose_filters(rows, 0, 64, every_row)[1:] == expected).all()


def test_default_level_is_smaller_than_the_unfiltered_zlib_writer(tmp_path):
    # The writer this replaced: filter type None on every row, zlib level 1 (the old default).
    height, _ = images.read_height(SAMPLES / "bricks_height.png")
    packed = packing.height_to_packed(height, normals.NormalOptions(), bits=8)
    rows = np.zeros((packed.shape[0], 1 + packed.shape[1] * 4), np.uint8)
    rows[:, 1:] = packed.reshape(packed.shape[0], -1)
    old_idat = len(zlib.compress(rows.tobytes(), 1))
    path = tmp_path / "p.png"
    images.write_image(path, packed, bits=8)
    assert os.path.getsize(path) < 0.8 * old_idat  # 0.59 when this test was written


def test_write_image_rejects_a_level_out_of_range(tmp_path):
    with pytest.raises(UsageError, match="0 to 9"):
        images.write_image(tmp_path / "x.png", np.zeros((2, 2)), png_compression=10)
    assert not os.listdir(tmp_path)


def test_png_level_option_reaches_the_file(tmp_path):
    height = tmp_path / "h.png"
    images.write_image(height, np.random.default_rng(5).random((40, 40)).astype(np.float32), bits=16)
    sizes = {}
    for level in (0, 9):
        out = tmp_path / f"n{level}.png"
        result = CliRunner().invoke(cli, ["normal", str(height), "-o", str(out), "--png-level",
                                          str(level), "-q"], catch_exceptions=False)
        assert result.exit_code == 0, result.output
        sizes[level] = os.path.getsize(out)
    assert sizes[0] >= 40 * (1 + 40 * 3) > sizes[9]  # stored rows hold every byte; 9 deflates
    bad = CliRunner().invoke(cli, ["normal", str(height), "-o", str(tmp_path / "x.png"),
                                   "--png-level", "10"])
    assert bad.exit_code == 2 and "--png-level" in bad.output
