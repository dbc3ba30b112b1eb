"""Where the measured rays enter, and how far their p95 can be trusted (issue 14, item 4).

Entry points: one uniformly jittered point per stratum of a rows × cols grid over the unit
square (stratified sampling, Owen 2013 "Monte Carlo theory, methods and examples" ch. 10.3).
A regular grid puts every ray at the same sub-texel offset when the grid and the map share a
period (a 64² grid on a 64² map: every ray starts at one spot of its texel), so its p95 is
that spot's, not the map's; a jittered point per stratum is uniform over its stratum, so the
empirical distribution of errors estimates the one over uniform random entry points (without
bias, and with variance no larger than that of as many independent uniform rays), while the
points still form a rows × cols image, row-major from the top, for the 8×4 pixel-group cost
proxy (surfmaps.select.metrics.fetch_cost). The seed says which points: the same seed gives
the same points, byte for byte.

Upper confidence bound on a quantile (distribution-free, from order statistics: David &
Nagaraja 2003 "Order statistics" 7.1; Hahn & Meeker 1991 "Statistical intervals" 5.3): with
n samples X(1) ≤ … ≤ X(n) and the true q-quantile ξ_q, the count of samples below ξ_q is
Binomial(n, q), so X(k) ≥ ξ_q unless that count reaches k; taking the smallest k with
P(Binomial(n, q) < k) ≥ 1 − α makes P(X(k) ≥ ξ_q) ≥ 1 − α for any continuous distribution.
Stratified points are independent but not identically distributed: the count S below ξ_q
is a sum of independent Bernoullis whose probabilities average q (the strata have equal
area), and for such a sum P(S ≤ c) ≥ P(Binomial(n, q) ≤ c) whenever c ≥ n·q (Hoeffding 1956,
"On the distribution of the number of successes in independent trials", Theorem 4). The
bound's c = k − 1 is at least n·q for every n a bound exists for, so it holds for stratified
rays too, and is conservative there (test_rays.py checks the coverage for both). Ties (many
rays with exactly the same error) only make X(k) ≥ ξ_q more likely.
"""

from __future__ import annotations

import numpy as np
from scipy.stats import binom

#: The quantile ``method = "auto"`` budgets, and the risk that its bound is below it.
QUANTILE = 0.95
ALPHA = 0.05


def stratified(rows: int, cols: int, seed: int) -> np.ndarray:
    """(rows·cols, 2) float64 entry uvs in [0, 1)², one per cell of a rows × cols grid (cell
    (r, c) covers u ∈ [c/cols, (c+1)/cols), v ∈ [1 − (r+1)/rows, 1 − r/rows)), uniformly
    jittered inside its cell by ``numpy.random.default_rng(seed)``; row-major, row 0 = top
    (v near 1), like an image. Raises ValueError for rows or cols < 1."""
    rows, cols = int(rows), int(cols)
    if rows < 1 or cols < 1:
        raise ValueError(f"a ray grid needs rows, cols ≥ 1, got {rows} × {cols}")
    jitter = np.random.default_rng(int(seed)).random((rows * cols, 2))
    r, c = np.divmod(np.arange(rows * cols), cols)
    u = (c + jitter[:, 0]) / cols
    v = 1.0 - (r + jitter[:, 1]) / rows
    # 1 − (r + j)/rows lies in (0, 1]; v = 1 only for r = 0, j = 0: fold it onto 0 (same texel
    # row on the tiling map) so that every point is in [0, 1)².
    v = np.where(v >= 1.0, 0.0, v)
    return np.stack([u, v], axis=1)


def azimuths(count: int, centre_deg: float, span_deg: float, seed: int) -> np.ndarray:
    """(count,) float64 azimuths (degrees), each uniform in [centre − span/2, centre + span/2),
    independently, from a generator seeded by (``seed``, the centre): one azimuth per ray of a
    view of several azimuths (span 360: every azimuth, ``method = "auto"``,
    surfmaps.select.budget). Independent, so that with the stratified entry points each ray is
    uniform over its stratum and the span, independently of the others: the order-statistic
    bound (module doc) then bounds the quantile over uniform entries and azimuths. span 0
    gives the centre for every ray."""
    if not span_deg:
        return np.full(int(count), float(centre_deg))
    key = int(round(float(centre_deg) * 1e6)) % (1 << 63)
    jitter = np.random.default_rng(np.random.SeedSequence([int(seed), 2, key])).random(int(count))
    return float(centre_deg) + float(span_deg) * (jitter - 0.5)


def order_statistic(n: int, quantile: float = QUANTILE, alpha: float = ALPHA) -> int | None:
    """The 1-based rank k of the order statistic that bounds the ``quantile`` of n samples
    from above with confidence 1 − alpha (module doc): the smallest k ≤ n with
    P(Binomial(n, quantile) < k) = binom.cdf(k − 1) ≥ 1 − alpha. None when no k ≤ n does
    (too few samples: n < log(alpha)/log(quantile), 59 for the p95 at 95 %)."""
    n = int(n)
    if n < 1:
        return None
    if not (0.0 < quantile < 1.0 and 0.0 < alpha < 1.0):
        raise ValueError(f"quantile and alpha must be in (0, 1), got {quantile}, {alpha}")
    cdf = binom.cdf(np.arange(n), n, quantile)  # cdf[k − 1] = P(B ≤ k − 1) = P(B < k)
    hits = np.flatnonzero(cdf >= 1.0 - alpha)
    return int(hits[0]) + 1 if hits.size else None


def quantile_upper_bound(values: np.ndarray, quantile: float = QUANTILE,
                         alpha: float = ALPHA) -> float | None:
    """Distribution-free upper confidence bound (level 1 − alpha) on the ``quantile`` of the
    distribution ``values`` (1-D, finite) were drawn from: its ``order_statistic`` (module
    doc). None when there are too few values for any bound (``order_statistic`` is None); a
    caller that must decide treats that as not meeting a budget."""
    values = np.asarray(values, dtype=np.float64).ravel()
    k = order_statistic(values.size, quantile, alpha)
    if k is None:
        return None
    return float(np.partition(values, k - 1)[k - 1])


def quantile_upper_bounds(samples: np.ndarray, quantile: float = QUANTILE,
                          alpha: float = ALPHA) -> np.ndarray:
    """``quantile_upper_bound`` of every row of (m, n) ``samples`` at once, (m,) float64
    (for coverage checks). Raises ValueError when n is too small for a bound."""
    samples = np.asarray(samples, dtype=np.float64)
    k = order_statistic(samples.shape[1], quantile, alpha)
    if k is None:
        raise ValueError(f"{samples.shape[1]} samples are too few to bound the {quantile:g} "
                         f"quantile at {1 - alpha:g} confidence")
    return np.partition(samples, k - 1, axis=1)[:, k - 1]


def derived_seed(seed: int, purpose: int) -> int:
    """A seed for a second, independent set of rays (``purpose`` ≥ 1: e.g. 1 = the auto
    confirmation pass) from ``seed``, through numpy's SeedSequence so that the streams do
    not overlap; a plain int (JSON-ready, recorded next to the first)."""
    sequence = np.random.SeedSequence([int(seed), int(purpose)])
    return int(sequence.generate_state(1, dtype=np.uint32)[0])
