"""Colour correctness (issue 13 item 6): base colour maps are sRGB-decoded (IEC 61966-2-1) by
the preview's GL_SRGB8_ALPHA8 texture and by the CPU reference; surface maps (normal, height)
reach the shader as they are."""

from __future__ import annotations

import numpy as np
import pytest

from surfmaps.files import srgb
from surfmaps.gltf.accessors import GltfDocument
from surfmaps.material.records import Camera, Material, PointLight
from surfmaps.material.surface import base_color_codes, base_color_linear
from surfmaps.mesh import primitives
from surfmaps.reference.quad import render_reference
from surfmaps.render import asset_preview, context, preview
from surfmaps.render import camera as cameras

needs_gl = pytest.mark.skipif(not context.available(),
                              reason="no OpenGL 3.3 context (EGL) on this machine")

#: ((128/255 + 0.055) / 1.055)^2.4, by hand: 128/255 = 0.501961, + 0.055 = 0.556961,
#: / 1.055 = 0.527925, ln = -0.638800, x 2.4 = -1.533120, exp = 0.215861.
LINEAR_OF_128 = 0.2158605
#: A far light straight above the quad: N·L = 1 - O(1e-6) on every pixel (|xy| ≤ 1 at 1e4).
HEAD_ON = [PointLight(position=(0.0, 0.0, 1.0e4), ambient=(0.0, 0.0, 0.0), specular=(0.0,) * 3)]
CAMERA = Camera(position=(0.0, 0.0, 2.5))
SIZE = (32, 32)


def test_the_transfer_function_at_hand_computed_points():
    # 0 -> 0 and 1 -> 1 exactly; the knee 0.04045 lies on the linear segment: 0.04045 / 12.92 =
    # 0.0031308 (IEC 61966-2-1's linear knee, so both segments meet); 0.5: ((0.5 + 0.055) /
    # 1.055)^2.4 = 0.526066^2.4 = exp(2.4 · -0.642327) = 0.2140411 (7 digits by hand).
    values = srgb.to_linear([0.0, srgb.ENCODED_KNEE, 0.5, 1.0, 128 / 255])
    np.testing.assert_allclose(values, [0.0, 0.0031308, 0.2140411, 1.0, LINEAR_OF_128],
                               rtol=0, atol=2e-7)
    assert values[0] == 0.0 and values[3] == 1.0
    # the power segment continues the linear one at the knee (continuity to 1e-7)
    power_side = ((srgb.ENCODED_KNEE + 0.055) / 1.055) ** 2.4
    assert abs(power_side - values[1]) < 1e-7
    # not gamma 2.2: 0.5^2.2 = 0.2176 differs by 3.6e-3
    assert abs(values[2] - 0.5 ** 2.2) > 3e-3


def test_encode_inverts_decode_and_nothing_nonfinite_leaves():
    x = np.linspace(0.0, 1.0, 1001)
    np.testing.assert_allclose(srgb.from_linear(srgb.to_linear(x)), x, atol=1e-12)
    odd = srgb.to_linear([np.nan, np.inf, -np.inf, -0.5, 2.0])
    assert np.all(np.isfinite(odd))
    np.testing.assert_array_equal(odd, [0.0, 1.0, 0.0, 0.0, 1.0])


def test_base_color_codes_and_linear_values():
    grey = np.full((2, 2), 128, np.uint8)
    codes = base_color_codes(grey)
    assert codes.shape == (2, 2, 3) and codes.dtype == np.uint8 and np.all(codes == 128)
    # 16-bit 128·257 and float 128/255 are the same code; alpha is dropped
    assert np.all(base_color_codes(np.full((1, 1, 4), 128 * 257, np.uint16)) == 128)
    assert np.all(base_color_codes(np.full((1, 1, 3), 128 / 255, np.float32)) == 128)
    np.testing.assert_allclose(base_color_linear(grey), LINEAR_OF_128, atol=2e-7)
    # out of range and NaN: clipped, NaN reads as 0 (never an undefined cast)
    odd = np.array([[[np.nan, 2.0, -1.0]]], np.float32)
    np.testing.assert_array_equal(base_color_codes(odd), [[[0, 255, 0]]])


def _flat_colour_material():
    return Material(name="paint", method="blinn_phong", base_color_map="paint.png",
                    ambient=(0.0, 0.0, 0.0), diffuse=(1.0, 1.0, 1.0), specular=(0.0, 0.0, 0.0))


