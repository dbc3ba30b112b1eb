"""surfmaps apply on models built in code (no Khronos sample needed): a material kept in
another folder under --root / --allow-outside-root, and primitives without the UV set the
applied textures are read with; ``validate`` catching what the Khronos validator calls an error
in the attributes a material reads (issue 21, items 14 and 15)."""

from __future__ import annotations

import shutil

from click.testing import CliRunner

import gltf_fixtures as gf
from conftest import SAMPLES
from surfmaps.cli.main import cli
from surfmaps.gltf import document as gltf_document


def _model(folder, *, uv_on=(True, False), name="model.gltf"):
    """A two-primitive grid model, both on material 0 ("M", no textures), TEXCOORD_0 on the
    primitives where ``uv_on`` says so."""
    positions, normals, uvs, indices = gf.grid(3)
    primitives = []
    for with_uvs in uv_on:
        found = {"POSITION": positions, "NORMAL": normals}
        if with_uvs:
            found["TEXCOORD_0"] = uvs
        primitives.append({"attributes": found, "indices": indices, "material": 0})
    doc, blob = gf.build(primitives, materials=[{"name": "M", "extras": {"mine": 1}}])
    folder.mkdir(parents=True, exist_ok=True)
    return gf.write_gltf(folder, name, doc, blob)


def _material_elsewhere(tmp_path):
    """lib/materials/bricks.toml naming ../h.png: a material whose map lies outside its own
    folder, as the samples' materials (sample_textures/scenes/materials/*.toml) do."""
    (tmp_path / "lib" / "materials").mkdir(parents=True)
    shutil.copy(SAMPLES / "bricks_height.png", tmp_path / "lib" / "h.png")
    path = tmp_path / "lib" / "materials" / "bricks.toml"
    path.write_text('method = "pom"\nheight_map = "../h.png"\nscale = 0.05\n')
    return path


def test_a_material_in_another_folder_follows_root_and_allow_outside_root(tmp_path):
    model = _model(tmp_path / "model", uv_on=(True,))
    material = _material_elsewhere(tmp_path)
    base = ["apply", str(model), "-m", f"M={material}", "--no-validate"]
    refused = CliRunner().invoke(cli, base + ["-o", str(tmp_path / "a.gltf")])
    assert refused.exit_code == 1 and "refers outside the root" in refused.stderr
    assert refused.stderr.count("\n") == 1 and not (tmp_path / "a.gltf").exists()
    # both options used to be ignored for the material's own files
    for option, target in ((["--allow-outside-root"], "b.gltf"),
                           (["--root", str(tmp_path)], "c.gltf")):
        result = CliRunner().invoke(cli, base + option + ["-o", str(tmp_path / target)])
        assert result.exit_code == 0, result.stderr
        written = gltf_document.load(tmp_path / target)
        assert written.items("materials")[0]["extras"]["surfmaps"]["material"] == "bricks"
