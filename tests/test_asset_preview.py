"""Whole-asset preview (surfmaps.render.asset_preview): meshes placed by their nodes.

The check of placement: the bounding box of the model's world-space geometry, projected with
the camera's matrices by the numpy below (not the renderer's code), against the pixels the
render covers. Rasterisation covers a pixel when its centre is inside a triangle, so the
covered box lies within the projected one and reaches it to within a pixel; 1.5 px allows for
thin features (a chain link) whose extreme vertex covers no pixel centre.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.bake import osg_read
from surfmaps.bake.scene import bake_scene
from surfmaps.cli.main import cli
from surfmaps.errors import MeshError, RenderUnavailableError
from surfmaps.files import images
from surfmaps.gltf import document as gltf_document
from surfmaps.gltf import save as gltf_save
from surfmaps.material.inputs import load_bake_input
from surfmaps.material.records import PARALLAX_METHODS, load_scene
from surfmaps.mesh import meshes
from surfmaps.render import asset_preview

from conftest import KHRONOS, SAMPLES, needs_peer_data

MODELS = ["CesiumMan/CesiumMan.glb", "Lantern/Lantern.gltf", "BoxTextured/BoxTextured.glb"]
PIXELS = 1.5

pytestmark = needs_peer_data(*(KHRONOS / m for m in MODELS))


def _render(asset, **options):
    pytest.importorskip("moderngl")
    try:
        return asset_preview.render_asset(asset, **options)
    except RenderUnavailableError:
        pytest.skip("no OpenGL context here")


def _project(points, camera, width, height):
    """Pixel (x right, y down) of world points: perspective with a vertical field of view,
    written out from the camera's position, target and up (gluLookAt / gluPerspective)."""
    eye, target = np.asarray(camera.position, float), np.asarray(camera.target, float)
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, camera.up)
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    rel = np.asarray(points, float) - eye
    depth = rel @ forward
    assert np.all(depth > 0)
    f = 1 / math.tan(math.radians(camera.fov_deg) / 2)
    x = (rel @ right) / depth * f * height / width
    y = (rel @ up) / depth * f
    return (x + 1) / 2 * width, (1 - y) / 2 * height


def _covered_box(image):
    rows, cols = np.nonzero(image[..., 3] > 0.5)
    return cols.min(), cols.max() + 1, rows.min(), rows.max() + 1


def _assert_box_matches(image, points, camera):
    height, width = image.shape[:2]
    x, y = _project(points, camera, width, height)
    covered = _covered_box(image)
    projected = (x.min(), x.max(), y.min(), y.max())
    assert np.allclose(covered, projected, atol=PIXELS), (covered, projected)


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("view", [None, (5.0, -60.0)])
def test_model_fills_its_projected_box(model, view):
    asset = asset_preview.load_gltf_asset(f"{KHRONOS}/{model}")
    result, camera = _render(asset, view=view, size=(128, 96))
    image = result.image
    assert np.all(np.isfinite(image))
    _assert_box_matches(image, asset_preview.world_points(asset), camera)
    covered = image[..., 3] > 0.5
    assert covered.mean() > 0.03  # not blank
    lit = image[covered][:, :3]
    assert lit.max() > 0.2 and lit.std() > 0.01  # shaded, not one flat colour


def test_lantern_parts_sit_where_trimesh_places_them():
    """The placement by an independent reader: trimesh's scene graph (world vertices of all
    three nodes) taken into the preview world by the asset's own y-up and fit matrices."""
    trimesh = pytest.importorskip("trimesh")
    path = f"{KHRONOS}/Lantern/Lantern.gltf"
    asset = asset_preview.load_gltf_asset(path)
    placed = meshes.load_placed(path)
    fit = asset.parts[0].model @ np.linalg.inv(asset_preview.Y_UP_TO_Z_UP @ placed[0].matrix)
    assert np.allclose(fit[:3, :3], fit[0, 0] * np.eye(3))  # a uniform scale and a move only
    world = trimesh.load(path).to_geometry().vertices
    points = np.c_[world, np.ones(len(world))] @ (fit @ asset_preview.Y_UP_TO_Z_UP).T
    result, camera = _render(asset, size=(96, 128))
    _assert_box_matches(result.image, points[:, :3], camera)
    # the lantern is a tall post: seen from the front the picture is higher than wide
    left, right, top, bottom = _covered_box(result.image)
    assert bottom - top > 1.3 * (right - left)


def test_skinned_models_say_they_are_in_bind_pose():
    asset = asset_preview.load_gltf_asset(f"{KHRONOS}/CesiumMan/CesiumMan.glb")
    assert any("bind pose" in note for note in asset.notes)
    assert not asset_preview.load_gltf_asset(f"{KHRONOS}/BoxTextured/BoxTextured.glb").notes


def test_models_without_surfmaps_materials_normal_map_from_their_own_texture():
    asset = asset_preview.load_gltf_asset(f"{KHRONOS}/Lantern/Lantern.gltf")
    assert {p.material.method for p in asset.parts} == {"normal"}
    png = images.read_image(f"{KHRONOS}/Lantern/Lantern_normal.png").pixels
    # the texels drawn are the file's, as surfmaps.files.images reads them (linear, never sRGB-decoded)
    assert np.array_equal(asset.parts[0].surface_map, png[..., :3].astype(np.float32))
    box = asset_preview.load_gltf_asset(f"{KHRONOS}/BoxTextured/BoxTextured.glb")
    assert box.parts[0].material.method == "blinn_phong"
    assert box.parts[0].base_color_map is not None


