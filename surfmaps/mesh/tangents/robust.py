"""The robust tangent mode: MikkTSpace's per-vertex weighting with relative degeneracy thresholds.

Not the default (that is ``surfmaps.mesh.tangents.mikk``, MikkTSpace corner for corner). What differs
from MikkTSpace, and why one would choose it, is in docs/tangents.md ("Modes"). Per triangle
(thesis §2.2) ``T = (Δv31·Δp21 − Δv21·Δp31) / M``, ``M = Δu21·Δv31 − Δu31·Δv21``; per corner the
unit T projected into the normal plane, weighted by the projected corner angle (atan2, exact
near 0), summed per (welded vertex, handedness) and regrouped by edge connectivity where a fan's
handedness alternates or the weld joined separate fans.

A triangle is degenerate here when ``|Δp21 × Δp31| ≤ 1e-6·L²`` (L the longest edge), when
``|M| ≤ 1e-6·Luv² + 8·ε32·max(1, |uv|)·Luv`` (zero or collinear UVs), or when it repeats a welded
vertex; it contributes nothing. A corner whose (vertex, handedness) has no valid contribution
takes the other handedness' tangent, else the fallback ⟂ N with w = +1.
"""

from __future__ import annotations

import numpy as np

from surfmaps.mesh.tangents.common import FLT_MIN, map_on_threads, orthonormal_tangent, weld_ids
from surfmaps.mesh.tangents.common import dot as _dot
from surfmaps.mesh.tangents.common import unit_rows as _unit_rows

#: Relative thresholds (see the module docstring).
ROBUST_POSITION_EPS = 1e-6
ROBUST_UV_EPS = 1e-6

