"""The traversal machinery of the maximum-mipmap tracer (surfmaps.reference.maxmip, whose
module doc describes the algorithm): its tolerances and cache constants, the per-ray iteration
budget and start level, the cell geometry of each axis, the texel table, the walk state shared
by the view and the light walk, and the exact patch test of a level-0 cell. Private to
``maxmip``, which re-exports the public names.
"""

from __future__ import annotations

import numpy as np

from surfmaps.maps import pyramid as pyramid_module
from surfmaps.material.records import MAXMIP_ITERATIONS

#: Roots up to this far *before* a cell's segment [0, 1] are accepted (at t = 0, float32
#: rounding of a root at the entry). Never after its end: a root past the exit belongs to the
#: next cell, whose own patch decides it (issue 14: the extrapolated patch accepted hits the
#: ray never makes). Before the entry it is harmless: an entry root in [−slack, 0) with
#: f(0) < 0 needs both roots there (α < 0), so |f(0)| ≤ |α|·slack² ≤ 1e-12 height units.
ROOT_SLACK = 1e-6
#: |α| ≤ LINEAR_EPS·(|β| + |γ|) is solved as linear. Dropping α moves the root by about
#: |α|·t²/|β| (cell units), so float64 takes only an α that cannot change a float64 root:
#: 1e-15, as surfmaps.study.ground_truth does; the stable quadratic form below is exact for
#: any larger α. (The shader keeps 1e-7, below its own float32 rounding; with 1e-7 here the
#: CPU walk was up to 1.4e-7 texel off on nearly flat patches, issue 21.)
LINEAR_EPS = 1e-15

#: The corner rule (texels): a ray whose two exits from a cell are this close crosses both
#: edges at once — the order of two nearly equal exits is below float32 resolution, and a
#: symmetric camera puts whole pixel diagonals exactly through corners, so without it the
#: GPU and the reference would take different side cells — but only where that is provably
#: exact: the ray over the skipped sliver (within 2.5·CORNER_TEXELS of the corner C) stays
#: CORNER_MARGIN above h(C) (level 0: the corner's texel; above: the cell's bound ≥ h(C)),
#: and heights in [0, 1] rise at most √2 per texel, so nothing in the sliver can be hit. The
#: walk then resumes at the diagonal cell's true entry (the later exit), a point the ray
#: visits. Otherwise the exits are taken in their exact order. (Until issue 14 the rule was
#: unconditional and resumed at the earlier exit: hits were missed in the sliver, or accepted
#: in the diagonal cell at an entry point clipped into it where the ray never is —
#: checkerboards at 1–2° came back 1.4–209 texels off.) A descent picks its child exactly.
CORNER_TEXELS = 1e-3
#: Height margin (height units) of the corner rule: 4 · CORNER_TEXELS ≥ √2 · 2.5 · CORNER_TEXELS.
CORNER_MARGIN = 4.0 * CORNER_TEXELS

#: A shadow ray's start counts as on the surface where the height read there and the patch's
#: value differ by at most this (height units): on a GPU they are two float32 computations of
#: the same bilinear sample at a float32 point, which on steep relief differ by ~1e-5.
START_SLACK = 1e-4

#: Levels the texel cache remembers: the walk's current level and the CACHE_LEVELS − 1 above
#: it (the parent's texel gives a cell's bound; a grandparent's still gives it after an ascend).
#: The shader keeps them in registers (MAXMIP_CACHE_LEVELS); remembering every level (a
#: dynamically indexed array: about 50 % slower frames on llvmpipe) saves at most 1.1 more
#: fetches per pixel on the study's hardest views (docs/maxmip.md).
CACHE_LEVELS = 4

#: The walk starts this many levels below the level whose cells match the ray's whole run
#: (measured on the study's fields: 3 needs the fewest fetches on smooth and wall fields).
START_LEVEL_DROP = 3


