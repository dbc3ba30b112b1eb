"""surfmaps mips: KTX2 container (surfmaps/files/ktx2.py), texture and glTF outputs (surfmaps/maps/mips.py)."""

from __future__ import annotations

import base64
import json
import shutil
import struct
import subprocess

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import ImageFormatError, ImageReadError
from surfmaps.files import images, ktx2
from surfmaps.gltf import accessors
from surfmaps.gltf import document as gd
from surfmaps.maps import ggx_fit, mip_chains, normals
from surfmaps.maps import mips as mips_files

import gltf_fixtures as gf
from conftest import REPO, needs_basisu

VALIDATOR = REPO / "tests" / "peers" / "node_modules" / "gltf-validator"


def _bumpy(h=16, w=24, seed=0):
    rng = np.random.default_rng(seed)
    return ggx_fit._normalize(rng.normal(0, 0.25, (h, w, 3)).astype(np.float32) + [0, 0, 1])


def _fake_single(width, height, payload, dfd=b"D" * 44):
    """A one-level KTX2 file as basisu writes it (no KVD), with ``payload`` as its level."""
    dfd = bytearray(dfd)
    dfd[12], dfd[14] = ktx2.MODEL_UASTC, ktx2.TRANSFER_LINEAR
    header = ktx2.IDENTIFIER + struct.pack("<9I", 0, 1, width, height, 0, 0, 1, 1, 2)
    dfd_offset = 80 + 24
    header += struct.pack("<4I2Q", dfd_offset, len(dfd), 0, 0, 0, 0)
    data_offset = dfd_offset + len(dfd)
    header += struct.pack("<3Q", data_offset, len(payload), 16 * len(payload))
    return header + bytes(dfd) + payload


def test_assemble_by_hand():
    # Three levels 8x4, 4x2, 2x1: level 0 first in the index, smallest level first in the file.
    singles = [_fake_single(8, 4, b"A" * 7), _fake_single(4, 2, b"BB"), _fake_single(2, 1, b"C")]
    data = ktx2.assemble(singles, writer="test")
    header = ktx2.parse_header(data)
    assert (header.width, header.height, len(header.levels)) == (8, 4, 3)
    assert header.codec == "UASTC" and header.transfer == ktx2.TRANSFER_LINEAR
    assert header.supercompression == ktx2.SUPERCOMPRESSION_ZSTD
    assert header.key_values == {"KTXwriter": "test"}
    bodies = [data[e.offset:e.offset + e.length] for e in header.levels]
    assert bodies == [b"A" * 7, b"BB", b"C"]
    assert header.levels[2].offset < header.levels[1].offset < header.levels[0].offset
    assert header.levels[0].offset + 7 == len(data)
    assert [e.uncompressed_length for e in header.levels] == [112, 32, 16]
    with pytest.raises(ImageFormatError):  # level 1 of the wrong size
        ktx2.assemble([singles[0], _fake_single(3, 2, b"x")], writer="t")
    with pytest.raises(ImageReadError):
        ktx2.parse_header(b"not a ktx2 file" * 10)


@needs_basisu
def test_encode_levels_round_trip_through_the_transcoder(tmp_path):
    opengl_basisu = pytest.importorskip("opengl_basisu", reason="opengl-basisu transcoder")
    assert opengl_basisu
    chain = mip_chains.build_chain(_bumpy(), 0.4, rule="renormalize")
    levels = [normals.encode(lv.normal, 8) for lv in chain.levels]
    path = ktx2.encode_levels(tmp_path / "mips.ktx2", levels)
    data = open(path, "rb").read()
    header = ktx2.parse_header(data)
    assert [header.level_size(i) for i in range(len(header.levels))] == \
        [(w, h) for h, w in mip_chains.level_sizes(16, 24)]
    assert header.transfer == ktx2.TRANSFER_LINEAR and header.codec == "UASTC"
    for i, level in enumerate(chain.levels):
        rgba = ktx2.transcode(data, i)
        assert rgba.shape[:2] == level.size
        decoded = normals.decode(rgba[..., :3])
        angle = np.degrees(np.arccos(np.clip(np.sum(decoded * level.normal, -1), -1, 1)))
        # UASTC on a noise map (the hardest case: no two neighbours alike); smooth maps do
        # far better (docs/mips.md). The bound catches a swapped level or channel (tens of °).
        assert np.percentile(angle, 50) < 8, (i, np.percentile(angle, 50))


