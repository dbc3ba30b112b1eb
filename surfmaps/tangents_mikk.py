"""MikkTSpace, corner for corner: Mikkelsen's reference mikktspace.c (genTangSpaceDefault), vectorised.

This reproduces the reference algorithm's rules, including its degenerate-triangle rules
(docs/tangents.md explains each with the C function it comes from):

1. Weld: corners with bit-equal position, normal and UV (``==``, so −0 = +0) are one vertex.
2. MARK_DEGENERATE: a triangle with two bit-equal corner positions. Such triangles are set aside
   (DegenPrologue); the others keep their order.
3. InitTriInfo, float32 like the C: ``A = t21x·t31y − t21y·t31x`` (twice the signed UV area),
   ``vOs = t31y·d1 − t21y·d2``, ``vOt = −t31x·d1 + t21x·d2``, ORIENT_PRESERVING = ``A > 0``;
   when ``|A| > FLT_MIN`` vOs and vOt are normalised (signed by the orientation) and
   ``fMagS = |vOs|/|A|``, ``fMagT = |vOt|/|A|``; the triangle is GROUP_WITH_ANY ("GWA") unless
   ``|A|``, fMagS and fMagT are all above FLT_MIN.
4. BuildNeighborsFast: half-edges pair with opposite half-edges of the same welded edge, the
   k-th of one direction with the k-th of the other in triangle order (what its greedy scan
   does).
5. Build4RuleGroups: at each welded vertex, corners connected through neighbour links with the
   same orientation form a group; groups start only at non-GWA corners, in corner order; a GWA
   triangle takes the orientation of the first group that reaches it (the C code's one order
   dependency, reproduced by replaying its scan on the few vertices that have GWA triangles).
6. EvalTspace: a group's tangent is the normalised sum, over its non-GWA triangles, of the
   triangle's vOs projected into the vertex normal's plane and normalised, weighted by the
   corner angle between the two edges projected into the same plane (acos of the clamped dot;
   here an atan2 of the same angle). The default 180° threshold (cos = −1) still puts two
   triangles with exactly opposite projected vOs or vOt in different sub-groups (GenerateTSpaces):
   resolved on the few groups where a bound on the sum allows it.
7. Corners with no group keep MikkTSpace's initial tangent space (+X, w = −1); DegenEpilogue:
   each corner of a MARK_DEGENERATE triangle copies the tangent space of the first corner of a
   good triangle with the same welded vertex.

Quads (four-vertex faces, with the QUAD_ONE_DEGEN_TRI rule) do not occur: input is triangles.
Not reproduced: BuildNeighborsFast leaves the last run of its sorted edge list unsorted, so edges
there may stay unpaired in MikkTSpace; we pair them (docs/tangents.md, "Where we still differ").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from surfmaps.tangents_common import FLT_MIN as _FLT_MIN, map_on_threads, weld_ids

#: MikkTSpace's NotZero(): |x| > FLT_MIN (float32).
FLT_MIN = np.float32(_FLT_MIN)


@dataclass
class MikkCorners:
    """Raw MikkTSpace output per corner.

    tangents (F,3,4) float32 exactly as MikkTSpace writes them: xyz (zero vectors and the
    initial +X included) and w = ±1 (+1 where ORIENT_PRESERVING); framed (F,3) bool: False where MikkTSpace had no tangent from
    any triangle (the initial +X, or a zero sum); suspect (F,3) bool: corners whose group has a
    vOs within 1e-3 of the normal (its projected direction is rounding noise in MikkTSpace too,
    so the result may leave the tangent plane); degenerate (F,) bool (MARK_DEGENERATE);
    group_with_any (F,) bool (non-degenerate triangles without a usable UV Jacobian);
    orient (F,) bool (ORIENT_PRESERVING after the GWA rule); welded_count int.
    """

    tangents: np.ndarray
    framed: np.ndarray
    suspect: np.ndarray
    degenerate: np.ndarray
    group_with_any: np.ndarray
    orient: np.ndarray
    welded_count: int


def _length(x, y, z):
    return np.sqrt(x * x + y * y + z * z)


def _normalize_safe(x, y, z):
    """``if VNotZero(v) v = Normalize(v)`` on component arrays: v·(1/|v|) in float32."""
    ok = (np.abs(x) > FLT_MIN) | (np.abs(y) > FLT_MIN) | (np.abs(z) > FLT_MIN)
    length = _length(x, y, z)
    length[~ok] = 1
    scale = np.float32(1) / length
    return x * scale, y * scale, z * scale


def _project(x, y, z, nx, ny, nz):
    """``v − (n·v)·n`` with vdot's order of operations (float32 component arrays)."""
    d = nx * x + ny * y + nz * z
    return x - d * nx, y - d * ny, z - d * nz


