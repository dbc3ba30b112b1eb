"""The GLSL maxmip path in study mode against the CPU reference and the exact ground truth.

Gates (issue 8): fetch counts equal on ≥ 99.9 % of pixels and UV p99 difference ≤ 1e-3 texel
with float heights, measured here at 128² renders of 256² maps (scale 0.05) at every view
down to 1°, the reference tracing from the GPU's own float32 entry uv and view
(surfmaps.study.glsl). Against the closed-form rays instead, the rasteriser's float32 view
alone moves a 1° hit by ~1e-3 texel (its run is ~700 texels): that comparison is kept in the
rows (``closed_form``) and held to the looser, measured bound it meets (≥ 99 %, ≤ 5e-3).
The GPU's own result must be exact at every view (p95 ≤ 0.5 texel against the ground truth,
no tunnelling).
"""

from __future__ import annotations

import numpy as np
import pytest

from surfmaps.material import surface as surface_module
from surfmaps.material.records import Material
from surfmaps.mesh import primitives
from surfmaps.render import camera as cameras
from surfmaps.render import context, preview
from surfmaps.select import measure
from surfmaps.study import fields, glsl

pytestmark = pytest.mark.skipif(not context.available(),
                                reason="no OpenGL 3.3 context (EGL) on this machine")

MAXMIP = measure.MethodConfig("maxmip", "maxmip")
STRICT_VIEWS = [(90.0, 0.0), (45.0, 45.0), (10.0, 0.0), (10.0, 45.0), (5.0, 0.0)]
GRAZING_VIEWS = [(2.0, 45.0), (1.0, 0.0), (1.0, 45.0)]


def study_pair(material, surface, camera, size):
    """The GLSL and CPU-reference study-mode renders of one view, and the pixels both cover."""
    from surfmaps.reference.quad import render_reference

    gl = preview.render(primitives.flat_quad(), material, camera=camera, surface_map=surface,
                        size=size, study=True)
    cpu = render_reference(material, camera=camera, surface_map=surface, size=size, study=True)
    return gl, cpu, gl.coverage & cpu.covered


def assert_gl_matches_cpu(height, views, fetch_rate):
    """maxmip in study mode on ``height`` at ``views``: fetch counts equal on ``fetch_rate`` of
    the covered pixels, UV p99 difference <= 1e-3 texel (map texels, per axis)."""
    material = Material(name="n", method="maxmip", scale=0.1)
    surface = surface_module.surface_map_from_height(height, material.scale)
    texels = height.shape[::-1]
    for elevation, azimuth in views:
        gl, cpu, both = study_pair(material, surface, cameras.camera_for_view(elevation, azimuth),
                                   (64, 64))
        assert (gl.image[..., 3][both] == cpu.image[..., 3][both]).mean() >= fetch_rate
        diff = np.abs(gl.image[..., :2][both] - cpu.image[..., :2][both]) * texels
        assert np.percentile(diff.max(axis=1), 99) <= 1e-3


@pytest.fixture(scope="module", params=["smooth", "walls"])
def rows(request):
    height = fields.make(request.param, 256)
    _renderer, measured = glsl.measure(height, 0.05, (MAXMIP,), STRICT_VIEWS + GRAZING_VIEWS,
                                       size=(128, 128), frames=1)
    return {(r["elevation_deg"], r["azimuth_deg"]): r for r in measured}


def test_study_mode_matches_the_reference(rows):
    for view in STRICT_VIEWS + GRAZING_VIEWS:
        row = rows[view]
        assert "error" not in row, row
        assert row["gl_nonfinite"] == 0
        assert row["fetch_equal_rate"] >= 0.999, view
        assert row["uv_diff_texels"]["p99"] <= 1e-3, view
        assert row["gl"]["uv_error_texels"]["p95"] <= 0.5 and row["gl"]["tunnelling_rate"] == 0