def _face_kernel(faces, repeated, px, py, pz, pu, pv, nx, ny, nz):
    """Per-corner weighted tangent terms for a block of faces (structure of arrays, float32).

    Returns (terms (4, f, 3) float32: s·Tx, s·Ty, s·Tz and the corner weight, with
    s = weight / |T projected|; orient (f,) bool; zero_position (f,) bool; zero_uv (f,) bool).
    Summing s·T over a vertex and projecting the sum afterwards equals summing the projected
    tangents: all corners of one welded vertex share its normal exactly.
    """
    i0, i1, i2 = faces[:, 0], faces[:, 1], faces[:, 2]
    x0, y0, z0 = px[i0], py[i0], pz[i0]
    e01 = (px[i1] - x0, py[i1] - y0, pz[i1] - z0)
    e02 = (px[i2] - x0, py[i2] - y0, pz[i2] - z0)
    e12 = (e02[0] - e01[0], e02[1] - e01[1], e02[2] - e01[2])
    u0, v0 = pu[i0], pv[i0]
    du21, dv21 = pu[i1] - u0, pv[i1] - v0
    du31, dv31 = pu[i2] - u0, pv[i2] - v0

    det = du21 * dv31 - du31 * dv21                      # M, the Jacobian determinant
    tm = [dv31 * a - dv21 * b for a, b in zip(e01, e02)]  # T·M (thesis numerator)
    tm_len = np.sqrt(tm[0] * tm[0] + tm[1] * tm[1] + tm[2] * tm[2])
    orient = det > 0
    scale = np.divide(np.where(orient, np.float32(1), np.float32(-1)), tm_len,
                      out=np.zeros_like(tm_len), where=tm_len > 0)
    t = [c * scale for c in tm]                           # unit T = ∂P/∂u direction

    ll01 = e01[0] * e01[0] + e01[1] * e01[1] + e01[2] * e01[2]
    ll02 = e02[0] * e02[0] + e02[1] * e02[1] + e02[2] * e02[2]
    ll12 = e12[0] * e12[0] + e12[1] * e12[1] + e12[2] * e12[2]
    # c = e01 × e02 (twice the area vector): every corner's a × b is −c, so the sine of a
    # corner angle within the normal plane is |n·c| (exact, unlike acos near 0).
    cx = e01[1] * e02[2] - e01[2] * e02[1]
    cy = e01[2] * e02[0] - e01[0] * e02[2]
    cz = e01[0] * e02[1] - e01[1] * e02[0]
    longest = np.maximum(np.maximum(ll01, ll02), ll12)
    zero_position = ~(cx * cx + cy * cy + cz * cz > (ROBUST_POSITION_EPS ** 2) * longest * longest)
    du32, dv32 = du31 - du21, dv31 - dv21
    longest_uv = np.maximum(np.maximum(du21 * du21 + dv21 * dv21, du31 * du31 + dv31 * dv31),
                            du32 * du32 + dv32 * dv32)
    magnitude = np.maximum(np.maximum(np.abs(u0), np.abs(v0)), np.float32(1))
    uv_floor = ROBUST_UV_EPS * longest_uv + (8 * _EPS32) * magnitude * np.sqrt(longest_uv)
    zero_uv = ~(np.abs(det) > uv_floor) | ~(tm_len > 0)
    valid = ~(zero_position | zero_uv | repeated)

    d0102 = e01[0] * e02[0] + e01[1] * e02[1] + e01[2] * e02[2]
    d0112 = e01[0] * e12[0] + e01[1] * e12[1] + e01[2] * e12[2]
    d0212 = e02[0] * e12[0] + e02[1] * e12[1] + e02[2] * e12[2]
    # Corner k: its edges to the previous and the next vertex (a, b), a·b, |a|², |b|².
    corners = ((i0, e02, e01, 1, 1, d0102, ll02, ll01),
               (i1, e01, e12, -1, 1, -d0112, ll01, ll12),
               (i2, e12, e02, -1, -1, d0212, ll12, ll02))
    terms = np.empty((4, len(faces), 3), np.float32)
    for k, (index, a, b, sign_a, sign_b, ab, aa, bb) in enumerate(corners):
        n = (nx[index], ny[index], nz[index])
        na = (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) * np.float32(sign_a)
        nb = (n[0] * b[0] + n[1] * b[1] + n[2] * b[2]) * np.float32(sign_b)
        nt = n[0] * t[0] + n[1] * t[1] + n[2] * t[2]
        # Angle between the edges projected into the normal plane (MikkTSpace's weight), as
        # atan2(sin, cos): (a − (n·a)n)·(b − (n·b)n) = a·b − (n·a)(n·b), and the sine part is
        # |n·(a × b)| = |n·c|.
        sine = np.abs(n[0] * cx + n[1] * cy + n[2] * cz)
        angle = np.arctan2(sine, ab - na * nb)
        tangent_len2 = 1 - nt * nt                       # |T − (n·T)n|² for unit n and T
        usable = valid & (tangent_len2 > 1e-12)
        weight = np.where(usable, angle, np.float32(0))
        s = np.divide(weight, np.sqrt(np.maximum(tangent_len2, 0)),
                      out=np.zeros_like(weight), where=usable)
        terms[0, :, k] = s * t[0]
        terms[1, :, k] = s * t[1]
        terms[2, :, k] = s * t[2]
        terms[3, :, k] = weight
    return terms, orient, zero_position, zero_uv



