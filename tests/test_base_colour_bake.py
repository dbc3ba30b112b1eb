"""Base colour maps in baked assets (issue 13 item 6): a JPEG is embedded as its own bytes
(image/jpeg), a PNG re-encoded as an 8-bit PNG; the .osgt marks base colour textures
GL_SRGB8_ALPHA8 (and nothing else); readers get the texels back as stored."""

from __future__ import annotations

import json
import os
import struct
from dataclasses import replace

import cv2
import numpy as np
import pytest
from test_bake_peers import (
    assert_clean,
    compare_round_trip,
    needs_osgconv,
    needs_validator,
    validate,
)

from surfmaps.bake import osg
from surfmaps.bake.scene import bake_scene
from surfmaps.files import images, srgb
from surfmaps.material import gltf_read, plan
from surfmaps.material.records import load_scene

from conftest import SAMPLES

BASE_UNIT = plan.TEXTURE_UNITS["u_base_color_map"]


def _jpeg(path, size=64):
    """A colour gradient with some noise, written by OpenCV (libjpeg, quality 90)."""
    y, x = np.mgrid[0:size, 0:size] / (size - 1)
    noise = np.random.default_rng(3).random((size, size))
    bgr = np.dstack([0.3 + 0.4 * noise, y, x]) * 255
    assert cv2.imwrite(str(path), np.rint(bgr).astype(np.uint8),
                       [cv2.IMWRITE_JPEG_QUALITY, 90])
    return str(path)


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    """The sample scene with a JPEG base colour on the bricks and a PNG one on the rock."""
    folder = tmp_path_factory.mktemp("colour")
    jpeg = _jpeg(folder / "bricks_colour.jpg")
    png = str(folder / "rock_colour.png")
    images.write_image(png, np.full((8, 8, 3), 0.5, np.float32), bits=16)
    scene = load_scene(SAMPLES / "scenes" / "sample.toml")
    scene.materials["bricks"] = replace(scene.materials["bricks"], base_color_map=jpeg)
    scene.materials["rock"] = replace(scene.materials["rock"], base_color_map=png)
    out = str(folder / "out")
    result = bake_scene(scene, out, ("glb", "gltf", "osgt"), validate=False)
    return out, jpeg, png, result


def _read_glb(path):
    data = open(path, "rb").read()
    length = struct.unpack_from("<I", data, 12)[0]
    document = json.loads(data[20:20 + length])
    blob_start = 20 + length + 8
    return document, data[blob_start:]


def _base_image(document, material_name):
    material = next(m for m in document["materials"] if m["name"] == material_name)
    texture = document["textures"][material["pbrMetallicRoughness"]["baseColorTexture"]["index"]]
    return document["images"][texture["source"]]


def test_a_jpeg_base_colour_is_written_as_its_own_bytes(baked):
    out, jpeg, _, result = baked
    copy = os.path.join(out, "textures", "bricks_colour_base_color.jpg")
    assert copy in result.textures
    assert open(copy, "rb").read() == open(jpeg, "rb").read()
    # .gltf: the copy by uri; .glb: the same bytes in a bufferView, mimeType image/jpeg
    document = json.load(open(os.path.join(out, "sample.gltf")))
    assert _base_image(document, "bricks")["uri"] == "textures/bricks_colour_base_color.jpg"
    document, blob = _read_glb(os.path.join(out, "sample.glb"))
    image = _base_image(document, "bricks")
    assert image["mimeType"] == "image/jpeg"
    view = document["bufferViews"][image["bufferView"]]
    start = view.get("byteOffset", 0)
    assert blob[start:start + view["byteLength"]] == open(jpeg, "rb").read()


def test_a_png_base_colour_is_re_encoded_as_an_8_bit_png(baked):
    out, _, png, result = baked
    written = os.path.join(out, "textures", "rock_colour_base_color.png")
    assert written in result.textures
    image = images.read_image(written)
    assert image.bits == 8 and image.channels == 3
    # 16-bit 0.5 is code 32768 of 65535, i.e. 8-bit round(0.5 · 255) = 128
    assert np.all(np.rint(image.pixels * 255) == 128)
    document, _ = _read_glb(os.path.join(out, "sample.glb"))
    assert _base_image(document, "rock")["mimeType"] == "image/png"


def test_the_osgt_marks_base_colour_textures_srgb_and_only_them(baked):
    out, _, _, _ = baked
    entries = osg.summary(open(os.path.join(out, "sample.osgt")).read())
    marked = 0
    for entry in entries.values():
        for unit, texture in entry["textures"].items():
            if unit == BASE_UNIT:
                assert texture["InternalFormatMode"] == "USE_USER_DEFINED_FORMAT"
                assert texture["InternalFormat"] == str(srgb.GL_SRGB8_ALPHA8)
                marked += 1
            else:  # normal / packed maps: linear, the image's own format
                assert texture["InternalFormatMode"] is None, (unit, texture)
                assert texture["InternalFormat"] is None
    assert marked == 2


@needs_osgconv
def test_the_srgb_format_survives_an_openscenegraph_round_trip(baked, tmp_path):
    out, _, _, _ = baked
    written = compare_round_trip(os.path.join(out, "sample.osgt"), str(tmp_path))
    formats = [t["InternalFormat"] for e in written.values() for t in e["textures"].values()]
    assert formats.count(str(srgb.GL_SRGB8_ALPHA8)) == 2  # the round trip compared them


@needs_validator
def test_the_sample_scene_with_a_jpeg_base_colour_passes_the_khronos_validator(baked):
    out, _, _, _ = baked
    for report in validate(os.path.join(out, "sample.glb"), os.path.join(out, "sample.gltf")):
        assert_clean(report)
        images = [r for r in report["info"]["resources"] if r["pointer"].startswith("/images/")]
        assert sorted(r.get("mimeType") for r in images).count("image/jpeg") == 1
        assert all("image" in r for r in images)  # the validator decoded every image


@pytest.mark.parametrize("name", ["sample.glb", "sample.gltf"])
def test_the_asset_reader_returns_the_jpeg_texels_as_stored(baked, name):
    out, jpeg, _, _ = baked
    materials = {a.material.name: a for a in gltf_read.read_materials(os.path.join(out, name))}
    expected = images.read_image(jpeg).pixels  # sRGB-encoded codes / 255, not decoded
    np.testing.assert_array_equal(materials["bricks"].base_color_map[..., :3], expected[..., :3])
