"""Ray sampling that cannot alias, the p95 upper confidence bound, and ``method = "auto"``
meeting its budget on maps it was never tuned on (issue 14, item 4)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy.stats import binom

from surfmaps.material.records import Material
from surfmaps.reference import methods as reference
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import budget, measure, metrics, rays
from surfmaps.select import ground_truth as gt
from surfmaps.study import fields, runner


def checkerboard(size: int, cell: int = 1) -> np.ndarray:
    i = np.arange(size) // cell
    return ((i[:, None] + i[None, :]) % 2).astype(np.float32)


def ray_errors(height, scale, config, uv, elevation, azimuth) -> np.ndarray:
    """UV error (texels) of ``config`` against the exact truth (select/ground_truth.py) on the
    valid rays entering at ``uv``: the independent oracle, no measure_view involved."""
    view = measure.view_vector(elevation, azimuth)
    truth = gt.first_hit(height, uv, view, scale)
    sampler = SurfaceSampler(measure.surface_map(height, scale))
    material = config.material(scale, size=height.shape[1], elevation_deg=elevation)
    result = reference.METHOD_FUNCTIONS[config.method](uv, np.tile(view, (len(uv), 1)),
                                                       sampler, material)
    valid = truth.valid
    return metrics.texel_distance(result.uv[valid], truth.uv[valid], height.shape)


# ------------------------------------------------------------------------------------------
# The sampler

def test_stratified_has_one_point_per_cell_row_major_from_the_top():
    uv = rays.stratified(3, 5, seed=11)
    assert uv.shape == (15, 2) and uv.dtype == np.float64
    assert ((uv >= 0) & (uv < 1)).all()
    col = np.floor(uv[:, 0] * 5).astype(int)
    row = np.floor((1 - uv[:, 1]) * 3).astype(int)  # row 0 = top (v near 1)
    r, c = np.divmod(np.arange(15), 5)
    assert (col == c).all() and (row == r).all()
    np.testing.assert_array_equal(uv, rays.stratified(3, 5, seed=11))  # the seed says which
    assert not np.allclose(uv, rays.stratified(3, 5, seed=12))
    with pytest.raises(ValueError, match="rows, cols"):
        rays.stratified(0, 4, seed=0)


def test_derived_seeds_differ_and_are_reproducible():
    assert rays.derived_seed(0, 1) == rays.derived_seed(0, 1)
    assert len({0, rays.derived_seed(0, 1), rays.derived_seed(0, 2), rays.derived_seed(1, 1)}) \
        == 4


def test_measure_view_uses_the_seeded_stratified_points():
    height = fields.make("smooth", 32)
    sampler = SurfaceSampler(measure.surface_map(height, 0.05))
    options = measure.MeasureOptions(rays=(8, 8), methods=(measure.fixed_steps("pom", 8),),
                                     soft_samples=1, seed=3)
    _truth, (row,) = measure.measure_view(height, height, sampler, 0.05, 30.0, 0.0, options)
    errors = ray_errors(height, 0.05, options.methods[0], rays.stratified(8, 8, 3), 30.0, 0.0)
    assert row["uv_error_texels"]["p95"] == pytest.approx(np.percentile(errors, 95), abs=1e-12)
    assert row["uv_error_texels"]["p95_upper"] == pytest.approx(
        rays.quantile_upper_bound(errors), abs=1e-12)


def test_jittered_rays_do_not_alias_on_the_issues_checkerboard():
    """Issue 14: on a 1-texel 64² checkerboard (scale 0.02, 20°, steep-8) the 32² and 64²
    regular grids put every ray at one sub-texel offset (p95 0.21 / 0.43 texel) where 100k
    uniform random rays measure 1.59. The stratified p95 must lie inside the 99.9 %
    distribution-free interval of the random rays' p95 (order statistics of Binomial(n,
    0.95)), and the grids' must not."""
    height, scale, config = checkerboard(64), 0.02, measure.fixed_steps("steep", 8)
    reference_errors = np.sort(ray_errors(height, scale, config,
                                          np.random.default_rng(5).random((100_000, 2)),
                                          20.0, 0.0))
    n = reference_errors.size
    low, high = binom.ppf([0.0005, 0.9995], n, 0.95).astype(int)
    # The sampling error of the stratified p95 (4096 rays) is wider than the 100k rays' own:
    # take its 99.9 % interval too and require the two to overlap.
    for side in (32, 64):
        errors = np.sort(ray_errors(height, scale, config, rays.stratified(side, side, 0),
                                    20.0, 0.0))
        m = errors.size
        lo_m, hi_m = binom.ppf([0.0005, 0.9995], m, 0.95).astype(int)
        lo_m, hi_m = max(lo_m - 1, 0), min(hi_m, m - 1)
        assert errors[lo_m] <= reference_errors[high] and reference_errors[low] <= errors[hi_m]
        grid = ray_errors(height, scale, config, measure.entry_grid(side, side), 20.0, 0.0)
        assert np.percentile(grid, 95) < reference_errors[low] / 2, side  # aliased: measured
        # 0.21 and 0.43 against 1.59


