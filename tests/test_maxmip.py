"""The CPU maxmip traversal (surfmaps.reference.maxmip) against the study's exact ground truth."""

import numpy as np
import pytest

from surfmaps.errors import UsageError
from surfmaps.material.records import MAXMIP_ITERATIONS, Material
from surfmaps.reference import _maxmip_walk, methods, parallax
from surfmaps.reference.maxmip import maxmip
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import ground_truth as gt
from surfmaps.select import metrics
from surfmaps.select.measure import entry_grid, surface_map, view_vector
from surfmaps.study import fields

SIZE = 256
SCALE = 0.05
ELEVATIONS = (90.0, 45.0, 10.0, 5.0, 2.0, 1.0)


@pytest.fixture(scope="module", params=["smooth", "walls"])
def field(request):
    height = fields.make(request.param, SIZE)
    return request.param, height, SurfaceSampler(surface_map(height, SCALE))


def _run(height, sampler, elevation, azimuth, rays=64, **options):
    uv = entry_grid(rays, rays)
    v = view_vector(elevation, azimuth)
    view = np.tile(v, (len(uv), 1))
    material = Material(name="m", method="maxmip", scale=SCALE)
    result = maxmip(uv, view, sampler, material, **options)
    truth = gt.first_hit(height, uv, v, SCALE)
    return uv, view, material, result, truth


@pytest.mark.parametrize("azimuth", [0.0, 45.0])
def test_exact_and_no_tunnelling_down_to_one_degree(field, azimuth):
    # 64 × 64 rays, the study's default grid (a coarser grid aliases with the walls' period
    # and makes POM's fetch mean jump between 11 and 58 at 1°)
    name, height, sampler = field
    for elevation in ELEVATIONS:
        uv, view, material, result, truth = _run(height, sampler, elevation, azimuth)
        m = metrics.view_metrics(uv, result.uv, result.depth, truth, height.shape,
                                 fetches=result.fetches)
        assert m["nonfinite"] == 0
        assert m["valid_rays"] == len(uv)
        assert m["uv_error_texels"]["p95"] <= 0.5, (name, elevation)
        # exact up to float rounding (the corner rule is exact since issue 14)
        assert m["uv_error_texels"]["max"] <= 1e-3, (name, elevation)
        assert m["tunnelling_rate"] == 0.0
        if elevation <= 10.0:
            pom = parallax.pom(uv, view, sampler, Material(name="p", method="pom", scale=SCALE,
                                                          min_steps=128, max_steps=128))
            assert result.fetches.mean() < pom.fetches.mean(), (name, elevation)


@pytest.fixture(scope="module")
def deep_smooth():
    """The study's hardest view for the fetch gate: the smooth field at its deepest scale."""
    height = fields.make("smooth", SIZE)
    return SurfaceSampler(surface_map(height, 0.2))


@pytest.mark.parametrize("elevation", [2.0, 1.0])
@pytest.mark.parametrize("azimuth", [0.0, 45.0])
def test_fewer_fetches_than_pom_128_on_the_deepest_smooth_relief(deep_smooth, elevation,
                                                                 azimuth):
    """The issue's gate at its hardest views (scale 0.2, 1-2°: a ~1,500-2,900-texel run), the
    study's 64 × 64 rays: the texel cache keeps maxmip below POM-128 (measured 38.8 vs 39.8 at
    1°/45°, 28.6 vs 40.4 at 2°/45°; 66.0 and 48.4 before the cache)."""
    uv = entry_grid(64, 64)
    view = np.tile(view_vector(elevation, azimuth), (len(uv), 1))
    result = maxmip(uv, view, deep_smooth, Material(name="m", method="maxmip", scale=0.2))
    pom = parallax.pom(uv, view, deep_smooth, Material(name="p", method="pom", scale=0.2,
                                                       min_steps=128, max_steps=128))
    assert result.fetches.mean() < pom.fetches.mean()


def test_cache_reads_fewer_texels_than_cells_visited():
    """Fetches = distinct texel reads + 1: moving among siblings (their bounds are in the
    cached parent texel) reads nothing, so fetches <= cells visited + 1 and well below it."""
    from surfmaps.reference.maxmip import pyramid_for, traverse

    height = fields.make("smooth", 64)
    sampler = SurfaceSampler(surface_map(height, 0.1))
    p = pyramid_for(sampler)
    uv = entry_grid(16, 16)
    v = view_vector(2.0, 30.0)
    pv = v[:2] / v[2] * 0.1
    walk = traverse(p, uv[:, 0] * 64 - 0.5, uv[:, 1] * 64 - 0.5,
                    np.full(len(uv), -pv[0] * 64), np.full(len(uv), -pv[1] * 64))
    assert (walk.fetches >= 1).all() and (walk.fetches <= walk.iterations).all()
    assert walk.fetches.mean() < 0.8 * walk.iterations.mean()
    result = maxmip(uv, np.tile(v, (len(uv), 1)), sampler,
                    Material(name="m", method="maxmip", scale=0.1))
    assert (result.fetches == walk.fetches + 1).all()


