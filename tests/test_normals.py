"""Height -> normal against analytic answers (docs/conventions.md: n = normalize(-s dh/du, -s dh/dv, 1))."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from surfmaps.errors import UsageError
from surfmaps.maps import normals
from surfmaps.maps.normals import NormalOptions
from surfmaps.maps.packing import angle_between_deg

from conftest import analytic_normals, gaussian_field, sine_field

# Frequency responses of each filter on sin(w x): (derivative factor relative to the true
# derivative w cos(w x), smoothing factor across the other axis). Derived by summing the kernel
# taps against the sine: e.g. central [-1/2, 0, 1/2] gives cos(wx) sin(w), i.e. sin(w)/w.
RESPONSES = {
    "central": (lambda w: np.sin(w) / w, lambda w: 1.0),
    "sobel3": (lambda w: np.sin(w) / w, lambda w: (2 + 2 * np.cos(w)) / 4),
    "scharr": (lambda w: np.sin(w) / w, lambda w: (10 + 6 * np.cos(w)) / 16),
    "sobel5": (lambda w: (np.sin(2 * w) + 2 * np.sin(w)) / (4 * w),
               lambda w: (6 + 8 * np.cos(w) + 2 * np.cos(2 * w)) / 16),
}


@pytest.mark.parametrize("filter_name", normals.FILTERS)
def test_periodic_sine_matches_the_filters_exact_response(filter_name):
    # A periodic field (periods 8 and 16 texels divide the size) on a non-square map. The
    # discrete filter's output is known in closed form, so the normals must match it to float32
    # rounding (1e-3 degrees is ~100x the float32 angular resolution at these slopes).
    rows, cols, period_x, period_y, scale = 64, 96, 8.0, 16.0, 0.02
    height, dh_dcol, dh_drow = sine_field(rows, cols, period_x, period_y, amplitude=0.4)
    wx, wy = 2 * np.pi / period_x, 2 * np.pi / period_y
    derivative, smoothing = RESPONSES[filter_name]
    expected_dcol = dh_dcol * derivative(wx) * smoothing(wy)
    expected_drow = dh_drow * derivative(wy) * smoothing(wx)
    expected = analytic_normals(expected_dcol, expected_drow, scale, rows, cols)
    result = normals.from_height(height.astype(np.float32),
                                 NormalOptions(scale=scale, filter=filter_name))
    assert result.dtype == np.float32 and result.shape == (rows, cols, 3)
    assert angle_between_deg(result, expected).max() < 1e-3


def test_filter_accuracy_on_fine_sine_is_reported_and_central_is_most_accurate():
    # Against the continuous truth the error is the filters' attenuation of an 8-texel period;
    # the bound for each filter is the angle the closed-form response predicts, plus 1e-3°.
    rows = cols = 64
    height, dh_dcol, dh_drow = sine_field(rows, cols, 8.0, 8.0, amplitude=0.4)
    truth = analytic_normals(dh_dcol, dh_drow, 0.02, rows, cols)
    w = 2 * np.pi / 8.0
    errors = {}
    for filter_name, (derivative, smoothing) in RESPONSES.items():
        result = normals.from_height(height.astype(np.float32),
                                     NormalOptions(scale=0.02, filter=filter_name))
        predicted = analytic_normals(dh_dcol * derivative(w) * smoothing(w),
                                     dh_drow * derivative(w) * smoothing(w), 0.02, rows, cols)
        errors[filter_name] = angle_between_deg(result, truth).mean()
        assert errors[filter_name] <= angle_between_deg(predicted, truth).mean() + 1e-3
    assert min(errors, key=errors.get) == "central"
    assert errors["central"] < errors["sobel3"] < errors["sobel5"]


# Leading Taylor terms of each filter's slope error on a smooth field (texel units):
# derivative taps contribute c_d * f''' and smoothing taps c_s * (mixed third derivative).
TAYLOR = {"central": (1 / 6, 0.0), "sobel3": (1 / 6, 1 / 4), "scharr": (1 / 6, 3 / 16),
          "sobel5": (5 / 12, 1 / 2)}


@pytest.mark.parametrize("filter_name", normals.FILTERS)
def test_gaussian_bump_error_within_leading_truncation_term(filter_name):
    # The mean angular error must stay within 1.5x the mean of the leading-order truncation
    # term (the next terms are smaller by about 1/sigma^2 = 1 %), converted to an angle with
    # |d angle| <= s*N*|d slope| (the derivative of atan is at most 1).
    size, sigma, scale = 128, 10.0, 0.05
    height, (sx, sy), third = gaussian_field(size, sigma)
    truth = analytic_normals(sx, sy, scale, size, size)
    result = normals.from_height(height.astype(np.float32),
                                 NormalOptions(scale=scale, filter=filter_name))
    error = angle_between_deg(result, truth)
    c_d, c_s = TAYLOR[filter_name]
    slope_error = np.hypot(c_d * third["xxx"] + c_s * third["xyy"],
                           c_d * third["yyy"] + c_s * third["yxx"])
    bound = np.degrees(scale * size * slope_error)
    assert error.mean() <= 1.5 * bound.mean() + 1e-3
    assert np.isfinite(result).all()


def test_hemisphere_cap_central_differences_error_inside_the_rim():
    # z = sqrt(R^2 - r^2) (in height units scaled to [0, 1]); away from the rim (r < 0.7 R) the
    # slope is smooth and central differences should be within 0.5 degrees on average
    # (leading term h'''/6 ~ 1/R^2 relative slope error, R = 40 texels: ~0.1 %).
    size, radius, scale = 128, 40.0, 0.3
    row, col = np.mgrid[0:size, 0:size].astype(np.float64)
    dx, dy = col - size / 2, row - size / 2
    r2 = dx**2 + dy**2
    inside = r2 < radius**2
    height = np.where(inside, np.sqrt(np.clip(radius**2 - r2, 0, None)) / radius, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(np.clip(radius**2 - r2, 1e-12, None)) * radius
        truth = analytic_normals(-dx / root, -dy / root, scale, size, size)
    result = normals.from_height(height.astype(np.float32), NormalOptions(scale=scale))
    core = r2 < (0.7 * radius) ** 2
    error = angle_between_deg(result[core], truth[core])
    assert error.mean() < 0.5
    assert np.isfinite(result).all()


@pytest.mark.parametrize("filter_name", normals.FILTERS)
def test_linear_ramp_gives_the_exact_normal(filter_name):
    rows, cols, scale = 40, 50, 0.1
    slope_col, slope_row = 0.003, -0.002
    row, col = np.mgrid[0:rows, 0:cols]
    height = (0.5 + slope_col * col + slope_row * row).astype(np.float32)
    result = normals.from_height(height, NormalOptions(scale=scale, filter=filter_name,
                                                       edges="clamp"))
    expected = analytic_normals(np.full((rows, cols), slope_col), np.full((rows, cols), slope_row),
                                scale, rows, cols)
    interior = (slice(2, -2), slice(2, -2))  # the clamp edge flattens the outermost texels
    assert angle_between_deg(result[interior], expected[interior]).max() < 1e-3


@pytest.mark.parametrize("value", [0.0, 0.5, 1.0])
@pytest.mark.parametrize("filter_name", normals.FILTERS)
def test_constant_map_gives_exactly_up(value, filter_name):
    result = normals.from_height(np.full((17, 23), value, np.float32),
                                 NormalOptions(scale=3.0, filter=filter_name))
    assert np.array_equal(result, np.broadcast_to(np.float32([0, 0, 1]), result.shape))


@pytest.mark.parametrize("filter_name", normals.FILTERS)
def test_wrap_is_shift_equivariant(filter_name):
    rng = np.random.default_rng(3)
    height = rng.random((48, 40), dtype=np.float32)
    options = NormalOptions(scale=0.1, filter=filter_name)
    base = normals.from_height(height, options)
    shifted = normals.from_height(np.roll(height, (7, -11), axis=(0, 1)), options)
    # Every texel goes through the same arithmetic on the same neighbours: bit-exact.
    assert np.array_equal(shifted, np.roll(base, (7, -11), axis=(0, 1)))


def test_wrap_output_tiles_without_a_seam():
    # A periodic field: the normal across the wrap seam must equal the interior pattern, so the
    # map computed on a 2x2 tiling equals the tiling of the map.
    height, _, _ = sine_field(32, 32, 16.0, 32.0)
    height = height.astype(np.float32)
    single = normals.from_height(height, NormalOptions(scale=0.05))
    tiled = normals.from_height(np.tile(height, (2, 2)), NormalOptions(scale=0.025))
    # Twice the texels per UV unit: half the scale describes the same slopes per texel.
    np.testing.assert_allclose(tiled, np.tile(single, (2, 2, 1)), atol=1e-6)


def test_directx_differs_from_opengl_only_in_green():
    rng = np.random.default_rng(5)
    height = rng.random((20, 30), dtype=np.float32)
    gl = normals.from_height(height, NormalOptions(scale=0.1))
    dx = normals.from_height(height, NormalOptions(scale=0.1, convention="directx"))
    assert np.array_equal(dx[..., [0, 2]], gl[..., [0, 2]])
    assert np.array_equal(dx[..., 1], -gl[..., 1])


def test_green_points_toward_the_top_row_on_a_bump():
    # OpenGL convention: +Y = green = toward the top row (v up). On the upper slope of a bump
    # (rows above the centre) the surface faces up: green > 0 there; red > 0 on the right side.
    height, _, _ = gaussian_field(64, 6.0)
    result = normals.from_height(height.astype(np.float32), NormalOptions(scale=0.1))
    assert result[24, 32, 1] > 0.1 and result[40, 32, 1] < -0.1
    assert result[32, 40, 0] > 0.1 and result[32, 24, 0] < -0.1


def test_scale_from_depth_and_zero_scale():
    assert normals.scale_from_depth(0.02, 2.0) == pytest.approx(0.01)
    flat = normals.from_height(np.random.default_rng(1).random((8, 8), dtype=np.float32),
                               NormalOptions(scale=0.0))
    assert np.array_equal(flat[..., 2], np.ones((8, 8), np.float32))
    with pytest.raises(UsageError):
        normals.scale_from_depth(1.0, 0.0)


@pytest.mark.parametrize("bad", [dict(scale=-1.0), dict(scale=float("nan")), dict(filter="x"),
                                 dict(edges="mirror"), dict(convention="vulkan")])
def test_bad_options_are_usage_errors(bad):
    with pytest.raises(UsageError):
        NormalOptions(**bad)


def test_bad_height_shapes_are_usage_errors():
    with pytest.raises(UsageError, match="shape"):
        normals.from_height(np.zeros((4, 4, 3), np.float32))
    with pytest.raises(UsageError, match="empty"):
        normals.from_height(np.zeros((0, 4), np.float32))


def test_eight_bit_encoding_of_flat_texel_is_128_128_255():
    codes = normals.encode(np.float32([[[0, 0, 1]]]), 8)
    assert codes.tolist() == [[[128, 128, 255]]]


@settings(max_examples=40, deadline=None)
@given(arrays(np.float32, st.tuples(st.integers(1, 12), st.integers(1, 12)),
              elements=st.floats(-4, 4, width=32)),
       st.floats(0, 50), st.sampled_from(normals.FILTERS), st.sampled_from(normals.EDGES))
def test_normals_are_finite_unit_and_face_up(height, scale, filter_name, edges):
    result = normals.from_height(height, NormalOptions(scale=scale, filter=filter_name,
                                                       edges=edges))
    assert np.isfinite(result).all()
    np.testing.assert_allclose(np.linalg.norm(result, axis=-1), 1.0, atol=1e-5)
    assert (result[..., 2] > 0).all()