# ------------------------------------------------------------------------------------------
# The upper confidence bound on the p95

def test_order_statistic_matches_hand_computed_ranks():
    # n = 58: P(B < 58) = 1 − 0.95^58 = 0.9490 < 0.95, no rank bounds it; n = 59: 0.9515.
    assert rays.order_statistic(58) is None and rays.order_statistic(59) == 59
    # n = 100: P(B ≥ 99) = 0.95^100 + 100·0.95^99·0.05 = 0.0059 + 0.0312 = 0.0371 → P(B < 99)
    # = 0.963 ≥ 0.95; P(B = 98) = 4950·0.95^98·0.05² = 0.0812 → P(B < 98) = 0.882 < 0.95.
    assert rays.order_statistic(100) == 99
    assert rays.order_statistic(0) is None and rays.quantile_upper_bound([]) is None
    assert rays.quantile_upper_bound(np.arange(100.0)) == 98.0  # the 99th smallest


@pytest.mark.parametrize("n", [100, 1024])
def test_bound_covers_the_true_p95_of_uniform_samples(n):
    """2000 repetitions of n uniform samples: the true 0.95 quantile is 0.95, and the bound
    covers it with the binomial probability P(B < k) ≥ 0.95; the observed rate is within 4
    binomial standard deviations of it (sd ≈ 0.005 at 2000 repetitions)."""
    samples = np.random.default_rng(2026).random((2000, n))
    covered = (rays.quantile_upper_bounds(samples) >= 0.95).mean()
    exact = binom.cdf(rays.order_statistic(n) - 1, n, 0.95)
    assert exact >= 0.95
    assert covered >= 0.95 - 4 * np.sqrt(0.95 * 0.05 / 2000)
    assert abs(covered - exact) <= 4 * np.sqrt(exact * (1 - exact) / 2000)


def test_bound_covers_on_stratified_points_too():
    """f(u, v) = (u + v) mod 1 is uniform on [0, 1) for uniform (u, v): true p95 = 0.95. On
    32×32 stratified points (independent, not identically distributed) the count below it
    is tighter than binomial, so the bound covers at least as often (module doc, Hoeffding)."""
    uv = np.stack([rays.stratified(32, 32, seed) for seed in range(2000)])
    values = (uv[..., 0] + uv[..., 1]) % 1.0
    covered = (rays.quantile_upper_bounds(values) >= 0.95).mean()
    assert covered >= 0.95


def test_bound_with_too_few_samples_refuses():
    with pytest.raises(ValueError, match="too few"):
        rays.quantile_upper_bounds(np.zeros((3, 10)))


# ------------------------------------------------------------------------------------------
# ``method = "auto"`` against the independent oracle on held-back maps

#: Maps nothing in auto was tuned on: the issue's 1-texel checkerboard (wrap, so maxmip may
#: serve, and clamp, so it may not), a 2-texel checkerboard and the study's terraces and white
#: noise, all 64² at the issue's scale 0.02, budget 1 texel at 20°.
HELD_BACK = [("checker1", "wrap"), ("checker1", "clamp"), ("checker2", "clamp"),
             ("steps", "clamp"), ("white", "clamp")]
