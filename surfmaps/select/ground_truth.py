"""Exact ray / height-field intersections for the study (float64, vectorised over rays).

The height field is the one the renderer samples: GL_LINEAR + GL_REPEAT, no mipmaps, texel
centres at ((i + ½)/W, (j + ½)/H) (docs/conventions.md, OpenGL 4.5 core 8.14.2). In texel-centre
coordinates x = u·W − ½, y = v·H − ½ (v up, so y indexes the image rows bottom-up) the field
is, inside the cell [i, i+1] × [j, j+1] with fx = x − i, fy = y − j,

    h = a + b·fx + c·fy + d·fx·fy,   a = h00, b = h10 − h00, c = h01 − h00,
                                     d = h00 − h10 − h01 + h11,

a bilinear patch; patches agree on the shared edges, so h is continuous.

A ray is P(s) = origin_uv + step_uv·s in UV and R(s) = start_height + rise·s in height units,
s ∈ [s_begin, s_end]. A 2-D DDA walks the cells the ray's footprint crosses (boundaries
computed from the origin, never accumulated); inside a cell the segment is re-parametrised by
t ∈ [0, 1] from its entry to its exit point, so that every coefficient is O(1) however long or
short the segment, and f(t) = h(P) − R is the quadratic

    α t² + β t + γ,   α = d·Δx·Δy,
                      β = b·Δx + c·Δy + d·(x_in·Δy + y_in·Δx) − Δr,
                      γ = h(x_in, y_in) − r_in.

Its roots come from the numerically stable form q = −½(β + sign(β)·√Δ), roots q/α and γ/q
(Press et al., Numerical Recipes, 5.6); |α| ≤ 1e-15·(|β| + |γ|) is treated as linear
(t = −γ/β), where the quadratic root q/α is out of range anyway. Each root is typed by the sign
of f' there: for α > 0 the smaller root is an *exit* (f goes from ≥ 0 to < 0, the ray leaves
the solid) and the larger an *entry*; for α < 0 the other way round; a linear root is an entry
when β > 0. So a cell has at most one candidate of each kind.

Geometry (docs/conventions.md, docs/methods.md): the polygon is at h = 1, the relief of depth ``scale``
UV units lies below it, a view ray enters at uv at height 1 and falls. Its parameter s is the
depth below the polygon in height units (the reference's ``depth``): P(s) = uv − V.xy/V.z ·
scale · s, R(s) = 1 − s. A light ray rises from the hit: P(t) = uv + L.xy/L.z · scale · t,
R(t) = h0 + t.

Exactness: the result is the exact first crossing of the bilinear model up to float64
rounding (about 1e-12 texel here; roots within 1e-12 of a cell edge are accepted on either
side). Only [1 − max h, 1 − min h] is searched for view rays (no hit is possible above the
field's maximum, and below its minimum the ray is inside), which is exact and makes constant
maps cost one cell.

References
----------
Musgrave 1988, "Grid tracing: fast ray tracing for height fields" (cell walk).
Amanatides & Woo 1987, "A fast voxel traversal algorithm for ray tracing" (DDA).
Press et al., "Numerical Recipes", section 5.6 (stable quadratic roots).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Rays still unresolved after this many cells are reported as not valid (``valid`` False).
MAX_CELLS = 1 << 17
#: Roots up to this far outside [0, 1] (in units of the cell segment) are accepted and clamped.
ROOT_SLACK = 1e-12
#: |α| below this times (|β| + |γ|) is the linear case.
LINEAR_EPS = 1e-15


def gl_texels(height: np.ndarray) -> np.ndarray:
    """(H, W) heights, row 0 = top (as files store them) → float64 (H, W) in GL order (row 0 =
    v = 0, the image's bottom row), contiguous. Raises ValueError on other shapes or NaN/Inf."""
    height = np.asarray(height, dtype=np.float64)
    if height.ndim != 2 or 0 in height.shape:
        raise ValueError(f"height must be (H, W), got shape {height.shape}")
    if not np.isfinite(height).all():
        raise ValueError("height has NaN or Inf texels (rejected, as at import)")
    return np.ascontiguousarray(height[::-1])


def sample(height: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Bilinear GL_LINEAR + GL_REPEAT sample of (H, W) ``height`` (row 0 = top) at (..., 2)
    v-up ``uv``; returns (...) float64. The same model the intersection uses."""
    return _sample_gl(gl_texels(height), np.asarray(uv, dtype=np.float64))


def _sample_gl(texels: np.ndarray, uv: np.ndarray) -> np.ndarray:
    rows, cols = texels.shape
    x = uv[..., 0] * cols - 0.5
    y = uv[..., 1] * rows - 0.5
    x0 = np.floor(x)
    y0 = np.floor(y)
    fx = x - x0
    fy = y - y0
    i0 = np.mod(x0, cols).astype(np.int64)
    j0 = np.mod(y0, rows).astype(np.int64)
    i1 = (i0 + 1) % cols
    j1 = (j0 + 1) % rows
    bottom = texels[j0, i0] * (1 - fx) + texels[j0, i1] * fx
    top = texels[j1, i0] * (1 - fx) + texels[j1, i1] * fx
    return bottom * (1 - fy) + top * fy


def cell_maxima(height: np.ndarray) -> np.ndarray:
    """Maximum of the bilinear field over each cell, (H, W) float64 in image order (row 0 =
    top): the cell whose lower-left corner is texel (row r, column c) in GL terms, i.e. the
    square between the texel centres (c, c+1) × (v-rows r, r+1) wrapping at the edges.

    A bilinear patch is linear along each axis, so its maximum is at a corner: this is the
    exact (tightest) bound a conservative maximum-height pyramid must hold at level 0 for
    GL_LINEAR sampling (issue 8)."""
    t = gl_texels(height)
    m = np.maximum(np.maximum(t, np.roll(t, -1, axis=1)),
                   np.maximum(np.roll(t, -1, axis=0), np.roll(np.roll(t, -1, axis=0), -1, axis=1)))
    return np.ascontiguousarray(m[::-1])


def cell_root(alpha, beta, gamma, kind: str) -> np.ndarray:
    """The root of α t² + β t + γ of the given kind ("enter": f' ≥ 0 there, f goes from < 0 to
    ≥ 0; "exit": f' < 0), per element; NaN where there is none. Stable form (module doc);
    |α| ≤ LINEAR_EPS·(|β| + |γ|) is solved as β t + γ = 0. Arrays of equal shape, float64."""
    alpha = np.asarray(alpha, dtype=np.float64)
    beta = np.asarray(beta, dtype=np.float64)
    gamma = np.asarray(gamma, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        disc = beta * beta - 4.0 * alpha * gamma
        root = np.sqrt(np.maximum(disc, 0.0))
        q = -0.5 * (beta + np.where(beta >= 0.0, root, -root))
        ta = q / alpha
        tb = gamma / q
        low = np.fmin(ta, tb)
        high = np.fmax(ta, tb)
        linear_root = -gamma / beta
    linear = np.abs(alpha) <= LINEAR_EPS * (np.abs(beta) + np.abs(gamma))
    if kind == "enter":
        quadratic = np.where(alpha > 0.0, high, low)
        linear_t = np.where(beta > 0.0, linear_root, np.nan)
    elif kind == "exit":
        quadratic = np.where(alpha > 0.0, low, high)
        linear_t = np.where(beta < 0.0, linear_root, np.nan)
    else:
        raise ValueError(f"kind must be 'enter' or 'exit', not {kind!r}")
    return np.where(linear, linear_t, np.where(disc >= 0.0, quadratic, np.nan))


@dataclass
class Crossing:
    """Result of ``first_crossing`` for n rays: s (n,) float64 ray parameter of the crossing
    (s_end where none was found); found (n,) bool; resolved (n,) bool (False where the walk
    hit ``max_cells`` first); cells (n,) int64 cells visited."""

    s: np.ndarray
    found: np.ndarray
    resolved: np.ndarray
    cells: np.ndarray


def first_crossing(height: np.ndarray, origin_uv, step_uv, start_height, rise, s_begin, s_end,
                   *, kind: str = "enter", check_start: bool = True,
                   max_cells: int = MAX_CELLS, texels: np.ndarray | None = None) -> Crossing:
    """First crossing of n rays with the bilinear height field (module doc for the model).

    height (H, W) row 0 = top (or ``texels`` already in GL order from ``gl_texels``);
    origin_uv (n, 2) and step_uv (n, 2) UV and UV per unit s; start_height, rise, s_begin,
    s_end (n,) or scalars, height units. Ray: P(s) = origin + step·s, R(s) = start + rise·s on
    [s_begin, s_end]; f(s) = h(P(s)) − R(s).

    kind "enter": the first s where f becomes ≥ 0 (ray meets the solid from outside);
    "exit": the first s where f goes from ≥ 0 to < 0 (ray leaves the solid). check_start:
    also accept s_begin itself when f(s_begin) already satisfies the kind (f ≥ 0 for enter,
    f < 0 for exit); turn it off for rays that start on the surface (shadow rays, exits from a
    hit), where the start's own root is typed by f' instead. Later cell entries are always
    checked that way (continuity of f makes them the crossing).
    """
    if texels is None:
        texels = gl_texels(height)
    rows, cols = texels.shape
    origin = np.atleast_2d(np.asarray(origin_uv, dtype=np.float64))
    n = len(origin)
    step = np.broadcast_to(np.asarray(step_uv, dtype=np.float64), (n, 2))
    r0 = np.broadcast_to(np.asarray(start_height, dtype=np.float64), (n,))
    rz = np.broadcast_to(np.asarray(rise, dtype=np.float64), (n,))
    s_lo = np.broadcast_to(np.asarray(s_begin, dtype=np.float64), (n,)).copy()
    s_hi = np.broadcast_to(np.asarray(s_end, dtype=np.float64), (n,))
    if not (np.isfinite(origin).all() and np.isfinite(step).all() and np.isfinite(r0).all()
            and np.isfinite(rz).all() and np.isfinite(s_lo).all() and np.isfinite(s_hi).all()):
        raise ValueError("first_crossing: ray parameters must be finite")

    x0 = origin[:, 0] * cols - 0.5
    y0 = origin[:, 1] * rows - 0.5
    dx = step[:, 0] * cols
    dy = step[:, 1] * rows
    sx = np.sign(dx)
    sy = np.sign(dy)

    s_out = s_lo.copy()
    found = np.zeros(n, dtype=bool)
    resolved = np.zeros(n, dtype=bool)
    cells = np.zeros(n, dtype=np.int64)

    # Starting cell: the one the ray moves into when it starts on a cell edge.
    xs = x0 + dx * s_lo
    ys = y0 + dy * s_lo
    ci = np.where(dx < 0, np.ceil(xs) - 1, np.floor(xs))
    cj = np.where(dy < 0, np.ceil(ys) - 1, np.floor(ys))
    s_cur = s_lo.copy()
    first = np.ones(n, dtype=bool)

    active = np.ones(n, dtype=bool)
    if check_start:
        f0 = _sample_gl(texels, origin + step * s_lo[:, None]) - (r0 + rz * s_lo)
        at_start = f0 >= 0.0 if kind == "enter" else f0 < 0.0
        found[at_start] = True
        resolved[at_start] = True
        s_out[at_start] = s_lo[at_start]
        active &= ~at_start
    empty = active & (s_hi < s_lo)
    resolved[empty] = True
    active &= ~empty

    idx = np.nonzero(active)[0]
    visited = 0
    while len(idx) and visited < max_cells:
        visited += 1
        i = ci[idx]
        j = cj[idx]
        sc = s_cur[idx]
        ddx = dx[idx]
        ddy = dy[idx]
        with np.errstate(divide="ignore", invalid="ignore"):
            bx = np.where(ddx > 0, (i + 1 - x0[idx]) / ddx,
                          np.where(ddx < 0, (i - x0[idx]) / ddx, np.inf))
            by = np.where(ddy > 0, (j + 1 - y0[idx]) / ddy,
                          np.where(ddy < 0, (j - y0[idx]) / ddy, np.inf))
        end = s_hi[idx]
        so = np.maximum(np.minimum(np.minimum(bx, by), end), sc)
        x_in = np.clip(x0[idx] + ddx * sc - i, 0.0, 1.0)
        y_in = np.clip(y0[idx] + ddy * sc - j, 0.0, 1.0)
        x_end = np.clip(x0[idx] + ddx * so - i, 0.0, 1.0)
        y_end = np.clip(y0[idx] + ddy * so - j, 0.0, 1.0)
        r_in = r0[idx] + rz[idx] * sc
        r_end = r0[idx] + rz[idx] * so

        i0 = np.mod(i, cols).astype(np.int64)
        j0 = np.mod(j, rows).astype(np.int64)
        i1 = (i0 + 1) % cols
        j1 = (j0 + 1) % rows
        h00 = texels[j0, i0]
        h10 = texels[j0, i1]
        h01 = texels[j1, i0]
        h11 = texels[j1, i1]
        b = h10 - h00
        c = h01 - h00
        d = h00 - h10 - h01 + h11
        ex = x_end - x_in
        ey = y_end - y_in
        alpha = d * ex * ey
        beta = b * ex + c * ey + d * (x_in * ey + y_in * ex) - (r_end - r_in)
        gamma = h00 + b * x_in + c * y_in + d * x_in * y_in - r_in

        t = cell_root(alpha, beta, gamma, kind)
        ok = np.isfinite(t) & (t >= -ROOT_SLACK) & (t <= 1.0 + ROOT_SLACK)
        # Entering a later cell already on the other side is a crossing at its entry.
        entry = ~first[idx] & ((gamma >= 0.0) if kind == "enter" else (gamma < 0.0))
        t = np.where(entry, 0.0, np.clip(np.where(ok, t, 0.0), 0.0, 1.0))
        hit = entry | ok
        cells[idx] += 1

        done = idx[hit]
        s_out[done] = sc[hit] + t[hit] * (so[hit] - sc[hit])
        found[done] = True
        resolved[done] = True

        miss = ~hit
        at_end = miss & (so >= end)
        resolved[idx[at_end]] = True
        s_out[idx[at_end]] = end[at_end]
        go = miss & ~at_end
        g = idx[go]
        step_x = bx[go] <= so[go]
        step_y = by[go] <= so[go]
        ci[g] += np.where(step_x, sx[g], 0.0)
        cj[g] += np.where(step_y, sy[g], 0.0)
        s_cur[g] = so[go]
        first[g] = False
        idx = g
    s_out[idx] = s_hi[idx]
    return Crossing(s=s_out, found=found, resolved=resolved, cells=cells)


@dataclass
class ViewHit:
    """Exact first hits of n view rays.

    uv (n, 2) float64 UV of the hit, not wrapped (uv_entry − V.xy/V.z·scale·depth; wrap it
    modulo 1 to sample); depth (n,) height units below the polygon along the ray, in [0, 1]
    (the reference's ``ParallaxResult.depth``); height (n,) = 1 − depth = h(uv) at the hit;
    exit_depth (n,) depth of the first exit from the solid after the hit (inf when the ray
    stays inside down to the field's minimum); valid (n,) bool: V.z > 0 and the walk finished
    within max_cells (invalid rays hold uv = entry uv, depth 0, exit inf: finite values, to be
    excluded by metrics); cells (n,) int64 cells walked; step_uv (n, 2) UV per unit depth.
    """

    uv: np.ndarray
    depth: np.ndarray
    height: np.ndarray
    exit_depth: np.ndarray
    valid: np.ndarray
    cells: np.ndarray
    step_uv: np.ndarray


def view_step(view: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """(step_uv (n, 2) = −V.xy/V.z·scale, ok (n,) bool = V.z > 0) for (n, 3) unit tangent-space
    views toward the eye; step is 0 where not ok."""
    view = np.atleast_2d(np.asarray(view, dtype=np.float64))
    ok = view[:, 2] > 0.0
    vz = np.where(ok, view[:, 2], 1.0)
    step = np.where(ok[:, None], -view[:, :2] / vz[:, None] * float(scale), 0.0)
    ok &= np.isfinite(step).all(axis=1)
    return np.where(ok[:, None], step, 0.0), ok


def first_hit(height: np.ndarray, uv, view, scale: float, *, exits: bool = True,
              max_cells: int = MAX_CELLS) -> ViewHit:
    """Exact first hit (and first exit after it) of view rays with the height field.

    height (H, W) in [0, 1], row 0 = top; uv (n, 2) v-up entry points on the polygon (h = 1);
    view (n, 3) unit tangent-space vectors toward the eye (or (3,) for all); scale: relief depth
    in UV units (z = scale·h). The ray is P(s) = uv − V.xy/V.z·scale·s at height 1 − s
    (docs/methods.md, POM's ray). Returns a ViewHit. Rays with V.z ≤ 0 never enter the relief from
    above: valid False. scale 0 (a flat polygon): every ray hits at depth 1 − h(uv) straight
    below its entry (the relief has no thickness, so the shift is 0).
    """
    texels = gl_texels(height)
    uv = np.atleast_2d(np.asarray(uv, dtype=np.float64))
    n = len(uv)
    view = np.broadcast_to(np.asarray(view, dtype=np.float64), (n, 3))
    step, ok = view_step(view, scale)
    top = float(texels.max())
    bottom = float(texels.min())
    s_begin = np.full(n, max(0.0, 1.0 - top))
    s_end = np.full(n, max(0.0, 1.0 - bottom))
    hit = first_crossing(None, uv, step, 1.0, -1.0, s_begin, s_end, kind="enter",
                         max_cells=max_cells, texels=texels)
    valid = ok & hit.resolved & hit.found
    depth = np.where(valid, hit.s, 0.0)
    exit_depth = np.full(n, np.inf)
    cells = hit.cells.copy()
    if exits and valid.any():
        idx = np.nonzero(valid)[0]
        out = first_crossing(None, uv[idx], step[idx], 1.0, -1.0, depth[idx], s_end[idx],
                             kind="exit", check_start=False, max_cells=max_cells,
                             texels=texels)
        exit_depth[idx] = np.where(out.found, out.s, np.inf)
        valid[idx[~out.resolved]] = False
        cells[idx] += out.cells
    hit_uv = uv + step * depth[:, None]
    return ViewHit(uv=hit_uv, depth=depth, height=1.0 - depth, exit_depth=exit_depth,
                   valid=valid, cells=cells, step_uv=step)


def light_step(light: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """(step_uv (n, 2) = L.xy/L.z·scale per unit of height risen, ok (n,) = L.z > 0) for (n, 3)
    unit tangent-space vectors toward the light."""
    light = np.atleast_2d(np.asarray(light, dtype=np.float64))
    ok = light[:, 2] > 0.0
    lz = np.where(ok, light[:, 2], 1.0)
    step = np.where(ok[:, None], light[:, :2] / lz[:, None] * float(scale), 0.0)
    ok &= np.isfinite(step).all(axis=1)
    return np.where(ok[:, None], step, 0.0), ok


def hard_shadow(height: np.ndarray, uv, surface_height, light, scale: float, *,
                max_cells: int = MAX_CELLS, texels: np.ndarray | None = None) -> np.ndarray:
    """Exact hard-shadow visibility of a point light (direction) from points on the surface.

    uv (n, 2) points on the relief (e.g. ``ViewHit.uv``), surface_height (n,) their h;
    light (n, 3) or (3,) unit tangent-space vectors toward the light. The light ray rises from
    (uv, h0) as P(t) = uv + L.xy/L.z·scale·t, R(t) = h0 + t and is blocked if it enters the
    solid before it rises above the field's maximum. Where it starts on the surface the start
    root is typed by f' (a light under the local tangent plane is blocked at once).
    Returns (n,) float64: 1 visible, 0 shadowed. A light at or below the polygon's plane
    (L.z ≤ 0) or a walk that exceeds max_cells gives 0 (no light reaches through an unbounded
    tiled relief at grazing incidence; never NaN).
    """
    if texels is None:
        texels = gl_texels(height)
    uv = np.atleast_2d(np.asarray(uv, dtype=np.float64))
    n = len(uv)
    h0 = np.broadcast_to(np.asarray(surface_height, dtype=np.float64), (n,))
    light = np.broadcast_to(np.asarray(light, dtype=np.float64), (n, 3))
    step, ok = light_step(light, scale)
    if scale == 0:
        return ok.astype(np.float64)
    s_end = np.maximum(float(texels.max()) - h0, 0.0)
    hit = first_crossing(None, uv, step, h0, 1.0, 0.0, s_end, kind="enter", check_start=False,
                         max_cells=max_cells, texels=texels)
    visible = ok & hit.resolved & ~hit.found
    return visible.astype(np.float64)


def disc_directions(light: np.ndarray, radius_deg: float, samples: int = 32) -> np.ndarray:
    """``samples`` unit directions spread evenly (Vogel/Fibonacci spiral) over the cone of
    half-angle radius_deg around the unit vector ``light`` (3,); returns (samples, 3)."""
    light = np.asarray(light, dtype=np.float64)
    light = light / np.linalg.norm(light)
    helper = np.array([1.0, 0.0, 0.0]) if abs(light[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(light, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(light, e1)
    k = np.arange(samples)
    # Equal solid angle rings: cos θ uniform in [cos ρ, 1].
    cos_rho = math.cos(math.radians(radius_deg))
    cos_theta = 1.0 - (k + 0.5) / samples * (1.0 - cos_rho)
    sin_theta = np.sqrt(np.maximum(0.0, 1.0 - cos_theta ** 2))
    phi = k * math.pi * (3.0 - math.sqrt(5.0))
    return (cos_theta[:, None] * light + sin_theta[:, None]
            * (np.cos(phi)[:, None] * e1 + np.sin(phi)[:, None] * e2))


def soft_shadow(height: np.ndarray, uv, surface_height, light, scale: float, *,
                radius_deg: float = 5.0, samples: int = 32,
                max_cells: int = MAX_CELLS) -> np.ndarray:
    """Soft-shadow ground truth of a disc light: the fraction of ``samples`` directions over
    the cone of half-angle ``radius_deg`` around ``light`` (3,) that ``hard_shadow`` finds
    unblocked, for n points (uv (n, 2), surface_height (n,)). Returns (n,) float64 in [0, 1].
    Directions under the plane count as blocked."""
    texels = gl_texels(height)
    uv = np.atleast_2d(np.asarray(uv, dtype=np.float64))
    n = len(uv)
    h0 = np.broadcast_to(np.asarray(surface_height, dtype=np.float64), (n,))
    directions = disc_directions(light, radius_deg, samples)
    all_uv = np.tile(uv, (samples, 1))
    all_h = np.tile(h0, samples)
    all_l = np.repeat(directions, n, axis=0)
    visible = hard_shadow(None, all_uv, all_h, all_l, scale, max_cells=max_cells,
                          texels=texels)
    return visible.reshape(samples, n).mean(axis=0)


def dense_first_hit(height: np.ndarray, uv, view, scale: float, *, samples: int = 4096,
                    bisections: int = 80) -> np.ndarray:
    """Cross-check only, never the reference: the first sign change of f(s) = h(P(s)) − (1 − s)
    among ``samples`` equal steps of s ∈ [0, 1], refined by bisection. Misses features thinner
    than a step (thin walls). uv (n, 2), view (n, 3) or (3,). Returns depth (n,) float64."""
    texels = gl_texels(height)
    uv = np.atleast_2d(np.asarray(uv, dtype=np.float64))
    n = len(uv)
    view = np.broadcast_to(np.asarray(view, dtype=np.float64), (n, 3))
    step, _ok = view_step(view, scale)
    s = np.linspace(0.0, 1.0, samples + 1)
    below = np.zeros(n)
    above = np.ones(n)
    done = np.zeros(n, dtype=bool)
    start_inside = _sample_gl(texels, uv) >= 1.0
    above[start_inside] = 0.0
    done |= start_inside
    previous = np.zeros(n)
    for k in range(1, samples + 1):
        if done.all():
            break
        f = _sample_gl(texels, uv + step * s[k]) - (1.0 - s[k])
        new = ~done & (f >= 0.0)
        below[new] = previous[new]
        above[new] = s[k]
        done |= new
        previous[:] = s[k]
    for _ in range(bisections):
        middle = 0.5 * (below + above)
        f = _sample_gl(texels, uv + step * middle[:, None]) - (1.0 - middle)
        inside = f >= 0.0
        above = np.where(inside, middle, above)
        below = np.where(inside, below, middle)
    return np.where(start_inside, 0.0, above)
