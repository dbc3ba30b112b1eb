"""Whole-asset validation: parts as placed, GPU ray traversal against the CPU reference."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
from click.testing import CliRunner

from surfmaps import validate
from surfmaps.apply import materials as apply
from surfmaps.cli.main import cli
from surfmaps.errors import RenderUnavailableError
from surfmaps.material.records import load_material
from surfmaps.render import asset_preview, preview
from surfmaps.validate import asset as asset_validate

from conftest import KHRONOS, SAMPLES, needs_peer_data

BOX = KHRONOS / "BoxTextured" / "BoxTextured.glb"
LANTERN = KHRONOS / "Lantern" / "Lantern.gltf"
BRICKS = SAMPLES / "scenes" / "materials" / "bricks.toml"

pytestmark = needs_peer_data(BOX, LANTERN)


@pytest.fixture(scope="module")
def bricks_box(tmp_path_factory):
    out = tmp_path_factory.mktemp("box") / "box.glb"
    apply.apply_materials(BOX, {"Texture": load_material(BRICKS)}, out, validate=False)
    return out


def _validate(asset, **options):
    pytest.importorskip("moderngl")
    try:
        return asset_validate.validate_asset(asset, **options)
    except RenderUnavailableError:
        pytest.skip("no OpenGL context here")


def test_pom_on_a_placed_box_traces_as_the_reference(bricks_box):
    asset = asset_preview.load_gltf_asset(bricks_box)
    reports = _validate(asset, size=(96, 96))
    assert len(reports) == len(asset_validate.DEFAULT_VIEWS)
    for report in reports:
        # llvmpipe: float32 interpolation only, so the same inputs give the same walk
        assert report.passed, report.failures
        assert report.pixels > 1000 and report.nonfinite == 0
        assert report.fetch_agreement == 1.0 and report.uv_p99_texels < 1e-3


def test_the_check_fails_when_the_trace_differs(bricks_box):
    """The same GPU picture against a reference with twice the relief depth must fail."""
    asset = asset_preview.load_gltf_asset(bricks_box)
    part = asset.parts[0]
    material = replace(part.material, shadows=False)
    camera = asset_preview.asset_camera(asset, (20.0, 30.0), (64, 64))
    pytest.importorskip("moderngl")
    try:
        gl = preview.render_parts([(part.mesh, material, part.model, part.surface_map,
                                   part.base_color_map)],
                                  camera, asset_preview.default_lights(), size=(64, 64),
                                  mipmaps=False, study=True)
    except RenderUnavailableError:
        pytest.skip("no OpenGL context here")
    deeper = replace(part, material=replace(material, scale=2 * material.scale))
    report = asset_validate.compare_study(0, deeper, (20.0, 30.0), gl,
                                          validate.Tolerances())
    assert not report.passed and report.failures


def test_untraceable_parts_are_left_to_the_per_material_check():
    box = asset_preview.load_gltf_asset(BOX)  # blinn_phong: no ray to trace
    assert not asset_validate.traceable(box.parts[0])
    assert _validate(box, size=(32, 32)) == []
    lantern = asset_preview.load_gltf_asset(LANTERN)  # normal: traced (one fetch, no shift)
    reports = _validate(lantern, size=(48, 48), views=[(20.0, 30.0)])
    assert len(reports) == 3 and all(r.passed for r in reports)


def test_cli_validates_the_whole_model(bricks_box):
    pytest.importorskip("moderngl")
    result = CliRunner().invoke(cli, ["validate", str(bricks_box), "--size", "48", "--json"])
    if result.exit_code == 3:
        pytest.skip("no OpenGL context here")
    assert result.exit_code == 0, result.output
    reports = json.loads(result.stdout)
    parts = [r for r in reports if "part" in r]
    assert len(parts) == len(asset_validate.DEFAULT_VIEWS) and all(r["passed"] for r in parts)
    assert [r["material"] for r in reports if "part" not in r] == ["Texture"]
