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

How it runs (docs/tangents.md, "Performance"): the per-triangle and per-corner arithmetic (rules
3 and 6 before the sums) in cache-sized chunks on two threads, beside a thread for the
connectivity (rules 1, 2 and 4; rules 4 and 5 are in ``surfmaps.mesh.tangents.mikk_graph``); then the
groups, renumbered densely, and per-group sums (float64 bincounts, in corner order). Every value
is elementwise or summed in the same order as a plain whole-array evaluation, so neither the
chunking nor the threads change a bit of the output.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from surfmaps.mesh.tangents.common import FLT_MIN as _FLT_MIN
from surfmaps.mesh.tangents.common import map_on_threads, weld_ids
from surfmaps.mesh.tangents.mikk_graph import _components, _neighbours, _replay_groups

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


def _dot3(u, v):
    """Row-wise u·v of (3, m) arrays, summed x + y + z in that order (vdot's)."""
    p = u * v
    return p[0] + p[1] + p[2]


def _norm3(v):
    return np.sqrt(_dot3(v, v))


def _tri_info(p, t, with_ot=False):
    """InitTriInfo on gathered corners: p (3, 3, m) float32 positions (xyz, corner, triangle),
    t (2, 3, m) UVs. Returns (d1 = p1 − p0, d2 = p2 − p0 (3, m), vOs normalised and signed
    (3, m), orient (m,), gwa (m,)), plus vOt normalised and signed (3, m) when ``with_ot``
    (needed for sub-groups only)."""
    d1 = p[:, 1] - p[:, 0]
    d2 = p[:, 2] - p[:, 0]
    t21x, t21y = t[:, 1] - t[:, 0]
    t31x, t31y = t[:, 2] - t[:, 0]
    area = t21x * t31y - t21y * t31x
    vos = t31y * d1 - t21y * d2
    vot = (-t31x) * d1 + t21x * d2
    orient = area > 0
    has_area = np.abs(area) > FLT_MIN
    len_os = _norm3(vos)
    len_ot = _norm3(vot)
    sign = np.where(orient, np.float32(1), np.float32(-1))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        use = has_area & (len_os > FLT_MIN)
        scale = np.where(use, sign / np.where(use, len_os, np.float32(1)), np.float32(0))
        safe_area = np.where(has_area, np.abs(area), np.float32(1))
        good = has_area & (len_os / safe_area > FLT_MIN) & (len_ot / safe_area > FLT_MIN)
        out = (d1, d2, vos * scale, orient, ~good)
        if with_ot:
            use_t = has_area & (len_ot > FLT_MIN)
            scale_t = np.where(use_t, sign / np.where(use_t, len_ot, np.float32(1)), np.float32(0))
            out += (vot * scale_t,)
    return out


def _gather(columns, corners):
    """Corner attributes of triangles: columns (k, V) float32, corners (3, m) vertex ids →
    (k, 3, m). (np.take: plain fancy indexing on axis 1 is ~5× slower.)"""
    return np.take(columns, corners, axis=1)


#: Triangles per chunk of the triangle-local kernel: its few dozen float32 temporaries of this
#: length stay in a core's cache instead of streaming through memory once per numpy pass
#: (16384 was the fastest of 4096–65536 on the 1M-triangle benchmark sphere).
CHUNK = 16384


