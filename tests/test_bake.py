"""Baked glTF and OSG assets hold exactly what each material's plan says (the leave-out rules),
with glTF's conventions (v flip, TANGENT w = ±1, aligned views) and OSG's fields as written."""

from __future__ import annotations

import json
import os
import shutil
import subprocess

import numpy as np
import pytest

from surfmaps.bake import osg
from surfmaps.bake.scene import bake_scene
from surfmaps.files import images
from surfmaps.gltf import document
from surfmaps.material import parameters, plan, records
from surfmaps.material.records import METHODS, Material, PointLight, Scene, SceneMesh

#: Every method once, plus parallax methods with shadows and silhouettes switched on.
VARIANTS = {method: {} for method in METHODS}
VARIANTS["pom_full"] = {"method": "pom", "shadows": True, "silhouettes": True}
VARIANTS["iterative_full"] = {"method": "iterative", "shadows": True, "silhouettes": True}
VARIANTS["relief_twin"] = {"method": "relief"}  # same texels as "relief": shares its texture
VARIANTS["relief_tolerance"] = {"method": "relief", "refinement_tolerance_texels": 0.25}
VARIANTS["colour_clamp"] = {"method": "blinn_phong", "base_color_map": True, "edges": "clamp"}


def make_height(path, size=32):
    row, col = np.mgrid[0:size, 0:size].astype(np.float32)
    height = 0.5 + 0.4 * np.sin(2 * np.pi * col / size) * np.cos(2 * np.pi * row / size)
    images.write_image(path, height, bits=16)
    return path


def variant_scene(folder) -> Scene:
    height = make_height(os.path.join(folder, "wave_height.png"))
    colour = os.path.join(folder, "paint.png")
    images.write_image(colour, np.full((8, 8, 3), 0.5, np.float32), bits=8)
    materials = {}
    for name, options in VARIANTS.items():
        options = dict(options)
        method = options.pop("method", name)
        if options.get("base_color_map"):
            options["base_color_map"] = colour
        materials[name] = Material(name=name, method=method, height_map=height, scale=0.04,
                                   min_steps=6, max_steps=20, **options)
    meshes = [SceneMesh(source="sphere" if name == "normal" else "quad", material=name,
                        name=f"{name}_mesh", translation=(0.0, float(i), 0.0))
              for i, name in enumerate(materials)]
    lights = [PointLight(position=(1.0, 2.0, 3.0)), PointLight(position=(-2.0, 0.0, 1.0),
                                                               linear_attenuation=0.1)]
    return Scene(materials=materials, meshes=meshes, lights=lights,
                 path=os.path.join(folder, "variants.toml"))


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("variants"))
    scene = variant_scene(folder)
    out = os.path.join(folder, "out")
    result = bake_scene(scene, out, ("glb", "gltf", "osgt"), validate=False)
    return scene, out, result


def gltf_document(out):
    with open(os.path.join(out, "variants.gltf"), encoding="utf-8") as handle:
        doc = json.load(handle)
    with open(os.path.join(out, "variants.bin"), "rb") as handle:
        blob = handle.read()
    return doc, blob


def accessor_array(doc, blob, index):
    accessor = doc["accessors"][index]
    view = doc["bufferViews"][accessor["bufferView"]]
    dtype = {5126: np.float32, 5123: np.uint16, 5125: np.uint32}[accessor["componentType"]]
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[accessor["type"]]
    start = view["byteOffset"] + accessor.get("byteOffset", 0)
    data = np.frombuffer(blob, dtype, accessor["count"] * width, start)
    return data.reshape(accessor["count"], width) if width > 1 else data


def plans_of(result, target):
    return result.plans[target].plans


def test_outputs_and_shared_texture_written_once(baked):
    scene, out, result = baked
    names = sorted(os.path.basename(p) for p in result.outputs)
    assert names == ["variants.bin", "variants.glb", "variants.gltf", "variants.osgt"]
    files = sorted(os.listdir(os.path.join(out, "textures")))
    # RGBA for all parallax variants (same height, scale, filter, bits) + RGB for "normal"
    # + the max-pyramid atlas that only the maxmip variant reads
    assert files == ["paint_base_color.png", "wave_maxmip.png", "wave_normal.png",
                     "wave_normal_height.png"]
    assert images.read_image(os.path.join(out, "textures", "wave_normal.png")).channels == 3
    packed = images.read_image(os.path.join(out, "textures", "wave_normal_height.png"))
    assert packed.channels == 4 and packed.bits == 16
    assert any("second copy" in what for _, what, _ in result.left_out)


