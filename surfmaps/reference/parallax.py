"""CPU (numpy, float64) versions of every parallax method, written from docs/methods.md.

All functions take n pixels at once: ``uv`` (n, 2) v-up, ``view`` (n, 3) the unit vector toward
the eye in tangent space, a ``SurfaceSampler`` of the RGBA surface map (A = height in [0, 1]),
and return a ``ParallaxResult``: the shifted uv, the ray depth below the polygon (height units;
for the one-shot methods 1 − h(uv')), the surface texel at uv' and the number of texture
fetches each pixel made (the shader's study-mode counter counts the same fetches).

Geometry (docs/conventions.md): the polygon is at h = 1 and the relief goes down to h = 0 over a
depth of ``scale`` UV units; a view ray entering at uv is at ray height r over
uv − PV.xy·(1 − r), PV.xy = V.xy / V.z · scale.

Robust forms shared with the shaders (docs/shaders.md): V.z is clamped to ≥ MIN_VZ before any
division; N·V = V.z is clamped to [0, 1] before the step-count mix; counts are clamped to
[0, MAX_STEPS_BOUND] (steps to ≥ 1); the segment refinement is guarded against d1 + d2 = 0.

References
----------
Kaneko et al. 2001, "Detailed shape representation with parallax mapping" (parallax).
Welsh 2004, "Parallax mapping with offset limiting" (offset limiting).
Premecz 2006, "Iterative parallax mapping with slope information" (iterative).
McGuire & McGuire 2005, "Steep parallax mapping" (steep).
Tatarchuk 2006, "Dynamic parallax occlusion mapping with approximate soft shadows" (POM,
soft shadows). Policarpo, Oliveira & Comba 2005, "Real-time relief mapping on arbitrary
polygonal surfaces" (relief, binary search).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# The result record, the robust constants and the helpers that the maxmip tracer shares live
# in surfmaps.reference._common; re-exported here, where callers have always found them.
from surfmaps.errors import InputError
from surfmaps.material.parameters import MAX_STEPS_BOUND
from surfmaps.reference._common import HEIGHT, MIN_VZ, ParallaxResult, decode_normal
from surfmaps.reference._common import clamp_count as _clamp_count
from surfmaps.reference._common import finish as _finish
from surfmaps.reference.sampling import SurfaceSampler

#: Guard of the POM segment intersection: below this d1 + d2 the refinement is skipped.
MIN_SEGMENT = 1e-12


def no_parallax(uv, view, sampler: SurfaceSampler, material) -> ParallaxResult:
    """Normal mapping only (thesis 2.2): the normal is fetched at the unshifted uv."""
    uv = np.asarray(uv, dtype=np.float64)
    n = len(uv)
    result = _finish(uv, np.zeros(n), np.zeros(n, dtype=np.int64), sampler)
    return result


def parallax(uv, view, sampler: SurfaceSampler, material) -> ParallaxResult:
    """Kaneko 2001 (thesis 2.3): uv' = uv + V.xy / V.z · (h·scale + bias)."""
    uv = np.asarray(uv, dtype=np.float64)
    h = sampler.sample(uv)[:, 3]
    offset = h * material.scale + material.effective_bias
    vz = np.maximum(view[:, 2], MIN_VZ)
    shifted = uv + view[:, :2] / vz[:, None] * offset[:, None]
    result = _finish(shifted, None, np.ones(len(uv), dtype=np.int64), sampler)
    result.depth = 1.0 - result.surface[:, 3]
    return result


def offset_limited(uv, view, sampler: SurfaceSampler, material) -> ParallaxResult:
    """Welsh 2004 (thesis 2.3.4): uv' = uv + V.xy · (h·scale + bias); |offset| ≤ |h'|."""
    uv = np.asarray(uv, dtype=np.float64)
    h = sampler.sample(uv)[:, 3]
    offset = h * material.scale + material.effective_bias
    shifted = uv + view[:, :2] * offset[:, None]
    result = _finish(shifted, None, np.ones(len(uv), dtype=np.int64), sampler)
    result.depth = 1.0 - result.surface[:, 3]
    return result


