"""GGX specular over a fixed set of light/view pairs, and the per-texel fit of one GGX lobe
(normal and roughness) to a target: the ground truth's measure and surfmaps' rule of
surfmaps.maps.mip_chains (docs/mips.md, "Ground truth" and "The fit").

Normals are (..., 3) float32 unit vectors in tangent space (z up), roughness perceptual
(alpha = r²) in [MIN_ROUGHNESS, 1].
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from surfmaps.errors import UsageError

MIN_ROUGHNESS = 0.045
"""Perceptual roughness floor (alpha ≈ 0.002): below it a GGX lobe is sharper than float32
specular can average without overflow-sized peaks; Filament clamps to the same value."""

F0 = 0.04
"""Schlick Fresnel reflectance at normal incidence (a dielectric), used by every pair."""

_CHUNK = 1536  # texels per vectorised block: (N, K) temporaries of ~0.6 MB stay in cache (3-4x
# faster than 64 Ki-texel blocks, measured)


NORMAL_STEPS = (0.24, 0.12, 0.06, 0.03)
"""Compass-search step lengths of the normal fit (tangent-plane offsets, ≈ radians of tilt)."""
NORMAL_STEPS_LEVEL1 = (0.06, 0.03)
"""Level 1's shorter search: a 2 × 2 footprint's best lobe sits close to its mean normal, and
level 1 holds three quarters of a chain's texels (measured: the long search gains < 1 % there)."""

_TILTS = tuple(np.array(v, np.float32) for v in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0)))


