"""bake --texture-format ktx2: each glTF surface texture gets its fitted mip chain as KTX2
(surfmaps/bake/textures.py, surfmaps/bake/gltf.py; docs/mips.md, "Baked scenes")."""

from __future__ import annotations

import json
import os
import shutil
import subprocess

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.bake import textures
from surfmaps.bake.gltf import roughness_from_shininess
from surfmaps.bake.scene import bake_scene
from surfmaps.cli.main import cli
from surfmaps.errors import ImageFormatError, UsageError
from surfmaps.files import images, ktx2
from surfmaps.gltf.document import BASISU_EXTENSION
from surfmaps.maps import mip_chains, normals, packing
from surfmaps.material.records import Material, PointLight, Scene, SceneMesh
from surfmaps.render import browser, three_textures

from conftest import HAVE_BASISU, REPO, needs_basisu
from test_bake import make_height
from test_three_textures import MEAN_TOLERANCE, TOLERANCE, _differences

PEERS = REPO / "tests" / "peers"
needs_validator = pytest.mark.skipif(
    shutil.which("node") is None or not (PEERS / "node_modules" / "gltf-validator").is_dir(),
    reason="gltf-validator not installed (run `npm ci` in tests/peers; .ci/run does)")

SIZE = 32  # 6 levels, 32x32 .. 1x1


def _scene(folder: str, size: int = SIZE) -> Scene:
    """A parallax material (packed normal + height, RGBA) and a normal-mapped one (RGB)."""
    height = make_height(os.path.join(folder, "wave_height.png"), size=size)
    materials = {
        "pom": Material(name="pom", method="pom", height_map=height, scale=0.05,
                        min_steps=6, max_steps=16, shininess=40.0),
        "bumpy": Material(name="bumpy", method="normal", height_map=height, scale=0.05,
                          shininess=10.0),
    }
    meshes = [SceneMesh(source="quad", material="pom", name="wall"),
              SceneMesh(source="quad", material="bumpy", name="floor",
                        translation=(0.0, 1.5, 0.0))]
    return Scene(materials=materials, meshes=meshes, lights=[PointLight(position=(1, 2, 3))],
                 path=os.path.join(folder, "ktx.toml"))


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    if not HAVE_BASISU:
        pytest.skip("no basisu encoder (.ci/install.d/50-ktx2.sh installs npm basisu)")
    folder = str(tmp_path_factory.mktemp("ktx"))
    out = os.path.join(folder, "out")
    result = bake_scene(_scene(folder), out, ("glb", "gltf", "osgt"), validate=False,
                        texture_format="ktx2")
    with open(os.path.join(out, "ktx.gltf"), encoding="utf-8") as handle:
        doc = json.load(handle)
    return out, result, doc


def _material(doc, name):
    return next(m for m in doc["materials"] if m["name"] == name)


def _sources(doc, texture_index):
    """(fallback image uri, KTX2 image uri) of a texture."""
    texture = doc["textures"][texture_index]
    ktx2_image = texture["extensions"][BASISU_EXTENSION]["source"]
    return doc["images"][texture["source"]]["uri"], doc["images"][ktx2_image]["uri"]


@needs_basisu
def test_each_surface_texture_gets_a_ktx2_chain_and_a_roughness_chain(baked):
    out, result, doc = baked
    assert BASISU_EXTENSION in doc["extensionsUsed"]
    assert BASISU_EXTENSION not in doc.get("extensionsRequired", [])  # the PNGs stay
    for name, channels in (("pom", "RGBA"), ("bumpy", "RGB")):
        material = _material(doc, name)
        png, chain = _sources(doc, material["normalTexture"]["index"])
        assert png.endswith(".png") and chain.endswith(".ktx2")
        header = ktx2.read_header(os.path.join(out, chain))
        assert (header.width, header.height, len(header.levels)) == (SIZE, SIZE, 6)
        assert (header.codec, header.transfer, header.channels) == ("UASTC",
                                                                    ktx2.TRANSFER_LINEAR,
                                                                    channels)
        pbr = material["pbrMetallicRoughness"]
        assert pbr["roughnessFactor"] == 1.0  # the texture's G is the roughness
        png, chain = _sources(doc, pbr["metallicRoughnessTexture"]["index"])
        assert len(ktx2.read_header(os.path.join(out, chain)).levels) == 6
        for image in doc["images"]:  # KTX2 images say what they are (the .glb: every image)
            assert image.get("mimeType") == ("image/ktx2" if image["uri"].endswith(".ktx2")
                                             else None)
    listed = {os.path.relpath(p, out) for p in result.textures}
    assert all(image["uri"] in listed for image in doc["images"])
    with open(os.path.join(out, "ktx.osgt"), encoding="utf-8") as handle:
        assert ".ktx2" not in handle.read()  # OpenSceneGraph keeps the PNGs


