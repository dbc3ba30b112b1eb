"""The max pyramid (surfmaps.maps.pyramid) bounds the GL_LINEAR + GL_REPEAT field conservatively."""

import numpy as np
import pytest

from surfmaps.errors import UsageError
from surfmaps.maps import pyramid
from surfmaps.reference.sampling import bilinear


def _samples_of_cell(p: pyramid.MaxPyramid, level: int, row: int, col: int, rng, extra=64):
    """uvs covering cell (row, col) of ``level``: every texel centre of its footprint (where
    the bilinear maxima are: a patch peaks at a corner), its edges densely, random interior
    points. Footprints past 1 are sampled as they are (the sampler wraps)."""
    u0, u1, v0, v1 = p.footprint_uv(level, row, col)
    x0, x1, y0, y1 = p.cell_span(level, row, col)
    us = np.linspace(u0, u1, x1 - x0 + 1)
    vs = np.linspace(v0, v1, y1 - y0 + 1)
    grid = np.stack(np.meshgrid(us, vs), axis=-1).reshape(-1, 2)
    edge = np.linspace(0.0, 1.0, 33)
    edges = np.concatenate([
        np.stack([u0 + (u1 - u0) * edge, np.full_like(edge, v0)], 1),
        np.stack([u0 + (u1 - u0) * edge, np.full_like(edge, v1)], 1),
        np.stack([np.full_like(edge, u0), v0 + (v1 - v0) * edge], 1),
        np.stack([np.full_like(edge, u1), v0 + (v1 - v0) * edge], 1)])
    inside = np.stack([rng.uniform(u0, u1, extra), rng.uniform(v0, v1, extra)], 1)
    return grid, np.concatenate([grid, edges, inside])


def _check_conservative(height, rng):
    p = pyramid.build(height)
    for level in range(p.top + 1):
        rows, cols = p.level_shape(level)
        bound = p.levels[level]
        for r in range(rows):
            for c in range(cols):
                centres, points = _samples_of_cell(p, level, r, c, rng)
                values = bilinear(height, points)[:, 0]
                assert values.max() <= bound[r, c] + 1e-12, (level, r, c)
                # tight: the maximum is attained at a texel centre of the footprint
                assert bilinear(height, centres)[:, 0].max() == pytest.approx(bound[r, c],
                                                                              abs=1e-12)
    return p


def test_every_level_and_texel_bounds_its_bilinear_footprint():
    rng = np.random.default_rng(3)
    height = rng.random((16, 16))
    _check_conservative(height, rng)


def test_bound_holds_across_the_wrap_seam():
    rng = np.random.default_rng(5)
    height = np.zeros((8, 16))
    height[0, 15] = 1.0   # top-right texel: GL row 7, column 15, the corner of the seam cells
    height[4, 0] = 0.75   # left edge: its cell on the left lies across the u seam
    p = _check_conservative(height, rng)
    gl = height[::-1]
    # the cell whose right corners sit on column 0 (wrapped) sees the left-edge texel
    assert p.levels[0][3, 15] == 0.75
    # the seam cell at (row 7, column 15) has corners (7,15), (7,0), (0,15), (0,0)
    assert p.levels[0][7, 15] == 1.0 and p.levels[0][0, 15] == 0.0 and gl[7, 15] == 1.0
    assert p.levels[0][6, 15] == 1.0 and p.levels[0][7, 14] == 1.0 and p.levels[0][6, 14] == 1.0


def test_non_square_chain_halves_each_axis_down_to_one():
    p = pyramid.build(np.random.default_rng(1).random((4, 16)))
    assert [p.level_shape(k) for k in range(p.top + 1)] == [(4, 16), (2, 8), (1, 4), (1, 2),
                                                             (1, 1)]
    assert p.top + 1 == pyramid.level_count(16, 4)
    _check_conservative(np.random.default_rng(2).random((4, 16)), np.random.default_rng(0))


def test_single_texel_and_constant_maps():
    p = pyramid.build(np.full((1, 1), 0.25))
    assert p.top == 0 and p.levels[0][0, 0] == 0.25
    assert (p.corners == 0.25).all()
    p = pyramid.build(np.full((4, 4), 0.5))
    assert all((level == 0.5).all() for level in p.levels)


def test_corners_are_the_cell_patch():
    height = np.arange(16.0).reshape(4, 4) / 16
    p = pyramid.build(height)
    gl = height[::-1]
    assert tuple(p.corners[1, 2]) == (gl[1, 2], gl[1, 3], gl[2, 2], gl[2, 3])
    assert tuple(p.corners[3, 3]) == (gl[3, 3], gl[3, 0], gl[0, 3], gl[0, 0])