def iterative(uv, view, sampler: SurfaceSampler, material) -> ParallaxResult:
    """Premecz 2006 (thesis 2.5): ``iterations`` times uv += (h·scale + bias) · V.xy · n_z,
    with h and n read from one packed fetch at the current uv."""
    uv = np.array(uv, dtype=np.float64)
    count = int(_clamp_count(material.iterations))
    for _ in range(count):
        texel = sampler.sample(uv)
        nz = decode_normal(texel)[:, 2]
        uv = uv + ((texel[:, 3] * material.scale + material.effective_bias) * nz)[:, None] \
            * view[:, :2]
    result = _finish(uv, None, np.full(len(uv), count, dtype=np.int64), sampler)
    result.depth = 1.0 - result.surface[:, 3]
    return result


@dataclass
class LinearSearch:
    """Result of the linear search: steps m, index k of the first sample at or under the
    surface (0 = at the entry point), its height and the previous sample's (n,), the uv it
    was sampled at (n, 2), the parallax vector, the fetches made."""

    m: np.ndarray
    k: np.ndarray
    current: np.ndarray
    previous: np.ndarray
    current_uv: np.ndarray
    pv: np.ndarray
    fetches: np.ndarray


def step_count(view_z: np.ndarray, min_steps, max_steps) -> np.ndarray:
    """m = mix(max, min, clamp(N·V, 0, 1)) rounded and clamped to [1, MAX_STEPS_BOUND]
    (thesis 3.1.4 code: more steps at grazing views)."""
    ndv = np.clip(view_z, 0.0, 1.0)
    m = float(max_steps) + (float(min_steps) - float(max_steps)) * ndv
    return np.clip(np.floor(m + 0.5), 1.0, MAX_STEPS_BOUND)


def _along_ray(uv, pv, fraction, sampler: SurfaceSampler) -> np.ndarray:
    """uv − PV.xy·fraction: (n, 2) sample points of the view ray. With a sampler that forms
    coordinates as the GPU does (``gpu_coordinates``) the sum is rounded as the shader's
    float32 arithmetic rounds it (inputs rounded to float32, one rounding per operation),
    so both sample the same texel coordinates."""
    if not sampler.gpu_coordinates:
        return uv - pv * fraction[:, None]
    f32 = np.float32
    return (uv.astype(f32) - pv.astype(f32) * fraction.astype(f32)[:, None]).astype(np.float64)


def linear_search(uv, view, sampler: SurfaceSampler, material) -> LinearSearch:
    """March the view ray from height 1 (at uv) down to 0 in m equal steps; stop at the first
    sample whose height is ≥ the ray's (thesis 3.1.4; ray height r_k = (m − k)/m)."""
    uv = np.asarray(uv, dtype=np.float64)
    n = len(uv)
    m = step_count(view[:, 2], material.min_steps, material.max_steps)
    vz = np.maximum(view[:, 2], MIN_VZ)
    pv = view[:, :2] / vz[:, None] * material.scale
    fetches = np.zeros(n, dtype=np.int64)
    # Only the height decides the search (the shader fetches RGBA; the count is the same).
    current = sampler.sample(uv, fetches, channel=HEIGHT)
    previous = current.copy()
    current_uv = uv.copy()
    k = np.zeros(n)
    active = current < 1.0
    for step in range(1, MAX_STEPS_BOUND + 1):
        active &= step <= m
        if not active.any():
            break
        idx = np.nonzero(active)[0]
        previous[idx] = current[idx]
        point = _along_ray(uv[idx], pv[idx], step / m[idx], sampler)
        h = sampler.sample(point, fetches, idx, channel=HEIGHT)
        current[idx] = h
        current_uv[idx] = point
        k[idx] = step
        hit = h >= (m[idx] - step) / m[idx]
        active[idx[hit]] = False
    return LinearSearch(m=m, k=k, current=current, previous=previous, current_uv=current_uv,
                        pv=pv, fetches=fetches)