BUDGET, ELEVATION, SCALE = 1.0, 20.0, 0.02


def held_back_height(name: str) -> np.ndarray:
    if name.startswith("checker"):
        return checkerboard(64, int(name[-1]))
    return fields.make(name, 64)


@pytest.mark.parametrize("name, edges", HELD_BACK)
def test_auto_meets_its_budget_on_fresh_random_rays(name, edges):
    """The chosen configuration's p95 on 20,000 fresh uniform random rays (not stratified,
    a seed auto never used), ground truth from select/ground_truth.py, at the budget
    elevation and every study elevation above it, azimuths 0° and 45°, is within budget."""
    height = held_back_height(name)
    material = Material(name=name, method="auto", scale=SCALE, error_budget=BUDGET,
                        budget_elevation_deg=ELEVATION, height_map="x.png", edges=edges)
    concrete, choice = budget.resolve_material(material, height=height)
    assert choice.statistic == "p95_upper" and choice.error_texels <= BUDGET
    assert choice.seeds["confirm"] != choice.seeds["screen"]
    config = next(c for c in budget.auto_configs(material, 64) if c.label == choice.label)
    uv = np.random.default_rng(99).random((20_000, 2))
    worst = 0.0
    for elevation in [e for e in measure.ELEVATIONS_DEG if e >= ELEVATION]:
        for azimuth in (0.0, 45.0):
            errors = ray_errors(height, SCALE, config, uv, elevation, azimuth)
            worst = max(worst, float(np.percentile(errors, 95)))
    print(f"{name}/{edges}: {choice.label} bound {choice.error_texels:.3g}, oracle p95 "
          f"{worst:.3g}")
    assert worst <= BUDGET, (choice.label, worst)
    assert concrete.method == choice.method


def test_auto_report_records_the_seeds_and_the_statistic():
    height = checkerboard(64)
    material = Material(name="c", method="auto", scale=SCALE, error_budget=BUDGET,
                        budget_elevation_deg=ELEVATION, height_map="x.png", edges="clamp")
    _concrete, choice = budget.resolve_material(material, height=height, seed=7, rays=16,
                                                confirm_rays=32)
    report = budget.auto_report(material, choice)
    assert report["seeds"] == {"screen": 7, "confirm": rays.derived_seed(7, 1)}
    assert report["rays_per_view"] == {"screen": 256, "confirm": 1024}
    assert "upper confidence bound" in report["statistic"]
    assert report["p95_texels"] <= report["error_texels"] <= BUDGET


def test_the_study_records_its_seed_and_the_seed_moves_the_rays():
    options = replace(runner.StudyOptions(), seed=5)
    assert options.as_dict()["seed"] == 5 and runner.StudyOptions().seed == 0
    height = fields.make("smooth", 32)
    sampler = SurfaceSampler(measure.surface_map(height, 0.05))
    small = replace(options, rays=(8, 8), methods=(measure.fixed_steps("pom", 8),),
                    soft_samples=1)
    p95 = [measure.measure_view(height, height, sampler, 0.05, 20.0, 0.0,
                               replace(small, seed=seed))[1][0]["uv_error_texels"]["p95"]
           for seed in (5, 5, 6)]
    assert p95[0] == p95[1] != p95[2]


def test_azimuths_of_a_sector_are_uniform_in_it_and_reproducible():
    from scipy.stats import kstest

    a = rays.azimuths(4000, 90.0, 90.0, seed=5)
    assert a.min() >= 45.0 and a.max() < 135.0
    assert kstest((a - 45.0) / 90.0, "uniform").pvalue > 0.01  # uniform over the sector
    np.testing.assert_array_equal(a, rays.azimuths(4000, 90.0, 90.0, seed=5))  # same seed
    assert not np.array_equal(a - 90.0, rays.azimuths(4000, 180.0, 90.0, seed=5) - 180.0)
    np.testing.assert_array_equal(rays.azimuths(3, 30.0, 0.0, seed=5), [30.0, 30.0, 30.0])
