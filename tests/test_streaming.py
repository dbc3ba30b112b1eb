"""The overlapped file-to-file path (surfmaps/maps/streaming.py) and the out-of-order PNG bands.

The reference for every check is the staged path (decode all, compute all, encode all), whose
own correctness is tested in test_normals/test_packing/test_png: the streamed outputs must hold
the same codes, texel for texel, on maps split into many bands and many decoder calls.
"""

from __future__ import annotations

import itertools
import os
import zlib

import numpy as np
import pytest
from click.testing import CliRunner
from test_png import _decoded_by_every_reader, _idat_stream

from surfmaps.cli.main import cli
from surfmaps.errors import ImageReadError
from surfmaps.files import images, png
from surfmaps.maps import convert, normals, streaming
from surfmaps.maps import seams as seams_module


@pytest.fixture
def small_bands(monkeypatch):
    """Bands of a few rows and decoder calls of 7 rows: band edges, wrapped first and last
    bands and rows arriving mid-band all occur on a map of a few hundred rows."""
    monkeypatch.setattr(png, "_BAND_BYTES", 3000)
    monkeypatch.setattr(streaming, "READ_ROWS", 7)


def _height_file(folder, channels=1, bits=16, shape=(113, 97), seed=1):
    rng = np.random.default_rng(seed)
    height = rng.random(shape).astype(np.float32)
    height[40:60] = height[40:41]  # flat rows: the filter choices differ from noise there
    pixels = np.dstack([height, 1 - height]) if channels == 2 else height
    path = folder / f"h{channels}_{bits}.png"
    images.write_image(path, pixels, bits=bits)
    return path


def _convert_both_ways(tmp_path, source, options, bits, invert):
    outputs = {}
    for stream in (False, True):
        tag = "streamed" if stream else "staged"
        normal, packed = tmp_path / f"n_{tag}.png", tmp_path / f"p_{tag}.png"
        result = convert.height_to_maps(source, normal_path=normal, packed_path=packed,
                                        options=options, bits=bits, invert=invert, stream=stream)
        assert ("write" in result.seconds) == stream  # the path taken is the one asked for
        outputs[tag] = [images.read_image(path) for path in (normal, packed)]
    return outputs


@pytest.mark.parametrize("filter_name,edges",
                         list(itertools.product(normals.FILTERS, ["wrap", "clamp"])))
def test_streamed_codes_equal_the_staged_ones(tmp_path, small_bands, filter_name, edges):
    source = _height_file(tmp_path)
    options = normals.NormalOptions(scale=0.07, filter=filter_name, edges=edges)
    outputs = _convert_both_ways(tmp_path, source, options, 8, invert=False)
    for staged, streamed in zip(outputs["staged"], outputs["streamed"]):
        assert np.array_equal(staged.pixels, streamed.pixels)


@pytest.mark.parametrize("channels,source_bits,bits,invert",
                         [(1, 8, 8, True), (2, 16, 16, False), (1, 16, 16, True), (2, 8, 8, False)])
def test_streamed_codes_equal_for_each_input_and_output_type(tmp_path, small_bands, channels,
                                                             source_bits, bits, invert):
    source = _height_file(tmp_path, channels, source_bits)
    options = normals.NormalOptions(scale=0.03, filter="sobel5")  # radius 2: two rows wrap
    outputs = _convert_both_ways(tmp_path, source, options, bits, invert)
    for staged, streamed in zip(outputs["staged"], outputs["streamed"]):
        assert streamed.bits == bits and np.array_equal(staged.pixels, streamed.pixels)


