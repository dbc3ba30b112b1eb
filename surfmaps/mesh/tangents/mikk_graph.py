"""MikkTSpace's connectivity, vectorised: BuildNeighborsFast (half-edge pairs) and the groups of
Build4RuleGroups (corners of a welded vertex connected through neighbours of equal orientation).

The rules are those of ``surfmaps.mesh.tangents.mikk`` (its module docstring, rules 4 and 5, and
docs/tangents.md); this module holds the graph part, which needs no tangent arithmetic. Inputs
are welded triangles wg (G,3) int (vertex ids in [0, count)); corners and half-edges are flat
indices 3·g + e (corner e, edge e from corner e to e+1).
"""

from __future__ import annotations

import numpy as np

from surfmaps.mesh.tangents.common import map_on_threads

#: Triangles per chunk of the edge keys (three int64 keys each: ~1.5 MB per chunk).
EDGE_CHUNK = 65536


def _edge_keys(wg, count):
    """Half-edge keys low·count + high of the welded edge (corner e → e+1 of every triangle) and
    their direction (low first), (3G,) int64 and bool, g-major; chunked, on two threads."""
    g = len(wg)
    key = np.empty((g, 3), np.int64)
    forward = np.empty((g, 3), bool)

    def chunk(start):
        rows = slice(start, min(start + EDGE_CHUNK, g))
        start_ = wg[rows].astype(np.int64, copy=False)
        end = np.take(start_, [1, 2, 0], axis=1)
        np.less(start_, end, out=forward[rows])
        np.multiply(np.minimum(start_, end), count, out=key[rows])
        key[rows] += np.maximum(start_, end)

    map_on_threads(chunk, range(0, g, EDGE_CHUNK))
    return key.ravel(), forward.ravel()


def _neighbours(wg, count):
    """BuildNeighborsFast on welded triangles wg (G,3): matched half-edge pairs (a, b), flat
    indices 3·g + e of edge e (corner e → e+1).

    Half-edges of one welded edge pair the k-th of one direction with the k-th of the other in
    triangle order (what the C code's greedy scan over its sorted edge list does). One sort of
    the edge keys; runs of two (a manifold edge) pair directly, longer runs by rank.
    """
    n = 3 * len(wg)
    key, forward = _edge_keys(wg, count)
    # Stable: triangle order within an edge. Timsort is fast here: a mesh's edge keys come in
    # long ascending runs (5× faster than quicksort on the benchmark sphere).
    order = np.argsort(key, kind="stable")
    sk = key[order]
    same = sk[1:] != sk[:-1]  # True where a new run starts at i + 1
    np.logical_not(same, out=same)  # sk[i] == sk[i + 1]
    two = same.copy()  # runs of exactly two start at i: equal to the next, not to the neighbours
    two[1:] &= ~same[:-1]
    two[:-1] &= ~same[1:]
    pairs = np.flatnonzero(two)
    first, second = order[pairs], order[pairs + 1]
    keep = forward[first] != forward[second]
    if not keep.all():
        first, second = first[keep], second[keep]
    half_a, half_b = [first], [second]
    if n > 2 and (same[:-1] & same[1:]).any():
        # Non-manifold edges (runs of three or more): the k-th forward half-edge with the k-th
        # backward one.
        new_run = np.empty(n, bool)
        new_run[:1] = True
        np.logical_not(same, out=new_run[1:])
        run_start = np.flatnonzero(new_run)
        run_length = np.empty_like(run_start)
        run_length[:-1] = run_start[1:] - run_start[:-1]
        run_length[-1:] = n - run_start[-1:]
        sf = forward[order]
        long_runs = run_start[run_length > 2]
        lengths = run_length[run_length > 2]
        members = np.repeat(long_runs, lengths) + (np.arange(lengths.sum())
                                                   - np.repeat(np.cumsum(lengths) - lengths, lengths))
        run = np.repeat(np.arange(len(long_runs)), lengths)
        f = sf[members]
        seen_f = np.cumsum(f) - f
        seen_b = np.cumsum(~f) - ~f
        base = np.repeat(np.cumsum(lengths) - lengths, lengths)
        rank = np.where(f, seen_f - seen_f[base], seen_b - seen_b[base])
        pair_key = (run * (n + 1) + rank) * 2 + f
        pair_order = np.argsort(pair_key, kind="stable")
        pk = pair_key[pair_order]
        matched = np.flatnonzero((pk[1:] >> 1) == (pk[:-1] >> 1))
        half_a.append(order[members[pair_order[matched]]])
        half_b.append(order[members[pair_order[matched + 1]]])
    return np.concatenate(half_a), np.concatenate(half_b)