def test_codes_round_up_and_integer_pyramids_are_exact():
    rng = np.random.default_rng(4)
    height = rng.random((8, 8)).astype(np.float32)
    p = pyramid.build(height)
    codes = pyramid.to_codes(p, 16)
    assert codes.corners.dtype == np.uint16
    back = pyramid.as_float(codes)
    for level, original in zip(back.levels, p.levels):
        assert (level.astype(np.float64) >= original.astype(np.float64) - 1e-7).all()
        assert (codes.levels[0].astype(np.float64) / 65535 >= p.levels[0]).all()
    integer = pyramid.build(np.round(height * 65535).astype(np.uint16))
    assert integer.levels[-1].dtype == np.uint16
    assert integer.levels[-1][0, 0] == np.round(height * 65535).astype(np.uint16).max()


@pytest.mark.parametrize("shape", [(6, 10), (7, 5), (3, 1), (1, 9)])
def test_sizes_that_are_not_powers_of_two(shape):
    """The last cell of a level is shorter; the bound still holds everywhere, seam included."""
    rng = np.random.default_rng(sum(shape))
    height = rng.random(shape)
    height[0, -1] = 1.5  # the seam corner texel (GL row H−1, column W−1) is the maximum
    p = _check_conservative(height, rng)
    assert [p.level_shape(k) for k in range(p.top + 1)][-1] == (1, 1)
    assert p.top + 1 == pyramid.level_count(shape[1], shape[0])
    assert p.levels[1].shape == (-(-shape[0] // 2), -(-shape[1] // 2))


def test_rejects_bad_input():
    with pytest.raises(UsageError, match=r"\(H, W\)"):
        pyramid.build(np.zeros((4, 4, 3)))
    bad = np.zeros((4, 4))
    bad[1, 1] = np.nan
    with pytest.raises(UsageError, match="NaN"):
        pyramid.build(bad)


def test_texture_levels_match_gl_mip_sizes():
    p = pyramid.build(np.random.default_rng(0).random((8, 8)))
    levels = pyramid.texture_levels(p)
    assert [lv.shape for lv in levels] == [(8, 8, 4), (4, 4, 4), (2, 2, 4), (1, 1, 4)]
    # the max of every texel is its cell's bound (level 0: the corners' max)
    for texels, bound in zip(levels, p.levels):
        assert (texels.max(axis=2) == bound).all()


@pytest.mark.parametrize("shape", [(8, 8), (6, 10), (7, 5), (4, 16), (16, 4), (3, 1), (1, 9),
                                   (1, 1)])
def test_each_channel_is_its_childs_bound(shape):
    """Level k >= 1 texel (j, i), channel CHILD_CHANNEL[dy][dx] = the level k-1 bound of child
    (2i + dx, 2j + dy); a child past an odd count (or an axis already at 1) repeats its sibling
    at offset 0, so the channels' max is the cell's own bound."""
    p = pyramid.build(np.random.default_rng(sum(shape)).random(shape))
    levels = pyramid.texture_levels(p)
    for k in range(1, p.top + 1):
        child = p.levels[k - 1]
        rows, cols = p.level_shape(k)
        for j in range(rows):
            for i in range(cols):
                for dy in (0, 1):
                    for dx in (0, 1):
                        cj = 2 * j + dy if 2 * j + dy < child.shape[0] else 2 * j
                        ci = 2 * i + dx if 2 * i + dx < child.shape[1] else 2 * i
                        value = levels[k][j, i, pyramid.CHILD_CHANNEL[dy][dx]]
                        assert value == child[cj, ci], (k, j, i, dx, dy)
                assert levels[k][j, i].max() == p.levels[k][j, i]


def test_child_channels_by_hand():
    height = np.arange(16.0).reshape(4, 4)[::-1] / 16  # GL row j = j*4 + column, / 16
    p = pyramid.build(height)
    level1 = pyramid.texture_levels(p)[1]
    # child (0, 0) of level-1 texel (0, 0) is level-0 cell (0, 0): corners t[0,0], t[0,1],
    # t[1,0], t[1,1] -> max t[1,1] = 5/16; child (1, 0): cell (0, 1) -> t[1,2] = 6/16; ...
    assert tuple(level1[0, 0] * 16) == (5, 6, 9, 10)
    # the seam cell (row 3, column 3) wraps to t[0, 0]: its corners max is t[3, 3] = 15/16
    assert tuple(level1[1, 1] * 16) == (15, 15, 15, 15)


@pytest.mark.parametrize("shape", [(8, 8), (4, 16), (16, 4), (1, 1), (2, 1), (5, 7), (30, 3)])
def test_atlas_holds_every_level_at_its_offset(shape):
    height = np.random.default_rng(9).random(shape)
    p = pyramid.build(height)
    image = pyramid.atlas(p)
    assert image.shape[:2] == pyramid.atlas_shape(shape[1], shape[0])
    placed = np.zeros(image.shape[:2], dtype=bool)
    for k, level in enumerate(pyramid.texture_levels(p)):
        x, y = pyramid.atlas_offset(k, shape[1], shape[0])
        block = image[y:y + level.shape[0], x:x + level.shape[1]]
        assert (block == level).all()
        assert not placed[y:y + level.shape[0], x:x + level.shape[1]].any()  # no overlap
        placed[y:y + level.shape[0], x:x + level.shape[1]] = True