def test_shader_constants_match_the_reference():
    """The walk's constants are written twice, here and in surfmaps.frag.glsl."""
    import re

    from surfmaps.render import shader_sources

    source = shader_sources.load_source(shader_sources.FRAGMENT_FILE)

    def define(name):
        return float(re.search(rf"#define {name} (\S+)", source).group(1))

    assert define("MAXMIP_CACHE_LEVELS") == _maxmip_walk.CACHE_LEVELS
    assert define("MAXMIP_START_DROP") == _maxmip_walk.START_LEVEL_DROP
    assert define("MAXMIP_CORNER_TEXELS") == _maxmip_walk.CORNER_TEXELS
    assert define("MAXMIP_ROOT_SLACK") == _maxmip_walk.ROOT_SLACK
    assert define("MAXMIP_ITERATIONS") == MAXMIP_ITERATIONS


def test_fetches_are_pyramid_reads_plus_the_final_fetch(field):
    _name, height, sampler = field
    uv = entry_grid(8, 8)
    view = np.tile([0.0, 0.0, 1.0], (len(uv), 1))
    result = maxmip(uv, view, sampler, Material(name="m", method="maxmip", scale=SCALE))
    # straight down the walk starts at level 0: one patch fetch, then the final surface fetch
    assert (result.fetches == 2).all()
    assert np.allclose(result.uv, uv)
    assert np.allclose(result.depth, 1.0 - gt.sample(height, uv), atol=1e-12)


def test_iteration_bound_falls_back_above_the_surface():
    height = fields.make("white", 64)
    sampler = SurfaceSampler(surface_map(height, 0.1))
    uv = entry_grid(16, 16)
    v = view_vector(1.0, 30.0)
    view = np.tile(v, (len(uv), 1))
    truth = gt.first_hit(height, uv, v, 0.1)
    result = maxmip(uv, view, sampler, Material(name="m", method="maxmip", scale=0.1),
                    max_iterations=12)
    assert np.isfinite(result.uv).all() and np.isfinite(result.depth).all()
    assert (result.fetches <= 13).all()
    # where it stopped early, the answer lies before the true hit (never through a wall)
    assert (result.depth <= truth.depth + 1e-12).all()
    assert (result.depth < truth.depth - 1e-9).any()


@pytest.mark.parametrize("value", [0.0, 0.5, 1.0])
def test_constant_maps(value):
    height = np.full((16, 16), value, dtype=np.float32)
    sampler = SurfaceSampler(surface_map(height, SCALE))
    uv = entry_grid(4, 4)
    view = np.tile(view_vector(3.0, 20.0), (len(uv), 1))
    result = maxmip(uv, view, sampler, Material(name="m", method="maxmip", scale=SCALE))
    assert np.allclose(result.depth, 1.0 - value)


@pytest.mark.slow
def test_grazing_and_degenerate_views_stay_finite():
    height = fields.make("smooth", 32)
    sampler = SurfaceSampler(surface_map(height, 1.0))
    uv = entry_grid(4, 4)
    for vz in (1.0, 1e-3, 1e-7, 0.0, -1e-3):
        view = np.tile([np.sqrt(max(0.0, 1 - vz * vz)), 0.0, vz], (len(uv), 1))
        for scale in (0.0, 1.0, 10.0):
            r = maxmip(uv, view, sampler, Material(name="m", method="maxmip", scale=scale))
            assert np.isfinite(r.uv).all() and np.isfinite(r.depth).all()
            assert ((r.depth >= 0) & (r.depth <= 1)).all()


def test_registered_and_rejects_clamp_edges():
    assert methods.METHOD_FUNCTIONS["maxmip"] is maxmip
    sampler = SurfaceSampler(np.zeros((8, 8, 4)), repeat=False)
    with pytest.raises(UsageError, match="wrap"):
        maxmip(np.zeros((1, 2)), np.array([[0.0, 0.0, 1.0]]), sampler,
               Material(name="m", method="maxmip"))


@pytest.mark.parametrize("shape", [(80, 96), (37, 50)])
def test_sizes_that_are_not_powers_of_two(shape):
    rng = np.random.default_rng(shape[0])
    height = np.clip(fields.make("smooth", 128)[:shape[0], :shape[1]]
                     + 0.05 * rng.random(shape), 0, 1).astype(np.float32)
    sampler = SurfaceSampler(surface_map(height, SCALE))
    uv = entry_grid(24, 24)
    for elevation, azimuth in ((45.0, 30.0), (5.0, 200.0), (1.0, 45.0)):
        v = view_vector(elevation, azimuth)
        view = np.tile(v, (len(uv), 1))
        result = maxmip(uv, view, sampler, Material(name="m", method="maxmip", scale=SCALE))
        truth = gt.first_hit(height, uv, v, SCALE)
        m = metrics.view_metrics(uv, result.uv, result.depth, truth, height.shape)
        assert m["uv_error_texels"]["max"] <= 1e-3 and m["tunnelling_rate"] == 0.0, elevation