def test_encode_levels_refuses_sizes_not_multiple_of_4(tmp_path):
    with pytest.raises(ImageFormatError, match="multiples of 4"):
        ktx2.encode_levels(tmp_path / "x.ktx2", [np.zeros((6, 8, 3), np.uint8)])
    assert not (tmp_path / "x.ktx2").exists()


@needs_basisu
def test_cli_texture_to_ktx2_and_png_folder(tmp_path):
    normal = _bumpy(12, 20)
    texture = tmp_path / "bumps.png"
    images.write_image(texture, normals.encode(normal, 16), bits=16)
    out = tmp_path / "bumps.ktx2"
    result = CliRunner().invoke(cli, ["mips", str(texture), "--roughness", "0.35", "-o",
                                      str(out), "--json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert [lv["width"] for lv in report["levels"]] == [20, 10, 5, 2, 1]
    for path in (out, tmp_path / "bumps_roughness.ktx2"):
        header = ktx2.read_header(path)
        assert len(header.levels) == 5 and header.transfer == ktx2.TRANSFER_LINEAR
    folder = tmp_path / "levels"
    result = CliRunner().invoke(cli, ["mips", str(texture), "-o", f"{folder}/"])
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in folder.iterdir())
    assert names == sorted([f"bumps_normal_L{i}.png" for i in range(5)]
                           + [f"bumps_roughness_L{i}.png" for i in range(5)])
    # The folder's levels are the library's chain, to 16-bit rounding.
    chain = mip_chains.build_chain(mip_chains.unit_normals(
        images.read_image(texture).pixels, encoded=True), 0.5)
    level2 = images.read_image(folder / "bumps_roughness_L2.png")
    assert level2.bits == 16
    np.testing.assert_allclose(level2.pixels[..., 0], chain.levels[2].roughness, atol=1e-4)


def test_cli_errors_are_one_line(tmp_path):
    texture = tmp_path / "odd.png"
    images.write_image(texture, normals.encode(_bumpy(6, 10), 8), bits=8)
    result = CliRunner().invoke(cli, ["mips", str(texture), "-o", str(tmp_path / "o.ktx2")])
    assert result.exit_code == 1 and "multiples of 4" in result.output
    assert len(result.output.strip().splitlines()) == 1
    result = CliRunner().invoke(cli, ["mips", str(texture), "--roughness", "2", "-o",
                                      f"{tmp_path}/f/"])
    assert result.exit_code == 2 and "roughness must be in [0, 1]" in result.output
    result = CliRunner().invoke(cli, ["mips", str(texture), "-o", str(tmp_path / "o.jpg")])
    assert result.exit_code == 2


def _png_data_uri(pixels: np.ndarray, tmp_path, name: str) -> str:
    path = tmp_path / name
    images.write_image(path, pixels, bits=8)
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode()


def _model(tmp_path):
    positions, normals_, uvs, indices = gf.grid(2)
    normal = normals.encode(_bumpy(16, 16, seed=4), 8)
    orm = np.zeros((16, 16, 3), np.uint8)
    orm[..., 0], orm[..., 1], orm[..., 2] = 200, 120, 30  # occlusion, roughness, metallic
    orm[::2, ::2, 1] = 60
    materials = [{"name": "bumpy", "normalTexture": {"index": 0},
                  "pbrMetallicRoughness": {"metallicRoughnessTexture": {"index": 1},
                                           "roughnessFactor": 0.8},
                  "occlusionTexture": {"index": 1}}]
    extra = {"textures": [{"source": 0}, {"source": 1}],
             "images": [{"uri": _png_data_uri(normal, tmp_path, "n.png")},
                        {"uri": _png_data_uri(orm, tmp_path, "orm.png")}]}
    doc, blob = gf.build([{"attributes": {"POSITION": positions, "NORMAL": normals_,
                                          "TEXCOORD_0": uvs},
                           "indices": indices, "material": 0}], materials=materials,
                         extra=extra)
    return gf.write_glb(tmp_path / "model.glb", doc, blob), orm


@needs_basisu
@pytest.mark.parametrize("fallback", [True, False])
def test_cli_gltf_in_place(tmp_path, fallback):
    model, orm = _model(tmp_path)
    out = tmp_path / "out.glb"
    args = ["mips", str(model), "-o", str(out), "--json"] + ([] if fallback else ["--no-fallback"])
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0, result.output
    source, written = gd.load(str(model)), gd.load(str(out))
    # Everything else kept: accessors, the original images, the material itself.
    for index in range(len(source.items("accessors"))):
        assert np.array_equal(accessors.read_accessor(source, index), accessors.read_accessor(written, index))
    for index in range(len(source.items("images"))):
        assert gd.image_bytes(source, index) == gd.image_bytes(written, index)
    assert written.items("materials") == source.items("materials")
    for texture in written.items("textures"):
        ext = texture["extensions"]["KHR_texture_basisu"]
        assert ("source" in texture) == fallback
        data = gd.image_bytes(written, ext["source"])
        header = ktx2.parse_header(data)
        assert (header.width, header.height, len(header.levels)) == (16, 16, 5)
    assert ("KHR_texture_basisu" in (written.json.get("extensionsRequired") or [])) != fallback
    # The ORM chain keeps occlusion (R) and metallic (B): constant maps stay constant.
    pytest.importorskip("opengl_basisu", reason="opengl-basisu transcoder")
    mr = gd.image_bytes(written, written.items("textures")[1]["extensions"][
        "KHR_texture_basisu"]["source"])
    for level in range(5):
        rgba = ktx2.transcode(mr, level)
        assert np.abs(rgba[..., 0].astype(int) - 200).max() <= 3
        assert np.abs(rgba[..., 2].astype(int) - 30).max() <= 3
    if shutil.which("node") and VALIDATOR.is_dir():
        run = subprocess.run(["node", str(REPO / "tests" / "peers" / "validate_gltf.js"),
                              str(model), str(out)], capture_output=True, text=True, timeout=120)
        before, after = [json.loads(line)["issues"] for line in run.stdout.splitlines()]
        assert after["numErrors"] == before["numErrors"] == 0


def test_decode_bc5_by_hand():
    # One 4x4 block per channel. Red: e0 = 200 > e1 = 100 (eight values), every index 2:
    # (6·200 + 1·100) / 7 = 185.7 -> 186. Green: e0 = 10 <= e1 = 250 (six values + 0, 255),
    # texel 0 index 7 (255), texel 1 index 6 (0), the rest index 3: (3·10 + 2·250) / 5 = 106.
    red_indices = sum(2 << (3 * t) for t in range(16))
    red = bytes([200, 100]) + red_indices.to_bytes(6, "little")
    green_indices = 7 | (6 << 3) | sum(3 << (3 * t) for t in range(2, 16))
    green = bytes([10, 250]) + green_indices.to_bytes(6, "little")
    image = ktx2.decode_bc5(red + green, 4, 4)
    assert image.shape == (4, 4, 2)
    assert np.all(image[..., 0] == 186)
    assert image[0, 0, 1] == 255 and image[0, 1, 1] == 0
    assert np.all(image.reshape(16, 2)[2:, 1] == 106)


@needs_basisu
def test_info_and_unpack_ktx2(tmp_path):
    pytest.importorskip("opengl_basisu", reason="opengl-basisu transcoder")
    chain = mip_chains.build_chain(_bumpy(8, 16), 0.4, rule="renormalize")
    path = ktx2.encode_levels(tmp_path / "n.ktx2", [normals.encode(lv.normal, 8)
                                                    for lv in chain.levels])
    result = CliRunner().invoke(cli, ["info", str(path), "--json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["codec"] == "UASTC" and report["transfer"] == "linear"
    assert [lv["width"] for lv in report["levels"]] == [16, 8, 4, 2, 1]
    assert report["normal_map"] is True
    # The known fault, reproduced: RGB UASTC -> BC5 has green = 1 everywhere.
    assert report["levels"][0]["bc5_green_mean"] == 1.0
    assert any("BC5" in w for w in report["warnings"])
    # A file with levels missing says so.
    short = ktx2.encode_levels(tmp_path / "short.ktx2", [normals.encode(chain.levels[0].normal,
                                                                        8)])
    assert any("1 of 5 levels" in w for w in ktx2.describe(short)["warnings"])
    result = CliRunner().invoke(cli, ["unpack", str(path), "-o", str(tmp_path / "u")])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in (tmp_path / "u").iterdir()) == [f"n_L{i}.png" for i in range(5)]
    level = images.read_image(tmp_path / "u" / "n_L1.png")
    assert level.pixels.shape == (4, 8, 3)


def _model_sizes(tmp_path, orm, sampler):
    positions, normals_, uvs, indices = gf.grid(2)
    normal = normals.encode(_bumpy(64, 64, seed=6), 8)
    materials = [{"name": "mixed", "normalTexture": {"index": 0},
                  "pbrMetallicRoughness": {"metallicRoughnessTexture": {"index": 1},
                                           "roughnessFactor": 0.8}}]
    extra = {"textures": [{"source": 0}, {"source": 1}],
             "images": [{"uri": _png_data_uri(normal, tmp_path, "n.png")},
                        {"uri": _png_data_uri(orm, tmp_path, "orm.png")}]}
    if sampler is not None:
        extra["samplers"] = [sampler]
        extra["textures"][1]["sampler"] = 0
    doc, blob = gf.build([{"attributes": {"POSITION": positions, "NORMAL": normals_,
                                          "TEXCOORD_0": uvs},
                           "indices": indices, "material": 0}], materials=materials,
                         extra=extra)
    return gf.write_glb(tmp_path / "model.glb", doc, blob)


@pytest.mark.parametrize("wrap", [gd.REPEAT, gd.CLAMP_TO_EDGE])
def test_gltf_roughness_texture_of_another_size(tmp_path, monkeypatch, wrap):
    # A 64² normal texture with a 32² ORM: the ORM's G is resampled to 64² for the fit
    # (bilinear at texel centres, the sampler's edge mode) and its chain keeps 32² .. 1².
    rng = np.random.default_rng(3)
    orm = np.zeros((32, 32, 3), np.uint8)
    orm[..., 0], orm[..., 2] = 180, 40
    orm[..., 1] = rng.integers(40, 230, (32, 32))
    model = _model_sizes(tmp_path, orm, {"wrapS": wrap, "wrapT": wrap})
    captured = []
    monkeypatch.setattr(mips_files, "_ktx2_bytes",
                        lambda levels, what, uastc_level: captured.append(levels) or b"KTX2")
    doc = gd.load(str(model))
    results = mips_files.add_ktx2_mips(doc, rule="renormalize")
    assert results[0].status == "converted" and "resampled" in " ".join(results[0].notes)
    normal_levels, mr_levels = captured
    assert [lv.shape[:2] for lv in normal_levels] == mip_chains.level_sizes(64, 64)
    assert [lv.shape[:2] for lv in mr_levels] == mip_chains.level_sizes(32, 32)
    np.testing.assert_array_equal(mr_levels[0], orm)  # level 0 as stored
    # Independent answer: 2x bilinear by hand (out[2i] = ¼v[i−1] + ¾v[i], out[2i+1] =
    # ¾v[i] + ¼v[i+1], neighbours wrapped or clamped), times the factor; renormalize's level
    # k + 1 roughness is its 2^(k+1) block mean, divided back by the factor in the ORM's G.
    g = orm[..., 1].astype(np.float64) / 255.0 * 0.8
    pad = np.pad(g, 1, mode="wrap" if wrap == gd.REPEAT else "edge")  # (34, 34)

    def up2(a, axis):  # a padded by one texel along axis
        a = np.moveaxis(a, axis, 0)
        prev, mid, nxt = a[:-2], a[1:-1], a[2:]
        out = np.empty((2 * mid.shape[0],) + mid.shape[1:])
        out[0::2], out[1::2] = 0.25 * prev + 0.75 * mid, 0.75 * mid + 0.25 * nxt
        return np.moveaxis(out, 0, axis)

    base64_ = up2(up2(pad, 0), 1)
    assert base64_.shape == (64, 64)
    for k, level in enumerate(mr_levels[1:], 1):
        block = 2 ** (k + 1)
        want = base64_.reshape(64 // block, block, 64 // block, block).mean(axis=(1, 3)) / 0.8
        assert np.abs(level[..., 1].astype(int) - np.round(want * 255)).max() <= 1, k
        assert np.all(level[..., 0] == 180) and np.all(level[..., 2] == 40)
