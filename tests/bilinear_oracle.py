"""A slow, independent first-hit oracle for view rays over the bilinear height field (tests only).

Written without the ground truth's or maxmip's code: the ray P(s) = (x0 + dx·s, y0 + dy·s)
(texel-centre coordinates, x = u·W − ½) at height 1 − s is cut at every integer x and y line
it crosses (the sorted parameters of those crossings), so each piece lies in one bilinear
cell; on each piece f(s) = h(P(s)) − (1 − s) is sampled at ``samples`` equal steps and at the
vertex of the parabola through its ends and midpoint (f is exactly quadratic on a piece, so
no touch is missed), each sample's height read by its own GL_LINEAR + GL_REPEAT lookup
(floor, fractions, four texels), float64. The first sample with f ≥ 0 is bracketed with the
previous one and bisected ``bisections`` times. Returns the depth s of the first hit in
[0, 1] (depth 1 reaches h = 0: every map is hit there).
"""

from __future__ import annotations

import numpy as np


def _height(texels: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    rows, cols = texels.shape
    xf, yf = np.floor(x), np.floor(y)
    fx, fy = x - xf, y - yf
    i0 = np.mod(xf, cols).astype(np.int64)
    j0 = np.mod(yf, rows).astype(np.int64)
    i1, j1 = (i0 + 1) % cols, (j0 + 1) % rows
    return ((texels[j0, i0] * (1 - fx) + texels[j0, i1] * fx) * (1 - fy)
            + (texels[j1, i0] * (1 - fx) + texels[j1, i1] * fx) * fy)


def _lines(x0: float, dx: float) -> np.ndarray:
    """Ray parameters in (0, 1) where x0 + dx·s crosses an integer."""
    if dx == 0.0:
        return np.zeros(0)
    lo, hi = sorted((x0, x0 + dx))
    k = np.arange(np.ceil(lo), np.floor(hi) + 1.0)
    s = (k - x0) / dx
    return s[(s > 0.0) & (s < 1.0)]


def first_hit_depth(height_gl: np.ndarray, x0, y0, dx, dy, *, samples: int = 8,
                    bisections: int = 60) -> np.ndarray:
    """Depth s of the first hit of each ray (see module doc). height_gl (H, W) float64 in GL
    order (row 0 = v = 0); x0, y0, dx, dy (n,) texel-centre origin and run over s ∈ [0, 1]."""
    texels = np.asarray(height_gl, dtype=np.float64)
    out = np.ones(len(x0))
    fine = np.linspace(0.0, 1.0, samples + 1)
    for r in range(len(x0)):
        ox, oy, rx, ry = float(x0[r]), float(y0[r]), float(dx[r]), float(dy[r])
        cuts = np.unique(np.concatenate([[0.0, 1.0], _lines(ox, rx), _lines(oy, ry)]))
        a, b = cuts[:-1], cuts[1:]
        # per piece: samples at equal steps, plus the parabola's vertex
        s = a[:, None] + (b - a)[:, None] * fine[None, :]
        f = _height(texels, ox + rx * s, oy + ry * s) - (1.0 - s)
        f0, fm, f1 = f[:, 0], _height(texels, ox + rx * (a + b) / 2, oy + ry * (a + b) / 2) \
            - (1.0 - (a + b) / 2), f[:, -1]
        # f(t) = A t² + B t + C on t ∈ [0, 1]
        A = 2.0 * (f1 + f0 - 2.0 * fm)
        B = f1 - f0 - A
        with np.errstate(divide="ignore", invalid="ignore"):
            tv = np.where(A < 0.0, -B / (2.0 * A), -1.0)
        tv = np.where((tv > 0.0) & (tv < 1.0), tv, 0.0)
        sv = a + (b - a) * tv
        fv = _height(texels, ox + rx * sv, oy + ry * sv) - (1.0 - sv)
        s_all = np.concatenate([s, sv[:, None]], axis=1)
        f_all = np.concatenate([f, fv[:, None]], axis=1)
        order = np.argsort(s_all, axis=1, kind="stable")
        s_all = np.take_along_axis(s_all, order, axis=1).ravel()
        f_all = np.take_along_axis(f_all, order, axis=1).ravel()
        hit = np.nonzero(f_all >= 0.0)[0]
        if len(hit) == 0:
            continue
        k = hit[0]
        if k == 0:
            out[r] = s_all[0]
            continue
        lo, hi = s_all[k - 1], s_all[k]
        for _ in range(bisections):
            mid = 0.5 * (lo + hi)
            if _height(texels, np.array([ox + rx * mid]), np.array([oy + ry * mid]))[0] \
                    - (1.0 - mid) >= 0.0:
                hi = mid
            else:
                lo = mid
        out[r] = hi
    return out
