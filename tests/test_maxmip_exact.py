"""maxmip's exactness claim (issue 14): a ray flagged converged is the exact first hit.

Every answer is checked against tests/bilinear_oracle.py, a slow brute-force first hit written
independently of the ground truth and of the walk (pieces cut at every texel line, sampled
finely and at the parabola's vertex, bisected; float64). Errors are distances along the ray in
texels: |depth − depth_oracle| · |(dx, dy)|. The tolerance, 1e-3 texel, is the issue's; the
oracle itself agrees with the exact ground truth to ~1e-12 texel (asserted below), so any miss
above it is the walk's.

Fields (texel-frequency features the study's fields do not have): a 0/1 checkerboard (every
cell corner is a peak or a pit: a ray grazing a corner is the corner rule's case), an 8-bit
quantised ramp (terraces: plateau-grazing rays cannot skip cells), single-texel spikes, fBm
noise; square, non-square and non-power-of-two sizes.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from surfmaps.errors import InputError, NonFiniteError
from surfmaps.material.records import MAXMIP_ITERATIONS, Material
from surfmaps.reference import _maxmip_walk
from surfmaps.reference import maxmip as mm
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import ground_truth as gt
from surfmaps.select.measure import surface_map
from surfmaps.study.fields import checker, fbm, spikes  # the study's own exactness fields

from bilinear_oracle import first_hit_depth

TOLERANCE_TEXELS = 1e-3


def terrace(rows, cols):
    """An 8-bit quantised ramp along u: plateaus of ~cols/255 texels, constant along v."""
    ramp = np.arange(cols) / (cols - 1) * 0.999
    return np.tile((np.round(ramp * 255.0) / 255.0).astype(np.float32), (rows, 1))


FIELDS = {"checker": checker, "terrace": terrace, "spikes": spikes, "fbm": fbm}


def _pyramid(height, scale):
    return mm.pyramid_for(SurfaceSampler(surface_map(height, scale)))


def _rays_error(height, scale, x0, y0, dx, dy, **options):
    """(walk Traversal, error in texels against the oracle) for rays in texel coordinates."""
    walk = mm.traverse(_pyramid(height, scale), x0, y0, dx, dy, **options)
    oracle = first_hit_depth(np.ascontiguousarray(height[::-1], dtype=np.float64), x0, y0, dx, dy)
    return walk, np.abs(walk.depth - oracle) * np.hypot(dx, dy), oracle


def constructed_rays(shape, scale, elevation, offsets, azimuths, per=12, seed=0):
    """Rays entering at texel centres + ``offsets`` (0: centre, ½: edge or cell centre, (½, ½):
    cell centre; 2e-4: just off a corner line) in texel-centre coordinates, along exact axis
    or diagonal directions (dx = ±dy bit for bit) and those turned by ``jitter``."""
    rows, cols = shape
    rng = np.random.default_rng(seed)
    run = scale * cols / math.tan(math.radians(elevation))
    out = []
    for ox, oy in offsets:
        for azimuth in azimuths:
            base = rng.integers(0, [cols, rows], (per, 2)).astype(np.float64)
            a = math.radians(azimuth)
            c, s = math.cos(a), math.sin(a)
            if azimuth % 90 == 0:
                c, s = float(round(c)), float(round(s))
            elif azimuth % 45 == 0:
                c, s = math.copysign(math.sqrt(0.5), c), math.copysign(math.sqrt(0.5), s)
            out.append((base[:, 0] + ox, base[:, 1] + oy, np.full(per, run * c),
                        np.full(per, run * s * rows / cols)))
    return tuple(np.concatenate([o[k] for o in out]) for k in range(4))


OFFSETS = [(0.0, 0.0), (0.5, 0.0), (0.0, 0.5), (0.5, 0.5), (0.5002, 0.5002), (3e-4, 0.0),
           (0.5 + 2e-4, 0.5 - 2e-4)]
AZIMUTHS = [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0, 44.99, 135.01]


@pytest.mark.parametrize("name,shape,scale,elevation", [
    ("checker", (64, 64), 0.2, 1.5), ("checker", (48, 80), 0.2, 2.0),
    ("terrace", (64, 64), 0.2, 1.0), ("spikes", (64, 64), 0.5, 1.0),
    ("checker", (37, 50), 0.1, 5.0)])
def test_constructed_rays_on_centres_edges_and_corners(name, shape, scale, elevation):
    """Entries on texel centres, edges and corners (and 2e-4 texel off them), axis and
    diagonal azimuths: the rays the corner rule and the root slack got wrong (before issue 14
    (0.5002, 0.5002) diagonals on the checkerboard came back 1.41 texels short)."""
    height = FIELDS[name](*shape)
    x0, y0, dx, dy = constructed_rays(shape, scale, elevation, OFFSETS, AZIMUTHS)
    walk, error, _ = _rays_error(height, scale, x0, y0, dx, dy)
    assert walk.converged.all()
    assert error.max() <= TOLERANCE_TEXELS, (error.max(), np.argmax(error))


@pytest.mark.parametrize("name", ["checker", "spikes"])
def test_ground_truth_agrees_with_the_oracle_on_constructed_rays(name):
    """The study's ground truth on the same constructed rays (its own DDA and roots)."""
    shape, scale, elevation = (40, 40), 0.2, 2.0
    height = FIELDS[name](*shape)
    x0, y0, dx, dy = constructed_rays(shape, scale, elevation, OFFSETS, AZIMUTHS, per=6)
    rows, cols = shape
    uv = np.stack([(x0 + 0.5) / cols, (y0 + 0.5) / rows], axis=1)
    # the ground truth's view from the run: step_uv = (dx/W, dy/H) per unit depth
    step = np.stack([dx / cols, dy / rows], axis=1)
    hit = gt.first_crossing(height, uv, step, 1.0, -1.0, 0.0, 1.0, kind="enter")
    oracle = first_hit_depth(np.ascontiguousarray(height[::-1], dtype=np.float64), x0, y0, dx, dy)
    assert hit.resolved.all()
    error = np.abs(hit.s - oracle) * np.hypot(dx, dy)
    assert error.max() <= 1e-9