def test_reference_diffuse_term_holds_the_decoded_base_colour():
    """Diffuse only, N·L = 1: every covered pixel is M_d · linear(128) = 0.2158605, not the
    stored 128/255 = 0.502."""
    texture = np.full((8, 8, 3), 128, np.uint8)
    ref = render_reference(_flat_colour_material(), HEAD_ON, CAMERA, size=SIZE,
                           base_color_map=texture)
    colour = ref.image[..., :3][ref.covered]
    assert colour.size > 0
    np.testing.assert_allclose(colour, LINEAR_OF_128, atol=1e-5)  # float32 image, N·L ≥ 1-1e-8


@needs_gl
def test_flat_srgb_base_colour_lit_head_on_matches_the_reference():
    """The issue's check: within 1/255 of the CPU reference. llvmpipe decodes sRGB with an
    approximation of the curve, not the exact IEC value: measured 7.8e-4 at code 128 (and
    ≤ 1.2e-3 over all codes, next test), a fifth of the 1/255 = 3.9e-3 bound."""
    texture = np.full((8, 8, 3), 128, np.uint8)
    material = _flat_colour_material()
    gpu = preview.render(primitives.flat_quad(), material, HEAD_ON, CAMERA, size=SIZE,
                         base_color_map=texture)
    ref = render_reference(material, HEAD_ON, CAMERA, size=SIZE, base_color_map=texture)
    both = gpu.coverage & ref.covered
    assert both.sum() > 0.5 * ref.covered.sum()
    error = np.abs(gpu.image[..., :3] - ref.image[..., :3])[both]
    assert error.max() <= 1.0 / 255.0
    np.testing.assert_allclose(gpu.image[..., :3][both], LINEAR_OF_128, atol=1.0 / 255.0)


@needs_gl
def test_every_srgb_code_decodes_within_one_step_of_the_reference():
    """A ramp of all 256 codes, one texel each, 2 pixels per texel: GPU and reference agree
    to 1/255 everywhere (measured max 1.2e-3: llvmpipe's approximate decode)."""
    ramp = np.arange(256, dtype=np.uint8)[None, :, None].repeat(3, axis=2).repeat(4, axis=0)
    material = _flat_colour_material()
    gpu = preview.render(primitives.flat_quad(), material, HEAD_ON, CAMERA, size=(512, 16),
                         base_color_map=ramp)
    ref = render_reference(material, HEAD_ON, CAMERA, size=(512, 16), base_color_map=ramp)
    both = gpu.coverage & ref.covered
    assert np.ptp(ref.image[..., 0][both]) > 0.9  # the whole range was drawn
    assert np.abs(gpu.image[..., :3] - ref.image[..., :3])[both].max() <= 1.0 / 255.0


@needs_gl
def test_srgb_decode_happens_before_filtering_as_in_the_reference():
    """A black/white checker, magnified: bilinear between decoded texels (linear 0 and 1) is
    linear in the weight, while decoding after filtering would give about weight^2.4 (0.21
    instead of 0.5 at weight 0.5); the reference (decode, then filter) agrees to 2/255
    (llvmpipe's 8-bit filter weights: 1/256 of the 0..1 step per axis; measured 4e-7, as codes
    0 and 255 decode exactly)."""
    y, x = np.mgrid[0:4, 0:4]
    checker = np.where((x + y) % 2 == 0, 255, 0).astype(np.uint8)[..., None].repeat(3, axis=2)
    material = _flat_colour_material()
    gpu = preview.render(primitives.flat_quad(), material, HEAD_ON, CAMERA, size=SIZE,
                         base_color_map=checker)
    ref = render_reference(material, HEAD_ON, CAMERA, size=SIZE, base_color_map=checker)
    both = gpu.coverage & ref.covered
    error = np.abs(gpu.image[..., :3] - ref.image[..., :3])[both]
    assert error.max() <= 2.0 / 255.0
    # the picture really has mid values (the test can tell the two orders apart)
    assert np.any(np.abs(ref.image[..., 0][both] - 0.5) < 0.1)


@needs_gl
@pytest.mark.parametrize("bits", [None, 8])
def test_a_normal_map_reaches_the_shader_unchanged(bits):
    """Normal method, diffuse only, light straight above: the colour is n_z of the decoded
    normal n = normalize(2·rgb − 1) of the values as given (codes / 255, so the 8-bit upload
    stores them exactly). An sRGB decode would change n_z by more than 5e-3 (checked below);
    tolerance 1e-4: float32 shading and N·L ≥ 1 − 1e-8."""
    rgb = (np.array([204, 128, 224]) / 255).astype(np.float32)
    surface = np.broadcast_to(rgb, (8, 8, 3)).copy()
    n = 2.0 * rgb.astype(np.float64) - 1.0
    expected = n[2] / np.linalg.norm(n)
    decoded = 2.0 * srgb.to_linear(rgb) - 1.0
    assert abs(decoded[2] / np.linalg.norm(decoded) - expected) > 5e-3  # an sRGB decode shows
    material = Material(name="n", method="normal", ambient=(0.0,) * 3, diffuse=(1.0,) * 3,
                        specular=(0.0,) * 3)
    gpu = preview.render(primitives.flat_quad(), material, HEAD_ON, CAMERA, size=SIZE,
                         surface_map=surface, surface_bits=bits)
    colour = gpu.image[..., :3][gpu.coverage]
    np.testing.assert_allclose(colour, expected, atol=1e-4)


