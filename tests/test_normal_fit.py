"""fit_normal_settings: recover scale, invert and green convention from a supplied normal map."""


import numpy as np
import pytest

from surfmaps.files import images
from surfmaps.maps import normals
from surfmaps.maps.normal_fit import fit_normal_settings

from conftest import PEER_DATA, needs_peer_data

PARALLAX_CUBE = PEER_DATA / "bevy" / "parallax_cube"


def analytic_field(size=256):
    """h(u, v) = 0.5 + 0.2 sin(2πu) + 0.15 cos(4πv) at texel centres (v up), and its exact
    slopes (dh/du, dh/dv)."""
    u = (np.arange(size) + 0.5) / size
    v = 1.0 - (np.arange(size) + 0.5) / size
    uu, vv = np.meshgrid(u, v)
    height = 0.5 + 0.2 * np.sin(2 * np.pi * uu) + 0.15 * np.cos(4 * np.pi * vv)
    dh_du = 0.2 * 2 * np.pi * np.cos(2 * np.pi * uu)
    dh_dv = -0.15 * 4 * np.pi * np.sin(4 * np.pi * vv)
    return height.astype(np.float32), dh_du, dh_dv


def shipped_normal_map(dh_du, dh_dv, scale, convention):
    """The normal map another tool would ship: exact normals, 8-bit encoded, decoded again."""
    exact = np.stack([-scale * dh_du, -scale * dh_dv, np.ones_like(dh_du)], axis=-1)
    exact /= np.linalg.norm(exact, axis=-1, keepdims=True)
    if convention == "directx":
        exact[..., 1] *= -1
    return normals.decode(normals.encode(exact.astype(np.float32), 8))


@pytest.mark.parametrize("invert", [False, True])
@pytest.mark.parametrize("convention", ["opengl", "directx"])
def test_recovers_scale_invert_and_convention_of_an_analytic_map(invert, convention):
    height, dh_du, dh_dv = analytic_field()
    source = 1.0 - height if invert else height
    supplied = shipped_normal_map(dh_du, dh_dv, 0.03, convention)
    fit = fit_normal_settings(source, supplied)
    assert (fit.invert, fit.convention) == (invert, convention)
    # Central differences on a 256-texel period underestimate the slope by 1 - sinc ≈ 1e-4, and
    # 8-bit codes add zero-mean noise: 1 % is a wide margin that still catches a wrong model.
    assert fit.scale == pytest.approx(0.03, rel=0.01)
    # The remaining error is the 8-bit quantisation of the supplied map (half a code is about
    # 0.2° at these tilts).
    assert fit.mean_deg < 0.3
    wrong = [c for c in fit.candidates if (c.invert, c.convention) != (invert, convention)]
    assert min(c.mean_deg for c in wrong) > 5 * fit.mean_deg


def test_a_supplied_map_of_another_size_is_resized():
    height, _, _ = analytic_field(256)
    _, dh_du, dh_dv = analytic_field(128)
    fit = fit_normal_settings(height, shipped_normal_map(dh_du, dh_dv, 0.05, "opengl"))
    assert (fit.invert, fit.convention) == (False, "opengl")
    # Area-averaging a 128² map up to 256² blurs only the interpolation, not the slope level.
    assert fit.scale == pytest.approx(0.05, rel=0.02)


def test_a_constant_height_map_fits_scale_zero():
    _, dh_du, dh_dv = analytic_field(64)
    fit = fit_normal_settings(np.full((64, 64), 0.5, np.float32),
                              shipped_normal_map(dh_du, dh_dv, 0.05, "opengl"))
    assert fit.scale == 0.0
    assert np.isfinite([fit.mean_deg, fit.p95_deg, fit.max_deg]).all()


def test_non_finite_or_misshapen_normals_are_refused():
    height, _, _ = analytic_field(16)
    with pytest.raises(Exception, match="NaN or Inf"):
        fit_normal_settings(height, np.full((16, 16, 3), np.nan, np.float32))
    with pytest.raises(Exception, match=r"\(H, W, 3\)"):
        fit_normal_settings(height, np.zeros((16, 16), np.float32))


@needs_peer_data(PARALLAX_CUBE)
def test_bevy_depth_map_is_recognised_and_the_fit_is_what_the_pipeline_renders():
    source, _ = images.read_height(PARALLAX_CUBE / "cube_depth.png")
    shipped = normals.decode(images.read_image(PARALLAX_CUBE / "cube_normal.png").pixels[..., :3])
    fit = fit_normal_settings(source, shipped, filters=normals.FILTERS)
    # PROVENANCE.md: a depth map (white = deep) with an OpenGL-convention normal map.
    assert fit.invert and fit.convention == "opengl"

    def pipeline_error(scale):
        ours = normals.from_height(1.0 - source, normals.NormalOptions(scale=scale,
                                                                         filter=fit.filter))
        cosine = np.clip(np.sum(ours * shipped, axis=-1), -1.0, 1.0)
        return float(np.degrees(np.arccos(cosine)).mean())

    # The fit's internal model is the pipeline's own normal (float32 there, float64 here).
    assert pipeline_error(fit.scale) == pytest.approx(fit.mean_deg, abs=1e-3)
    # And it is a minimum of the mean angle over scale.
    assert pipeline_error(0.9 * fit.scale) > fit.mean_deg
    assert pipeline_error(1.1 * fit.scale) > fit.mean_deg


