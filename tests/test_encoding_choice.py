"""measure_encodings / choose_bits: the error and size of 8- and 16-bit packed textures."""

import numpy as np
import pytest

from surfmaps.maps import normals
from surfmaps.maps.encoding_choice import choose_bits, lambert_render, measure_encodings


def bumpy(size=128):
    rng = np.random.default_rng(7)
    height = rng.random((size, size)).astype(np.float32)
    height = (height + np.roll(height, 1, 0) + np.roll(height, 1, 1)) / 3
    return normals.from_height(height, normals.NormalOptions(scale=0.02)), height


def worst_code_angle_deg(bits):
    """Upper bound of the angle between a unit normal and its decoded code: each component moves
    by at most half a code, 1/(2^bits - 1) in [-1, 1] units, so the vector moves by at most
    sqrt(3)/(2^bits - 1); renormalising a vector of length >= 1 - that keeps the angle below
    asin of the ratio."""
    step = np.sqrt(3) / ((1 << bits) - 1)
    return np.degrees(np.arcsin(step / (1 - step)))


def test_errors_sizes_and_similarity_per_depth():
    normal, height = bumpy()
    eight, sixteen = measure_encodings(normal, height)
    assert (eight.bits, sixteen.bits) == (8, 16)
    for cost in (eight, sixteen):
        assert 0 < cost.mean_normal_error_deg <= cost.p95_normal_error_deg \
            <= cost.max_normal_error_deg <= worst_code_angle_deg(cost.bits)
        assert cost.max_height_error <= 0.5 / ((1 << cost.bits) - 1) + 1e-7
        assert cost.file_bytes > 0 and cost.encode_seconds >= 0
    # 16 bits: 257x finer codes, so errors shrink by about that much, the file grows.
    assert sixteen.p95_normal_error_deg < eight.p95_normal_error_deg / 100
    assert sixteen.file_bytes > eight.file_bytes
    assert sixteen.ssim >= eight.ssim and 0.9 < eight.ssim <= 1.0


def test_choose_bits_takes_the_smallest_depth_within_tolerance():
    normal, height = bumpy(64)
    costs = measure_encodings(normal, height)
    eight = costs[0]
    assert choose_bits(costs, eight.p95_normal_error_deg).bits == 8
    assert choose_bits(costs, eight.p95_normal_error_deg * 0.5).bits == 16
    assert choose_bits(costs, 1e-9).bits == 16     # nothing meets it: the best there is
    with pytest.raises(Exception, match="degrees"):
        choose_bits(costs, float("nan"))


def test_flat_map_costs_nothing_and_renders_identically():
    flat = np.zeros((16, 16, 3), np.float32)
    flat[..., 2] = 1
    for cost in measure_encodings(flat, None):
        # (0, 0, 1) encodes as (128, 128, 255): 0.5 code off centre in x and y.
        assert cost.max_normal_error_deg <= worst_code_angle_deg(cost.bits)
        assert cost.max_height_error is None
        assert cost.ssim == pytest.approx(1.0, abs=1e-6)
    assert lambert_render(flat) == pytest.approx(np.sin(np.radians(45)))