def _tri_info(px, py, pz, tu, tv):
    """InitTriInfo: corner arrays (3, G) float32 → (vOs x, y, z (G,), vOt(rows) → (k,3), orient
    (G,), gwa (G,))."""
    d1 = (px[1] - px[0], py[1] - py[0], pz[1] - pz[0])
    d2 = (px[2] - px[0], py[2] - py[0], pz[2] - pz[0])
    t21x, t21y = tu[1] - tu[0], tv[1] - tv[0]
    t31x, t31y = tu[2] - tu[0], tv[2] - tv[0]
    area = t21x * t31y - t21y * t31x
    vos = [t31y * a - t21y * b for a, b in zip(d1, d2)]
    vot = [(-t31x) * a + t21x * b for a, b in zip(d1, d2)]
    orient = area > 0
    has_area = np.abs(area) > FLT_MIN
    len_os = _length(*vos)
    len_ot = _length(*vot)
    sign = np.where(orient, np.float32(1), np.float32(-1))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        use = has_area & (len_os > FLT_MIN)
        scale = np.where(use, sign / np.where(use, len_os, np.float32(1)), np.float32(0))
        safe_area = np.where(has_area, np.abs(area), np.float32(1))
        good = has_area & (len_os / safe_area > FLT_MIN) & (len_ot / safe_area > FLT_MIN)
        use_t = has_area & (len_ot > FLT_MIN)
        scale_t = np.where(use_t, sign / np.where(use_t, len_ot, np.float32(1)), np.float32(0))

    def ot_(rows):
        """vOt of the triangles ``rows`` (k,3), normalised and signed: needed for sub-groups only."""
        return np.stack([vot[c][rows] * scale_t[rows] for c in range(3)], -1)

    return (vos[0] * scale, vos[1] * scale, vos[2] * scale), ot_, orient, ~good


def _neighbours(wg, count):
    """BuildNeighborsFast on welded triangles wg (G,3): matched half-edge pairs (a, b), flat
    indices 3·g + e of edge e (corner e → e+1).

    Half-edges of one welded edge pair the k-th of one direction with the k-th of the other in
    triangle order (what the C code's greedy scan over its sorted edge list does). One sort of
    the edge keys; runs of two (a manifold edge) pair directly, longer runs by rank.
    """
    g = len(wg)
    n = 3 * g
    start, end = wg, wg[:, [1, 2, 0]]
    low, high = np.minimum(start, end).ravel(), np.maximum(start, end).ravel()
    forward = (start < end).ravel()
    key = low * count + high
    # Stable: triangle order within an edge. Timsort is fast here: a mesh's edge keys come in
    # long ascending runs (5× faster than quicksort on the benchmark sphere).
    order = np.argsort(key, kind="stable")
    sk, sf = key[order], forward[order]
    new_run = np.empty(n, bool)
    new_run[:1] = True
    new_run[1:] = sk[1:] != sk[:-1]
    run_start = np.flatnonzero(new_run)
    run_length = np.empty_like(run_start)
    run_length[:-1] = run_start[1:] - run_start[:-1]
    run_length[-1:] = n - run_start[-1:]
    pairs = run_start[run_length == 2]
    pairs = pairs[sf[pairs] != sf[pairs + 1]]
    half_a, half_b = [order[pairs]], [order[pairs + 1]]
    long_runs = run_start[run_length > 2]
    if len(long_runs):
        # Non-manifold edges: the k-th forward half-edge with the k-th backward one.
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




