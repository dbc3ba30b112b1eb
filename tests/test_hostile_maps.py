"""Hostile maps: what a build service or render farm may be handed (issue 16, items 2, 3, 7).

Every case ends in one of two ways, and nothing else: outputs whose every normal is finite and
unit, or one stderr line ``surfmaps: FILE: problem`` with exit code 1 (2 for malformed options)
and nothing written. docs/hostile-input.md lists the classes covered here.
"""

from __future__ import annotations

import os
import resource
import struct
import subprocess
import sys
import textwrap
import zlib

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from surfmaps.cli.main import cli
from surfmaps.errors import ImageTooLargeError, ImageWriteError, InputError
from surfmaps.files import atomic, images, limits, oiio
from surfmaps.maps import convert, info, normals, packing

from conftest import SAMPLES

FLOAT32_MAX = float(np.finfo(np.float32).max)
# Float normals: each of x, y, 1/|.| is a few float32 roundings (relative 6e-8 each) from the
# exact value, so | |n| - 1 | stays below 1e-6 with room to spare.
UNIT_TOLERANCE = 1e-6


def unit_error(normal) -> float:
    return float(np.abs(np.linalg.norm(np.asarray(normal, np.float64), axis=-1) - 1.0).max())


def code_tolerance(bits: int) -> float:
    """Largest |decoded component - float component|: round() moves a code by <= 1/2, and one
    code is 2 / (2^bits - 1) in [-1, 1]; plus float32 slack."""
    return 1.0 / ((1 << bits) - 1) + 1e-6


def central_reference(height, scale):
    """The docs/conventions.md normal from wrapped central differences, all in float64: an
    independent evaluation of what normals.from_height(filter="central") must give."""
    h = np.asarray(height, np.float64)
    dh_dcol = (np.roll(h, -1, axis=1) - np.roll(h, 1, axis=1)) / 2
    dh_drow = (np.roll(h, -1, axis=0) - np.roll(h, 1, axis=0)) / 2
    rows, cols = h.shape
    with np.errstate(over="ignore"):
        n = np.stack([-scale * cols * dh_dcol, scale * rows * dh_drow, np.ones_like(h)], -1)
        # scale the vector by its largest component before squaring (exact in direction)
        big = np.abs(n).max(axis=-1, keepdims=True)
        n = n / big
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


# ---- property: any finite float32 height map, any scale ---------------------------------------

BIG = float(np.float32(3e38))
# Every value exactly a float32 (hypothesis refuses one that float32 rounds), and the tiny ones
# the smallest normal float32: a subnormal may be flushed to zero by numpy's build, which
# hypothesis also refuses.
TINY = float(np.finfo(np.float32).tiny)
EXTREMES = [float(np.float32(v)) for v in
            (0.0, 1.0, -1.0, BIG, -BIG, FLOAT32_MAX, -FLOAT32_MAX, 1e30, -1e30, TINY, -TINY)]
heights = hnp.arrays(
    np.float32,
    hnp.array_shapes(min_dims=2, max_dims=2, min_side=1, max_side=9),
    elements=st.one_of(st.floats(-BIG, BIG, width=32, allow_subnormal=False),
                       st.sampled_from(EXTREMES)),
)
scales = st.one_of(st.just(0.0), st.floats(1e-30, 1e38), st.sampled_from([1e38, 1e30, 1e18, 0.05]))


@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(height=heights, scale=scales, filter_name=st.sampled_from(normals.FILTERS),
       edges=st.sampled_from(normals.EDGES), convention=st.sampled_from(normals.CONVENTIONS),
       bits=st.sampled_from([8, 16]))