def test_info_normal_prints_the_fitted_settings(tmp_path):
    import json

    from click.testing import CliRunner

    from surfmaps.cli.main import cli

    height, dh_du, dh_dv = analytic_field(128)
    images.write_image(tmp_path / "rock_depth.png", 1.0 - height, bits=16)
    shipped = shipped_normal_map(dh_du, dh_dv, 0.04, "directx")
    images.write_image(tmp_path / "rock_normal.png", shipped * 0.5 + 0.5, bits=8)
    result = CliRunner().invoke(cli, ["info", str(tmp_path / "rock_depth.png"),
                                      "--normal", str(tmp_path / "rock_normal.png"), "--json"])
    assert result.exit_code == 0, result.output
    fit = json.loads(result.output)["normal_fit"]
    assert fit["invert"] is True and fit["convention"] == "directx"
    # At 128² the largest tilt is about 6 codes of the 8-bit file, so its rounding biases the
    # mean-angle optimum by ~1 %; 3 % still tells a right fit from a wrong one (the analytic
    # test above pins the accuracy at 1 %).
    assert fit["scale"] == pytest.approx(0.04, rel=0.03)
    human = CliRunner().invoke(cli, ["info", str(tmp_path / "rock_depth.png"),
                                     "--normal", str(tmp_path / "rock_normal.png")])
    assert "--convention directx" in human.output and "--invert" in human.output


def test_info_normal_names_a_one_channel_normal_map(tmp_path):
    from click.testing import CliRunner

    from surfmaps.cli.main import cli

    height, _, _ = analytic_field(16)
    images.write_image(tmp_path / "h.png", height, bits=8)
    result = CliRunner().invoke(cli, ["info", str(tmp_path / "h.png"), "--normal",
                                      str(tmp_path / "h.png")])
    assert result.exit_code == 1
    assert "h.png: a normal map needs 3 channels" in result.output


def non_separable_normals(size=128, convention="opengl"):
    """Exact normals of h = 0.1 sin(2πu) sin(2πv) + 0.05 sin(4πu + 2πv): d²h/dudv ≠ 0."""
    u = (np.arange(size) + 0.5) / size
    v = 1.0 - (np.arange(size) + 0.5) / size
    uu, vv = np.meshgrid(u, v)
    tau = 2 * np.pi
    dh_du = 0.1 * tau * np.cos(tau * uu) * np.sin(tau * vv) \
        + 0.05 * 2 * tau * np.cos(2 * tau * uu + tau * vv)
    dh_dv = 0.1 * tau * np.sin(tau * uu) * np.cos(tau * vv) \
        + 0.05 * tau * np.cos(2 * tau * uu + tau * vv)
    return shipped_normal_map(dh_du, dh_dv, 1.0, convention)


@pytest.mark.parametrize("convention", ["opengl", "directx"])
def test_green_check_tells_the_convention_of_a_non_separable_map(convention):
    from surfmaps.maps.normal_fit import check_green_convention

    check = check_green_convention(non_separable_normals(convention=convention))
    assert check.convention == convention
    # The right reading's curl is only the 8-bit rounding noise: orders below the wrong one's.
    assert (check.ratio < 0.05) if convention == "opengl" else (check.ratio > 20)


def test_green_check_gives_no_verdict_on_flat_or_separable_maps():
    from surfmaps.maps.normal_fit import check_green_convention

    flat = np.zeros((32, 32, 3), np.float32)
    flat[..., 2] = 1
    assert check_green_convention(flat) == check_green_convention(flat)
    assert check_green_convention(flat).convention is None
    assert check_green_convention(flat).ratio == 1.0
    _, dh_du, dh_dv = analytic_field(128)   # f(u) + g(v): zero curl under either reading
    separable = shipped_normal_map(dh_du, dh_dv, 0.05, "opengl")
    assert check_green_convention(separable).convention is None


@needs_peer_data(PARALLAX_CUBE)
def test_green_check_reads_bevy_normal_map_as_opengl():
    from surfmaps.maps.normal_fit import check_green_convention

    shipped = normals.decode(images.read_image(PARALLAX_CUBE / "cube_normal.png").pixels[..., :3])
    assert check_green_convention(shipped).convention == "opengl"
    assert check_green_convention(normals.flip_green(shipped)).convention == "directx"