def entry_root(alpha, beta, gamma) -> np.ndarray:
    """The root of α t² + β t + γ where f goes from < 0 to ≥ 0 (the larger root for α > 0,
    the smaller for α < 0, −γ/β for a rising linear f), NaN where there is none. The stable
    form of surfmaps.select.ground_truth.cell_root; linear only where α is below float64's
    resolution of the root (LINEAR_EPS)."""
    alpha, beta, gamma = (np.asarray(a, dtype=np.float64) for a in (alpha, beta, gamma))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        disc = beta * beta - 4.0 * alpha * gamma
        root = np.sqrt(np.maximum(disc, 0.0))
        q = -0.5 * (beta + np.where(beta >= 0.0, root, -root))
        ta = q / alpha
        tb = np.where(q != 0.0, gamma / q, ta)
        quadratic = np.where(alpha > 0.0, np.fmax(ta, tb), np.fmin(ta, tb))
        linear_t = np.where(beta > 0.0, -gamma / beta, np.nan)
    linear = np.abs(alpha) <= LINEAR_EPS * (np.abs(beta) + np.abs(gamma))
    return np.where(linear, linear_t, np.where(disc >= 0.0, quadratic, np.nan))


def _floor_toward(q: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Index of the cell a ray moving with sign(d) is in at coordinate q (cell units): on a
    boundary, the one it moves into."""
    return np.where(d < 0, np.ceil(q) - 1.0, np.floor(q))


def iteration_budget(p: pyramid_module.MaxPyramid, dx, dy, span=1.0, *,
                     cap: int = MAXMIP_ITERATIONS) -> np.ndarray:
    """Iterations a walk over ``p`` of the ray (x0 + dx·t, y0 + dy·t), t ∈ [0, span], can need:
    min(cap, Σ_k c_k^x·(ℓx/W + 2) + Σ_k c_k^y·(ℓy/H + 2) + 2·(top + 2)), ℓx = |dx|·span,
    ℓy = |dy|·span the texels it crosses sideways (Λ along each axis), c_k the cells per period
    of level k. Why it is enough: each iteration visits one cell at one level, and never the
    same (level, cell) twice (the walk is monotone in t, a descent goes to a child, an ascend
    to the parent of the *next* cell, a top-level leap past the cell's exit), so it visits
    only level-k cells the segment meets, at most c_k·(ℓ/N + 1) per axis + 1 (a period of N
    texels holds c_k boundaries). So a ray whose budget is below ``cap`` always finishes
    (tests/test_maxmip_exact.py checks iterations ≤ budget); one beyond it may run out and
    is flagged (``Traversal.converged``). (n,) int64."""
    dx = np.abs(np.asarray(dx, dtype=np.float64)) * np.asarray(span, dtype=np.float64)
    dy = np.abs(np.asarray(dy, dtype=np.float64)) * np.asarray(span, dtype=np.float64)
    top = p.top
    sum_x = float(sum(p.level_shape(k)[1] for k in range(top + 1)))
    sum_y = float(sum(p.level_shape(k)[0] for k in range(top + 1)))
    with np.errstate(invalid="ignore", over="ignore"):
        bound = sum_x * (dx / p.width + 2.0) + sum_y * (dy / p.height + 2.0) + 2.0 * (top + 2)
    bound = np.where(np.isfinite(bound), np.ceil(bound), float(cap))
    return np.minimum(bound, float(cap)).astype(np.int64)


def start_level(dx, dy, top: int) -> np.ndarray:
    """Level the walk starts at: clamp(ceil(log2(run + 1)) − START_LEVEL_DROP, 0, top), run =
    max(|dx|, |dy|) the texels the ray crosses sideways over the whole relief. A cell much
    wider than the run can only ever be descended; starting lower saves those fetches
    (straight down: level 0, one fetch). Any start level gives the same hit."""
    run = np.maximum(np.abs(np.asarray(dx, dtype=np.float64)),
                     np.abs(np.asarray(dy, dtype=np.float64)))
    wanted = np.ceil(np.log2(run + 1.0)) - START_LEVEL_DROP
    return np.clip(wanted, 0, top).astype(np.int64)


class _Axis:
    """Cell geometry of one axis (size N texels) at every level: level k has c_k = ⌈N / 2^k⌉
    cells per period, cell i spanning [i·2^k, min((i+1)·2^k, N)] (the last one is shorter when
    N is not a power of two). A ray's cell is an unwrapped index I = p·c_k + i (period p)."""

    def __init__(self, size: int, counts):
        self.size = float(size)
        self.counts = np.asarray(counts, dtype=np.float64)
        self.nominal = 2.0 ** np.arange(len(self.counts))

    def split(self, index, level):
        c = self.counts[level]
        period = np.floor(index / c)
        return period, index - period * c

    def bounds(self, index, level):
        period, i = self.split(index, level)
        start = period * self.size
        w = self.nominal[level]
        return start + i * w, start + np.minimum((i + 1.0) * w, self.size)

    def start(self, x, level, d):
        """Unwrapped index of the cell a ray moving with sign(d) is in at x (on a boundary,
        the one it moves into)."""
        c = self.counts[level]
        period = np.floor(x / self.size)
        i = _floor_toward((x - period * self.size) / self.nominal[level], d)
        i = np.clip(i, -1.0, c - 1.0)
        wrap = i < 0
        return np.where(wrap, (period - 1.0) * c + c - 1.0, period * c + i)

    def parent(self, index, level):
        period, i = self.split(index, level)
        return period * self.counts[level + 1] + np.floor(i * 0.5)

    def child(self, index, level, origin, d, s, tie):
        """Index at level − 1 of the child of ``index`` holding the ray at depth s: the far one
        of the two once the ray has reached the midline between them (its crossing depth ≤
        s + tie: the corner rule again; a descent often starts exactly on a child edge, where
        the position alone is a float-rounding coin toss)."""
        period, i = self.split(index, level)
        below = level - 1
        first = period * self.counts[below] + 2.0 * i
        second = 2.0 * i + 1.0 < self.counts[below]
        mid = period * self.size + (2.0 * i + 1.0) * self.nominal[below]
        with np.errstate(divide="ignore", invalid="ignore"):
            reached = np.where(d != 0.0, (mid - origin) / np.where(d != 0.0, d, 1.0) <= s + tie,
                               origin >= mid)
        far = np.where(d < 0.0, ~reached, reached)
        return np.where(second & far, first + 1.0, first)


def _axes(p: pyramid_module.MaxPyramid) -> tuple[_Axis, _Axis]:
    """The x and y cell geometry of ``p`` at every level."""
    top = p.top
    return (_Axis(p.width, [p.level_shape(k)[1] for k in range(top + 1)]),
            _Axis(p.height, [p.level_shape(k)[0] for k in range(top + 1)]))


def _texel_table(p: pyramid_module.MaxPyramid) -> tuple[np.ndarray, np.ndarray]:
    """(flat (texels, 4) float64, offsets (levels,) int64): the texels as the shader reads them
    (surfmaps.maps.pyramid.texture_levels: level 0 the corners, level k >= 1 the bounds of the
    2 x 2 children; max of a texel = its cell's bound), level k's texel (j, i) at
    flat[offsets[k] + j·cols_k + i]. Built once per pyramid (cached on it)."""
    cached = getattr(p, "_texel_table", None)
    if cached is not None:
        return cached
    texels = [np.asarray(t, dtype=np.float64).reshape(-1, 4) for t in
              pyramid_module.texture_levels(p)]
    offsets = np.concatenate([[0], np.cumsum([len(t) for t in texels])[:-1]]).astype(np.int64)
    table = (np.concatenate(texels), offsets)
    p._texel_table = table
    return table


class _Walk:
    """State and steps shared by the view walk (``traverse``) and the light walk
    (``shadow_traverse``): the cell geometry, the texel table, and per ray its cell (ci, cj)
    at ``level``, the texel cache and the fetch count. The two walks differ only in how a
    ray's height runs (falling 1 − s, rising h0 + t) and in what they do with a cell."""

    def __init__(self, p: pyramid_module.MaxPyramid, x0, y0, dx, dy, level):
        self.top = p.top
        self.ax, self.ay = _axes(p)
        self.cols = self.ax.counts.astype(np.int64)
        self.flat, self.offsets = _texel_table(p)
        self.channel = np.asarray(pyramid_module.CHILD_CHANNEL, dtype=np.int64)
        self.x0, self.y0, self.dx, self.dy = x0, y0, dx, dy
        n = len(x0)
        # The texel cache: column c = in-period index of the last texel read at level L + c
        # (-1: none), L the ray's current level; it slides with the walk (CACHE_LEVELS).
        self.cached = np.full((n, CACHE_LEVELS), -1, dtype=np.int64)
        self.fetches = np.zeros(n, dtype=np.int64)
        self.level = level
        with np.errstate(divide="ignore"):
            self.corner = CORNER_TEXELS / np.maximum(np.maximum(np.abs(dx), np.abs(dy)), 1e-300)
        self.ci = self.ax.start(x0, level, dx)
        self.cj = self.ay.start(y0, level, dy)

    def exits(self, idx):
        """(L, i, j, bx, by) of rays idx: level, cell, and the ray parameters of the cell's
        exits in x and y (from the origin, never accumulated; inf where the ray is parallel)."""
        L, i, j = self.level[idx], self.ci[idx], self.cj[idx]
        ddx, ddy, xx, yy = self.dx[idx], self.dy[idx], self.x0[idx], self.y0[idx]
        x_lo, x_hi = self.ax.bounds(i, L)
        y_lo, y_hi = self.ay.bounds(j, L)
        with np.errstate(divide="ignore", invalid="ignore"):
            bx = np.where(ddx > 0, (x_hi - xx) / ddx,
                          np.where(ddx < 0, (x_lo - xx) / ddx, np.inf))
            by = np.where(ddy > 0, (y_hi - yy) / ddy,
                          np.where(ddy < 0, (y_lo - yy) / ddy, np.inf))
        return L, i, j, bx, by

    def bound(self, idx, L, i, j):
        """(texel, own (m, 4), bound, from_parent) of rays idx's cells: the bound is a channel
        of the parent's texel where that is the cached one (free while the walk moves among
        siblings or just descended), else the max of the cell's own texel."""
        ii = self.ax.split(i, L)[1].astype(np.int64)
        jj = self.ay.split(j, L)[1].astype(np.int64)
        texel = jj * self.cols[L] + ii
        up = np.minimum(L + 1, self.top)
        parent = (jj // 2) * self.cols[up] + ii // 2
        from_parent = (L < self.top) & (self.cached[idx, 1] == parent)
        own = self.flat[self.offsets[L] + texel]
        bound = np.where(from_parent,
                         self.flat[self.offsets[up] + parent, self.channel[jj % 2, ii % 2]],
                         own.max(axis=1))
        return texel, own, bound, from_parent

    def read(self, idx, texel, needed):
        """Count the own texels the rays need (where the bound came from them, or for the
        exact test at level 0) unless cached: at most one fetch per iteration."""
        read = needed & (self.cached[idx, 0] != texel)
        self.fetches[idx[read]] += 1
        self.cached[idx[read], 0] = texel[read]

    def descend(self, rows, L, i, j, s):
        """Rays ``rows`` (indices) go down to the child of cell (i, j) at level L holding
        them at parameter s (exactly: no tolerance, the near child's sliver would be skipped);
        the cache slides down (the child level's entry is unknown)."""
        tie = np.zeros(len(rows))
        self.ci[rows] = self.ax.child(i, L, self.x0[rows], self.dx[rows], s, tie)
        self.cj[rows] = self.ay.child(j, L, self.y0[rows], self.dy[rows], s, tie)
        self.level[rows] = L - 1
        self.cached[rows, 1:] = self.cached[rows, :-1]
        self.cached[rows, 0] = -1

    def corner_height(self, own, bound, exact_test, rows):
        """The height the corner rule compares with: at level 0 where the cell's texel was
        read (exact_test), its corner C the ray leaves through (channel (dx > 0) + 2·(dy > 0));
        else the cell's bound (≥ h(C))."""
        channel = (self.dx[rows] > 0).astype(np.int64) + 2 * (self.dy[rows] > 0)
        return np.where(exact_test, np.take_along_axis(own, channel[:, None], 1)[:, 0], bound)

    def leave(self, rows, L, i, j, bx, by, s_exit, corner_height, falling=True, h0=None):
        """Rays ``rows`` leave cell (i, j) at s_exit into the neighbour, one level up when that
        left the parent cell too (Tevs et al.; the cache slides up then, the new top entry is
        unknown). Both neighbours at once (the diagonal cell) where the exits are within
        CORNER_TEXELS and the ray stays CORNER_MARGIN above ``corner_height`` over the sliver
        (falling: its height 1 − s at the later exit; rising: h0 + s_exit); else the exits in
        their exact order. Returns the parameter the rays resume at: the later exit after a
        diagonal step (the diagonal cell's true entry), else s_exit."""
        tie = self.corner[rows]
        later = np.maximum(bx, by)
        lowest = 1.0 - later if falling else h0 + s_exit
        allowed = (later <= s_exit + tie) & (lowest >= corner_height + CORNER_MARGIN)
        tie = np.where(allowed, tie, 0.0)
        step_x = bx <= s_exit + tie
        step_y = by <= s_exit + tie
        resume = np.where(step_x & step_y, np.maximum(np.minimum(later, 1.0 if falling else
                                                                 np.inf), s_exit), s_exit)
        ni = i + np.where(step_x, np.sign(self.dx[rows]), 0.0)
        nj = j + np.where(step_y, np.sign(self.dy[rows]), 0.0)
        top = self.top
        up = np.minimum(L + 1, top)
        if top > 0:
            at = np.minimum(L, top - 1)  # parent() needs a level that has one
            pi_old, pi_new = self.ax.parent(i, at), self.ax.parent(ni, at)
            pj_old, pj_new = self.ay.parent(j, at), self.ay.parent(nj, at)
            ascend = (L < top) & ((pi_old != pi_new) | (pj_old != pj_new))
        else:
            pi_new, pj_new = ni, nj
            ascend = np.zeros(len(rows), dtype=bool)
        self.ci[rows] = np.where(ascend, pi_new, ni)
        self.cj[rows] = np.where(ascend, pj_new, nj)
        self.level[rows] = np.where(ascend, up, L)
        going_up = rows[ascend]
        self.cached[going_up, :-1] = self.cached[going_up, 1:]
        self.cached[going_up, -1] = -1
        return resume


def _root_in_segment(t: np.ndarray) -> np.ndarray:
    """Roots a cell accepts: t in [−ROOT_SLACK, 1] (never past the segment's end)."""
    return np.isfinite(t) & (t >= -ROOT_SLACK) & (t <= 1.0)


def _patch_coefficients(corners, x, y, dx, dy, i, j, a0, b0, height_in, height_change):
    """(α, β, γ) of f(t) = h(P(t)) − R(t) on a level-0 cell's segment [a0, b0] re-parametrised
    by t in [0, 1]: corners (m, 4) the cell's h00, h10, h01, h11 (bilinear patch a + b fx +
    c fy + d fx fy), the ray (x + dx·s, y + dy·s) in cell (i, j), R = height_in at a0 changing
    by height_change to b0 (the quadratic of surfmaps.select.ground_truth)."""
    x_in = np.clip(x + dx * a0 - i, 0.0, 1.0)
    y_in = np.clip(y + dy * a0 - j, 0.0, 1.0)
    x_end = np.clip(x + dx * b0 - i, 0.0, 1.0)
    y_end = np.clip(y + dy * b0 - j, 0.0, 1.0)
    h = corners
    b = h[:, 1] - h[:, 0]
    c = h[:, 2] - h[:, 0]
    d = h[:, 0] - h[:, 1] - h[:, 2] + h[:, 3]
    ex = x_end - x_in
    ey = y_end - y_in
    alpha = d * ex * ey
    beta = b * ex + c * ey + d * (x_in * ey + y_in * ex) - height_change
    gamma = h[:, 0] + b * x_in + c * y_in + d * x_in * y_in - height_in
    return alpha, beta, gamma
