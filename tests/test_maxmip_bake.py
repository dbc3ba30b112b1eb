"""The max pyramid is baked only for materials that trace it (the leave-out rule), from the same
16-bit codes as the packed map, and it bounds that texture."""

from __future__ import annotations

import base64
import json
import os

import numpy as np
import pytest

from surfmaps.bake import osg
from surfmaps.bake.scene import bake_scene
from surfmaps.errors import UsageError
from surfmaps.files import images
from surfmaps.maps import pyramid
from surfmaps.material import plan
from surfmaps.material.records import Material, Scene, SceneMesh


def _height(folder, size=32):
    row, col = np.mgrid[0:size, 0:size].astype(np.float32)
    height = 0.5 + 0.4 * np.sin(2 * np.pi * col / size) * np.cos(4 * np.pi * row / size)
    return images.write_image(os.path.join(folder, "wave_height.png"), height, bits=16)


def _scene(folder, methods):
    height = _height(folder)
    materials = {m: Material(name=m, method=m, height_map=height, scale=0.05) for m in methods}
    meshes = [SceneMesh(source="quad", material=m, name=f"{m}_mesh",
                        translation=(float(i), 0.0, 0.0)) for i, m in enumerate(methods)]
    return Scene(materials=materials, meshes=meshes, path=os.path.join(folder, "s.toml"))


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("maxmip_bake"))
    out = os.path.join(folder, "out")
    result = bake_scene(_scene(folder, ["pom", "maxmip"]), out, ("glb", "gltf", "osgt"),
                        validate=False)
    return folder, out, result


def test_pyramid_texture_written_once_and_only_for_maxmip(baked, tmp_path):
    _folder, out, result = baked
    assert sorted(os.listdir(os.path.join(out, "textures"))) == ["wave_maxmip.png",
                                                                 "wave_normal_height.png"]
    assert any(what.endswith("pom: max pyramid") for _t, what, _why in result.left_out)
    other = str(tmp_path / "out")
    bake_scene(_scene(str(tmp_path), ["pom", "relief"]), other, ("gltf", "osgt"), validate=False)
    assert sorted(os.listdir(os.path.join(other, "textures"))) == ["wave_normal_height.png"]


def test_atlas_is_the_pyramid_of_the_packed_codes(baked):
    _folder, out, _ = baked
    image = images.read_image(os.path.join(out, "textures", "wave_maxmip.png"))
    assert image.sample_type == "uint16" and image.pixels.shape == (35, 48, 4)
    packed = images.read_image(os.path.join(out, "textures", "wave_normal_height.png")).pixels
    codes = np.rint(packed[..., 3].astype(np.float64) * 65535).astype(np.uint16)
    expected = pyramid.atlas(pyramid.build(codes))[::-1]
    assert (np.rint(image.pixels.astype(np.float64) * 65535).astype(np.uint16) == expected).all()
    gl = expected[::-1]
    built = pyramid.build(codes)
    # the top bound (max of the 1 × 1 level's channels) is the largest height code the shader
    # samples, exactly
    x, y = pyramid.atlas_offset(5, 32, 32)  # the 1 × 1 level of a 32² map (GL order)
    assert int(gl[y, x].max()) == int(codes.max())
    # layout /2: a level-1 texel holds its 2 × 2 children's level-0 bounds in x, y, z, w
    x, y = pyramid.atlas_offset(1, 32, 32)
    level1 = gl[y:y + 16, x:x + 16]
    assert (level1[..., 0] == built.levels[0][0::2, 0::2]).all()
    assert (level1[..., 1] == built.levels[0][0::2, 1::2]).all()
    assert (level1[..., 2] == built.levels[0][1::2, 0::2]).all()
    assert (level1[..., 3] == built.levels[0][1::2, 1::2]).all()


def _gltf_material(doc, name):
    return next(m for m in doc["materials"] if m["name"] == name)


def test_gltf_extension_names_the_atlas_only_on_maxmip(baked):
    _folder, out, _ = baked
    with open(os.path.join(out, "s.gltf"), encoding="utf-8") as handle:
        doc = json.load(handle)
    ext = _gltf_material(doc, "maxmip")["extensions"]["SURFMAPS_parallax"]
    assert ext["maxPyramid"] == {"uri": "textures/wave_maxmip.png", "mimeType": "image/png",
                                 "layout": "surfmaps.maps.pyramid.atlas/2", "bits": 16}
    assert "maxPyramid" not in _gltf_material(doc, "pom")["extensions"]["SURFMAPS_parallax"]
    # not a glTF texture or image: one image, the shared packed map
    assert len(doc["images"]) == 1
    defines = _gltf_material(doc, "maxmip")["extras"]["surfmaps"]["defines"]
    from surfmaps.material.records import MAXMIP_ITERATIONS

    assert defines["MAXMIP_ITERATIONS"] == MAXMIP_ITERATIONS


def test_glb_embeds_the_atlas(baked):
    _folder, out, _ = baked
    with open(os.path.join(out, "s.glb"), "rb") as handle:
        blob = handle.read()
    length = int.from_bytes(blob[12:16], "little")
    doc = json.loads(blob[20:20 + length])
    uri = _gltf_material(doc, "maxmip")["extensions"]["SURFMAPS_parallax"]["maxPyramid"]["uri"]
    assert uri.startswith("data:image/png;base64,")
    with open(os.path.join(out, "textures", "wave_maxmip.png"), "rb") as handle:
        assert base64.b64decode(uri.split(",", 1)[1]) == handle.read()


def test_osg_binds_the_atlas_on_unit_2_only_for_maxmip(baked):
    _folder, out, _ = baked
    with open(os.path.join(out, "s.osgt"), encoding="utf-8") as handle:
        summary = osg.summary(handle.read())
    maxmip = summary["maxmip_mesh"]
    pom = summary["pom_mesh"]
    assert maxmip["textures"][2]["file"].strip('"').endswith("textures/wave_maxmip.png")
    assert maxmip["uniforms"]["u_height_pyramid"]["values"] == ["2"]
    assert 2 not in pom["textures"] and "u_height_pyramid" not in pom["uniforms"]
    fragment = "".join(maxmip["program"]["shaders"]["FRAGMENT"])
    assert "METHOD_MAXMIP" in fragment


def test_plan_refuses_clamp_edges():
    with pytest.raises(UsageError, match="wrap"):
        plan.needs(Material(name="decal", method="maxmip", edges="clamp"))