def test_scene_rotation_and_scale_place_a_quad(tmp_path):
    toml = tmp_path / "scene.toml"
    toml.write_text('[materials.m]\nmethod = "blinn_phong"\n'
                    '[[meshes]]\nsource = "quad"\nmaterial = "m"\n'
                    'rotation = [90, 0, 0]\nscale = [1, 0.5, 1]\ntranslation = [0.5, 0, 0]\n')
    asset = asset_preview.load_scene_asset(load_scene(toml))
    result, camera = _render(asset, view=(0.0, 0.0), size=(96, 96))
    # by hand: the 2x2 quad (z = 0) halved along y, stood up about x (y -> z), moved +x 0.5
    corners = [(x + 0.5, 0.0, z) for x in (-1, 1) for z in (-0.5, 0.5)]
    _assert_box_matches(result.image, corners, camera)


def test_cli_previews_the_whole_model(tmp_path):
    pytest.importorskip("moderngl")
    out = tmp_path / "p.png"
    result = CliRunner().invoke(cli, ["preview", f"{KHRONOS}/CesiumMan/CesiumMan.glb", "-o",
                                      str(out), "--size", "48x64", "--view", "10,20", "--json"])
    if result.exit_code == 3:
        pytest.skip("no OpenGL context here")
    assert result.exit_code == 0, result.output
    (report,) = json.loads(result.stdout)
    assert report["meshes"] == 1 and "bind pose" in report["notes"][0]
    picture = images.read_image(out).pixels
    assert picture.shape[:2] == (64, 48) and picture.max() > 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.png"]
    result = CliRunner().invoke(cli, ["preview", f"{KHRONOS}/Lantern/Lantern.gltf", "-o",
                                      str(out), "--scale", "0.1"])
    assert result.exit_code == 2 and "--scale" in result.stderr
    # --per-material on anyone's model: its material on the quad, normal-mapped from its own
    # normalTexture (one material: the picture is the named file)
    quad = tmp_path / "quad.png"
    result = CliRunner().invoke(cli, ["preview", f"{KHRONOS}/Lantern/Lantern.gltf", "-o",
                                      str(quad), "--size", "32", "--per-material", "--json"])
    assert result.exit_code == 0, result.output
    (entry,) = json.loads(result.stdout)
    assert entry["material"] == "LanternPost_Mat" and entry["frames"][0]["method"] == "normal"
    assert images.read_image(quad).pixels.max() > 0


def test_baked_osgt_previews_as_its_scene(tmp_path):
    """The .osgt read back (bake.osg_read) draws what the scene it was baked from draws: the
    same methods and parameters, and the same picture up to the 16-bit texture codes
    (1/65535 of a normal or height component moves a colour by far less than 1e-4)."""
    scene = load_bake_input(str(SAMPLES / "scenes" / "sample.toml"))
    bake_scene(scene, tmp_path, ("osgt",), validate=False)
    asset = osg_read.load_osgt_asset(tmp_path / "sample.osgt")
    expected = [scene.materials[m.material] for m in scene.meshes]
    assert [p.material.method for p in asset.parts] == [m.method for m in expected]
    for part, material in zip(asset.parts, expected):
        if material.method in PARALLAX_METHODS:  # the others bake the scale into the normals
            assert part.material.scale == pytest.approx(material.scale, rel=1e-6)  # float32
        assert (part.material.min_steps, part.material.max_steps, part.material.shadows,
                part.material.silhouettes) == (material.min_steps, material.max_steps,
                                               material.shadows, material.silhouettes)
    assert len(asset.lights) == len(scene.lights)
    ours, _ = _render(asset, view=(30.0, 20.0), size=(96, 64))
    theirs, _ = _render(asset_preview.load_scene_asset(scene), view=(30.0, 20.0), size=(96, 64))
    assert np.percentile(np.abs(ours.image - theirs.image), 99) < 1e-4
    assert (ours.image[..., 3] > 0.5).mean() > 0.05
    result = CliRunner().invoke(cli, ["preview", str(tmp_path / "sample.osgt"), "-o",
                                      str(tmp_path / "o.png"), "--size", "32", "-q"])
    assert result.exit_code == 0, result.output
    result = CliRunner().invoke(cli, ["preview", str(tmp_path / "sample.osgt"), "-o",
                                      str(tmp_path / "o.png"), "--per-material"])
    assert result.exit_code == 2


def test_a_model_without_uvs_is_drawn_untextured(tmp_path):
    doc = gltf_document.load(f"{KHRONOS}/BoxTextured/BoxTextured.glb")
    del doc.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"]
    gltf_save.save(doc, tmp_path / "bare.glb")
    asset = asset_preview.load_gltf_asset(tmp_path / "bare.glb")
    assert [p.material.method for p in asset.parts] == ["blinn_phong"]
    assert asset.parts[0].base_color_map is None
    assert any("no texture coordinates" in note for note in asset.notes)
    result, camera = _render(asset, size=(64, 64))
    assert np.all(np.isfinite(result.image))
    _assert_box_matches(result.image, asset_preview.world_points(asset), camera)
    with pytest.raises(MeshError, match="no texture coordinates"):
        meshes.load_placed(tmp_path / "bare.glb")  # the bake still needs them

