"""Depth maps (invert), supplied DirectX normal maps (normal_convention) and bits = "auto"."""

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.bake.scene import bake_scene
from surfmaps.cli.main import cli
from surfmaps.errors import MaterialError
from surfmaps.files import images
from surfmaps.maps import normals
from surfmaps.material.inputs import load_bake_input
from surfmaps.material.records import load_material


def bumps(size=64):
    y, x = np.mgrid[0:size, 0:size] / size
    return (0.5 + 0.25 * np.sin(2 * np.pi * x) * np.cos(4 * np.pi * y)).astype(np.float32)


def write_material(folder, name, body):
    path = folder / f"{name}.toml"
    path.write_text(body)
    return path


def baked_texture(folder, material_path):
    out = folder / f"out_{material_path.stem}"
    result = bake_scene(load_bake_input(str(material_path), mesh="quad"), out,
                        validate=False)
    (texture,) = [t for t in result.textures if "normal" in t]
    return images.read_image(texture), result


def test_a_depth_map_with_invert_bakes_what_its_height_map_bakes(tmp_path):
    height = bumps()
    images.write_image(tmp_path / "rock_height.png", height, bits=16)
    images.write_image(tmp_path / "rock_depth.png", 1.0 - height, bits=16)
    from_height = write_material(tmp_path, "h", 'method = "pom"\nheight_map = "rock_height.png"\n')
    from_depth = write_material(tmp_path, "d", 'method = "pom"\nheight_map = "rock_depth.png"\n'
                                               "invert = true\n")
    expected, _ = baked_texture(tmp_path, from_height)
    got, _ = baked_texture(tmp_path, from_depth)
    # 16-bit codes of h and of 1 - (1 - h) differ by at most one code after the two roundings.
    assert np.abs(got.pixels - expected.pixels).max() <= 1.5 / 65535


def test_a_directx_normal_map_is_flipped_to_opengl_on_bake(tmp_path):
    normal = normals.from_height(bumps(), normals.NormalOptions(scale=0.05))
    images.write_image(tmp_path / "gl_normal.png", normals.encode(normal, 8), bits=8)
    images.write_image(tmp_path / "dx_normal.png", normals.encode(normals.flip_green(normal), 8),
                   bits=8)
    gl = write_material(tmp_path, "gl", 'method = "normal"\nnormal_map = "gl_normal.png"\n')
    dx = write_material(tmp_path, "dx", 'method = "normal"\nnormal_map = "dx_normal.png"\n'
                                        'normal_convention = "directx"\n')
    expected, _ = baked_texture(tmp_path, gl)
    got, _ = baked_texture(tmp_path, dx)
    # Code g read as 1 - g/255 is exactly the negated y, except where y = 0: the 8-bit
    # encoding has no code for the centre 127.5 and writes 128 both for +0 and for the flipped
    # -0, so flipping reads it as 127 — one 8-bit code of green, only there.
    difference = np.abs(got.pixels - expected.pixels)
    assert difference.max() <= 1 / 255 + 1e-6
    assert difference[..., [0, 2]].max() <= 1.5 / 65535
    assert load_material(dx).normal_convention == "directx"


@pytest.mark.parametrize("tolerance, bits", [(5.0, 8), (0.001, 16)])
def test_bits_auto_picks_the_smallest_depth_within_tolerance(tmp_path, tolerance, bits):
    images.write_image(tmp_path / "rock_height.png", bumps(), bits=16)
    material = write_material(tmp_path, "auto", 'method = "pom"\nheight_map = '
                              f'"rock_height.png"\nbits = "auto"\nbits_tolerance_deg = {tolerance}\n')
    image, result = baked_texture(tmp_path, material)
    assert image.bits == bits
    report = result.bits["auto"]
    assert report["bits"] == bits
    eight, sixteen = report["costs"]
    assert eight["file_bytes"] < sixteen["file_bytes"]
    assert sixteen["p95_normal_error_deg"] < eight["p95_normal_error_deg"]


def test_every_surface_texture_reports_both_encodings(tmp_path):
    images.write_image(tmp_path / "rock_height.png", bumps(), bits=16)
    material = write_material(tmp_path, "m", 'method = "pom"\nheight_map = "rock_height.png"\n')
    _, result = baked_texture(tmp_path, material)
    (entry,) = result.encodings.values()
    assert entry["bits"] == 16 and entry["file_bytes"] > 0
    assert [cost["bits"] for cost in entry["costs"]] == [8, 16]
    assert all(0 < cost["ssim"] <= 1 for cost in entry["costs"])


def test_bits_tolerance_needs_bits_auto(tmp_path):
    material = write_material(tmp_path, "m", 'method = "pom"\nheight_map = "h.png"\n'
                                             "bits_tolerance_deg = 0.5\n")
    with pytest.raises(MaterialError, match='bits_tolerance_deg: goes with bits = "auto"'):
        load_material(material)


def test_normal_and_pack_take_invert(tmp_path):
    height = bumps()
    images.write_image(tmp_path / "depth.png", 1.0 - height, bits=16)
    images.write_image(tmp_path / "height.png", height, bits=16)
    for command in ("normal", "pack"):
        for name, extra in (("height", []), ("depth", ["--invert"])):
            result = CliRunner().invoke(cli, [command, str(tmp_path / f"{name}.png"), "-o",
                                              str(tmp_path / f"{command}_{name}.png"), *extra])
            assert result.exit_code == 0, result.output
        a = images.read_image(tmp_path / f"{command}_height.png").pixels
        b = images.read_image(tmp_path / f"{command}_depth.png").pixels
        assert np.abs(a - b).max() <= 1.5 / 255   # one 8-bit code after two roundings


def non_separable_normal(size=64):
    """Exact OpenGL normals of h = 0.1 sin(2πu) sin(2πv) (d²h/dudv ≠ 0: the curl test can tell)."""
    u = (np.arange(size) + 0.5) / size
    v = 1.0 - (np.arange(size) + 0.5) / size
    uu, vv = np.meshgrid(u, v)
    tau = 2 * np.pi
    n = np.stack([-0.1 * tau * np.cos(tau * uu) * np.sin(tau * vv),
                  -0.1 * tau * np.sin(tau * uu) * np.cos(tau * vv), np.ones_like(uu)], -1)
    return (n / np.linalg.norm(n, axis=-1, keepdims=True)).astype(np.float32)


def test_a_normal_map_with_the_wrong_convention_is_flagged_on_bake(tmp_path):
    normal = non_separable_normal()
    images.write_image(tmp_path / "dx_normal.png", normals.encode(normals.flip_green(normal), 8),
                   bits=8)
    declared_wrong = write_material(tmp_path, "w", 'method = "normal"\n'
                                                   'normal_map = "dx_normal.png"\n')
    _, result = baked_texture(tmp_path, declared_wrong)
    assert any("green channel looks inverted" in w and 'normal_convention = "directx"' in w
               for w in result.warnings), result.warnings
    declared_right = write_material(tmp_path, "r", 'method = "normal"\nnormal_map = '
                                                   '"dx_normal.png"\nnormal_convention = "directx"\n')
    _, result = baked_texture(tmp_path, declared_right)
    assert not any("green channel" in w for w in result.warnings)