def test_every_normal_is_finite_and_unit_or_the_scale_is_refused(height, scale, filter_name,
                                                                  edges, convention, bits):
    options = normals.NormalOptions(scale=scale, filter=filter_name, edges=edges,
                                    convention=convention)
    if scale * max(height.shape) > FLOAT32_MAX:
        with pytest.raises(InputError, match="too large"):
            normals.from_height(height, options)
        with pytest.raises(InputError, match="too large"):
            packing.height_to_packed(height, options, bits=bits, include_height=False)
        return
    normal = normals.from_height(height, options)
    assert np.isfinite(normal).all()
    assert unit_error(normal) <= UNIT_TOLERANCE
    assert (normal[..., 2] >= 0).all()
    if filter_name == "central" and edges == "wrap" and convention == "opengl":
        # the direction too, against an independent float64 evaluation: float32 slopes are
        # within 6e-8 relative, which moves a unit vector by far less than 1e-6
        np.testing.assert_allclose(normal, central_reference(height, scale), rtol=0,
                                   atol=UNIT_TOLERANCE)
    codes = packing.height_to_packed(height, options, bits=bits, include_height=False)
    assert np.array_equal(codes, packing.pack(normal, None, bits=bits))  # fused == unfused
    decoded = normals.decode(codes, bits, renormalize=False)
    assert np.abs(decoded - normal).max() <= code_tolerance(bits)


def test_a_texel_of_3e38_gives_unit_normals_in_float_and_in_codes():
    height = np.zeros((16, 16), np.float32)
    height[5, 7] = 3e38
    options = normals.NormalOptions(scale=0.05)
    normal = normals.from_height(height, options)
    assert unit_error(normal) <= UNIT_TOLERANCE
    np.testing.assert_allclose(normal, central_reference(height, 0.05), atol=UNIT_TOLERANCE)
    # beside the spike the slope is +-1.5e38 per texel (x 0.8): the normal lies in the plane,
    # facing away from the spike (x = -scale W dh/dcol)
    assert normal[5, 6, 0] == pytest.approx(-1.0) and normal[5, 8, 0] == pytest.approx(1.0)


def test_heights_of_1e30_do_not_give_zero_vectors():
    # before: x^2 overflowed float32, 1/|n| became 0 and the codes (128, 128, 128)
    rng = np.random.default_rng(3)
    height = (rng.random((24, 24)) * 1e30).astype(np.float32)
    codes = packing.height_to_packed(height, normals.NormalOptions(scale=0.05), bits=8,
                                     include_height=False)
    decoded = normals.decode(codes, 8, renormalize=False)
    assert np.linalg.norm(decoded, axis=-1).min() >= 1 - 3 ** 0.5 * code_tolerance(8)


def test_the_largest_usable_scale_works_and_the_next_is_refused():
    height = np.random.default_rng(4).random((8, 8)).astype(np.float32)
    largest = FLOAT32_MAX / 8
    assert unit_error(normals.from_height(height, normals.NormalOptions(scale=largest))) \
        <= UNIT_TOLERANCE
    with pytest.raises(InputError, match="too large for a 8x8 map"):
        normals.from_height(height, normals.NormalOptions(scale=largest * 1.01))


@pytest.mark.parametrize("shape", [(7, 11), (5, 3)])
@pytest.mark.parametrize("filter_name", normals.FILTERS)
@pytest.mark.parametrize("edges", normals.EDGES)
def test_the_float64_slopes_equal_cv2s(shape, filter_name, edges):
    # two implementations of one correlation (cv2 float32, numpy float64) on values in [0, 1]:
    # they differ by float32 rounding only, below one ulp of 1 (1.2e-7)
    height = np.random.default_rng(9).random(shape).astype(np.float32)
    fast = normals._band_slopes(height, 1, shape[0] - 1, filter_name, edges)
    wide = normals._wide_band_slopes(height, 1, shape[0] - 1, filter_name, edges)
    for a, b in zip(fast, wide):
        np.testing.assert_allclose(a, b, rtol=0, atol=1.2e-7)


def test_ordinary_maps_stay_on_the_float32_path():
    height, _, wide = normals.prepare_height(np.random.default_rng(5).random((64, 64)),
                                             normals.NormalOptions(scale=10.0))
    assert not wide
    _, _, wide = normals.prepare_height(np.array([[0, 1e30]], np.float32),
                                        normals.NormalOptions(scale=1.0))
    assert wide


def test_normalize_never_returns_nan_or_a_zero_vector():
    vectors = np.array([[1e20, 0, 0], [np.inf, 0, 0], [-np.inf, np.inf, 5], [np.nan, 1, 0],
                        [3e38, 3e38, 3e38], [0, 0, 0], [0, 3, 4]], np.float32)
    unit = normals.normalize(vectors)
    s = 0.5 ** 0.5
    expected = [[1, 0, 0], [1, 0, 0], [-s, s, 0], [0, 0, 1], [3 ** -0.5] * 3, [0, 0, 1],
                [0, 0.6, 0.8]]
    np.testing.assert_allclose(unit, expected, rtol=0, atol=1e-7)  # float32 rounding


