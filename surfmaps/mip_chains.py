"""Normal + roughness mip chains that keep the far look, checked against a ground truth.

A GPU that minifies a normal map reads a mip level whose texel stands for a whole footprint of
full-resolution texels. Averaging the normals there shortens them and loses their spread; the
spread has to reappear as roughness or distant relief looks plastic (or sparkles). This module
builds every level of both chains and measures each level against what the footprint really
reflects (docs/mips.md states the rules, the anchors and the results).

Conventions (docs/conventions.md): normals (H, W, 3) float32, unit, z > 0, tangent space;
roughness is glTF's *perceptual* roughness r in [0, 1] (the stored value; the GGX width is
``alpha = r²``), floored at ``MIN_ROUGHNESS``.

Level sizes and footprints
--------------------------
Level i is ``max(1, H >> i) × max(1, W >> i)`` (floor halving, as OpenGL, Vulkan and KTX2
size their levels) down to 1 × 1: ``floor(log2(max(H, W))) + 1`` levels, any size, square or
not, power of two or not. The footprint of level-i texel (row y, column x) is its own square of
texture space: base rows ``[y·H/h_i, (y+1)·H/h_i)`` × columns ``[x·W/w_i, (x+1)·W/w_i)``, in
continuous texel units. Where an odd size makes a boundary fall inside a base texel, that texel
counts with the fraction of it that lies inside (area weights: 5 → 2 gives each level-1
texel 2½ base texels, the middle one split half and half). Every footprint lies inside the
map, so the chain is the same whether the map wraps or clamps: the edge mode decides only how
the GPU blends neighbouring texels of one level when it samples, not what a texel stands for.

Ground truth (the issue's definition)
-------------------------------------
For a fixed set of K light/view pairs (``light_view_pairs``, K = 24), the GGX specular of a
level texel should equal the footprint average (area weights as above) of the full-resolution
texels' GGX specular, each with its own normal and base roughness (``ggx_specular``). A level's
error is the relative L1 difference ``Σ_texels Σ_k |S_k − T_k| / Σ_texels Σ_k T_k`` between
the specular S of its own normal + roughness and that truth T (``level_error``).

Rules (``RULES``)
-----------------
Every rule keeps the renormalised footprint-mean normal; they differ in roughness. With
``ρ = |mean normal|`` (≤ 1) and the vMF concentration ``κ = (3ρ − ρ³) / (1 − ρ²)``
(Banerjee et al.'s approximation, as all anchors use), and ``r̄`` the footprint mean of the
base roughness:

- ``renormalize``: ``r = r̄`` (what nvcompress and basisu do).
- ``filament_source``: ``r = sqrt(r̄² + 2/κ)`` (Filament's roughness-prefilter, current source).
- ``filament_released``: ``r = sqrt(r̄² + min(1/(2κ), 0.04))`` (the released tool: variance
  ``1/(4κ)``, doubled, capped at ``0.2²``).
- ``hdrp``: on ``alpha = r²``: ``alpha = sqrt(min(ᾱ² + 1/(2κ), 1))`` (Unity HDRP's texture
  normal filtering, variance ``1/(4κ)`` doubled, on the GGX alpha; no cap here).
- ``godot``: ``r = sqrt(r̄² + min(0.75/κ, 0.16))`` (Godot's roughness-from-normal import:
  variance ``1/(4κ)``, tripled, capped at ``0.4²``).
- ``surfmaps``: per texel, the single GGX lobe (normal and roughness) that minimises that
  texel's own L1 error against the truth on the 104 ``fit_pairs`` (not the 24 it is scored
  on), found offline (``fit_lobes``): a roughness grid that includes the vMF (Filament source)
  value, golden-section search inside the best grid bracket, then a compass search of the
  normal from the footprint mean, each tilt kept only where it helps the even and the odd
  pairs alike.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from surfmaps.errors import ImageFormatError, UsageError

MIN_ROUGHNESS = 0.045
"""Perceptual roughness floor (alpha ≈ 0.002): below it a GGX lobe is sharper than float32
specular can average without overflow-sized peaks; Filament clamps to the same value."""

F0 = 0.04
"""Schlick Fresnel reflectance at normal incidence (a dielectric), used by every pair."""

RULES = ("surfmaps", "renormalize", "filament_source", "filament_released", "hdrp", "godot")
ANCHOR_RULES = RULES[1:]

_CHUNK = 1536  # texels per vectorised block: (N, K) temporaries of ~0.6 MB stay in cache (3-4x
# faster than 64 Ki-texel blocks, measured)


# ---------------------------------------------------------------------------------------------
# Sizes and footprints


def level_sizes(height: int, width: int) -> list[tuple[int, int]]:
    """(h_i, w_i) of every level, level 0 = (height, width), down to (1, 1): floor halving,
    ``max(1, n >> i)`` (module doc). UsageError for a size below 1."""
    if height < 1 or width < 1:
        raise UsageError(f"map size must be at least 1 x 1 (got {width} x {height})")
    count = int(max(height, width)).bit_length()  # floor(log2(n)) + 1
    return [(max(1, height >> i), max(1, width >> i)) for i in range(count)]


def _integral(values: np.ndarray, axis: int) -> np.ndarray:
    """The float64 running integral of ``values`` along ``axis`` with a leading 0, moved to
    axis 0: shape (n + 1, ...)."""
    moved = np.moveaxis(values, axis, 0)
    integral = np.zeros((moved.shape[0] + 1,) + moved.shape[1:], np.float64)
    np.cumsum(moved, axis=0, dtype=np.float64, out=integral[1:])
    return integral


def _gather(integral: np.ndarray, values0: np.ndarray, n_out: int) -> np.ndarray:
    """Area-weighted footprint means along axis 0 from its running integral: output j is the
    mean of the piecewise constant ``values0`` (axis 0 of length n) over
    ``[j·n/n_out, (j+1)·n/n_out)`` (module doc), each output O(1) whatever its width."""
    n = values0.shape[0]
    if n_out == n:
        return values0.astype(np.float64)
    # Boundaries j·n/n_out as exact integer ratios: whole part and fraction.
    scaled = np.arange(n_out + 1, dtype=np.int64) * n
    whole = scaled // n_out
    frac = (scaled - whole * n_out) / n_out
    inside = np.minimum(whole, n - 1)
    shape = (-1,) + (1,) * (values0.ndim - 1)
    at = integral[whole] + frac.reshape(shape) * values0[inside].astype(np.float64)
    return (at[1:] - at[:-1]) * (n_out / n)


def footprint_means(values: np.ndarray, sizes) -> list[np.ndarray]:
    """Footprint means of a per-texel quantity for several levels at once.

    values: (H, W) or (H, W, C), any real dtype. sizes: the (h, w) of each level wanted
    (``level_sizes``). Returns float64 (h, w[, C]) per size: each level texel's area-weighted
    mean over its footprint (module doc, "Level sizes and footprints"), exact for constants
    (the weights sum to 1). Where a level is exactly half the one before (both sizes even),
    its means are the 2 × 2 means of that level's (the footprints nest); elsewhere they come
    from the base map's running integrals, taken once for all sizes.
    """
    rows_integral = None
    out = []
    prev, prev_size = values, values.shape[:2]
    for h, w in sizes:
        if prev_size == (2 * h, 2 * w):
            # Exact halving: the footprint is the union of four footprints of the level
            # above (or four base texels), so its mean is theirs; 4x cheaper than the integral.
            shape = (h, 2, w, 2) + prev.shape[2:]
            means = prev.reshape(shape).mean(axis=(1, 3), dtype=np.float64)
        else:
            if rows_integral is None:
                rows_integral = _integral(values, 0)
            rows = _gather(rows_integral, values, h)  # (h, W, ...)
            cols = np.moveaxis(rows, 1, 0)
            means = np.moveaxis(_gather(_integral(rows, 1), cols, w), 0, 1)
        out.append(means)
        prev, prev_size = means, (h, w)
    return out


def footprint_mean(values: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """``footprint_means`` for one level: float64 (h, w[, C])."""
    return footprint_means(values, [size])[0]


# ---------------------------------------------------------------------------------------------
# GGX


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


# ---------------------------------------------------------------------------------------------
# Inputs


def unit_normals(normal: np.ndarray, *, encoded: bool = False,
                 what: str = "normal map") -> np.ndarray:
    """(H, W, 3) float32 unit normals from a normal map: vectors, normalised (``encoded``
    False), or texture values in [0, 1] as ``io.read_image`` returns them (``encoded`` True:
    ``n = normalize(2c − 1)``, docs/conventions.md §8). RGB or RGBA (the A of a packed map is
    ignored). A zero vector becomes (0, 0, 1). ImageFormatError for a shape other than
    (H, W, 3|4) or non-finite values."""
    normal = np.asarray(normal)
    if normal.ndim != 3 or normal.shape[2] not in (3, 4):
        raise ImageFormatError(f"{what} must be (H, W, 3) or (H, W, 4), got {normal.shape}")
    rgb = normal[..., :3].astype(np.float32)
    if not np.all(np.isfinite(rgb)):
        raise ImageFormatError(f"{what} holds NaN or Inf")
    if encoded:
        rgb = rgb * np.float32(2.0) - np.float32(1.0)
    return _normalize(rgb)


def _normalize(vectors: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(vectors, axis=-1, keepdims=True)
    flat = np.array([0.0, 0.0, 1.0], np.float32)
    out = np.where(length > 1e-12, vectors / np.maximum(length, 1e-30), flat)
    return out.astype(np.float32)


def roughness_map(roughness, shape: tuple[int, int], *, what: str = "roughness") -> np.ndarray:
    """(H, W) float32 perceptual roughness in [MIN_ROUGHNESS, 1] from a constant, an (H, W) map
    or an (H, W, C ≥ 2) texture whose G channel holds it (glTF's metallicRoughness / ORM).
    UsageError for a constant outside [0, 1]; ImageFormatError for a map of another size or
    non-finite values."""
    if np.ndim(roughness) == 0:
        value = float(roughness)
        if not (0.0 <= value <= 1.0):
            raise UsageError(f"{what} must be in [0, 1] (got {value})")
        return np.full(shape, max(value, MIN_ROUGHNESS), np.float32)
    array = np.asarray(roughness)
    if array.ndim == 3:
        if array.shape[2] < 2:
            array = array[..., 0]
        else:
            array = array[..., 1]
    if array.shape != tuple(shape):
        raise ImageFormatError(f"{what} map is {array.shape[1]} x {array.shape[0]}, the normal "
                               f"map {shape[1]} x {shape[0]}: they must match")
    array = array.astype(np.float32)
    if not np.all(np.isfinite(array)):
        raise ImageFormatError(f"{what} map holds NaN or Inf")
    return np.clip(array, MIN_ROUGHNESS, 1.0)


# ---------------------------------------------------------------------------------------------
# The chain


@dataclass
class Level:
    """One level: normal (h, w, 3) float32 unit, roughness (h, w) float32 perceptual, and the
    footprint facts the rules read: mean_length (h, w) = |mean of the unit normals| and
    mean_roughness (h, w) = the footprint mean of the base roughness (alpha_mean of alpha)."""

    normal: np.ndarray
    roughness: np.ndarray
    mean_length: np.ndarray
    mean_roughness: np.ndarray
    mean_alpha: np.ndarray

    @property
    def size(self) -> tuple[int, int]:
        return self.roughness.shape


def footprint_levels(normal: np.ndarray, roughness: np.ndarray) -> list[Level]:
    """Every level's renormalised mean normal and footprint facts, roughness = the mean base
    roughness (the ``renormalize`` rule). normal (H, W, 3) unit float32, roughness (H, W)."""
    sizes = level_sizes(*roughness.shape)
    ones = np.ones(sizes[0], np.float32)
    levels = [Level(normal.copy(), roughness.copy(), ones, roughness.copy(),
                    roughness * roughness)]
    stacked = np.concatenate([normal, roughness[..., None], (roughness * roughness)[..., None]],
                             axis=2)
    for size, means in zip(sizes[1:], footprint_means(stacked, sizes[1:])):
        mean = means[..., :3]
        length = np.linalg.norm(mean, axis=-1)
        mean_r = means[..., 3].astype(np.float32)
        mean_a = means[..., 4].astype(np.float32)
        levels.append(Level(_normalize(mean.astype(np.float32)), mean_r.copy(),
                            np.minimum(length, 1.0).astype(np.float32), mean_r, mean_a))
    return levels


def _kappa(length: np.ndarray) -> np.ndarray:
    """vMF concentration from the mean normal length, ``(3ρ − ρ³)/(1 − ρ²)``; +inf at ρ = 1."""
    rho = np.clip(length.astype(np.float64), 0.0, 1.0)
    with np.errstate(divide="ignore"):
        kappa = np.where(rho < 1.0, (3.0 * rho - rho ** 3) / np.maximum(1.0 - rho * rho, 0.0),
                         np.inf)
    return np.maximum(kappa, 1e-6)


def anchor_roughness(rule: str, level: Level) -> np.ndarray:
    """(h, w) float32 perceptual roughness of one anchor rule (module doc, "Rules") for a level."""
    kappa = _kappa(level.mean_length)
    r = level.mean_roughness.astype(np.float64)
    if rule == "renormalize":
        out = r
    elif rule == "filament_source":
        out = np.sqrt(r * r + 2.0 / kappa)
    elif rule == "filament_released":
        out = np.sqrt(r * r + np.minimum(0.5 / kappa, 0.04))
    elif rule == "hdrp":
        alpha = level.mean_alpha.astype(np.float64)
        out = np.sqrt(np.sqrt(np.minimum(alpha * alpha + 0.5 / kappa, 1.0)))
    elif rule == "godot":
        out = np.sqrt(r * r + np.minimum(0.75 / kappa, 0.16))
    else:
        raise UsageError(f"unknown mip rule {rule!r} (one of {', '.join(RULES)})")
    return np.clip(out, MIN_ROUGHNESS, 1.0).astype(np.float32)


def ground_truth(normal: np.ndarray, roughness: np.ndarray, sizes, lights=None, views=None,
                 *, pair_block: int = 4) -> list[np.ndarray]:
    """The truth of each level in ``sizes``: (h, w, K) float32 footprint means of the base
    texels' ``ggx_specular`` (their own normal and base roughness). Works through the pairs
    ``pair_block`` at a time, so memory stays at about H·W·pair_block·8 bytes."""
    pairs = _Pairs.of(lights, views)
    k = pairs.light.shape[0]
    truths = [np.empty(size + (k,), np.float32) for size in sizes]
    for first in range(0, k, pair_block):
        block = slice(first, first + pair_block)
        spec = _specular(normal, roughness, pairs.subset(block))
        for truth, mean in zip(truths, footprint_means(spec, sizes)):
            truth[..., block] = mean
        del spec
    return truths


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


NORMAL_STEPS = (0.24, 0.12, 0.06, 0.03)
"""Compass-search step lengths of the normal fit (tangent-plane offsets, ≈ radians of tilt)."""
NORMAL_STEPS_LEVEL1 = (0.06, 0.03)
"""Level 1's shorter search: a 2 × 2 footprint's best lobe sits close to its mean normal, and
level 1 holds three quarters of a chain's texels (measured: the long search gains < 1 % there)."""

_TILTS = tuple(np.array(v, np.float32) for v in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0)))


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

    starts = range(0, flat_n.shape[0], _CHUNK)
    threads = min(threads or os.cpu_count() or 1, len(starts))
    if threads <= 1:
        for first in starts:
            run(first)
    else:
        with ThreadPoolExecutor(max_workers=threads) as pool:
            list(pool.map(run, starts))
    return (_normalize(out_n).reshape(shape + (3,)),
            np.clip(out_r, MIN_ROUGHNESS, 1.0).reshape(shape))


