"""Relief mapping's texel stopping tolerance (issue 7, item 5b): ``refinement_tolerance_texels``.

The bisection count per pixel is n = clamp(ceil(log2(B / tol)), 0, refinement_steps) with
B = max(|PV.x|·W, |PV.y|·H) / m, the sideways extent in texels of the linear search's last
segment (surfmaps.reference.parallax.refinement_count). Here: the count on hand-computed
brackets, the CPU reference on a ramp against the closed-form hit, straight-down and horizon
views, the TOML key and its errors, the plan's uniform, the program's declarations, the GLSL
study mode against the reference, the bake round trip and the study grid.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
from dataclasses import replace

import numpy as np
import pytest

from surfmaps.material import plan
from surfmaps.material import surface as surface_module
from surfmaps.material.records import Material, load_material, load_scene
from surfmaps.mesh import primitives
from surfmaps.reference import parallax as ref
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import measure

from conftest import error_of, write


def _relief(tolerance, *, steps=8, refinement=8, scale=0.05, **kw):
    return Material(name="tol", method="relief", scale=scale, min_steps=steps,
                    max_steps=steps, refinement_steps=refinement,
                    refinement_tolerance_texels=tolerance, **kw)


# --- the count --------------------------------------------------------------------------------

@pytest.mark.parametrize("bracket, tolerance, steps, expected", [
    (0.0, 0.1, 8, 0),        # straight down: no sideways extent, no bisection
    (0.1, 0.1, 8, 0),        # already within the tolerance (≤, not <)
    (0.05, 0.1, 8, 0),
    (0.8, 0.1, 8, 3),        # 0.8 / 2³ = 0.1 exactly (same mantissa): 3, not 4
    (0.81, 0.1, 8, 4),
    (2.27, 0.1, 8, 5),       # log2(22.7) = 4.5
    (2.27, 0.5, 8, 3),       # log2(4.54) = 2.2
    (1e6, 0.1, 5, 5),        # capped by refinement_steps
    (1e300, 0.1, 300, 256),  # and by MAX_STEPS_BOUND
    (3.0, 0.1, 0, 0),        # 0 bisections allowed: 0
])
def test_refinement_count_on_hand_computed_brackets(bracket, tolerance, steps, expected):
    count = ref.refinement_count(np.array([bracket]), tolerance, steps)
    assert count.tolist() == [expected]


def test_refinement_count_is_the_closed_form_and_none_keeps_the_fixed_count():
    rng = np.random.default_rng(4)
    bracket = 10.0 ** rng.uniform(-3, 3, 2000)
    tolerance = 0.37
    ratio = np.log2(bracket / tolerance)
    keep = np.abs(ratio - np.round(ratio)) > 1e-9  # off the power-of-two ties
    expected = np.clip(np.ceil(ratio), 0, 6)
    count = ref.refinement_count(bracket, tolerance, 6)
    assert np.array_equal(count[keep], expected[keep])
    # the defining property: n bisections meet the tolerance, n - 1 do not (unless capped)
    assert np.all((bracket * 0.5 ** count <= tolerance) | (count == 6))
    assert np.all((count == 0) | (bracket * 0.5 ** (count - 1) > tolerance))
    assert ref.refinement_count(bracket, None, 6).tolist() == [6] * len(bracket)


def test_bracket_texels_takes_the_larger_axis_of_the_footprint():
    pv = np.array([[0.01, 0.02], [-0.03, 0.0], [0.0, 0.0]])
    out = ref.bracket_texels(pv, np.array([2.0, 4.0, 8.0]), width=64, height=16)
    assert out.tolist() == pytest.approx([max(0.64, 0.32) / 2, 1.92 / 4, 0.0])


# --- the CPU reference on a ramp: h(u) = u exactly (clamped edges, interior rays) -----------

W, H = 64, 4


def _ramp_sampler():
    col = (np.arange(W) + 0.5) / W
    height = np.tile(col, (H, 1))
    texels = np.concatenate([np.full((H, W, 3), 0.5), height[..., None]], axis=2)
    return SurfaceSampler(texels, repeat=False)


def _uphill_view(elevation_deg, n):
    """Toward the eye, so the ray moves toward +u (uphill) as it falls: PV.x = -cot(e)·scale."""
    e = math.radians(elevation_deg)
    return np.tile([-math.cos(e), 0.0, math.sin(e)], (n, 1))


@pytest.mark.parametrize("elevation, steps, tolerance", [
    (10.0, 8, 0.1), (10.0, 8, 0.5), (30.0, 16, 0.05), (2.0, 32, 0.1), (2.0, 8, 1e-4)])
def test_ramp_hit_within_half_the_tolerance_with_the_closed_form_count(elevation, steps,
                                                                       tolerance):
    sampler = _ramp_sampler()
    uv = np.stack([np.linspace(0.05, 0.3, 7), np.full(7, 0.5)], axis=1)
    view = _uphill_view(elevation, len(uv))
    material = _relief(tolerance, steps=steps, refinement=12)
    result = ref.relief(uv, view, sampler, material)
    search = ref.linear_search(uv, view, sampler, material)
    # closed form: the ray at height r is at u0 + a(1 - r), a = cot(e)·scale; h(u) = u
    a = material.scale / math.tan(math.radians(elevation))
    u_hit = (uv[:, 0] + a) / (1.0 + a)
    bracket = a * W / steps                     # |PV.x|·W / m texels (PV.y = 0)
    ratio = math.log2(bracket / tolerance)
    assert abs(ratio - round(ratio)) > 1e-6     # not a tie: the count is unambiguous
    n = min(max(math.ceil(ratio), 0), 12)
    assert bracket * 0.5 ** n <= tolerance or n == 12   # the final bracket meets it
    assert np.all(search.k > 0)
    assert result.fetches.tolist() == (search.fetches + n + 1).tolist()  # + final fetch
    # the midpoint of a bracket holding the root is within half its width of it
    final = bracket * 0.5 ** n
    assert np.abs(result.uv[:, 0] - u_hit).max() * W <= final / 2 + 1e-9
    assert np.array_equal(result.uv[:, 1], uv[:, 1])


def test_ramp_without_tolerance_is_the_fixed_count():
    sampler = _ramp_sampler()
    uv = np.array([[0.2, 0.5]])
    view = _uphill_view(10.0, 1)
    fixed = ref.relief(uv, view, sampler, _relief(None, refinement=5))
    search = ref.linear_search(uv, view, sampler, _relief(None, refinement=5))
    assert fixed.fetches.tolist() == (search.fetches + 5 + 1).tolist()
    # a tolerance whose closed form is 5 gives the same answer, fetch for fetch
    bracket = 0.05 / math.tan(math.radians(10.0)) * W / 8   # 2.27 texels
    same = ref.relief(uv, view, sampler, _relief(bracket / 24, refinement=8))
    assert same.fetches.tolist() == fixed.fetches.tolist()
    assert np.array_equal(same.uv, fixed.uv)


def test_straight_down_needs_no_bisection_and_stays_finite():
    sampler = _ramp_sampler()
    uv = np.stack([np.linspace(0.1, 0.9, 5), np.full(5, 0.5)], axis=1)
    view = np.tile([0.0, 0.0, 1.0], (len(uv), 1))
    result = ref.relief(uv, view, sampler, _relief(0.1))
    search = ref.linear_search(uv, view, sampler, _relief(0.1))
    assert np.all(search.k > 0)
    assert result.fetches.tolist() == (search.fetches + 1).tolist()
    assert np.array_equal(result.uv, uv) and np.isfinite(result.depth).all()


@pytest.mark.parametrize("vz", [1e-7, 0.0, -1e-3])
def test_horizon_views_bisect_the_cap_and_stay_finite(vz):
    sampler = SurfaceSampler(np.concatenate(
        [np.full((8, 8, 3), 0.5), np.random.default_rng(1).random((8, 8, 1))], axis=2))
    uv = np.random.default_rng(2).random((50, 2))
    view = np.tile([math.sqrt(1 - vz * vz), 0.0, vz], (len(uv), 1))
    for tolerance in (0.1, 1e30):
        result = ref.relief(uv, view, sampler, _relief(tolerance, refinement=7))
        assert np.isfinite(result.uv).all() and np.isfinite(result.depth).all()
    search = ref.linear_search(uv, view, sampler, _relief(0.1, refinement=7))
    capped = ref.relief(uv, view, sampler, _relief(0.1, refinement=7))
    assert capped.fetches.tolist() == (search.fetches + np.where(search.k > 0, 7, 0) + 1
                                       ).tolist()


# --- TOML ---------------------------------------------------------------------------------------

def test_toml_reads_the_tolerance_and_defaults_to_none(folder):
    path = write(folder, "r.toml", 'method = "relief"\nheight_map = "h.png"\n'
                                   'refinement_steps = 8\nrefinement_tolerance_texels = 0.25\n')
    material = load_material(path)
    assert (material.refinement_steps, material.refinement_tolerance_texels) == (8, 0.25)
    integer = write(folder, "i.toml", 'method = "relief"\nheight_map = "h.png"\n'
                                      'refinement_tolerance_texels = 1\n')
    assert load_material(integer).refinement_tolerance_texels == 1.0
    plain = write(folder, "p.toml", 'method = "relief"\nheight_map = "h.png"\n')
    assert load_material(plain).refinement_tolerance_texels is None


@pytest.mark.parametrize("value, fragment", [
    ("0", "must be a number in (0, 10000], not 0"),
    ("-0.5", "must be a number in (0, 10000], not -0.5"),
    ('"0.1"', "not '0.1'"), ("inf", "not inf"), ("nan", "not nan"), ("true", "not true"),
    ("1e5", "not 100000.0")])
def test_toml_bad_tolerance_names_file_and_key(folder, value, fragment):
    path = write(folder, "m.toml", f'method = "relief"\nheight_map = "h.png"\n'
                                   f'refinement_tolerance_texels = {value}\n')
    message = error_of(load_material, path)
    assert message.startswith(f"{path}: refinement_tolerance_texels: "), message
    assert fragment in message and "\n" not in message


def test_toml_tolerance_goes_with_relief_only(folder):
    path = write(folder, "m.toml", 'method = "pom"\nheight_map = "h.png"\n'
                                   'refinement_tolerance_texels = 0.1\n')
    assert error_of(load_material, path) == (
        f'{path}: refinement_tolerance_texels: goes with method = "relief" (its binary '
        f"search), not 'pom'")


def test_scene_errors_name_the_material_and_overrides_drop_it(folder):
    scene = write(folder, "scene.toml", """
        [materials.bricks]
        method = "relief"
        height_map = "h.png"
        refinement_tolerance_texels = -1
        [[meshes]]
        source = "quad"
        material = "bricks"
    """)
    message = error_of(load_scene, scene)
    assert message.startswith(f"{scene}: materials.bricks.refinement_tolerance_texels: must be"
                              ), message
    write(folder, "base.toml", 'method = "relief"\nheight_map = "h.png"\n'
                               'refinement_tolerance_texels = 0.2\n')
    scene = write(folder, "scene2.toml", """
        [materials.kept]
        file = "base.toml"
        [materials.other]
        file = "base.toml"
        method = "pom"
        [[meshes]]
        source = "quad"
        material = "kept"
        [[meshes]]
        source = "quad"
        material = "other"
    """)
    loaded = load_scene(scene).materials
    assert loaded["kept"].refinement_tolerance_texels == 0.2
    assert loaded["other"].refinement_tolerance_texels is None


# --- plan and program ---------------------------------------------------------------------------

def test_plan_has_the_uniform_only_for_relief_with_a_tolerance():
    with_tol = plan.needs(_relief(0.1, height_map="h.png"))
    assert "u_refinement_tolerance" in with_tol.uniforms
    assert "REFINEMENT_TOLERANCE" in with_tol.defines
    assert "u_refinement_steps" in with_tol.uniforms  # the upper bound
    assert plan.GLSL_TYPES["u_refinement_tolerance"] == "float"
    assert "u_refinement_tolerance" in with_tol.baked_uniforms
    fixed = plan.needs(_relief(None))
    assert "u_refinement_tolerance" not in fixed.uniforms
    assert "REFINEMENT_TOLERANCE" not in fixed.defines
    assert any(what == "refinement tolerance" for what, _ in fixed.left_out)
    pom = plan.needs(replace(_relief(0.1), method="pom"))
    assert "u_refinement_tolerance" not in pom.uniforms
    assert ("refinement tolerance", "method pom has no binary search") in pom.left_out


@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslang-tools not installed")
def test_tolerance_variants_compile_offline_with_glslang(tmp_path):
    from surfmaps.render import shader_sources

    paths = []
    for index, material in enumerate((_relief(0.1), _relief(0.1, shadows=True,
                                                            silhouettes=True))):
        for study in (False, True):
            sources = shader_sources.sources_for_plan(plan.needs(material, 2), study=study)
            for stage, text in (("vert", sources.vertex), ("frag", sources.fragment)):
                path = tmp_path / f"tol_{index}_{int(study)}.{stage}"
                path.write_text(text)
                paths.append(str(path))
    run = subprocess.run(["glslangValidator", *paths], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:]


def _gl_or_skip():
    from surfmaps.render import context

    if not context.available():
        pytest.skip("no OpenGL 3.3 context (EGL) on this machine")
    return context.get_context()


@pytest.mark.gl
def test_program_declares_exactly_the_plan_uniforms():
    from surfmaps.render import shader_sources

    ctx = _gl_or_skip()
    for material in (_relief(0.1), _relief(None), _relief(0.1, shadows=True, silhouettes=True)):
        p = plan.needs(material, light_count=2)
        names = set(shader_sources.compile_program(ctx, p.defines))
        assert names - set(p.attributes) == set(p.uniforms), material


# --- GLSL study mode against the CPU reference ----------------------------------------------------

@pytest.mark.gl
def test_glsl_study_mode_matches_the_reference_fetch_for_fetch():
    """Fetch counts equal on ≥ 99.9 % of pixels, UV p99 ≤ 1e-3 texel (the study's gates) at
    views down to 5°, and the tolerance saves fetches against the fixed 8 bisections."""
    _gl_or_skip()
    from surfmaps.study import fields, glsl

    configs = (measure.fixed_steps("relief", 32, refinement_steps=8,
                                  refinement_tolerance_texels=0.1),
               measure.fixed_steps("relief", 32, refinement_steps=8,
                                  refinement_tolerance_texels=0.5),
               measure.fixed_steps("relief", 32, refinement_steps=8))
    views = [(90.0, 0.0), (45.0, 30.0), (10.0, 0.0), (10.0, 45.0), (5.0, 0.0)]
    _renderer, rows = glsl.measure(fields.make("smooth", 256), 0.05, configs, views,
                                   size=(64, 64), frames=1)
    by = {(r["label"], r["elevation_deg"], r["azimuth_deg"]): r for r in rows}
    for row in rows:
        assert "error" not in row, row
        assert row["gl_nonfinite"] == 0
        assert row["fetch_equal_rate"] >= 0.999, (row["label"], row["elevation_deg"])
        assert row["uv_diff_texels"]["p99"] <= 1e-3, (row["label"], row["elevation_deg"])
    for view in views:
        fixed = by[("relief-32-r8", *view)]["gl"]["fetches"]["mean"]
        tol01 = by[("relief-32-r8-tol0.1", *view)]["gl"]["fetches"]["mean"]
        tol05 = by[("relief-32-r8-tol0.5", *view)]["gl"]["fetches"]["mean"]
        assert tol05 <= tol01 < fixed, view


@pytest.mark.gl
def test_glsl_uses_the_larger_axis_on_a_non_square_map():
    _gl_or_skip()
    from surfmaps.reference.quad import render_reference
    from surfmaps.render import camera as cameras
    from surfmaps.render import preview

    row, col = np.mgrid[0:32, 0:128].astype(np.float64)
    height = 0.5 + 0.4 * np.sin(2 * np.pi * col / 64) * np.cos(2 * np.pi * row / 16)
    material = _relief(0.2, steps=16, refinement=10, scale=0.08)
    surface = surface_module.surface_map_from_height(height.astype(np.float32), material.scale)
    for elevation, azimuth in ((20.0, 30.0), (8.0, 100.0)):
        camera = cameras.camera_for_view(elevation, azimuth)
        gl = preview.render(primitives.flat_quad(), material, camera=camera, surface_map=surface,
                            size=(64, 64), study=True)
        cpu = render_reference(material, camera=camera, surface_map=surface, size=(64, 64),
                               study=True)
        both = gl.coverage & cpu.covered
        assert (gl.image[..., 3][both] == cpu.image[..., 3][both]).mean() >= 0.995
        diff = np.abs(gl.image[..., :2][both] - cpu.image[..., :2][both]) * (128, 32)
        assert np.percentile(diff.max(axis=1), 99) <= 1e-3


@pytest.mark.gl
def test_glsl_stays_finite_at_extreme_views():
    """The tilted-frame views of tests/test_render_stability.py: V.z from 1 down to 0 and
    below, where the bracket is 0 (straight down) or huge (the horizon)."""
    _gl_or_skip()
    from surfmaps.material.records import Camera, PointLight
    from surfmaps.render import preview

    camera = Camera(position=(0.0, 0.0, 40.0), fov_deg=2.8)
    surface = surface_module.surface_map_from_height(
        np.random.default_rng(3).random((16, 16)).astype(np.float32), 0.1)
    for vz in (1.0, 1e-2, 1e-4, 1e-7, 0.0, -1e-3):
        mesh = primitives.flat_quad()
        sin = math.sqrt(max(0.0, 1.0 - vz * vz))
        mesh.normals = np.tile(np.float32([sin, 0.0, vz]), (4, 1))
        mesh.tangents = np.tile(np.float32([vz, 0.0, -sin, 1.0]), (4, 1))
        for study in (False, True):
            out = preview.render(mesh, _relief(0.1, scale=0.1, shadows=True),
                                 [PointLight(position=(-1.0, 0.5, 2.0))], camera,
                                 surface_map=surface, size=(24, 24), study=study)
            assert np.isfinite(out.image).all(), (vz, study)


# --- bake round trip --------------------------------------------------------------------------

def test_bake_carries_the_tolerance_and_reads_it_back(tmp_path):
    from surfmaps.bake import osg
    from surfmaps.bake.scene import bake_scene
    from surfmaps.files import images
    from surfmaps.material import gltf_read
    from surfmaps.material.records import PointLight, Scene, SceneMesh

    row, col = np.mgrid[0:32, 0:32].astype(np.float32)
    height_path = str(tmp_path / "wave_height.png")
    images.write_image(height_path, 0.5 + 0.4 * np.sin(2 * np.pi * col / 32) *
                   np.cos(2 * np.pi * row / 32), bits=16)
    materials = {"tol": _relief(0.25, height_map=height_path, refinement=6),
                 "fixed": replace(_relief(None, height_map=height_path, refinement=6),
                                  name="fixed")}
    materials["tol"].name = "tol"
    scene = Scene(materials=materials,
                  meshes=[SceneMesh(source="quad", material=name, name=f"{name}_mesh")
                          for name in materials],
                  lights=[PointLight()], path=str(tmp_path / "tolerance.toml"))
    out = tmp_path / "out"
    bake_scene(scene, str(out), ("glb", "gltf", "osgt"), validate=False)

    with open(out / "tolerance.gltf", encoding="utf-8") as handle:
        doc = json.load(handle)
    entries = {m["name"]: m for m in doc["materials"]}
    ext = entries["tol"]["extensions"]["SURFMAPS_parallax"]
    assert ext["refinementToleranceTexels"] == 0.25 and ext["refinementSteps"] == 6
    assert entries["tol"]["extras"]["SURFMAPS_parallax"] == ext
    assert entries["tol"]["extras"]["surfmaps"]["defines"]["REFINEMENT_TOLERANCE"] is True
    assert "refinementToleranceTexels" not in entries["fixed"]["extensions"]["SURFMAPS_parallax"]
    for ending in ("glb", "gltf"):
        read = {a.material.name: a.material
                for a in gltf_read.read_materials(out / f"tolerance.{ending}")}
        assert read["tol"].refinement_tolerance_texels == 0.25
        assert read["tol"].refinement_steps == 6
        assert read["fixed"].refinement_tolerance_texels is None
        assert plan.needs(read["tol"]).defines == plan.needs(materials["tol"]).defines

    with open(out / "tolerance.osgt", encoding="utf-8") as handle:
        summary = osg.summary(handle.read())
    uniform = summary["tol_mesh"]["uniforms"]["u_refinement_tolerance"]
    assert (uniform["type"], uniform["count"], uniform["values"]) == ("FLOAT", "1", ["0.25"])
    assert "u_refinement_tolerance" not in summary["fixed_mesh"]["uniforms"]
    assert "#define REFINEMENT_TOLERANCE" in \
        summary["tol_mesh"]["program"]["shaders"]["FRAGMENT"]
    assert os.path.isfile(out / "textures" / "wave_normal_height.png")


# --- the study grid and the budget chooser -------------------------------------------------------

def test_full_grid_has_tolerance_configurations_and_quick_does_not():

    full = {c.label: c for c in measure.method_grid()}
    for tol in (0.1, 0.5):
        config = full[f"relief-32-r8-tol{tol:g}"]
        material = config.material(0.05)
        assert (material.method, material.refinement_steps, material.min_steps,
                material.max_steps, material.refinement_tolerance_texels) == \
            ("relief", 8, 32, 32, tol)
    assert full["relief-32-r5"].material(0.05).refinement_tolerance_texels is None
    assert not any("tol" in c.label for c in measure.method_grid(quick=True))


def test_auto_keeps_tolerance_candidates_and_bakes_the_measured_tolerance():
    from surfmaps.select import budget
    from surfmaps.study import fields

    base = Material(name="a", method="auto", height_map=None, scale=0.05, error_budget=0.5,
                    budget_elevation_deg=10.0)
    labels = [c.label for c in budget.auto_configs(base, 256)]
    assert "relief-32-r8-tol0.1" in labels and "relief-32-r8-tol0.5" in labels
    tol = measure.fixed_steps("relief", 32, refinement_steps=8, refinement_tolerance_texels=0.1)
    concrete, choice = budget.resolve_material(base, configs=[tol], rays=8, confirm_rays=None,
                                               height=fields.make("smooth", 64))
    assert choice.label == "relief-32-r8-tol0.1"
    assert (concrete.method, concrete.refinement_steps, concrete.refinement_tolerance_texels,
            concrete.min_steps) == ("relief", 8, 0.1, 32)
    assert "u_refinement_tolerance" in plan.needs(concrete).uniforms
