"""Study metrics, runner, report writers and CLI on small grids; regression gates."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import ground_truth as gt
from surfmaps.select import measure, metrics
from surfmaps.study import fields, report, runner

QUICK_OPTIONS = runner.quick_options


def tiny_options(**overrides):
    options = replace(QUICK_OPTIONS(), size=32, rays=(8, 16), fields=("smooth", "walls"),
                      samples=(), elevations=(45.0, 5.0), azimuths=(0.0, 45.0),
                      scales=(0.05,), soft_samples=4, filter_size=32)
    return replace(options, **overrides)


# --- metrics ---------------------------------------------------------------------------------

def test_texel_distance_is_the_torus_distance():
    a = np.array([[0.01, 0.5], [0.5, 0.5]])
    b = np.array([[0.99, 0.5], [0.5 + 3 / 16, 0.5 - 4 / 16]])
    np.testing.assert_allclose(metrics.texel_distance(a, b, (16, 16)), [0.32, 5.0], atol=1e-12)


def test_summary_percentiles():
    s = metrics.summary(np.arange(101, dtype=float))
    assert (s["mean"], s["p50"], s["p95"], s["p99"], s["max"]) == (50.0, 50.0, 95.0, 99.0, 100.0)
    assert metrics.summary(np.array([]))["max"] == 0.0


def test_fetch_cost_group_max_is_the_mean_of_8x4_maxima():
    fetches = np.ones((4, 16))
    fetches[0, 0] = 9  # one slow pixel in the left 4x8 group
    cost = metrics.fetch_cost(fetches.ravel(), (4, 16))
    assert cost["max"] == 9 and cost["group_max_mean"] == 5.0
    assert cost["mean"] == pytest.approx((63 + 9) / 64)


def test_tunnelling_is_a_wrong_hit_past_the_first_exit():
    # A wall at column 32 of a 64² map; a result 8 texels past it is a tunnelled hit, one
    # 0.2 texel off the true hit is merely inexact.
    size = 64
    height = np.zeros((size, size))
    height[:, 32] = 1.0
    uv = np.array([[(40 + 0.5) / size, 0.5]] * 2)
    view = measure.view_vector(5.0, 90.0)  # eye on +u: the ray moves toward −u
    truth = gt.first_hit(height, uv, view, 0.05)
    depth = np.array([truth.depth[0] + 0.2 / (np.linalg.norm(truth.step_uv[0]) * size),
                      truth.exit_depth[0] + 8 / (np.linalg.norm(truth.step_uv[0]) * size)])
    result_uv = uv + truth.step_uv * depth[:, None]
    m = metrics.view_metrics(uv, result_uv, depth, truth, height.shape)
    assert m["wrong_hit_rate"] == 0.5 and m["tunnelling_rate"] == 0.5
    assert m["uv_error_texels"]["max"] == pytest.approx(8 + (truth.exit_depth[0] - truth.depth[0])
                                                        * np.linalg.norm(truth.step_uv[0]) * size)
    assert m["nonfinite"] == 0


def test_nonfinite_results_are_counted_not_averaged():
    height = fields.smooth(16)
    uv = np.array([[0.3, 0.3], [0.6, 0.6]])
    truth = gt.first_hit(height, uv, [0, 0, 1.0], 0.05)
    bad = np.array([[np.nan, 0.3], [0.6, 0.6]])
    m = metrics.view_metrics(uv, bad, np.array([0.0, np.inf]), truth, height.shape)
    assert m["nonfinite"] == 2 and m["valid_rays"] == 0


def test_silhouette_confusion():
    truth_uv = np.array([[0.5, 0.5], [1.2, 0.5], [0.5, 0.5], [1.1, 0.5]])
    method_uv = np.array([[0.5, 0.5], [0.9, 0.5], [-0.1, 0.5], [1.3, 0.5]])
    c = metrics.silhouette_confusion(method_uv, truth_uv, np.ones(4, dtype=bool))
    assert c == {"kept": 0.25, "false_keep": 0.25, "false_discard": 0.25, "discarded": 0.25}


def test_shadow_metrics():
    s = metrics.shadow_metrics(np.array([1.0, 0.2, 0.6]), np.array([1.0, 0.0, 0.0]),
                               np.array([1.0, 0.5, 0.5]))
    assert s["hard_mean_abs_error"] == pytest.approx(0.8 / 3)
    assert s["flipped_rate"] == pytest.approx(1 / 3)
    assert s["soft_mean_abs_error"] == pytest.approx(0.4 / 3)


# --- runner ----------------------------------------------------------------------------------

def test_view_vector_matches_the_camera_convention():
    from surfmaps.render.camera import camera_for_view

    for elevation, azimuth in ((30.0, 0.0), (10.0, 45.0)):
        camera = camera_for_view(elevation, azimuth)
        eye = np.asarray(camera.position) / np.linalg.norm(camera.position)
        np.testing.assert_allclose(measure.view_vector(elevation, azimuth), eye, atol=1e-12)


def test_entry_grid_is_row_major_from_the_top():
    uv = measure.entry_grid(2, 3)
    assert uv.shape == (6, 2)
    assert uv[0, 1] > uv[3, 1] and uv[0, 0] < uv[1, 0] < uv[2, 0]


def test_bias_scale_sets_the_bias_relative_to_the_depth():
    config = measure.MethodConfig("parallax", "parallax-top", (("bias_scale", -1.0),))
    assert config.material(0.2).bias == pytest.approx(-0.2)
    assert measure.fixed_steps("pom", 16).material(0.05).max_steps == 16


def test_run_covers_the_grid_with_finite_values():
    options = tiny_options()
    result = runner.run(options)
    assert result["schema"] == runner.SCHEMA
    views = 2 * 2 * 2  # fields x elevations x azimuths
    assert len(result["truth"]) == views
    assert len(result["rows"]) == views * len(options.methods)
    assert sum(r["nonfinite"] for r in result["rows"]) == 0
    assert all(t["valid_rays"] == t["rays"] for t in result["truth"])
    assert all(case["passed"] for case in result["stiff"])
    assert {r["filter"] for r in result["filters"]} == {"central", "sobel3", "scharr", "sobel5"}
    pom = [r for r in result["rows"] if r["label"] == "pom-32"]
    assert all(r["fetches"]["max"] <= 34 for r in pom)
    json.dumps(result, allow_nan=False)


@pytest.mark.slow
def test_run_with_an_executor_gives_the_same_rows():
    from concurrent.futures import ThreadPoolExecutor

    options = tiny_options(fields=("smooth",), elevations=(10.0,), azimuths=(0.0,))
    serial = runner.run(options)
    with ThreadPoolExecutor(2) as pool:
        parallel = runner.run(options, executor=pool)
    strip = lambda rows: [{k: v for k, v in r.items() if k != "cpu_ms"} for r in rows]  # noqa
    assert strip(serial["rows"]) == strip(parallel["rows"])


def test_eight_bit_copy_is_judged_against_the_float_field():
    options = tiny_options(fields=("smooth8",), elevations=(45.0,), azimuths=(0.0,))
    rows = {r["label"]: r for r in runner.run(options)["rows"]}
    # Even the densest method keeps the 8-bit error floor against the float surface.
    assert rows["pom-128"]["depth_error"]["max"] > 1e-4


# --- regression gates (issue 7: POM-32 on the smooth field at >= 10°: p95 <= 0.1 texel) ----

@pytest.mark.parametrize("elevation", [45.0, 10.0])
def test_gate_pom32_smooth_field(elevation):
    size = 256
    height = fields.smooth(size)
    sampler = SurfaceSampler(measure.surface_map(height, 0.05))
    options = replace(runner.StudyOptions(), size=size, rays=(16, 16),
                      methods=(measure.fixed_steps("pom", 32), measure.fixed_steps("pom", 128)),
                      soft_samples=2)
    worst = {}
    for azimuth in (0.0, 45.0):
        _truth, rows = measure.measure_view(height, height, sampler, 0.05, elevation, azimuth,
                                           options)
        for row in rows:
            worst[row["label"]] = max(worst.get(row["label"], 0.0),
                                      row["uv_error_texels"]["p95"])
            # Restated in issue 14 item 4: the regular 16² and 64² grids measured 0 tunnelling
            # here; 40k uniform random rays measure 0.06 % (POM-32) and 0.02 % (POM-128) at
            # 10° (0 at 45°), so a jittered 16² set sees one such ray now and then (1/256 for
            # seed 0 at 10°, 45°). 1 % is 2.5 rays of 256: a regression still fails.
            assert row["nonfinite"] == 0 and row["tunnelling_rate"] <= 0.01
    # Gates from the first full run (docs/study.md): 256², 64² rays, worst azimuth, measured
    # p95 0.0018 at 45° and 0.112 at 10°; this 16² subsample of the rays measures about the
    # same (0.121 at 10°), so the gates leave ~30 % headroom and still catch a regression.
    assert worst["pom-32"] <= {45.0: 0.01, 10.0: 0.15}[elevation]
    assert worst["pom-128"] <= worst["pom-32"]


def test_gate_walls_tunnel_at_grazing_views():
    # The reason issue 8 exists: fixed-step POM steps through 1-texel walls at 10° (at 256²
    # and scale 0.05 a step of POM-32 runs 2.3 texels).
    size = 256
    height = fields.walls(size)
    sampler = SurfaceSampler(measure.surface_map(height, 0.05))
    options = replace(runner.StudyOptions(), size=size, rays=(16, 16),
                      methods=(measure.fixed_steps("pom", 32),), soft_samples=2)
    _truth, rows = measure.measure_view(height, height, sampler, 0.05, 10.0, 45.0, options)
    assert rows[0]["tunnelling_rate"] > 0.2


# --- report and CLI --------------------------------------------------------------------------

def test_report_writes_json_markdown_and_plots(tmp_path):
    result = runner.run(tiny_options(elevations=(10.0, 2.0)))
    paths = report.write(result, tmp_path / "out")
    names = sorted(p.split("/")[-1] for p in paths)
    assert names == ["pareto_smooth_s0.05.png", "pareto_walls_s0.05.png", "report.json",
                     "report.md"]
    loaded = report.load(tmp_path / "out" / "report.json")
    assert loaded["schema"] == runner.SCHEMA and len(loaded["rows"]) == len(result["rows"])
    text = (tmp_path / "out" / "report.md").read_text()
    assert "## smooth, scale 0.05" in text and "| pom-32 |" in text
    assert "## Stiff and extreme cases" in text and "**FAIL**" not in text
    from surfmaps.files import images

    image = images.read_image(tmp_path / "out" / "pareto_smooth_s0.05.png")
    assert image.pixels.shape[2] == 3 and image.pixels.shape[1] == 2 * 360


def test_report_load_rejects_another_schema(tmp_path):
    path = tmp_path / "report.json"
    path.write_text(json.dumps({"schema": "something/0"}))
    with pytest.raises(ValueError, match="schema"):
        report.load(path)


def test_cli_study_writes_only_into_the_named_folder(tmp_path, monkeypatch):
    from surfmaps.cli.main import cli

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(runner, "quick_options", lambda: tiny_options(fields=("smooth",)))
    result = CliRunner().invoke(cli, ["study", "-o", "reports", "--quick", "--json", "-q"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert summary["nonfinite"] == 0 and summary["stiff_failed"] == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["reports"]
    assert (tmp_path / "reports" / "report.md").exists()


def test_disc_light_fraction_matches_geometry_on_a_ramp():
    # On the plane h ≡ ½ every direction above the horizon is visible: the fraction of the
    # spiral's directions with z > 0 is the soft truth.
    flat = fields.constant(16, 0.5)
    light = measure.view_vector(3.0, 0.0)
    directions = gt.disc_directions(light, 6.0, 32)
    expected = float((directions[:, 2] > 0).mean())
    value = gt.soft_shadow(flat, [[0.4, 0.4]], 0.5, light, 0.05, radius_deg=6.0, samples=32)
    assert value[0] == pytest.approx(expected)
    assert 0.5 < expected < 1.0 and math.isfinite(value[0])


# --- error-budgeted choice (method = "auto" selection rule) ----------------------------------

def _row(label, method, elevation, p95, cost, azimuth=0.0):
    return {"field": "f", "scale": 0.05, "label": label, "method": method, "params": {},
            "elevation_deg": elevation, "azimuth_deg": azimuth,
            "uv_error_texels": {"p95": p95}, "fetches": {"mean": cost, "group_max_mean": cost}}


def test_budget_picks_the_cheapest_configuration_meeting_it_at_and_above_the_elevation():
    from surfmaps.select import budget

    rows = [_row("cheap", "pom", 10.0, 0.2, 5), _row("cheap", "pom", 45.0, 0.9, 5),  # fails above
            _row("mid", "pom", 10.0, 0.4, 9), _row("mid", "pom", 45.0, 0.1, 9),
            _row("mid", "pom", 10.0, 0.45, 9, azimuth=45.0),
            _row("dear", "relief", 10.0, 0.01, 30), _row("dear", "relief", 45.0, 0.01, 30)]
    choice = budget.cheapest(rows, field_name="f", scale=0.05, budget_texels=0.5,
                             elevation_deg=10.0)
    assert choice.label == "mid" and choice.error_texels == 0.45 and choice.fetches == 9
    assert [x["label"] for x in choice.left_out] == ["cheap", "dear"]
    assert "> budget" in choice.left_out[0]["reason"]
    none = budget.cheapest(rows, field_name="f", scale=0.05, budget_texels=0.001,
                           elevation_deg=10.0)
    assert none.label is None and len(none.left_out) == 3
    with pytest.raises(ValueError):
        budget.cheapest(rows, field_name="f", scale=0.05, budget_texels=1, elevation_deg=2.0)


# --- normal-map filters ----------------------------------------------------------------------

def test_filter_study_matches_the_central_difference_closed_form():
    # Central differences of sin(ωx) at texel centres give cos(ωx)·sin(ω)/ω: the slope shrinks
    # by sin(ω)/ω, so the measured angle must equal the angle between the two normals.
    from surfmaps.study import filters

    size, period, scale = 64, 8.0, 0.05
    rows = filters.measure(size=size, scale=scale, periods=(period,), filters=("central",),
                           repeats=1)
    _height, slopes = filters.sine_field(size, period)
    w = 2 * np.pi / period
    truth = filters.exact_normal(slopes, scale)
    shrunk = filters.exact_normal(slopes * math.sin(w) / w, scale)
    expected = np.degrees(np.arccos(np.clip((truth * shrunk).sum(-1), -1, 1)))
    assert rows[0]["angle_deg"]["max"] == pytest.approx(expected.max(), abs=2e-3)  # float32 map
    assert rows[0]["mp_per_s"] > 0


def test_filter_errors_grow_as_the_period_shrinks():
    from surfmaps.study import filters

    rows = filters.measure(size=64, periods=(32.0, 4.0), repeats=1)
    by = {(r["filter"], r["period_texels"]): r["angle_deg"]["mean"] for r in rows}
    for name in ("central", "sobel3", "scharr", "sobel5"):
        assert by[(name, 4.0)] > by[(name, 32.0)]


# --- GLSL study mode -------------------------------------------------------------------------

@pytest.mark.gl
def test_glsl_study_mode_matches_the_reference_on_a_smooth_field():
    from surfmaps.render.context import available

    if not available():
        pytest.skip("no OpenGL 3.3 context")
    from surfmaps.study import glsl

    configs = (measure.fixed_steps("pom", 16), measure.MethodConfig("parallax", "parallax"))
    renderer, rows = glsl.measure(fields.smooth(64), 0.05, configs, [(45.0, 0.0), (10.0, 45.0)],
                                  size=(48, 48), frames=1)
    assert renderer
    for row in rows:
        assert "error" not in row, row
        assert row["pixels"] > 100 and row["gl_nonfinite"] == 0
        # Issue 7's gates on a well-conditioned case: equal fetches, ≤ 1e-3 texel apart.
        assert row["fetch_equal_rate"] >= 0.999
        assert row["uv_diff_texels"]["p99"] <= 1e-3
        assert row["frame_ms"] > 0


@pytest.fixture(scope="module")
def walls_gate_rows():
    """GLSL study rows on the 1-texel walls (256², scale 0.05, 128² renders) where the
    closed-form comparison missed the gates before the reference traced from the GPU's own
    inputs: straight down (ties of a sample with a ray height) and 1° (float32 inputs)."""
    from surfmaps.render.context import available

    if not available():
        pytest.skip("no OpenGL 3.3 context")
    from surfmaps.study import glsl

    configs = (measure.fixed_steps("pom", 32), measure.fixed_steps("relief", 32,
                                                                 refinement_steps=5),
               measure.MethodConfig("maxmip", "maxmip"),
               measure.MethodConfig("iterative", "iterative-8", (("iterations", 8),)))
    pooled = {}
    _renderer, rows = glsl.measure(fields.make("walls", 256), 0.05, configs,
                                   [(90.0, 45.0), (1.0, 0.0)], size=(128, 128), frames=1,
                                   pooled=pooled)
    return {(r["label"], r["elevation_deg"]): r for r in rows}, pooled


def test_glsl_gate_compares_the_traversals_on_the_same_inputs(walls_gate_rows):
    from surfmaps.study import glsl

    rows, pooled = walls_gate_rows
    straight = rows[("pom-32", 90.0)]
    # Same inputs: within both gates (measured 100 % and ~1e-5 texel); the closed-form
    # reference, fed the exact rays rather than the rasteriser's float32 ones, matched only
    # 99.65 % of the fetch counts here (a sample on the wall's slope a float32 coordinate
    # step away from a ray height).
    assert straight["fetch_equal_rate"] >= 0.999 and straight["uv_diff_texels"]["p99"] <= 1e-3
    assert straight["closed_form"]["fetch_equal_rate"] <= straight["fetch_equal_rate"]
    assert straight["closed_form"]["input_uv_diff_texels"]["max"] > 0  # float32 inputs
    for label in ("relief-32-r5", "maxmip"):
        for elevation in (90.0, 1.0):
            assert glsl.row_meets_gate(rows[(label, elevation)]), (label, elevation)
        assert pooled[label]["meets_gate"]
    # At 1° the closed-form comparison is many texels apart on the walls (the rasteriser's
    # uv is ~1e-3 texel off and the walls turn that into other hits); same inputs are not.
    grazing = rows[("relief-32-r5", 1.0)]
    assert grazing["closed_form"]["uv_diff_texels"]["p99"] > 10 * grazing["uv_diff_texels"]["p99"]


def test_glsl_gate_names_ill_conditioned_views(walls_gate_rows):
    """Iterative parallax on unit height jumps is chaotic: one float32 ulp on the reference's
    own inputs moves its answer by more than the gate (measured 1e-2 – 1 texel p99), so the
    view is reported as ill-conditioned, and the GPU must then be within that sensitivity."""
    from surfmaps.study import glsl

    rows, pooled = walls_gate_rows
    for elevation in (90.0, 1.0):
        row = rows[("iterative-8", elevation)]
        assert not glsl.row_meets_gate(row)
        assert glsl.ill_conditioned(row)
    gate = pooled["iterative-8"]
    assert gate["rows_ill_conditioned"] == 2 and gate["rows_within_sensitivity"] == 2
    # Well-conditioned views are never excused: the sensitivity there is far below the gate.
    assert rows[("maxmip", 1.0)]["reference_sensitivity"]["uv_diff_texels"]["p99"] < 1e-3


def test_nudge_moves_each_component_by_one_float32_ulp():
    from surfmaps.study import glsl

    values = np.array([[0.5, -3.0, 1e-3], [128.25, 0.0, 1.0]], dtype=np.float32)
    moved = glsl.nudge_float32(values, 7).astype(np.float32)
    up = np.nextafter(values, np.float32(np.inf))
    down = np.nextafter(values, np.float32(-np.inf))
    assert np.all((moved == up) | (moved == down)) and np.all(moved != values)


def test_gpu_coordinates_round_the_texel_coordinate_as_float32():
    """A 1-texel step from 0 to 1 between texels 127 and 128 of a 256-wide row: at
    u = (128 − 1e-6)/256 (x = 127.499999 in float64) float32 rounds u·W to exactly 128, so
    the GPU-style sampler blends at fx = 0.5 where the float64 one blends at 0.499999."""
    from surfmaps.reference.sampling import SurfaceSampler

    row = np.zeros((1, 256, 1))
    row[0, 128:] = 1.0
    uv = np.array([[(128 - 1e-6) / 256, 0.5]])
    exact = SurfaceSampler(row).sample(uv)[0, 0]
    gpu = SurfaceSampler(row, gpu_coordinates=True).sample(uv)[0, 0]
    assert exact == pytest.approx(0.5 - 1e-6, abs=1e-12)
    assert gpu == 0.5


def test_choose_for_height_meets_the_budget_and_undercuts_pom32_when_it_can():
    from surfmaps.select import budget

    height = fields.load_sample("bricks", 64)
    configs = (measure.fixed_steps("pom", 8), measure.fixed_steps("pom", 32),
               measure.fixed_steps("pom", 128), measure.fixed_steps("relief", 32,
                                                                   refinement_steps=5))
    for budget_texels in (0.5, 2.0):
        choice = budget.choose_for_height(height, 0.05, budget_texels=budget_texels,
                                          elevation_deg=20.0, configs=configs, rays=16)
        assert choice.label is not None and choice.error_texels <= budget_texels
        pom32 = next((x for x in choice.left_out if x["label"] == "pom-32"), None)
        if pom32 is None or pom32["error"] <= budget_texels:  # POM-32 qualifies: not dearer
            assert choice.fetches <= (pom32["cost"] if pom32 else choice.fetches)


# --- issue 8's study gate for the max-mip tracer (skips until the reference has it) ---------

@pytest.mark.parametrize("field_name", ["smooth", "walls"])
def test_gate_maxmip_is_exact_and_cheaper_than_pom128(field_name):
    from surfmaps.reference import methods as reference

    if "maxmip" not in reference.METHOD_FUNCTIONS:
        pytest.skip("no maxmip in the CPU reference")
    size = 256
    height = fields.make(field_name, size)
    sampler = SurfaceSampler(measure.surface_map(height, 0.05))
    options = replace(runner.StudyOptions(), size=size, rays=(16, 16), soft_samples=1,
                      methods=(measure.MethodConfig("maxmip", "maxmip"),
                               measure.fixed_steps("pom", 128)))
    for elevation in (10.0, 2.0):
        _truth, rows = measure.measure_view(height, height, sampler, 0.05, elevation, 45.0,
                                           options)
        by = {r["label"]: r for r in rows}
        # First full run: p95 ≤ 3e-14 texel, 0 tunnelling, 12.5–26 fetches vs POM-128's 22–65.
        assert by["maxmip"]["uv_error_texels"]["p95"] <= 0.5
        assert by["maxmip"]["tunnelling_rate"] == 0.0
        assert by["maxmip"]["fetches"]["mean"] < by["pom-128"]["fetches"]["mean"]


def test_worst_over_azimuths_takes_the_worst_error_and_every_azimuths_cost():
    """Costs of two configurations are compared over the same views: the group maximum and
    mean are averaged over azimuths, the max is the largest, whichever azimuth is worst."""
    def row(azimuth, p95, mean, group, top):
        return {"field": "f", "scale": 0.05, "label": "x", "elevation_deg": 20.0,
                "azimuth_deg": azimuth, "uv_error_texels": {"p95": p95},
                "fetches": {"mean": mean, "group_max_mean": group, "max": top}}

    merged = measure.worst_over_azimuths([row(0.0, 0.2, 7.0, 24.0, 27),
                                         row(45.0, 0.7, 6.0, 12.0, 17)])
    only = merged[("f", 0.05, "x", 20.0)]
    assert only["uv_error_texels"]["p95"] == 0.7 and only["azimuth_deg"] == 45.0
    assert only["fetches"] == {"mean": 6.5, "group_max_mean": 18.0, "max": 27}


def test_unorm8_filter_rounds_weights_and_each_lerp_to_8_bits():
    """llvmpipe's 8.8 fixed-point filter of an RGBA8 texture, by hand: codes 0 and 255 along x,
    f = 0.3 → weight round(76.8) = 77 → round(255·77/256) = round(76.70) = 77 → 77/255; along
    y between that row (77) and a row of codes 10 and 20 (lerp 0.3: round((10·179 + 20·77)/256)
    = round(13.01) = 13) at f = 0.5 (weight 128): round((77 + 13)/2) = 45 → 45/255."""
    from surfmaps.reference.sampling import SurfaceSampler

    texels = np.array([[[10 / 255], [20 / 255]], [[0.0], [1.0]]])  # row 0 = top = v 1
    sampler = SurfaceSampler(texels, repeat=False, unorm8_filter=True)
    # x = u·2 − ½ = 0.3 → u = 0.4; y = v·2 − ½: 0 at the bottom row (v = 0.25), 0.5 at v = 0.5
    assert sampler.sample(np.array([[0.4, 0.25]]))[0, 0] == 77 / 255
    assert sampler.sample(np.array([[0.4, 0.5]]))[0, 0] == 45 / 255
    plain = SurfaceSampler(texels, repeat=False).sample(np.array([[0.4, 0.25]]))[0, 0]
    assert plain == pytest.approx(0.3, abs=1e-12)


@pytest.mark.parametrize("bits", [16, 8])
@pytest.mark.gl
def test_glsl_study_mode_with_integer_height_textures(bits):
    """R16 and R8 heights (normalised integer textures, as a baked PNG is sampled): the
    same-input reference meets the gates (on llvmpipe at 8 bits only with its fixed-point
    filter modelled: 97.3 % equal fetch counts without it, measured)."""
    from surfmaps.render.context import available, get_context, renderer_name

    if not available():
        pytest.skip("no OpenGL 3.3 context")
    from surfmaps.study import glsl

    configs = (measure.fixed_steps("pom", 16), measure.MethodConfig("maxmip", "maxmip"))
    pooled = {}
    _renderer, rows = glsl.measure(fields.smooth(64), 0.05, configs, [(45.0, 0.0), (10.0, 45.0)],
                                   size=(48, 48), frames=1, pooled=pooled, height_bits=bits)
    assert all(r["height_bits"] == bits and r["gl_nonfinite"] == 0 for r in rows)
    if bits == 8 and "llvmpipe" not in renderer_name(get_context()).lower():
        pytest.skip("the 8-bit filter model is llvmpipe's")
    for label in ("pom-16", "maxmip"):
        assert pooled[label]["meets_gate"], (label, pooled[label])
