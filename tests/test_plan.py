"""plan.needs / plan.scene_plan: what each method gets, and what is left out and why."""

from __future__ import annotations

import re

import pytest

from surfmaps.errors import UsageError
from surfmaps.material import plan
from surfmaps.material.records import METHODS, PARALLAX_METHODS, Material, Scene, SceneMesh


def material(method, **kw):
    return Material(name=method, method=method, height_map="/maps/h.png", **kw)


@pytest.mark.parametrize("method", ["phong", "blinn_phong"])
def test_lighting_methods_get_no_tangents_and_no_texture(method):
    p = plan.needs(material(method))
    assert p.attributes == ["a_position", "a_normal", "a_uv"]
    assert p.textures == {}
    assert not p.needs_tangents and not p.needs_height
    assert "u_surface_map" not in p.uniforms
    assert ("SPECULAR_PHONG" if method == "phong" else "SPECULAR_BLINN") in p.defines
    assert any("tangents" in what for what, _ in p.left_out)


def test_normal_mapping_gets_rgb_and_tangents_but_no_height():
    p = plan.needs(material("normal"))
    assert p.textures == {"u_surface_map": "RGB"}
    assert p.needs_tangents and not p.needs_height
    assert not set(p.uniforms) & {"u_scale", "u_bias", "u_min_steps", "u_max_steps"}
    assert "USE_HEIGHT" not in p.defines
    assert ("height channel", "method normal does not read heights") in p.left_out


@pytest.mark.parametrize("method", PARALLAX_METHODS)
def test_parallax_methods_get_normal_and_height(method):
    p = plan.needs(material(method))
    # the max pyramid only for the method that traces it (leave out what it does not need)
    pyramid = {"u_height_pyramid": "RGBA"} if method == "maxmip" else {}
    assert p.textures == {"u_surface_map": "RGBA", **pyramid}
    assert p.needs_tangents and p.needs_height
    assert f"METHOD_{method.upper()}" in p.defines
    for uniform in plan.UNIFORMS_BY_METHOD[method]:
        assert uniform in p.uniforms
    others = set().union(*plan.UNIFORMS_BY_METHOD.values()) - set(plan.UNIFORMS_BY_METHOD[method])
    assert not others & set(p.uniforms)


@pytest.mark.parametrize("method", PARALLAX_METHODS)
def test_shadow_and_silhouette_uniforms_only_when_switched_on(method):
    off = plan.needs(material(method))
    on = plan.needs(material(method, shadows=True, silhouettes=True))
    assert "u_shadow_steps" not in off.uniforms and "u_uv_bounds" not in off.uniforms
    assert not off.needs_uv_bounds
    assert {"u_shadow_steps", "u_uv_bounds"} <= set(on.uniforms) and on.needs_uv_bounds
    # maxmip traces its light rays through the pyramid instead of the stepped shadow
    shadow = "MAXMIP_SHADOWS" if method == "maxmip" else "SOFT_SHADOWS"
    assert {shadow, "SILHOUETTES"} <= set(on.defines)
    assert not {"SOFT_SHADOWS", "MAXMIP_SHADOWS"} - {shadow} & set(on.defines)
    assert ("shadow uniforms", "shadows are off") in off.left_out


@pytest.mark.parametrize("method", ["phong", "normal"])
def test_shadows_and_silhouettes_are_left_out_without_a_height_field(method):
    p = plan.needs(material(method, shadows=True, silhouettes=True))
    assert "SOFT_SHADOWS" not in p.defines and "u_uv_bounds" not in p.uniforms
    reasons = dict(p.left_out)
    assert "no height field" in reasons["soft shadows"]


def test_light_count_is_a_compile_time_constant_and_bounded():
    assert plan.needs(material("pom"), 5).defines["LIGHT_COUNT"] == 5
    for count in (0, 9):
        with pytest.raises(UsageError):
            plan.needs(material("pom"), count)


