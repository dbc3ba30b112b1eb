"""surfmaps apply on models built in code (no Khronos sample needed): a material kept in
another folder under --root / --allow-outside-root, and primitives without the UV set the
applied textures are read with; ``validate`` catching what the Khronos validator calls an error
in the attributes a material reads (issue 21, items 14 and 15)."""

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
from surfmaps.errors import InputError, UsageError
from surfmaps.files import resources
from surfmaps.gltf import accessors, attributes
from surfmaps.gltf import document as gltf_document
from surfmaps.material.records import load_material
from surfmaps.mesh import gltf_tangents

import gltf_fixtures as gf
from conftest import REPO, SAMPLES

VALIDATOR = REPO / "tests" / "peers" / "node_modules" / "gltf-validator"


def _khronos_errors(path) -> list[str]:
    """The codes of the Khronos glTF-Validator's errors on ``path``."""
    out = subprocess.run(["node", str(REPO / "tests" / "peers" / "validate_gltf.js"), str(path)],
                         capture_output=True, text=True, timeout=120)
    messages = json.loads(out.stdout.splitlines()[0])["issues"]["messages"]
    return [m["code"] for m in messages if m["severity"] == 0]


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


def test_primitives_without_the_uv_set_keep_their_material_as_it_was(tmp_path):
    model = _model(tmp_path)
    path = _material_elsewhere(tmp_path)
    material = load_material(path, resources.policy_for(path, tmp_path))
    out = tmp_path / "out.gltf"
    result = apply.apply_materials(model, {"M": material}, out, validate=False)
    source, written = gltf_document.load(model), gltf_document.load(out)
    first, second = written.items("meshes")[0]["primitives"]
    assert first["material"] == 0 and "normalTexture" in written.items("materials")[0]
    # the primitive without TEXCOORD_0 is on an untouched copy of the original material
    assert second["material"] == 1
    assert written.items("materials")[1] == source.items("materials")[0]
    assert any(w.startswith("meshes[0].primitives[1]: no TEXCOORD_0, so not given 'M'")
               for w in result.warnings), result.warnings
    assert not any("no tangents" in w for w in result.warnings), result.warnings
    # what the Khronos validator would have rejected (MESH_PRIMITIVE_TOO_FEW_TEXCOORDS)
    assert attributes.problems(written) == []
    # a material none of whose primitives has UVs has nothing to go on: refused
    bare = _model(tmp_path / "bare", uv_on=(False, False))
    with pytest.raises(UsageError, match="M: none of its primitives has TEXCOORD_0"):
        apply.apply_materials(bare, {"M": material}, tmp_path / "bare.gltf", validate=False)
    assert not (tmp_path / "bare.gltf").exists()


def test_skipped_primitives_are_one_line_per_reason(tmp_path):
    labels = [f"meshes[{i}].primitives[0]" for i in range(34)]
    assert gltf_tangents.labelled(labels[:1]) == labels[0]
    assert gltf_tangents.labelled(labels) == ("34 primitives (meshes[0].primitives[0], "
                                              "meshes[1].primitives[0], meshes[2].primitives[0] "
                                              "and 31 more)")
    # the tangents command on a model of 34 primitives without UVs printed 34 such lines
    positions, normals, _uvs, indices = gf.grid(1)
    doc, blob = gf.build([{"attributes": {"POSITION": positions, "NORMAL": normals},
                           "indices": indices} for _ in range(34)])
    model = gf.write_gltf(tmp_path, "bare.gltf", doc, blob)
    result = CliRunner().invoke(cli, ["tangents", str(model), "--all", "-o",
                                      str(tmp_path / "out.gltf")])
    assert result.exit_code == 0, result.stderr
    skipped = [line for line in result.stderr.splitlines() if ": skipped (" in line]
    assert len(skipped) == 1 and skipped[0].startswith("34 primitives (meshes[0].primitives[0], "
                                                       "meshes[0].primitives[1], "), skipped


