"""Image I/O through OpenImageIO: round trips in every format, linear data, typed errors."""

from __future__ import annotations

import os

import numpy as np
import OpenImageIO as oiio
import pytest

from surfmaps.errors import ImageFormatError, ImageReadError, NonFiniteError, UsageError
from surfmaps.files import atomic, images


def _codes(shape, bits, seed=0):
    return np.random.default_rng(seed).integers(0, 2**bits, shape, dtype=np.uint32).astype(
        np.uint8 if bits == 8 else np.uint16)


@pytest.mark.parametrize("ext", [".png", ".tif"])
@pytest.mark.parametrize("bits", [8, 16])
@pytest.mark.parametrize("channels", [1, 2, 3, 4])
def test_integer_formats_round_trip_bit_exact(tmp_path, ext, bits, channels):
    codes = _codes((13, 17, channels), bits)
    path = tmp_path / f"map{ext}"
    images.write_image(path, codes, bits=bits)
    image = images.read_image(path)
    assert image.pixels.shape == (13, 17, channels)
    assert image.bits == bits and image.sample_type == f"uint{bits}"
    assert np.array_equal(images.quantize(image.pixels, bits), codes)


def test_float_arrays_quantise_and_read_back_within_half_a_code(tmp_path):
    values = np.random.default_rng(1).random((9, 11), dtype=np.float32)
    images.write_image(tmp_path / "h.png", values, bits=16)
    back = images.read_image(tmp_path / "h.png").pixels[..., 0]
    assert np.abs(back - values).max() <= 0.5 / 65535 + 1e-7


@pytest.mark.parametrize("ext,bits,tolerance", [(".exr", "float", 0.0), (".exr", "half", 1e-3),
                                                (".tif", "float", 0.0), (".tif", "half", 1e-3)])
def test_float_formats_keep_values(tmp_path, ext, bits, tolerance):
    values = np.random.default_rng(2).uniform(-2, 3, (8, 10, 4)).astype(np.float32)
    images.write_image(tmp_path / f"f{ext}", values, bits=bits)
    image = images.read_image(tmp_path / f"f{ext}")
    assert image.is_float
    # half keeps 11 significant bits: relative error 2^-11 ~ 5e-4, 1e-3 absolute on |v| <= 3.
    np.testing.assert_allclose(image.pixels, values, atol=tolerance * 3, rtol=0)


@pytest.mark.parametrize("ext,bits", [(".png", 8), (".png", 16), (".tif", 16), (".exr", "half")])
def test_packed_rgba_is_not_premultiplied(tmp_path, ext, bits):
    # Alpha 0 and tiny alpha must leave RGB untouched (OIIO's default would divide/multiply).
    rgba = np.zeros((4, 4, 4), np.float32)
    rgba[..., :3] = [0.25, 0.5, 0.75]
    rgba[..., 3] = np.linspace(0, 1, 16).reshape(4, 4)
    rgba[0, 0, 3] = 0.0
    rgba[0, 1, 3] = 1 / 255
    images.write_image(tmp_path / f"p{ext}", rgba, bits=bits)
    back = images.read_image(tmp_path / f"p{ext}").pixels
    if bits in (8, 16):  # integer files: exactly the codes written
        assert np.array_equal(images.quantize(back, bits), images.quantize(rgba, bits))
    else:  # half: 11 significant bits, relative error <= 2^-11
        np.testing.assert_allclose(back, rgba, rtol=2**-11, atol=0)


def test_png_has_no_colour_space_chunks(tmp_path):
    images.write_image(tmp_path / "n.png", np.zeros((2, 2, 3), np.float32), bits=8)
    data = (tmp_path / "n.png").read_bytes()
    for chunk in (b"sRGB", b"gAMA", b"cHRM", b"iCCP"):
        assert chunk not in data


@pytest.mark.parametrize("ext,fmt", [(".tga", oiio.UINT8), (".jpg", oiio.UINT8),
                                     (".tif", oiio.UINT16)])
def test_reads_files_written_by_other_tools(tmp_path, ext, fmt):
    # Files written by OpenImageIO directly (as another tool would), read back through images.
    path = str(tmp_path / f"other{ext}")
    channels = 3
    values = np.full((6, 5, channels), 0.5, np.float32)
    spec = oiio.ImageSpec(5, 6, channels, fmt)
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(values)
    out.close()
    image = images.read_image(path)
    assert image.pixels.shape == (6, 5, channels)
    np.testing.assert_allclose(image.pixels, 0.5, atol=3 / 255)  # JPEG is lossy


