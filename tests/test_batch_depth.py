"""batch: *_depth maps are converted as depth (height = 1 - value); --invert makes every map one;
--png-level reaches the outputs and the farm commands."""

import numpy as np
from click.testing import CliRunner

from surfmaps import batch
from surfmaps.cli.main import cli
from surfmaps.files import images


def bumps(size=32):
    y, x = np.mgrid[0:size, 0:size] / size
    return (0.5 + 0.3 * np.sin(2 * np.pi * x) * np.cos(2 * np.pi * y)).astype(np.float32)


def test_depth_maps_are_recognised_and_inverted(tmp_path):
    height = bumps()
    (tmp_path / "in").mkdir()
    images.write_image(tmp_path / "in" / "rock_height.png", height, bits=16)
    images.write_image(tmp_path / "in" / "stone_depth.png", 1.0 - height, bits=16)
    plan = batch.plan(tmp_path / "in", tmp_path / "out")
    jobs = {job.key: job for job in plan.jobs}
    assert set(jobs) == {"rock_height.png", "stone_depth.png"}
    assert jobs["stone_depth.png"].invert and not jobs["rock_height.png"].invert
    summary = batch.run(plan, jobs=1)
    assert summary.exit_code == 0
    rock = images.read_image(tmp_path / "out" / "rock_height_normal.png").pixels
    stone = images.read_image(tmp_path / "out" / "stone_depth_normal.png").pixels
    # h and 1 - (1 - h) round to 16-bit codes one step apart at most: one 8-bit normal code
    assert np.abs(rock - stone).max() <= 1.5 / 255


def test_invert_flag_and_png_level_reach_jobs_and_farm_lines(tmp_path):
    (tmp_path / "in").mkdir()
    images.write_image(tmp_path / "in" / "wall_disp.png", bumps(), bits=16)
    result = CliRunner().invoke(cli, ["batch", str(tmp_path / "in"), "-o", str(tmp_path / "out"),
                                      "--invert", "--png-level", "6", "--emit-commands"])
    assert result.exit_code == 0, result.output
    (line,) = result.stdout.strip().splitlines()
    assert "--invert" in line and "--png-level 6" in line
    plan = batch.plan(tmp_path / "in", tmp_path / "out",
                      batch.BatchOptions(invert=True, png_level=6))
    (job,) = plan.jobs
    assert job.invert and job.png_level == 6 and job.params(str(tmp_path / "out"))["invert"]
