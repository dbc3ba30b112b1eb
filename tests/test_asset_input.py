"""A baked .glb/.gltf as the input of preview and validate: the materials and texels it holds."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.bake.scene import bake_scene
from surfmaps.cli.main import cli
from surfmaps.errors import InputError
from surfmaps.files import images
from surfmaps.material import gltf_read
from surfmaps.material.inputs import load_bake_input
from surfmaps.material.records import PARALLAX_METHODS
from surfmaps.render import asset_preview

from conftest import SAMPLES


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    out = tmp_path_factory.mktemp("asset")
    scene = load_bake_input(str(SAMPLES / "scenes" / "sample.toml"), None)
    bake_scene(scene, out, ("glb", "gltf"), validate=False)
    return scene, out


@pytest.mark.parametrize("ending", ["glb", "gltf"])
def test_materials_read_back_as_baked(baked, ending):
    scene, out = baked
    assets = {a.material.name: a for a in gltf_read.read_materials(out / f"sample.{ending}")}
    assert set(assets) == set(scene.materials)
    for name, original in scene.materials.items():
        read = assets[name].material
        assert read.method == original.method
        if original.method in PARALLAX_METHODS:  # others bake the scale into the normals only
            assert read.scale == pytest.approx(original.scale)
        assert read.shininess == pytest.approx(original.shininess)
        assert read.diffuse == pytest.approx(original.diffuse)
        assert read.shadows == original.shadows and read.silhouettes == original.silhouettes
        if original.method in ("steep", "pom", "relief"):
            assert (read.min_steps, read.max_steps) == (original.min_steps, original.max_steps)
        if original.shadows:
            assert read.shadow_steps == original.shadow_steps
    # The texels are exactly the baked texture file's.
    bricks = assets["bricks"].surface_map
    on_disk = images.read_image(out / "textures" / "bricks_normal_height.png").pixels
    assert np.array_equal(bricks, on_disk)
    assert assets["bump_chart"].surface_map.shape[2] == 3  # normal method: no height channel


@pytest.mark.gl
def test_validate_and_preview_take_the_asset(baked, tmp_path):
    pytest.importorskip("moderngl")
    scene, out = baked
    runner = CliRunner()
    result = runner.invoke(cli, ["validate", str(out / "sample.glb"), "--size", "48x48", "--json"])
    if result.exit_code == 3:
        pytest.skip("no OpenGL context here")
    assert result.exit_code == 0, result.output
    reports = json.loads(result.stdout)
    assert {r["material"] for r in reports} == {"bricks", "cobblestones", "wood_planks", "rock",
                                                 "bump_chart"}
    assert all(r["passed"] for r in reports)
    result = runner.invoke(cli, ["preview", str(out / "sample.glb"), "-o",
                                 str(tmp_path / "p.png"), "--size", "32x32", "-q",
                                 "--per-material"])
    assert result.exit_code == 0, result.output
    assert len(list(tmp_path.glob("p_*.png"))) == 5
    # without --per-material: the whole asset, each mesh with its baked method, one picture
    result = runner.invoke(cli, ["preview", str(out / "sample.glb"), "-o",
                                 str(tmp_path / "whole.png"), "--size", "48x32", "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)[0]["meshes"] == len(scene.meshes)
    assert images.read_image(tmp_path / "whole.png").pixels.max() > 0
    asset = asset_preview.load_gltf_asset(out / "sample.glb")
    baked_methods = {m.name: m.method for m in scene.materials.values()}
    assert {p.material.name: p.material.method for p in asset.parts} == {
        m: baked_methods[m] for m in {p.material.name for p in asset.parts}}


def test_asset_refuses_overrides_and_foreign_files(baked, tmp_path):
    _, out = baked
    result = CliRunner().invoke(cli, ["preview", str(out / "sample.glb"), "-o",
                                      str(tmp_path / "p.png"), "--method", "pom"])
    assert result.exit_code == 2 and "baked asset" in result.stderr
    assert list(tmp_path.iterdir()) == []
    (tmp_path / "junk.glb").write_bytes(b"not a glb")
    with pytest.raises(InputError, match="junk.glb"):
        gltf_read.read_materials(tmp_path / "junk.glb")
