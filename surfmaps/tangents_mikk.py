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
   corner angle between the two edges projected into the same plane (acos of the clamped dot).
   With the default 180° threshold every triangle of a group is in every sub-group.
7. Corners with no group keep MikkTSpace's initial tangent space (+X, w = −1); DegenEpilogue:
   each corner of a MARK_DEGENERATE triangle copies the tangent space of the first corner of a
   good triangle with the same welded vertex.

Quads (four-vertex faces, with the QUAD_ONE_DEGEN_TRI rule) do not occur: input is triangles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from surfmaps.tangents_common import FLT_MIN as _FLT_MIN, weld_ids

#: MikkTSpace's NotZero(): |x| > FLT_MIN (float32).
FLT_MIN = np.float32(_FLT_MIN)


@dataclass
class MikkCorners:
    """Raw MikkTSpace output per corner.

    tangents (F,3,3) float32 exactly as MikkTSpace writes them (zero vectors and the initial +X
    included); w (F,3) float32 ±1; framed (F,3) bool: False where MikkTSpace had no tangent from
    any triangle (the initial +X, or a zero sum); degenerate (F,) bool (MARK_DEGENERATE);
    group_with_any (F,) bool (non-degenerate triangles without a usable UV Jacobian);
    orient (F,) bool (ORIENT_PRESERVING after the GWA rule); welded_count int.
    """

    tangents: np.ndarray
    w: np.ndarray
    framed: np.ndarray
    degenerate: np.ndarray
    group_with_any: np.ndarray
    orient: np.ndarray
    welded_count: int


def _length(x, y, z):
    return np.sqrt(x * x + y * y + z * z)


def _not_zero(v):
    """VNotZero for (..., 3) float32."""
    return (np.abs(v) > FLT_MIN).any(axis=-1)


def _normalize_safe(v):
    """``if VNotZero(v) v = Normalize(v)``: v·(1/|v|) in float32."""
    length = _length(v[..., 0], v[..., 1], v[..., 2])
    ok = _not_zero(v)
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(ok, np.float32(1) / np.where(ok, length, np.float32(1)), np.float32(1))
    return v * scale[..., None]


def _project(v, n):
    """``v − (n·v)·n`` with vdot's order of operations (float32)."""
    d = n[..., 0] * v[..., 0] + n[..., 1] * v[..., 1] + n[..., 2] * v[..., 2]
    return v - d[..., None] * n


def _tri_info(p, t):
    """InitTriInfo for good triangles: p (G,3,3), t (G,3,2) float32 → os (G,3), orient, gwa."""
    d1 = p[:, 1] - p[:, 0]
    d2 = p[:, 2] - p[:, 0]
    t21x = t[:, 1, 0] - t[:, 0, 0]
    t21y = t[:, 1, 1] - t[:, 0, 1]
    t31x = t[:, 2, 0] - t[:, 0, 0]
    t31y = t[:, 2, 1] - t[:, 0, 1]
    area = t21x * t31y - t21y * t31x
    vos = t31y[:, None] * d1 - t21y[:, None] * d2
    vot = (-t31x)[:, None] * d1 + t21x[:, None] * d2
    orient = area > 0
    has_area = np.abs(area) > FLT_MIN
    len_os = _length(vos[:, 0], vos[:, 1], vos[:, 2])
    len_ot = _length(vot[:, 0], vot[:, 1], vot[:, 2])
    sign = np.where(orient, np.float32(1), np.float32(-1))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        use = has_area & (len_os > FLT_MIN)
        os_ = np.where(use[:, None], vos * (sign / np.where(use, len_os, 1))[:, None], np.float32(0))
        safe_area = np.where(has_area, np.abs(area), np.float32(1))
        mag_s = len_os / safe_area
        mag_t = len_ot / safe_area
    good = has_area & (mag_s > FLT_MIN) & (mag_t > FLT_MIN)
    return os_.astype(np.float32, copy=False), orient, ~good


def _neighbours(wg, count):
    """BuildNeighborsFast on welded triangles wg (G,3): matched half-edge pairs (a, b), flat
    indices 3·g + e of edge e (corner e → e+1)."""
    g = len(wg)
    start, end = wg, wg[:, [1, 2, 0]]
    key = (np.minimum(start, end) * count + np.maximum(start, end)).ravel()
    forward = (start < end).ravel()
    order = np.argsort(key, kind="stable")  # by (edge, triangle), as the C sorts them
    sk, sf = key[order], forward[order]
    new_run = np.empty(len(sk), bool)
    new_run[:1] = True
    new_run[1:] = sk[1:] != sk[:-1]
    run = np.cumsum(new_run) - 1
    base = np.flatnonzero(new_run)[run]
    seen_f = np.cumsum(sf) - sf
    seen_b = np.cumsum(~sf) - ~sf
    rank = np.where(sf, seen_f - seen_f[base], seen_b - seen_b[base])
    # The k-th forward half-edge of an edge pairs with its k-th backward one.
    pair_key = (run * (3 * g + 1) + rank) * 2 + sf
    pair_order = np.argsort(pair_key, kind="stable")
    pk = pair_key[pair_order]
    matched = np.flatnonzero((pk[1:] >> 1) == (pk[:-1] >> 1))
    return order[pair_order[matched]], order[pair_order[matched + 1]]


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


