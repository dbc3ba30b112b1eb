"""--report-error without --json prints a short table with the numbers of the JSON report."""

from __future__ import annotations

import json
import re

import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli

from conftest import SAMPLES


def _run(*args):
    result = CliRunner().invoke(cli, [str(a) for a in args], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return result


@pytest.mark.parametrize("command,bits", [("pack", 8), ("pack", 16), ("normal", 8)])
def test_the_table_shows_the_json_numbers(tmp_path, command, bits):
    source = SAMPLES / "bricks_height.png"
    args = (command, source, "-o", tmp_path / "out.png", "--bits", bits, "--report-error")
    report = json.loads(_run(*args, "--json").stdout)["quantization"]
    table = _run(*args).stdout
    assert f"quantisation error ({bits}-bit codes)" in table
    number = r"([\d.]+(?:e[+-]\d+)?)"
    maximum, mean = (float(v) for v in re.search(rf"max {number}°\s+mean {number}°",
                                                 table).groups())
    # 4 significant digits are shown: relative error under 5e-4.
    assert maximum == pytest.approx(report["max_normal_error_deg"], rel=5e-4)
    assert mean == pytest.approx(report["mean_normal_error_deg"], rel=5e-4)
    # Rounding to the nearest code: at most half a code of height error (0 when the 16-bit
    # source's codes are kept).
    height = re.search(rf"height\s+max \S+\s+\({number} codes\)", table)
    if command == "pack":
        assert float(height.group(1)) <= 0.5 + 1e-3
    else:
        assert height is None  # a normal map carries no height


def test_float_output_says_there_is_no_quantisation(tmp_path):
    table = _run("normal", SAMPLES / "bricks_height.png", "-o", tmp_path / "n.exr", "--bits",
                 "float", "--report-error").stdout
    assert "quantisation error: none" in table


def test_without_the_flag_nothing_is_printed_on_stdout(tmp_path):
    assert _run("pack", SAMPLES / "bricks_height.png", "-o", tmp_path / "p.png").stdout == ""