def _components(wg, orient, half_a, half_b):
    """Groups as connected components of corners over neighbour links of equal orientation.

    Corner (f, i) links to the neighbour across its outgoing edge i ("next") and across its
    incoming edge i−1; each corner has at most one of each, so the corners of one (vertex,
    orientation) class form paths and cycles. Pointer doubling (``next`` applied 2^r times,
    with the running minimum) names each path by its last corner and each cycle by its
    smallest corner, in ⌈log2(largest class)⌉ rounds, each over the classes still larger than
    2^r. Returns ids (G·3,) int64 in [0, 3G) per flat corner 3·f + i.
    """
    g = len(wg)
    n = 3 * g
    index = np.int32 if n < 2**31 else np.int64
    every = np.arange(n, dtype=index)
    succ = every.reshape(g, 3)[:, [1, 2, 0]].ravel()  # corner e → corner e+1 of its triangle
    orient_c = np.repeat(orient, 3)
    same = orient_c[half_a] == orient_c[half_b]
    a, b = half_a[same], half_b[same]
    # Half-edge a (edge e of A) meets b (edge e' of B): A's corner e continues at B's e'+1, B's
    # corner e' at A's e+1.
    nxt = every.copy()
    nxt[a] = succ[b]
    nxt[b] = succ[a]
    jump, low = nxt, every
    key = (wg.astype(np.int64) * 2 + orient[:, None]).ravel()
    size = np.bincount(key)[key]
    reach, active = 1, None
    largest = int(size.max()) if n else 0
    while reach < largest:
        if active is None and np.count_nonzero(size > reach) > n // 4:
            low = np.minimum(low, low[jump])      # whole arrays while most classes are open
            jump = jump[jump]
        else:
            if active is None:
                active = np.flatnonzero(size > reach).astype(index)
                jump, low = jump.copy(), low.copy()
            j = jump[active]
            low[active] = np.minimum(low[active], low[j])
            jump[active] = jump[j]
            active = active[size[active] > 2 * reach]
        reach *= 2
    return np.where(nxt[jump] == jump, jump, low)


#: A group whose weighted sum is shorter than this fraction of its angle sum has cancelled to
#: rounding noise (opposite tangents at one vertex); it is treated as having no tangent.
CANCELLED = 1e-4


def _antiparallel_candidates(sums, weights, labels, count):
    """Groups that may hold two corners whose projected vOs are opposite (MikkTSpace puts such
    corners in different sub-groups: fCosS > cos(180°) = −1 fails).

    For unit vectors u with weights α ≥ 0, a pair with u_a ≈ −u_b bounds the group's sum:
    |Σ α u| ≤ Σα − 2·min(α_a, α_b)(1 − ε). So a group is a candidate only if some corner c has
    |Σ α u| ≤ Σα − (2 − 1e-3)·α_c (+ rounding). Returns (candidate group ids, kept (n,) bool:
    the groups whose sum has not cancelled, see CANCELLED)."""
    alpha = np.bincount(labels, weights, minlength=count + 1)[:count]
    length = np.sqrt(sums[0] * sums[0] + sums[1] * sums[1] + sums[2] * sums[2])
    margin = np.empty(count + 1)
    margin[:count] = (1 + 1e-6) * alpha - length
    margin[count] = -np.inf  # the slot of corners in no group
    suspect = (2 - 1e-3) * weights <= margin[labels]
    suspect &= weights > 0
    split = np.unique(labels[suspect]) if suspect.any() else np.zeros(0, np.int64)
    return split, length > CANCELLED * alpha


