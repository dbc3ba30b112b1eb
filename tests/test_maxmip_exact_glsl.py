"""The shader's maxmip on llvmpipe against the independent oracle (issue 14): every pixel the
shader flags converged (study mode, ``RenderResult.study_converged``) is within 1e-3 texel of
the exact first hit of the ray it traced (its own float32 entry uv and view, traced in float64
by tests/bilinear_oracle.py), and its flag equals the CPU reference's.

A symmetric camera puts whole pixel rows, columns and diagonals exactly on texel edges and
through cell corners (the constructed rays of tests/test_maxmip_exact.py, as a rasteriser
makes them): straight down, and at azimuths 0° and 45°, on a 0/1 checkerboard (every corner a
peak or a pit) and single-texel spikes.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_maxmip_exact import checker, spikes, terrace

from surfmaps.material import surface as surface_module
from surfmaps.material.records import Material
from surfmaps.mesh import primitives
from surfmaps.render import camera as cameras
from surfmaps.render import context, preview

from bilinear_oracle import first_hit_depth

pytestmark = pytest.mark.skipif(not context.available(),
                                reason="no OpenGL 3.3 context (EGL) on this machine")


def _gpu_against_oracle(height, scale, elevation, azimuth, size=(48, 48)):
    from surfmaps.reference.quad import trace_rays

    material = Material(name="m", method="maxmip", scale=scale)
    surface = surface_module.surface_map_from_height(height, scale)
    gl = preview.render(primitives.flat_quad(), material,
                        camera=cameras.camera_for_view(elevation, azimuth), surface_map=surface,
                        size=size, study=True)
    covered = gl.coverage
    uv = gl.study_entry_uv[covered].astype(np.float64)
    view = gl.study_view[covered].astype(np.float64)
    flag = gl.study_converged[covered]
    rows, cols = height.shape
    # the shader's ray: origin = float32 uv·N − ½, run = −V.xy / V.z · scale · N
    x0 = (uv[:, 0].astype(np.float32) * np.float32(cols) - np.float32(0.5)).astype(np.float64)
    y0 = (uv[:, 1].astype(np.float32) * np.float32(rows) - np.float32(0.5)).astype(np.float64)
    pv = view[:, :2] / np.maximum(view[:, 2:3], 1e-3) * scale
    dx, dy = -pv[:, 0] * cols, -pv[:, 1] * rows
    oracle = first_hit_depth(np.ascontiguousarray(height[::-1], dtype=np.float64), x0, y0, dx, dy)
    depth = gl.image[..., 2][covered].astype(np.float64)
    error = np.abs(depth - oracle) * np.hypot(dx, dy)
    cpu = trace_rays(material, uv, view, surface, gpu_coordinates=True)
    return flag, error, cpu.converged


@pytest.mark.parametrize("name,scale,elevation,azimuth", [
    ("checker", 0.2, 90.0, 0.0), ("checker", 0.2, 30.0, 45.0), ("checker", 0.2, 2.0, 45.0),
    ("checker", 0.2, 1.5, 0.0), ("spikes", 0.5, 2.0, 45.0)])
def test_shader_converged_pixels_are_exact(name, scale, elevation, azimuth):
    height = {"checker": checker, "spikes": spikes}[name](32, 32)
    flag, error, cpu_flag = _gpu_against_oracle(height, scale, elevation, azimuth)
    assert set(np.unique(flag)) <= {0.0, 1.0}
    assert (flag == 1.0).all() and cpu_flag.all()
    # float32 rounding of the walk moves a hit by ~1e-5·Λ texel at most on these maps
    assert error.max() <= 1e-3, (error.max(), int(np.argmax(error)))


def test_shader_flags_rays_that_run_out(monkeypatch):
    """A cap far below the need: the shader writes 0 where the walk ran out, as the CPU does
    on the same inputs, and the flagged-converged pixels stay exact."""
    from surfmaps.material import plan
    from surfmaps.reference import maxmip as reference_maxmip

    monkeypatch.setattr(plan, "MAXMIP_ITERATIONS", 8)
    monkeypatch.setattr(reference_maxmip, "MAXMIP_ITERATIONS", 8)
    flag, error, cpu_flag = _gpu_against_oracle(terrace(32, 32), 0.2, 2.0, 0.0)
    assert (flag == 0.0).any() and (flag == 1.0).any()
    assert ((flag == 1.0) == cpu_flag).mean() >= 0.99
    assert error[flag == 1.0].max() <= 1e-3


def test_validate_fails_a_material_whose_rays_run_out(monkeypatch):
    from surfmaps.material import plan
    from surfmaps.reference import maxmip as reference_maxmip
    from surfmaps.validate import validate_material

    height = terrace(32, 32)
    material = Material(name="t", method="maxmip", scale=0.2)
    surface = surface_module.surface_map_from_height(height, 0.2)
    views = [(2.0, 0.0)]
    report = validate_material(material, surface, views=views, size=(32, 32))
    assert report.views[0].nonconverged_gpu == 0.0
    assert report.views[0].nonconverged_reference == 0.0
    monkeypatch.setattr(plan, "MAXMIP_ITERATIONS", 8)
    monkeypatch.setattr(reference_maxmip, "MAXMIP_ITERATIONS", 8)
    report = validate_material(material, surface, views=views, size=(32, 32))
    assert not report.passed
    assert report.views[0].nonconverged_gpu > 0.01
    assert any("did not converge" in f for f in report.views[0].failures)