def robust_corners(positions, normals, uvs, faces):
    """Per-corner tangents of the robust mode.

    positions (V,3), normals (V,3) unit, uvs (V,2) float32 (v up), faces (F,3) int. Returns
    (corner_tangents (F,3,4) float32, fallback (F·3,) bool, degenerate (F,) bool, orient (F,)
    bool, reasons dict, welded_count).
    """
    face_count, vertex_count = len(faces), len(positions)
    # MikkTSpace's weld (bit-equal position, normal, uv); on the unit normals actually used.
    welded, welded_count = weld_ids(positions, normals, uvs)
    columns = [np.ascontiguousarray(a) for a in (*positions.T, *uvs.T, *normals.T)]

    # Per face, in blocks (bounded temporaries, spread over threads: numpy releases the GIL).
    blocks = [slice(start, min(start + _BLOCK, face_count)) for start in range(0, face_count, _BLOCK)]
    terms = np.empty((4, face_count, 3), np.float32)
    orient = np.empty(face_count, bool)
    zero_position = np.empty(face_count, bool)
    zero_uv = np.empty(face_count, bool)

    # A repeated welded vertex is MikkTSpace's MARK_DEGENERATE.
    wf = faces if welded is None else welded[faces]
    repeated = (wf[:, 0] == wf[:, 1]) | (wf[:, 1] == wf[:, 2]) | (wf[:, 0] == wf[:, 2])

    def run(block):
        out = _face_kernel(faces[block], repeated[block], *columns)
        terms[:, block], orient[block], zero_position[block], zero_uv[block] = out

    map_on_threads(run, blocks)

    degenerate = repeated | zero_position | zero_uv

    # Sum per (welded vertex, handedness), then project into the vertex's normal plane (exact:
    # every corner of a welded vertex has the same normal).
    key = (wf.astype(np.int64) * 2 + orient[:, None]).ravel()
    slots = 2 * welded_count
    sums = [np.bincount(key, terms[c].ravel(), minlength=slots) for c in range(4)]
    if welded is None:
        vertex_normal = normals.astype(np.float64)
    else:
        representative = np.empty(welded_count, np.int64)
        representative[welded] = np.arange(vertex_count)
        vertex_normal = normals[representative].astype(np.float64)
    summed = np.stack(sums[:3], -1).reshape(welded_count, 2, 3)
    summed -= _dot(summed, vertex_normal[:, None, :])[..., None] * vertex_normal[:, None, :]
    summed_unit, summed_len = _unit_rows(summed.reshape(slots, 3))
    floor = 1e-6
    usable = summed_len > np.maximum(floor * sums[3], FLT_MIN)
    table = np.empty((slots, 4), np.float32)
    table[:, :3] = summed_unit
    table[0::2, 3] = -1.0
    table[1::2, 3] = 1.0

    # Corners pick a slot: their own handedness first, else the other one at the same vertex,
    # else the fallback tangent ⟂ N with w = +1 (stored in their own, unused, slot).
    chosen = key
    fallback = np.zeros(len(key), bool)
    lacking = np.flatnonzero(~usable[key])
    if len(lacking):
        chosen = key.copy()
        other = key[lacking] ^ 1
        alternative = usable[other]
        chosen[lacking[alternative]] = other[alternative]
        fallback[lacking[~alternative]] = True
        empty = np.unique(key[fallback])
        table[empty, :3] = orthonormal_tangent(vertex_normal[empty // 2])
        table[empty, 3] = 1.0
    corner_tangents = table[chosen].reshape(face_count, 3, 4)

    # Where one handedness is interrupted by the other around a vertex, MikkTSpace keeps the
    # edge-connected pieces apart: regroup the corners there (only the faces touching them).
    # Also where the weld merged several input vertices: their fans may not be connected.
    counted = np.bincount(key[np.repeat(~repeated, 3)] if repeated.any() else key, minlength=slots)
    candidate = (counted[0::2] > 0) & (counted[1::2] > 0)
    if welded is not None:
        candidate |= np.bincount(welded, minlength=welded_count) > 1
    groups = _fan_groups(wf, orient, repeated, degenerate & ~repeated, candidate) \
        if candidate.any() else None
    if groups is not None:
        group_faces, labels, group_count, handedness = groups
        flat_labels = labels.ravel()
        part = terms[:, group_faces, :].reshape(4, -1)
        group_sums = np.stack([np.bincount(flat_labels, part[c], minlength=group_count)
                               for c in range(4)], -1)
        corner_vertex = wf[group_faces].ravel()
        group_normal = np.empty((group_count, 3))
        group_normal[flat_labels] = vertex_normal[corner_vertex]
        projected = group_sums[:, :3] - _dot(group_sums[:, :3], group_normal)[:, None] * group_normal
        group_unit, group_len = _unit_rows(projected)
        group_usable = group_len > np.maximum(floor * group_sums[:, 3], FLT_MIN)
        override = candidate[corner_vertex] & group_usable[flat_labels]
        if override.any():
            rows = np.repeat(group_faces, 3)[override]
            slots_k = np.tile(np.arange(3), len(group_faces))[override]
            corner_tangents[rows, slots_k, :3] = group_unit[flat_labels[override]]
            corner_tangents[rows, slots_k, 3] = np.where(np.repeat(handedness, 3)[override], 1.0, -1.0)
            fallback.reshape(face_count, 3)[rows, slots_k] = False

    reasons = {
        "repeated_vertex": int(repeated.sum()),
        "zero_position_area": int((zero_position & ~repeated).sum()),
        "zero_uv_area": int((zero_uv & ~repeated & ~zero_position).sum()),
    }
    return corner_tangents, fallback, degenerate, orient, reasons, welded_count


#: small enough that the float32 temporaries stay in the last-level cache's neighbourhood.
_BLOCK = 131072
_EPS32 = np.float32(np.finfo(np.float32).eps)




def _fan_groups(wf, orient, repeated, degenerate, candidate):
    """MikkTSpace's grouping of corners around the vertices where it matters.

    MikkTSpace (Build4RuleGroups) merges the corners of one vertex only when they are connected
    through shared edges (with opposite winding, as BuildNeighborsFast pairs them) and have the
    same handedness. Summing per (vertex, handedness) gives the same result except at vertices
    where one handedness is interrupted by the other, e.g. a fan +, −, + around the vertex.
    Those are the vertices having both handedness values, plus the vertices the weld merged from
    several input vertices (their fans need not be connected) (``candidate``, (W,) bool); only the
    faces touching them are examined. Degenerate triangles other than repeated-vertex ones join
    like MikkTSpace's GROUP_WITH_ANY: they take the handedness of their first (lowest-index)
    non-degenerate neighbour. Returns (faces (S,) int64, labels (S,3) int64 in [0, n), n,
    handedness (S,) bool), or None when no vertex needs it.
    """
    touches = candidate[wf].any(axis=1) & ~repeated
    faces = np.flatnonzero(touches)
    if len(faces) == 0:
        return None
    local = wf[faces].astype(np.int64)
    count = len(faces)
    width = int(wf.max()) + 1
    start, end = local, local[:, [1, 2, 0]]                    # edge slot e: corner e → e+1
    key = (np.minimum(start, end) * width + np.maximum(start, end)).ravel()
    forward = (start < end).ravel()
    order = np.argsort(key, kind="stable")                     # by (edge, face): MikkTSpace's order
    sorted_key, sorted_forward = key[order], forward[order]
    new_run = np.concatenate([[True], sorted_key[1:] != sorted_key[:-1]])
    run = np.cumsum(new_run) - 1
    # Rank of each entry among the entries of its edge with the same direction; BuildNeighborsFast
    # pairs the k-th of one direction with the k-th of the other (first unassigned, in face order).
    run_start = np.flatnonzero(new_run)
    seen_forward = np.cumsum(sorted_forward) - sorted_forward
    seen_backward = np.cumsum(~sorted_forward) - ~sorted_forward
    base = run_start[run]
    rank = np.where(sorted_forward, seen_forward - seen_forward[base],
                    seen_backward - seen_backward[base])
    pair_key = (run * (3 * count + 1) + rank) * 2 + sorted_forward
    pair_order = np.argsort(pair_key, kind="stable")
    pk = pair_key[pair_order]
    matched = np.flatnonzero((pk[1:] >> 1) == (pk[:-1] >> 1))
    half_a = order[pair_order[matched]]                        # flat index 3·s + e
    half_b = order[pair_order[matched + 1]]
    face_a, slot_a = half_a // 3, half_a % 3
    face_b, slot_b = half_b // 3, half_b % 3

    degenerate_local = degenerate[faces]
    handedness = orient[faces].copy()
    if degenerate_local.any():
        # GROUP_WITH_ANY: take the handedness of the lowest-index non-degenerate neighbour.
        neighbour = np.concatenate([face_b, face_a])
        of = np.concatenate([face_a, face_b])
        usable = degenerate_local[of] & ~degenerate_local[neighbour]
        best = np.full(count, count, np.int64)
        np.minimum.at(best, of[usable], neighbour[usable])
        inherit = best < count
        handedness[inherit] = orient[faces][best[inherit]]

    same = handedness[face_a] == handedness[face_b]
    face_a, slot_a, face_b, slot_b = face_a[same], slot_a[same], face_b[same], slot_b[same]
    # Edge (a → b) in face A is (b → a) in face B: corner e of A meets corner e+1 of B (vertex a),
    # corner e+1 of A meets corner e of B (vertex b).
    rows = np.concatenate([3 * face_a + slot_a, 3 * face_a + (slot_a + 1) % 3])
    cols = np.concatenate([3 * face_b + (slot_b + 1) % 3, 3 * face_b + slot_b])
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    graph = coo_matrix((np.ones(len(rows), np.int8), (rows, cols)), shape=(3 * count, 3 * count))
    n, labels = connected_components(graph, directed=False)
    return faces, labels.reshape(count, 3).astype(np.int64), n, handedness


