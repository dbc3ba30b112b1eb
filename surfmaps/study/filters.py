"""Normal-map filters: angular error against the analytic normal, next to throughput.

Field: the periodic sinusoid h = ½ + ½·sin(2πx/P)·sin(2πy/P) on an N × N map (x, y in
texels, tiling when P divides N), whose exact normal is normalize(−s·W·∂h/∂col,
s·H·∂h/∂row, 1) (docs/conventions.md, row 0 = top, v up). Each filter of surfmaps.maps.normals runs
through ``normals.from_height``; the error is the angle between its normal and the exact one
in degrees (mean, p95, max over the texels) and the cost its throughput in megapixels per
second (best of ``repeats`` runs, after one warm-up). Short periods show the filters'
truncation error (central differences lose amplitude as sin(ω)/ω; wider kernels smooth more).
"""

from __future__ import annotations

import time

import numpy as np

from surfmaps.maps import normals
from surfmaps.select.metrics import summary

#: Periods (texels) of the sinusoids measured.
PERIODS = (64.0, 16.0, 8.0, 4.0)


def sine_field(size: int, period: float) -> tuple[np.ndarray, np.ndarray]:
    """(height (N, N) float32, exact slopes (N, N, 2) float64 per texel: ∂h/∂col, ∂h/∂row)
    of the module's sinusoid with period ``period`` texels; see ``exact_normal``."""
    row, col = np.mgrid[0:size, 0:size].astype(np.float64)
    w = 2 * np.pi / period
    height = 0.5 + 0.5 * np.sin(w * col) * np.sin(w * row)
    dh_dcol = 0.5 * w * np.cos(w * col) * np.sin(w * row)
    dh_drow = 0.5 * w * np.sin(w * col) * np.cos(w * row)
    return height.astype(np.float32), np.stack([dh_dcol, dh_drow], axis=-1)


def exact_normal(slopes: np.ndarray, scale: float) -> np.ndarray:
    """normalize(−s·W·∂h/∂col, s·H·∂h/∂row, 1) for (N, N, 2) slopes per texel; (N, N, 3)."""
    size = slopes.shape[0]
    n = np.stack([-scale * size * slopes[..., 0], scale * size * slopes[..., 1],
                  np.ones(slopes.shape[:2])], axis=-1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def measure(size: int = 512, scale: float = 0.05, periods=PERIODS, filters=None,
            repeats: int = 3) -> list[dict]:
    """Rows {filter, period_texels, size, scale, angle_deg {mean, p95, max}, mp_per_s}."""
    filters = tuple(filters or normals.FILTERS)
    rows = []
    for period in periods:
        height, slopes = sine_field(size, period)
        truth = exact_normal(slopes, scale)
        for name in filters:
            options = normals.NormalOptions(scale=scale, filter=name, edges="wrap")
            normals.from_height(height, options)  # warm-up
            best = np.inf
            for _ in range(repeats):
                start = time.perf_counter()
                normal = normals.from_height(height, options)
                best = min(best, time.perf_counter() - start)
            cosine = np.clip(np.einsum("ijk,ijk->ij", normal.astype(np.float64), truth), -1, 1)
            angle = np.degrees(np.arccos(cosine)).ravel()
            rows.append({"filter": name, "period_texels": float(period), "size": size,
                         "scale": scale, "angle_deg": summary(angle),
                         "mp_per_s": size * size / best / 1e6})
    return rows
