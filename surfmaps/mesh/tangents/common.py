"""Small pieces the tangent modes share: float32 constants, row helpers, the weld, the fallback."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

#: MikkTSpace's NotZero(): |x| > FLT_MIN.
FLT_MIN = float(np.finfo(np.float32).tiny)


def unit_rows(vectors: np.ndarray, floor: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Rows divided by their length where the length exceeds ``floor``; zero rows stay zero.

    Returns (unit, length). Works on any (..., 3) float array.
    """
    length = np.sqrt(np.einsum("...i,...i->...", vectors, vectors))
    ok = length > floor
    scale = np.divide(1.0, length, out=np.zeros_like(length), where=ok)
    return vectors * scale[..., None], length


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i->...", a, b)


def orthonormal_tangent(normals: np.ndarray) -> np.ndarray:
    """A unit tangent ⟂ each unit normal, continuous except across the z = 0 plane's sign flip.

    normals (..., 3) unit. Returns (..., 3) of the same dtype: the first vector of the branchless
    orthonormal basis of Duff et al. 2017 ("Building an orthonormal basis, revisited", JCGT 6(1)):
    ``s = sign(n.z)``, ``a = −1/(s + n.z)``, ``t = (1 + s·n.x²·a, s·n.x·n.y·a, −s·n.x)``. It is +X
    for n = +Z. This is the fallback for vertices with no valid triangle.
    """
    n = np.asarray(normals)
    x, y, z = n[..., 0], n[..., 1], n[..., 2]
    s = np.where(z >= 0, 1.0, -1.0)
    a = -1.0 / (s + z)
    t = np.stack([1.0 + s * x * x * a, s * x * y * a, -s * x], -1)
    return (t / np.linalg.norm(t, axis=-1, keepdims=True)).astype(n.dtype, copy=False)


def weld_ids(*attributes: np.ndarray) -> tuple[np.ndarray, int]:
    """Vertex ids that are equal exactly where every attribute row is bit-equal (−0 = +0).

    attributes: arrays (V, k) float32 (positions, normals, uvs...). Returns (ids (V,) int64 in
    [0, n), n), groups numbered in order of their first vertex; ids is None when every vertex is
    distinct (the common case: ids would be arange(V)). This is MikkTSpace's weld (it
    compares position, normal and texture coordinate with ==). Linear in V apart from one argsort
    of 64-bit hashes; equal hashes are confirmed by comparing the rows.
    """
    arrays = [np.asarray(a, dtype=np.float32).reshape(len(a), -1) for a in attributes]
    widths = np.cumsum([0] + [a.shape[1] for a in arrays])
    columns = np.empty((len(arrays[0]), widths[-1] + widths[-1] % 2), np.float32)  # even: 64-bit words
    columns[:, widths[-1]:] = 0
    for a, start, end in zip(arrays, widths[:-1], widths[1:]):
        np.add(a, np.float32(0.0), out=columns[:, start:end])  # −0 + 0 = +0
    bits = columns.view(np.uint32)
    ids, count, _ = _row_ids(bits)
    if count == len(bits):
        return None, count
    return ids, count


def _row_ids(bits: np.ndarray) -> tuple[np.ndarray, int, np.ndarray]:
    """Group equal rows of a (N, k) uint32 array without sorting the rows themselves.

    Returns (ids (N,) int64, n, first (n,) int64): rows i and j are equal iff ids[i] == ids[j];
    ids are numbered by first occurrence, and first[g] is the first row of group g.
    Linear: rows are hashed to 64 bits and bucketed (8 buckets per row); only rows sharing a
    bucket are sorted by hash and compared bit for bit.
    """
    count = len(bits)
    if count == 0:
        return np.zeros(0, np.int64), 0, np.zeros(0, np.int64)
    if bits.shape[1] % 2:
        bits = np.hstack([bits, np.zeros((count, 1), np.uint32)])
    wide = np.ascontiguousarray(bits).view(np.uint64)  # two 32-bit columns per 64-bit word
    digest = np.zeros(count, np.uint64)
    with np.errstate(over="ignore"):
        for k in range(wide.shape[1]):  # a handful of columns, not rows
            digest = (digest ^ wide[:, k]) * np.uint64(0x9E3779B97F4A7C15)
            digest ^= digest >> np.uint64(29)
        digest *= np.uint64(0xBF58476D1CE4E5B9)
    every = np.arange(count, dtype=np.int64)
    shift = 64 - max(1, int(np.ceil(np.log2(8 * count))))
    bucket = (digest >> np.uint64(shift)).astype(np.intp)
    # Rows sharing a bucket: the last row written to a slot wins it; the others, and the rows
    # that won a slot someone else also wanted, are crowded (cheaper than a bincount of slots).
    slot = np.empty(1 << (64 - shift), np.int32 if count < 2**31 else np.int64)
    slot[bucket] = every
    crowded = slot[bucket] != every
    if crowded.any():
        wanted = np.zeros(len(slot), bool)
        wanted[bucket[crowded]] = True
        crowded |= wanted[bucket]
    candidates = np.flatnonzero(crowded)
    representative = every
    if len(candidates):
        order = candidates[np.argsort(digest[candidates], kind="stable")]
        same = digest[order][1:] == digest[order][:-1]
        pairs = np.flatnonzero(same)
        if len(pairs):
            same[pairs] = np.all(bits[order[pairs + 1]] == bits[order[pairs]], axis=1)
        if same.any():
            starts = np.concatenate([[True], ~same])
            run_start = order[starts][np.cumsum(starts) - 1]  # the first (smallest) index of its run
            representative = every.copy()
            representative[order] = run_start
    if representative is every:
        return every, count, every
    is_first = representative == every
    ids = (np.cumsum(is_first) - 1)[representative]
    return ids, int(is_first.sum()), np.flatnonzero(is_first)



#: Threads the tangent kernels use: numpy releases the GIL in its loops, two cores pay.
THREADS = max(1, min(2, os.cpu_count() or 1))


def map_on_threads(function, items) -> None:
    """Call ``function`` on every item, on up to THREADS threads when there are several."""
    items = list(items)
    workers = min(len(items), THREADS)
    if workers <= 1:
        for item in items:
            function(item)
        return
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for _ in pool.map(function, items):
            pass