def steep(uv, view, sampler: SurfaceSampler, material) -> ParallaxResult:
    """McGuire 2005: the first linear-search sample under the surface."""
    uv = np.asarray(uv, dtype=np.float64)
    s = linear_search(uv, view, sampler, material)
    t = (s.m - s.k) / s.m
    # The shader keeps the whole texel of that sample; read it again here (not a new fetch).
    surface = sampler.sample(s.current_uv)
    return ParallaxResult(uv=uv - s.pv * (1.0 - t)[:, None], depth=1.0 - t, surface=surface,
                          fetches=s.fetches)


def pom(uv, view, sampler: SurfaceSampler, material) -> ParallaxResult:
    """Tatarchuk 2006: linear search, then intersect the last ray segment with the segment
    between the two sampled heights: d1 = cur − r, d2 = r + 1/m − prev,
    t = (r·d2 + (r + 1/m)·d1)/(d1 + d2), uv' = uv − PV.xy·(1 − t)."""
    uv = np.asarray(uv, dtype=np.float64)
    s = linear_search(uv, view, sampler, material)
    ray = (s.m - s.k) / s.m
    d1 = s.current - ray
    d2 = ray + 1.0 / s.m - s.previous
    total = d1 + d2
    ok = (s.k > 0) & (total > MIN_SEGMENT)
    t = np.where(ok, (ray * d2 + (ray + 1.0 / s.m) * d1) / np.where(ok, total, 1.0), ray)
    # d1 >= 0 and d2 > 0 by construction, so t lies on the last segment; clamp for rounding.
    t = np.clip(t, ray, ray + 1.0 / s.m)
    shifted = uv - s.pv * (1.0 - t)[:, None]
    result = _finish(shifted, 1.0 - t, s.fetches, sampler)
    return result


def bracket_texels(pv: np.ndarray, m: np.ndarray, width: int, height: int) -> np.ndarray:
    """Sideways extent in texels of the linear search's last segment [r_k, r_k + 1/m]:
    B = max(|PV.x|·W, |PV.y|·H) / m (the larger axis of the footprint), (n,) float64 ≥ 0.
    pv (n, 2) the parallax vector V.xy / max(V.z, MIN_VZ) · scale, m (n,) steps ≥ 1,
    W × H the map's size in texels. 0 for a straight-down view (PV.xy = 0)."""
    pv = np.asarray(pv, dtype=np.float64)
    return np.maximum(np.abs(pv[:, 0]) * float(width), np.abs(pv[:, 1]) * float(height)) \
        / np.asarray(m, dtype=np.float64)


def refinement_count(bracket: np.ndarray, tolerance_texels: float | None, steps) -> np.ndarray:
    """Bisections of relief's binary search per pixel, (n,) int64.

    Without a tolerance (None): ``steps`` clamped to [0, MAX_STEPS_BOUND] for every pixel.
    With one: the fewest bisections n ≥ 0 after which the bracket's sideways extent
    ``bracket``·2⁻ⁿ (texels, ``bracket_texels``) is ≤ tolerance, at most ``steps``:
    n = clamp(ceil(log2(bracket / tolerance)), 0, steps), 0 where bracket ≤ tolerance (a
    straight-down view has bracket 0). Evaluated as the shader does it, by halving and
    comparing (exact in binary floating point: no log2, so nothing to guard and no NaN/Inf;
    a tolerance ≤ 0 or NaN, which materials refuse, never stops early).
    """
    bracket = np.asarray(bracket, dtype=np.float64)
    cap = int(_clamp_count(steps))
    if tolerance_texels is None:
        return np.full(bracket.shape, cap, dtype=np.int64)
    tolerance = float(tolerance_texels)
    count = np.zeros(bracket.shape, dtype=np.int64)
    width = bracket.copy()
    for _ in range(cap):
        more = ~(width <= tolerance)
        if not more.any():
            break
        count += more
        width = np.where(more, width * 0.5, width)
    return count


