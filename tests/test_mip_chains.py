"""surfmaps/maps/mip_chains.py against hand-computed answers (docs/mips.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from surfmaps.errors import ImageFormatError, UsageError
from surfmaps.maps import ggx_fit
from surfmaps.maps import mip_chains as mc


def _ggx_scalar(n, r, light, view):
    """Independent scalar GGX (D · Smith height-correlated V · Schlick F · n·l), plain math."""
    n = np.asarray(n, float) / np.linalg.norm(n)
    light = np.asarray(light, float)
    view = np.asarray(view, float)
    h = (light + view) / np.linalg.norm(light + view)
    nl, nv, nh, vh = float(n @ light), float(n @ view), float(n @ h), float(view @ h)
    if nl <= 0 or nv <= 0:
        return 0.0
    a = max(r, ggx_fit.MIN_ROUGHNESS) ** 2
    d = a * a / (math.pi * (nh * nh * (a * a - 1) + 1) ** 2)
    lam_v = nl * math.sqrt(nv * nv * (1 - a * a) + a * a)
    lam_l = nv * math.sqrt(nl * nl * (1 - a * a) + a * a)
    vis = 0.5 / (lam_v + lam_l)
    f = 0.04 + 0.96 * (1 - vh) ** 5
    return d * vis * f * nl


def test_level_sizes_floor_halving_any_shape():
    assert mc.level_sizes(512, 512)[-1] == (1, 1) and len(mc.level_sizes(512, 512)) == 10
    assert mc.level_sizes(5, 7) == [(5, 7), (2, 3), (1, 1)]
    assert mc.level_sizes(348, 348)[:4] == [(348, 348), (174, 174), (87, 87), (43, 43)]
    sizes = mc.level_sizes(1000, 4096)
    assert len(sizes) == 13 and sizes[10] == (1, 4) and sizes[-1] == (1, 1)
    assert mc.level_sizes(1, 1) == [(1, 1)]
    with pytest.raises(UsageError):
        mc.level_sizes(0, 4)


def test_footprint_mean_odd_size_by_hand():
    values = np.array([1.0, 2.0, 4.0, 8.0, 16.0])[:, None]
    # 5 -> 2: texel 0 covers [0, 2.5): 1 + 2 + half of 4; texel 1 covers [2.5, 5).
    got = mc.footprint_mean(values, (2, 1))[:, 0]
    np.testing.assert_allclose(got, [(1 + 2 + 2) / 2.5, (2 + 8 + 16) / 2.5], rtol=1e-14)


@pytest.mark.parametrize("shape, size", [((37, 23), (9, 5)), ((8, 6), (4, 3)), ((5, 7), (1, 1)),
                                         ((348, 10), (87, 2))])
def test_footprint_mean_matches_upsampled_block_mean(shape, size):
    # Independent answer: repeat every texel h (w) times so each footprint is a whole block of
    # H (W) rows (columns), then take plain block means.
    rng = np.random.default_rng(3)
    values = rng.random(shape + (2,))
    h, w = size
    big = np.repeat(np.repeat(values, h, axis=0), w, axis=1)
    blocks = big.reshape(h, shape[0], w, shape[1], 2).mean(axis=(1, 3))
    np.testing.assert_allclose(mc.footprint_mean(values, size), blocks, rtol=1e-12, atol=1e-13)


@pytest.mark.parametrize("shape", [(12, 20), (24, 9), (16, 16)])
def test_footprint_means_of_a_whole_chain(shape):
    # Halving levels take the 2 × 2 shortcut, odd ones the integral: both against the
    # upsampled block means, level by level.
    values = np.random.default_rng(8).random(shape + (3,))
    sizes = mc.level_sizes(*shape)[1:]
    for (h, w), got in zip(sizes, mc.footprint_means(values, sizes)):
        big = np.repeat(np.repeat(values, h, axis=0), w, axis=1)
        want = big.reshape(h, shape[0], w, shape[1], 3).mean(axis=(1, 3))
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-13)


def test_ggx_matches_independent_scalar_formula():
    lights, views = ggx_fit.light_view_pairs()
    assert lights.shape == (24, 3)
    rng = np.random.default_rng(5)
    normals = ggx_fit._normalize(rng.normal(0, 0.4, (6, 3)).astype(np.float32) + [0, 0, 1])
    rough = np.array([0.045, 0.1, 0.3, 0.5, 0.8, 1.0], np.float32)
    got = ggx_fit.ggx_specular(normals, rough)
    want = np.array([[_ggx_scalar(n, r, l, v) for l, v in zip(lights, views)]
                     for n, r in zip(normals, rough)])
    # float32 evaluation: near the peak d = 1 − (n·h)²(1 − α²) cancels, so float32's 6e-8
    # grows by 1/d (up to ~1e3 here): 1e-4 relative.
    np.testing.assert_allclose(got, want, rtol=1e-4, atol=1e-6)
    assert np.all(np.isfinite(got)) and got.min() >= 0


def test_flat_map_keeps_roughness_under_every_rule():
    normal = np.zeros((12, 20, 3), np.float32)
    normal[..., 2] = 1
    for rule in mc.RULES:
        chain = mc.build_chain(normal, 0.4, rule=rule)
        assert [lv.size for lv in chain.levels] == mc.level_sizes(12, 20)
        for level in chain.levels:
            # Anchors: κ = ∞ gives r exactly. The fit: golden search ends within ~1e-3 of the
            # optimum (bracket 0.21 × 0.618^10 ≈ 2e-3 wide).
            tol = 2e-3 if rule == "surfmaps" else 1e-6
            np.testing.assert_allclose(level.roughness, 0.4, atol=tol)
            np.testing.assert_allclose(level.normal[..., 2], 1.0, atol=1e-6)


def _checker(n1, n2, shape=(8, 8)):
    rows, cols = np.indices(shape)
    pick = ((rows + cols) % 2 == 0)[..., None]
    return np.where(pick, np.asarray(n1, np.float32), np.asarray(n2, np.float32))


def test_two_normal_checker_truth_and_anchors_by_hand():
    n1 = ggx_fit._normalize(np.array([0.3, 0.0, 1.0], np.float32))
    n2 = ggx_fit._normalize(np.array([-0.3, 0.0, 1.0], np.float32))
    normal = _checker(n1, n2)
    r = 0.3
    base = mc.roughness_map(r, normal.shape[:2])
    levels = mc.footprint_levels(normal, base)
    truth = mc.ground_truth(normal, base, [levels[1].size])[0]
    # Every 2×2 footprint holds two of each normal: the truth is the plain mean of the two.
    lights, views = ggx_fit.light_view_pairs()
    by_hand = np.array([0.5 * (_ggx_scalar(n1, r, l, v) + _ggx_scalar(n2, r, l, v))
                        for l, v in zip(lights, views)])
    # float32 lobes against the float64 scalar formula (tolerance as in the GGX test).
    np.testing.assert_allclose(truth, np.broadcast_to(by_hand, truth.shape), rtol=1e-4,
                               atol=1e-7)
    # Mean normal (0, 0, z1), length ρ = n1.z; κ and the anchors by hand.
    rho = float(n1[2])
    np.testing.assert_allclose(levels[1].mean_length, rho, rtol=1e-6)
    np.testing.assert_allclose(levels[1].normal[..., 2], 1.0, atol=1e-7)
    kappa = (3 * rho - rho ** 3) / (1 - rho * rho)
    expect = {
        "renormalize": r,
        "filament_source": math.sqrt(r * r + 2 / kappa),
        "filament_released": math.sqrt(r * r + min(0.5 / kappa, 0.04)),
        "hdrp": math.sqrt(math.sqrt(min(r ** 4 + 0.5 / kappa, 1.0))),
        "godot": math.sqrt(r * r + min(0.75 / kappa, 0.16)),
    }
    for rule, want in expect.items():
        np.testing.assert_allclose(mc.anchor_roughness(rule, levels[1]), min(want, 1.0),
                                   rtol=1e-5, err_msg=rule)


def test_truth_against_itself_is_zero():
    rng = np.random.default_rng(9)
    normal = ggx_fit._normalize(rng.normal(0, 0.3, (9, 11, 3)).astype(np.float32) + [0, 0, 1])
    rough = mc.roughness_map(rng.uniform(0.2, 0.7, (9, 11)), (9, 11))
    truth = mc.ground_truth(normal, rough, [(9, 11)])[0]
    assert mc.level_error(normal, rough, truth) == 0.0
    # A constant map: every level's truth is its one lobe; renormalise-only is exact.
    flat = np.broadcast_to(n := ggx_fit._normalize(np.array([0.2, -0.1, 1.0], np.float32)),
                           (9, 11, 3)).copy()
    chain = mc.build_chain(flat, 0.35, rule="renormalize")
    truths = mc.ground_truth(flat, mc.roughness_map(0.35, (9, 11)),
                             [lv.size for lv in chain.levels])
    for level, truth in zip(chain.levels, truths):
        assert mc.level_error(level.normal, level.roughness, truth) < 1e-6
    assert np.allclose(chain.levels[-1].normal, n, atol=1e-6)


def test_fit_recovers_a_single_lobe():
    lights, views = ggx_fit.fit_pairs()
    n = ggx_fit._normalize(np.array([[[0.25, 0.1, 1.0]]], np.float32))
    for r in (0.12, 0.55, 0.9):
        truth = ggx_fit.ggx_specular(n, r, lights, views)
        got = ggx_fit.fit_roughness(n, truth, None, lights, views)
        assert abs(float(got[0, 0]) - r) < 2e-3, (r, got)
        # Starting 2.6° off: the fit never ends worse than where it started, and a broad lobe
        # (which the pairs pin down) comes back to within the last compass step (0.03 rad ≈ 1.72°).
        # A sharp one (r = 0.12, α ≈ 0.014) falls between the fit pairs, which cannot place it
        # to a degree; only "no worse" holds there.
        tilted = ggx_fit._normalize(n + np.array([0.04, -0.02, 0.0], np.float32))
        n_fit, r_fit = ggx_fit.fit_lobes(tilted, truth, None, lights, views)
        r_start = ggx_fit.fit_roughness(tilted, truth, None, lights, views)
        assert (mc.level_error(n_fit, r_fit, truth, lights, views)
                <= mc.level_error(tilted, r_start, truth, lights, views))
        if r >= 0.5:
            angle = math.degrees(math.acos(min(1.0, float(np.sum(n_fit * n)))))
            assert angle < 1.8 and abs(float(r_fit[0, 0]) - r) < 0.02, (r, angle, r_fit)


def test_two_normal_checker_fit_is_no_worse_than_any_anchor():
    n1 = ggx_fit._normalize(np.array([0.5, 0.0, 1.0], np.float32))
    n2 = ggx_fit._normalize(np.array([-0.5, 0.2, 1.0], np.float32))
    normal = _checker(n1, n2, (6, 10))
    lights, views = ggx_fit.light_view_pairs()
    chain = mc.build_chain(normal, 0.25, rule="surfmaps", lights=lights, views=views)
    base = mc.roughness_map(0.25, normal.shape[:2])
    levels = mc.footprint_levels(normal, base)
    truths = mc.ground_truth(normal, base, [lv.size for lv in levels[1:]], lights, views)
    for i, truth in enumerate(truths, 1):
        ours = mc.level_error(chain.levels[i].normal, chain.levels[i].roughness, truth)
        for rule in mc.ANCHOR_RULES:
            theirs = mc.level_error(levels[i].normal, mc.anchor_roughness(rule, levels[i]), truth)
            assert ours <= theirs + 1e-6, (i, rule, ours, theirs)


def test_non_square_npot_chain_is_finite_and_unit():
    rng = np.random.default_rng(2)
    normal = ggx_fit._normalize(rng.normal(0, 0.5, (13, 6, 3)).astype(np.float32) + [0, 0, 1])
    rough = rng.uniform(0.1, 0.9, (13, 6)).astype(np.float32)
    for rule in mc.RULES:
        chain = mc.build_chain(normal, rough, rule=rule)
        assert [lv.size for lv in chain.levels] == [(13, 6), (6, 3), (3, 1), (1, 1)]
        for level in chain.levels:
            assert np.all(np.isfinite(level.normal)) and np.all(np.isfinite(level.roughness))
            np.testing.assert_allclose(np.linalg.norm(level.normal, axis=-1), 1.0, atol=1e-6)
            assert level.normal[..., 2].min() > 0
            assert level.roughness.min() >= ggx_fit.MIN_ROUGHNESS and level.roughness.max() <= 1


def test_inputs_texture_codes_orm_and_errors():
    codes = np.zeros((4, 4, 4), np.float32)
    codes[..., :3] = [0.5, 0.5, 1.0]  # flat normal as a texture (packed: A ignored)
    np.testing.assert_allclose(mc.unit_normals(codes, encoded=True)[..., 2], 1.0)
    orm = np.zeros((4, 4, 3), np.float32)
    orm[..., 1] = 0.6
    np.testing.assert_allclose(mc.roughness_map(orm, (4, 4)), 0.6)
    # A map of another size is resampled (``resample``, tested by hand below), not refused.
    np.testing.assert_allclose(mc.roughness_map(np.full((3, 4), 0.4), (4, 4)), 0.4, rtol=1e-6)
    with pytest.raises(ImageFormatError):
        mc.roughness_map(np.zeros((0, 4)), (4, 4))
    with pytest.raises(ImageFormatError):
        mc.roughness_map(np.full((3, 4), np.inf), (4, 4))
    with pytest.raises(UsageError):
        mc.roughness_map(1.5, (4, 4))
    with pytest.raises(ImageFormatError):
        mc.unit_normals(np.full((2, 2, 3), np.nan))
    with pytest.raises(UsageError):
        mc.build_chain(codes, 0.5, rule="nope")


def test_fast_keeps_level1_mean_normal_and_is_no_worse_than_renormalize():
    rng = np.random.default_rng(12)
    normal = ggx_fit._normalize(rng.normal(0, 0.3, (16, 16, 3)).astype(np.float32) + [0, 0, 1])
    fast = mc.build_chain(normal, 0.3, fast=True)
    plain = mc.build_chain(normal, 0.3, rule="renormalize")
    # The mean normal, renormalised once more (a few ulps).
    np.testing.assert_allclose(fast.levels[1].normal, plain.levels[1].normal, atol=1e-7)
    lights, views = ggx_fit.fit_pairs()
    base = mc.roughness_map(0.3, (16, 16))
    truth = mc.ground_truth(normal, base, [(8, 8)], lights, views)[0]
    assert (mc.level_error(fast.levels[1].normal, fast.levels[1].roughness, truth, lights, views)
            <= mc.level_error(plain.levels[1].normal, plain.levels[1].roughness, truth, lights,
                              views))


def test_resample_enlarge_2x2_to_4x4_by_hand():
    v = np.array([[0.0, 1.0], [2.0, 3.0]])
    # Output centres at input coordinates −¼, ¼, ¾, 1¼ along each axis.
    clamp_1d = np.array([[1, 0], [0.75, 0.25], [0.25, 0.75], [0, 1]])  # weights on v0, v1
    wrap_1d = np.array([[0.75, 0.25], [0.75, 0.25], [0.25, 0.75], [0.25, 0.75]])
    # wrap: −¼ blends v0 (¾) with v[−1] = v1 (¼); 1¼ blends v1 (¾) with v[2] = v0 (¼).
    np.testing.assert_allclose(mc.resample(v, (4, 4)), clamp_1d @ v @ clamp_1d.T, atol=1e-15)
    np.testing.assert_allclose(mc.resample(v, (4, 4), ("wrap", "wrap")), wrap_1d @ v @ wrap_1d.T,
                               atol=1e-15)
    np.testing.assert_allclose(mc.resample(v, (4, 4), ("clamp", "wrap")),
                               clamp_1d @ v @ wrap_1d.T, atol=1e-15)
    assert mc.resample(v, (4, 4))[1, 1] == pytest.approx(0.75 * 0.75 * 0 + 0.75 * 0.25 * 1
                                                         + 0.25 * 0.75 * 2 + 0.25 * 0.25 * 3)


def test_resample_shrink_block_means_and_odd_ratios_by_hand():
    v = np.arange(16.0).reshape(4, 4)
    want = np.array([[(0 + 1 + 4 + 5) / 4, (2 + 3 + 6 + 7) / 4],
                     [(8 + 9 + 12 + 13) / 4, (10 + 11 + 14 + 15) / 4]])
    np.testing.assert_allclose(mc.resample(v, (2, 2)), want, rtol=1e-15)
    np.testing.assert_allclose(mc.resample(v, (2, 2), ("wrap", "wrap")), want, rtol=1e-15)
    # 3 -> 4 (enlarge, non-integer): centres at −⅛, ⅝, 1⅜, 2⅛; 3 -> 2 (shrink): [0, 1.5), [1.5, 3).
    row = np.array([[1.0, 4.0, 10.0]])
    np.testing.assert_allclose(mc.resample(row, (1, 4))[0],
                               [1.0, 0.375 * 1 + 0.625 * 4, 0.625 * 4 + 0.375 * 10, 10.0])
    np.testing.assert_allclose(mc.resample(row, (1, 2))[0], [(1 + 2) / 1.5, (2 + 10) / 1.5])
    # Mixed: rows shrink 4 -> 2 while columns grow 1 -> 2 (clamp: one column copies).
    col = np.array([[1.0], [3.0], [5.0], [7.0]])
    np.testing.assert_allclose(mc.resample(col, (2, 2)), [[2.0, 2.0], [6.0, 6.0]])
    with pytest.raises(UsageError):
        mc.resample(v, (2, 2), ("mirror", "clamp"))


def _anchor_errors(level, truth):
    return {rule: mc.level_error(level.normal, mc.anchor_roughness(rule, level), truth)
            for rule in mc.ANCHOR_RULES}


@pytest.fixture(scope="module")
def random_chains():
    """Small random maps (rough bumps, facets, a mix of roughness), their surfmaps chains and
    their truths on the scoring pairs."""
    rng = np.random.default_rng(21)
    out = []
    for shape, spread in (((12, 10), 0.5), ((9, 16), 0.15), ((8, 8), 1.2), ((16, 5), 0.35)):
        normal = ggx_fit._normalize(rng.normal(0, spread, shape + (3,)).astype(np.float32)
                                    + [0, 0, 1])
        normal[..., 2] = np.abs(normal[..., 2]) + 0.05
        normal = ggx_fit._normalize(normal)
        rough = rng.uniform(0.05, 0.8, shape).astype(np.float32)
        base = mc.roughness_map(rough, shape)
        levels = mc.footprint_levels(normal, base)
        truths = mc.ground_truth(normal, base, [lv.size for lv in levels[1:]])
        chain = mc.build_chain(normal, rough)
        out.append((levels, truths, chain))
    return out


def test_guard_level_error_at_most_every_anchor_on_random_maps(random_chains):
    # Property (docs/mips.md, "The rules"): per texel the guard keeps the least of candidates
    # that include every anchor's lobe, so each level's summed error is at most each anchor's.
    # 1e-12 relative: float64 sums of the same per-texel terms in another order.
    for levels, truths, chain in random_chains:
        for i, truth in enumerate(truths, 1):
            ours = mc.level_error(chain.levels[i].normal, chain.levels[i].roughness, truth)
            for rule, theirs in _anchor_errors(levels[i], truth).items():
                assert ours <= theirs * (1 + 1e-12) + 1e-15, (levels[0].size, i, rule)
            np.testing.assert_allclose(np.linalg.norm(chain.levels[i].normal, axis=-1), 1.0,
                                       atol=1e-6)


def test_guard_at_most_its_roughness_candidate_and_per_texel_errors_sum_to_level_error(
        random_chains):
    levels, truths, chain = random_chains[0]
    level, truth = levels[1], truths[0]
    ours = chain.levels[1]
    per_texel = ggx_fit.lobe_errors(ours.normal, ours.roughness, truth)
    assert float(per_texel.sum() / truth.sum(dtype=np.float64)) == pytest.approx(
        mc.level_error(ours.normal, ours.roughness, truth), rel=1e-12)
    # Guarding a deliberately bad lobe (flat, roughness 1): every texel ends no worse than the
    # mean normal's best roughness on these pairs, nor any anchor, texel by texel.
    bad_n = np.zeros(level.size + (3,), np.float32)
    bad_n[..., 2] = 1
    bad_r = np.ones(level.size, np.float32)
    n, r, choice = mc.guard_lobes(level, bad_n, bad_r, truth)
    got = ggx_fit.lobe_errors(n, r, truth)
    r_best = ggx_fit.fit_roughness(level.normal, truth, bad_r, *ggx_fit.light_view_pairs(),
                                   grid=32)
    e_best = ggx_fit.lobe_errors(level.normal, r_best, truth)
    assert got.sum() <= mc.GUARD_SLACK * e_best.sum() * (1 + 1e-12)
    # slack 1: the level at most the mean-normal candidate's sum.
    strict = ggx_fit.lobe_errors(*mc.guard_lobes(level, bad_n, bad_r, truth, slack=1.0)[:2],
                                 truth)
    assert strict.sum() <= e_best.sum() * (1 + 1e-12)
    for rule in mc.ANCHOR_RULES:
        assert np.all(got <= ggx_fit.lobe_errors(level.normal, mc.anchor_roughness(rule, level),
                                                 truth))
    assert np.any(choice != 0)
    # A lobe that is the truth itself is kept everywhere (error 0 beats every candidate or ties).
    one = mc.footprint_levels(np.broadcast_to(level.normal[:1, :1], (4, 4, 3)).copy(),
                              np.full((4, 4), 0.3, np.float32))
    t1 = mc.ground_truth(one[0].normal, one[0].roughness, [one[1].size])[0]
    _, _, choice1 = mc.guard_lobes(one[1], one[1].normal, one[1].roughness, t1)
    assert np.all(choice1 == 0)