def test_gltf_holds_exactly_what_each_plan_says(baked):
    scene, out, result = baked
    doc, blob = gltf_document(out)
    plans = plans_of(result, "gltf")
    assert doc["extensionsUsed"] == [parameters.EXTENSION]
    assert "extensionsRequired" not in doc
    materials = {m["name"]: m for m in doc["materials"]}
    for mesh in doc["meshes"]:
        material_name = mesh["name"][: -len("_mesh")]
        p, material = plans[material_name], scene.materials[material_name]
        primitive = mesh["primitives"][0]
        entry = doc["materials"][primitive["material"]]
        assert entry is materials[material_name]
        expected = {"POSITION", "NORMAL"} | ({"TEXCOORD_0"} if p.textures else set()) | \
            ({"TANGENT"} if p.needs_tangents else set())
        assert set(primitive["attributes"]) == expected, material_name
        assert ("normalTexture" in entry) == ("u_surface_map" in p.textures)
        # Every define of the plan is recorded, bare flags (#define X) as true.
        assert entry["extras"]["surfmaps"]["defines"] == {
            key: True if value is None else value for key, value in p.defines.items()}
        ext = entry.get("extensions", {}).get(parameters.EXTENSION)
        if material.method not in records.PARALLAX_METHODS:
            assert ext is None and parameters.EXTENSION not in entry["extras"]
            assert "extensions" not in primitive
            continue
        keys = {"method", "heightTexture", "scale"}
        keys |= {"bias"} if "u_bias" in p.uniforms else set()
        keys |= {"iterations"} if material.method == "iterative" else set()
        keys |= {"minSteps", "maxSteps"} if material.method in ("steep", "pom", "relief") else set()
        keys |= {"refinementSteps"} if material.method == "relief" else set()
        keys |= {"refinementToleranceTexels"} if material.refinement_tolerance_texels else set()
        keys |= {"maxPyramid"} if material.method == "maxmip" else set()
        keys |= {"shadows", "silhouettes"} if material.shadows else set()
        assert set(ext) == keys, material_name
        assert ext["heightTexture"] == {"index": entry["normalTexture"]["index"], "texCoord": 0,
                                        "channel": 3}
        assert ext["method"] == material.method and ext["scale"] == pytest.approx(0.04)
        assert entry["extras"][parameters.EXTENSION] == ext
        if material.silhouettes:
            bounds = primitive["extensions"][parameters.EXTENSION]["uvBounds"]
            assert bounds == pytest.approx([0.0, 1.0, 0.0, 1.0])
            assert primitive["extras"][parameters.EXTENSION]["uvBounds"] == bounds
        else:
            assert "extensions" not in primitive


def test_gltf_shared_texture_is_one_texture_and_image(baked):
    _, out, _ = baked
    doc, _ = gltf_document(out)
    assert len(doc["images"]) == 3 and len(doc["textures"]) == 3
    materials = {m["name"]: m for m in doc["materials"]}
    assert materials["relief"]["normalTexture"] == materials["relief_twin"]["normalTexture"]
    assert materials["pom"]["normalTexture"] == materials["steep"]["normalTexture"]
    assert {image["uri"] for image in doc["images"]} == {"textures/wave_normal.png",
                                                          "textures/wave_normal_height.png",
                                                          "textures/paint_base_color.png"}
    colour = materials["colour_clamp"]
    assert "normalTexture" not in colour
    texture = doc["textures"][colour["pbrMetallicRoughness"]["baseColorTexture"]["index"]]
    sampler = doc["samplers"][texture["sampler"]]
    assert sampler["wrapS"] == sampler["wrapT"] == document.CLAMP_TO_EDGE


def test_gltf_vertex_data_follows_the_conventions(baked):
    scene, out, result = baked
    doc, blob = gltf_document(out)
    for view in doc["bufferViews"]:
        assert view["byteOffset"] % 4 == 0
    baked_meshes = {m.name: m.mesh for m in _baked_meshes(result, scene)}
    for mesh in doc["meshes"]:
        attributes = mesh["primitives"][0]["attributes"]
        source = baked_meshes[mesh["name"]]
        position = doc["accessors"][attributes["POSITION"]]
        assert position["min"] == pytest.approx(source.positions.min(axis=0).tolist())
        assert position["max"] == pytest.approx(source.positions.max(axis=0).tolist())
        if "TEXCOORD_0" in attributes:
            uv = accessor_array(doc, blob, attributes["TEXCOORD_0"])
            np.testing.assert_allclose(uv[:, 0], source.uvs[:, 0])
            np.testing.assert_allclose(uv[:, 1], 1.0 - source.uvs[:, 1], atol=1e-7)  # v flip
        normal = accessor_array(doc, blob, attributes["NORMAL"])
        np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1.0, atol=1e-6)
        if "TANGENT" in attributes:
            tangent = accessor_array(doc, blob, attributes["TANGENT"])
            assert set(np.unique(tangent[:, 3])) <= {-1.0, 1.0}
            np.testing.assert_allclose(np.linalg.norm(tangent[:, :3], axis=1), 1.0, atol=1e-6)
            # the validator does not check T ⟂ N (docs/peers.md): we do
            assert np.abs(np.sum(tangent[:, :3] * normal, axis=1)).max() < 1e-3
        indices = accessor_array(doc, blob, mesh["primitives"][0]["indices"])
        np.testing.assert_array_equal(indices, source.faces.reshape(-1))