def _normalize(vectors: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(vectors, axis=-1, keepdims=True)
    flat = np.array([0.0, 0.0, 1.0], np.float32)
    out = np.where(length > 1e-12, vectors / np.maximum(length, 1e-30), flat)
    return out.astype(np.float32)


def light_view_pairs() -> tuple[np.ndarray, np.ndarray]:
    """The fixed light/view pairs of the ground truth: (lights (K, 3), views (K, 3)) float64,
    unit vectors in tangent space (z up), K = 24.

    Views at elevations 75°, 45° and 20° and four azimuths each (90° apart, each ring turned
    30° from the last so no azimuth lines up with a map's rows); per view two lights: the mirror
    direction (the highlight's centre on a flat texel) and one 15° higher and 35° around (its
    flank), so the truth weighs both the peak and the spread of each lobe.
    """
    lights, views = [], []
    direction = _direction
    for ring, elevation in enumerate((75.0, 45.0, 20.0)):
        for j in range(4):
            azimuth = 90.0 * j + 30.0 * ring
            view = direction(elevation, azimuth)
            views += [view, view]
            lights += [direction(elevation, azimuth + 180.0),
                       direction(min(elevation + 15.0, 89.0), azimuth + 215.0)]
    return np.array(lights), np.array(views)


def fit_pairs() -> tuple[np.ndarray, np.ndarray]:
    """The pair set the ``surfmaps`` rule fits against: (lights (104, 3), views (104, 3)).

    72 structured pairs: views at elevations 80°, 60°, 40° and 20°, six azimuths each (60°
    apart, each ring turned 15°), each with three lights: the mirror direction and two flanks
    (12° higher and 20° around one way, 12° lower and 20° around the other). Then 32 random
    pairs drawn like ``held_out_pairs`` but from another seed (7). Fitting to more, and more
    varied, pairs than the 24 a level is scored on keeps the fit from tuning itself to the
    scoring set: measured on pairs neither set holds, the 72 structured pairs alone left one
    level of one map 1.4x worse than the best anchor, the 104 none
    (docs/mips.md, "Ground truth").
    """
    lights, views = [], []
    for ring, elevation in enumerate((80.0, 60.0, 40.0, 20.0)):
        for j in range(6):
            azimuth = 60.0 * j + 15.0 * ring
            view = _direction(elevation, azimuth)
            for le, la in ((elevation, azimuth + 180.0),
                           (min(elevation + 12.0, 88.0), azimuth + 200.0),
                           (max(elevation - 12.0, 5.0), azimuth + 160.0)):
                views.append(view)
                lights.append(_direction(le, la))
    extra_lights, extra_views = held_out_pairs(32, seed=7)
    return (np.concatenate([np.array(lights), extra_lights]),
            np.concatenate([np.array(views), extra_views]))


def held_out_pairs(count: int = 48, seed: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Pairs neither ``light_view_pairs`` nor ``fit_pairs`` contains, for checking that a fit
    did not tune itself to its pairs: (lights (count, 3), views (count, 3)) float64 unit.

    Views uniform in cos(elevation) ∈ [0.2, 1] (elevations 11.5° to 90°) and azimuth; each
    light the view's mirror direction plus a Gaussian offset of σ = 0.25 per component
    (reflected into the upper hemisphere, lifted by 0.1, renormalised), so the pairs sample
    highlights and their flanks at random. numpy's default_rng(seed): the same pairs on every
    machine.
    """
    rng = np.random.default_rng(seed)
    z = rng.uniform(0.2, 1.0, count)
    azimuth = rng.uniform(0.0, 2.0 * np.pi, count)
    s = np.sqrt(1.0 - z * z)
    views = np.stack([s * np.cos(azimuth), s * np.sin(azimuth), z], 1)
    lights = views * np.array([-1.0, -1.0, 1.0]) + rng.normal(0.0, 0.25, (count, 3))
    lights[:, 2] = np.abs(lights[:, 2]) + 0.1
    lights /= np.linalg.norm(lights, axis=1, keepdims=True)
    return lights, views


def _direction(elevation_deg: float, azimuth_deg: float) -> np.ndarray:
    e, a = np.radians(elevation_deg), np.radians(azimuth_deg)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


@dataclass(frozen=True)
class _Pairs:
    """Per-pair constants of the GGX evaluation: light L, view V, half vector H, Fresnel F."""

    light: np.ndarray
    view: np.ndarray
    half: np.ndarray
    fresnel: np.ndarray

    @classmethod
    def of(cls, lights: np.ndarray | None, views: np.ndarray | None) -> "_Pairs":
        if lights is None or views is None:
            lights, views = light_view_pairs()
        lights = np.asarray(lights, np.float64)
        views = np.asarray(views, np.float64)
        if lights.shape != views.shape or lights.ndim != 2 or lights.shape[1] != 3:
            raise UsageError("lights and views must both be (K, 3)")
        half = lights + views
        half /= np.maximum(np.linalg.norm(half, axis=1, keepdims=True), 1e-12)
        vh = np.clip(np.sum(views * half, axis=1), 0.0, 1.0)
        fresnel = F0 + (1.0 - F0) * (1.0 - vh) ** 5
        return cls(lights.astype(np.float32), views.astype(np.float32), half.astype(np.float32),
                   fresnel.astype(np.float32))

    def subset(self, block: slice) -> "_Pairs":
        return _Pairs(self.light[block], self.view[block], self.half[block], self.fresnel[block])


def _dot(normal: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """(N, 3) · (K, 3) -> (N, K), written out rather than through BLAS so that every element is
    rounded the same way whichever pairs are evaluated together (the truth of a map against
    itself is then exactly 0)."""
    out = normal[:, 0:1] * directions[:, 0]
    out += normal[:, 1:2] * directions[:, 1]
    out += normal[:, 2:3] * directions[:, 2]
    return out


def _cosines(normal: np.ndarray, pairs: _Pairs):
    """(N, 3) unit normals -> the roughness-free factors of the lobe, each (N, K) float32:
    (n·h)², n·l, n·v, (n·l)², (n·v)² and the weight F·(n·l)/(2π)·[n·l > 0 and n·v > 0]."""
    nl, nv, nh = (_dot(normal, pairs.light), _dot(normal, pairs.view), _dot(normal, pairs.half))
    visible = (nl > 0) & (nv > 0)
    nl = np.clip(nl, 1e-6, 1.0)
    nv = np.clip(nv, 1e-6, 1.0)
    weight = np.where(visible, pairs.fresnel * nl * np.float32(0.5 / np.pi), np.float32(0))
    nh = np.clip(nh, 0.0, 1.0)
    return nh * nh, nl, nv, nl * nl, nv * nv, weight


def _lobe(nh2, nl, nv, nl2, nv2, weight, roughness):
    """GGX specular D · V · F · (n·l) (``ggx_specular``) from ``_cosines`` factors (N, K) and a
    roughness (N, 1) or scalar; in place on its temporaries (the fit's inner loop)."""
    r = np.clip(np.asarray(roughness, np.float32), MIN_ROUGHNESS, 1.0)
    a2 = (r * r) ** 2
    one_minus = 1.0 - a2
    # D·V = a2 / (π d²) · 1 / (2 (n·l sqrt(...) + n·v sqrt(...))), d = (n·h)²(a2 − 1) + 1
    d = nh2 * (a2 - 1.0)
    d += 1.0
    d *= d
    g = nv2 * one_minus
    g += a2
    np.sqrt(g, out=g)
    g *= nl
    g2 = nl2 * one_minus
    g2 += a2
    np.sqrt(g2, out=g2)
    g2 *= nv
    g += g2
    g *= d
    np.divide(weight, g, out=g)
    g *= a2
    return g


def ggx_specular(normal: np.ndarray, roughness, lights=None, views=None) -> np.ndarray:
    """GGX (Trowbridge–Reitz) specular reflected toward each view, per light of unit irradiance.

    normal: (..., 3) unit tangent-space normals; roughness: perceptual r, scalar or (...)
    (alpha = r², floored at MIN_ROUGHNESS). lights, views: (K, 3) unit (default
    ``light_view_pairs``). Returns (..., K) float32:
    ``D(n·h) · V(n·l, n·v) · F(v·h) · (n·l)`` with ``D = α² / (π ((n·h)²(α² − 1) + 1)²)``,
    the height-correlated Smith visibility
    ``V = ½ / (n·l · sqrt((n·v)²(1 − α²) + α²) + n·v · sqrt((n·l)²(1 − α²) + α²))`` and
    Schlick's Fresnel with F0 = 0.04; 0 where the light or the view is below the texel's plane.
    """
    return _specular(normal, roughness, _Pairs.of(lights, views))


def _specular(normal, roughness, pairs: _Pairs) -> np.ndarray:
    normal = np.asarray(normal, np.float32)
    lead = normal.shape[:-1]
    flat = normal.reshape(-1, 3)
    r = np.broadcast_to(np.asarray(roughness, np.float32), lead).reshape(-1, 1)
    k = pairs.light.shape[0]
    out = np.empty((flat.shape[0], k), np.float32)
    chunk = max(256, _CHUNK * 104 // max(k, 1))  # about the fit's (N, K) block size
    for start in range(0, flat.shape[0], chunk):
        part = slice(start, start + chunk)
        out[part] = _lobe(*_cosines(flat[part], pairs), r[part])
    return out.reshape(lead + (pairs.light.shape[0],))


def _objective(cos, truth, roughness):
    """Σ_k |S_k − T_k| per texel: (N, 1)."""
    s = _lobe(*cos, roughness)
    s -= truth
    np.abs(s, out=s)
    return np.sum(s, axis=1, keepdims=True)


def _golden(cos, truth, lo, hi, iterations):
    """Golden-section search of the L1 objective over r in [lo, hi] (N, 1) per texel:
    (best r, its objective), the better of the two final interior points."""
    golden = np.float32((np.sqrt(5.0) - 1.0) / 2.0)
    c = hi - golden * (hi - lo)
    d = lo + golden * (hi - lo)
    fc, fd = _objective(cos, truth, c), _objective(cos, truth, d)
    for _ in range(iterations):
        left = fc < fd
        hi = np.where(left, d, hi)
        lo = np.where(left, lo, c)
        new_c = hi - golden * (hi - lo)
        new_d = lo + golden * (hi - lo)
        # The kept interior point is reused: one new evaluation per step.
        probe = np.where(left, new_c, new_d)
        fp = _objective(cos, truth, probe)
        c, d, fc, fd = (np.where(left, new_c, d), np.where(left, c, new_d),
                        np.where(left, fp, fd), np.where(left, fc, fp))
    left = fc < fd
    return np.where(left, c, d), np.where(left, fc, fd)


def _fit_r(cos, truth, start, grid, iterations):
    """Grid (plus ``start``) then golden section between the best grid point's neighbours."""
    n = truth.shape[0]
    grid_values = np.linspace(MIN_ROUGHNESS, 1.0, grid).astype(np.float32)
    step = np.float32(grid_values[1] - grid_values[0])
    best_r = np.full((n, 1), grid_values[0], np.float32)
    best_f = _objective(cos, truth, best_r)
    candidates = [np.full((n, 1), g, np.float32) for g in grid_values[1:]]
    if start is not None:
        candidates.append(np.clip(start, MIN_ROUGHNESS, 1.0).astype(np.float32))
    for r in candidates:
        f = _objective(cos, truth, r)
        better = f < best_f
        best_r = np.where(better, r, best_r)
        best_f = np.where(better, f, best_f)
    lo = np.maximum(best_r - step, MIN_ROUGHNESS)
    hi = np.minimum(best_r + step, 1.0)
    r, f = _golden(cos, truth, lo, hi, iterations)
    better = f < best_f
    return np.where(better, r, best_r), np.where(better, f, best_f)


def _halves(cos, truth, roughness):
    """The L1 objective split over the even and the odd pairs: (N, 2)."""
    s = _lobe(*cos, roughness)
    s -= truth
    np.abs(s, out=s)
    return np.stack([np.sum(s[:, 0::2], axis=1), np.sum(s[:, 1::2], axis=1)], axis=1)


def _fit_block(n, t, start, pairs, fit_normal, grid, iterations, normal_steps):
    """``fit_lobes`` on one block of texels: n (N, 3), t (N, K), start (N, 1) or None."""
    cos = _cosines(n, pairs)
    r, f = _fit_r(cos, t, start, grid, iterations)
    if not fit_normal:
        return n, r[:, 0]
    halves = _halves(cos, t, r)
    for step in normal_steps:
        for tilt in _TILTS:
            cand = _normalize(n + np.float32(step) * tilt)
            cos_c = _cosines(cand, pairs)
            # Each tilt with its own roughness (a tilt tested at the old roughness is often
            # refused, or taken too far: measured worse on held-out pairs).
            r_c, f_c = _golden(cos_c, t, np.maximum(r - 0.06, MIN_ROUGHNESS),
                               np.minimum(r + 0.06, 1.0), 3)
            # Kept only where it helps the even and the odd pairs alike: a tilt that buys its
            # gain from half of the pairs is tuning itself to them (held-out pairs got worse).
            h_c = _halves(cos_c, t, r_c)
            better = ((cand[:, 2:3] > 0.05) & (f_c < f)
                      & np.all(h_c <= halves, axis=1, keepdims=True))
            n = np.where(better, cand, n)
            r = np.where(better, r_c, r)
            f = np.where(better, f_c, f)
            halves = np.where(better, h_c, halves)
    r_c, f_c = _golden(_cosines(n, pairs), t, np.maximum(r - 0.02, MIN_ROUGHNESS),
                       np.minimum(r + 0.02, 1.0), 4)
    return n, np.where(f_c < f, r_c, r)[:, 0]


def run_blocks(run, starts, threads: int | None = None) -> None:
    """Call ``run(start)`` for each of ``starts`` on ``threads`` threads (default: every core;
    numpy releases the GIL in the work), in this thread when one suffices. Each call must write
    only its own block of the outputs."""
    starts = list(starts)
    threads = min(threads or os.cpu_count() or 1, len(starts))
    if threads <= 1:
        for first in starts:
            run(first)
        return
    with ThreadPoolExecutor(max_workers=threads) as pool:
        list(pool.map(run, starts))


def fit_lobes(normal: np.ndarray, truth: np.ndarray, start: np.ndarray | None = None,
              lights=None, views=None, *, fit_normal: bool = True, grid: int = 10,
              iterations: int = 10, normal_steps=NORMAL_STEPS,
              threads: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Per texel, the single GGX lobe (normal and perceptual roughness) that best matches the
    truth in L1 over the pairs: argmin Σ_k |S_k(n, r) − T_k|.

    normal (h, w, 3) unit: the footprint-mean normal, where the search starts; truth (h, w, K)
    (``ground_truth`` with the same lights and views); start (h, w) a roughness guess (the vMF
    value) added to the grid. Roughness: ``grid`` values evenly over [MIN_ROUGHNESS, 1] plus
    ``start``, then golden-section search (``iterations`` steps, the bracket shrinking by 0.618
    each) between the best grid point's neighbours. Normal (``fit_normal``): compass search,
    for each step length δ in ``normal_steps`` the four tilts ``normalize(n ± δ·x)``,
    ``normalize(n ± δ·y)``, each with its roughness re-searched within ±0.06 of the current
    one; a tilt is kept only where it lowers the texel's objective, and never below z = 0.05,
    so a texel's fitted error is never above the mean normal's own best; a last golden search
    within ±0.02 polishes the roughness. Returns (normal (h, w, 3) float32 unit, roughness
    (h, w) float32 in [MIN_ROUGHNESS, 1]). Vectorised over blocks of texels, the blocks spread
    over ``threads`` threads (default: every core).
    """
    pairs = _Pairs.of(lights, views)
    shape = truth.shape[:2]
    flat_n = normal.reshape(-1, 3).astype(np.float32)
    flat_t = truth.reshape(flat_n.shape[0], -1).astype(np.float32)
    flat_s = None if start is None else start.reshape(-1, 1).astype(np.float32)
    out_n = flat_n.copy()
    out_r = np.empty(flat_n.shape[0], np.float32)

    def run(first):
        part = slice(first, first + _CHUNK)
        n, r = _fit_block(flat_n[part], flat_t[part], None if flat_s is None else flat_s[part],
                          pairs, fit_normal, grid, iterations, normal_steps)
        out_n[part] = n
        out_r[part] = r

    run_blocks(run, range(0, flat_n.shape[0], _CHUNK), threads)
    return (_normalize(out_n).reshape(shape + (3,)),
            np.clip(out_r, MIN_ROUGHNESS, 1.0).reshape(shape))


def lobe_errors(normal: np.ndarray, roughness: np.ndarray, truth: np.ndarray, lights=None,
                views=None, *, block: int = 65536) -> np.ndarray:
    """Per texel L1 error of a lobe against its truth: ``Σ_k |S_k − T_k|`` as float64 (h, w),
    S = ``ggx_specular(normal, roughness)`` in float32 exactly as ``level_error`` evaluates it
    (the same elementwise arithmetic whatever the block), so summing this over texels and
    dividing by ``Σ T`` gives ``level_error``. normal (h, w, 3), roughness (h, w), truth
    (h, w, K); ``block`` texels at a time (memory)."""
    pairs = _Pairs.of(lights, views)
    shape = truth.shape[:2]
    flat_n = normal.reshape(-1, 3).astype(np.float32)
    flat_r = np.broadcast_to(np.asarray(roughness, np.float32), shape).reshape(-1)
    flat_t = truth.reshape(flat_n.shape[0], -1)
    out = np.empty(flat_n.shape[0], np.float64)
    for first in range(0, flat_n.shape[0], block):
        part = slice(first, first + block)
        spec = _specular(flat_n[part], flat_r[part], pairs).astype(np.float64)
        spec -= flat_t[part]
        out[part] = np.sum(np.abs(spec), axis=1, dtype=np.float64)
    return out.reshape(shape)


def fit_roughness(normal: np.ndarray, truth: np.ndarray, start: np.ndarray | None = None,
                  lights=None, views=None, *, grid: int = 10, iterations: int = 10) -> np.ndarray:
    """The roughness half of ``fit_lobes`` with the normal kept: (h, w) float32 perceptual
    roughness minimising Σ_k |S_k(normal, r) − T_k| per texel (grid, then golden section)."""
    return fit_lobes(normal, truth, start, lights, views, fit_normal=False, grid=grid,
                     iterations=iterations)[1]


def best_lobe_roughness(normal: np.ndarray, truth: np.ndarray, lights=None, views=None,
                        *, samples: int = 256) -> np.ndarray:
    """Reference for the fit: the best of ``samples`` evenly spaced roughness values per texel
    (exhaustive, mean normal kept): (h, w) float32. Slow; for measurements."""
    pairs = _Pairs.of(lights, views)
    flat_n = normal.reshape(-1, 3).astype(np.float32)
    flat_t = truth.reshape(flat_n.shape[0], -1).astype(np.float32)
    out = np.empty(flat_n.shape[0], np.float32)
    values = np.linspace(MIN_ROUGHNESS, 1.0, samples).astype(np.float32)
    for first in range(0, flat_n.shape[0], _CHUNK):
        part = slice(first, first + _CHUNK)
        cos = _cosines(flat_n[part], pairs)
        t = flat_t[part]
        best_f = np.full((t.shape[0], 1), np.inf, np.float32)
        best_r = np.zeros((t.shape[0], 1), np.float32)
        for value in values:
            f = _objective(cos, t, value)
            better = f < best_f
            best_r = np.where(better, value, best_r)
            best_f = np.where(better, f, best_f)
        out[part] = best_r[:, 0]
    return out.reshape(truth.shape[:2])
