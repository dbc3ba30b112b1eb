"""The headless renderer: context, read-back row order, coverage, timing, lighting direction in
both normal-map conventions, the ambient rule, the back-facing guard, and the sample materials."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from surfmaps.maps import normals
from surfmaps.material import surface as surface_module
from surfmaps.material.records import Camera, Material, PointLight
from surfmaps.mesh import primitives
from surfmaps.render import camera as cameras
from surfmaps.render import context, preview

SAMPLES = Path(__file__).resolve().parents[1] / "sample_textures"

pytestmark = pytest.mark.skipif(not context.available(),
                                reason="no OpenGL 3.3 context (EGL) on this machine")


def gaussian_bump(size=64, sigma=8.0):
    y, x = np.mgrid[0:size, 0:size].astype(np.float64)
    return np.exp(-((x - size / 2 + 0.5) ** 2 + (y - size / 2 + 0.5) ** 2)
                  / (2 * sigma ** 2)).astype(np.float32)


def flat_surface(normal=(0.0, 0.0, 1.0), height=1.0, size=8):
    rgb = np.broadcast_to(np.asarray(normal, dtype=np.float32) * 0.5 + 0.5, (size, size, 3))
    return np.concatenate([rgb, np.full((size, size, 1), height, np.float32)], axis=2)


def test_context_reports_gl_renderer():
    name = context.renderer_name()
    assert isinstance(name, str) and name and name != "unknown"


def test_no_context_raises_render_unavailable_with_exit_code_3():
    code = ("import sys\n"
            "from surfmaps.render import context\n"
            "from surfmaps.errors import RenderUnavailableError\n"
            "try:\n    context.get_context()\nexcept RenderUnavailableError as e:\n"
            "    sys.exit(e.exit_code)\nsys.exit(0)\n")
    env = dict(os.environ, SURFMAPS_GL_BACKEND="no-such-backend")
    assert subprocess.run([sys.executable, "-c", code], env=env).returncode == 3


def test_readback_row_0_is_the_top_and_uv_follows_the_screen():
    """Study mode at 90°: u grows to the right, v grows upward (row 0 = top = high v)."""
    m = Material(name="m", method="normal")
    out = preview.render(primitives.flat_quad(), m, camera=cameras.camera_for_view(90.0),
                         surface_map=flat_surface(), size=(32, 32), study=True)
    u, v = out.image[..., 0], out.image[..., 1]
    covered = out.coverage
    assert covered[16, 16] and not covered[0, 0]
    row = 16
    cols = np.nonzero(covered[row])[0]
    assert np.all(np.diff(u[row, cols]) > 0)
    rows = np.nonzero(covered[:, 16])[0]
    assert np.all(np.diff(v[rows, 16]) < 0)
    assert out.image[0, 0, 3] == -1.0  # study background


def test_coverage_alpha_timing_and_names():
    m = Material(name="m", method="phong")
    out = preview.render(primitives.flat_quad(), m, size=(40, 30), frames=2)
    assert out.image.shape == (30, 40, 4) and out.image.dtype == np.float32
    assert set(np.unique(out.image[..., 3])) == {0.0, 1.0}
    assert out.frame_ms > 0 and len(out.frame_times_ms) == 2
    assert "u_surface_map" not in out.uniforms and "a_tangent" not in out.attributes
    assert out.renderer == context.renderer_name()


def _halves(image, mask, axis):
    """Mean brightness of the two halves of ``mask`` along ``axis`` (0: top/bottom,
    1: left/right)."""
    lum = image[..., :3].mean(axis=2)
    index = np.indices(mask.shape)[axis]
    middle = np.median(index[mask])
    return lum[mask & (index < middle)].mean(), lum[mask & (index > middle)].mean()


@pytest.mark.parametrize("convention", ["opengl", "directx"])
def test_bump_is_lit_from_the_light_side_in_both_conventions(convention):
    height = gaussian_bump()
    scale = 0.1
    normal = normals.from_height(height, normals.NormalOptions(scale=scale,
                                                               convention=convention))
    surface = np.concatenate([normal * 0.5 + 0.5, height[..., None]], axis=2)
    m = Material(name="m", method="normal", scale=scale, specular=(0.0, 0.0, 0.0))
    camera = cameras.camera_for_view(90.0)
    size = (64, 64)
    flat = preview.render(primitives.flat_quad(), m, [PointLight(position=(-3.0, 0.0, 1.0))],
                          camera, surface_map=flat_surface(), size=size).image
    for light, axis in (((-3.0, 0.0, 1.0), 1), ((0.0, 3.0, 1.0), 0)):
        out = preview.render(primitives.flat_quad(), m, [PointLight(position=light)], camera,
                             surface_map=surface, size=size, normal_convention=convention)
        # the bump: where the normal map changes the shading noticeably
        reference = preview.render(primitives.flat_quad(), m, [PointLight(position=light)],
                                   camera, surface_map=flat_surface(), size=size).image
        bump = (np.abs(out.image[..., :3] - reference[..., :3]).max(axis=2) > 0.02)
        near, far = _halves(out.image, bump, axis)
        # axis 1: left (toward the light at -x) brighter; axis 0: top (toward +y) brighter
        assert near > far + 0.05, (convention, light, near, far)
    assert flat.shape == out.image.shape


def test_directx_map_renders_like_its_opengl_twin():
    height = gaussian_bump(32, 5.0)
    maps = {c: normals.from_height(height, normals.NormalOptions(scale=0.1, convention=c))
            for c in ("opengl", "directx")}
    m = Material(name="m", method="normal")
    images = [preview.render(primitives.flat_quad(), m, [PointLight(position=(1, 2, 2))],
                             cameras.camera_for_view(60.0, 20.0),
                             surface_map=maps[c] * 0.5 + 0.5, size=(48, 48),
                             normal_convention=c).image for c in maps]
    assert np.abs(images[0] - images[1]).max() < 1e-5


def test_ambient_is_added_once_per_light_sum_and_not_attenuated():
    m = Material(name="m", method="phong", ambient=(0.5, 0.5, 0.5), diffuse=(0, 0, 0),
                 specular=(0, 0, 0))
    lights = [PointLight(position=(0, 0, 3), ambient=(0.2, 0.2, 0.2), quadratic_attenuation=50.0),
              PointLight(position=(0, 0, -3), ambient=(0.1, 0.2, 0.3))]
    out = preview.render(primitives.flat_quad(), m, lights, size=(16, 16))
    pixels = out.image[out.coverage][:, :3]
    assert np.allclose(pixels, [0.15, 0.2, 0.25], atol=1e-6)


def test_back_facing_guard_gives_ambient_only():
    """A normal tilted toward a light just under the polygon's plane gets no diffuse
    (thesis 3.1.2); the same normal with the light above does."""
    tilt = (0.8, 0.0, 0.6)
    m = Material(name="m", method="normal", ambient=(1.0, 1.0, 1.0), specular=(0, 0, 0))
    amb = (0.1, 0.1, 0.1)
    below = PointLight(position=(50.0, 0.0, -0.5), ambient=amb)
    above = PointLight(position=(50.0, 0.0, 0.5), ambient=amb)
    surface = flat_surface(tilt)
    dark = preview.render(primitives.flat_quad(), m, [below], surface_map=surface, size=(16, 16))
    lit = preview.render(primitives.flat_quad(), m, [above], surface_map=surface, size=(16, 16))
    assert np.allclose(dark.image[dark.coverage][:, :3], 0.1, atol=1e-6)
    assert (lit.image[lit.coverage][:, :3] > 0.5).all()


def test_missing_inputs_are_usage_errors():
    from surfmaps.errors import UsageError

    with pytest.raises(UsageError):
        preview.render(primitives.flat_quad(), Material(name="m", method="pom"), size=(8, 8))
    with pytest.raises(UsageError):
        preview.render(primitives.flat_quad(), Material(name="m", method="pom"),
                       surface_map=np.zeros((4, 4, 3)), size=(8, 8))


@pytest.mark.skipif(not list(SAMPLES.glob("*_height.png")), reason="no sample textures")
def test_each_sample_material_renders_a_plausible_picture():
    """Not blank, not saturated, lit where the light is (the half toward it is brighter)."""
    from surfmaps.files import images

    for path in sorted(SAMPLES.glob("*_height.png")):
        height, _ = images.read_height(path)
        height = height[::4, ::4]  # 128² keeps the test fast
        m = Material(name=path.stem, method="pom", scale=0.05, shadows=True)
        surface = surface_module.surface_map_from_height(height, m.scale)
        light = PointLight(position=(-2.0, 0.0, 1.0))
        out = preview.render(primitives.flat_quad(), m, [light], cameras.camera_for_view(60.0),
                             surface_map=surface, size=(64, 64))
        rgb = out.image[out.coverage][:, :3]
        assert np.isfinite(out.image).all()
        assert 0.05 < rgb.mean() < 0.95, path.name
        assert rgb.std() > 0.01, path.name
        assert (rgb >= 1.0).mean() < 0.05, path.name
        left, right = _halves(out.image, out.coverage, 1)
        assert left > right, path.name


def test_contact_sheet_places_methods_side_by_side():
    height = gaussian_bump(32, 5.0)
    m = Material(name="m", method="pom", scale=0.1)
    surface = surface_module.surface_map_from_height(height, m.scale)
    methods = ["phong", "normal", "pom"]
    sheet, results = preview.contact_sheet(primitives.flat_quad(), m, methods,
                                           surface_map=surface, size=(24, 20), gap=2)
    label = 14  # the name strip above each cell (at least 14 rows)
    assert sheet.shape == (20 + label, 3 * 24 + 2 * 2, 4)
    assert np.array_equal(sheet[label:, 26:50], results[1].image)
    assert sheet[:label, 26:50, :3].max() > 0.5  # the method's name is written in its strip
    assert math.isfinite(float(sheet.sum()))


def test_scene_renders_every_mesh_with_its_material(tmp_path):
    from surfmaps.material.records import Scene, SceneMesh

    height = gaussian_bump(32, 5.0)
    scene = Scene(
        materials={"bump": Material(name="bump", method="pom", scale=0.1),
                   "plain": Material(name="plain", method="phong", diffuse=(0.9, 0.1, 0.1))},
        meshes=[SceneMesh(source="quad", material="bump", translation=(-1.2, 0.0, 0.0)),
                SceneMesh(source="cube", material="plain", translation=(1.3, 0.0, 0.0))],
        lights=[PointLight(position=(0.0, 1.0, 4.0))],
        camera=Camera(position=(0.0, 0.0, 6.0)))
    surface = surface_module.surface_map_from_height(height, 0.1)
    out = preview.render_scene(scene, size=(96, 48), surface_maps={"bump": surface})
    assert np.isfinite(out.image).all()
    left, right = out.coverage[:, :48], out.coverage[:, 48:]
    assert left.mean() > 0.1 and right.mean() > 0.1
    red = out.image[..., 0] > 2 * out.image[..., 1] + 0.05
    assert red[:, 48:].sum() > 10 * max(1, red[:, :48].sum())  # the cube is the red one