def _local_terms(positions_t, normals_t, uvs_t, faces):
    """Everything MikkTSpace computes per triangle and per corner, before grouping: InitTriInfo
    and each corner's EvalTspace contribution (see mikktspace()). Chunks of CHUNK
    triangles, on two threads (numpy releases the GIL in ufuncs and gathers), in a (xyz, corner,
    triangle) layout so that every broadcast is along an outer axis; every value is elementwise,
    so chunking changes no bit.

    positions_t, normals_t (3, V) float32, uvs_t (2, V), faces (F, 3) int. Returns terms
    (3, F, 3) float32 (xyz, triangle, corner), weights (F, 3) float32, noisy (F, 3) bool, orient,
    gwa (F,) bool. Degenerate triangles' outputs are meaningless (compact them away).
    """
    f_count = len(faces)
    terms = np.empty((3, f_count, 3), np.float32)
    weights = np.empty((f_count, 3), np.float32)
    noisy = np.empty((f_count, 3), bool)
    orient = np.empty(f_count, bool)
    gwa = np.empty(f_count, bool)
    two, zero = np.float32(2), np.float32(0)

    def chunk(start):
        rows = slice(start, min(start + CHUNK, f_count))
        tri = np.ascontiguousarray(faces[rows].T)
        p = _gather(positions_t, tri)  # (xyz, corner, triangle)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            e01, e02, os_, orient[rows], gwa_ = _tri_info(p, _gather(uvs_t, tri))
            gwa[rows] = gwa_
            cross = e01[[1, 2, 0]] * e02[[2, 0, 1]] - e01[[2, 0, 1]] * e02[[1, 2, 0]]
            # Corner k's edges to the previous and to the next corner, p[k−1] − p[k] and
            # p[k+1] − p[k]: exactly MikkTSpace's ±(p_j − p_i) (rounding is sign-symmetric).
            a = np.empty_like(p)
            np.subtract(p[:, 2], p[:, 0], out=a[:, 0])
            np.subtract(p[:, 0], p[:, 1], out=a[:, 1])
            np.subtract(p[:, 1], p[:, 2], out=a[:, 2])
            b = -a[:, [1, 2, 0]]
            n = _gather(normals_t, tri)
            length2 = _dot3(n, n)
            q = two - length2
            sine = np.abs(_dot3(n, cross[:, None])) / np.sqrt(length2)
            angle = np.arctan2(sine, _dot3(a, b) - _dot3(n, a) * _dot3(n, b) * q)
            os_ = os_[:, None]
            tangent = os_ - _dot3(n, os_) * n
            length = _norm3(tangent)
            usable = np.abs(tangent) > FLT_MIN
            usable = usable[0] | usable[1] | usable[2]
            usable &= ~gwa_
            scale = np.divide(angle, length, out=np.zeros_like(angle), where=usable)
            np.multiply(scale, tangent, out=terms[:, rows].transpose(0, 2, 1))
            angle[~usable] = zero
            weights[rows] = angle.T
            noisy[rows] = (usable & (length < np.float32(1e-3))).T  # vOs ∥ n: the direction is rounding

    map_on_threads(chunk, range(0, f_count, CHUNK))
    return terms, weights, noisy, orient, gwa


def _degenerate(positions_t, faces):
    """MARK_DEGENERATE: triangles (F,) bool with two bit-equal corner positions (``==``), in
    chunks on two threads."""
    flags = np.empty(len(faces), bool)

    def chunk(start):
        rows = slice(start, start + CHUNK)
        p = _gather(positions_t, np.ascontiguousarray(faces[rows].T))
        flag = np.zeros(p.shape[2], bool)
        for i, j in ((0, 1), (0, 2), (1, 2)):
            same = p[:, i] == p[:, j]
            flag |= same[0] & same[1] & same[2]
        flags[rows] = flag

    map_on_threads(chunk, range(0, len(faces), CHUNK))
    return flags


def _topology(weld_columns, faces, degenerate):
    """The mesh's connectivity, which needs no tangent arithmetic: the weld and
    BuildNeighborsFast on the good triangles (``degenerate`` (F,) bool: MARK_DEGENERATE).
    Returns (good (G,) indices or None when every triangle is good, welded count, w_faces (F,3)
    and wg (G,3) welded ids, (half_a, half_b))."""
    welded, count = weld_ids(*weld_columns)
    w_faces = faces if welded is None else welded[faces]
    good = np.flatnonzero(~degenerate) if degenerate.any() else None
    wg = w_faces if good is None else np.take(w_faces, good, axis=0)
    return good, count, w_faces, wg, _neighbours(wg, count)


#: A group whose weighted sum is shorter than this fraction of its angle sum has cancelled to
#: rounding noise (opposite tangents at one vertex); it is treated as having no tangent.
CANCELLED = 1e-4


def _antiparallel_candidates(sums, alpha, weights, labels):
    """Groups that may hold two corners whose projected vOs are opposite (MikkTSpace puts such
    corners in different sub-groups: fCosS > cos(180°) = −1 fails).

    sums: the group sums (x, y, z) and alpha the group weight sums, float64 (D,); weights (n,)
    the corner weights, labels (n,) their group ids in [0, D], D meaning no group.
    For unit vectors u with weights α ≥ 0, a pair with u_a ≈ −u_b bounds the group's sum:
    |Σ α u| ≤ Σα − 2·min(α_a, α_b)(1 − ε). So a group is a candidate only if some corner c has
    |Σ α u| ≤ Σα − (2 − 1e-3)·α_c (+ rounding). Returns (candidate group ids, kept (D,) bool:
    the groups whose sum has not cancelled, see CANCELLED)."""
    count = len(alpha)
    length = np.sqrt(sums[0] * sums[0] + sums[1] * sums[1] + sums[2] * sums[2])
    margin = np.empty(count + 1)
    margin[:count] = (1 + 1e-6) * alpha - length
    margin[count] = -np.inf  # the slot of corners in no group
    suspect = (2 - 1e-3) * weights <= margin[labels]
    suspect &= weights > 0
    split = np.unique(labels[suspect]) if suspect.any() else np.zeros(0, np.int64)
    return split, length > CANCELLED * alpha


