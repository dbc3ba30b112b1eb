"""surfmaps.validate and the preview/validate commands: reports, sensitivity (a wrong shader
or reference fails), NaN detection, exit codes 0/2/3/4, material TOML input."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps import validate
from surfmaps.cli.main import cli
from surfmaps.errors import ValidationFailedError
from surfmaps.files import images
from surfmaps.material import surface
from surfmaps.material.records import Material
from surfmaps.render import context

needs_gl = pytest.mark.skipif(not context.available(),
                              reason="no OpenGL 3.3 context (EGL) on this machine")


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args], catch_exceptions=False)


@pytest.fixture
def height_file(tmp_path):
    path = tmp_path / "bump_height.png"
    row, col = np.mgrid[0:32, 0:32]
    height = 0.5 + 0.4 * np.sin(2 * np.pi * col / 32) * np.cos(2 * np.pi * row / 16)
    images.write_image(path, height.astype(np.float32), bits=16)
    return path


def _smooth_surface(scale=0.08):
    row, col = np.mgrid[0:32, 0:32]
    height = (0.5 + 0.4 * np.sin(2 * np.pi * col / 32) * np.cos(2 * np.pi * row / 16))
    return surface.surface_map_from_height(height.astype(np.float32), scale)


def test_compare_view_counts_nan_and_coverage_without_a_gpu():
    ref = np.zeros((4, 4, 4), np.float32)
    ref[1:3, 1:3] = (0.5, 0.5, 0.5, 1.0)
    study = np.zeros((4, 4, 4), np.float32)
    study[..., 3] = -1
    gpu = ref.copy()
    gpu[1, 1, 0] = np.nan
    gpu[0, 0, 3] = 1.0  # one extra covered pixel
    stats = validate.compare_view(gpu, study, ref, study, (8, 8))
    assert stats["nonfinite"] == 1 and not stats["passed"]
    assert stats["coverage_mismatch"] == pytest.approx(1 / 5)
    clean = validate.compare_view(ref, study, ref, study, (8, 8))
    assert clean["passed"] and clean["color_max"] == 0.0


def test_integer_texels_become_floats():
    codes = np.array([[[0, 65535, 32768, 65535]]], dtype=np.uint16)
    assert surface.as_float_map(codes)[0, 0].tolist() == pytest.approx([0, 1, 32768 / 65535, 1])


@needs_gl
def test_report_passes_is_json_ready_and_summarised():
    m = Material(name="smooth", method="relief", scale=0.08, shadows=True)
    report = validate.validate_material(m, _smooth_surface(), size=(48, 48))
    assert report.passed, report.summary()
    assert [v.elevation_deg for v in report.views] == [90.0, 45.0, 10.0]
    data = json.loads(json.dumps(report.as_dict()))
    assert data["passed"] and data["views"][2]["nonfinite"] == 0
    assert data["renderer"] == context.renderer_name()
    assert "PASS" in report.summary()
    assert validate.check(report) is report


@needs_gl
def test_a_wrong_reference_fails_and_check_raises_exit_code_4(monkeypatch):
    """Sensitivity: swapping POM's refinement for steep parallax in the reference (what a
    shader missing its refinement would look like) fails the default tolerances."""
    from surfmaps.reference import methods, parallax

    monkeypatch.setitem(methods.METHOD_FUNCTIONS, "pom", parallax.steep)
    m = Material(name="smooth", method="pom", scale=0.08, min_steps=4, max_steps=8)
    report = validate.validate_material(m, _smooth_surface(), size=(48, 48))
    assert not report.passed
    with pytest.raises(ValidationFailedError) as info:
        validate.check(report)
    assert info.value.exit_code == 4


@needs_gl
def test_a_wrong_scale_in_the_reference_fails(monkeypatch):
    from surfmaps.reference import quad

    real = quad.render_reference

    def skewed(material, *args, **kwargs):
        from dataclasses import replace

        return real(replace(material, scale=material.scale * 1.1), *args, **kwargs)

    monkeypatch.setattr(quad, "render_reference", skewed)
    m = Material(name="smooth", method="parallax", scale=0.08)
    report = validate.validate_material(m, _smooth_surface(), size=(48, 48))
    assert not report.passed and any("uv p99" in f for v in report.views for f in v.failures)


@needs_gl
def test_material_files_are_read_for_validation(height_file):
    m = Material(name="bump", method="iterative", height_map=str(height_file), scale=0.05)
    report = validate.validate_material(m, size=(40, 40))
    assert report.passed, report.summary()


# --- CLI ------------------------------------------------------------------------------------

@needs_gl
def test_validate_command_json_and_exit_codes(height_file, monkeypatch):
    result = run("validate", height_file, "--method", "steep", "--size", "48", "--json")
    assert result.exit_code == 0, result.output
    reports = json.loads(result.stdout)
    assert reports[0]["method"] == "steep" and reports[0]["passed"]

    from surfmaps.reference import methods, parallax

    monkeypatch.setitem(methods.METHOD_FUNCTIONS, "steep", parallax.pom)
    failed = run("validate", height_file, "--method", "steep", "--size", "48")
    assert failed.exit_code == 4
    assert "FAIL" in failed.stdout


@needs_gl
def test_validate_command_reads_a_material_toml(height_file, tmp_path):
    toml = tmp_path / "bump.toml"
    toml.write_text(f'method = "pom"\nheight_map = "{height_file.name}"\nscale = 0.06\n'
                    f'shadows = true\nsilhouettes = true\n')
    result = run("validate", toml, "--size", "48")
    assert result.exit_code == 0, result.output
    assert "bump (pom)" in result.stdout


@needs_gl
def test_preview_command_writes_a_picture_and_a_sheet(height_file, tmp_path):
    out = tmp_path / "p.png"
    result = run("preview", height_file, "-o", out, "--size", "64x48", "--view", "30,15",
                 "--lights", "3", "--json")
    assert result.exit_code == 0, result.output
    picture = images.read_image(out).pixels
    assert picture.shape[:2] == (48, 64) and 0.02 < picture.mean() < 0.98
    entry = json.loads(result.stdout)[0]
    assert entry["frames"][0]["defines"]["LIGHT_COUNT"] == 3

    sheet = tmp_path / "sheet.png"
    result = run("preview", height_file, "-o", sheet, "--size", "32", "--sheet", "-q")
    assert result.exit_code == 0, result.output
    from surfmaps.material.records import METHODS

    assert images.read_image(sheet).pixels.shape[1] == len(METHODS) * 36 - 4


def test_preview_command_rejects_bad_sizes_and_views(height_file, tmp_path):
    assert run("preview", height_file, "-o", tmp_path / "x.png", "--size", "0x5").exit_code == 2
    assert run("preview", height_file, "-o", tmp_path / "x.png", "--view", "95").exit_code == 2


def test_no_opengl_is_exit_code_3(height_file, tmp_path):
    env = dict(os.environ, SURFMAPS_GL_BACKEND="no-such-backend")
    code = "from surfmaps.cli.main import main; main()"
    run_ = subprocess.run([sys.executable, "-c", code, "validate", str(height_file)], env=env,
                          capture_output=True, text=True)
    assert run_.returncode == 3, run_.stderr
    assert run_.stderr.startswith("surfmaps: ")


@needs_gl
def test_previews_of_a_kept_report_are_written(tmp_path):
    m = Material(name="smooth", method="pom", scale=0.08)
    report = validate.validate_material(m, _smooth_surface(), size=(32, 32), keep_images=True)
    paths = validate.write_previews(report, tmp_path)
    assert [os.path.basename(p) for p in paths] == [
        "smooth_preview_90_0.png", "smooth_preview_45_30.png", "smooth_preview_10_0.png"]
    assert images.read_image(paths[0]).pixels.shape[:2] == (32, 32)
    assert "images" not in report.as_dict()


@needs_gl
def test_preview_command_renders_a_scene_in_one_picture(height_file, tmp_path):
    scene = tmp_path / "scene.toml"
    scene.write_text(f'''
[materials.bump]
method = "relief"
height_map = "{height_file.name}"
[materials.plain]
method = "blinn_phong"
[[meshes]]
source = "quad"
material = "bump"
translation = [-1.1, 0.0, 0.0]
[[meshes]]
source = "sphere"
material = "plain"
translation = [1.1, 0.0, 0.0]
[camera]
position = [0.0, 0.0, 5.0]
''')
    out = tmp_path / "scene.png"
    result = run("preview", scene, "-o", out, "--size", "64x32", "--json")
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)[0]["output"] == str(out)
    picture = images.read_image(out).pixels
    assert picture.shape[:2] == (32, 64)
    assert picture[:, :32].max() > 0.1 and picture[:, 32:].max() > 0.1
    result = run("validate", scene, "--size", "40", "--json")
    assert result.exit_code == 0, result.output
    assert [r["material"] for r in json.loads(result.stdout)] == ["bump", "plain"]