def _random_rays(shape, scale, elevation, n, seed):
    rows, cols = shape
    rng = np.random.default_rng(seed)
    uv = rng.random((n, 2))
    azimuth = rng.random(n) * 2.0 * math.pi
    run = scale / math.tan(math.radians(elevation))
    return (uv[:, 0] * cols - 0.5, uv[:, 1] * rows - 0.5, run * np.cos(azimuth) * cols,
            run * np.sin(azimuth) * rows)


@pytest.mark.parametrize("name,shape", [("checker", (64, 64)), ("terrace", (64, 64)),
                                        ("spikes", (48, 80)), ("fbm", (40, 56)),
                                        ("terrace", (33, 47))])
def test_random_rays_converged_means_exact(name, shape):
    """Random entries and azimuths, elevations 60°–0.5°, scales 0.01–0.5: every converged
    ray within 1e-3 texel of the oracle; not converged: at most 0.1 % at ≥ 1° and scale ≤ 0.2,
    1 % at 0.5° (measured: none, the budget covers every ray here); and no ray needs more
    iterations than its budget says (iteration_budget's bound, uncapped here)."""
    height = FIELDS[name](*shape)
    seed = 0
    for elevation, scale in ((60.0, 0.5), (20.0, 0.2), (5.0, 0.05), (2.0, 0.2), (1.0, 0.2),
                             (1.0, 0.01), (0.5, 0.5)):
        seed += 1
        x0, y0, dx, dy = _random_rays(shape, scale, elevation, 120, seed)
        walk, error, _ = _rays_error(height, scale, x0, y0, dx, dy)
        assert error[walk.converged].max(initial=0.0) <= TOLERANCE_TEXELS, (elevation, scale)
        allowed = 0.01 if elevation < 1.0 else 0.001
        assert (~walk.converged).mean() <= allowed, (elevation, scale)
        uncapped = _maxmip_walk.iteration_budget(_pyramid(height, scale), dx, dy, cap=1 << 40)
        assert (walk.iterations <= uncapped).all()


def test_budget_is_tight_enough_to_be_useful():
    """The budget is a bound, not a guess: about 2·(|dx| + |dy|) + 4·(W + H) cells, so a
    plateau-grazing ray on a 256² map at scale 0.5 and 0.5° (Λ ≈ 14,700 texels) fits the cap."""
    p = _pyramid(np.zeros((256, 256), np.float32), 0.5)
    run = 0.5 * 256 / math.tan(math.radians(0.5))
    budget = _maxmip_walk.iteration_budget(p, np.array([run / math.sqrt(2), 0.0]),
                                 np.array([run / math.sqrt(2), run]))
    assert (budget < MAXMIP_ITERATIONS).all()
    assert (budget <= 2.1 * (run * 1.5) + 4 * 512 + 64).all()


def test_out_of_budget_is_flagged_and_shallow():
    """A cap far below what the rays need: the rays that run out are flagged, lie above the
    exact hit (never through the surface), and every ray that is not flagged is exact."""
    height = terrace(64, 64)
    x0, y0, dx, dy = _random_rays((64, 64), 0.2, 1.0, 200, 9)
    walk, error, oracle = _rays_error(height, 0.2, x0, y0, dx, dy, max_iterations=40)
    assert (~walk.converged).any() and walk.converged.any()
    assert (walk.iterations[~walk.converged] == 40).all()
    assert (walk.depth[~walk.converged] <= oracle[~walk.converged] + 1e-12).all()
    assert error[walk.converged].max() <= TOLERANCE_TEXELS