@needs_gl
@pytest.mark.parametrize("bits", [None, 8])
def test_a_height_reaches_the_shader_unchanged(bits):
    """Parallax (Kaneko) in study mode: u' = u + V.xy / V.z · (h·scale + bias) with the GPU's
    own entry uv and view per pixel, for a flat height h = 89/255 = 0.349 (exact in 8 bits;
    sRGB-decoded it would be 0.1: an offset error of 0.25 · scale · |V.xy / V.z|, above 5e-3
    at the 45° view, checked below). Tolerance 1e-5 uv: float32 arithmetic on offsets ≤ 0.1."""
    h = np.float32(89 / 255)
    surface = np.zeros((8, 8, 4), np.float32)
    surface[..., :3] = (0.5, 0.5, 1.0)
    surface[..., 3] = h
    stored = float(h)
    material = Material(name="h", method="parallax", scale=0.1)
    gpu = preview.render(primitives.flat_quad(), material, HEAD_ON, cameras.camera_for_view(45.0),
                         size=SIZE, surface_map=surface, surface_bits=bits, study=True)
    covered = gpu.coverage
    view = gpu.study_view[covered].astype(np.float64)
    entry = gpu.study_entry_uv[covered].astype(np.float64)
    offset = stored * material.scale + material.effective_bias
    expected = entry + view[:, :2] / view[:, 2:3] * offset
    np.testing.assert_allclose(gpu.image[covered][:, :2], expected, atol=1e-5)
    shift = np.abs(view[:, :2] / view[:, 2:3]).max() * material.scale \
        * (stored - float(srgb.to_linear(stored)))
    assert shift > 5e-3  # an sRGB-decoded height would fail the comparison above


# --- preview pictures: sRGB-encoded for display, and the file says so (issue 21 item 12) ------

def _png_chunks(path):
    """(type, data) of every chunk of a PNG file, parsed by hand (PNG spec §5.3)."""
    import struct

    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    chunks, at = [], 8
    while at < len(data):
        (length,), kind = struct.unpack(">I", data[at:at + 4]), data[at + 4:at + 8]
        chunks.append((kind, data[at + 8:at + 8 + length]))
        at += 12 + length
    return chunks


def test_display_pictures_are_srgb_encoded_and_linear_on_request():
    # A render of linear light 0.2140411 (= to_linear(0.5), by hand above) shows as code 128 on a
    # display: round(0.5 · 255) = 128 (127.5 rounds up); linear, as round(0.2140 · 255) = 55.
    image = np.zeros((2, 2, 4), np.float32)
    image[..., :3], image[..., 3] = 0.2140411, 1.0
    image[1, 1, 3] = 0.0  # background: black either way
    shown = preview.to_display(image)
    np.testing.assert_allclose(shown[0, 0], 0.5, atol=1e-7)
    assert np.all(shown[1, 1] == 0)
    np.testing.assert_allclose(preview.to_display(image, linear=True)[0, 0], 0.2140411, atol=1e-7)


@pytest.mark.parametrize("srgb_flag", [True, False])
def test_a_display_png_carries_the_srgb_chunk_and_a_map_none(tmp_path, srgb_flag):
    from surfmaps.files import images

    path = str(tmp_path / "p.png")
    images.write_image(path, np.full((4, 4, 3), 0.5, np.float32), bits=8, srgb=srgb_flag)
    kinds = [kind for kind, _ in _png_chunks(path)]
    if srgb_flag:  # after IHDR and before the image data; intent 0, gAMA 45455 (1/2.2)
        assert kinds[:3] == [b"IHDR", b"sRGB", b"gAMA"]
        assert dict(_png_chunks(path))[b"sRGB"] == b"\x00"
        assert dict(_png_chunks(path))[b"gAMA"] == (45455).to_bytes(4, "big")
    else:
        assert b"sRGB" not in kinds and b"gAMA" not in kinds and b"iCCP" not in kinds
    # an independent reader (Pillow's PNG decoder) sees the same codes and the chunks' meaning
    image = pytest.importorskip("PIL.Image").open(path)
    assert np.all(np.asarray(image) == 128)
    assert ("srgb" in image.info) == srgb_flag
    if srgb_flag:
        assert image.info["srgb"] == 0 and abs(image.info["gamma"] - 1 / 2.2) < 1e-5