def _sub_groups(groups, labels, terms, os_, ot_, gwa, corner_normals, out, framed):
    # os_: vOs components (x, y, z) per triangle; ot_(rows): vOt of those triangles.
    """GenerateTSpaces' sub-groups for the few candidate groups: corner f's tangent is the sum
    over the group's triangles t with ``GWA(f) or GWA(t) or t == f or (cosS > −1 and cosT > −1)``
    (the cosines of their vOs and vOt projected with the group's normal, float32). Writes the
    tangents (xyz) and framed flags of those corners into ``out`` (3G,4) and ``framed`` (3G,)."""
    order = np.argsort(labels, kind="stable")
    sorted_labels = labels[order]
    starts = np.searchsorted(sorted_labels, groups)
    ends = np.searchsorted(sorted_labels, groups, side="right")
    minus_one = np.float32(-1)
    for start, end in zip(starts.tolist(), ends.tolist()):
        members = order[start:end]
        if len(members) < 2:
            continue
        triangles = members // 3
        n = corner_normals[members[0]]
        units = []
        os_rows = np.stack([component[triangles] for component in os_], -1)
        for v in (os_rows, ot_(triangles)):
            projected = v - (v @ n)[:, None] * n
            units.append(np.stack(_normalize_safe(*projected.T), -1))
        cos_s, cos_t = units[0] @ units[0].T, units[1] @ units[1].T
        anything = gwa[triangles]
        compatible = (anything[:, None] | anything[None, :] | (triangles[:, None] == triangles[None, :])
                      | ((cos_s > minus_one) & (cos_t > minus_one)))
        if compatible.all():
            continue
        total = compatible.astype(np.float64) @ terms[:, members].T.astype(np.float64)
        total = total.astype(np.float32)
        out[members, 0], out[members, 1], out[members, 2] = _normalize_safe(*total.T)
        framed[members] = (np.abs(total) > FLT_MIN).any(axis=1)


