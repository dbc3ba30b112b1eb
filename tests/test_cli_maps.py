"""The map commands end to end: normal, pack, unpack, info, and their bad-input behaviour."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.files import images
from surfmaps.maps import normals

from conftest import SAMPLES


def run(*args):
    result = CliRunner().invoke(cli, [str(a) for a in args], catch_exceptions=False)
    return result


@pytest.fixture
def height_file(tmp_path):
    path = tmp_path / "in" / "bump_height.png"
    path.parent.mkdir()
    row, col = np.mgrid[0:32, 0:48]
    height = 0.5 + 0.3 * np.sin(2 * np.pi * col / 48) * np.sin(2 * np.pi * row / 32)
    images.write_image(path, height.astype(np.float32), bits=16)
    return path


def test_normal_command_matches_the_library(height_file, tmp_path):
    out = tmp_path / "n.png"
    result = run("normal", height_file, "-o", out, "--scale", "0.1", "--filter", "sobel3", "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["outputs"] == [str(out)]
    height, _ = images.read_height(height_file)
    expected = normals.encode(normals.from_height(
        height, normals.NormalOptions(scale=0.1, filter="sobel3")), 8)
    assert np.array_equal(images.quantize(images.read_image(out).pixels, 8), expected)


def test_depth_and_texture_size_equal_the_scale(height_file, tmp_path):
    run("normal", height_file, "-o", tmp_path / "a.png", "--scale", "0.025")
    run("normal", height_file, "-o", tmp_path / "b.png", "--depth", "5", "--texture-size", "200")
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()


def test_directx_convention_flips_green_only(height_file, tmp_path):
    run("normal", height_file, "-o", tmp_path / "gl.png", "--bits", "16")
    run("normal", height_file, "-o", tmp_path / "dx.png", "--bits", "16", "--convention", "directx")
    gl = images.read_image(tmp_path / "gl.png").pixels
    dx = images.read_image(tmp_path / "dx.png").pixels
    assert np.array_equal(gl[..., [0, 2]], dx[..., [0, 2]])
    np.testing.assert_allclose(dx[..., 1], 1 - gl[..., 1], atol=1.5 / 65535)


def test_pack_then_unpack_is_bit_exact_in_16_bits(height_file, tmp_path):
    packed = tmp_path / "packed.png"
    assert run("pack", height_file, "-o", packed, "--bits", "16", "--report-error").exit_code == 0
    image = images.read_image(packed)
    assert image.channels == 4 and image.bits == 16
    height, _ = images.read_height(height_file)
    assert np.array_equal(images.quantize(image.pixels[..., 3], 16), images.quantize(height, 16))
    assert run("unpack", packed, "-o", tmp_path / "split").exit_code == 0
    normal = images.read_image(tmp_path / "split" / "packed_normal.png")
    alpha = images.read_image(tmp_path / "split" / "packed_height.png")
    assert np.array_equal(normal.pixels, image.pixels[..., :3])
    assert np.array_equal(alpha.pixels[..., 0], image.pixels[..., 3])


def test_pack_with_a_given_normal_map(height_file, tmp_path):
    run("normal", height_file, "-o", tmp_path / "n.png", "--scale", "0.3")
    result = run("pack", height_file, "--normal", tmp_path / "n.png", "-o", tmp_path / "p.png")
    assert result.exit_code == 0, result.output
    packed = images.quantize(images.read_image(tmp_path / "p.png").pixels, 8)
    given = images.quantize(images.read_image(tmp_path / "n.png").pixels, 8)
    assert np.abs(packed[..., :3].astype(int) - given).max() <= 1  # decode + re-encode


def test_info_reports_tiling(tmp_path):
    result = run("info", SAMPLES / "bricks_height.png", "--json")
    report = json.loads(result.stdout)
    assert report["width"] == 512 and report["bits"] == 16 and report["tiles_seamlessly"]
    ramp = np.tile(np.linspace(0, 1, 64, dtype=np.float32), (64, 1))
    images.write_image(tmp_path / "ramp.png", ramp, bits=16)
    report = json.loads(run("info", tmp_path / "ramp.png", "--json").stdout)
    assert not report["tiles_seamlessly"]


def test_eight_bit_source_warns_about_banding(tmp_path):
    images.write_image(tmp_path / "h8.png", np.random.default_rng(0).random((8, 8)), bits=8)
    result = run("normal", tmp_path / "h8.png", "-o", tmp_path / "n.png")
    assert "8-bit height map" in result.stderr


def _bad_inputs(folder):
    folder.mkdir()
    (folder / "zero_height.png").write_bytes(b"")
    (folder / "text_height.png").write_text("not an image")
    images.write_image(folder / "ok.png", np.random.default_rng(0).random((64, 64)), bits=16)
    data = (folder / "ok.png").read_bytes()
    (folder / "cut_height.png").write_bytes(data[: len(data) // 3])
    nan = np.zeros((4, 4), np.float32)
    nan[1, 2] = np.nan
    images.write_image(folder / "nan_height.exr", nan, bits="float", allow_nonfinite=True)
    import OpenImageIO as oiio

    five = str(folder / "five_height.exr")
    output = oiio.ImageOutput.create(five)
    output.open(five, oiio.ImageSpec(4, 4, 5, oiio.HALF))
    output.write_image(np.zeros((4, 4, 5), np.float32))
    output.close()
    return {
        "five_height.exr": "unsupported channel count 5",
        "missing_height.png": "no such file",
        "zero_height.png": "empty file",
        "text_height.png": "cannot decode",
        "cut_height.png": "corrupt or truncated",
        "nan_height.exr": "non-finite",
    }


@pytest.mark.parametrize("command", ["normal", "pack"])
def test_bad_inputs_exit_1_with_one_line_and_no_output(tmp_path, command):
    cases = _bad_inputs(tmp_path / "bad")
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    for name, reason in cases.items():
        bad = tmp_path / "bad" / name
        proc = subprocess.run(
            [sys.executable, "-m", "surfmaps.cli.main", command, str(bad), "-o",
             str(out_dir / "result.png")], capture_output=True, text=True)
        assert proc.returncode == 1, (name, proc.stderr)
        lines = [line for line in proc.stderr.splitlines() if not line.startswith("libpng")]
        assert len(lines) == 1, proc.stderr
        assert str(bad) in lines[0] and reason in lines[0]
        assert list(out_dir.iterdir()) == [], f"{name} left files behind"


def test_usage_errors_exit_2(height_file, tmp_path):
    result = run("normal", height_file, "-o", tmp_path / "n.png", "--scale", "1",
                 "--depth", "1", "--texture-size", "2")
    assert result.exit_code == 2
    result = run("normal", height_file, "-o", tmp_path / "n.png", "--scale", "-1")
    assert result.exit_code == 2 and "scale" in result.stderr
    assert not (tmp_path / "n.png").exists()


def test_clean_nonfinite_flag(tmp_path):
    values = np.full((4, 4), 0.5, np.float32)
    values[0, 0] = np.inf
    images.write_image(tmp_path / "h.exr", values, bits="float", allow_nonfinite=True)
    result = run("normal", tmp_path / "h.exr", "-o", tmp_path / "n.exr", "--bits", "float",
                 "--clean-nonfinite")
    assert result.exit_code == 0, result.output
    assert np.isfinite(images.read_image(tmp_path / "n.exr").pixels).all()
