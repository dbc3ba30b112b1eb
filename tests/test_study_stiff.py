"""The stiff and extreme cases (surfmaps.study.stiff), one named test each: every case states
its expected robust behaviour and checks it on the CPU reference and the ground truth."""

import pytest

from surfmaps.study import stiff


@pytest.mark.parametrize("case", stiff.CASES, ids=[c.name for c in stiff.CASES])
def test_stiff_case(case):
    observed = case.check()
    assert observed.pop("passed"), f"{case.name}: expected {case.expected}; got {observed}"


def test_suite_names_are_unique_and_cover_the_issue_list():
    names = [c.name for c in stiff.CASES]
    assert len(names) == len(set(names))
    for required in ("view_vz_tiny", "view_vz_zero", "view_vz_negative", "straight_down",
                     "light_at_plane", "light_below_plane", "scale_zero", "scale_huge",
                     "bias_above_polygon", "steps_1", "steps_256", "constant_maps",
                     "nonfinite_texels", "degenerate_tbn", "ray_parallel_to_slope"):
        assert required in names


def test_run_suite_reports_instead_of_raising():
    rows = stiff.run_suite(names={"straight_down"})
    assert [r["name"] for r in rows] == ["straight_down"]
    assert rows[0]["passed"] is True