def _block_means(values: np.ndarray, level: int) -> np.ndarray:
    """Level ``level`` of a power-of-two map by plain block means: the independent answer
    (the footprint of a level texel is exactly a 2^level square here)."""
    k = 2 ** level
    h, w = values.shape[0] // k, values.shape[1] // k
    return values.reshape(h, k, w, k, *values.shape[2:]).mean(axis=(1, 3))


def test_chain_levels_are_the_fitted_normals_the_mean_height_and_the_roughness():
    size = 16
    rng = np.random.default_rng(3)
    height = rng.random((size, size)).astype(np.float32)
    normal = normals.from_height(height, normals.NormalOptions(scale=0.1))
    texels = packing.pack(normal, height, bits=16)
    roughness = 0.4
    surface, metallic_roughness = textures.chain_levels(texels, roughness, "t")
    values = texels.astype(np.float64) / 65535.0
    expected = mip_chains.build_chain(mip_chains.unit_normals(values, encoded=True), roughness)
    assert [lv.shape[:2] for lv in surface] == [(size >> i, size >> i) for i in range(5)]
    for level, want in enumerate(expected.levels):
        codes = surface[level].astype(np.int32)
        # RGB: the fitted normal's 8-bit codes; A: the plain mean of the base heights over the
        # footprint (here exactly a 2^level square), rounded to 8 bits: one code of rounding
        # slack where the float32 and float64 means straddle a half code.
        assert np.abs(codes[..., :3] - normals.encode(want.normal, 8)).max() == 0, level
        mean_height = _block_means(values[..., 3], level)
        assert np.abs(codes[..., 3] - np.round(mean_height * 255)).max() <= 1, level
        rough = metallic_roughness[level].astype(np.int32)
        assert np.abs(rough[..., 1] - np.round(want.roughness * 255)).max() <= 1, level
        assert np.all(rough[..., 0] == 255) and np.all(rough[..., 2] == 0)
    assert np.allclose(expected.levels[0].roughness, roughness)
    rgb, _ = textures.chain_levels(texels[..., :3], roughness, "t")
    assert rgb[0].shape == (size, size, 3)
    with pytest.raises(ImageFormatError, match="multiples of 4"):
        textures.chain_levels(texels[:14, :14], roughness, "t")


@needs_basisu
def test_the_ktx2_files_hold_those_levels(baked):
    pytest.importorskip("opengl_basisu", reason="opengl-basisu transcoder")
    out, _, doc = baked
    for name, shininess in (("pom", 40.0), ("bumpy", 10.0)):
        material = _material(doc, name)
        png, chain = _sources(doc, material["normalTexture"]["index"])
        texels = images.quantize(images.read_image(os.path.join(out, png)).pixels, 16)
        surface, metallic_roughness = textures.chain_levels(
            texels, roughness_from_shininess(shininess), png)
        _, rough_chain = _sources(doc, material["pbrMetallicRoughness"]
                                  ["metallicRoughnessTexture"]["index"])
        for path, levels in ((chain, surface), (rough_chain, metallic_roughness)):
            data = open(os.path.join(out, path), "rb").read()
            for level, codes in enumerate(levels):
                got = ktx2.transcode(data, level)[..., :codes.shape[2]].astype(np.int32)
                assert got.shape == codes.shape  # each level in its place (sizes differ)
                error = np.abs(got - codes)
                # UASTC is lossy: on this 32² wave (4 independent channels in a 4x4 block)
                # it is off by up to 14 codes at a texel and 3.1 on average at worst
                # (measured); a channel out of place would be off by tens on average.
                assert error.max() <= 24 and error.mean() <= 4.5, (path, level)
        fallback = images.read_image(os.path.join(out, rough_chain[:-5] + ".png")).pixels
        assert np.allclose(fallback * 255, metallic_roughness[0], atol=1e-3)