def mikktspace(positions, normals, uvs, faces, weld_normals=None) -> MikkCorners:
    """MikkTSpace tangents per corner of an indexed triangle mesh.

    positions (V,3), normals (V,3) (used for the projections as given, as MikkTSpace does), uvs
    (V,2) float32 (w = +1 where the UV map keeps orientation in the given v direction), faces
    (F,3) int. ``weld_normals`` (V,3): the normals the weld compares (default ``normals``; the
    caller passes the input normals so that the weld is bit-for-bit MikkTSpace's). See the
    module docstring for the rules; MikkCorners for the result. Linear in the mesh apart from
    two sorts; Python loops run only over the corners at vertices of GROUP_WITH_ANY triangles
    and over the groups that may hold opposite tangents (sub-groups).
    """
    positions = np.asarray(positions, np.float32)
    normals = np.asarray(normals, np.float32)
    uvs = np.asarray(uvs, np.float32)
    faces = np.asarray(faces, np.int64)
    face_count = len(faces)
    welded, count = weld_ids(positions, normals if weld_normals is None else weld_normals, uvs)
    if welded is None:
        welded = np.arange(len(positions), dtype=np.int64)
    w_faces = welded[faces]

    corners = faces.T  # (3, F): corner k of every face, as contiguous rows
    px, py, pz = (np.ascontiguousarray(positions[:, c])[corners] for c in range(3))
    degenerate = np.zeros(face_count, bool)
    for a, b in ((0, 1), (0, 2), (1, 2)):
        degenerate |= (px[a] == px[b]) & (py[a] == py[b]) & (pz[a] == pz[b])
    all_good = not degenerate.any()
    good = np.flatnonzero(~degenerate)
    if not all_good:
        px, py, pz, corners = px[:, good], py[:, good], pz[:, good], corners[:, good]
    wg = w_faces if all_good else w_faces[good]
    tu, tv = (np.ascontiguousarray(uvs[:, c])[corners] for c in range(2))
    (osx, osy, osz), ot_, orient, gwa = _tri_info(px, py, pz, tu, tv)
    del tu, tv

    half_a, half_b = _neighbours(wg, count)
    if gwa.any():
        gwa_vertices = np.unique(wg[gwa])
        replayed, orient = _replay_groups(wg, orient, gwa, half_a, half_b, gwa_vertices)
        at_gwa = np.isin(wg, gwa_vertices)
    labels = _components(wg, orient, half_a, half_b).reshape(-1, 3).T  # (3, G)
    label_count = 3 * len(wg)
    if gwa.any():
        replayed = replayed.T
        at = at_gwa.T
        labels = np.where(at, np.where(replayed >= 0, replayed + label_count, -1), labels)
        label_count += int(replayed.max()) + 1 if (replayed >= 0).any() else 0

    # EvalTspace: per corner the triangle's vOs projected with the vertex normal n (MikkTSpace's
    # v − (n·v)n, a projection when |n| = 1) and normalised, times the corner angle between the
    # two edges projected the same way; summed per group, then normalised. The angle is
    # atan2(|n·(a×b)|/|n|, a·b − (n·a)(n·b)(2 − |n|²)) for the edges a, b: MikkTSpace's acos of
    # the normalised projected edges to O((|n|² − 1)²), without acos' loss near 0 and π.
    normal_columns = [np.ascontiguousarray(normals[:, c]) for c in range(3)]
    e01 = (px[1] - px[0], py[1] - py[0], pz[1] - pz[0])
    e02 = (px[2] - px[0], py[2] - py[0], pz[2] - pz[0])
    e12 = (px[2] - px[1], py[2] - py[1], pz[2] - pz[1])
    cx = e01[1] * e02[2] - e01[2] * e02[1]
    cy = e01[2] * e02[0] - e01[0] * e02[2]
    cz = e01[0] * e02[1] - e01[1] * e02[0]
    terms = np.empty((3, 3, len(wg)), np.float32)  # (component, corner, triangle)
    weights = np.empty((3, len(wg)), np.float32)
    noisy = np.empty((3, len(wg)), bool)
    edges = ((e02, 1, e01, 1), (e01, -1, e12, 1), (e12, -1, e02, -1))  # (to previous, to next)

    def corner_terms(k):
        a, sa, b, sb = edges[k]
        n = [column[corners[k]] for column in normal_columns]
        length2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
        q = np.float32(2) - length2
        na = (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) * np.float32(sa)
        nb = (n[0] * b[0] + n[1] * b[1] + n[2] * b[2]) * np.float32(sb)
        ab = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) * np.float32(sa * sb)
        with np.errstate(divide="ignore", invalid="ignore"):
            sine = np.abs(n[0] * cx + n[1] * cy + n[2] * cz) / np.sqrt(length2)
        angle = np.arctan2(sine, ab - na * nb * q)
        nt = n[0] * osx + n[1] * osy + n[2] * osz
        tx, ty, tz = osx - nt * n[0], osy - nt * n[1], osz - nt * n[2]
        length = np.sqrt(tx * tx + ty * ty + tz * tz)
        usable = ((np.abs(tx) > FLT_MIN) | (np.abs(ty) > FLT_MIN) | (np.abs(tz) > FLT_MIN)) & ~gwa
        scale = np.divide(angle, length, out=np.zeros_like(angle), where=usable)
        terms[0, k], terms[1, k], terms[2, k] = scale * tx, scale * ty, scale * tz
        weights[k] = np.where(usable, angle, np.float32(0))
        noisy[k] = usable & (length < np.float32(1e-3))  # vOs ∥ n: the direction is rounding

    map_on_threads(corner_terms, range(3))
    # A group's id is one of its corners (g-major flat index 3·f + i; replayed groups come after
    # 3G): its orientation is that corner's.
    g_count = len(wg)
    group_w = np.empty(label_count + 1, np.float32)
    group_w[:3 * g_count] = np.repeat(np.where(orient, np.float32(1), np.float32(-1)), 3)
    flat_labels = labels.T.ravel()  # g-major
    terms = terms.transpose(0, 2, 1).reshape(3, -1)
    grouped = flat_labels >= 0
    every = bool(grouped.all())
    if label_count > 3 * g_count:
        extra = np.flatnonzero(flat_labels >= 3 * g_count)
        group_w[flat_labels[extra]] = np.where(orient[extra // 3], np.float32(1), np.float32(-1))
    if not every:
        flat_labels = np.where(grouped, flat_labels, label_count)
    sums = [np.bincount(flat_labels, terms[c], minlength=label_count + 1)[:label_count]
            for c in range(3)]
    weights = weights.T.ravel()
    split, kept = _antiparallel_candidates(sums, weights, flat_labels, label_count)
    sums = [component.astype(np.float32) for component in sums]
    table = np.empty((label_count + 1, 4), np.float32)
    table[:label_count, 0], table[:label_count, 1], table[:label_count, 2] = _normalize_safe(*sums)
    table[:, 3] = group_w
    table[label_count] = (1, 0, 0, -1)  # MikkTSpace's initial tangent space, for corners in no group
    group_framed = np.zeros(label_count + 1, bool)
    group_framed[:label_count] = ((np.abs(sums[0]) > FLT_MIN) | (np.abs(sums[1]) > FLT_MIN)
                                  | (np.abs(sums[2]) > FLT_MIN)) & kept
    table[:label_count][~kept, :3] = 0  # cancelled: float32 noise in MikkTSpace too
    good_t = table[flat_labels].reshape(g_count, 3, 4)
    good_framed = group_framed[flat_labels].reshape(g_count, 3)
    noisy = noisy.T.ravel()
    good_noisy = np.zeros((g_count, 3), bool)
    if noisy.any():
        good_noisy = np.isin(flat_labels, flat_labels[noisy]).reshape(g_count, 3)
    if len(split):
        _sub_groups(split, flat_labels, terms, (osx, osy, osz), ot_, gwa, normals[corners.T.ravel()],
                    good_t.reshape(-1, 4), good_framed.ravel())
    if all_good:
        tangents, framed, suspect = good_t, good_framed, good_noisy
    else:
        tangents = np.empty((face_count, 3, 4), np.float32)
        framed = np.empty((face_count, 3), bool)
        suspect = np.zeros((face_count, 3), bool)
        tangents[good], framed[good], suspect[good] = good_t, good_framed, good_noisy
        # DegenEpilogue: the first good corner (in good-triangle order) of the same welded vertex.
        bad = np.flatnonzero(degenerate)
        first = np.full(count, -1, np.int64)
        flat_w = wg.ravel()
        first[flat_w[::-1]] = np.arange(len(flat_w) - 1, -1, -1)
        source = first[w_faces[bad]]
        found = source >= 0
        bt = np.tile(np.float32([1, 0, 0, -1]), (len(bad), 3, 1))
        bf = np.zeros((len(bad), 3), bool)
        bt[found] = good_t.reshape(-1, 4)[source[found]]
        bf[found] = good_framed.ravel()[source[found]]
        tangents[bad], framed[bad] = bt, bf
        bs = np.zeros((len(bad), 3), bool)
        bs[found] = good_noisy.ravel()[source[found]]
        suspect[bad] = bs

    full_gwa = np.zeros(face_count, bool)
    full_gwa[good] = gwa
    full_orient = np.zeros(face_count, bool)
    full_orient[good] = orient
    return MikkCorners(tangents=tangents, framed=framed, suspect=suspect, degenerate=degenerate,
                       group_with_any=full_gwa, orient=full_orient, welded_count=count)
