"""Differential tests: the GLSL preview against the independent CPU reference, per method, on
analytic height fields and a sample material, at three views (90°, 45°/30°, 10°).

Tolerances (llvmpipe filters float textures in float, so only float32 arithmetic separates
the two; the measured worst cases are several times below each bound):
  colour p99 ≤ 1e-4 (linear units; measured ≤ 2.1e-5);
  uv p99 ≤ 1e-3 texel with float heights (the study's requirement; measured ≤ 5.4e-5 at
      64² on 32² maps, ≤ 5.4e-4 on the 512² sample maps at 10°);
  fetch counts equal on ≥ 99.9 % of pixels (measured 100 %);
  coverage (incl. silhouette discards) differs on ≤ 0.5 % of the pixels (quad-edge ties;
      measured ≤ 0.25 % at 64²).
Other drivers filter with 8-bit bilinear weights; validate.py's looser defaults cover them.
"""

from __future__ import annotations

import numpy as np
import pytest

from surfmaps import validate
from surfmaps.material import surface as surface_module
from surfmaps.material.records import METHODS, PARALLAX_METHODS, Material, PointLight
from surfmaps.mesh import primitives
from surfmaps.render import context, preview

from conftest import SAMPLES, sine_field

pytestmark = pytest.mark.skipif(not context.available(),
                                reason="no OpenGL 3.3 context (EGL) on this machine")

STRICT = validate.Tolerances(color_p99=1e-4, uv_p99_texels=1e-3, fetch_agreement=0.999,
                             coverage_mismatch=5e-3)
SIZE = (64, 64)
VIEWS = ((90.0, 0.0), (45.0, 30.0), (10.0, 0.0))
LIGHTS = [PointLight(position=(-1.5, -1.0, 2.0)),
          PointLight(position=(1.0, 1.5, 0.7), diffuse=(0.4, 0.3, 0.2), linear_attenuation=0.3)]


def _fields():
    smooth, _, _ = sine_field(32, 32, 16, 32)
    y, x = np.mgrid[0:32, 0:32]
    steps = np.where((x // 8) % 2 == 0, 1.0, 0.25)
    noise = np.random.default_rng(7).random((32, 32))
    return {"smooth": smooth, "steps": steps, "noise": noise}


FIELDS = _fields()


def _check(material, height, tolerances=STRICT):
    surface = surface_module.surface_map_from_height(height.astype(np.float32), material.scale)
    report = validate.validate_material(material, surface, lights=LIGHTS, views=VIEWS,
                                        size=SIZE, tolerances=tolerances)
    assert report.passed, report.summary()
    return report


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("field", list(FIELDS))
def test_method_matches_reference(method, field):
    m = Material(name=field, method=method, scale=0.08, min_steps=8, max_steps=24,
                 iterations=3, refinement_steps=5, shininess=16.0)
    report = _check(m, FIELDS[field])
    assert all(view.nonfinite == 0 for view in report.views)


@pytest.mark.parametrize("method", PARALLAX_METHODS)
def test_method_with_shadows_and_silhouettes_matches_reference(method):
    m = Material(name="s", method=method, scale=0.15, shadows=True, shadow_steps=6,
                 silhouettes=True, min_steps=6, max_steps=20)
    _check(m, FIELDS["smooth"])


def test_silhouettes_discard_pixels_at_grazing_views():
    m = Material(name="s", method="pom", scale=0.3, silhouettes=True)
    surface = surface_module.surface_map_from_height(FIELDS["noise"].astype(np.float32), m.scale)
    from surfmaps.render import camera as cameras

    camera = cameras.camera_for_view(10.0)
    with_discard = preview.render(primitives.flat_quad(), m, LIGHTS, camera, surface_map=surface,
                                  size=SIZE)
    m.silhouettes = False
    without = preview.render(primitives.flat_quad(), m, LIGHTS, camera, surface_map=surface,
                             size=SIZE)
    assert with_discard.coverage.sum() < without.coverage.sum()
    assert not (with_discard.coverage & ~without.coverage).any()


SAMPLE_METHODS = {"bricks": ("pom", True), "cobblestones": ("relief", True),
                  "wood_planks": ("steep", False), "rock": ("iterative", False),
                  "bump_chart": ("offset_limited", False)}


@pytest.mark.parametrize("sample", list(SAMPLE_METHODS))
def test_sample_material_matches_reference(sample):
    from surfmaps.files import images

    path = SAMPLES / f"{sample}_height.png"
    if not path.exists():
        pytest.skip(f"{path} not present")
    height, _ = images.read_height(path)
    method, shadows = SAMPLE_METHODS[sample]
    m = Material(name=sample, method=method, scale=0.04, shadows=shadows)
    _check(m, height[::4, ::4])


def test_validation_of_one_material_takes_under_two_seconds():
    m = Material(name="t", method="pom", scale=0.05, shadows=True, silhouettes=True)
    surface = surface_module.surface_map_from_height(FIELDS["smooth"].astype(np.float32), m.scale)
    report = validate.validate_material(m, surface)  # default 128², three views
    assert report.passed and report.elapsed_s < 2.0, report.summary()


@pytest.mark.parametrize("lighting", ["phong", "blinn_phong"])
def test_eight_attenuated_lights_with_either_specular_match_reference(lighting):
    from surfmaps.reference.quad import render_reference
    from surfmaps.render import camera as cameras

    lights = preview.ring_lights(8, elevation_deg=25.0, distance=2.0)
    for i, light in enumerate(lights):
        light.linear_attenuation = 0.1 * i
        light.quadratic_attenuation = 0.05 * (7 - i)
        light.specular = (1.0, 0.5, 0.25)
    m = Material(name="eight", method="pom", scale=0.08, shadows=True, shadow_steps=4,
                 shininess=8.0, specular=(0.6, 0.6, 0.6))
    surface = surface_module.surface_map_from_height(FIELDS["smooth"].astype(np.float32), m.scale)
    camera = cameras.camera_for_view(40.0, 60.0)
    gpu = preview.render(primitives.flat_quad(), m, lights, camera, surface_map=surface, size=SIZE,
                         lighting=lighting)
    ref = render_reference(m, lights, camera, surface_map=surface, size=SIZE, lighting=lighting)
    both = gpu.coverage & ref.covered
    error = np.abs(gpu.image[..., :3] - ref.image[..., :3]).max(axis=2)[both]
    assert np.percentile(error, 99) < STRICT.color_p99
    assert gpu.defines["LIGHT_COUNT"] == 8
    assert ("SPECULAR_PHONG" in gpu.defines) == (lighting == "phong")


def test_clamped_decal_edges_match_reference():
    """edges = "clamp" samples with GL_CLAMP_TO_EDGE on both sides."""
    m = Material(name="decal", method="pom", scale=0.15, edges="clamp", min_steps=8,
                 max_steps=24)
    _check(m, FIELDS["noise"])
    m.edges = "wrap"
    wrapped = surface_module.surface_map_from_height(FIELDS["noise"].astype(np.float32), m.scale)
    from surfmaps.render import camera as cameras

    camera = cameras.camera_for_view(10.0)
    a = preview.render(primitives.flat_quad(), m, LIGHTS, camera, surface_map=wrapped, size=SIZE)
    m.edges = "clamp"
    b = preview.render(primitives.flat_quad(), m, LIGHTS, camera, surface_map=wrapped, size=SIZE)
    assert np.abs(a.image - b.image).max() > 0.01  # the wrap mode really changed
