"""three.js' KTX2Loader in headless Chromium (surfmaps.render.three_textures): every level of
every texture `surfmaps mips` writes reaches the GPU, as opengl-basisu decodes it; the page's
transcoder files are served (surfmaps.render.browser) and `surfmaps view` shows KTX2 textures.

Two Chromium launches in all: one page run over every asset (module fixture), one `view`."""

from __future__ import annotations

import base64
import http.client
import math

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import MissingInputError, UsageError
from surfmaps.files import images, ktx2
from surfmaps.gltf import document as gd
from surfmaps.maps import ggx_fit, normals
from surfmaps.render import browser, three_textures

import gltf_fixtures as gf
from conftest import HAVE_BASISU, HAVE_TRANSCODER
from test_viewer_three import view_in_chromium

needs_all = pytest.mark.skipif(
    browser.find_chromium() is None or not HAVE_BASISU or not HAVE_TRANSCODER,
    reason="needs headless chromium, the basisu encoder and the opengl-basisu transcoder")

#: Largest per-channel difference (8-bit codes) between a level as the GPU samples it and
#: opengl-basisu's RGBA8 decode of the same UASTC level, by the target KTX2Loader transcoded to.
#: RGBA32 is that very decode: exact. ASTC 4x4: UASTC transcodes to it losslessly; 1 code for
#: the decoders' rounding of the weight interpolation. BC7: the transcoder maps each UASTC block
#: to a BC7 mode and requantises its endpoints to that mode's precision, the coarsest being
#: 5 bits + a p-bit (mode 7, and mode 2's 5 bits: steps of 255/31 = 8.2 codes, so up to 4.1
#: off), plus half a code of rounding in each of the two decodes: 5.
TOLERANCE = {"RGBAFormat": 0, "RGBA_ASTC_4x4_Format": 1, "RGBA_BPTC_Format": 5}
#: The mean difference's bound (codes) for a compressed target: errors spread evenly up to
#: BC7's 4.1-code endpoint bound average 2.05, plus the decodes' rounding; a wrong, blank or
#: missing level of these noisy textures is tens of codes off on average.
MEAN_TOLERANCE = 2.5
SIZES = [(64, 64), (64, 32)]  # (width, height) of each material's two textures


def _bumpy(h, w, seed):
    rng = np.random.default_rng(seed)
    return ggx_fit._normalize(rng.normal(0, 0.3, (h, w, 3)).astype(np.float32) + [0, 0, 1])


def _model(folder):
    """A glb with two materials, a normal and a metallicRoughness texture each: 64x64 and
    64x32 (7 levels each), noisy so that every level differs from its neighbours."""
    materials, textures, uris, pngs = [], [], [], []
    for m, (w, h) in enumerate(SIZES):
        normal = normals.encode(_bumpy(h, w, m), 8)
        rng = np.random.default_rng(10 + m)
        orm = np.stack([np.full((h, w), 200), rng.integers(40, 220, (h, w)),
                        np.full((h, w), 30)], -1).astype(np.uint8)
        for name, pixels in ((f"n{m}", normal), (f"orm{m}", orm)):
            path = folder / f"{name}.png"
            images.write_image(path, pixels, bits=8)
            pngs.append(path)
            uris.append({"uri": "data:image/png;base64,"
                         + base64.b64encode(path.read_bytes()).decode()})
            textures.append({"source": len(textures)})
        materials.append({"name": f"m{m}", "normalTexture": {"index": 2 * m},
                          "pbrMetallicRoughness": {"metallicRoughnessTexture":
                                                   {"index": 2 * m + 1}}})
    positions, normals_, uvs, indices = gf.grid(2)
    primitives = [{"attributes": {"POSITION": positions, "NORMAL": normals_,
                                  "TEXCOORD_0": uvs}, "indices": indices, "material": m}
                  for m in range(len(SIZES))]
    doc, blob = gf.build(primitives, materials=materials,
                         extra={"textures": textures, "images": uris})
    return gf.write_glb(folder / "model.glb", doc, blob), pngs


