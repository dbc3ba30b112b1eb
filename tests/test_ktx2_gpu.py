"""What the GPU sees of a KTX2 file: the OpenGL driver's decode of the transcoder's blocks
(surfmaps/render/gpu_blocks.py), the per-target angle table (surfmaps/render/ktx2_gpu.py) and
``surfmaps info FILE.ktx2`` with and without OpenGL."""

from __future__ import annotations

import json
import math
import struct
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import RenderUnavailableError
from surfmaps.files import ktx2
from surfmaps.maps import mip_chains, normals
from surfmaps.render import context, gpu_blocks, ktx2_gpu

from conftest import needs_basisu, needs_transcoder

try:
    import opengl_basisu
except ImportError:
    opengl_basisu = None
needs_gl = pytest.mark.skipif(not context.available(), reason="no OpenGL 3.3 context (EGL)")

SIZE = 32
CONSTANT = (90, 170, 230)


def _smooth_levels():
    """A smooth normal map (slopes up to 0.3, one period across) and its renormalised chain,
    as 8-bit codes per level."""
    y, x = np.mgrid[0:SIZE, 0:SIZE] / SIZE
    n = np.stack([0.3 * np.sin(2 * np.pi * x), 0.3 * np.cos(2 * np.pi * y), np.ones_like(x)], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    chain = mip_chains.build_chain(n.astype(np.float32), 0.4, rule="renormalize")
    return [normals.encode(level.normal, 8) for level in chain.levels]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """The smooth chain, a constant-colour chain and a one-level file, encoded once."""
    folder = tmp_path_factory.mktemp("ktx2gpu")
    smooth = _smooth_levels()
    constant = [np.broadcast_to(np.array(CONSTANT, np.uint8), lv.shape).copy() for lv in smooth]
    return {
        "smooth": (ktx2.encode_levels(folder / "smooth.ktx2", smooth), smooth),
        "constant": (ktx2.encode_levels(folder / "constant.ktx2", constant), constant),
        "short": (ktx2.encode_levels(folder / "short.ktx2", smooth[:1]), smooth[:1]),
    }


def _levels(path):
    data = Path(path).read_bytes()
    header = ktx2.parse_header(data)
    return data, [header.level_size(i) for i in range(len(header.levels))]


@needs_transcoder
def test_formats_agree_with_the_transcoders_table():
    # Two sources for each enum: gl.xml as typed in gpu_blocks, opengl-basisu's own table.
    for name in ("bc5", "bc7", "astc_4x4", "etc2"):
        info, block = opengl_basisu.Target(name).info, gpu_blocks.FORMATS[name]
        assert (block.gl_internal_format, block.block_bytes) == (info.gl_internal_format,
                                                                 info.bytes_per_block)
        assert set(block.extensions) <= set(info.extensions) and info.block == (4, 4)
    assert gpu_blocks.FORMATS["eac_rg11"].gl_internal_format == 0x9272  # GL_COMPRESSED_RG11_EAC


@needs_gl
def test_gl_bc5_of_a_hand_block_and_state_restored():
    # The block of test_mips_files.test_decode_bc5_by_hand: red all index 2 of e0 = 200 > e1 =
    # 100, (6·200 + 100) / 7 = 185.71; green e0 = 10 <= e1 = 250: texel 0 index 7 (255), texel
    # 1 index 6 (0), the rest index 3, (3·10 + 2·250) / 5 = 106. The constants and endpoints
    # are exact in every decoder; an interpolant is rounded to nearest by decode_bc5, while a
    # driver may interpolate in float and truncate (D3D leaves the rounding open; llvmpipe
    # gives 105 for the exact 106): one code either way.
    red = bytes([200, 100]) + sum(2 << (3 * t) for t in range(16)).to_bytes(6, "little")
    green = bytes([10, 250]) + (7 | (6 << 3) | sum(3 << (3 * t) for t in range(2, 16))
                                ).to_bytes(6, "little")
    ctx = context.get_context()
    bound = ctx.texture((2, 2), 4)
    bound.use(0)
    gl = gpu_blocks._functions()
    before = gpu_blocks._integer(gl, 0x8069)  # GL_TEXTURE_BINDING_2D
    image = gpu_blocks.decode(red + green, 4, 4, "bc5")
    assert gpu_blocks._integer(gl, 0x8069) == before != 0
    bound.release()
    assert image.shape == (4, 4, 4)
    assert set(np.unique(image[..., 0])) <= {185, 186}
    assert image[0, 0, 1] == 255 and image[0, 1, 1] == 0
    assert set(np.unique(image.reshape(16, 4)[2:, 1])) <= {105, 106}
    assert np.all(image[..., 2] == 0) and np.all(image[..., 3] == 255)  # RG reads as (r, g, 0, 1)
    with pytest.raises(ValueError, match="needs 16 bytes"):
        gpu_blocks.decode(red, 4, 4, "bc5")


@needs_gl
def test_a_format_the_driver_lacks_is_refused(monkeypatch):
    lacking = gpu_blocks.BlockFormat("bc5", 0x8DBD, 16, "rg", ("GL_NO_such_extension",), None)
    monkeypatch.setitem(gpu_blocks.FORMATS, "bc5", lacking)
    assert not gpu_blocks.supported("bc5")
    with pytest.raises(RenderUnavailableError, match="does not decode bc5"):
        gpu_blocks.decode(bytes(16), 4, 4, "bc5")


@needs_gl
@needs_transcoder
@needs_basisu
def test_gl_bc5_equals_the_numpy_decoder(files):
    # Two independent BC4 decoders (the driver's, ktx2.decode_bc5) on every level, 1x1 included:
    # equal to the rounding of the interpolants (±1 code, the hand block above).
    data, sizes = _levels(files["smooth"][0])
    for i, (width, height) in enumerate(sizes):
        blocks = ktx2.transcode(data, i, "bc5")
        by_gl = gpu_blocks.decode(blocks, width, height, "bc5")[..., :2].astype(int)
        by_numpy = ktx2.decode_bc5(blocks, width, height).astype(int)
        assert np.abs(by_gl - by_numpy).max() <= 1, i
        assert np.mean(by_gl == by_numpy) > 0.5, i  # most texels sit on an endpoint or agree


@needs_gl
@needs_transcoder
@needs_basisu
def test_gl_decodes_of_constant_and_smooth_maps(files):
    # Constant colour: UASTC stores a solid 4x4 block exactly (its solid-colour mode), which
    # transcodes to an ASTC void-extent block (exact) and a BC7 solid block (exact for every
    # 8-bit colour in basisu's tables); so RGBA8, ASTC and BC7 give the source codes. The
    # two-channel targets keep red exactly (a solid BC4/EAC block) and show the known fault:
    # green comes from the (opaque) alpha.
    data, sizes = _levels(files["constant"][0])
    for i, (width, height) in enumerate(sizes):
        assert np.all(ktx2.transcode(data, i)[..., :3] == CONSTANT)
        for name in ("astc_4x4", "bc7"):
            decoded = gpu_blocks.decode(ktx2.transcode(data, i, name), width, height, name)
            assert np.all(decoded[..., :3] == CONSTANT), (i, name)
        for name in ("bc5", "eac_rg11"):
            decoded = gpu_blocks.decode(ktx2.transcode(data, i, name), width, height, name)
            assert np.abs(decoded[..., 0].astype(int) - CONSTANT[0]).max() <= 1, (i, name)
            assert np.all(decoded[..., 1] == 255), (i, name)
    # Smooth map: ASTC 4x4 is the UASTC block itself (two decoders of one ASTC block: equal to
    # the UNORM8 rounding, 1 code); BC7 re-expresses each UASTC mode with the same or more
    # endpoint precision (1 code of rounding, 2 allowed). Against the source, UASTC level 2's
    # own loss on this map (measured 4 codes; a swapped channel or level is > 30).
    data, sizes = _levels(files["smooth"][0])
    for i, (width, height) in enumerate(sizes):
        reference = ktx2.transcode(data, i).astype(int)
        source = files["smooth"][1][i].astype(int)
        for name, bound in (("astc_4x4", 1), ("bc7", 2)):
            decoded = gpu_blocks.decode(ktx2.transcode(data, i, name), width, height, name)
            assert np.abs(decoded[..., :3].astype(int) - reference[..., :3]).max() <= bound
            assert np.abs(decoded[..., :3].astype(int) - source).max() <= 6, (i, name)
        assert np.abs(reference[..., :3] - source).max() <= 6, i


@needs_gl
@needs_transcoder
@needs_basisu
def test_info_json_has_every_target_for_every_level(files):
    path = files["smooth"][0]
    result = CliRunner().invoke(cli, ["info", str(path), "--json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    gpu = report["gpu"]
    assert gpu["decoder"] and len(gpu["levels"]) == len(report["levels"]) == 6
    for row in gpu["levels"]:
        assert set(row) == set(ktx2_gpu.TARGETS)
        for cell in row.values():
            assert all(math.isfinite(v) for v in cell.values())
            assert cell["p50_deg"] <= cell["p95_deg"] <= cell["max_deg"]
    level0 = gpu["levels"][0]
    assert level0["astc_4x4"]["max_deg"] < 0.5 and level0["bc7"]["p95_deg"] < 1.5
    # RGB UASTC -> BC5 / EAC RG11: green = 1 bends every normal (y = 1, z = 0): tens of degrees.
    assert level0["bc5"]["p50_deg"] > 45 and level0["eac_rg11"]["p50_deg"] > 45
    assert any("BC5" in w for w in report["warnings"])
    human = CliRunner().invoke(cli, ["info", str(path)])
    assert human.exit_code == 0 and "EAC RG11" in human.output and "ASTC 4x4" in human.output
    assert len([line for line in human.output.splitlines() if line.strip()[:1].isdigit()]) == 6


@needs_transcoder
@needs_basisu
def test_info_without_gl_says_why_and_keeps_the_rest(files, monkeypatch):
    monkeypatch.setattr(context, "_CONTEXT", None)
    monkeypatch.setenv("SURFMAPS_GL_BACKEND", "no-such-backend")
    path = files["short"][0]
    result = CliRunner().invoke(cli, ["info", str(path)])
    assert result.exit_code == 0, result.output
    assert "needs OpenGL" in result.output and "Traceback" not in result.output
    assert "1 of 6 levels" in result.output and "BC5" in result.output  # the warnings
    report = json.loads(CliRunner().invoke(cli, ["info", str(path), "--json"]).stdout)
    assert report["gpu"]["decoder"] is None and "no-such-backend" in report["gpu"]["reason"]
    assert report["levels"][0]["unit_length_error"] < 0.05


@needs_transcoder
@needs_basisu
def test_info_warns_about_srgb_transfer(files, tmp_path):
    data = bytearray(Path(files["smooth"][0]).read_bytes())
    (dfd_offset,) = struct.unpack_from("<I", data, 48)
    data[dfd_offset + 14] = ktx2.TRANSFER_SRGB
    path = tmp_path / "srgb.ktx2"
    path.write_bytes(bytes(data))
    report = ktx2.describe(path)
    assert report["transfer"] == "sRGB" and report["normal_map"] is True
    assert any(w.startswith("sRGB transfer on a normal map") for w in report["warnings"])
    assert not any("sRGB" in w for w in ktx2.describe(files["smooth"][0])["warnings"])


def _fake(width, height, *, offset=None, length=64, raw=None, kvd=(0, 0)):
    """A one-level UASTC + zstd KTX2 header claiming ``width`` x ``height``."""
    dfd = bytearray(44)
    dfd[12], dfd[14] = ktx2.MODEL_UASTC, ktx2.TRANSFER_LINEAR
    head = ktx2.IDENTIFIER + struct.pack("<9I", 0, 1, width, height, 0, 0, 1, 1, 2)
    head += struct.pack("<4I2Q", 104, len(dfd), *kvd, 0, 0)
    blocks = -(-width // 4) * -(-height // 4) * 16
    head += struct.pack("<3Q", 148 if offset is None else offset, length,
                        blocks if raw is None else raw)
    return head + bytes(dfd) + b"\0" * length


@pytest.mark.parametrize("data, message", [
    (_fake(1 << 20, 1 << 20), "over the limit"),            # 2^40 texels claimed
    (_fake(16384, 16384, raw=256), "claims 256 bytes"),     # within the limit, tiny level
    (_fake(64, 64, offset=1 << 40), "past the end"),        # the level index points away
    (_fake(64, 64, kvd=(1 << 20, 8)), "key/value"),         # so does the key/value block
], ids=["huge", "small-level", "past-end", "kvd-past-end"])
def test_info_on_hostile_ktx2_is_one_line(tmp_path, data, message):
    path = tmp_path / "bad.ktx2"
    path.write_bytes(data)
    result = CliRunner().invoke(cli, ["info", str(path)])
    assert result.exit_code != 0
    assert len(result.output.strip().splitlines()) == 1, result.output
    assert str(path) in result.output and message in result.output
