"""Error and cost of one parallax method's result against the exact ground truth.

Units: UV errors in texels of the height map (the torus distance on the tiling map, since the
picture only depends on uv modulo 1); depth errors in height units (1 = the whole relief);
rates are fractions of the valid rays. Every function takes n rays as arrays and returns plain
Python numbers (JSON-ready).
"""

from __future__ import annotations

import numpy as np

from surfmaps.select import rays
from surfmaps.select.ground_truth import ViewHit

#: A result further than this from the exact hit (texels) is a wrong hit.
WRONG_HIT_TEXELS = 1.0
#: Pixel group of the divergence proxy (a GPU warp/wave covers about 8×4 pixels).
GROUP = (4, 8)  # rows, columns


def summary(values: np.ndarray) -> dict:
    """{mean, p50, p95, p99, max} of a 1-D array (NaN-free); zeros for an empty one."""
    values = np.asarray(values, dtype=np.float64)
    if values.size == 0:
        return {"mean": 0.0, "p50": 0.0, "p95": 0.0, "p99": 0.0, "max": 0.0}
    p50, p95, p99 = np.percentile(values, [50, 95, 99])
    return {"mean": float(values.mean()), "p50": float(p50), "p95": float(p95),
            "p99": float(p99), "max": float(values.max())}


def texel_distance(uv_a: np.ndarray, uv_b: np.ndarray, shape) -> np.ndarray:
    """Torus distance in texels between (n, 2) UVs on an (H, W) tiling map: the difference in
    texels (Δu·W, Δv·H) reduced to the nearest periodic image. Returns (n,) float64."""
    rows, cols = shape
    size = np.array([cols, rows], dtype=np.float64)
    d = (np.asarray(uv_a, dtype=np.float64) - np.asarray(uv_b, dtype=np.float64)) * size
    d -= np.round(d / size) * size
    return np.hypot(d[:, 0], d[:, 1])


def ray_depth_of(uv_result: np.ndarray, uv_entry: np.ndarray, step_uv: np.ndarray,
                 depth_result: np.ndarray) -> np.ndarray:
    """Where along the view ray a result lies (depth units): the projection of uv' − uv onto
    the ray's footprint step (UV per unit depth); the method's own depth where the step is ~0
    (straight down). For the marching methods (uv' = uv + step·depth) this is their depth."""
    step = np.asarray(step_uv, dtype=np.float64)
    length2 = np.einsum("ij,ij->i", step, step)
    offset = np.asarray(uv_result, dtype=np.float64) - uv_entry
    with np.errstate(divide="ignore", invalid="ignore"):
        projected = np.einsum("ij,ij->i", offset, step) / length2
    return np.where(length2 > 1e-24, projected, depth_result)