def _mips(*args):
    result = CliRunner().invoke(cli, ["mips", *map(str, args)])
    assert result.exit_code == 0, result.output


@pytest.fixture(scope="module")
def assets(tmp_path_factory):
    """{name: path} of the original model (PNG only), its `surfmaps mips` output with and
    without the PNG fallback, and a bare KTX2 pair of its first normal map."""
    if browser.find_chromium() is None or not HAVE_BASISU or not HAVE_TRANSCODER:
        pytest.skip("needs headless chromium, the basisu encoder and opengl-basisu")
    folder = tmp_path_factory.mktemp("ktx2-browser")
    model, pngs = _model(folder)
    _mips(model, "-o", folder / "fallback.glb", "--fast")
    _mips(model, "-o", folder / "required.glb", "--no-fallback", "--fast")
    _mips(pngs[0], "--roughness", pngs[1], "-o", folder / "bare.ktx2")
    return {"model": model, "fallback": folder / "fallback.glb",
            "required": folder / "required.glb", "bare": folder / "bare.ktx2",
            "bare_roughness": folder / "bare_roughness.ktx2", "pngs": pngs}


@pytest.fixture(scope="module")
def loaded(assets):
    """(name -> [ThreeTexture], PageResult): every asset through three.js in one page run."""
    names = ["model", "fallback", "required", "bare", "bare_roughness"]
    textures, result = three_textures.three_textures([assets[n] for n in names])
    return dict(zip(names, textures)), result


def _ktx2_sources(path):
    """[KTX2 bytes] of each texture of a glb (its KHR_texture_basisu source), or of a .ktx2."""
    if str(path).endswith(".ktx2"):
        return [path.read_bytes()]
    doc = gd.load(str(path))
    return [gd.image_bytes(doc, t["extensions"]["KHR_texture_basisu"]["source"])
            for t in doc.items("textures")]


def _differences(texture, data):
    """[(max, mean) |GPU level - opengl-basisu RGBA8 level|] per level, in 8-bit codes."""
    out = []
    for level, pixels in enumerate(texture.levels):
        delta = np.abs(pixels.astype(int) - ktx2.transcode(data, level).astype(int))
        out.append((int(delta.max()), float(delta.mean())))
    return out


@needs_all
@pytest.mark.slow
@pytest.mark.parametrize("name", ["fallback", "required", "bare", "bare_roughness"])
def test_every_level_of_every_ktx2_texture_is_on_the_gpu(loaded, assets, name):
    """Every texture three.js made is a CompressedTexture from the KTX2 source (with the PNG
    fallback present too), with the file's level count (floor(log2(max(w, h))) + 1) and level
    sizes, linear; every level sampled on the GPU is opengl-basisu's decode of that level
    within the target format's tolerance."""
    textures, result = loaded
    assert result.logs == []
    sources = _ktx2_sources(assets[name])
    assert len(textures[name]) == len(sources) == (1 if name.startswith("bare") else 4)
    for texture, data in zip(textures[name], sources):
        header = ktx2.parse_header(data)
        assert texture.loaded and texture.compressed and texture.from_ktx2
        assert texture.format in TOLERANCE, texture.format
        assert texture.color_space == "srgb-linear"
        count = math.floor(math.log2(max(header.width, header.height))) + 1
        assert len(header.levels) == count == len(texture.levels) == 7
        assert texture.sizes == [header.level_size(i) for i in range(count)]
        differences = _differences(texture, data)
        assert max(d[0] for d in differences) <= TOLERANCE[texture.format], differences
        if texture.format != "RGBAFormat":
            assert max(d[1] for d in differences) <= MEAN_TOLERANCE, differences