@needs_basisu
@needs_validator
def test_the_khronos_validator_finds_no_error(baked):
    out, _, _ = baked
    run = subprocess.run(["node", str(PEERS / "validate_gltf.js"), os.path.join(out, "ktx.glb"),
                          os.path.join(out, "ktx.gltf")], capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    for line in run.stdout.splitlines():
        report = json.loads(line)
        doc = json.load(open(os.path.join(out, "ktx.gltf"), encoding="utf-8"))
        ktx2_images = {f"/images/{i}" for i, image in enumerate(doc["images"])
                       if image["uri"].endswith(".ktx2")}
        assert report["issues"]["numErrors"] == 0, report["issues"]["messages"]
        for message in report["issues"]["messages"]:
            if message["code"] == "UNSUPPORTED_EXTENSION":  # ours and KHR_texture_basisu
                continue
            # The validator does not know KHR_texture_basisu: it reports each KTX2 image as
            # an unknown format, an unlisted MIME type and unused. Nothing else.
            assert message["code"] in ("VALUE_NOT_IN_LIST", "IMAGE_UNRECOGNIZED_FORMAT",
                                       "UNUSED_OBJECT"), message
            assert message["pointer"].removesuffix("/mimeType") in ktx2_images, message


def test_a_ktx2_bake_needs_a_gltf_format(tmp_path):
    with pytest.raises(UsageError, match="bake a glb or gltf"):
        bake_scene(_scene(str(tmp_path)), tmp_path / "out", ("osgt",), validate=False,
                   texture_format="ktx2")
    with pytest.raises(UsageError, match="unknown texture format"):
        bake_scene(_scene(str(tmp_path)), tmp_path / "out", ("glb",), validate=False,
                   texture_format="webp")
    assert not (tmp_path / "out").exists()


@needs_basisu
def test_a_size_not_a_multiple_of_4_is_refused_and_nothing_is_written(tmp_path):
    with pytest.raises(ImageFormatError, match="multiples of 4"):
        bake_scene(_scene(str(tmp_path), size=30), tmp_path / "out", ("glb",), validate=False,
                   texture_format="ktx2")
    assert not (tmp_path / "out").exists() or not os.listdir(tmp_path / "out")


def test_cli_without_an_encoder_exits_3_and_writes_nothing(tmp_path, monkeypatch):
    _scene(str(tmp_path))
    (tmp_path / "ktx.toml").write_text(
        '[materials.bumpy]\nmethod = "normal"\nheight_map = "wave_height.png"\nscale = 0.05\n'
        '[[meshes]]\nsource = "quad"\nmaterial = "bumpy"\n', encoding="utf-8")
    monkeypatch.setenv("SURFMAPS_BASISU", str(tmp_path / "no-such-basisu"))
    monkeypatch.chdir(tmp_path)
    run = CliRunner().invoke(cli, ["bake", "ktx.toml", "-o", "out", "--no-validate",
                                   "--texture-format", "ktx2"])
    assert run.exit_code == 3, run.output
    assert len(run.output.strip().splitlines()) == 1 and "basisu" in run.output
    assert not (tmp_path / "out").exists() or not os.listdir(tmp_path / "out")


@needs_basisu
@pytest.mark.slow
@pytest.mark.skipif(browser.find_chromium() is None, reason="needs headless chromium "
                    "(.ci/install.d/40-browser.sh)")
def test_three_js_loads_every_level_of_the_baked_ktx2_textures(baked):
    """The baked .glb in three.js (GLTFLoader + KTX2Loader in headless Chromium): every
    surface and roughness texture is the KTX2 source, with every level, and each level as the
    GPU samples it is opengl-basisu's decode of that level within the target's tolerance
    (tests/test_three_textures.py: the same bounds, the packed maps' alpha included)."""
    pytest.importorskip("opengl_basisu", reason="opengl-basisu transcoder")
    out, _, doc = baked
    loaded = three_textures.three_texture_levels(os.path.join(out, "ktx.glb"))
    assert len(loaded) == len(doc["textures"]) == 4
    for texture, entry in zip(loaded, doc["textures"]):
        chain = doc["images"][entry["extensions"][BASISU_EXTENSION]["source"]]["uri"]
        data = open(os.path.join(out, chain), "rb").read()
        header = ktx2.parse_header(data)
        assert texture.compressed and texture.from_ktx2 and texture.color_space == "srgb-linear"
        assert texture.sizes == [header.level_size(i) for i in range(len(header.levels))]
        assert len(texture.levels) == 6
        differences = _differences(texture, data)
        assert max(d[0] for d in differences) <= TOLERANCE[texture.format], differences
        if texture.format != "RGBAFormat":
            assert max(d[1] for d in differences) <= MEAN_TOLERANCE, differences