def _baked_meshes(result, scene):
    # re-run the mesh stage the bake used (deterministic) to compare with what was written
    from surfmaps.bake.scene import prepare_meshes

    return prepare_meshes(scene, result.plans["gltf"], {}, [])


def test_glb_embeds_the_same_document(baked):
    import pygltflib

    _, out, _ = baked
    glb = pygltflib.GLTF2.load(os.path.join(out, "variants.glb"))
    doc, _ = gltf_document(out)
    assert len(glb.meshes) == len(doc["meshes"]) and len(glb.images) == 3
    assert all(image.bufferView is not None and image.mimeType == "image/png"
               for image in glb.images)
    assert glb.buffers[0].uri is None


def osg_summary(out):
    with open(os.path.join(out, "variants.osgt"), encoding="utf-8") as handle:
        return osg.summary(handle.read())


def test_osgt_holds_exactly_what_each_plan_says(baked):
    scene, out, result = baked
    summary = osg_summary(out)
    plans = plans_of(result, "osgt")
    assert len(summary) == len(scene.meshes)
    for name, entry in summary.items():
        material_name = name[: -len("_mesh")]
        p, material = plans[material_name], scene.materials[material_name]
        assert set(entry["uniforms"]) == set(p.baked_uniforms), material_name
        for uniform, data in entry["uniforms"].items():
            glsl = plan.GLSL_TYPES[uniform]
            assert data["type"] == osg.OSG_UNIFORM_TYPES[glsl]
            assert data["count"] == str(len(scene.lights) if glsl.endswith("[]") else 1)
        if "u_scale" in entry["uniforms"]:
            assert entry["uniforms"]["u_scale"]["values"] == ["0.0399999991"]
        if "u_bias" in entry["uniforms"]:
            assert float(entry["uniforms"]["u_bias"]["values"][0]) == pytest.approx(-0.02)
        if "u_uv_bounds" in entry["uniforms"]:
            assert entry["uniforms"]["u_uv_bounds"]["values"] == ["0", "1", "0", "1"]
        attenuation = entry["uniforms"]["u_light_attenuation"]["values"]
        assert attenuation == ["1", "0", "0", "1", "0.100000001", "0"]
        program = entry["program"]
        assert set(program["shaders"]) == {"VERTEX", "FRAGMENT"}
        for define, value in p.defines.items():
            line = f"#define {define}" + ("" if value is None else f" {value}")
            assert line in program["shaders"]["FRAGMENT"], (material_name, line)
        attributes = entry["arrays"].get("VertexAttribArrayList")
        if p.needs_tangents:
            assert program["bindings"] == {"a_tangent": "6"}
            assert attributes[:6] == [None] * 6 and len(attributes) == 7
            assert attributes[6]["kind"] == "osg::Vec4Array"
            w = attributes[6]["values"][3::4]
            assert set(w) <= {"1", "-1"}
            assert entry["textures"][0]["file"] in ("textures/wave_normal.png",
                                                    "textures/wave_normal_height.png")
            assert os.path.isfile(os.path.join(out, entry["textures"][0]["file"]))
        else:
            assert attributes is None and program["bindings"] == {}
            assert 0 not in entry["textures"]
        if material.base_color_map:
            texture = entry["textures"][plan.TEXTURE_UNITS["u_base_color_map"]]
            assert texture["file"] == "textures/paint_base_color.png"
            assert texture["WRAP_S"] == texture["WRAP_T"] == "CLAMP_TO_EDGE"
            assert entry["uniforms"]["u_base_color_map"]["values"] == ["1"]
        else:
            assert plan.TEXTURE_UNITS["u_base_color_map"] not in entry["textures"]
        assert entry["primitives"][0]["mode"] == "TRIANGLES"
        assert entry["primitives"][0]["kind"] == "osg::DrawElementsUInt"


def test_osgt_header_and_shared_objects(baked):
    _, out, _ = baked
    with open(os.path.join(out, "variants.osgt"), encoding="utf-8") as handle:
        text = handle.read()
    assert text.startswith("#Ascii Scene \n#Version 161 \n#Generator surfmaps ")
    assert len(text.split("\n")[2].split()) == 3  # "#Generator NAME VERSION": two tokens
    # the shared RGBA texture is one Texture2D object, referenced by UniqueID elsewhere
    assert text.count('FileName "textures/wave_normal_height.png"') == 1