def test_to_height_takes_gray_rgb_and_colour(tmp_path):
    gray = np.random.default_rng(4).random((5, 5), dtype=np.float32)
    rgb = np.dstack([gray, gray, gray])
    images.write_image(tmp_path / "g.png", rgb, bits=16)
    height, image = images.read_height(tmp_path / "g.png")
    assert image.channels == 3 and np.abs(height - gray).max() < 1e-4
    colour = np.dstack([gray, np.zeros_like(gray), np.zeros_like(gray)])
    images.write_image(tmp_path / "c.png", colour, bits=16)
    height, _ = images.read_height(tmp_path / "c.png")
    np.testing.assert_allclose(height, 0.2126 * gray, atol=1e-4)


def test_atomic_write_leaves_nothing_on_failure(tmp_path):
    target = tmp_path / "out.png"
    with pytest.raises(RuntimeError):
        with atomic.atomic_path(target) as temp:
            open(temp, "wb").write(b"partial")
            raise RuntimeError("killed mid-way")
    assert list(tmp_path.iterdir()) == []


def test_atomic_write_replaces_only_when_complete(tmp_path):
    target = tmp_path / "out.png"
    images.write_image(target, np.zeros((2, 2), np.float32), bits=8)
    before = target.read_bytes()
    with pytest.raises(ImageFormatError):
        images.write_image(target, np.zeros((2, 2, 7), np.float32), bits=8)
    assert target.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.png"]
    assert oct(os.stat(target).st_mode & 0o777) != oct(0o600)


# ---- errors: each names the file -------------------------------------------------------------

def test_missing_file(tmp_path):
    with pytest.raises(ImageReadError, match=r"nope\.png: no such file"):
        images.read_image(tmp_path / "nope.png")


def test_zero_byte_file(tmp_path):
    (tmp_path / "empty.png").write_bytes(b"")
    with pytest.raises(ImageReadError, match=r"empty\.png: empty file"):
        images.read_image(tmp_path / "empty.png")


def test_not_an_image(tmp_path):
    (tmp_path / "text_height.png").write_text("this is not a PNG\n")
    with pytest.raises(ImageReadError, match=r"text_height\.png: cannot decode"):
        images.read_image(tmp_path / "text_height.png")


def test_truncated_png(tmp_path):
    images.write_image(tmp_path / "full.png", np.random.default_rng(0).random((64, 64)), bits=16)
    data = (tmp_path / "full.png").read_bytes()
    (tmp_path / "cut.png").write_bytes(data[: len(data) // 2])
    with pytest.raises(ImageReadError, match=r"cut\.png: corrupt or truncated"):
        images.read_image(tmp_path / "cut.png")


def test_too_many_channels(tmp_path):
    path = str(tmp_path / "five.exr")
    spec = oiio.ImageSpec(4, 4, 5, oiio.HALF)
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(np.zeros((4, 4, 5), np.float32))
    out.close()
    with pytest.raises(ImageFormatError, match=r"five\.exr: unsupported channel count 5"):
        images.read_image(path)


def test_nan_inf_rejected_with_count_and_first_position(tmp_path):
    values = np.zeros((6, 7), np.float32)
    values[2, 3] = np.nan
    values[4, 1] = np.inf
    images.write_image(tmp_path / "bad.exr", values, bits="float", allow_nonfinite=True)
    with pytest.raises(NonFiniteError, match=r"bad\.exr: 2 non-finite .* row 2, column 3"):
        images.read_image(tmp_path / "bad.exr")
    cleaned = images.read_image(tmp_path / "bad.exr", nonfinite="clean").pixels[..., 0]
    assert np.isfinite(cleaned).all() and cleaned[2, 3] == 0 and cleaned[4, 1] == 0


def test_unwritable_format_is_a_usage_error(tmp_path):
    with pytest.raises(UsageError, match="cannot write"):
        images.write_image(tmp_path / "x.bmp", np.zeros((2, 2), np.float32))
    with pytest.raises(UsageError, match="sample types"):
        images.write_image(tmp_path / "x.png", np.zeros((2, 2), np.float32), bits="half")