# ---- integer height channels: refused, never clipped -------------------------------------------

@pytest.mark.parametrize("low,high", [(-5.0, -4.0), (0.0, 1.01), (-0.01, 1.0), (2.0, 3.0)])
def test_out_of_range_heights_are_refused_for_integer_channels(low, high):
    height = np.linspace(low, high, 64, dtype=np.float32).reshape(8, 8)
    normal = normals.from_height(height)
    with pytest.raises(InputError, match="outside \\[0, 1\\]"):
        packing.height_to_packed(height, bits=8)
    with pytest.raises(InputError, match="outside \\[0, 1\\]"):
        packing.pack(normal, height, bits=16)


def test_heights_within_half_a_code_of_the_range_are_packed():
    height = np.array([[-0.4 / 255, 1 + 0.4 / 255]], np.float32)
    packed = packing.height_to_packed(height, bits=8)
    assert packed[0, :, 3].tolist() == [0, 255]


# ---- the write side ------------------------------------------------------------------------------

def test_write_image_refuses_nan_and_half_overflow(tmp_path):
    bad = np.full((4, 4, 3), 0.5, np.float32)
    bad[1, 1, 1] = np.nan
    for name, bits in [("n.exr", "float"), ("n.png", 8), ("n.tif", 16)]:
        with pytest.raises(ImageWriteError, match=f"{name}: refusing to write 1 non-finite"):
            images.write_image(tmp_path / name, bad, bits=bits)
    with pytest.raises(ImageWriteError, match="half-float range"):
        images.write_image(tmp_path / "h.exr", np.full((2, 2), 1e5, np.float32), bits="half")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("length", [241, 250, 255])
def test_output_names_up_to_255_bytes_are_written(tmp_path, length):
    name = "n" * (length - 4) + ".png"
    images.write_image(tmp_path / name, np.zeros((2, 2), np.float32), bits=8)
    assert [p.name for p in tmp_path.iterdir()] == [name]
    prefix, suffix = atomic.temporary_affixes(tmp_path / name)
    assert len(prefix) + 8 + len(suffix) <= 255 and suffix == ".tmp.png"


def test_write_errors_name_the_output_not_the_temporary(tmp_path, monkeypatch):
    def failing(path, data, sample_type, srgb=False):
        raise RuntimeError(f"Could not open \"{path}\" (disk full)")

    monkeypatch.setattr(oiio, "write", failing)
    target = tmp_path / "out.tif"
    with pytest.raises(ImageWriteError) as caught:
        images.write_image(target, np.zeros((2, 2), np.float32), bits=16)
    message = str(caught.value)
    assert message.startswith(f"{target}: cannot write") and ".tmp" not in message
    assert list(tmp_path.iterdir()) == []


def test_write_images_is_all_or_nothing(tmp_path):
    (tmp_path / "first.png").write_bytes(b"old")
    (tmp_path / "second.png").mkdir()  # the second target cannot be replaced
    with pytest.raises(ImageWriteError, match="second.png: cannot write: is a folder"):
        images.write_images([(tmp_path / "first.png", np.zeros((2, 2), np.float32), 8),
                         (tmp_path / "second.png", np.zeros((2, 2), np.float32), 8)])
    assert (tmp_path / "first.png").read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["first.png", "second.png"]


def test_float_normal_conversion_encodes_in_place(tmp_path):
    # The float path must not hold a second full-size float map: peak traced memory (numpy's
    # buffers) stays near input + output plus the bands in flight (each thread's band
    # temporaries: about a dozen float arrays of normals._BAND_TEXELS texels).
    import tracemalloc

    height = np.random.default_rng(6).random((1024, 2048)).astype(np.float32)
    images.write_image(tmp_path / "h.exr", height, bits="float")
    tracemalloc.start()
    convert.height_to_maps(tmp_path / "h.exr", normal_path=tmp_path / "n.exr", bits="float")
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    data = height.nbytes * 4  # the height read + its 3-channel float normal map
    bands = (os.cpu_count() or 1) * 16 * 4 * normals._BAND_TEXELS
    # before: + two more full float normal maps (n * 0.5, + 0.5) and an astype copy = 2.1 x data
    assert peak <= data + bands, (peak, data, bands)