@needs_gl
def test_preview_command_writes_srgb_and_linear_pictures(tmp_path):
    from click.testing import CliRunner

    from surfmaps.cli.main import cli
    from surfmaps.files import images

    height = tmp_path / "flat_height.png"
    images.write_image(str(height), np.full((16, 16), 0.5, np.float32), bits=8)
    pictures = {}
    for name, flags in (("shown", []), ("linear", ["--linear"])):
        out = tmp_path / f"{name}.png"
        result = CliRunner().invoke(cli, ["preview", str(height), "-o", str(out), "--method",
                                          "normal", "--size", "32x32", *flags])
        assert result.exit_code == 0, result.output
        pictures[name] = images.read_image(str(out)).pixels[..., :3].astype(np.float64)
        assert (b"sRGB" in dict(_png_chunks(out))) == (name == "shown")
    lit = pictures["linear"] > 2 / 255  # pixels the render lit (not the black background)
    assert lit.mean() > 0.2
    # The displayed picture is the sRGB encoding of the linear one, to the 8-bit steps of both
    # (one code of the linear picture spans up to 12.92 codes near black, so compare where the
    # linear value is above 0.05: there d(encode)/dx ≤ 2.3, one linear code ≤ 2.3 codes shown).
    bright = pictures["linear"] > 0.05
    expected = srgb.from_linear(pictures["linear"][bright])
    assert np.abs(pictures["shown"][bright] - expected).max() <= 3.5 / 255


@needs_gl
def test_asset_preview_adds_a_models_emissive_light(tmp_path):
    """glTF emissiveFactor × emissiveTexture is added to the lit colour, unlit: a quad with
    emissiveFactor (1, 0.5, 0.25) is brighter by exactly that (linear) than the same quad
    without; with factor 1 and a grey emissiveTexture of code 128, by LINEAR_OF_128 (the sRGB
    texture decodes it; llvmpipe's decode is within 1.2e-3 of the curve, docs/colour.md)."""
    import sys

    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from surfmaps.files import images
    from surfmaps.render import asset_preview

    from gltf_fixtures import build, grid, write_glb

    images.write_image(str(tmp_path / "grey.png"), np.full((4, 4, 3), 128, np.uint8), bits=8)
    positions, normals, uvs, indices = grid(1)
    pictures = {}
    for name, material in (("dark", {}), ("glow", {"emissiveFactor": [1.0, 0.5, 0.25]}),
                           ("mapped", {"emissiveFactor": [1.0, 1.0, 1.0],
                                       "emissiveTexture": {"index": 0}})):
        doc, blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals,
                                           "TEXCOORD_0": uvs}, "indices": indices,
                            "material": 0}], materials=[material],
                          extra={"textures": [{"source": 0}], "images": [{"uri": "grey.png"}]})
        asset = asset_preview.load_gltf_asset(write_glb(tmp_path / f"{name}.glb", doc, blob))
        result, _ = asset_preview.render_asset(asset, view=(0.0, 0.0), size=(32, 32))  # its front
        pictures[name] = result.image
    covered = pictures["dark"][..., 3] > 0.5
    assert covered.mean() > 0.3
    glow = (pictures["glow"] - pictures["dark"])[covered][:, :3]
    np.testing.assert_allclose(glow, np.tile([1.0, 0.5, 0.25], (len(glow), 1)), atol=1e-5)
    mapped = (pictures["mapped"] - pictures["dark"])[covered][:, :3]
    np.testing.assert_allclose(mapped, LINEAR_OF_128, atol=1.2e-3)


def test_a_gltf_material_is_drawn_with_gltf_defaults():
    """A model's own material: diffuse is its baseColorFactor, [1, 1, 1] when it gives none
    (glTF 2.0's default, not Material's 0.8), and ambient light is reflected by that base colour
    (glTF has no ambient colour; three.js' AmbientLight does the same), so a preview is as
    bright as the model in a glTF viewer."""
    doc = GltfDocument.__new__(GltfDocument)
    doc.json = {"materials": [{"name": "plain"},
                              {"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1]}}]}
    doc.path = "model.gltf"
    plain, _, _ = asset_preview.gltf_material(doc, 0, {}, [])
    assert plain.diffuse == (1.0, 1.0, 1.0) and plain.ambient == plain.diffuse
    tinted, _, _ = asset_preview.gltf_material(doc, 1, {}, [])
    assert tuple(tinted.diffuse) == (0.5, 0.25, 1.0) and tinted.ambient == tinted.diffuse