@needs_all
@pytest.mark.slow
def test_without_ktx2_the_png_reaches_the_gpu_unflipped(loaded, assets):
    """The same harness on the original model: PNG textures (not compressed), the full chain
    WebGL generates, level 0 the PNG's own codes exactly, row 0 the image's top: the read-back
    orientation the KTX2 comparisons rely on."""
    textures, _ = loaded
    assert len(textures["model"]) == 4
    for texture, png, (w, h) in zip(textures["model"], assets["pngs"],
                                    [s for s in SIZES for _ in (0, 1)]):
        assert texture.loaded and not texture.compressed and not texture.from_ktx2
        assert texture.mime_type == "image/png"
        assert texture.sizes == [(max(1, w >> i), max(1, h >> i)) for i in range(7)]
        codes = images.read_image(png).pixels * 255.0
        np.testing.assert_array_equal(texture.levels[0][..., :3], np.rint(codes[..., :3]))


@needs_all
@pytest.mark.slow
def test_the_transcode_target_is_one_of_the_contexts_formats(loaded):
    """KTX2Loader's target follows the context: BC7 needs EXT_texture_compression_bptc, ASTC
    WEBGL_compressed_texture_astc; RGBA32 is the uncompressed fallback."""
    textures, result = loaded
    extensions = result.summary["compressed_extensions"]
    needs = {"RGBA_BPTC_Format": "EXT_texture_compression_bptc",
             "RGBA_ASTC_4x4_Format": "WEBGL_compressed_texture_astc"}
    for texture in textures["fallback"]:
        if texture.format in needs:
            assert needs[texture.format] in extensions


@needs_all
@pytest.mark.slow
def test_view_shows_the_ktx2_textures(assets):
    """surfmaps view on a `surfmaps mips` glb: the page loads its four KTX2 textures (the
    transcoder from beside viewer.js) without a console warning or error."""
    ready = view_in_chromium(assets["fallback"])
    assert "4 KTX2 texture(s)" in ready, ready


def _get(server, path, host=None):
    port = server.httpd.server_address[1]
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    connection.request("GET", path, headers={"Host": host or f"127.0.0.1:{port}"})
    response = connection.getresponse()
    body = response.read()
    connection.close()
    return response.status, response.getheader("Content-Type"), body


def test_the_page_serves_the_transcoder_and_ktx2_by_their_types(tmp_path):
    """The transcoder (from the page's folder) as JavaScript and application/wasm, a .ktx2
    asset as image/ktx2; a foreign Host gets nothing (DNS rebinding)."""
    asset = tmp_path / "t.ktx2"
    asset.write_bytes(ktx2.IDENTIFIER + b"\0" * 68)
    page = browser.page_folder()
    with browser.PageServer(str(asset), {"mode": "textures"}) as server:
        status, kind, body = _get(server, "/basis_transcoder.wasm")
        assert (status, kind) == (200, "application/wasm") and body[:4] == b"\0asm"
        with open(f"{page}/basis_transcoder.wasm", "rb") as file:
            assert body == file.read()
        status, kind, _ = _get(server, "/basis_transcoder.js")
        assert (status, kind) == (200, "text/javascript; charset=utf-8")
        status, kind, body = _get(server, "/asset/t.ktx2")
        assert (status, kind, body) == (200, "image/ktx2", asset.read_bytes())
        assert _get(server, "/LICENSE-three.txt")[0] == 404  # only the page's own files
        assert _get(server, "/basis_transcoder.wasm", host="evil.example:80")[0] == 403


def test_three_textures_refuses_missing_and_scattered_assets(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    for name in ("a/x.ktx2", "b/y.ktx2"):
        (tmp_path / name).write_bytes(b"x")
    with pytest.raises(MissingInputError, match="no such file"):
        three_textures.three_textures([tmp_path / "a" / "missing.glb"])
    with pytest.raises(UsageError, match="share a folder"):
        three_textures.three_textures([tmp_path / "a" / "x.ktx2", tmp_path / "b" / "y.ktx2"])
    with pytest.raises(UsageError):
        three_textures.three_textures([])
