"""surfmaps apply: a surfmaps material on a user's glTF model, everything else kept."""

from __future__ import annotations

import copy
import json
import shutil
import subprocess

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.apply import materials as apply
from surfmaps.cli.main import cli
from surfmaps.errors import UsageError
from surfmaps.files import images
from surfmaps.gltf import accessors
from surfmaps.gltf import document as gd
from surfmaps.gltf import save as gltf_save
from surfmaps.material import plan as plan_module
from surfmaps.material import textures
from surfmaps.material.parameters import EXTENSION
from surfmaps.material.records import load_material
from surfmaps.render import asset_preview

from conftest import KHRONOS, REPO, SAMPLES, needs_peer_data

BOX = KHRONOS / "BoxTextured" / "BoxTextured.glb"
LANTERN = KHRONOS / "Lantern" / "Lantern.gltf"
BRICKS = SAMPLES / "scenes" / "materials" / "bricks.toml"
VALIDATOR = REPO / "tests" / "peers" / "node_modules" / "gltf-validator"

pytestmark = needs_peer_data(BOX, LANTERN)


def _khronos(*files):
    if not (shutil.which("node") and VALIDATOR.is_dir()):
        return None
    run = subprocess.run(["node", str(REPO / "tests" / "peers" / "validate_gltf.js"),
                          *map(str, files)], capture_output=True, text=True, timeout=120)
    return [json.loads(line)["issues"] for line in run.stdout.splitlines()]


def _assert_kept(source, written, applied: set[int]):
    """Every accessor, image, texture and material of ``source`` reads the same in ``written``,
    but the applied materials' normalTexture/extensions/extras and the TANGENTs added."""
    for index in range(len(source.items("accessors"))):
        assert np.array_equal(accessors.read_accessor(source, index), accessors.read_accessor(written, index))
    for index in range(len(source.items("images"))):
        assert gd.image_bytes(source, index) == gd.image_bytes(written, index)
    for key in ("textures", "samplers", "nodes", "skins", "animations", "scenes"):
        assert written.items(key)[:len(source.items(key))] == source.items(key), key
    for index, (old, new) in enumerate(zip(source.items("materials"), written.items("materials"))):
        if index in applied:
            changed = {"normalTexture", "extensions", "extras"}
            assert {k: v for k, v in new.items() if k not in changed} == \
                {k: v for k, v in old.items() if k not in changed}
        else:
            assert new == old
    for old_mesh, new_mesh in zip(source.items("meshes"), written.items("meshes")):
        for old, new in zip(old_mesh["primitives"], new_mesh["primitives"]):
            attributes = {k: v for k, v in new["attributes"].items() if k != "TANGENT"}
            if old.get("material") not in applied:
                assert new == old
            else:
                assert attributes == {k: v for k, v in old["attributes"].items()
                                      if k != "TANGENT"}


def test_box_gets_bricks_and_keeps_its_base_colour(tmp_path):
    out = tmp_path / "box.glb"
    bricks = load_material(BRICKS)
    result = apply.apply_materials(BOX, {"Texture": bricks}, out)
    assert result.outputs == [str(out)] and result.applied == {"Texture": "bricks"}
    # Validated and passed, or (no OpenGL, the fast lane) a warning that says it was skipped.
    assert result.validation.get("Texture", {}).get("passed") or \
        any("validation skipped" in warning for warning in result.warnings)
    source, written = gd.load(BOX), gd.load(out)
    _assert_kept(source, written, {0})
    entry = written.items("materials")[0]
    assert entry["pbrMetallicRoughness"] == source.items("materials")[0]["pbrMetallicRoughness"]
    ext = entry["extensions"][EXTENSION]
    assert ext["method"] == bricks.method == entry["extras"]["surfmaps"]["method"]
    assert ext["heightTexture"]["index"] == entry["normalTexture"]["index"]
    # the normal texture holds exactly the texels a bake of the material writes
    image = written.items("textures")[entry["normalTexture"]["index"]]["source"]
    decoded = images.read_image_bytes(gd.image_bytes(written, image), suffix=".png",
                                  name="normal").pixels
    plan = plan_module.needs(bricks, 1)
    expected = textures.texture_pixels(plan_module.texture_sources(bricks, plan)["u_surface_map"])
    top = float(np.iinfo(expected.dtype).max)
    assert np.allclose(decoded, expected / top, atol=0.5 / top)  # the same integer codes
    prim = written.items("meshes")[0]["primitives"][0]
    tangent = accessors.read_accessor(written, prim["attributes"]["TANGENT"])
    assert np.allclose(np.linalg.norm(tangent[:, :3], axis=1), 1, atol=1e-5)
    assert set(np.unique(tangent[:, 3])) <= {-1.0, 1.0}
    assert prim["extensions"][EXTENSION]["uvBounds"]  # bricks draws silhouettes
    # the preview now draws the box with the bricks' method
    asset = asset_preview.load_gltf_asset(out)
    assert [p.material.method for p in asset.parts] == [bricks.method]
    reports = _khronos(BOX, out)
    if reports is not None:
        before, after = reports
        assert after["numErrors"] == 0, after["messages"]
        codes = [{m["code"] for m in r["messages"] if m["severity"] <= 1} for r in reports]
        assert codes[1] <= codes[0], after["messages"]