def fit_roughness(normal: np.ndarray, truth: np.ndarray, start: np.ndarray | None = None,
                  lights=None, views=None, *, grid: int = 10, iterations: int = 10) -> np.ndarray:
    """The roughness half of ``fit_lobes`` with the normal kept: (h, w) float32 perceptual
    roughness minimising Σ_k |S_k(normal, r) − T_k| per texel (grid, then golden section)."""
    return fit_lobes(normal, truth, start, lights, views, fit_normal=False, grid=grid,
                     iterations=iterations)[1]


@dataclass
class Chain:
    """A built chain: ``levels`` (Level, level 0 first) and the rule that set their roughness."""

    rule: str
    levels: list


def build_chain(normal: np.ndarray, roughness=0.5, *, rule: str = "surfmaps", lights=None,
                views=None, levels: list | None = None, truths: list | None = None,
                fit_normal: bool = True, fast: bool = False) -> Chain:
    """Every level of the normal and roughness chains of a map, by one rule (module doc).

    normal: (H, W, 3) unit vectors (``unit_normals`` decodes a texture, RGB or packed RGBA).
    roughness: constant, (H, W) map or an (H, W, C) texture's G channel (``roughness_map``).
    rule: one of RULES. lights / views: the pairs the ``surfmaps`` rule fits to (default
    ``fit_pairs``); levels / truths: precomputed ``footprint_levels`` / ``ground_truth`` with
    those pairs (to build several rules from one pass). fit_normal: whether the ``surfmaps``
    rule also fits the normal (``fit_lobes``); fast: not on level 1, which holds three
    quarters of the texels (level 1 fits about 4x faster, the chain about 1.8x; level 1's
    error then sits between the full fit's and the best anchor's, docs/mips.md, "Results").
    Level 0 is the input itself; level i ≥ 1 holds
    the renormalised footprint-mean normal (anchors) or the fitted lobe (``surfmaps``) and the
    rule's roughness. Never NaN; every normal written is unit length.
    """
    if rule not in RULES:
        raise UsageError(f"unknown mip rule {rule!r} (one of {', '.join(RULES)})")
    normal = unit_normals(normal)
    base = roughness_map(roughness, normal.shape[:2])
    if levels is None:
        levels = footprint_levels(normal, base)
    out = [levels[0]]
    if rule == "surfmaps" and len(levels) > 1 and truths is None:
        if lights is None or views is None:
            lights, views = fit_pairs()
        truths = ground_truth(normal, base, [lv.size for lv in levels[1:]], lights, views)
    for i, level in enumerate(levels[1:]):
        n = level.normal
        if rule == "surfmaps":
            start = anchor_roughness("filament_source", level)
            # Level 1 (three quarters of the texels): a coarse roughness grid and a short
            # normal search; the small levels can afford a fine grid (the L1 objective can
            # have a second dip a coarse grid steps over).
            n, r = fit_lobes(level.normal, truths[i], start, lights, views,
                             fit_normal=fit_normal and not (fast and i == 0),
                             grid=8 if i == 0 else 32,
                             normal_steps=NORMAL_STEPS_LEVEL1 if i == 0 else NORMAL_STEPS)
        else:
            r = anchor_roughness(rule, level)
        out.append(Level(n, r, level.mean_length, level.mean_roughness, level.mean_alpha))
    return Chain(rule, out)


def level_error(level_normal: np.ndarray, level_roughness: np.ndarray, truth: np.ndarray,
                lights=None, views=None) -> float:
    """Relative L1 error of one level against its truth:
    ``Σ |S − T| / Σ T`` over texels and pairs, S = ``ggx_specular`` of the level's own normal
    and roughness. 0 for the truth itself; 0 for an all-black truth matched exactly."""
    spec = ggx_specular(level_normal, level_roughness, lights, views)
    total = float(np.sum(truth, dtype=np.float64))
    diff = float(np.sum(np.abs(spec.astype(np.float64) - truth), dtype=np.float64))
    return diff / total if total > 0 else diff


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
