"""CPU (numpy, float64) reference of the maximum-mipmap relief tracer (method ``maxmip``).

The view ray of every other marching method (docs/methods.md): it enters the polygon (h = 1) at uv
and is at depth s (height 1 − s) over uv − PV.xy·s, PV.xy = V.xy / max(V.z, MIN_VZ) · scale.
In texel-centre coordinates x = u·W − ½, y = v·H − ½ it is (x0 + dx·s, y0 + dy·s).

The traversal walks the cells of the max pyramid (surfmaps.maps.pyramid: level k's cells are
(up to) 2^k × 2^k bilinear cells, each bounded by the maximum of the sampled field over it).
The texture it reads (``pyramid.texture_levels``) holds in each texel what lies below its
cell — level 0 the four corner heights, level k ≥ 1 the bounds of its 2 × 2 children — so the
max of a texel is its cell's bound. One cell per iteration:

1. Start at s = 0 in the cell the ray moves into, at the level whose cells are about an eighth
   of the ray's whole sideways run (``start_level``; Tevs et al. start at the 1 × 1 top, which
   costs fetches for levels that can only be descended).
2. Exit depth of the current cell: s_exit = min(first x boundary, first y boundary, 1), each
   boundary computed from the origin (never accumulated).
3. The cell's bound B. If the ray is still at or above it where it leaves the cell
   (1 − s_exit ≥ B) no hit is possible in the cell: move to s_exit and into the neighbouring
   cell (both neighbours at once within CORNER_TEXELS of a corner); if that crossed a
   boundary of the parent cell too, ascend one level (Tevs et al.). At the top level (one
   cell per period, every period the same bound) leap straight to depth 1 − B instead.
4. Otherwise the ray passes below B inside the cell: advance to the depth where it reaches B,
   s = max(s, 1 − B) (nothing above B can be hit), and descend to the child cell containing
   the ray there (chosen by the depth at which the ray crosses the midline between the
   children, with the corner rule's tolerance: robust where the descent starts on an edge).
5. At level 0 the cell's texel is its four corner heights (the bilinear patch, its max is
   B): the segment [s, s_exit] is intersected exactly with the patch, the quadratic of
   surfmaps.select.ground_truth (stable roots, linear case, an entry at or inside the surface
   is a hit at the entry). No root: continue as in 3.

**Fetches: a texel cache.** The walk keeps the last texel read at its current level L and at
the CACHE_LEVELS − 1 levels above it (their in-period indices; numpy: an (n, CACHE_LEVELS)
array, GLSL: registers), sliding the entries with the walk when it descends or ascends. A
cell's bound is the channel of its parent's texel where that is the cached one — free while
the walk moves among siblings, or just after descending from a cell whose own texel it read —
else the max of the cell's own texel. The own texel is needed where the bound comes from it
and, at level 0, for the exact test; it is read (one fetch) unless it is the cached one. So
an iteration reads at most one texel, a straight descent reads one texel per two levels (a
texel gives the child's bound; the grandchild's own texel gives its bound and its children's),
and fetches = texels read + 1 (the final surface fetch at uv', as for every method). The
bounds, hence the walk and its hits, are those of a walk that fetches a bound per cell; only
the count differs (smooth field, scale 0.2, 1°, azimuth 45°: 38.8 fetches per pixel instead
of 66.0).

It stops at the first hit, or at depth 1 (the ray reached h = 0: every map is hit there). Each
ray may take ``iteration_budget`` cells — a proven bound on what its walk can visit — capped
by ``max_iterations`` (the shader's compile-time MAXMIP_ITERATIONS); a ray that reaches it
returns the depth it has safely reached (still above the surface: too shallow, never a
tunnel) with ``converged`` False. A converged ray is the exact first hit up to float
rounding (docs/maxmip.md, "What is guaranteed"; the corner rule only steps diagonally where
that is provably exact): within 3e-13 texel of an independent oracle on checkerboards,
terraces, spikes and fBm at 60°–0.5° (tests/test_maxmip_exact.py).

Any map size (the last cell of a level is shorter where a size is not a power of two); needs
wrapping edges (a tiling map; the pyramid bounds the repeated field).

References
----------
Tevs, Ihrke & Seidel 2008, "Maximum mipmaps for fast, accurate, and scalable dynamic height
field rendering", I3D (traversal, ascend after leaving a cell).
Drobot 2009, "Quadtree displacement mapping with height blending", GPU Pro (descent to the
bound's height).
Amanatides & Woo 1987, "A fast voxel traversal algorithm for ray tracing" (cell exits).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from surfmaps.errors import InputError, UsageError
from surfmaps.maps import pyramid as pyramid_module
from surfmaps.material.records import MAXMIP_ITERATIONS
from surfmaps.reference._common import MIN_VZ, ParallaxResult, clamp_count
from surfmaps.reference._common import finish as _finish
from surfmaps.reference._maxmip_walk import (
    START_SLACK,
    _patch_coefficients,
    _root_in_segment,
    _Walk,
    entry_root,
    iteration_budget,
    start_level,
)
from surfmaps.reference.sampling import SurfaceSampler


@dataclass
class Traversal:
    """depth (n,) s of the hit (or of the fallback); converged (n,) bool: the walk finished
    within its budget, so depth is the exact first hit (or depth 1); False: it ran out and
    depth is the safe depth reached, above the surface (too shallow, never through it);
    iterations (n,) int cells visited; budget (n,) int the iterations the ray was allowed
    (``iteration_budget``, at most the loop bound); fetches (n,) int pyramid texels read
    (≤ iterations: the texel cache). ``found`` is ``converged`` (its former name)."""

    depth: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    fetches: np.ndarray
    budget: np.ndarray

    @property
    def found(self) -> np.ndarray:
        return self.converged


def pyramid_for(sampler: SurfaceSampler) -> pyramid_module.MaxPyramid:
    """The max pyramid of the sampler's height channel (A of an RGBA map, else the first),
    built once per sampler (cached on it)."""
    cached = getattr(sampler, "_maxmip_pyramid", None)
    if cached is not None:
        return cached
    if not sampler.repeat:
        raise UsageError("method maxmip needs wrapping edges (a tiling map), not clamp")
    channel = 3 if sampler.channels >= 4 else 0
    built = pyramid_module.build(sampler.texels[..., channel], gl_order=True)
    sampler._maxmip_pyramid = built
    return built


def traverse(p: pyramid_module.MaxPyramid, x0, y0, dx, dy, *,
             max_iterations: int = MAXMIP_ITERATIONS) -> Traversal:
    """First hit depth of rays (x0 + dx·s, y0 + dy·s) at height 1 − s with the field bounded
    by ``p`` (texel-centre coordinates; module doc for the algorithm and the fetch rule).
    All (n,) float64. Each ray may take ``iteration_budget(p, dx, dy, cap=max_iterations)``
    iterations; a ray still walking then keeps the safe depth it reached, converged False."""
    x0, y0, dx, dy = (np.asarray(a, dtype=np.float64) for a in (x0, y0, dx, dy))
    n = len(x0)
    top = p.top
    walk = _Walk(p, x0, y0, dx, dy, start_level(dx, dy, top))
    budget = iteration_budget(p, dx, dy, cap=int(max_iterations))
    s = np.zeros(n)
    depth = np.zeros(n)
    found = np.zeros(n, dtype=bool)
    iterations = np.zeros(n, dtype=np.int64)
    idx = np.arange(n)
    for _ in range(int(max_iterations)):
        idx = idx[iterations[idx] < budget[idx]]
        if len(idx) == 0:
            break
        L, i, j, bx, by = walk.exits(idx)
        sc = s[idx]
        so = np.maximum(np.minimum(np.minimum(bx, by), 1.0), sc)
        iterations[idx] += 1
        texel, own, bound, from_parent = walk.bound(idx, L, i, j)
        below = (1.0 - so) < bound
        walk.read(idx, texel, ~from_parent | (below & (L == 0)))
        sa = np.maximum(sc, 1.0 - bound)

        hit = np.zeros(len(idx), dtype=bool)
        s_hit = np.zeros(len(idx))
        exact = np.nonzero(below & (L == 0))[0]
        if len(exact):
            rows = idx[exact]
            a0, b0 = sa[exact], so[exact]
            # falling: height 1 − a0 at the segment's start, changing by a0 − b0
            alpha, beta, gamma = _patch_coefficients(own[exact], x0[rows], y0[rows], dx[rows],
                                                     dy[rows], i[exact], j[exact], a0, b0,
                                                     1.0 - a0, a0 - b0)
            t = entry_root(alpha, beta, gamma)
            ok = _root_in_segment(t)
            entry = gamma >= 0.0
            t = np.where(entry, 0.0, np.clip(np.where(ok, t, 0.0), 0.0, 1.0))
            hit[exact] = entry | ok
            s_hit[exact] = a0 + t * (b0 - a0)

        done = idx[hit]
        depth[done] = s_hit[hit]
        found[done] = True

        descend = below & (L > 0)
        g = np.nonzero(descend)[0]
        if len(g):
            s[idx[g]] = sa[g]
            walk.descend(idx[g], L[g], i[g], j[g], sa[g])

        advance = ~hit & ~descend
        # Every period has the same top-level bound: a ray above it there leaps straight to
        # the depth where it reaches it, however many periods away (no walk across copies).
        leap = advance & ~below & (L == top) & (1.0 - bound > so)
        so = np.where(leap, 1.0 - bound, so)
        at_end = advance & (so >= 1.0)
        depth[idx[at_end]] = 1.0
        found[idx[at_end]] = True
        jump = np.nonzero(leap & ~at_end)[0]
        if len(jump):
            rows = idx[jump]
            sj = so[jump]
            s[rows] = sj
            walk.ci[rows] = walk.ax.start(x0[rows] + dx[rows] * sj, L[jump], dx[rows])
            walk.cj[rows] = walk.ay.start(y0[rows] + dy[rows] * sj, L[jump], dy[rows])
        go = np.nonzero(advance & ~at_end & ~leap)[0]
        if len(go):
            rows = idx[go]
            corner_height = walk.corner_height(own[go], bound[go], (below & (L == 0))[go], rows)
            s[rows] = walk.leave(rows, L[go], i[go], j[go], bx[go], by[go], so[go],
                                 corner_height)
        idx = idx[~hit & ~at_end]
    # Rays still walking when the budget ran out keep the depth they safely reached.
    still = ~found
    depth[still] = s[still]
    return Traversal(depth=depth, converged=found, iterations=iterations,
                     fetches=walk.fetches, budget=budget)


def maxmip(uv, view, sampler: SurfaceSampler, material, *,
           max_iterations: int | None = None) -> ParallaxResult:
    """Maximum-mipmap relief tracing (module doc): the exact first hit of the view ray with the
    bilinear height field, uv' = uv − PV.xy·s, depth s; fetches = pyramid texels read (the
    per-level cache's misses) + 1.

    uv (n, 2) v-up entry uvs, view (n, 3) unit tangent-space vectors toward the eye, sampler
    of the RGBA surface map (A = height; any size, wrapping), material.scale the relief
    depth. max_iterations: the loop cap (default MAXMIP_ITERATIONS, the shader's); each ray
    gets ``iteration_budget`` iterations under it. ``converged`` (n,) bool: the exact first hit
    (False: stopped short, above the surface). Raises UsageError for clamp edges."""
    if max_iterations is None:
        max_iterations = MAXMIP_ITERATIONS
    uv = np.asarray(uv, dtype=np.float64)
    view = np.asarray(view, dtype=np.float64)
    if not (np.isfinite(uv).all() and np.isfinite(view).all()):
        # a NaN ray has no cell: refuse it here rather than index the pyramid with garbage
        raise InputError(f"{getattr(material, 'name', 'maxmip')}: entry uv or view vectors "
                         f"hold NaN or Inf; refused")
    p = pyramid_for(sampler)
    vz = np.maximum(view[:, 2], MIN_VZ)
    pv = view[:, :2] / vz[:, None] * float(material.scale)
    x0 = uv[:, 0] * p.width - 0.5
    y0 = uv[:, 1] * p.height - 0.5
    walk = traverse(p, x0, y0, -pv[:, 0] * p.width, -pv[:, 1] * p.height,
                    max_iterations=max_iterations)
    shifted = uv - pv * walk.depth[:, None]
    result = _finish(shifted, walk.depth, walk.fetches.copy(), sampler)
    result.converged = walk.converged.copy()
    return result


# --------------------------------------------------------------------------------------------
# Shadows: the light ray rises through the same pyramid (docs/maxmip.md, "Shadows").


@dataclass
class ShadowTraversal:
    """visible (n,) bool: the light ray rose clear of the field; resolved (n,) bool: the walk
    finished within the bound (an unresolved ray counts as blocked: ``shadow_traverse``);
    iterations (n,) int cells visited; fetches (n,) int pyramid texels read (the texel cache,
    as in ``traverse``)."""

    visible: np.ndarray
    resolved: np.ndarray
    iterations: np.ndarray
    fetches: np.ndarray


def shadow_traverse(p: pyramid_module.MaxPyramid, x0, y0, h0, dx, dy, *,
                    max_iterations: int = MAXMIP_ITERATIONS) -> ShadowTraversal:
    """Visibility of rising rays (x0 + dx·t, y0 + dy·t) at height h0 + t (texel-centre
    coordinates; t ≥ 0 the height risen) that start on the surface, over the field bounded by
    ``p``. All (n,) float64.

    The walk of ``traverse`` with the rising ray's rules: a rising ray's lowest point in a cell
    is where it enters it, so a cell is skipped when h0 + t_entry ≥ its bound B (next cell,
    ascending as the view walk does), else the walk descends into the child holding the ray at
    t_entry (no advance to the bound: the ray is under it already); at level 0 the bilinear
    patch is intersected exactly on [t_entry, t_exit] for an *entry* (f = h − ray going from
    < 0 to ≥ 0). The start lies on the surface: in the first level-0 cell an f ≥ 0 at the
    start is not a hit by itself, the start root is typed by the slope instead (a light under
    the local tangent plane enters the solid at once: blocked), as
    ground_truth.first_crossing(check_start=False) does; at later cell entries f ≥ 0 is a hit.
    The ray is visible once it is skipped at the top level (one cell per period, the global
    bound: rising, it stays above it) or reaches height 1 (the polygon; no height exceeds
    it). Fetches: the texel cache of ``traverse``, fresh per ray.

    Loop bound: each ray may take ``iteration_budget(p, dx, dy, 1 − h0, cap=max_iterations)``
    cells (enough for any ray whose budget is below the cap); a ray still walking then counts
    as blocked
    (resolved False), the convention of ground_truth.hard_shadow for an unfinished walk: the
    rays that run out skim a long stretch of relief at a grazing light (where N·L is small
    and most of them are blocked), and no light is let through a stretch that was not
    checked."""
    x0, y0, h0, dx, dy = (np.asarray(a, dtype=np.float64) for a in (x0, y0, h0, dx, dy))
    n = len(x0)
    top = p.top
    t_end = np.maximum(1.0 - h0, 0.0)
    walk = _Walk(p, x0, y0, dx, dy, start_level(dx * t_end, dy * t_end, top))
    budget = iteration_budget(p, dx, dy, t_end, cap=int(max_iterations))
    t = np.zeros(n)
    first = np.ones(n, dtype=bool)
    visible = np.zeros(n, dtype=bool)
    resolved = np.zeros(n, dtype=bool)
    iterations = np.zeros(n, dtype=np.int64)
    above = h0 >= 1.0  # on the polygon: nothing is higher
    visible[above] = True
    resolved[above] = True
    idx = np.nonzero(~above)[0]
    for _ in range(int(max_iterations)):
        idx = idx[iterations[idx] < budget[idx]]
        if len(idx) == 0:
            break
        L, i, j, bx, by = walk.exits(idx)
        tc, hh, te = t[idx], h0[idx], t_end[idx]
        to = np.maximum(np.minimum(np.minimum(bx, by), te), tc)
        iterations[idx] += 1
        texel, own, bound, from_parent = walk.bound(idx, L, i, j)
        # rising: the ray's lowest point in the cell is its entry
        below = (hh + tc) < bound
        walk.read(idx, texel, ~from_parent | (below & (L == 0)))

        blocked = np.zeros(len(idx), dtype=bool)
        exact = np.nonzero(below & (L == 0))[0]
        if len(exact):
            rows = idx[exact]
            a0, b0 = tc[exact], to[exact]
            # rising: height h0 + a0 at the segment's start, changing by b0 − a0
            alpha, beta, gamma = _patch_coefficients(own[exact], x0[rows], y0[rows], dx[rows],
                                                     dy[rows], i[exact], j[exact], a0, b0,
                                                     hh[exact] + a0, b0 - a0)
            root = entry_root(alpha, beta, gamma)
            ok = _root_in_segment(root)
            starting = first[rows]
            entry = ~starting & (gamma >= 0.0)
            # the start root typed by the slope f'(0) = β: a start on the surface (|f| within
            # START_SLACK: the height read at the point against the patch) with the ray going
            # into the solid is blocked at once, whatever float rounding did to the root
            into = starting & (beta > 0.0) & (np.abs(gamma) <= START_SLACK)
            blocked[exact] = entry | ok | into
        resolved[idx[blocked]] = True

        descend = below & (L > 0)
        g = np.nonzero(descend)[0]
        if len(g):
            walk.descend(idx[g], L[g], i[g], j[g], tc[g])

        advance = ~blocked & ~descend
        # Skipped at the top level: above the global bound, and rising.
        clear = advance & (~below & (L == top) | (to >= te))
        visible[idx[clear]] = True
        resolved[idx[clear]] = True
        go = np.nonzero(advance & ~clear)[0]
        if len(go):
            rows = idx[go]
            corner_height = walk.corner_height(own[go], bound[go], (below & (L == 0))[go], rows)
            t[rows] = walk.leave(rows, L[go], i[go], j[go], bx[go], by[go], to[go],
                                 corner_height, falling=False, h0=hh[go])
            first[rows] = False
        idx = idx[~blocked & ~clear]
    # Rays still walking when the bound ran out: blocked (visible stays False), unresolved.
    return ShadowTraversal(visible=visible, resolved=resolved, iterations=iterations,
                           fetches=walk.fetches)


def hard_shadow(uv, h0, light, sampler: SurfaceSampler, material, *,
                max_iterations: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Hard-shadow visibility of a light direction from surface points, traced through the
    max pyramid (``shadow_traverse``): uv (n, 2) points on the relief, h0 (n,) their heights,
    light (n, 3) unit tangent-space vectors toward the light. The ray is P(t) = uv + L.xy /
    max(L.z, MIN_VZ) · scale · t at height h0 + t, as ground_truth.hard_shadow's (whose
    light_step divides by L.z itself). L.z ≤ 0 (or a non-finite L): blocked, no fetch.
    Returns (visible (n,) float64 1/0, fetches (n,) int64 pyramid texels read)."""
    if max_iterations is None:
        max_iterations = MAXMIP_ITERATIONS
    uv = np.atleast_2d(np.asarray(uv, dtype=np.float64))
    n = len(uv)
    h0 = np.broadcast_to(np.asarray(h0, dtype=np.float64), (n,))
    light = np.broadcast_to(np.asarray(light, dtype=np.float64), (n, 3))
    p = pyramid_for(sampler)
    ok = (light[:, 2] > 0.0) & np.isfinite(light).all(axis=1)
    visible = np.zeros(n)
    fetches = np.zeros(n, dtype=np.int64)
    k = np.nonzero(ok)[0]
    if len(k):
        lz = np.maximum(light[k, 2], MIN_VZ)
        step = light[k, :2] / lz[:, None] * float(material.scale)
        # the start in texel-centre coordinates formed as the sampler formed the point where
        # it read h0 (float32 like a GPU with gpu_coordinates), so the start is on the surface
        x0, y0 = sampler._coordinates(uv[k])
        walk = shadow_traverse(p, x0, y0, h0[k], step[:, 0] * p.width, step[:, 1] * p.height,
                               max_iterations=max_iterations)
        visible[k] = walk.visible
        fetches[k] = walk.fetches
    return visible, fetches


def disc_directions(light, radius_deg: float, samples: int) -> np.ndarray:
    """ground_truth.disc_directions for each of n lights (n, 3) (normalised here): the same
    equal-solid-angle spiral over the cone of half-angle radius_deg, the same basis e1 =
    normalize(L × helper), helper x unless |L.x| ≥ 0.9 (then y), e2 = L × e1. Returns
    (samples, n, 3)."""
    light = np.atleast_2d(np.asarray(light, dtype=np.float64))
    length = np.linalg.norm(light, axis=1, keepdims=True)
    light = light / np.where(length > 0.0, length, 1.0)
    helper = np.where((np.abs(light[:, 0]) < 0.9)[:, None], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    e1 = np.cross(light, helper)
    e1 /= np.maximum(np.linalg.norm(e1, axis=1, keepdims=True), 1e-300)
    e2 = np.cross(light, e1)
    k = np.arange(int(samples))
    # the same cos θ uniform in [cos ρ, 1], in the cancellation-free form the shader uses
    # (1 − cos ρ = 2 sin²(ρ/2), sin²θ = (1 − cos θ)(1 + cos θ)); equal to ground truth's to
    # float64 rounding
    cap = 2.0 * math.sin(0.5 * math.radians(radius_deg)) ** 2
    one_minus_cos = (k + 0.5) / samples * cap
    cos_theta = 1.0 - one_minus_cos
    sin_theta = np.sqrt(np.maximum(0.0, one_minus_cos * (2.0 - one_minus_cos)))
    phi = k * math.pi * (3.0 - math.sqrt(5.0))
    return (cos_theta[:, None, None] * light[None]
            + sin_theta[:, None, None] * (np.cos(phi)[:, None, None] * e1[None]
                                          + np.sin(phi)[:, None, None] * e2[None]))


def soft_shadow(uv, h0, light, sampler: SurfaceSampler, material, fetches=None,
                index=None, *, max_iterations: int | None = None) -> np.ndarray:
    """maxmip's shadow of a disc light (the signature of surfmaps.reference.parallax.
    soft_shadow): the fraction of material.shadow_steps directions over the cone of
    half-angle material.shadow_radius_deg around each light (n, 3) (``disc_directions``)
    that ``hard_shadow`` finds unblocked from (uv (n, 2), h0 (n,)) — the definition of
    ground_truth.soft_shadow traced through the pyramid. Adds the texels read by all the
    directions' walks to ``fetches[index]``. Returns (n,) float64 in [0, 1]."""
    uv = np.atleast_2d(np.asarray(uv, dtype=np.float64))
    n = len(uv)
    h0 = np.broadcast_to(np.asarray(h0, dtype=np.float64), (n,))
    n_s = int(clamp_count(material.shadow_steps))
    if n_s < 1 or n == 0:
        return np.ones(n)
    directions = disc_directions(light, float(material.shadow_radius_deg), n_s)
    visible, count = hard_shadow(np.tile(uv, (n_s, 1)), np.tile(h0, n_s),
                                 directions.reshape(-1, 3), sampler, material,
                                 max_iterations=max_iterations)
    if fetches is not None:
        target = np.arange(n) if index is None else np.asarray(index)
        fetches[target] += count.reshape(n_s, n).sum(axis=0)
    return visible.reshape(n_s, n).mean(axis=0)