def _components(wg, orient, gwa, half_a, half_b, skip):
    """Groups at the vertices without GWA triangles: connected components of corners over
    neighbour links of equal orientation. Returns labels (G,3) int64 (-1 at ``skip`` corners)
    and their count. Only vertices whose corners could form several groups are examined;
    elsewhere the group is the (vertex, orientation) class."""
    g = len(wg)
    fa, ea = half_a // 3, half_a % 3
    fb, eb = half_b // 3, half_b % 3
    same = orient[fa] == orient[fb]
    fa, ea, fb, eb = fa[same], ea[same], fb[same], eb[same]
    # Edge (a → b) of A is (b → a) of B: A's corner e meets B's corner e+1, A's e+1 meets B's e.
    rows = np.concatenate([3 * fa + ea, 3 * fa + (ea + 1) % 3])
    cols = np.concatenate([3 * fb + (eb + 1) % 3, 3 * fb + eb])
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    n = 3 * g
    graph = coo_matrix((np.ones(len(rows), np.int8), (rows, cols)), shape=(n, n))
    count, labels = connected_components(graph, directed=False)
    labels = labels.astype(np.int64).reshape(g, 3)
    labels[skip] = -1
    return labels, count


def mikktspace(positions, normals, uvs, faces, weld_normals=None) -> MikkCorners:
    """MikkTSpace tangents per corner of an indexed triangle mesh.

    positions (V,3), normals (V,3) unit (used for the projections), uvs (V,2) float32 (v up as
    stored; MikkTSpace's w then is glTF's), faces (F,3) int. ``weld_normals`` (V,3): the normals
    the weld compares (default ``normals``; the caller passes the input normals so that the weld
    is bit-for-bit MikkTSpace's). See the module docstring for the rules; MikkCorners for the
    result. Linear in the mesh apart from sorts; a Python loop runs only over the corners at
    vertices of GROUP_WITH_ANY triangles.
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

    p = positions[faces]
    degenerate = ((p[:, 0] == p[:, 1]).all(-1) | (p[:, 0] == p[:, 2]).all(-1)
                  | (p[:, 1] == p[:, 2]).all(-1))
    good = np.flatnonzero(~degenerate)
    wg = w_faces[good]
    os_, orient, gwa = _tri_info(p[good], uvs[faces[good]])

    half_a, half_b = _neighbours(wg, count)
    gwa_vertices = np.unique(wg[gwa]) if gwa.any() else np.zeros(0, np.int64)
    replayed = None
    if len(gwa_vertices):
        replayed, orient = _replay_groups(wg, orient, gwa, half_a, half_b, gwa_vertices)
    at_gwa = np.isin(wg, gwa_vertices) if len(gwa_vertices) else np.zeros(wg.shape, bool)
    labels, label_count = _components(wg, orient, gwa, half_a, half_b, at_gwa)
    if replayed is not None:
        labels = np.where(at_gwa & (replayed >= 0), replayed + label_count, labels)
        label_count += int(replayed.max()) + 1 if (replayed >= 0).any() else 0

    # EvalTspace contributions of the non-GWA corners (float32, the C's order of operations).
    gp = p[good]
    n = normals[faces[good]]                                   # (G,3,3): per corner
    vos = _normalize_safe(_project(np.repeat(os_[:, None, :], 3, 1), n))
    prev = gp[:, [2, 0, 1]]
    nxt = gp[:, [1, 2, 0]]
    v1 = _normalize_safe(_project(prev - gp, n))
    v2 = _normalize_safe(_project(nxt - gp, n))
    cos = np.clip(v1[..., 0] * v2[..., 0] + v1[..., 1] * v2[..., 1] + v1[..., 2] * v2[..., 2],
                  np.float32(-1), np.float32(1))
    angle = np.arccos(cos).astype(np.float32)
    angle[gwa] = 0
    contribution = (angle[..., None] * vos).reshape(-1, 3)
    flat_labels = labels.ravel()
    in_group = flat_labels >= 0
    sums = np.stack([np.bincount(flat_labels[in_group], contribution[in_group, k],
                                 minlength=label_count) for k in range(3)], -1).astype(np.float32)
    group_tangent = _normalize_safe(sums)
    group_framed = _not_zero(sums)

    tangents = np.empty((face_count, 3, 3), np.float32)
    w = np.empty((face_count, 3), np.float32)
    framed = np.zeros((face_count, 3), bool)
    good_t = np.tile(np.float32([1, 0, 0]), (len(good), 3, 1))  # MikkTSpace's initial space
    good_w = np.full((len(good), 3), np.float32(-1))
    good_framed = np.zeros((len(good), 3), bool)
    corner_group = labels >= 0
    good_t[corner_group] = group_tangent[labels[corner_group]]
    good_w[corner_group] = np.where(np.repeat(orient[:, None], 3, 1)[corner_group], 1, -1)
    good_framed[corner_group] = group_framed[labels[corner_group]]
    tangents[good], w[good], framed[good] = good_t, good_w, good_framed

    bad = np.flatnonzero(degenerate)
    if len(bad):
        # DegenEpilogue: the first good corner (in good-triangle order) of the same welded vertex.
        first = np.full(count, -1, np.int64)
        flat_w = wg.ravel()
        first[flat_w[::-1]] = np.arange(len(flat_w) - 1, -1, -1)
        source = first[w_faces[bad]]
        found = source >= 0
        bt = np.tile(np.float32([1, 0, 0]), (len(bad), 3, 1))
        bw = np.full((len(bad), 3), np.float32(-1))
        bf = np.zeros((len(bad), 3), bool)
        bt[found] = good_t.reshape(-1, 3)[source[found]]
        bw[found] = good_w.ravel()[source[found]]
        bf[found] = good_framed.ravel()[source[found]]
        tangents[bad], w[bad], framed[bad] = bt, bw, bf

    full_gwa = np.zeros(face_count, bool)
    full_gwa[good] = gwa
    full_orient = np.zeros(face_count, bool)
    full_orient[good] = orient
    return MikkCorners(tangents=tangents, w=w, framed=framed, degenerate=degenerate,
                       group_with_any=full_gwa, orient=full_orient, welded_count=count)