def fetch_cost(fetches: np.ndarray, image_shape=None) -> dict:
    """Fetches per pixel: mean, max, and (with image_shape (rows, cols), rays in row-major
    order) the mean over GROUP-sized pixel groups of the group's maximum: a warp runs as long
    as its slowest pixel, so this is the proxy for divergence cost."""
    fetches = np.asarray(fetches, dtype=np.float64)
    out = {"mean": float(fetches.mean()) if fetches.size else 0.0,
           "max": float(fetches.max()) if fetches.size else 0.0}
    if image_shape is not None and fetches.size:
        rows, cols = image_shape
        gr, gc = GROUP
        r, c = rows // gr * gr, cols // gc * gc
        if r and c:
            blocks = fetches.reshape(rows, cols)[:r, :c].reshape(r // gr, gr, c // gc, gc)
            out["group_max_mean"] = float(blocks.max(axis=(1, 3)).mean())
        else:
            out["group_max_mean"] = out["max"]
    return out


def silhouette_confusion(uv_result: np.ndarray, uv_truth: np.ndarray, valid: np.ndarray,
                         bounds=(0.0, 1.0, 0.0, 1.0)) -> dict:
    """The thesis' silhouette test (3.2: discard where uv' leaves the bounds) applied to the
    method's uv' and to the exact (unwrapped) hit uv: rates of kept/kept, kept where the exact
    answer discards (false_keep), discarded where it keeps (false_discard), and both discard,
    over the valid rays."""
    def inside(uv):
        return ((uv[:, 0] >= bounds[0]) & (uv[:, 0] <= bounds[1]) & (uv[:, 1] >= bounds[2])
                & (uv[:, 1] <= bounds[3]))

    method = inside(np.nan_to_num(uv_result, nan=-1.0))[valid]
    truth = inside(uv_truth)[valid]
    n = max(int(valid.sum()), 1)
    return {"kept": float((method & truth).sum() / n),
            "false_keep": float((method & ~truth).sum() / n),
            "false_discard": float((~method & truth).sum() / n),
            "discarded": float((~method & ~truth).sum() / n)}


def view_metrics(uv_entry: np.ndarray, uv_result: np.ndarray, depth_result: np.ndarray,
                 truth: ViewHit, shape, *, fetches: np.ndarray | None = None,
                 image_shape=None) -> dict:
    """Every error metric of one method's result on n rays.

    uv_entry (n, 2) entry uvs; uv_result (n, 2), depth_result (n,) the method's uv' and depth
    (ParallaxResult); truth: ground_truth.first_hit of the same rays; shape (H, W) of the map.
    Returns {rays, valid_rays, nonfinite (count of NaN/Inf in uv' and depth over all rays),
    uv_error_texels {mean, p50, p95, p99, max, p95_upper (the 95 % upper confidence bound on
    the p95 over the valid rays, surfmaps.select.rays.quantile_upper_bound; None with fewer
    than 59)}, depth_error {...}, wrong_hit_rate (> 1 texel),
    tunnelling_rate (wrong hits lying past the ray's first exit from the solid: the search
    stepped through a wall), silhouette {...}, fetches {...}}.
    """
    uv_result = np.asarray(uv_result, dtype=np.float64)
    depth_result = np.asarray(depth_result, dtype=np.float64)
    finite = np.isfinite(uv_result).all(axis=1) & np.isfinite(depth_result)
    nonfinite = int((~np.isfinite(uv_result)).sum() + (~np.isfinite(depth_result)).sum())
    valid = truth.valid & finite
    n_valid = int(valid.sum())
    error = texel_distance(uv_result[valid], truth.uv[valid], shape)
    depth_error = np.abs(depth_result[valid] - truth.depth[valid])
    along = ray_depth_of(uv_result[valid], uv_entry[valid], truth.step_uv[valid],
                         depth_result[valid])
    wrong = error > WRONG_HIT_TEXELS
    tunnelled = wrong & (along > truth.exit_depth[valid])
    denominator = max(n_valid, 1)
    out = {
        "rays": int(len(uv_result)), "valid_rays": n_valid,
        "invalid_truth": int((~truth.valid).sum()), "nonfinite": nonfinite,
        "uv_error_texels": {**summary(error), "p95_upper": rays.quantile_upper_bound(error)},
        "depth_error": summary(depth_error),
        "wrong_hit_rate": float(wrong.sum() / denominator),
        "tunnelling_rate": float(tunnelled.sum() / denominator),
        "silhouette": silhouette_confusion(uv_result, truth.uv, valid),
    }
    if fetches is not None:
        out["fetches"] = fetch_cost(fetches, image_shape)
    return out


def shadow_metrics(factor: np.ndarray, hard_truth: np.ndarray,
                   soft_truth: np.ndarray | None = None) -> dict:
    """Shadow factor (n,) in [0, 1] of a method against exact visibility at the exact hit:
    mean and max |factor − hard| (point light), the rate of pixels on the wrong side of ½
    (lit/shadowed flipped), and with soft_truth (disc light) mean |factor − soft|."""
    factor = np.asarray(factor, dtype=np.float64)
    finite = np.isfinite(factor)
    f = np.where(finite, factor, 0.0)
    diff = np.abs(f - hard_truth)
    out = {"nonfinite": int((~finite).sum()),
           "hard_mean_abs_error": float(diff.mean()) if diff.size else 0.0,
           "hard_max_abs_error": float(diff.max()) if diff.size else 0.0,
           "flipped_rate": float(((f >= 0.5) != (hard_truth >= 0.5)).mean()) if diff.size
           else 0.0}
    if soft_truth is not None:
        out["soft_mean_abs_error"] = float(np.abs(f - soft_truth).mean()) if diff.size else 0.0
    return out
