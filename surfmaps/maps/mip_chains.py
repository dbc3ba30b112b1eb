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
  pairs alike; then a guard on the 24 scoring pairs (``guard_lobes``) that swaps in an
  anchor's lobe or the mean normal's best roughness where needed, so every level ≥ 1 is at
  most every anchor's error there, for any map (the proof is in ``guard_lobes``).

A roughness map of another size than the normal map is resampled to it (``resample``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from surfmaps.errors import ImageFormatError, UsageError
from surfmaps.maps.ggx_fit import (
    MIN_ROUGHNESS,
    NORMAL_STEPS,
    NORMAL_STEPS_LEVEL1,
    _normalize,
    _Pairs,
    _specular,
    fit_lobes,
    fit_pairs,
    fit_roughness,
    ggx_specular,
    light_view_pairs,
    lobe_errors,
    run_blocks,
)

RULES = ("surfmaps", "renormalize", "filament_source", "filament_released", "hdrp", "godot")
ANCHOR_RULES = RULES[1:]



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


EDGE_MODES = ("clamp", "wrap")


def _bilinear_axis(values: np.ndarray, n_out: int, edge: str) -> np.ndarray:
    """Enlarge axis 0 of ``values`` (length n ≤ n_out) to n_out by linear interpolation at the
    output texel centres: output j sits at input coordinate u = (j + ½)·n/n_out − ½ and takes
    (1 − t)·v[⌊u⌋] + t·v[⌊u⌋ + 1], t = u − ⌊u⌋, an index outside [0, n) clamped to the edge
    texel or wrapped around (``edge``). float64."""
    n = values.shape[0]
    u = (np.arange(n_out, dtype=np.float64) + 0.5) * (n / n_out) - 0.5
    low = np.floor(u)
    t = (u - low).reshape((-1,) + (1,) * (values.ndim - 1))
    low = low.astype(np.int64)
    if edge == "wrap":
        i0, i1 = low % n, (low + 1) % n
    else:
        i0, i1 = np.clip(low, 0, n - 1), np.clip(low + 1, 0, n - 1)
    v = values.astype(np.float64)
    return (1.0 - t) * v[i0] + t * v[i1]


def resample(values: np.ndarray, shape: tuple[int, int], edge=("clamp", "clamp")) -> np.ndarray:
    """A map brought to another size, axis by axis: (H, W[, C]) any real dtype -> float64
    (h, w[, C]). An axis that shrinks takes the area-weighted footprint means (module doc,
    "Level sizes and footprints": output j is the mean over ``[j·n/m, (j+1)·n/m)``, every
    footprint inside the map, so no edge mode enters); an axis that grows takes linear
    interpolation at the output texel centres (``_bilinear_axis``), where the half texel beyond
    the first and last centres is read by ``edge``: (rows, columns) modes, each "clamp" or
    "wrap" (glTF's CLAMP_TO_EDGE and REPEAT; MIRRORED_REPEAT reads like clamp there, since a
    half texel beyond the edge mirrors onto the edge texel itself). An axis of the same length
    is copied. A constant stays that constant (the weights sum to 1)."""
    if len(edge) != 2 or any(mode not in EDGE_MODES for mode in edge):
        raise UsageError(f"edge modes must be two of {', '.join(EDGE_MODES)} (got {edge!r})")
    out = np.asarray(values)
    for axis, (n_out, mode) in enumerate(zip(shape, edge)):
        moved = np.moveaxis(out, axis, 0)
        n = moved.shape[0]
        if n_out < n:
            moved = _gather(_integral(moved, 0), moved, n_out)
        elif n_out > n:
            moved = _bilinear_axis(moved, n_out, mode)
        out = np.moveaxis(moved.astype(np.float64), 0, axis)
    return out


def roughness_map(roughness, shape: tuple[int, int], *, what: str = "roughness",
                  edge=("clamp", "clamp")) -> np.ndarray:
    """(H, W) float32 perceptual roughness in [MIN_ROUGHNESS, 1] from a constant, a map or a
    texture (C ≥ 2 channels) whose G channel holds it (glTF's metallicRoughness / ORM). A map of
    another size than ``shape`` is resampled to it (``resample``: area means where it shrinks,
    linear at texel centres where it grows, ``edge`` = the texture's (rows, columns) edge
    modes where known, clamp otherwise). UsageError for a constant outside [0, 1];
    ImageFormatError for an empty map or non-finite values."""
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
    if array.ndim != 2 or array.size == 0:
        raise ImageFormatError(f"{what} map must be (H, W) or (H, W, C), got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ImageFormatError(f"{what} map holds NaN or Inf")
    if array.shape != tuple(shape):
        array = resample(array, shape, edge)
    return np.clip(array.astype(np.float32), MIN_ROUGHNESS, 1.0)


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


TRUTH_MEMORY = 3 << 30
"""Bytes ``ground_truth``'s pair blocks may hold at once (two blocks of a 4096² map)."""


def ground_truth(normal: np.ndarray, roughness: np.ndarray, sizes, lights=None, views=None,
                 *, pair_block: int = 4, threads: int | None = None) -> list[np.ndarray]:
    """The truth of each level in ``sizes``: (h, w, K) float32 footprint means of the base
    texels' ``ggx_specular`` (their own normal and base roughness). Works through the pairs
    ``pair_block`` at a time on ``threads`` threads (default: every core, as many as keep the
    blocks in flight within TRUTH_MEMORY; each block writes its own pairs' slice), each block
    holding about H·W·pair_block·16 bytes (the specular and its running integral). The result
    does not depend on the threads: every pair is computed alone, the same way."""
    pairs = _Pairs.of(lights, views)
    k = pairs.light.shape[0]
    truths = [np.empty(size + (k,), np.float32) for size in sizes]

    def one(first: int) -> None:
        block = slice(first, first + pair_block)
        spec = _specular(normal, roughness, pairs.subset(block))
        for truth, mean in zip(truths, footprint_means(spec, sizes)):
            truth[..., block] = mean

    in_flight = max(1, TRUTH_MEMORY // max(1, normal.shape[0] * normal.shape[1] * pair_block * 16))
    run_blocks(one, range(0, k, pair_block), min(threads or os.cpu_count() or 1, in_flight))
    return truths


GUARD_SLACK = 1.10
"""How far above the mean-normal roughness candidate (summed over a level) ``guard_lobes``
lets the fitted lobes stay: 1.10, under the issue's 15 % with room for that candidate's
search (grid + golden section) to sit above an exhaustive one."""


def guard_lobes(level: Level, normal: np.ndarray, roughness: np.ndarray, truth: np.ndarray,
                lights=None, views=None, *, grid: int = 32, slack: float = GUARD_SLACK):
    """The last step of the ``surfmaps`` rule: per texel, a choice among several lobes on the
    scoring pairs, so a level's error there is at most every anchor's, for any map.

    level: the footprint facts (``footprint_levels``); normal (h, w, 3), roughness (h, w): the
    fitted lobes; truth (h, w, K) on lights / views (default ``light_view_pairs``, the pairs
    ``level_error`` scores on). Candidates per texel: the fitted lobe; each anchor rule's lobe
    (``level.normal`` + ``anchor_roughness``); and the best roughness at the mean normal on these
    pairs (``fit_roughness``: ``grid`` values plus the fitted roughness, then golden section).
    Each candidate's per-texel error e = Σ_k |S_k − T_k| (``lobe_errors``). (1) Where the
    fitted lobe's e exceeds any anchor's, the texel takes the candidate of least e. (2) If the
    level's sum of e is then above ``slack`` × the sum of the mean-normal candidate's, the
    texels with the largest gain (fitted e − least e) take their least-e candidate, as few as
    bring the sum to that bound. Elsewhere the fitted lobe stays (it was fitted to 104 pairs,
    which carries over to other directions better than a choice made on these 24).

    Why the level is then ≤ every anchor: ``level_error`` is Σ_texels e / Σ T with one
    denominator for every rule, and after (1) the chosen e is ≤ each anchor's e texel by texel
    (the least-e candidate is ≤ every candidate), so the sum is ≤ each anchor's sum; (2) only
    lowers texels' e. After (2) the sum is ≤ ``slack`` × the mean-normal candidate's (at worst
    every texel takes its least e, which is ≤ that candidate's). Returns (normal (h, w, 3)
    float32 unit, roughness (h, w) float32, choice (h, w) int8: 0 fitted, 1..5 ANCHOR_RULES,
    6 the mean-normal roughness).
    """
    if lights is None or views is None:
        lights, views = light_view_pairs()
    mean_n = level.normal
    r_best = fit_roughness(mean_n, truth, roughness, lights, views, grid=grid)
    candidates = ([(normal, roughness)]
                  + [(mean_n, anchor_roughness(rule, level)) for rule in ANCHOR_RULES]
                  + [(mean_n, r_best)])
    errors = np.stack([lobe_errors(n, r, truth, lights, views) for n, r in candidates])
    least = np.argmin(errors, axis=0).astype(np.int8)  # ties: the first, the fitted lobe
    least_e = errors.min(axis=0)
    switch = errors[0] > errors[1:-1].min(axis=0)
    chosen = np.where(switch, least_e, errors[0])
    budget = max(slack, 1.0) * float(errors[-1].sum())
    excess = float(chosen.sum()) - budget
    if excess > 0:
        gain = (chosen - least_e).ravel()
        order = np.argsort(-gain, kind="stable")
        count = int(np.searchsorted(np.cumsum(gain[order]), excess)) + 1
        extra = np.zeros(gain.size, bool)
        extra[order[:count]] = True
        switch |= extra.reshape(switch.shape)
    choice = np.where(switch, least, 0).astype(np.int8)
    out_n = normal.copy()
    out_r = roughness.copy()
    for index, (n, r) in enumerate(candidates[1:], 1):
        pick = choice == index
        out_n[pick] = n[pick]
        out_r[pick] = r[pick]
    return out_n, out_r, choice


@dataclass
class Chain:
    """A built chain: ``levels`` (Level, level 0 first) and the rule that set their roughness;
    ``choices`` (``surfmaps`` with the guard) the per-level ``guard_lobes`` choice maps."""

    rule: str
    levels: list
    choices: list | None = None


def build_chain(normal: np.ndarray, roughness=0.5, *, rule: str = "surfmaps", lights=None,
                views=None, levels: list | None = None, truths: list | None = None,
                fit_normal: bool = True, fast: bool = False, guard: bool = True,
                score_truths: list | None = None,
                edge=("clamp", "clamp")) -> Chain:
    """Every level of the normal and roughness chains of a map, by one rule (module doc).

    normal: (H, W, 3) unit vectors (``unit_normals`` decodes a texture, RGB or packed RGBA).
    roughness: constant, (H, W) map or an (H, W, C) texture's G channel, or a map of another
    size resampled to the normal's (``roughness_map``, ``edge``: its edge modes, rows then
    columns). rule: one of RULES. lights / views: the pairs the ``surfmaps`` rule fits to
    (default ``fit_pairs``); levels / truths: precomputed ``footprint_levels`` / ``ground_truth``
    with those pairs (to build several rules from one pass). fit_normal: whether the
    ``surfmaps`` rule also fits the normal (``fit_lobes``); fast: not on level 1, which holds
    three quarters of the texels (the chain about 1.5x faster; level 1's error then sits
    between the full fit's and the best anchor's, docs/mips.md, "Results"). guard: the last
    per-texel choice on the scoring pairs (``guard_lobes``: each level ≥ 1 at most every anchor's error there);
    score_truths: precomputed ``ground_truth`` on ``light_view_pairs``. Level 0 is the input
    itself; level i ≥ 1 holds the renormalised footprint-mean normal (anchors) or the fitted,
    guarded lobe (``surfmaps``) and the rule's roughness. Never NaN; every normal written is
    unit length.
    """
    if rule not in RULES:
        raise UsageError(f"unknown mip rule {rule!r} (one of {', '.join(RULES)})")
    normal = unit_normals(normal)
    base = roughness_map(roughness, normal.shape[:2], edge=edge)
    if levels is None:
        levels = footprint_levels(normal, base)
    out = [levels[0]]
    fitting = rule == "surfmaps" and len(levels) > 1
    sizes = [lv.size for lv in levels[1:]]
    if fitting and (lights is None or views is None):
        lights, views = fit_pairs()
    if fitting and truths is None:
        truths = ground_truth(normal, base, sizes, lights, views)
    if fitting and guard and score_truths is None:
        score_truths = ground_truth(normal, base, sizes)
    choices = [] if fitting and guard else None
    for i, level in enumerate(levels[1:]):
        n = level.normal
        if rule == "surfmaps":
            start = anchor_roughness("filament_source", level)
            # Level 1 (three quarters of the texels): a coarse roughness grid and a short
            # normal search; the small levels can afford a fine grid (the L1 objective can
            # have a second dip a coarse grid steps over).
            grid = 8 if i == 0 else 32
            n, r = fit_lobes(level.normal, truths[i], start, lights, views,
                             fit_normal=fit_normal and not (fast and i == 0), grid=grid,
                             normal_steps=NORMAL_STEPS_LEVEL1 if i == 0 else NORMAL_STEPS)
            if guard:
                n, r, choice = guard_lobes(level, n, r, score_truths[i], grid=grid)
                choices.append(choice)
        else:
            r = anchor_roughness(rule, level)
        out.append(Level(n, r, level.mean_length, level.mean_roughness, level.mean_alpha))
    return Chain(rule, out, choices)


def level_error(level_normal: np.ndarray, level_roughness: np.ndarray, truth: np.ndarray,
                lights=None, views=None) -> float:
    """Relative L1 error of one level against its truth:
    ``Σ |S − T| / Σ T`` over texels and pairs, S = ``ggx_specular`` of the level's own normal
    and roughness. 0 for the truth itself; 0 for an all-black truth matched exactly."""
    spec = ggx_specular(level_normal, level_roughness, lights, views)
    total = float(np.sum(truth, dtype=np.float64))
    diff = float(np.sum(np.abs(spec.astype(np.float64) - truth), dtype=np.float64))
    return diff / total if total > 0 else diff