# ---- pixel limits, from the header ---------------------------------------------------------------

def zero_png(width: int, height: int) -> bytes:
    """A valid 8-bit gray PNG of zeros, deflated row by row: a decompression bomb (17000^2
    decodes to 289 MB, 1.2 GB as float, from about 280 KB)."""
    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(
            ">I", zlib.crc32(kind + payload) & 0xFFFFFFFF)

    compressor = zlib.compressobj(9)
    row = b"\0" * (width + 1)
    rows = b"".join(compressor.compress(row) for _ in range(height)) + compressor.flush()
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", rows) + \
        chunk(b"IEND", b"")


@pytest.fixture(scope="module")
def bomb_bytes():
    return zero_png(17000, 17000)


def test_the_pixel_limit_is_checked_from_the_header(tmp_path, bomb_bytes):
    bomb = tmp_path / "bomb.png"
    bomb.write_bytes(bomb_bytes)
    with pytest.raises(ImageTooLargeError, match=r"bomb\.png: 17000x17000 = 289000000 pixels "
                                                 r"is over the limit of 268435456"):
        images.read_image(bomb)
    header = images.read_header(bomb, max_pixels=None)
    assert (header.width, header.height, header.channels) == (17000, 17000, 1)
    with pytest.raises(ImageTooLargeError, match="scene.glb#image0: 17000x17000"):
        images.read_header_bytes(bomb_bytes, suffix=".png", name="scene.glb#image0")
    assert images.read_header_bytes(bomb_bytes, suffix=".png", name="x",
                                max_pixels=17000 ** 2).pixels == 17000 ** 2
    with pytest.raises(ImageTooLargeError, match="x.png: 16385x16384"):
        limits.check_pixel_limit(16385, 16384, path="x.png")
    limits.check_pixel_limit(16384, 16384)
    limits.check_pixel_limit(10 ** 6, 10 ** 6, max_pixels=None)


# ---- the CLI: one line, the right exit code, nothing written -------------------------------------

