"""Packing normal (RGB) + height (A): exact 16-bit round trips, 8-bit error at its bound."""

from __future__ import annotations

import numpy as np
import pytest

from surfmaps.errors import UsageError
from surfmaps.maps import normals, packing

from conftest import sine_field


def _maps(rows=64, cols=48, seed=0):
    height, _, _ = sine_field(rows, cols, 16.0, 12.0, amplitude=0.45)
    height = (height + 0.02 * np.random.default_rng(seed).random((rows, cols))).astype(np.float32)
    height = np.clip(height, 0, 1)
    return normals.from_height(height, normals.NormalOptions(scale=0.2)), height


@pytest.mark.parametrize("bits", [8, 16])
def test_pack_unpack_pack_is_bit_exact(bits):
    normal, height = _maps()
    packed = packing.pack(normal, height, bits=bits)
    assert packed.shape == height.shape + (4,)
    decoded_normal, decoded_height = packing.unpack(packed, renormalize=False)
    assert np.array_equal(packing.pack(decoded_normal, decoded_height, bits=bits), packed)


def test_sixteen_bit_renormalised_round_trip_moves_at_most_one_code():
    normal, height = _maps()
    packed = packing.pack(normal, height, bits=16)
    again = packing.pack(*packing.unpack(packed), bits=16)
    assert np.abs(again.astype(int) - packed.astype(int)).max() <= 1
    assert np.array_equal(again[..., 3], packed[..., 3])


def test_eight_bit_round_trip_is_stable():
    normal, height = _maps()
    packed = packing.pack(normal, height, bits=8)
    again = packing.pack(*packing.unpack(packed), bits=8)
    # Decoding renormalises, which can move a component across a rounding boundary by one code.
    assert np.abs(again.astype(int) - packed.astype(int)).max() <= 1
    assert np.array_equal(again[..., 3], packed[..., 3])


@pytest.mark.parametrize("bits", [8, 16])
def test_quantisation_error_within_its_bound(bits):
    # Each component is off by at most half a code: 0.5 / (2^b - 1) in [0, 1], i.e.
    # 1 / (2^b - 1) in [-1, 1]. The vector error is then at most sqrt(3) / (2^b - 1), and the
    # angle after renormalising at most asin of that. Heights: at most half a code.
    normal, height = _maps()
    packed = packing.pack(normal, height, bits=bits)
    report = packing.quantization_report(normal, height, packed, bits)
    top = 2**bits - 1
    angle_bound = np.degrees(np.arcsin(np.sqrt(3) / top))
    assert report.max_normal_error_deg <= angle_bound
    assert report.max_normal_error_deg > angle_bound / 10  # the bound is not vacuous
    assert report.max_height_error <= 0.5 / top + 1e-7
    assert report.max_height_error > 0.25 / top


def test_rgb_only_when_height_is_not_wanted():
    normal, _ = _maps()
    packed = packing.pack(normal, None, bits=8)
    assert packed.shape[2] == 3
    decoded, height = packing.unpack(packed)
    assert height is None and decoded.shape == normal.shape


def test_float_input_unpacks_like_codes():
    normal, height = _maps()
    packed = packing.pack(normal, height, bits=16)
    from_codes = packing.unpack(packed)
    from_floats = packing.unpack(packed.astype(np.float32) / 65535)
    np.testing.assert_allclose(from_floats[0], from_codes[0], atol=1e-6)
    np.testing.assert_allclose(from_floats[1], from_codes[1], atol=1e-7)


def test_shape_errors():
    normal, height = _maps()
    with pytest.raises(UsageError, match="does not match"):
        packing.pack(normal, height[:-1])
    with pytest.raises(UsageError):
        packing.pack(normal[..., :2], None)
    with pytest.raises(UsageError):
        packing.pack(normal, height, bits=12)


@pytest.mark.parametrize("bits", [8, 16])
@pytest.mark.parametrize("filter_name", normals.FILTERS)
def test_fused_height_to_packed_equals_pack_of_from_height(bits, filter_name, monkeypatch):
    monkeypatch.setattr(normals, "_BAND_TEXELS", 500)  # many bands, band edges everywhere
    _, height = _maps(rows=50, cols=37)
    options = normals.NormalOptions(scale=0.3, filter=filter_name, convention="directx")
    expected = packing.pack(normals.from_height(height, options), height, bits=bits)
    assert np.array_equal(packing.height_to_packed(height, options, bits=bits), expected)
    rgb = packing.height_to_packed(height, options, bits=bits, include_height=False)
    assert np.array_equal(rgb, expected[..., :3])


def test_banding_does_not_change_normals(monkeypatch):
    _, height = _maps(rows=40, cols=30)
    whole = normals.from_height(height, normals.NormalOptions(edges="clamp"))
    monkeypatch.setattr(normals, "_BAND_TEXELS", 64)
    assert np.array_equal(normals.from_height(height, normals.NormalOptions(edges="clamp")), whole)