def test_grazing_views_stay_exact_on_the_gpu(rows):
    for view in GRAZING_VIEWS:
        row = rows[view]
        assert row["gl_nonfinite"] == 0
        closed = row["closed_form"]
        assert closed["fetch_equal_rate"] >= 0.99, view
        assert closed["uv_diff_texels"]["p99"] <= 5e-3, view
        assert row["gl"]["uv_error_texels"]["p95"] <= 0.5, view
        assert row["gl"]["tunnelling_rate"] == 0.0, view


def test_iteration_bound_fallback_is_finite_and_matches_the_reference(monkeypatch):
    """A tiny MAXMIP_ITERATIONS: both stop early at the depth they safely reached."""
    from surfmaps.material import plan
    from surfmaps.reference import maxmip as reference_maxmip

    monkeypatch.setattr(plan, "MAXMIP_ITERATIONS", 6)
    monkeypatch.setattr(reference_maxmip, "MAXMIP_ITERATIONS", 6)
    height = fields.make("white", 32)
    material = Material(name="w", method="maxmip", scale=0.2)
    surface = measure.surface_map(height, material.scale)
    camera = cameras.camera_for_view(3.0, 30.0)
    gl, cpu, both = study_pair(material, surface, camera, (48, 48))
    assert np.isfinite(gl.image).all()
    # at most one pyramid texel per iteration (the per-level cache saves some) + the final fetch
    assert gl.image[..., 3][both].max() <= 6 + 1
    assert (gl.image[..., 3][both] == cpu.image[..., 3][both]).mean() >= 0.99
    assert np.percentile(np.abs(gl.image[..., 2][both] - cpu.image[..., 2][both]), 99) <= 1e-4
    # both stopped short: the full bound goes deeper on many pixels, never shallower
    from surfmaps.reference.quad import render_reference

    monkeypatch.setattr(reference_maxmip, "MAXMIP_ITERATIONS", 2048)
    full = render_reference(material, camera=camera, surface_map=surface, size=(48, 48),
                            study=True)
    assert (full.image[..., 2][both] >= cpu.image[..., 2][both] - 1e-12).all()
    assert (full.image[..., 2][both] > cpu.image[..., 2][both] + 1e-6).mean() > 0.5


@pytest.mark.parametrize("shape", [(16, 64), (64, 16)])
def test_non_square_maps(shape):
    """Levels stop halving one axis at 1 (the atlas column then outgrows short maps)."""
    height = np.random.default_rng(2).random(shape).astype(np.float32)
    # a pixel or two of the ~700 at 8° may take the other side of a float tie
    assert_gl_matches_cpu(height, ((60.0, 20.0), (8.0, 120.0)), fetch_rate=0.995)


def test_sizes_that_are_not_powers_of_two():
    height = np.random.default_rng(5).random((24, 40)).astype(np.float32)
    assert_gl_matches_cpu(height, ((50.0, 10.0), (6.0, 70.0)), fetch_rate=0.995)


def test_contact_sheet_of_a_clamped_decal_leaves_maxmip_out(tmp_path):
    """maxmip needs a tiling map: the sheet of a clamp-edged material shows the other methods."""
    from click.testing import CliRunner

    from surfmaps.cli.main import cli
    from surfmaps.files import images
    from surfmaps.material.records import METHODS

    height = tmp_path / "decal_height.png"
    images.write_image(str(height), np.random.default_rng(1).random((16, 16)).astype(np.float32),
                   bits=16)
    toml = tmp_path / "decal.toml"
    toml.write_text('method = "pom"\nheight_map = "decal_height.png"\nedges = "clamp"\n')
    sheet = tmp_path / "sheet.png"
    result = CliRunner().invoke(cli, ["preview", str(toml), "-o", str(sheet), "--size", "32",
                                      "--sheet", "--json"])
    assert result.exit_code == 0, result.output
    assert images.read_image(str(sheet)).pixels.shape[1] == (len(METHODS) - 1) * 36 - 4
    import json

    frames = [f["method"] for f in json.loads(result.stdout)[0]["frames"]]
    assert "maxmip" not in frames and "pom" in frames