def test_parallax_result_and_traced_rays_carry_the_flag():
    from surfmaps.reference import parallax
    from surfmaps.reference.quad import trace_rays

    height = checker(32, 32)
    surface = surface_map(height, 0.2)
    uv = np.random.default_rng(1).random((50, 2))
    e = math.radians(1.0)
    view = np.tile([0.6 * math.cos(e), 0.8 * math.cos(e), math.sin(e)], (50, 1))
    material = Material(name="m", method="maxmip", scale=0.2)
    traced = trace_rays(material, uv, view, surface)
    assert traced.converged.dtype == bool and traced.converged.all()
    few = mm.maxmip(uv, view, SurfaceSampler(surface), material, max_iterations=5)
    assert not few.converged.all()
    pom = parallax.pom(uv, view, SurfaceSampler(surface), Material(name="p", method="pom"))
    assert pom.converged is None  # no exactness claim


def test_nan_views_lights_and_texels_are_refused():
    from surfmaps.material.records import PointLight
    from surfmaps.reference import parallax
    from surfmaps.reference.quad import render_reference, trace_rays

    surface = surface_map(checker(16, 16), 0.1)
    uv = np.full((3, 2), 0.3)
    view = np.tile([0.0, 0.6, 0.8], (3, 1))
    view[1, 0] = np.nan
    for method in ("maxmip", "pom", "parallax", "relief"):
        material = Material(name="m", method=method, scale=0.1)
        with pytest.raises(InputError, match="view vectors"):
            trace_rays(material, uv, view, surface)
    with pytest.raises(InputError, match="NaN"):
        mm.maxmip(uv, view, SurfaceSampler(surface), Material(name="m", method="maxmip"))
    with pytest.raises(InputError, match="light position"):
        render_reference(Material(name="m", method="pom", shadows=True),
                         [PointLight(position=(np.nan, 0.0, 1.0))], surface_map=surface,
                         size=(8, 8))
    with pytest.raises(InputError, match="light"):
        parallax.soft_shadow(uv, np.full(3, 0.5), view, SurfaceSampler(surface),
                             Material(name="m", method="pom", shadows=True))
    bad = surface.copy()
    bad[2, 3, 3] = np.nan
    with pytest.raises(NonFiniteError, match="row 2, column 3"):
        SurfaceSampler(bad)
    with pytest.raises(NonFiniteError):
        trace_rays(Material(name="m", method="maxmip"), uv, np.tile([0, 0, 1.0], (3, 1)), bad)


def test_validate_threshold_on_the_flags():
    """validate.convergence: the share of covered pixels flagged not converged, GPU (study
    flag: 1, 0, −1 for no claim) and reference, against Tolerances.nonconverged_max."""
    from surfmaps.validate import Tolerances, convergence

    flag = np.ones((4, 50), np.float32)
    covered = np.ones((4, 50), bool)
    covered[0] = False
    flag[0, :10] = 0.0  # not covered: does not count
    failures = []
    assert convergence(flag, covered, np.ones(150, bool), Tolerances(), failures) == {
        "nonconverged_gpu": 0.0, "nonconverged_reference": 0.0}
    assert failures == []
    flag[1, 0] = 0.0
    reference = np.ones(150, bool)
    reference[:3] = False
    out = convergence(flag, covered, reference, Tolerances(), failures)
    assert out["nonconverged_gpu"] == pytest.approx(1 / 150)
    assert out["nonconverged_reference"] == pytest.approx(3 / 150)
    assert len(failures) == 2 and "did not converge" in failures[0]
    assert convergence(np.full((2, 2), -1.0), np.ones((2, 2), bool), None, Tolerances(),
                       []) == {"nonconverged_gpu": 0.0, "nonconverged_reference": 0.0}


@pytest.mark.parametrize("alpha_ratio", [5e-8, 1e-9, 1e-12, -5e-8, -1e-10])
@pytest.mark.parametrize("beta,gamma", [(1.0, -0.5), (0.3, -0.29), (2.0, -1e-3)])
def test_entry_root_of_a_nearly_flat_patch_is_the_exact_root(alpha_ratio, beta, gamma):
    """A nearly flat patch (|α| tiny next to |β| + |γ|): the walk's root is the quadratic's own,
    not the linear −γ/β (which is α·t²/β off: 1.9e-8 cell for the first case), to float64
    rounding. The exact root comes from decimal arithmetic at 50 digits, an independent
    evaluation of t = 2|γ| / (β + √(β² − 4αγ)) (the entry root for β > 0, γ < 0, either sign
    of α)."""
    from decimal import Decimal, getcontext

    from surfmaps.reference._maxmip_walk import entry_root

    alpha = alpha_ratio * (abs(beta) + abs(gamma))
    getcontext().prec = 50
    a, b, c = Decimal(alpha), Decimal(beta), Decimal(gamma)
    exact = float(-2 * c / (b + (b * b - 4 * a * c).sqrt()))
    root = float(entry_root(alpha, beta, gamma))
    # float64: a few ulps of a root ≤ 1 (the stable form has no cancellation here)
    assert abs(root - exact) <= 1e-15, (root, exact, root - exact)
