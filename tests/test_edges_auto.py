"""--edges auto (the default of normal and pack): wrap a map that tiles, clamp one that does not
and say so, so a non-tiling map gets no border seam."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import UsageError
from surfmaps.files import images
from surfmaps.maps import normals, packing

from conftest import sine_field

SIZE = 64
SCALE = 0.05


def _ramp():
    """h = col / (W - 1): slope 1/(W-1) per texel everywhere, a jump of -1 across the wrap."""
    return np.tile(np.linspace(0.0, 1.0, SIZE, dtype=np.float32), (SIZE, 1))


def _tilt_deg(normal):
    return np.degrees(np.arccos(np.clip(normal[..., 2], -1, 1)))


def test_resolve_edges_follows_the_seam_test():
    periodic, _, _ = sine_field(SIZE, SIZE, SIZE / 2, SIZE / 4)
    auto = normals.NormalOptions(edges="auto")
    assert normals.resolve_edges(_ramp(), auto).edges == "clamp"
    assert normals.resolve_edges(periodic.astype(np.float32), auto).edges == "wrap"
    explicit = normals.NormalOptions(edges="wrap")
    assert normals.resolve_edges(_ramp(), explicit) is explicit  # a given choice is kept


def test_library_entry_points_resolve_auto_and_bands_refuse_it():
    auto = normals.NormalOptions(edges="auto")
    clamp = normals.NormalOptions(edges="clamp")
    ramp = _ramp()
    assert np.array_equal(normals.from_height(ramp, auto), normals.from_height(ramp, clamp))
    assert np.array_equal(packing.height_to_packed(ramp, auto),
                          packing.height_to_packed(ramp, clamp))
    with pytest.raises(UsageError, match="resolved"):
        normals.band_normals(ramp, 0, 4, auto)


def _normal(tmp_path, height, *extra):
    source = tmp_path / "h.png"
    images.write_image(source, height, bits=16)
    out = tmp_path / f"n{len(list(tmp_path.iterdir()))}.png"
    result = CliRunner().invoke(cli, ["normal", str(source), "-o", str(out), "--bits", "16",
                                      "--scale", str(SCALE), "--json", *extra],
                                catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return result, normals.decode(images.read_image(out).pixels), out.read_bytes()


def test_a_ramp_is_clamped_with_a_warning_and_has_no_border_seam(tmp_path):
    result, auto, auto_bytes = _normal(tmp_path, _ramp())
    report = json.loads(result.stdout)
    assert report["options"]["edges"] == "clamp"
    assert any("does not tile" in w and "edges clamped" in w for w in report["warnings"])
    human = CliRunner().invoke(cli, ["normal", str(tmp_path / "h.png"), "-o",
                                     str(tmp_path / "human.png")], catch_exceptions=False)
    assert "warning:" in human.stderr and "does not tile" in human.stderr
    _, _, clamp_bytes = _normal(tmp_path, _ramp(), "--edges", "clamp")
    assert auto_bytes == clamp_bytes
    # Inside, the exact tilt of the ramp: atan(scale * W * slope), slope = 1/(W-1) per texel.
    exact = np.degrees(np.arctan(SCALE * SIZE / (SIZE - 1)))
    tilt = _tilt_deg(auto)
    # 16-bit codes hold each component to 0.5/65535: far under 0.01° at this tilt.
    assert np.abs(tilt[:, 1:-1] - exact).max() < 0.01
    # Clamped borders see half the difference (one-sided step / 2): less tilt, never more.
    assert (tilt[:, [0, -1]] <= exact + 0.01).all()
    _, wrapped, _ = _normal(tmp_path, _ramp(), "--edges", "wrap")
    assert (_tilt_deg(wrapped)[:, [0, -1]] > 3 * exact).all()  # the seam auto avoids


def test_a_tiling_map_is_wrapped_without_a_word(tmp_path):
    periodic, _, _ = sine_field(SIZE, SIZE, SIZE / 2, SIZE / 4)
    height = periodic.astype(np.float32)
    result, _, auto_bytes = _normal(tmp_path, height)
    report = json.loads(result.stdout)
    assert report["options"]["edges"] == "wrap" and not report["warnings"]
    _, _, wrap_bytes = _normal(tmp_path, height, "--edges", "wrap")
    assert auto_bytes == wrap_bytes