def _textured(folder, mutate):
    """A one-primitive grid whose material has a normalTexture; ``mutate(doc, arrays)`` edits
    the document dict or the attribute arrays before the file is written."""
    positions, normals, uvs, indices = gf.grid(2)
    tangents = np.tile(np.float32([1, 0, 0, 1]), (len(positions), 1))
    arrays = {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs, "TANGENT": tangents}
    materials, extra = gf.normal_material()
    mutate(None, arrays)
    doc, blob = gf.build([{"attributes": arrays, "indices": indices, "material": 0}],
                         materials=materials, extra=extra)
    mutate(doc, None)
    return gf.write_gltf(folder, "t.gltf", doc, blob)


def _drop_uvs(doc, arrays):
    if arrays is not None:
        del arrays["TEXCOORD_0"]


def _long_normal(doc, arrays):
    if arrays is not None:
        arrays["NORMAL"] = arrays["NORMAL"].copy()
        arrays["NORMAL"][4] = [0, 0, 1.01]  # 0.01 off: over the validator's 0.00674


def _zero_w(doc, arrays):
    if arrays is not None:
        arrays["TANGENT"] = arrays["TANGENT"].copy()
        arrays["TANGENT"][2, 3] = 0.0


def _second_uv_set(doc, arrays):
    if doc is not None:
        doc["materials"][0]["normalTexture"]["texCoord"] = 1


def _integer_uvs(doc, arrays):
    if arrays is not None:  # UNSIGNED_SHORT UVs must be normalised
        arrays["TEXCOORD_0"] = arrays["TEXCOORD_0"].astype(np.uint16)


@pytest.mark.parametrize("mutate, words", [
    (_drop_uvs, "material 0 reads its normalTexture with TEXCOORD_0, which the primitive "
                "does not have"),
    (_second_uv_set, "reads its normalTexture with TEXCOORD_1"),
    (_long_normal, "NORMAL: 1 of 9 are not of unit length (first: element 4, length 1.01)"),
    (_zero_w, "TANGENT: 1 w components are not ±1 (first: element 2, w 0)"),
    (_integer_uvs, "TEXCOORD_0 is VEC2 of component type 5123, not a valid TEXCOORD_0 format"),
])
def test_validate_fails_what_the_khronos_validator_rejects(tmp_path, mutate, words):
    path = _textured(tmp_path, mutate)
    (problem,) = attributes.problems(gltf_document.load(path))
    assert problem.startswith("meshes[0].primitives[0]: ") and words in problem, problem
    # before any rendering, so also without OpenGL: one line, exit 4 (validation failed)
    result = CliRunner().invoke(cli, ["validate", str(path), "--size", "16x16"])
    assert result.exit_code == 4 and result.stderr.count("\n") == 1, result.stderr
    assert words in result.stderr


def _quantized_uvs(doc, arrays):
    """Non-normalised UNSIGNED_SHORT UVs in a file that uses KHR_mesh_quantization: valid."""
    _integer_uvs(doc, arrays)
    if doc is not None:
        doc["extensionsUsed"] = doc["extensionsRequired"] = ["KHR_mesh_quantization"]


def test_the_untouched_model_has_no_attribute_problems(tmp_path):
    quantized = tmp_path / "quantized"
    quantized.mkdir()
    assert attributes.problems(gltf_document.load(_textured(quantized, _quantized_uvs))) == []
    path = _textured(tmp_path, lambda doc, arrays: None)
    assert attributes.problems(gltf_document.load(path)) == []
    doc = json.loads(path.read_text())
    lit = copy.deepcopy(doc)
    del lit["materials"][0]["normalTexture"]
    lit["meshes"][0]["primitives"][0]["attributes"].pop("TEXCOORD_0")
    (tmp_path / "lit.gltf").write_text(json.dumps(lit))
    assert attributes.problems(gltf_document.load(tmp_path / "lit.gltf")) == []


@pytest.mark.skipif(shutil.which("node") is None or not VALIDATOR.is_dir(),
                    reason="Khronos glTF-Validator not installed (npm ci in tests/peers)")