def _sub_groups(groups, labels, terms, frames, gwa, corner_normal, out, framed):
    """GenerateTSpaces' sub-groups for the few candidate groups: corner f's tangent is the sum
    over the group's triangles t with ``GWA(f) or GWA(t) or t == f or (cosS > −1 and cosT > −1)``
    (the cosines of their vOs and vOt projected with the group's normal, float32). labels (n,)
    group ids per flat corner, terms (3, n); frames(rows) → (vOs, vOt) (3, k) of those
    triangles; corner_normal(c) the normal (3,) of flat corner c. Writes the tangents (xyz) and
    framed flags of those corners into ``out`` (n,4) and ``framed`` (n,)."""
    is_group = np.zeros(int(labels.max()) + 1, bool)
    is_group[groups] = True
    members = np.flatnonzero(is_group[labels])
    order = members[np.argsort(labels[members], kind="stable")]  # by group, corners in order
    sorted_labels = labels[order]
    starts = np.searchsorted(sorted_labels, groups)
    ends = np.searchsorted(sorted_labels, groups, side="right")
    minus_one = np.float32(-1)
    for start, end in zip(starts.tolist(), ends.tolist()):
        members = order[start:end]
        if len(members) < 2:
            continue
        triangles = members // 3
        n = corner_normal(members[0])
        units = []
        for v in frames(triangles):
            v = np.ascontiguousarray(v.T)  # (k, 3) rows, as matmul saw them before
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


def _rows(array):
    """A C-contiguous (n, ...) array as (n,) opaque rows (a view): whole-row gathers and
    scatters then copy bytes, several times faster than numpy's row fancy indexing."""
    per_row = int(np.prod(array.shape[1:]))
    return array.reshape(len(array), per_row).view(np.dtype((np.void, per_row * array.itemsize)))[:, 0]


