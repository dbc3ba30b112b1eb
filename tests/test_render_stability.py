"""Stability: every normal-mapped method renders finite values everywhere (colour and study
outputs) for extreme views, lights, parameters, maps and tangent frames (docs/conventions.md: no NaN
or Inf may reach the framebuffer).

Views with V.z in {1, 1e-1 ... 1e-7, 0, -1e-3} over the whole picture: the quad faces a distant
narrow-angle camera while its normal/tangent ATTRIBUTES are tilted so that N·V takes the wanted
value (the rasterised area stays full; only the tangent-space view vector changes).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from surfmaps.material import surface as surface_module
from surfmaps.material.records import NORMAL_MAPPED_METHODS, Camera, Material, PointLight
from surfmaps.mesh import primitives
from surfmaps.render import context, preview

pytestmark = pytest.mark.skipif(not context.available(),
                                reason="no OpenGL 3.3 context (EGL) on this machine")

SIZE = (24, 24)
CAMERA = Camera(position=(0.0, 0.0, 40.0), fov_deg=2.8)  # V within ±1.4° of +z
VZ = [1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 0.0, -1e-3]
LIGHT = PointLight(position=(-1.0, 0.5, 2.0))


def _tilted_quad(vz: float):
    """flat_quad with the shading frame rotated about y so N·(0, 0, 1) = vz."""
    mesh = primitives.flat_quad()
    sin = math.sqrt(max(0.0, 1.0 - vz * vz))
    mesh.normals = np.tile(np.float32([sin, 0.0, vz]), (4, 1))
    mesh.tangents = np.tile(np.float32([vz, 0.0, -sin, 1.0]), (4, 1))
    return mesh


def _surface(height):
    return surface_module.surface_map_from_height(np.asarray(height, dtype=np.float32), 0.1)


NOISE = np.random.default_rng(3).random((16, 16))


def _material(method, **kw):
    base = dict(name="x", method=method, scale=0.1, shadows=method != "normal",
                min_steps=8, max_steps=32, iterations=4, refinement_steps=6, shadow_steps=8)
    base.update(kw)
    return Material(**base)


def _assert_finite(mesh, material, lights, surface, camera=CAMERA, label="", drawn=True):
    for study in (False, True):
        out = preview.render(mesh, material, lights, camera, surface_map=surface, size=SIZE,
                             study=study)
        bad = int((~np.isfinite(out.image)).sum())
        assert bad == 0, (label, material.method, study, bad)
        assert out.coverage.any() or not drawn, label


@pytest.mark.parametrize("method", NORMAL_MAPPED_METHODS)
def test_view_vz_sweep_is_finite(method):
    surface = _surface(NOISE)
    for vz in VZ:
        _assert_finite(_tilted_quad(vz), _material(method), [LIGHT], surface, label=f"vz={vz}")


@pytest.mark.parametrize("method", NORMAL_MAPPED_METHODS)
def test_light_at_and_below_the_plane_is_finite(method):
    surface = _surface(NOISE)
    for elevation in (1.0, 0.0, -1.0):
        e = math.radians(elevation)
        lights = [PointLight(position=(3 * math.cos(e), 0.0, 3 * math.sin(e))),
                  PointLight(position=(0.0, 0.0, 0.0))]  # a light exactly on the surface
        _assert_finite(primitives.flat_quad(), _material(method), lights, surface,
                       camera=Camera(position=(0.5, -2.0, 1.0)), label=f"light {elevation}°")


@pytest.mark.parametrize("method", NORMAL_MAPPED_METHODS)
def test_scale_steps_and_constant_maps_are_finite(method):
    grazing = Camera(position=(0.0, -3.0, 0.3))
    for scale in (0.0, 1.0, 10.0):
        for steps in (1, 256):
            m = _material(method, scale=scale, min_steps=steps, max_steps=steps,
                          iterations=steps, refinement_steps=steps if steps < 32 else 32,
                          shadow_steps=steps)
            _assert_finite(primitives.flat_quad(), m, [LIGHT], _surface(NOISE), camera=grazing,
                           label=f"scale={scale} steps={steps}")
    for value in (0.0, 0.5, 1.0):
        _assert_finite(primitives.flat_quad(), _material(method), [LIGHT],
                       _surface(np.full((8, 8), value)), camera=grazing, label=f"h={value}")


@pytest.mark.parametrize("method", NORMAL_MAPPED_METHODS)
def test_degenerate_tangent_frames_are_finite_and_fall_back(method):
    surface = _surface(NOISE)
    cases = {
        "zero tangent": dict(tangents=np.zeros((4, 4), np.float32)),
        "tangent along normal": dict(tangents=np.tile(np.float32([0, 0, 1, 1]), (4, 1))),
        "zero normal": dict(normals=np.zeros((4, 3), np.float32)),
        "w = 0": dict(tangents=np.tile(np.float32([1, 0, 0, 0]), (4, 1))),
    }
    camera = Camera(position=(0.3, -1.5, 1.5))
    for label, fields in cases.items():
        mesh = primitives.flat_quad()
        for name, value in fields.items():
            setattr(mesh, name, value)
        _assert_finite(mesh, _material(method), [LIGHT], surface, camera=camera, label=label)


def test_degenerate_frame_falls_back_to_the_interpolated_normal():
    """With no usable tangent the shading normal is the mesh normal: same picture as phong
    lighting of the plain quad (Blinn-Phong, no map)."""
    mesh = primitives.flat_quad()
    mesh.tangents = np.zeros((4, 4), np.float32)
    surface = _surface(NOISE)
    camera = Camera(position=(0.3, -1.5, 1.5))
    mapped = preview.render(mesh, _material("pom", shadows=False), [LIGHT], camera,
                            surface_map=surface, size=SIZE)
    plain = preview.render(mesh, _material("blinn_phong", shadows=False), [LIGHT], camera,
                           size=SIZE)
    assert np.abs(mapped.image - plain.image).max() < 1e-5


def test_silhouettes_with_extreme_views_are_finite():
    surface = _surface(NOISE)
    for vz in (1e-3, 0.0, -1e-3):
        _assert_finite(_tilted_quad(vz), _material("pom", silhouettes=True, scale=0.01),
                       [LIGHT], surface, label=f"silhouettes vz={vz}", drawn=False)
