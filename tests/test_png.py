"""The two-core PNG band encoder writes standard PNGs every decoder reads bit-exactly."""

from __future__ import annotations

import zlib

import numpy as np
import pytest

from surfmaps import _png, io


def test_adler32_combine_matches_zlib():
    rng = np.random.default_rng(0)
    a = rng.integers(0, 256, 100_000, dtype=np.uint8).tobytes()
    b = rng.integers(0, 256, 77_777, dtype=np.uint8).tobytes()
    combined = _png.adler32_combine(zlib.adler32(a), zlib.adler32(b), len(b))
    assert combined == zlib.adler32(a + b)


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
@pytest.mark.parametrize("channels", [1, 2, 3, 4])
def test_many_bands_decode_bit_exactly(tmp_path, monkeypatch, dtype, channels):
    monkeypatch.setattr(_png, "_BAND_BYTES", 1000)  # force dozens of independently deflated bands
    top = np.iinfo(dtype).max
    codes = np.random.default_rng(1).integers(0, top + 1, (97, 61, channels)).astype(dtype)
    path = tmp_path / "bands.png"
    _png.write_png(str(path), codes, level=1)
    back = io.read_image(path)
    assert back.bits == np.dtype(dtype).itemsize * 8
    assert np.array_equal(io.quantize(back.pixels, back.bits), codes)


def test_the_stream_is_one_valid_zlib_stream(tmp_path, monkeypatch):
    monkeypatch.setattr(_png, "_BAND_BYTES", 500)
    codes = np.arange(40 * 30 * 3, dtype=np.uint32).reshape(40, 30, 3).astype(np.uint8)
    path = tmp_path / "z.png"
    _png.write_png(str(path), codes)
    data = path.read_bytes()
    stream, position = b"", 8
    while position < len(data):
        length = int.from_bytes(data[position:position + 4], "big")
        kind = data[position + 4:position + 8]
        payload = data[position + 8:position + 8 + length]
        crc = int.from_bytes(data[position + 8 + length:position + 12 + length], "big")
        assert zlib.crc32(kind + payload) == crc
        if kind == b"IDAT":
            stream += payload
        position += 12 + length
    raw = zlib.decompress(stream)  # checks the Adler-32 of the whole
    rows = np.frombuffer(raw, np.uint8).reshape(40, 1 + 30 * 3)
    assert (rows[:, 0] == 0).all() and np.array_equal(rows[:, 1:].reshape(40, 30, 3), codes)