def _dense(labels, bound, own=False):
    """Labels (n,) in [0, bound] renumbered 0..D−1 in increasing order: (dense (n,) intp,
    used (D,) the original label of each dense id). ``own``: every label is the index of an
    element that carries it (as _components' are), so the used ones are found without a scatter."""
    if own:
        seen = labels == np.arange(len(labels), dtype=labels.dtype)
    else:
        seen = np.zeros(bound + 1, bool)
        seen[labels] = True
    used = np.flatnonzero(seen)
    index = np.cumsum(seen, dtype=np.intp)
    index -= 1
    return index[labels], used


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

    # EvalTspace's per-corner terms (in _local_terms): the triangle's vOs projected with the
    # vertex normal n (MikkTSpace's v − (n·v)n, a projection when |n| = 1) and normalised, times
    # the corner angle between the two edges projected the same way; summed per group, then
    # normalised. The angle is atan2(|n·(a×b)|/|n|, a·b − (n·a)(n·b)(2 − |n|²)) for the edges
    # a, b: MikkTSpace's acos of the normalised projected edges to O((|n|² − 1)²), without
    # acos' loss near 0 and π.
    # The connectivity (_topology) runs on a thread of its own beside this arithmetic: neither
    # needs the other, and the sorts, gathers and ufuncs of both release the GIL.
    columns = [np.ascontiguousarray(array.T) for array in (positions, normals, uvs)]
    weld_columns = (positions, normals if weld_normals is None else weld_normals, uvs)
    degenerate = _degenerate(columns[0], faces)
    if face_count <= CHUNK:  # small: threads would cost more than they save
        terms, weights, noisy, orient, gwa = _local_terms(*columns, faces)
        good, count, w_faces, wg, (half_a, half_b) = _topology(weld_columns, faces, degenerate)
    else:
        with ThreadPoolExecutor(max_workers=1) as pool:
            topology = pool.submit(_topology, weld_columns, faces, degenerate)
            terms, weights, noisy, orient, gwa = _local_terms(*columns, faces)
            good, count, w_faces, wg, (half_a, half_b) = topology.result()
    all_good = good is None
    if not all_good:  # np.take: plain fancy indexing of rows is 3–4× slower
        terms = np.take(terms, good, axis=1)
        weights, noisy = np.take(weights, good, axis=0), np.take(noisy, good, axis=0)
        orient, gwa = orient[good], gwa[good]
    g_count = len(wg)
    good_faces = faces if all_good else np.take(faces, good, axis=0)

    def frames(rows):  # (vOs, vOt) of good triangles ``rows``, for the sub-groups
        tri = np.ascontiguousarray(good_faces[rows].T)
        return _tri_info(_gather(columns[0], tri), _gather(columns[2], tri), with_ot=True)[2::3]

    any_gwa = bool(gwa.any())
    if any_gwa:
        gwa_vertices = np.unique(wg[gwa])
        replayed, orient = _replay_groups(wg, orient, gwa, half_a, half_b, gwa_vertices)
        at_gwa = np.isin(wg, gwa_vertices)
    flat_labels = _components(wg, orient, half_a, half_b, count)  # g-major: 3·f + i
    label_count = 3 * g_count
    if any_gwa:
        replayed = replayed.ravel()
        flat_labels = np.where(at_gwa.ravel(), np.where(replayed >= 0, replayed + label_count, -1),
                               flat_labels)
        label_count += int(replayed.max()) + 1 if (replayed >= 0).any() else 0
    # A group's id is one of its corners (g-major flat index 3·f + i; replayed groups come after
    # 3G): its orientation is that corner's. Only ~G/2 of the 3G ids are used: renumbered
    # densely (a bijection; each group's bincount still adds its corners in corner order, so
    # the sums keep every bit), the per-group work runs on those.
    if any_gwa:  # only replayed corners can be in no group
        flat_labels[flat_labels < 0] = label_count
    dense, used = _dense(flat_labels, label_count, own=not any_gwa)
    ungrouped = bool(len(used)) and used[-1] == label_count  # the last id: corners in no group
    groups = len(used) - ungrouped
    group_w = np.where(orient[np.minimum(used[:groups], 3 * g_count - 1) // 3],
                       np.float32(1), np.float32(-1))
    if label_count > 3 * g_count:
        extra = np.flatnonzero((flat_labels >= 3 * g_count) & (flat_labels < label_count))
        group_w[dense[extra]] = np.where(orient[extra // 3], np.float32(1), np.float32(-1))
    terms = terms.reshape(3, -1)
    weights = weights.ravel()
    sums = [np.bincount(dense, terms[c], minlength=groups + 1)[:groups] for c in range(3)]
    alpha = np.bincount(dense, weights, minlength=groups + 1)[:groups]
    split, kept = _antiparallel_candidates(sums, alpha, weights, dense)
    sums = [component.astype(np.float32) for component in sums]
    table = np.empty((groups + 1, 4), np.float32)
    table[:groups, 0], table[:groups, 1], table[:groups, 2] = _normalize_safe(*sums)
    table[:groups, 3] = group_w
    table[groups] = (1, 0, 0, -1)  # MikkTSpace's initial tangent space, for corners in no group
    group_framed = np.zeros(groups + 1, bool)
    group_framed[:groups] = ((np.abs(sums[0]) > FLT_MIN) | (np.abs(sums[1]) > FLT_MIN)
                             | (np.abs(sums[2]) > FLT_MIN)) & kept
    table[np.flatnonzero(~kept), :3] = 0  # cancelled: float32 noise in MikkTSpace too
    good_t = np.take(table, dense, axis=0).reshape(g_count, 3, 4)  # 5× faster than table[dense]
    good_framed = group_framed[dense].reshape(g_count, 3)
    noisy = noisy.ravel()
    good_noisy = np.zeros((g_count, 3), bool)
    if noisy.any():
        marked = np.zeros(groups + 1, bool)
        marked[dense[noisy]] = True
        good_noisy = marked[dense].reshape(g_count, 3)
    if len(split):
        flat_faces = good_faces.ravel()
        _sub_groups(split, dense, terms, frames, gwa, lambda c: normals[flat_faces[c]],
                    good_t.reshape(-1, 4), good_framed.ravel())
    if all_good:
        return MikkCorners(tangents=good_t, framed=good_framed, suspect=good_noisy,
                           degenerate=degenerate, group_with_any=gwa, orient=orient,
                           welded_count=count)
    tangents = np.empty((face_count, 3, 4), np.float32)
    framed = np.empty((face_count, 3), bool)
    suspect = np.zeros((face_count, 3), bool)
    for full, part in ((tangents, good_t), (framed, good_framed), (suspect, good_noisy)):
        _rows(full)[good] = _rows(part)
    # DegenEpilogue: the first good corner (in good-triangle order) of the same welded vertex.
    bad = np.flatnonzero(degenerate)
    bad_w = np.take(w_faces, bad, axis=0)
    wanted = np.zeros(count, bool)
    wanted[bad_w] = True
    flat_w = wg.ravel()
    at = np.flatnonzero(wanted[flat_w])[::-1]  # good corners at those vertices, last first
    first = np.full(count, -1, np.int64)
    first[flat_w[at]] = at  # the last write, the first corner, wins
    source = first[bad_w]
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