def test_binormal_only_where_the_target_stores_it_and_the_shader_asks():
    m = material("pom")
    assert not plan.needs(m, target="gltf", binormal=True).needs_binormals
    assert not plan.needs(m, target="osgt").needs_binormals
    osg = plan.needs(m, target="osgt", binormal=True)
    assert osg.attributes[-1] == "a_binormal" and "USE_BINORMAL_ATTRIBUTE" in osg.defines
    assert not plan.needs(material("phong"), target="osgt", binormal=True).needs_binormals
    assert "TANGENT.w" in dict(plan.needs(m, target="gltf").left_out)["binormal array"]
    with pytest.raises(UsageError):
        plan.needs(m, target="fbx")


def test_every_name_has_a_glsl_type_and_frame_uniforms_are_not_baked():
    for method in METHODS:
        p = plan.needs(material(method, shadows=True, silhouettes=True, base_color_map="/c.png"))
        for name in p.attributes + p.uniforms:
            assert name in plan.GLSL_TYPES, name
        assert not set(p.baked_uniforms) & set(plan.UNIFORMS_FRAME)
        assert set(p.baked_uniforms) | set(plan.UNIFORMS_FRAME) >= set(p.uniforms)


def test_glsl_types_match_the_bundled_shader_declarations():
    from surfmaps.render import shader_sources

    declared = {}
    for name in (shader_sources.VERTEX_FILE, shader_sources.FRAGMENT_FILE):
        for kind, glsl_type, var, array in re.findall(
                r"^\s*(uniform|in)\s+(\w+)\s+([ua]_\w+)\s*(\[[^\]]*\])?\s*;",
                shader_sources.load_source(name), re.M):
            declared[var] = glsl_type + ("[]" if array else "")
    for var, glsl_type in declared.items():
        assert plan.GLSL_TYPES[var] == glsl_type, var


def scene_of(*pairs, lights=1):
    from surfmaps.material.records import PointLight

    materials = {}
    for name, m in pairs:
        m.name = name
        materials[name] = m
    return Scene(materials=materials, lights=[PointLight()] * lights,
                 meshes=[SceneMesh(source="quad", material=name) for name, _ in pairs])


def test_shared_textures_are_planned_once():
    a = material("pom", scale=0.05)
    b = material("relief", scale=0.05)       # same height, scale, filter, bits: same texels
    c = material("pom", scale=0.08)          # another scale: another normal map
    d = material("normal", scale=0.05)       # RGB, not RGBA: another texture
    sp = plan.scene_plan(scene_of(("a", a), ("b", b), ("c", c), ("d", d)), "gltf")
    assert len(sp.textures) == 3
    assert sp.material_textures["a"]["u_surface_map"] == sp.material_textures["b"]["u_surface_map"]
    assert any("second copy" in what and why == "identical to the one baked for a"
               for what, why in sp.left_out)


def test_scene_plan_leaves_out_unused_materials_and_tangents_of_plain_meshes():
    scene = scene_of(("wall", material("pom")), ("plaster", material("phong")))
    scene.materials["spare"] = material("steep")
    sp = plan.scene_plan(scene, "osgt")
    assert list(sp.plans) == ["wall", "plaster"]
    assert sp.mesh_tangents == [True, False]
    reasons = dict(sp.left_out)
    assert reasons["material spare"] == "no mesh uses it"
    assert reasons["mesh 1: tangents"] == "material plaster reads no normal map"
    assert sp.light_count == 1 and sp.plans["wall"].defines["LIGHT_COUNT"] == 1
    assert sp.as_dict()["materials"]["wall"]["target"] == "osgt"


def test_existing_normal_map_is_the_source_of_a_normal_material():
    m = material("normal", normal_map="/maps/n.png")
    source = plan.texture_sources(m, plan.needs(m))["u_surface_map"]
    assert source.normal_map == "/maps/n.png" and source.height_map is None
    assert source.stem == "n_normal"


def test_gltf_drops_uvs_no_texture_reads_but_shader_targets_keep_them():
    assert "a_uv" not in plan.needs(material("phong"), target="gltf").attributes
    assert "a_uv" in plan.needs(material("phong"), target="osgt").attributes
    assert "a_uv" in plan.needs(material("phong")).attributes
    assert "a_uv" in plan.needs(material("normal"), target="gltf").attributes