def test_streamed_png_is_standard_and_deterministic(tmp_path, small_bands):
    source = _height_file(tmp_path, shape=(90, 61))
    first, second = tmp_path / "a.png", tmp_path / "b.png"
    for path in (first, second):
        convert.height_to_maps(source, packed_path=path, stream=True)
    assert first.read_bytes() == second.read_bytes()  # whatever order the bands finished in
    staged = tmp_path / "staged.png"
    convert.height_to_maps(source, packed_path=staged, stream=False)
    codes = images.quantize(images.read_image(staged).pixels, 8)
    for reader, decoded in _decoded_by_every_reader(first, codes.shape):
        assert np.array_equal(decoded, codes), reader
    # Row 0 is the stored lead band (filter None: it waits for the map's last rows); every
    # later band's first row uses a filter that does not read the row above (None or Sub).
    raw = np.frombuffer(zlib.decompress(_idat_stream(first.read_bytes())[1]), np.uint8)
    kinds = raw.reshape(90, -1)[:, 0]
    step = min(png.rows_per_band(61, 4, np.uint8), -(-90 // streaming.MIN_BANDS))
    starts = list(range(1, 90, step))  # after the lead band of filter_radius("central") = 1 row
    assert kinds[0] == png.NONE and len(starts) > 5
    assert set(kinds[starts].tolist()) <= {png.NONE, png.SUB}
    assert len(set(kinds.tolist())) > 2  # other rows choose freely


def test_a_truncated_file_writes_nothing(tmp_path, small_bands):
    source = _height_file(tmp_path, shape=(200, 97))
    data = source.read_bytes()
    source.write_bytes(data[: len(data) // 2])
    packed = tmp_path / "out" / "p.png"
    packed.parent.mkdir()
    packed.write_bytes(b"an older output")
    with pytest.raises(ImageReadError, match="corrupt or truncated") as caught:
        convert.height_to_maps(source, packed_path=packed, normal_path=tmp_path / "out" / "n.png",
                               stream=True)
    assert caught.value.path == str(source)
    assert sorted(os.listdir(packed.parent)) == ["p.png"]  # no temporaries, no normal map
    assert packed.read_bytes() == b"an older output"


@pytest.mark.parametrize("change,expected", [
    ({}, True),
    ({"channels": 3}, False),  # RGB: gray-or-luminance looks at the whole image
    ({"sample_type": "half"}, False),  # float: NaN checks and the true range first
    ({"width": 100, "height": 100}, False),  # small: below MIN_PIXELS by default
])
def test_applies_to_large_integer_gray_files_only(change, expected):
    fields = dict(width=4096, height=2048, channels=1, sample_type="uint16", bits=16, path="h")
    fields.update(change)
    header = images.ImageHeader(**fields)
    assert streaming.applies(header, normals.NormalOptions(), ["p.png"], 8) is expected
    assert streaming.applies(header, normals.NormalOptions(edges="auto"), ["p.png"], 8) is expected
    assert not streaming.applies(header, normals.NormalOptions(), ["p.tif"], 8)
    assert not streaming.applies(header, normals.NormalOptions(scale=1e30), ["p.png"], 8)


@pytest.mark.parametrize("command,output", [("pack", "packed_path"), ("normal", "normal_path")])
def test_commands_take_the_streamed_path_on_a_large_map(tmp_path, small_bands, monkeypatch,
                                                        command, output):
    source = _height_file(tmp_path, shape=(150, 130))
    staged = tmp_path / "staged.png"
    # The commands' default edges are "auto" (normals.FILE_EDGES_DEFAULT).
    convert.height_to_maps(source, **{output: staged}, stream=False,
                           options=normals.NormalOptions(edges=normals.FILE_EDGES_DEFAULT))
    monkeypatch.setattr(streaming, "MIN_PIXELS", 150 * 130)  # this map counts as large
    calls = []
    original = streaming.height_to_pngs
    monkeypatch.setattr(streaming, "height_to_pngs",
                        lambda *args, **kwargs: calls.append(1) or original(*args, **kwargs))
    out = tmp_path / "out.png"
    result = CliRunner().invoke(cli, [command, str(source), "-o", str(out), "-q"],
                                catch_exceptions=False)
    assert result.exit_code == 0, result.output
    assert calls == [1]
    streamed = images.read_image(out).pixels
    assert streamed.shape[2] == (4 if command == "pack" else 3)
    assert np.array_equal(streamed, images.read_image(staged).pixels)


def test_png_bands_encoded_out_of_order_decode_exactly(tmp_path, monkeypatch):
    monkeypatch.setattr(png, "_BAND_BYTES", 500)
    rng = np.random.default_rng(3)
    codes = rng.integers(0, 65536, (41, 23, 2)).astype(np.uint16)
    codes[10:30] = codes[10:11] + np.arange(23, dtype=np.uint16)[:, None]  # Up/Paeth rows
    bands = png.PngBands(41, 23, 2, np.uint16, level=1)
    assert len(bands.band_ranges) > 3
    with pytest.raises(ValueError, match="not encoded"):
        bands.write(str(tmp_path / "early.png"))
    for index in reversed(range(len(bands.band_ranges))):
        start, stop = bands.band_ranges[index]
        bands.encode(index, codes[start:stop])
    with pytest.raises(ValueError, match="must be"):
        bands.encode(0, codes[:1])
    path = tmp_path / "bands.png"
    bands.write(str(path))
    for reader, decoded in _decoded_by_every_reader(path, codes.shape):
        assert np.array_equal(decoded, codes), reader


def test_image_rows_put_together_equal_read_image(tmp_path):
    source = _height_file(tmp_path, channels=2, bits=8, shape=(37, 29))
    with images.ImageRows(source) as rows:
        assert (rows.header.width, rows.header.height, rows.header.channels) == (29, 37, 2)
        bands = [rows.read(start, min(37, start + 5)) for start in range(0, 37, 5)]
    assert np.array_equal(np.concatenate(bands), images.read_image(source).pixels)


def _auto_case(tmp_path, kind):
    """Height files for the edge guess of "auto": tiles, does not tile, and two maps whose
    first rows mislead the guess (so the bands are computed twice)."""
    rows, cols = 160, 90
    y, x = np.mgrid[0:rows, 0:cols].astype(np.float32)
    periodic = 0.5 + 0.2 * np.sin(2 * np.pi * x / cols) * np.cos(2 * np.pi * y / rows)
    height = {
        "tiles": periodic,
        "ramp": 0.1 + 0.8 * x / cols,  # the horizontal seam shows from the first row
        # Tiles across (every row) but not down: the guess from the first rows is wrap.
        "vertical seam": periodic * 0.5 + 0.4 * y / rows,
        # Two rows jump across the horizontal seam: the first 40 rows fail the seam test
        # (ratio 5.3), the whole map passes it (2.5).
        "misleading top": periodic + np.where((y < 2) & (x == 0), np.float32(0.45), 0),
    }[kind]
    path = tmp_path / "auto.png"
    images.write_image(path, height.astype(np.float32), bits=16)
    return path


@pytest.mark.parametrize("kind,edges,redone", [("tiles", "wrap", 0.0), ("ramp", "clamp", 0.0),
                                               ("vertical seam", "clamp", 1.0),
                                               ("misleading top", "wrap", 1.0)])
def test_auto_edges_match_the_staged_choice(tmp_path, small_bands, monkeypatch, kind, edges,
                                            redone):
    # The guess looks at the first 40 rows (2 bands of 20 rows plus the filter radius).
    monkeypatch.setattr(png, "_BAND_BYTES", 20 * (1 + 90 * 4))
    monkeypatch.setattr(streaming, "MIN_BANDS", 1)  # bands of 20 rows, not 160 / 32
    source = _auto_case(tmp_path, kind)
    options = normals.NormalOptions(edges="auto", scale=0.05)
    results = {}
    for stream in (False, True):
        out = tmp_path / f"p{stream}.png"
        results[stream] = convert.height_to_maps(source, packed_path=out, options=options,
                                                 stream=stream)
        results[stream].pixels = images.read_image(out).pixels
    staged, streamed = results[False], results[True]
    assert staged.options["edges"] == streamed.options["edges"] == edges
    assert streamed.seconds["redone"] == redone  # the guess was wrong exactly where expected
    assert streamed.warnings == staged.warnings
    assert np.array_equal(staged.pixels, streamed.pixels)


def test_seam_sums_in_any_chunks_agree_with_seam_ratio():
    rng = np.random.default_rng(8)
    pixels = rng.random((75, 33, 2)).astype(np.float32)
    pixels[:, -1] += 0.5  # a horizontal seam
    expected = seams_module.seam_ratio(pixels)
    # The definition written out: means of |jumps| across each seam and inside, in float64.
    data = pixels.astype(np.float64)
    slack = 1 / 65535
    by_hand = (np.abs(data[:, 0] - data[:, -1]).mean() / (np.abs(np.diff(data, axis=1)).mean()
                                                          + slack),
               np.abs(data[0] - data[-1]).mean() / (np.abs(np.diff(data, axis=0)).mean() + slack))
    np.testing.assert_allclose(expected, by_hand, rtol=1e-12)  # summation order only
    sums = seams_module.SeamSums()
    for start, stop in ((0, 1), (1, 30), (30, 31), (31, 75)):
        sums.add(pixels[start:stop])
    np.testing.assert_allclose(sums.ratios(), expected, rtol=1e-12)
    assert seams_module.seam_ratio(np.zeros((1, 5))) == (0.0, 0.0)  # no pairs: no seam


def test_png_bands_written_as_they_come_with_a_stored_lead_band(tmp_path, monkeypatch):
    monkeypatch.setattr(png, "_BAND_BYTES", 400)
    rng = np.random.default_rng(5)
    codes = rng.integers(0, 256, (57, 31, 4)).astype(np.uint8)
    codes[20:40] = codes[20:21]  # rows that Up would zero
    # The lead band is 2 rows, over 65,535 bytes wide in a second case: several stored blocks.
    for lead, wide in ((2, codes), (1, np.repeat(codes, 530, axis=1))):
        bands = png.PngBands(len(wide), wide.shape[1], 4, np.uint8, lead_rows=lead)
        assert bands.band_ranges[0] == (0, lead)
        path = tmp_path / f"grown{lead}.png"
        bands.open(str(path))
        order = list(range(1, len(bands.band_ranges))) + [0]  # the lead band last
        for index in order[:3]:
            start, stop = bands.band_ranges[index]
            bands.encode(index, np.zeros_like(wide[start:stop]))  # a first try, thrown away
        bands.reset()
        for index in order:
            start, stop = bands.band_ranges[index]
            bands.encode(index, wide[start:stop])
            if index == 3:  # bands 1-3 are in the file before band 0 is encoded
                assert path.stat().st_size > 3 * 400 // 2
        bands.close()
        for reader, decoded in _decoded_by_every_reader(path, wide.shape):
            assert np.array_equal(decoded, wide), (lead, reader)