def invoke(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def assert_one_line(result, code, *fragments):
    assert result.exit_code == code, (result.output, result.stderr)
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("surfmaps: "), result.stderr
    for fragment in fragments:
        assert str(fragment) in lines[0], (fragment, lines[0])
    assert "Traceback" not in result.output


@pytest.fixture
def maps(tmp_path, bomb_bytes):
    folder = tmp_path / "in"
    folder.mkdir()
    rng = np.random.default_rng(7)
    height = rng.random((32, 32)).astype(np.float32)
    images.write_image(folder / "h.png", height, bits=16)
    spike = height.copy()
    spike[3, 4] = 3e38
    images.write_image(folder / "spike.exr", spike, bits="float")
    images.write_image(folder / "e30.exr", height * np.float32(1e30), bits="float")
    images.write_image(folder / "neg.exr", height - np.float32(5), bits="float")
    images.write_image(folder / "nan.exr", np.full((4, 4), np.nan, np.float32), bits="float",
                   allow_nonfinite=True)
    (folder / "bomb.png").write_bytes(bomb_bytes)
    out = tmp_path / "out"
    out.mkdir()
    return folder, out


def written_normals(path):
    """(normals decoded from a written file, the |n| tolerance its sample type allows)."""
    image = images.read_image(path)
    if image.sample_type == "half":
        # n * 0.5 + 0.5 rounded to half: 2^-12 near 1, so 2^-11 per component after * 2 - 1
        return image.pixels[..., :3] * 2 - 1, 3 ** 0.5 * 2.0 ** -11
    if image.is_float:
        return image.pixels[..., :3] * 2 - 1, UNIT_TOLERANCE * 2
    return image.pixels[..., :3] * 2 - 1, 3 ** 0.5 * code_tolerance(image.bits)


@pytest.mark.parametrize("name,args", [
    ("spike.exr", ["--bits", "float"]), ("spike.exr", ["--bits", "8"]),
    ("e30.exr", ["--bits", "16"]), ("e30.exr", ["--bits", "half", "--filter", "sobel5"]),
    ("h.png", ["--scale", "1e30", "--bits", "float"]),
])
def test_hostile_heights_write_unit_normals(maps, name, args):
    folder, out = maps
    suffix = ".exr" if "float" in args or "half" in args else ".png"
    result = invoke("normal", folder / name, "-o", out / f"n{suffix}", "-q", *args)
    assert result.exit_code == 0 and result.stderr == "", result.stderr
    normal, tolerance = written_normals(out / f"n{suffix}")
    assert np.isfinite(normal).all()
    assert np.abs(np.linalg.norm(normal, axis=-1) - 1).max() <= tolerance


@pytest.mark.parametrize("command,args,code,fragments", [
    ("normal", ["h.png", "--scale", "1e38", "--bits", "float"], 1, ["h.png", "too large"]),
    ("normal", ["h.png", "--depth", "1e60", "--texture-size", "1"], 1, ["h.png", "too large"]),
    ("pack", ["neg.exr"], 1, ["neg.exr", "outside [0, 1]"]),
    ("pack", ["neg.exr", "--bits", "16"], 1, ["neg.exr", "clipped"]),
    ("normal", ["bomb.png"], 1, ["bomb.png", "over the limit"]),
    ("normal", ["h.png", "--max-pixels", "16x16"], 1, ["h.png", "over the limit of 256"]),
    ("info", ["bomb.png"], 1, ["bomb.png", "over the limit"]),
    ("unpack", ["bomb.png"], 1, ["bomb.png", "over the limit"]),
    ("normal", ["nan.exr"], 1, ["nan.exr", "non-finite"]),
    ("normal", ["."], 1, ["is a folder"]),
    ("normal", ["missing.png"], 1, ["missing.png", "no such file"]),
    ("normal", ["h.png", "--max-pixels", "lots"], 2, ["--max-pixels", "not 'lots'"]),
    ("normal", ["h.png", "--scale", "nan"], 2, ["scale"]),
    # click's own errors are one line too (issue 21, item 9): they printed usage, hint, error
    ("normal", ["h.png", "--max-pixels", "0"], 2, ["--max-pixels", "not '0'"]),
    ("normal", ["h.png", "--png-level", "99"], 2, ["--png-level", "99 is not in the range"]),
    ("pack", ["h.png", "--bits", "12"], 2, ["--bits", "'12'"]),
    ("normal", ["h.png", "--no-such-option"], 2, ["No such option"]),
    ("normal", ["h.png", "--depth", "1", "--texture-size", "0"], 2, ["texture size > 0"]),
])
def test_refusals_are_one_line_with_their_exit_code_and_write_nothing(maps, command, args,
                                                                      code, fragments):
    folder, out = maps
    target = out / ("split" if command == "unpack" else "result.png")
    arguments = [folder / args[0] if not args[0].startswith("-") else args[0], *args[1:]]
    if command == "info":
        result = invoke(command, *arguments)
    else:
        result = invoke(command, arguments[0], "-o", target, *arguments[1:])
    assert_one_line(result, code, *fragments)
    assert list(out.iterdir()) == []


def test_an_output_that_is_an_input_is_refused_and_the_source_kept(maps):
    folder, _ = maps
    before = (folder / "h.png").read_bytes()
    result = invoke("normal", folder / "h.png", "-o", folder / "h.png")
    assert_one_line(result, 1, "h.png", "is also an input")
    link = folder / "alias.png"
    link.symlink_to(folder / "h.png")
    assert_one_line(invoke("pack", folder / "h.png", "-o", link), 1, "is also an input")
    assert (folder / "h.png").read_bytes() == before


def test_outputs_are_checked_before_decoding(maps):
    folder, out = maps
    # the output problem is found first, even though the input is a pixel bomb
    assert_one_line(invoke("normal", folder / "bomb.png", "-o", out / "no" / "n.png"), 1,
                    "n.png", "output folder does not exist")
    (out / "taken").mkdir()
    assert_one_line(invoke("normal", folder / "h.png", "-o", out / "taken"), 1, "taken",
                    "is a folder")


def test_unpack_writes_both_maps_or_neither(maps):
    folder, out = maps
    assert invoke("pack", folder / "h.png", "-o", folder / "p.png", "--bits", "16").exit_code == 0
    (out / "p_height.png").mkdir()  # the second output cannot be written
    result = invoke("unpack", folder / "p.png", "-o", out)
    assert_one_line(result, 1, "p_height.png")
    assert sorted(p.name for p in out.iterdir()) == ["p_height.png"]
    assert_one_line(invoke("unpack", folder / "p.png", "-o", folder / "h.png"), 1,
                    "h.png", "not a folder")


@pytest.mark.parametrize("bits", [8, 16, "half", "float"])
def test_unpack_refuses_rgb_that_is_not_a_unit_normal(maps, bits):
    # Unpacking copies the codes as stored: RGB 0 decodes to (-1, -1, -1), length sqrt(3),
    # and was written as the normal map (issue 21, item 11).
    folder, out = maps
    suffix = ".png" if isinstance(bits, int) else ".exr"
    packed = np.zeros((6, 5, 4), np.float32)
    packed[..., :3] = 0.5
    packed[..., 2] = 1.0  # (0, 0, 1): unit
    packed[4, 3, :3] = 0.0
    images.write_image(folder / f"z{suffix}", packed, bits=bits)
    result = invoke("unpack", folder / f"z{suffix}", "-o", out / "split")
    assert_one_line(result, 1, f"z{suffix}", "not a unit normal at 1 texels",
                    "row 4, column 3, length 1.73")
    assert list(out.iterdir()) == []
    # a map surfmaps packed itself (unit within its codes' rounding) unpacks at every depth
    assert invoke("pack", folder / "h.png", "-o", folder / f"p{suffix}", "--bits",
                  bits).exit_code == 0
    assert invoke("unpack", folder / f"p{suffix}", "-o", out / "ok").exit_code == 0
    normal, tolerance = written_normals(out / "ok" / f"p_normal{suffix}")
    assert np.abs(np.linalg.norm(normal, axis=-1) - 1).max() <= tolerance


def test_info_reports_nonfinite_texels(maps):
    folder, _ = maps
    result = invoke("info", folder / "nan.exr")
    assert result.exit_code == 0
    assert "min none" in result.output and "16 NaN" in result.output
    described = info.describe(images.read_image(folder / "nan.exr", nonfinite="keep"))
    assert described["min"] == [None] and described["nonfinite"]["nan"] == 16
    mixed = np.array([[1.0, np.inf], [-2.0, np.nan]], np.float32)
    images.write_image(folder / "mixed.exr", mixed, bits="float", allow_nonfinite=True)
    described = info.describe(images.read_image(folder / "mixed.exr", nonfinite="keep"))
    assert described["min"] == [-2.0] and described["max"] == [1.0]
    assert described["nonfinite"] == {"total": 2, "nan": 1, "+inf": 1, "-inf": 0}


def test_a_memory_error_is_one_line_naming_the_input(maps, monkeypatch):
    folder, out = maps

    def exhausted(*args, **kwargs):
        raise MemoryError

    monkeypatch.setattr(packing, "height_to_packed", exhausted)
    assert_one_line(invoke("normal", folder / "h.png", "-o", out / "n.png"), 1, "h.png",
                    "out of memory")
    assert list(out.iterdir()) == []


@pytest.mark.parametrize("command,option,value", [
    ("preview", "--size", "8192x8192"), ("preview", "--size", "4097x4096"),
    ("validate", "--size", "8192x8192"), ("validate", "--size", "2049x2048"),
    ("preview", "--view", "nan"), ("preview", "--view", "30,inf"),  # validate's views are fixed
])
def test_render_sizes_and_views_are_bounded(maps, command, option, value):
    folder, out = maps
    args = [command, folder / "h.png", option, value]
    if command == "preview":
        args += ["-o", out / "p.png"]
    result = invoke(*args)
    assert_one_line(result, 2)
    assert "render limit" in result.stderr or "ELEVATION" in result.stderr
    assert list(out.iterdir()) == []


def test_bake_with_the_largest_scale_writes_unit_normals_and_refuses_more(tmp_path):
    # a material's scale is bounded (parameters.MAX_SCALE = 10); at the bound the normals of
    # the bump chart's steepest slopes are still finite and unit, beyond it one line
    (tmp_path / "h.png").write_bytes((SAMPLES / "bump_chart_height.png").read_bytes())
    for scale, name in (("10", "out"), ("1e30", "huge")):
        (tmp_path / f"{name}.toml").write_text(textwrap.dedent(f"""\
            method = "normal"
            height_map = "h.png"
            scale = {scale}
            bits = 16
            """))
    result = invoke("bake", tmp_path / "out.toml", "--mesh", "quad", "-o", tmp_path / "out",
                    "--no-validate", "-q", "--format", "glb")
    assert result.exit_code == 0, result.stderr
    textures = list((tmp_path / "out" / "textures").iterdir())
    assert textures
    for texture in textures:
        normal, tolerance = written_normals(texture)
        assert np.abs(np.linalg.norm(normal, axis=-1) - 1).max() <= tolerance
    refused = invoke("bake", tmp_path / "huge.toml", "--mesh", "quad", "-o", tmp_path / "huge",
                     "--no-validate", "--format", "glb")
    assert_one_line(refused, 1, "huge.toml: scale: must be a number in [0, 10], not 1e+30")
    assert not (tmp_path / "huge").exists()


# ---- a real process: exactly one stderr line, nothing from libpng or numpy ------------------------

def surfmaps(*args, limit_bytes=None):
    def cap():
        if limit_bytes:
            resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))

    return subprocess.run([sys.executable, "-m", "surfmaps.cli.main", *map(str, args)],
                          capture_output=True, text=True, preexec_fn=cap if limit_bytes else None)


