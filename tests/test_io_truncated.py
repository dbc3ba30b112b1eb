"""A truncated file is an error, not an image: JPEG decoders pad a cut-off file and only warn."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import ImageReadError
from surfmaps.files import images


def _jpeg_bytes() -> bytes:
    """A real baseline JPEG of a smooth 128² gray height field (libjpeg through OpenCV)."""
    row, col = np.mgrid[0:128, 0:128]
    height = 127.5 + 100 * np.sin(2 * np.pi * col / 64) * np.cos(2 * np.pi * row / 32)
    ok, encoded = cv2.imencode(".jpg", height.astype(np.uint8), [cv2.IMWRITE_JPEG_QUALITY, 95])
    assert ok
    return encoded.tobytes()


@pytest.fixture
def jpegs(tmp_path):
    data = _jpeg_bytes()
    whole = tmp_path / "whole_height.jpg"
    cut = tmp_path / "cut_height.jpg"
    whole.write_bytes(data)
    cut.write_bytes(data[:len(data) // 2])  # the second half of the scan is missing
    return whole, cut


def test_an_intact_jpeg_reads(jpegs):
    whole, _ = jpegs
    image = images.read_image(whole)
    assert image.pixels.shape == (128, 128, 1) and image.bits == 8


def test_a_truncated_jpeg_is_a_read_error_naming_the_file(jpegs):
    _, cut = jpegs
    with pytest.raises(ImageReadError) as caught:
        images.read_image(cut)
    message = str(caught.value)
    assert message.startswith(str(cut)) and "corrupt or truncated" in message


def test_normal_refuses_it_and_writes_nothing(jpegs, tmp_path):
    _, cut = jpegs
    out = tmp_path / "n.png"
    result = CliRunner().invoke(cli, ["normal", str(cut), "-o", str(out)])
    assert result.exit_code == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"surfmaps: {cut}:")
    assert not out.exists()


def test_batch_reports_it_and_converts_the_rest(jpegs, tmp_path):
    out = tmp_path / "baked"
    result = CliRunner().invoke(cli, ["batch", str(jpegs[0].parent), "-o", str(out), "--json"])
    assert result.exit_code == 1
    jobs = {line["key"]: line for line in map(json.loads, result.stdout.splitlines())
            if line.get("type") == "job"}
    statuses = {key.split("/")[-1]: job["status"] for key, job in jobs.items()}
    assert statuses == {"whole_height.jpg": "done", "cut_height.jpg": "failed"}, statuses