def _replay_groups(wg, orient, gwa, half_a, half_b, vertices):
    """Build4RuleGroups' scan, replayed on the corners at ``vertices`` (welded ids touched by GWA
    triangles): returns (labels (G,3) int64, -1 elsewhere or where no group reached, orient)."""
    g = len(wg)
    neighbour = np.full(3 * g, -1, np.int64)
    neighbour[half_a] = half_b // 3
    neighbour[half_b] = half_a // 3
    neighbour = neighbour.reshape(g, 3)
    at = np.isin(wg, vertices)
    labels = np.full((g, 3), -1, np.int64)
    orient = orient.copy()
    touched = np.zeros(g, bool)
    wl, nl = wg.tolist(), neighbour.tolist()
    starts = np.flatnonzero((at & ~gwa[:, None]).ravel())
    next_label = 0
    for flat in starts.tolist():
        f, i = divmod(flat, 3)
        if labels[f, i] >= 0:
            continue
        label, vertex, side = next_label, wl[f][i], bool(orient[f])
        next_label += 1
        labels[f, i] = label
        touched[f] = True
        stack = [nl[f][i], nl[f][(i + 2) % 3]]
        while stack:
            t = stack.pop()
            if t < 0:
                continue
            j = wl[t].index(vertex)
            if labels[t, j] >= 0:
                continue
            if gwa[t] and not touched[t]:
                orient[t] = side
            if bool(orient[t]) != side:
                continue
            labels[t, j] = label
            touched[t] = True
            stack.extend((nl[t][j], nl[t][(j + 2) % 3]))
    return labels, orient




def _components(wg, orient, half_a, half_b, count):
    """Groups as connected components of corners over neighbour links of equal orientation.

    Corner (f, i) links to the neighbour across its outgoing edge i ("next") and across its
    incoming edge i−1; each corner has at most one of each, so the corners of one (vertex,
    orientation) class form paths and cycles. Pointer doubling (``next`` applied 2^r times,
    with the running minimum) names each path by its last corner and each cycle by its
    smallest corner, in ⌈log2(largest class)⌉ rounds, each over the corners whose vertex has
    more than 2^r corners (a bound on their class). wg (G,3) welded ids in [0, count).
    Returns ids (G·3,) in [0, 3G) per flat corner 3·f + i.
    """
    g = len(wg)
    n = 3 * g
    index = np.int32 if n < 2**31 else np.int64
    every = np.arange(n, dtype=index)
    succ = every + 1  # corner e → e+1 of its triangle
    succ[2::3] -= 3
    a, b = half_a, half_b
    if orient.any() and not orient.all():
        same = orient[half_a // 3] == orient[half_b // 3]
        a, b = half_a[same], half_b[same]
    # Half-edge a (edge e of A) meets b (edge e' of B): A's corner e continues at B's e'+1, B's
    # corner e' at A's e+1.
    nxt = every.copy()
    nxt[a] = succ[b]
    nxt[b] = succ[a]
    del succ
    flat_w = wg.ravel()
    valence = np.bincount(flat_w, minlength=count)  # corners per vertex ≥ corners per class
    largest = int(valence.max()) if n else 0
    jump, low = nxt, every
    reach, active = 1, None
    if largest > 1 and valence[valence > 1].sum() > n // 4:
        low, jump = np.minimum(every, nxt), nxt[nxt]  # the first round: every[nxt] is nxt
        reach = 2
    while reach < largest:
        if active is None and valence[valence > reach].sum() > n // 4:
            low, jump = _double(low, jump)  # whole arrays while most classes are open
        else:
            if active is None:
                active = np.flatnonzero((valence > reach)[flat_w]).astype(index)
                size = valence[flat_w[active]]
                jump, low = jump.copy(), low.copy()
            j = jump[active]
            low[active] = np.minimum(low[active], low[j])
            jump[active] = jump[j]
            open_ = size > 2 * reach
            active, size = active[open_], size[open_]
        reach *= 2
    return np.where(nxt[jump] == jump, jump, low)


def _double(low, jump):
    """One pointer-doubling round, min(low, low[jump]) and jump[jump], in halves on two threads
    (one, for halves of up to EDGE_CHUNK corners)."""
    new_low, new_jump = np.empty_like(low), np.empty_like(jump)
    half = (len(jump) + 1) // 2

    def part(rows):
        j = jump[rows]
        np.take(jump, j, out=new_jump[rows])
        np.minimum(low[rows], np.take(low, j), out=new_low[rows])

    map_on_threads(part, (slice(0, half), slice(half, None)) if half > EDGE_CHUNK else (slice(None),))
    return new_low, new_jump