def relief(uv, view, sampler: SurfaceSampler, material) -> ParallaxResult:
    """Policarpo 2005: linear search, then bisections of the last ray segment (keep the half
    whose ends straddle the surface); result = the final bracket's midpoint.

    The count is ``refinement_steps``, or with ``refinement_tolerance_texels`` the per-pixel
    ``refinement_count`` of the segment's sideways extent (one fetch per bisection)."""
    uv = np.asarray(uv, dtype=np.float64)
    s = linear_search(uv, view, sampler, material)
    below = (s.m - s.k) / s.m
    above = below + 1.0 / s.m
    refine = s.k > 0
    tolerance = getattr(material, "refinement_tolerance_texels", None)
    count = refinement_count(bracket_texels(s.pv, s.m, sampler.width, sampler.height),
                             tolerance, material.refinement_steps)
    fetches = s.fetches.copy()
    for step in range(int(_clamp_count(material.refinement_steps))):
        idx = np.nonzero(refine & (count > step))[0]
        if len(idx) == 0:
            break
        middle = 0.5 * (below[idx] + above[idx])
        point = _along_ray(uv[idx], s.pv[idx], 1.0 - middle, sampler)
        h = sampler.sample(point, fetches, idx, channel=HEIGHT)
        inside = h >= middle
        below[idx] = np.where(inside, middle, below[idx])
        above[idx] = np.where(inside, above[idx], middle)
    t = np.where(refine, 0.5 * (below + above), below)
    shifted = uv - s.pv * (1.0 - t)[:, None]
    return _finish(shifted, 1.0 - t, fetches, sampler)


#: The thesis' methods by name. surfmaps.reference.methods adds maxmip to this same dict (the
#: registry of every CPU tracer; import it from there).
def soft_shadow(uv, h0, light, sampler: SurfaceSampler, material, fetches=None,
                index=None) -> np.ndarray:
    """Soft self-shadow factor in [0, 1] (thesis 3.1.4 after Tatarchuk 2006).

    uv (n, 2) the shifted uv, h0 (n,) its height, light (n, 3) unit tangent-space vector toward
    the light. The segment from (uv, h0) to the polygon (h = 1) along the light has horizontal
    run L.xy / max(L.z, MIN_VZ) · scale · (1 − h0); n_s samples at fractions (i + ½)/n_s keep
    max_d = max(H − ray); the factor is 1 − max_d, clamped to [0, 1]. Adds n_s to
    ``fetches[index]`` for every pixel with h0 < 1.
    """
    uv = np.asarray(uv, dtype=np.float64)
    n_s = int(_clamp_count(material.shadow_steps))
    h0 = np.asarray(h0, dtype=np.float64)
    if not np.isfinite(np.asarray(light, dtype=np.float64)).all():
        raise InputError(f"{getattr(material, 'name', 'shadow')}: light vectors hold NaN or "
                         f"Inf; refused")
    factor = np.ones(len(uv))
    todo = np.nonzero(h0 < 1.0)[0] if n_s >= 1 else np.zeros(0, dtype=np.int64)
    if len(todo) == 0:
        return factor
    lz = np.maximum(light[todo, 2], MIN_VZ)
    run = light[todo, :2] / lz[:, None] * (material.scale * (1.0 - h0[todo]))[:, None]
    max_d = np.zeros(len(todo))
    for i in range(n_s):
        f = (i + 0.5) / n_s
        ray = h0[todo] + (1.0 - h0[todo]) * f
        h = sampler.sample(uv[todo] + run * f, channel=HEIGHT)
        max_d = np.maximum(h - ray, max_d)
    if fetches is not None:
        target = todo if index is None else np.asarray(index)[todo]
        fetches[target] += n_s
    factor[todo] = np.clip(1.0 - max_d, 0.0, 1.0)
    return factor