def test_osgt_is_z_up_with_the_lights_turned_along(baked):
    """OSG's convention is z up: the root is a MatrixTransform taking the y-up scene to z-up,
    (x, y, z) → (x, −z, y) (+90° about x), vertices stay in scene coordinates under it, and the
    light positions (world space in the shader) are written turned the same way."""
    scene, out, _ = baked
    with open(os.path.join(out, "variants.osgt"), encoding="utf-8") as handle:
        text = handle.read()
    assert text.split("{", 1)[0].split()[-1] == "osg::MatrixTransform"
    m = osg.root_matrix(text)
    # row vectors (v' = v·M): +y → +z, +z → −y, +x stays, no translation
    np.testing.assert_array_equal(np.array([0, 1, 0, 1]) @ m, [0, 0, 1, 1])
    np.testing.assert_array_equal(np.array([0, 0, 1, 1]) @ m, [0, -1, 0, 1])
    np.testing.assert_array_equal(np.array([1, 0, 0, 1]) @ m, [1, 0, 0, 1])
    lit = [e for e in osg.summary(text).values() if "u_light_position" in e["uniforms"]]
    assert lit and scene.lights
    for entry in lit:
        written = np.array(entry["uniforms"]["u_light_position"]["values"], float).reshape(-1, 3)
        by_hand = [(x, -z, y) for x, y, z in (light.position for light in scene.lights)]
        np.testing.assert_allclose(written, by_hand, rtol=1e-7)  # float32, 9 digits
    from surfmaps.bake import osg_read

    back = osg_read.load_osgt_asset(os.path.join(out, "variants.osgt"))
    np.testing.assert_allclose([light.position for light in back.lights],
                               [light.position for light in scene.lights], rtol=1e-6, atol=1e-6)


def test_osg_shaders_map_attributes_and_matrices_to_osg_builtins():
    m = Material(name="m", method="pom", height_map="/h.png", shadows=True, silhouettes=True)
    vertex, fragment = osg.osg_shader_sources(plan.needs(m, 2, target="osgt"))
    assert vertex.startswith("#version 330 compatibility\n")
    assert "#define a_position (gl_Vertex.xyz)" in vertex
    assert "in vec3 a_position;" not in vertex and "uniform mat4 u_model;" not in vertex
    assert "in vec4 a_tangent;" in vertex
    assert "uniform vec3 u_camera_position;" not in fragment


@pytest.mark.skipif(shutil.which("glslangValidator") is None,
                    reason="glslangValidator (Debian glslang-tools) is not installed")
def test_osg_shader_variants_compile(baked, tmp_path):
    _, out, result = baked
    for name, p in plans_of(result, "osgt").items():
        vertex, fragment = osg.osg_shader_sources(p)
        (tmp_path / f"{name}.vert").write_text(vertex)
        (tmp_path / f"{name}.frag").write_text(fragment)
        run = subprocess.run(["glslangValidator", str(tmp_path / f"{name}.vert"),
                              str(tmp_path / f"{name}.frag")], capture_output=True, text=True)
        assert run.returncode == 0, (name, run.stdout)


def test_nothing_is_written_when_a_map_is_missing(tmp_path):
    scene = Scene(materials={"m": Material(name="m", method="pom",
                                           height_map=str(tmp_path / "absent.png"))},
                  meshes=[SceneMesh(source="quad", material="m")], path=str(tmp_path / "s.toml"))
    from surfmaps.errors import SurfmapsError

    with pytest.raises(SurfmapsError):
        bake_scene(scene, tmp_path / "out", ("glb", "osgt"), validate=False)
    assert not (tmp_path / "out").exists()


def test_result_as_dict_is_json(baked):
    _, _, result = baked
    data = json.loads(json.dumps(result.as_dict()))
    assert set(data["plans"]) == {"gltf", "osgt"}
    assert {"maps", "tangents", "gltf", "osgt"} <= set(data["seconds"])


def test_failed_validation_exits_4_and_writes_nothing(tmp_path, monkeypatch):
    from surfmaps import validate
    from surfmaps.errors import ValidationFailedError

    class Failed:
        passed = False
        failures = ["colour differs"]

        def as_dict(self):
            return {"passed": False}

    monkeypatch.setattr(validate, "validate_material", lambda *a, **k: Failed())
    monkeypatch.setattr(validate, "check", lambda report: (_ for _ in ()).throw(
        ValidationFailedError("m: colour differs")))
    scene = Scene(materials={"m": Material(name="m", method="phong")},
                  meshes=[SceneMesh(source="quad", material="m")], path=str(tmp_path / "s.toml"))
    with pytest.raises(ValidationFailedError) as info:
        bake_scene(scene, tmp_path / "out", ("glb",), validate=True)
    assert info.value.exit_code == 4
    assert not (tmp_path / "out").exists()