def test_a_process_prints_exactly_one_line(tmp_path):
    images.write_image(tmp_path / "ok.png", np.random.default_rng(8).random((64, 64)), bits=16)
    data = (tmp_path / "ok.png").read_bytes()
    (tmp_path / "cut.png").write_bytes(data[: len(data) // 3])  # libpng has a lot to say
    os.mkfifo(tmp_path / "fifo.png")
    big = np.zeros((8, 8), np.float32)
    big[2, 2] = 3e38
    images.write_image(tmp_path / "big.exr", big, bits="float")
    cases = [
        (["normal", tmp_path / "cut.png", "-o", tmp_path / "n.png", "-q"], "corrupt"),
        (["normal", tmp_path, "-o", tmp_path / "n.png"], "is a folder"),
        (["pack", tmp_path / "fifo.png", "-o", tmp_path / "n.png"], "not a regular file"),
        (["normal", tmp_path / "ok.png", "-o", tmp_path / "n.exr", "--bits", "float",
          "--scale", "1e38", "-q"], "too large"),
    ]
    for args, reason in cases:
        run = surfmaps(*args)
        assert run.returncode == 1, (args, run.stderr)
        lines = run.stderr.splitlines()
        assert len(lines) == 1 and reason in lines[0], (args, run.stderr)
    # a hostile map that converts: with -q nothing at all on stderr (no numpy warnings)
    run = surfmaps("normal", tmp_path / "big.exr", "-o", tmp_path / "n.png", "-q")
    assert run.returncode == 0 and run.stderr == "", run.stderr
    assert not [p for p in os.listdir(tmp_path) if ".tmp" in p]


def test_running_out_of_memory_is_one_line(tmp_path):
    # 12000^2 is under the pixel limit; under a 1.5 GB address-space cap its float height
    # (576 MB) and normal codes cannot all be allocated, wherever that happens.
    (tmp_path / "big.png").write_bytes(zero_png(12000, 12000))
    run = surfmaps("normal", tmp_path / "big.png", "-o", tmp_path / "n.exr", "--bits", "float",
                   limit_bytes=1500 * 2**20)
    if run.returncode == 0:
        pytest.skip("the conversion fitted under the cap on this machine")
    assert run.returncode == 1, run.stderr
    lines = run.stderr.splitlines()
    assert len(lines) == 1 and "big.png" in lines[0] and "memory" in lines[0], run.stderr
    assert sorted(os.listdir(tmp_path)) == ["big.png"]
