"""Exact ground truth (surfmaps.select.ground_truth) on hand-computed and closed-form cases.

Tolerances: the walk re-parametrises each cell segment to t ∈ [0, 1] and solves a quadratic
with O(1) coefficients, so hits are exact to a few float64 ulps of the segment (≈ 1e-15 of a
texel); 1e-12 is used for closed forms, and 1e-9 texel (the issue's bar) against dense
sampling + 80 bisections, whose own error is 2^-80 of a step.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from surfmaps.select import ground_truth as gt
from surfmaps.study import fields


def view_vector(elevation_deg, azimuth_deg=0.0):
    e, a = math.radians(elevation_deg), math.radians(azimuth_deg)
    return np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])


def corner_map(h00, h10, h01, h11):
    """A 2×2 map (row 0 = top) whose GL cell (0, 0) has these corners (x right, y up)."""
    return np.array([[h01, h11], [h00, h10]], dtype=np.float64)


# --- the root solver -------------------------------------------------------------------------

def test_cell_root_types_roots_by_slope():
    # (t − ¼)(t − ¾) = t² − t + 3/16: f rises through ¾ (enter), falls through ¼ (exit).
    assert gt.cell_root(1.0, -1.0, 3 / 16, "enter") == pytest.approx(0.75, abs=1e-15)
    assert gt.cell_root(1.0, -1.0, 3 / 16, "exit") == pytest.approx(0.25, abs=1e-15)
    # Its negative: the other way round.
    assert gt.cell_root(-1.0, 1.0, -3 / 16, "enter") == pytest.approx(0.25, abs=1e-15)
    assert gt.cell_root(-1.0, 1.0, -3 / 16, "exit") == pytest.approx(0.75, abs=1e-15)


def test_cell_root_linear_and_near_linear():
    assert gt.cell_root(0.0, 2.0, -1.0, "enter") == 0.5
    assert np.isnan(gt.cell_root(0.0, 2.0, -1.0, "exit"))
    assert gt.cell_root(0.0, -2.0, 1.0, "exit") == 0.5
    # α tiny: the textbook formula (−β + √Δ)/2α loses every digit; the stable form does not.
    alpha, beta, gamma = 1e-9, 1.0, -0.5
    exact = 2 * -gamma / (beta + math.sqrt(beta * beta - 4 * alpha * gamma))
    assert gt.cell_root(alpha, beta, gamma, "enter") == pytest.approx(exact, rel=1e-15)


def test_cell_root_no_real_root_and_double_root():
    assert np.isnan(gt.cell_root(1.0, 0.0, 1.0, "enter"))
    # β = 0, γ = 0: double root at 0 (q = 0 must not give 0/0).
    assert gt.cell_root(-1.0, 0.0, 0.0, "enter") == 0.0
    assert np.isnan(gt.cell_root(0.0, 0.0, 0.0, "enter"))


# --- one bilinear cell, by hand --------------------------------------------------------------

def test_diagonal_ray_through_saddle_cell_hits_at_golden_ratio():
    # h = fx·fy in cell (0, 0); the ray enters at fx = fy = 0 (uv = (¼, ¼) on a 2×2 map) and
    # moves one texel per unit depth along the diagonal: τ² = 1 − τ → τ = (√5 − 1)/2.
    height = corner_map(0, 0, 0, 1)
    scale = 0.1
    view = np.array([-5.0, -5.0, 1.0])  # −V.xy/V.z·scale = (½, ½) uv = (1, 1) texel
    view /= np.linalg.norm(view)
    hit = gt.first_hit(height, [[0.25, 0.25]], view, scale)
    tau = (math.sqrt(5) - 1) / 2
    assert hit.valid[0]
    assert hit.depth[0] == pytest.approx(tau, abs=1e-12)
    np.testing.assert_allclose(hit.uv[0], [0.25 + 0.5 * tau] * 2, atol=1e-12)
    assert hit.height[0] == pytest.approx(gt.sample(height, hit.uv)[0], abs=1e-12)


def test_axis_aligned_ray_is_the_linear_case():
    # h = fx (α = 0 for a ray along x): k·s = 1 − s → s = 1/(1 + k), k texels per depth.
    height = corner_map(0, 1, 0, 1)
    k = 0.8
    scale = 0.05
    view = np.array([-k / 2 / scale, 0.0, 1.0])
    view /= np.linalg.norm(view)
    hit = gt.first_hit(height, [[0.25, 0.5]], view, scale)
    assert hit.depth[0] == pytest.approx(1 / (1 + k), abs=1e-12)


def test_horizontal_ray_enters_and_exits_a_bump_in_one_cell():
    # h = fx·fy; the ray goes from (fx, fy) = (0, 1) to (1, 0) at height 0.2: h = τ(1 − τ),
    # entry τ = (1 − √0.2)/2, exit τ = (1 + √0.2)/2.
    height = corner_map(0, 0, 0, 1)
    origin = [[0.25, 0.75]]
    step = [[0.5, -0.5]]
    enter = gt.first_crossing(height, origin, step, 0.2, 0.0, 0.0, 1.0, kind="enter")
    assert enter.found[0]
    assert enter.s[0] == pytest.approx((1 - math.sqrt(0.2)) / 2, abs=1e-12)
    leave = gt.first_crossing(height, origin, step, 0.2, 0.0, enter.s, 1.0, kind="exit",
                              check_start=False)
    assert leave.found[0]
    assert leave.s[0] == pytest.approx((1 + math.sqrt(0.2)) / 2, abs=1e-12)
    # Above the peak (¼) it never enters.
    miss = gt.first_crossing(height, origin, step, 0.26, 0.0, 0.0, 1.0, kind="enter")
    assert not miss.found[0] and miss.resolved[0]


# --- closed-form fields ----------------------------------------------------------------------

@pytest.mark.parametrize("value", [0.0, 0.5, 1.0])
@pytest.mark.parametrize("elevation", [90, 30, 5, 1])
def test_constant_map_hits_at_one_minus_value(value, elevation):
    height = fields.constant(32, value)
    rng = np.random.default_rng(3)
    uv = rng.random((20, 2))
    view = view_vector(elevation, 45.0)
    hit = gt.first_hit(height, uv, view, 0.05)
    assert hit.valid.all()
    np.testing.assert_allclose(hit.depth, 1.0 - value, atol=1e-12)
    np.testing.assert_allclose(hit.uv, uv + hit.step_uv * (1.0 - value), atol=1e-12)
    assert np.isinf(hit.exit_depth).all()
    assert hit.cells.max() <= 2  # only [1 − max h, 1 − min h] is walked


def test_ramp_has_closed_form_hits():
    # h = x/(W − 1) in texel-centre x on [0, W − 1] (column c holds c/(W − 1)); a ray moving
    # dx texels toward −u per unit depth from x0: (x0 − dx·s)/(W − 1) = 1 − s
    # → s = (W − 1 − x0)/(W − 1 − dx).
    size = 64
    height = np.tile(np.arange(size) / (size - 1), (size, 1))
    x0 = np.array([40.0, 50.5, 62.0])
    uv = np.stack([(x0 + 0.5) / size, np.full(3, 0.3)], axis=1)
    scale = 0.05
    for elevation in (60.0, 20.0):
        view = view_vector(elevation, 0.0)  # moves toward −u, down the ramp
        hit = gt.first_hit(height, uv, view, scale)
        dx = -hit.step_uv[0, 0] * size
        expected = (size - 1 - x0) / (size - 1 - dx)
        x_hit = x0 - dx * expected
        assert (x_hit > 0).all()  # stays on the ramp, off the wrap cliff
        np.testing.assert_allclose(hit.depth, expected, atol=1e-12)


def test_straight_down_hits_below_the_entry():
    height = fields.white(32)
    uv = np.random.default_rng(5).random((50, 2))
    hit = gt.first_hit(height, uv, [0.0, 0.0, 1.0], 0.2)
    np.testing.assert_allclose(hit.uv, uv, atol=0)
    np.testing.assert_allclose(hit.depth, 1.0 - gt.sample(height, uv), atol=1e-15)


def test_scale_zero_is_the_flat_polygon():
    height = fields.smooth(32)
    uv = np.random.default_rng(6).random((20, 2))
    hit = gt.first_hit(height, uv, view_vector(10.0), 0.0)
    np.testing.assert_allclose(hit.uv, uv, atol=0)
    np.testing.assert_allclose(hit.depth, 1.0 - gt.sample(height, uv), atol=1e-15)


# --- against dense sampling on smooth fields -------------------------------------------------

@pytest.mark.parametrize("elevation,azimuth", [(90, 0), (45, 0), (45, 45), (10, 0), (10, 45),
                                               (1, 0), (1, 45)])
def test_agrees_with_dense_sampling_on_smooth_field(elevation, azimuth):
    size = 64
    height = fields.smooth(size, cutoff=3)
    uv = np.random.default_rng(8).random((64, 2))
    view = view_vector(elevation, azimuth)
    scale = 0.05
    hit = gt.first_hit(height, uv, view, scale)
    dense = gt.dense_first_hit(height, uv, view, scale, samples=8000)
    texels_per_depth = np.linalg.norm(hit.step_uv[0] * size)
    error = np.abs(dense - hit.depth) * max(texels_per_depth, 1.0)
    assert hit.valid.all()
    assert error.max() < 1e-9


def test_thin_walls_are_hit_where_dense_sampling_misses_them():
    # A 1-texel wall (tent of half-width 1 texel in the bilinear model) crossed at 5°: a coarse
    # dense march steps over it, the exact walk cannot.
    size = 64
    height = np.zeros((size, size))
    height[:, 32] = 1.0
    uv = np.array([[(40 + 0.5) / size, 0.5]])
    view = view_vector(5.0, 0.0)  # moves toward −u, into the wall at column 32
    scale = 0.05
    hit = gt.first_hit(height, uv, view, scale)
    x_hit = hit.uv[0, 0] * size - 0.5
    assert 31.0 < x_hit < 33.0
    coarse = gt.dense_first_hit(height, uv, view, scale, samples=8)
    assert abs(coarse[0] - hit.depth[0]) > 0.1


# --- exits, shadows, extreme views -----------------------------------------------------------

def test_first_exit_after_a_wall():
    size = 64
    height = np.zeros((size, size))
    height[:, 32] = 1.0
    uv = np.array([[(40 + 0.5) / size, 0.5]])
    hit = gt.first_hit(height, uv, view_vector(5.0, 0.0), 0.05)
    assert hit.depth[0] < hit.exit_depth[0] < 1.0
    x_exit = (uv[0, 0] + hit.step_uv[0, 0] * hit.exit_depth[0]) * size - 0.5
    # The tent's far flank: h = 1 − (32 − x) equals the ray height there.
    assert 31.0 < x_exit < 32.0
    ray = 1.0 - hit.exit_depth[0]
    assert ray == pytest.approx(1.0 - (32.0 - x_exit), abs=1e-12)


@pytest.mark.parametrize("vz", [0.0, -0.3])
def test_view_at_or_below_the_plane_is_invalid_and_finite(vz):
    view = np.array([math.sqrt(1 - vz * vz), 0.0, vz])
    hit = gt.first_hit(fields.smooth(32), [[0.3, 0.4]], view, 0.05)
    assert not hit.valid[0]
    for value in (hit.uv, hit.depth, hit.height):
        assert np.isfinite(value).all()


def test_almost_parallel_view_stops_at_max_cells():
    view = np.array([1.0, 0.0, 1e-9])
    view /= np.linalg.norm(view)
    hit = gt.first_hit(fields.smooth(32), [[0.3, 0.4]], view, 0.05, max_cells=200)
    assert not hit.valid[0]
    assert np.isfinite(hit.uv).all() and np.isfinite(hit.depth).all()


def test_hard_shadow_on_a_ramp_is_decided_by_the_slopes():
    # Ramp rising toward +u at 1/(W − 1) per texel; a light toward +u rising 1 per Dx texels
    # clears it when it is steeper (Dx < W − 1) and is blocked at once when shallower.
    size = 32
    height = np.tile(np.arange(size) / (size - 1), (size, 1))
    scale = 0.05
    uv = np.array([[(5 + 0.5) / size, 0.5]])
    h0 = gt.sample(height, uv)
    for dx_texels, visible in ((10.0, 1.0), (60.0, 0.0)):
        lx = dx_texels / size / scale  # L.xy/L.z·scale·W = Dx
        light = np.array([lx, 0.0, 1.0]) / math.hypot(lx, 1.0)
        assert gt.hard_shadow(height, uv, h0, light, scale)[0] == visible


def test_hard_shadow_behind_a_wall():
    size = 64
    height = np.zeros((size, size))
    height[:, 32] = 1.0
    scale = 0.05
    light = view_vector(30.0, 0.0)  # toward +u
    near = np.array([[(28 + 0.5) / size, 0.5]])   # 4 texels before the wall: blocked
    far = np.array([[(10 + 0.5) / size, 0.5]])    # the ray is above 1 by then: lit
    # At 30° the ray runs cot 30°·scale·W = 5.5 texels per unit of height: it meets the
    # wall's tent (h = 1 − |32 − x|) at x ≈ 31.7, height ≈ 0.66. At 80° it runs 0.56 texel
    # per unit and is above the whole field before it moves one texel.
    assert gt.hard_shadow(height, near, 0.0, light, scale)[0] == 0.0
    steep = view_vector(80.0, 0.0)
    assert gt.hard_shadow(height, far, 0.0, steep, scale)[0] == 1.0


@pytest.mark.parametrize("lz", [0.0, -0.2])
def test_light_at_or_below_the_plane_is_shadow_not_nan(lz):
    light = np.array([math.sqrt(1 - lz * lz), 0.0, lz])
    value = gt.hard_shadow(fields.smooth(32), [[0.2, 0.2]], 0.5, light, 0.05)
    assert value[0] == 0.0


def test_soft_shadow_is_a_fraction_and_one_on_flat_ground():
    flat = fields.constant(16, 0.5)
    uv = np.random.default_rng(2).random((5, 2))
    light = view_vector(40.0, 30.0)
    np.testing.assert_array_equal(gt.soft_shadow(flat, uv, 0.5, light, 0.05, samples=16), 1.0)
    # A disc straddling the horizon is half blocked on flat ground (equal solid angles up and
    # down the cone to within the spiral's discretisation).
    grazing = view_vector(0.0, 0.0)
    frac = gt.soft_shadow(flat, uv, 0.5, grazing, 0.05, radius_deg=10.0, samples=64)
    assert np.all(np.abs(frac - 0.5) < 0.1)
    directions = gt.disc_directions(light, 5.0, 16)
    assert np.all(directions @ light >= math.cos(math.radians(5.0)) - 1e-12)


def test_nonfinite_heights_are_rejected():
    height = fields.smooth(16).astype(np.float64)
    height[3, 4] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        gt.first_hit(height, [[0.5, 0.5]], [0, 0, 1.0], 0.05)


def test_every_output_finite_at_grazing_views_on_hard_fields():
    for name in ("walls", "white", "grooves", "steps"):
        height = fields.make(name, 32)
        uv = np.random.default_rng(4).random((64, 2))
        hit = gt.first_hit(height, uv, view_vector(1.0, 45.0), 0.1)
        assert hit.valid.all(), name
        assert np.isfinite(hit.uv).all() and np.isfinite(hit.depth).all()
        # The hit lies on the surface.
        np.testing.assert_allclose(gt.sample(height, hit.uv), hit.height, atol=1e-9)


def test_cell_maxima_bound_every_bilinear_sample_including_the_wrap_seam():
    height = fields.white(16)
    bound = gt.cell_maxima(height)
    rng = np.random.default_rng(9)
    uv = rng.random((4000, 2))
    uv[:200, 0] = 1.0 - rng.random(200) * 0.5 / 16  # the cells across the u seam
    values = gt.sample(height, uv)
    # Which cell each sample is in: lower-left texel (GL column i, GL row j) → image row.
    i = np.floor(uv[:, 0] * 16 - 0.5).astype(int) % 16
    j = np.floor(uv[:, 1] * 16 - 0.5).astype(int) % 16
    assert np.all(values <= bound[15 - j, i] + 1e-15)
    # Tight: the bound is attained at a corner of the cell.
    t = height[::-1]
    np.testing.assert_array_equal(bound[15 - 3, 5], max(t[3, 5], t[3, 6], t[4, 5], t[4, 6]))
