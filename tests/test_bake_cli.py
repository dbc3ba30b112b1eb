"""`surfmaps bake` through the CLI: outputs, --json, and bad scenes/materials (exit code 1, one
line naming the file and the TOML key path, nothing written)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap

import pytest

from conftest import SAMPLES

HEIGHT = SAMPLES / "bump_chart_height.png"


def surfmaps(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "surfmaps.cli.main", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, timeout=300)


def write(path, text):
    path.write_text(textwrap.dedent(text))
    return path


@pytest.fixture
def folder(tmp_path):
    shutil.copy(HEIGHT, tmp_path / "h.png")
    return tmp_path


def test_bake_one_material_on_a_primitive_as_json(folder):
    material = write(folder / "chart.toml", 'method = "normal"\nheight_map = "h.png"\nbits = 8\n')
    run = surfmaps("bake", material, "--mesh", "cube", "-o", folder / "out", "--format", "glb",
                   "--format", "osgt", "--json", "--no-validate")
    assert run.returncode == 0, run.stderr
    result = json.loads(run.stdout)
    assert sorted(os.path.basename(p) for p in result["outputs"]) == ["chart.glb", "chart.osgt"]
    assert [os.path.basename(p) for p in result["textures"]] == ["h_normal.png"]
    left_out = {(item["format"], item["what"]) for item in result["left_out"]}
    assert ("gltf", "chart: height channel") in left_out
    assert ("osgt", "chart: height channel") in left_out
    assert run.stderr == ""  # --json: nothing human on stderr


@pytest.mark.gl
def test_sample_scene_bakes_in_every_format_and_validates(tmp_path):
    run = surfmaps("bake", SAMPLES / "scenes" / "sample.toml", "-o", tmp_path / "sample",
                   "--format", "all", "--previews", "-v")
    assert run.returncode == 0, run.stderr
    for name in ("sample.glb", "sample.gltf", "sample.bin", "sample.osgt"):
        assert (tmp_path / "sample" / name).is_file()
    assert len(os.listdir(tmp_path / "sample" / "textures")) == 5
    # left-out items are reported once, naming the formats they concern
    assert "left out (gltf, osgt) bump_chart: height channel: method normal does not read " \
           "heights" in run.stderr
    if "validation skipped" not in run.stderr:
        assert "validated bricks: passed" in run.stderr
        previews = os.listdir(tmp_path / "sample" / "previews")
        assert any(name.startswith("bricks_preview_") for name in previews)


BAD_SCENES = {
    "steps": ("""
        [materials.bricks]
        method = "pom"
        height_map = "h.png"
        min_steps = 16
        max_steps = 8
        [[meshes]]
        source = "quad"
        material = "bricks"
        """, "materials.bricks.max_steps: must be ≥ min_steps"),
    "unknown key": ("""
        [materials.bricks]
        method = "pom"
        height_map = "h.png"
        shadow = true
        [[meshes]]
        source = "quad"
        material = "bricks"
        """, "materials.bricks.shadow: unknown key; did you mean 'shadows'?"),
    "wrong type": ("""
        [materials.bricks]
        method = "pom"
        height_map = "h.png"
        [[meshes]]
        source = "quad"
        material = "bricks"
        translation = "up"
        """, "meshes[0].translation: must be 3 numbers in [-1e6, 1e6], not 'up'"),
    "missing map": ("""
        [materials.bricks]
        method = "relief"
        height_map = "nope.png"
        [[meshes]]
        source = "quad"
        material = "bricks"
        """, "materials.bricks.height_map: no such file: nope.png"),
    "light range": ("""
        [materials.bricks]
        method = "phong"
        [[meshes]]
        source = "sphere"
        material = "bricks"
        [[lights]]
        diffuse = [1, -1, 1]
        """, "lights[0].diffuse: must be 3 numbers in [0, 1000], not [1, -1, 1]"),
}


@pytest.mark.parametrize("case", BAD_SCENES)
def test_bad_scene_exits_1_with_one_line_and_writes_nothing(folder, case):
    text, expected = BAD_SCENES[case]
    scene = write(folder / "scene.toml", text)
    out = folder / "out"
    run = surfmaps("bake", scene, "-o", out, "--format", "all", "--no-validate")
    assert run.returncode == 1, run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"surfmaps: {scene}: {expected}"), run.stderr
    assert run.stdout == ""
    assert not out.exists()


def test_bad_material_file_names_the_key(folder):
    material = write(folder / "m.toml", 'method = "pom"\nheight_map = "h.png"\nbits = 10\n')
    run = surfmaps("bake", material, "--mesh", "quad", "-o", folder / "out", "--no-validate")
    assert run.returncode == 1
    assert run.stderr.strip() == f"surfmaps: {material}: bits: must be 8 or 16, not 10"
    assert not (folder / "out").exists()


def test_missing_scene_file_and_missing_mesh_file(folder):
    run = surfmaps("bake", folder / "absent.toml", "-o", folder / "out")
    assert run.returncode == 1 and run.stderr.strip() == \
        f"surfmaps: {folder / 'absent.toml'}: no such file"
    material = write(folder / "m.toml", 'method = "phong"\n')
    run = surfmaps("bake", material, "--mesh", folder / "teapot.obj", "-o", folder / "out")
    assert run.returncode == 1 and "teapot.obj: no such file" in run.stderr
    assert not (folder / "out").exists()


def test_material_without_mesh_is_a_usage_error(folder):
    material = write(folder / "m.toml", 'method = "phong"\n')
    run = surfmaps("bake", material, "-o", folder / "out")
    assert run.returncode == 2 and "needs --mesh" in run.stderr
    assert not (folder / "out").exists()


@pytest.mark.gl
def test_bake_writes_previews_and_validation_report_next_to_the_asset(tmp_path):
    import json as json_module

    pytest.importorskip("moderngl")
    from click.testing import CliRunner

    from surfmaps.cli.main import cli

    scene = SAMPLES / "scenes" / "sample.toml"
    result = CliRunner().invoke(cli, ["bake", str(scene), "-o", str(tmp_path / "out"), "-q"])
    if "validation skipped" in result.stderr:
        pytest.skip("no OpenGL context here")
    assert result.exit_code == 0, result.output
    report = json_module.loads((tmp_path / "out" / "sample_validation.json").read_text())
    assert report and all(entry["passed"] for entry in report.values())
    previews = sorted((tmp_path / "out" / "previews").glob("*.png"))
    assert len(previews) >= len(report)
    # pictures to look at, at the preview's size, not the 128² views validation compares
    from surfmaps.files import images
    from surfmaps.render.preview import PICTURE_SIZE

    assert all(images.read_image(p).pixels.shape[1::-1] == PICTURE_SIZE for p in previews)


def test_default_bake_output_is_one_line_per_material(tmp_path):
    run = surfmaps("bake", SAMPLES / "scenes" / "sample.toml", "-o", tmp_path / "sample",
                   "--no-validate")
    assert run.returncode == 0, run.stderr
    lines = run.stderr.strip().splitlines()
    names = ["bricks", "cobblestones", "wood_planks", "rock", "bump_chart"]
    assert [line.split(":")[0] for line in lines[:-1]] == names
    assert lines[-1].startswith(str(SAMPLES / "scenes" / "sample.toml"))
    bricks = lines[0]
    # the depth written and what the other depth would cost, measured
    assert "bricks_normal_height.png 16-bit" in bricks and "(8-bit: normals p95 " in bricks
    assert "left out" not in " ".join(lines[:-1]).replace("items left out", "")
    verbose = surfmaps("bake", SAMPLES / "scenes" / "sample.toml", "-o", tmp_path / "v",
                       "--no-validate", "-v")
    assert "left out (gltf) bump_chart: height channel" in verbose.stderr
    # -v adds the details to the summary lines; it dropped them (issue 21, item 23)
    detailed = verbose.stderr.splitlines()
    assert [line.split(";")[0] for line in detailed[:len(names)]] == \
        [line.split(";")[0] for line in lines[:len(names)]]
    assert "(listed below)" in verbose.stderr and "-v lists them" not in verbose.stderr
    quiet = surfmaps("bake", SAMPLES / "scenes" / "sample.toml", "-o", tmp_path / "q",
                     "--no-validate", "-q")
    assert quiet.stderr == ""