def _two_material_lantern(folder):
    """Lantern with its chain on a second material: a model whose materials are shared."""
    doc = gd.load(LANTERN)
    other = copy.deepcopy(doc.items("materials")[0])
    other["name"] = "Chain_Mat"
    doc.json["materials"].append(other)
    doc.json["meshes"][1]["primitives"][0]["material"] = 1
    path = folder / "lantern.gltf"
    gltf_save.save(doc, path)
    return path


def test_one_material_of_a_shared_model_keeps_the_others(tmp_path):
    model = _two_material_lantern(tmp_path)
    out = tmp_path / "applied.gltf"
    result = CliRunner().invoke(cli, ["apply", str(model), "-m", f"LanternPost_Mat={BRICKS}",
                                      "-o", str(out), "--json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["applied"] == {"LanternPost_Mat": "bricks"}
    source, written = gd.load(model), gd.load(out)
    _assert_kept(source, written, {0})
    # the chain's material still normal-maps with its own texture
    assert written.items("materials")[1]["normalTexture"] == \
        source.items("materials")[1]["normalTexture"]
    reports = _khronos(out)
    if reports is not None:
        assert reports[0]["numErrors"] == 0, reports[0]["messages"]
    result = CliRunner().invoke(cli, ["validate", str(out), "--size", "48", "--json"])
    if result.exit_code == 3:
        pytest.skip("no OpenGL context here")
    assert result.exit_code == 0, result.output
    methods = {r["material"]: r["method"] for r in json.loads(result.stdout)}
    assert methods == {"LanternPost_Mat": "pom", "Chain_Mat": "normal"}


def test_bad_assignments_write_nothing(tmp_path):
    out = tmp_path / "x.glb"
    with pytest.raises(UsageError, match="no material 'Nope'.*Texture"):
        apply.apply_materials(BOX, {"Nope": load_material(BRICKS)}, out)
    lit = load_material(BRICKS)
    lit.method = "blinn_phong"
    with pytest.raises(UsageError, match="reads no normal map"):
        apply.apply_materials(BOX, {"materials[0]": lit}, out)
    result = CliRunner().invoke(cli, ["apply", str(BOX), "-m", "Texture", "-o", str(out)])
    assert result.exit_code == 2
    assert list(tmp_path.iterdir()) == []


def test_a_scene_applies_its_materials_to_a_model(tmp_path):
    scene = tmp_path / "scene.toml"
    scene.write_text(f'[materials.bricks]\nfile = "{BRICKS}"\n'
                     f'[[meshes]]\nsource = "quad"\nmaterial = "bricks"\n'
                     f'[[models]]\nsource = "{BOX}"\napply = {{ Texture = "bricks" }}\n')
    out = tmp_path / "out"
    # the scene names the repo's sample material and a shared model: outside its folder
    result = CliRunner().invoke(cli, ["bake", str(scene), "-o", str(out), "--format", "glb",
                                      "--format", "osgt", "--no-validate", "--json",
                                      "--allow-outside-root"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert str(out / "BoxTextured.glb") in report["outputs"]
    assert {"scene.glb", "scene.osgt", "BoxTextured.glb"} <= {p.name for p in out.iterdir()}
    assert any("model" in item["what"] for item in report["left_out"])
    written = gd.load(out / "BoxTextured.glb")
    assert written.items("materials")[0]["extensions"][EXTENSION]["method"] == "pom"
    _assert_kept(gd.load(BOX), written, {0})
    # a scene of models only; and a model material naming no scene material
    only = tmp_path / "only.toml"
    only.write_text(f'[materials.bricks]\nfile = "{BRICKS}"\n'
                    f'[[models]]\nsource = "{BOX}"\napply = {{ Texture = "bricks" }}\n')
    result = CliRunner().invoke(cli, ["bake", str(only), "-o", str(tmp_path / "o2"),
                                      "--no-validate", "-q", "--allow-outside-root"])
    assert result.exit_code == 0, result.output
    assert [p.name for p in (tmp_path / "o2").iterdir()] == ["BoxTextured.glb"]
    only.write_text(f'[materials.bricks]\nfile = "{BRICKS}"\n'
                    f'[[models]]\nsource = "{BOX}"\napply = {{ Texture = "brick" }}\n')
    result = CliRunner().invoke(cli, ["bake", str(only), "-o", str(tmp_path / "o3"),
                                      "--allow-outside-root"])
    assert result.exit_code == 1 and "models[0].apply" in result.stderr
    assert not (tmp_path / "o3").exists()
