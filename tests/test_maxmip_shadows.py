"""maxmip's shadows: the light ray traced through the max pyramid (issue 8 item 2).

The CPU walk (surfmaps.reference.maxmip.shadow_traverse) against the exact visibility of
surfmaps.select.ground_truth, the disc light against ground_truth.soft_shadow, the thin wall the
thesis' stepped shadow misses, the GLSL walk against the CPU one in study mode (fetch counts,
from the GPU's own float32 inputs) and in colour, and the material / plan / bake wiring.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import replace

import numpy as np
import pytest

from surfmaps.files import images
from surfmaps.material import plan
from surfmaps.material import surface as surface_module
from surfmaps.material.records import Material, PointLight, Scene, SceneMesh, load_material
from surfmaps.mesh import primitives
from surfmaps.reference import _common, _maxmip_walk, parallax
from surfmaps.reference import maxmip as mm
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import ground_truth as gt
from surfmaps.select import measure
from surfmaps.study import fields

from conftest import error_of, write

SIZE = 128
SCALE = 0.05
#: Light elevations (degrees): grazing 1–5°, the study's 30°, steep and straight up.
ELEVATIONS = (1.0, 2.0, 3.0, 5.0, 10.0, 30.0, 60.0, 90.0)


def _maxmip(**extra) -> Material:
    return Material(name="m", method="maxmip", scale=SCALE, **extra)


@pytest.fixture(scope="module", params=["smooth", "walls", "white"])
def field(request):
    """(name, height, sampler, surface points (uv, h) = exact view hits at 45°)."""
    height = fields.make(request.param, SIZE)
    sampler = SurfaceSampler(measure.surface_map(height, SCALE))
    hit = gt.first_hit(height, measure.entry_grid(40, 40), measure.view_vector(45.0, 20.0),
                       SCALE)
    return request.param, height, sampler, hit.uv, hit.height


def _start_ambiguous(height, uv, h0, light, scale, ours, truth) -> bool:
    """The documented tolerance: the answer hangs on how the start (a point on the surface) is
    typed — the light within ~10° of the local tangent plane (|f'(0±)| ≤ 0.2, f = h − ray per
    unit height risen), or the start within CORNER_TEXELS of a cell edge (the corner rule's
    sliver), or the light under the local tangent plane (f'(0+) > 0: blocked at once by
    definition) where the truth calls it visible because float64 put f(0) a hair above 0, so
    its walk saw no entering crossing."""
    step, _ok = gt.light_step(light[None], scale)
    texel = uv * np.array(height.shape[::-1]) - 0.5
    if (np.abs(texel - np.round(texel)) <= _maxmip_walk.CORNER_TEXELS).any():
        return True
    eps = 1e-7
    f0 = gt.sample(height, uv) - h0
    slopes = [(gt.sample(height, uv + step[0] * t) - (h0 + t) - f0) / t for t in (eps, -eps)]
    if min(abs(x) for x in slopes) <= 0.2:
        return True
    return bool(truth == 1 and ours == 0 and slopes[0] > 0 and abs(f0) <= 1e-12)


@pytest.mark.parametrize("elevation", ELEVATIONS)
def test_rising_walk_equals_exact_hard_visibility(field, elevation):
    name, height, sampler, uv, h0 = field
    light = measure.view_vector(elevation, 135.0)
    light /= np.linalg.norm(light)
    truth = gt.hard_shadow(height, uv, h0, light, SCALE)
    visible, fetches = mm.hard_shadow(uv, h0, np.tile(light, (len(uv), 1)), sampler,
                                      _maxmip())
    wrong = np.nonzero(visible != truth)[0]
    # ≤ 0.2 % of the rays, every one of them grazing its start (measured: ≤ 3 of 2,304 rays
    # per view on white noise, ≤ 1 on smooth, 0 on walls)
    assert len(wrong) <= 0.002 * len(uv), (name, elevation, len(wrong))
    for k in wrong:
        assert _start_ambiguous(height, uv[k], h0[k], light, SCALE, visible[k], truth[k]), \
            (name, elevation, k)
    assert np.isfinite(visible).all() and (fetches >= 0).all()
    if elevation == 90.0:
        assert (visible == 1).all() and (fetches == 1).all()  # straight up: one texel


def test_disc_directions_are_the_ground_truths():
    lights = np.array([[0.3, -0.2, 0.9], [0.95, 0.1, 0.3], [0.0, 0.0, 1.0], [0.0, -1.0, 1e-3]])
    ours = mm.disc_directions(lights, 5.0, 16)
    for n, light in enumerate(lights):
        np.testing.assert_allclose(ours[:, n], gt.disc_directions(light, 5.0, 16), atol=1e-12)


def test_disc_factor_equals_ground_truth_soft_shadow(field):
    name, height, sampler, uv, h0 = field
    light = measure.view_vector(30.0, 135.0)
    light /= np.linalg.norm(light)
    material = _maxmip(shadows=True, shadow_steps=8, shadow_radius_deg=5.0)
    fetches = np.zeros(len(uv), dtype=np.int64)
    factor = mm.soft_shadow(uv, h0, np.tile(light, (len(uv), 1)), sampler, material, fetches)
    truth = gt.soft_shadow(height, uv, h0, light, SCALE, radius_deg=5.0, samples=8)
    # the hard walk's start tolerance, per direction: measured 0 on smooth and walls, 7e-4 on
    # white noise (9 of 12,800 direction rays)
    assert np.abs(factor - truth).mean() <= 1e-3, name
    assert ((factor >= 0) & (factor <= 1)).all()
    assert fetches.min() >= 8  # at least one texel per direction


def test_light_at_or_below_the_plane_is_blocked_without_fetches():
    height = fields.make("smooth", 32)
    sampler = SurfaceSampler(measure.surface_map(height, SCALE))
    uv = np.array([[0.3, 0.6], [0.7, 0.2]])
    h0 = sampler.sample(uv)[:, 3]
    for lz in (0.0, -0.2, -1.0):
        light = np.tile([math.sqrt(1 - lz * lz), 0.0, lz], (2, 1))
        visible, fetches = mm.hard_shadow(uv, h0, light, sampler, _maxmip())
        assert (visible == 0).all() and (fetches == 0).all()
    # a disc light wholly under the plane: 0; half under at 0° elevation: the upper half only
    material = _maxmip(shadows=True, shadow_steps=16, shadow_radius_deg=5.0)
    down = np.tile([0.9, 0.0, -0.43588989], (2, 1))
    assert (mm.soft_shadow(uv, h0, down, sampler, material) == 0).all()


def _wall(size=SIZE, column=70):
    """Flat ground 0 with a one-texel wall of height 1 at ``column`` (row 0 = top)."""
    height = np.zeros((size, size))
    height[:, column] = 1.0
    return height


def test_thin_wall_the_stepped_shadow_misses_blocks_the_pyramid_walk():
    height = _wall()
    sampler = SurfaceSampler(measure.surface_map(height, SCALE))
    # points 37 texels left of the wall, light toward +u at 6°: the light ray crosses the wall
    # at height ~0.6; the thesis' 8 samples over its ~61-texel run land 7.6 texels apart and
    # read only the ground on either side of the wall (bilinear footprint 2 texels wide)
    uv = np.array([[(33.0 + 0.5) / SIZE, 0.5], [(33.3 + 0.5) / SIZE, 0.25]])
    h0 = np.zeros(2)
    e = math.radians(6.0)
    light = np.tile([math.cos(e), 0.0, math.sin(e)], (2, 1))
    stepped = parallax.soft_shadow(uv, h0, light, sampler,
                                   Material(name="p", method="pom", scale=SCALE, shadows=True,
                                            shadow_steps=8))
    truth = gt.hard_shadow(height, uv, h0, light[0], SCALE)
    visible, _fetches = mm.hard_shadow(uv, h0, light, sampler, _maxmip())
    assert (truth == 0).all()
    assert (stepped == 1).all()  # the stepped shadow sees straight through the wall
    assert (visible == 0).all()


def test_loop_bound_falls_back_to_blocked():
    height = fields.make("white", 64)
    sampler = SurfaceSampler(measure.surface_map(height, 0.2))
    uv = measure.entry_grid(16, 16)
    h0 = sampler.sample(uv)[:, 3]
    light = measure.view_vector(1.0, 45.0)
    p = mm.pyramid_for(sampler)
    step = light[:2] / light[2] * 0.2
    x0, y0 = uv[:, 0] * 64 - 0.5, uv[:, 1] * 64 - 0.5
    n = len(uv)
    full = mm.shadow_traverse(p, x0, y0, h0, np.full(n, step[0] * 64), np.full(n, step[1] * 64))
    short = mm.shadow_traverse(p, x0, y0, h0, np.full(n, step[0] * 64),
                               np.full(n, step[1] * 64), max_iterations=6)
    assert full.resolved.all()
    cut = ~short.resolved
    assert cut.any()
    assert not short.visible[cut].any()  # unresolved: blocked
    # rays that finished within the bound gave the full walk's answer
    assert (short.visible[~cut] == full.visible[~cut]).all()


# -- material, plan, bake --------------------------------------------------------------------

def test_toml_field_and_errors(folder):
    path = write(folder, "m.toml", 'method = "maxmip"\nheight_map = "h.png"\nshadows = true\n'
                                   'shadow_radius_deg = 2.5\n')
    assert load_material(path).shadow_radius_deg == 2.5
    path = write(folder, "d.toml", 'method = "maxmip"\nheight_map = "h.png"\nshadows = true\n')
    assert load_material(path).shadow_radius_deg == 5.0
    for body, fragment in [
            ('method = "pom"\nheight_map = "h.png"\nshadows = true\nshadow_radius_deg = 3\n',
             'goes with method = "maxmip" and shadows = true'),
            ('method = "maxmip"\nheight_map = "h.png"\nshadow_radius_deg = 3\n',
             "shadows = false"),
            ('method = "maxmip"\nheight_map = "h.png"\nshadows = true\nshadow_radius_deg = 90\n',
             "must be a number in (0, 90), not 90"),
            ('method = "maxmip"\nheight_map = "h.png"\nshadows = true\nshadow_radius_deg = 0\n',
             "must be a number in (0, 90), not 0"),
            ('method = "maxmip"\nheight_map = "h.png"\nshadows = true\n'
             'shadow_radius_deg = "5"\n', "must be a number in (0, 90), not '5'")]:
        path = write(folder, "e.toml", body)
        message = error_of(load_material, path)
        assert message.startswith(f"{path}: shadow_radius_deg: "), message
        assert fragment in message and "\n" not in message


def test_plan_compiles_only_the_pyramid_shadow_for_maxmip():
    p = plan.needs(_maxmip(shadows=True))
    assert "MAXMIP_SHADOWS" in p.defines and "SOFT_SHADOWS" not in p.defines
    assert {"u_shadow_steps", "u_shadow_radius"} <= set(p.uniforms)
    assert plan.GLSL_TYPES["u_shadow_radius"] == "float"
    off = plan.needs(_maxmip())
    assert "MAXMIP_SHADOWS" not in off.defines and "u_shadow_radius" not in off.uniforms
    pom = plan.needs(Material(name="p", method="pom", shadows=True))
    assert "SOFT_SHADOWS" in pom.defines and "MAXMIP_SHADOWS" not in pom.defines
    assert "u_shadow_radius" not in pom.uniforms


def test_bake_round_trip(tmp_path):
    from surfmaps.bake import osg
    from surfmaps.bake.scene import bake_scene
    from surfmaps.material import gltf_read

    folder = str(tmp_path)
    row, col = np.mgrid[0:32, 0:32].astype(np.float32)
    height = images.write_image(os.path.join(folder, "wave_height.png"),
                            0.5 + 0.4 * np.sin(2 * np.pi * col / 32), bits=16)
    materials = {"mx": Material(name="mx", method="maxmip", height_map=height, scale=0.05,
                                shadows=True, shadow_steps=6, shadow_radius_deg=3.5),
                 "pm": Material(name="pm", method="pom", height_map=height, scale=0.05,
                                shadows=True)}
    meshes = [SceneMesh(source="quad", material=m, name=f"{m}_mesh",
                        translation=(float(i), 0.0, 0.0)) for i, m in enumerate(materials)]
    scene = Scene(materials=materials, meshes=meshes, path=os.path.join(folder, "s.toml"))
    out = os.path.join(folder, "out")
    bake_scene(scene, out, ("gltf", "osgt"), validate=False, previews=False)
    with open(os.path.join(out, "s.gltf"), encoding="utf-8") as handle:
        doc = json.load(handle)
    ext = {m["name"]: m["extensions"]["SURFMAPS_parallax"] for m in doc["materials"]}
    assert ext["mx"]["shadows"] == {"steps": 6, "radiusDeg": 3.5}
    assert ext["pm"]["shadows"] == {"steps": 8}
    read = {a.material.name: a.material for a in gltf_read.read_materials(
        os.path.join(out, "s.gltf"))}
    assert read["mx"].shadows and read["mx"].shadow_steps == 6
    assert read["mx"].shadow_radius_deg == 3.5
    with open(os.path.join(out, "s.osgt"), encoding="utf-8") as handle:
        summary = osg.summary(handle.read())
    uniforms = summary["mx_mesh"]["uniforms"]
    assert float(uniforms["u_shadow_radius"]["values"][0]) == 3.5
    assert "u_shadow_radius" not in summary["pm_mesh"]["uniforms"]
    fragment = "".join(summary["mx_mesh"]["program"]["shaders"]["FRAGMENT"])
    assert "MAXMIP_SHADOWS" in fragment


def test_reference_render_uses_the_pyramid_shadow():
    from surfmaps.material.surface import surface_map_from_height
    from surfmaps.reference.quad import render_reference
    from surfmaps.render import camera as cameras

    height = fields.make("walls", 64)
    surface = surface_map_from_height(height, 0.1)
    material = Material(name="m", method="maxmip", scale=0.1, shadows=True, shadow_steps=4)
    lights = [PointLight(position=(-2.0, -1.0, 0.8))]
    camera = cameras.camera_for_view(45.0, 30.0)
    lit = render_reference(replace(material, shadows=False), lights, camera,
                           surface_map=surface, size=(32, 32), study=True)
    shadowed = render_reference(material, lights, camera, surface_map=surface, size=(32, 32),
                                study=True)
    colour = render_reference(material, lights, camera, surface_map=surface, size=(32, 32))
    plain = render_reference(replace(material, shadows=False), lights, camera,
                             surface_map=surface, size=(32, 32))
    # the shadow walks' texels are counted, and the walls darken part of the picture
    assert (shadowed.fetches >= lit.fetches).all() and shadowed.fetches.mean() > lit.fetches.mean()
    assert (colour.image[..., :3] <= plain.image[..., :3] + 1e-12).all()
    assert (colour.image[..., :3] < plain.image[..., :3] - 1e-3).any()


# -- GLSL ------------------------------------------------------------------------------------

def _gl_available() -> bool:
    from surfmaps.render import context

    return context.available()


gl_only = pytest.mark.skipif(not _gl_available(), reason="no OpenGL 3.3 context (EGL)")
LIGHT = np.array([-2.0, -1.0, 0.8])
GL_VIEWS = [(45.0, 30.0), (10.0, 0.0), (90.0, 0.0)]


@gl_only
@pytest.mark.parametrize("name", ["smooth", "walls"])
def test_glsl_shadow_walk_matches_the_reference_on_the_gpus_inputs(name):
    """Study mode: the GPU's fetch count (view walk + final fetch + every shadow walk) equals
    the CPU reference's traced from the fragment's own float32 entry uv and view (and the
    light from the position that uv gives on the flat quad) on ≥ 99.9 % of pixels."""
    from surfmaps.reference.quad import trace_rays
    from surfmaps.render import camera as cameras
    from surfmaps.render import preview

    height = fields.make(name, SIZE)
    material = Material(name="m", method="maxmip", scale=0.1, shadows=True, shadow_steps=4)
    surface = surface_module.surface_map_from_height(height, material.scale)
    equal, shadowed = [], []
    for elevation, azimuth in GL_VIEWS:
        gl = preview.render(primitives.flat_quad(), material, lights=[PointLight(tuple(LIGHT))],
                            camera=cameras.camera_for_view(elevation, azimuth),
                            surface_map=surface, size=(48, 48), study=True)
        assert np.isfinite(gl.image).all()
        covered = gl.coverage
        uv = gl.study_entry_uv[covered].astype(np.float64)
        view = gl.study_view[covered].astype(np.float64)
        traced = trace_rays(material, uv, view, surface, gpu_coordinates=True)
        position = np.column_stack([2.0 * uv - 1.0, np.zeros(len(uv))])
        light = LIGHT - position
        light /= np.linalg.norm(light, axis=1, keepdims=True)
        normal = _common.decode_normal(traced.surface)
        lit = np.nonzero((light[:, 2] > 0) & (np.sum(normal * light, axis=1) > 0))[0]
        fetches = traced.fetches.copy()
        factor = mm.soft_shadow(traced.uv[lit], traced.surface[lit, 3], light[lit],
                                traced.sampler, material, fetches, lit)
        equal.append(gl.image[covered][:, 3] == fetches)
        shadowed.append(factor < 1)
    equal = np.concatenate(equal)
    assert equal.mean() >= 0.999, equal.mean()
    assert np.concatenate(shadowed).mean() > 0.05  # the light really is shadowed somewhere


@gl_only
def test_glsl_colour_matches_render_reference():
    from surfmaps.reference.quad import render_reference
    from surfmaps.render import camera as cameras
    from surfmaps.render import preview

    height = fields.make("walls", SIZE)
    material = Material(name="m", method="maxmip", scale=0.1, shadows=True, shadow_steps=4,
                        shadow_radius_deg=4.0)
    surface = surface_module.surface_map_from_height(height, material.scale)
    lights = [PointLight(tuple(LIGHT))]
    camera = cameras.camera_for_view(45.0, 30.0)
    gl = preview.render(primitives.flat_quad(), material, lights=lights, camera=camera,
                        surface_map=surface, size=(48, 48))
    cpu = render_reference(material, lights, camera, surface_map=surface, size=(48, 48))
    both = (gl.image[..., 3] > 0.5) & (cpu.image[..., 3] > 0.5)
    diff = np.abs(gl.image[..., :3][both] - cpu.image[..., :3][both]).max(axis=1)
    # docs/shaders.md: llvmpipe is held to colour p99 ≤ 1e-4
    assert np.percentile(diff, 99) <= 1e-4
    assert "MAXMIP_SHADOWS" in gl.defines and "u_shadow_radius" in gl.uniforms