def test_the_khronos_validator_agrees(tmp_path):
    """The independent check: the validator itself accepts apply's output with a UV-less
    primitive (before: MESH_PRIMITIVE_TOO_FEW_TEXCOORDS) and rejects each model that
    ``attributes.problems`` rejects, with the error the module doc names."""
    model = _model(tmp_path)
    path = _material_elsewhere(tmp_path)
    material = load_material(path, resources.policy_for(path, tmp_path))
    apply.apply_materials(model, {"M": material}, tmp_path / "out.gltf", validate=False)
    assert _khronos_errors(tmp_path / "out.gltf") == []
    expected = {_drop_uvs: "MESH_PRIMITIVE_TOO_FEW_TEXCOORDS",
                _second_uv_set: "MESH_PRIMITIVE_TOO_FEW_TEXCOORDS",
                _long_normal: "ACCESSOR_VECTOR3_NON_UNIT", _zero_w: "ACCESSOR_INVALID_SIGN",
                _integer_uvs: "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT"}
    for mutate, code in expected.items():
        folder = tmp_path / mutate.__name__
        folder.mkdir()
        assert code in _khronos_errors(_textured(folder, mutate)), mutate.__name__
    assert _khronos_errors(_textured(tmp_path, lambda doc, arrays: None)) == []
    (tmp_path / "quantized").mkdir()
    assert _khronos_errors(_textured(tmp_path / "quantized", _quantized_uvs)) == []


@pytest.mark.gl
def test_validate_of_a_model_reports_each_material_and_part_as_it_goes(tmp_path):
    """validate printed nothing until the whole model was done (issue 21, item 23): one
    stderr line per material and per part view, numbered, before the summary."""
    model = _model(tmp_path, uv_on=(True, True))
    path = _material_elsewhere(tmp_path)
    material = load_material(path, resources.policy_for(path, tmp_path))
    apply.apply_materials(model, {"M": material}, tmp_path / "out.gltf", validate=False)
    result = CliRunner().invoke(cli, ["validate", str(tmp_path / "out.gltf"), "--size", "24x24",
                                      "--json"])
    if result.exit_code == 3:
        pytest.skip("no OpenGL context here")
    assert result.exit_code == 0, result.stderr
    reports = json.loads(result.stdout)
    parts = [r for r in reports if "part" in r]
    quiet = CliRunner().invoke(cli, ["validate", str(tmp_path / "out.gltf"), "--size", "24x24"])
    lines = quiet.stderr.splitlines()
    materials = [line for line in lines if ": material " in line]
    views = [line for line in lines if ": part view " in line]
    assert len(materials) == len(reports) - len(parts) and len(views) == len(parts) > 0
    assert views[0].split(": part view ")[1].startswith(f"1/{len(parts)} ")
    assert all(line.endswith(": PASS") for line in materials + views)
    assert lines[-1].endswith("part view(s) of the whole model")


def test_apply_refuses_an_output_that_would_gain_a_validator_error(tmp_path, monkeypatch):
    """The safety net: whatever apply adds (here a TANGENT with w = 0, as a broken tangent
    writer would make) is checked with attributes.problems against the input's own."""
    model = _model(tmp_path, uv_on=(True,))
    path = _material_elsewhere(tmp_path)
    material = load_material(path, resources.policy_for(path, tmp_path))
    real = gltf_tangents.add_tangents

    def zero_w(doc, **kwargs):
        reports = real(doc, **kwargs)
        prim = doc.items("meshes")[0]["primitives"][0]
        tangents = accessors.read_accessor(doc, prim["attributes"]["TANGENT"]).copy()
        tangents[:, 3] = 0.0
        accessors.set_accessor(doc, prim["attributes"]["TANGENT"], tangents, "VEC4")
        return reports

    monkeypatch.setattr(gltf_tangents, "add_tangents", zero_w)
    with pytest.raises(InputError) as caught:
        apply.apply_materials(model, {"M": material}, tmp_path / "out.gltf", validate=False)
    assert "applying would make an invalid glTF: meshes[0].primitives[0]: TANGENT: " in \
        str(caught.value)
    assert not (tmp_path / "out.gltf").exists()
