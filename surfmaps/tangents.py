"""Tangent frames: the thesis' per-triangle T and B, combined per vertex the way MikkTSpace does.

Per triangle (thesis §2.2, after Gath 2006 and Stehlík 2007), with ``Δp21 = p2 − p1``,
``Δu31 = u3 − u1`` and so on::

    T = (Δv31·Δp21 − Δv21·Δp31) / M        B = (−Δu31·Δp21 + Δu21·Δp31) / M
    M = Δu21·Δv31 − Δu31·Δv21

M is the determinant of the UV Jacobian. The thesis prints ``M = Δu21·Δv31 + Δu31·Δv21``; that
sign is a typo (conventions.md): with ``+`` the tangent points the wrong way on about half the
triangles of a real mesh. ``T = ∂P/∂u`` and ``B = ∂P/∂v`` with v up (the library's UVs).

Per vertex, as MikkTSpace (Mikkelsen 2008, "Simulation of wrinkled surfaces revisited", and his
reference mikktspace.c, used by Blender, Substance, xNormal, Unity, Unreal and glTF tooling):

1. vertices are welded when position, normal and UV are all bit-equal (MikkTSpace's own weld);
2. each triangle's unit tangent is projected into the plane of each corner's vertex normal and
   normalised, then weighted by the corner angle measured between the corner's two edges after
   projecting them into the same plane;
3. contributions are summed per welded vertex AND per handedness ``w = sign(M)``, so a vertex on a
   UV mirror line gets two tangents, one per side; each sum is normalised.

Only the direction of T enters, never its length, so the B formula is needed only for the
handedness: ``sign(dot(cross(N, T), B)) = sign(M)`` for a non-degenerate triangle whose normal
agrees with its winding. The shader rebuilds ``B = w·cross(N, T)`` (glTF's rule; the thesis'
``b = cross(n, t)`` drops w and flips mirrored UVs).

Degenerate triangles contribute nothing and are listed in the report; a corner of a degenerate
triangle takes the tangent of its vertex (its own handedness first, else the other one); a vertex
with no valid contribution at all gets a defined fallback tangent ⟂ N with w = +1 (the branchless
orthonormal basis of Duff et al. 2017). No tangent is ever zero, NaN or non-unit.

Two modes decide what "degenerate" means:

``robust`` (default)
    relative thresholds: zero position area ``|Δp21 × Δp31| ≤ 1e-6·L²`` (L the longest edge),
    zero or collinear UVs ``|M| ≤ 1e-6·Luv² + 8·ε32·max(1, |uv|)·Luv``, or a repeated welded
    vertex. Slivers of float32 noise cannot steer a vertex's tangent.
``compat``
    MikkTSpace's own tests: a repeated welded vertex, or ``|M|``, ``|T·M|`` or ``|B·M|`` not above
    FLT_MIN. Triangles with zero position area but a valid UV footprint still contribute, with the
    corner angles MikkTSpace gives them (π/2 for a zero-length edge).

Grouping: MikkTSpace merges the corners of one handedness at a vertex only when they are connected
through shared edges around it. Summing per (vertex, handedness) is the same everywhere except
where a fan's handedness alternates (+, −, +) or where the weld joined separate fans; at those
vertices (and only there) the corners are regrouped by edge connectivity, as MikkTSpace does.

Differences from mikktspace.c that remain (documented in docs/tangents.md): a non-manifold vertex
of the input itself (two fans through one input vertex, not created by the weld) is summed as one
fan; degenerate (GROUP_WITH_ANY) triangles take the handedness of their lowest-index valid
neighbour, where MikkTSpace takes that of whichever group reaches them first (its one order
dependency). Its fallback for a group with no valid triangle is a zero tangent; ours is a defined
unit tangent. Input normals are normalised before use here (MikkTSpace uses them as given).

MikkTSpace copies a tangent to each corner of a degenerate triangle by a linear search, which is
quadratic in the number of degenerate triangles; everything here is hashing and bincount (plus
a sort of the few faces around regrouped vertices), linear in practice.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field, replace

import numpy as np

from surfmaps.errors import MeshError, UsageError
from surfmaps.meshes import Mesh, area_weighted_normals
from surfmaps.meshes import binormals  # noqa: F401  (B = w·cross(N, T), re-exported)

MODES = ("robust", "compat")

#: Relative thresholds of the robust mode (see the module docstring).
ROBUST_POSITION_EPS = 1e-6
ROBUST_UV_EPS = 1e-6
#: MikkTSpace's NotZero(): |x| > FLT_MIN.
FLT_MIN = float(np.finfo(np.float32).tiny)
#: An input normal is reported as non-unit when its length is off by more than this.
NORMAL_LENGTH_TOLERANCE = 1e-3


@dataclass(frozen=True)
class TangentOptions:
    """How tangents are computed.

    mode: "robust" (default; relative degeneracy thresholds) or "compat" (MikkTSpace's own
    FLT_MIN thresholds, for bit-for-bit-minded comparisons with other MikkTSpace tools).
    """

    mode: str = "robust"

    def __post_init__(self):
        if self.mode not in MODES:
            raise UsageError(f"tangent mode: expected one of {', '.join(MODES)}, not "
                             f"{self.mode!r}")


@dataclass
class TangentReport:
    """What tangent generation found, per mesh.

    Index arrays are int64 into the input mesh (triangles into ``faces``, vertices into the
    vertex arrays). ``degenerate_reasons`` counts triangles by their first failing test:
    "repeated_vertex", "zero_position_area", "zero_uv_area" (zero, near-zero or collinear UVs).
    ``fallback_vertices``: vertices at which at least one corner had no valid contribution and got
    the fallback tangent ⟂ N (w = +1). ``zero_normals`` were replaced by the area-weighted face
    normal before use; ``non_unit_normals`` were normalised.
    """

    mode: str
    name: str
    triangle_count: int
    vertex_count: int
    welded_vertex_count: int
    mirrored_triangle_count: int
    degenerate_triangles: np.ndarray
    degenerate_reasons: dict[str, int]
    fallback_vertices: np.ndarray
    zero_normals: np.ndarray
    non_unit_normals: np.ndarray
    notes: list[str] = field(default_factory=list)

    #: How many indices of each list ``as_dict`` shows.
    LISTED = 50

    @property
    def degenerate_triangle_count(self) -> int:
        return int(len(self.degenerate_triangles))

    def as_dict(self) -> dict:
        """Counts plus the first ``LISTED`` indices of each list, JSON-ready."""

        def listed(indices):
            return [int(i) for i in indices[: self.LISTED]]

        return {
            "name": self.name,
            "mode": self.mode,
            "triangles": self.triangle_count,
            "vertices": self.vertex_count,
            "welded_vertices": self.welded_vertex_count,
            "mirrored_triangles": self.mirrored_triangle_count,
            "degenerate_triangles": {
                "count": self.degenerate_triangle_count,
                "reasons": dict(self.degenerate_reasons),
                "first": listed(self.degenerate_triangles),
            },
            "fallback_vertices": {"count": int(len(self.fallback_vertices)),
                                  "first": listed(self.fallback_vertices)},
            "zero_normals": {"count": int(len(self.zero_normals)),
                             "first": listed(self.zero_normals)},
            "non_unit_normals": {"count": int(len(self.non_unit_normals)),
                                 "first": listed(self.non_unit_normals)},
            "notes": list(self.notes),
        }

    def summary(self) -> str:
        """One human line."""
        parts = [f"{self.name or 'mesh'}: {self.triangle_count} triangles",
                 f"{self.mirrored_triangle_count} mirrored",
                 f"{self.degenerate_triangle_count} degenerate"]
        if len(self.fallback_vertices):
            parts.append(f"{len(self.fallback_vertices)} vertices with fallback tangents")
        if len(self.zero_normals):
            parts.append(f"{len(self.zero_normals)} zero normals")
        if len(self.non_unit_normals):
            parts.append(f"{len(self.non_unit_normals)} non-unit normals")
        return ", ".join(parts)


@dataclass
class TangentResult:
    """corner_tangents (F, 3, 4) float32: per corner of each face, xyz unit and ⟂ the (unit)
    normal used, w = ±1. normals (V, 3) float32: the unit normals the tangents are ⟂ to (the
    input normals, normalised; zero ones replaced). report: a TangentReport."""

    corner_tangents: np.ndarray
    normals: np.ndarray
    report: TangentReport


# --------------------------------------------------------------------------------------------
# helpers


def _unit_rows(vectors: np.ndarray, floor: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Rows divided by their length where the length exceeds ``floor``; zero rows stay zero.

    Returns (unit, length). Works on any (..., 3) float array.
    """
    length = np.sqrt(np.einsum("...i,...i->...", vectors, vectors))
    ok = length > floor
    scale = np.divide(1.0, length, out=np.zeros_like(length), where=ok)
    return vectors * scale[..., None], length


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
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
    columns = np.hstack([np.asarray(a, dtype=np.float32).reshape(len(a), -1) for a in attributes])
    bits = np.ascontiguousarray(columns + np.float32(0.0)).view(np.uint32)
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
    bucket = (digest >> np.uint64(shift)).astype(np.int64)
    crowded = np.bincount(bucket, minlength=1 << (64 - shift))[bucket] > 1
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


def _validate(mesh: Mesh) -> None:
    name = mesh.name or "mesh"
    for label, array, width in (("positions", mesh.positions, 3), ("normals", mesh.normals, 3),
                                ("uvs", mesh.uvs, 2)):
        if array is None or array.ndim != 2 or array.shape[1] != width:
            raise MeshError(f"{label} must be (V, {width}), not "
                            f"{None if array is None else array.shape}", path=name)
        if len(array) != len(mesh.positions):
            raise MeshError(f"{label} has {len(array)} rows for {len(mesh.positions)} vertices", path=name)
        if not np.all(np.isfinite(array)) and label != "normals":
            raise MeshError(f"{label} hold NaN or Inf values", path=name)
    if mesh.faces.ndim != 2 or mesh.faces.shape[1] != 3:
        raise MeshError(f"faces must be (F, 3), not {mesh.faces.shape}", path=name)
    if len(mesh.faces) and (mesh.faces.min() < 0 or mesh.faces.max() >= len(mesh.positions)):
        raise MeshError("face indices out of range", path=name)


def _repair_normals(mesh: Mesh, p: np.ndarray, faces: np.ndarray):
    """Unit normals (V,3) float32, plus the indices of zero and of non-unit input normals."""
    normals = np.asarray(mesh.normals, dtype=np.float64)
    unit, length = _unit_rows(normals)
    finite = np.isfinite(length)
    zero = np.flatnonzero(~finite | (length <= 1e-12))
    non_unit = np.flatnonzero(finite & (length > 1e-12) & (np.abs(length - 1) > NORMAL_LENGTH_TOLERANCE))
    if len(zero):
        unit[zero] = area_weighted_normals(p, faces)[zero].astype(np.float64)
    return unit.astype(np.float32), zero, non_unit


# --------------------------------------------------------------------------------------------
# the computation


def _face_kernel(faces, repeated, px, py, pz, pu, pv, nx, ny, nz, compat):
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
    if compat:
        bm = [b * du21 - a * du31 for a, b in zip(e01, e02)]  # B·M
        bm_len = np.sqrt(bm[0] * bm[0] + bm[1] * bm[1] + bm[2] * bm[2])
        zero_position = np.zeros(len(faces), bool)
        zero_uv = ~(np.abs(det) > FLT_MIN) | ~(tm_len > FLT_MIN) | ~(bm_len > FLT_MIN)
    else:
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
        if compat:  # MikkTSpace leaves a zero projected edge at zero length: cos 0, angle π/2
            flat = ~((aa - na * na) > FLT_MIN) | ~((bb - nb * nb) > FLT_MIN)
            angle[flat] = np.float32(np.pi / 2)
        tangent_len2 = 1 - nt * nt                       # |T − (n·T)n|² for unit n and T
        usable = valid & (tangent_len2 > (0 if compat else 1e-12))
        weight = np.where(usable, angle, np.float32(0))
        s = np.divide(weight, np.sqrt(np.maximum(tangent_len2, 0)),
                      out=np.zeros_like(weight), where=usable)
        terms[0, :, k] = s * t[0]
        terms[1, :, k] = s * t[1]
        terms[2, :, k] = s * t[2]
        terms[3, :, k] = weight
    return terms, orient, zero_position, zero_uv


def compute(mesh: Mesh, options: TangentOptions = TangentOptions()) -> TangentResult:
    """Per-corner tangents from the UV Jacobian (thesis §2.2; Mikkelsen 2008 weighting).

    mesh: positions (V,3) float32, normals (V,3) (normalised here), uvs (V,2) v-up, faces (F,3)
    int. Returns a TangentResult whose ``corner_tangents`` (F,3,4) float32 hold, per corner, xyz
    unit and ⟂ the vertex normal, w = ±1 (bitangent = w·cross(N, T), T = ∂P/∂u, B along ∂P/∂v).
    Degenerate triangles contribute nothing; see TangentReport. Vectorised (float32 per-face
    work in blocks on up to two threads, float64 sums per vertex with bincount) and linear in
    the size of the mesh, however many triangles are degenerate.
    """
    _validate(mesh)
    compat = options.mode == "compat"
    faces = np.ascontiguousarray(mesh.faces, dtype=np.int32 if len(mesh.positions) < 2**31 else np.int64)
    face_count, vertex_count = len(faces), len(mesh.positions)
    positions = np.asarray(mesh.positions, dtype=np.float32)
    uvs = np.asarray(mesh.uvs, dtype=np.float32)
    normals, zero_normals, non_unit_normals = _repair_normals(mesh, positions, faces)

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
        out = _face_kernel(faces[block], repeated[block], *columns, compat)
        terms[:, block], orient[block], zero_position[block], zero_uv[block] = out

    _map_blocks(run, blocks)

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
    floor = FLT_MIN if compat else 1e-6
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
    report = TangentReport(
        mode=options.mode,
        name=mesh.name,
        triangle_count=face_count,
        vertex_count=vertex_count,
        welded_vertex_count=welded_count,
        mirrored_triangle_count=int((~degenerate & ~orient).sum()),
        degenerate_triangles=np.flatnonzero(degenerate),
        degenerate_reasons=reasons,
        fallback_vertices=np.unique(faces.ravel()[fallback]).astype(np.int64),
        zero_normals=zero_normals,
        non_unit_normals=non_unit_normals,
    )
    if len(zero_normals):
        report.notes.append(f"{len(zero_normals)} zero normals replaced by area-weighted face normals")
    return TangentResult(corner_tangents=corner_tangents, normals=normals, report=report)


#: Faces per block of the per-face kernel: large enough to amortise numpy's call overhead,
#: small enough that the float32 temporaries stay in the last-level cache's neighbourhood.
_BLOCK = 131072
_EPS32 = np.float32(np.finfo(np.float32).eps)


def _map_blocks(function, blocks) -> None:
    """Run ``function`` on every block, on up to two threads when there are several blocks."""
    workers = min(len(blocks), _THREADS)
    if workers <= 1:
        for block in blocks:
            function(block)
        return
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=workers) as pool:
        for _ in pool.map(function, blocks):
            pass


_THREADS = max(1, min(2, os.cpu_count() or 1))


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


def weld(mesh: Mesh, corner_tangents: np.ndarray) -> Mesh:
    """Per-vertex tangents from per-corner ones, splitting vertices whose tangents differ.

    mesh: V vertices, F faces. corner_tangents (F,3,4) float32 (from ``compute``). Returns a new
    Mesh with V' >= V vertices and ``tangents`` (V',4) float32: the first V keep their index and
    attributes; each further distinct tangent (xyz or w, compared bit for bit) at a vertex is a
    copy of that vertex appended at the end, and the faces that use it are re-indexed. A vertex
    on a UV mirror line (two handedness values) or on a tangent seam thus becomes two. Vertices
    no face uses keep the fallback tangent ⟂ N with w = +1. Linear: only the corners that differ
    from their vertex's first tangent are grouped by hashing.
    """
    corner_tangents = np.asarray(corner_tangents, dtype=np.float32)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    vertex_count = len(mesh.positions)
    if corner_tangents.shape != (len(faces), 3, 4):
        raise MeshError(f"corner tangents must be ({len(faces)}, 3, 4), not {corner_tangents.shape}",
                        path=mesh.name or "mesh")
    flat = np.ascontiguousarray(corner_tangents.reshape(-1, 4) + np.float32(0.0))
    vertex = faces.ravel()
    # Each vertex takes the tangent of one of its corners; corners that agree bit for bit keep it.
    owner = np.full(vertex_count, -1, np.int64)
    owner[vertex[::-1]] = np.arange(len(vertex) - 1, -1, -1)  # the first corner wins
    normals = np.asarray(mesh.normals, dtype=np.float32)
    tangents = np.empty((vertex_count, 4), np.float32)
    unused = owner < 0
    if unused.any():
        unit = _unit_rows(normals[unused].astype(np.float64))[0]
        unit[~np.isfinite(unit).all(axis=1) | ~(np.abs(unit).sum(axis=1) > 0)] = (0.0, 0.0, 1.0)
        tangents[unused, :3] = orthonormal_tangent(unit)
        tangents[unused, 3] = 1.0
    tangents[~unused] = flat[owner[~unused]]
    bits = flat.view(np.uint32)
    differs = np.flatnonzero(np.any(bits != tangents.view(np.uint32)[vertex], axis=1))
    new_index = vertex.copy()
    source = np.zeros(0, np.int64)
    if len(differs):
        key = np.hstack([vertex[differs].astype(np.uint32)[:, None], bits[differs]])
        ids, count, first = _row_ids(key)
        source = vertex[differs[first]]
        new_index[differs] = vertex_count + ids
        tangents = np.vstack([tangents, flat[differs[first]]])
    notes = list(mesh.notes)
    if len(source):
        notes.append(f"tangents: split {len(np.unique(source))} vertices at tangent or handedness "
                     f"seams ({len(source)} copies added)")
    every = np.concatenate([np.arange(vertex_count), source])
    return replace(
        mesh,
        positions=np.ascontiguousarray(mesh.positions[every]),
        normals=np.ascontiguousarray(mesh.normals[every]),
        uvs=np.ascontiguousarray(mesh.uvs[every]),
        faces=new_index.reshape(-1, 3).astype(np.int32),
        tangents=tangents,
        notes=notes,
    )


def with_tangents(mesh: Mesh, options: TangentOptions = TangentOptions()) -> tuple[Mesh, TangentReport]:
    """``compute`` then ``weld``: the mesh with per-vertex tangents (V',4), and the report.

    If some input normals were zero, the returned mesh carries the replacement normals (the
    tangents are ⟂ to them), and its notes say so.
    """
    result = compute(mesh, options)
    source = mesh
    if len(result.report.zero_normals):
        fixed = mesh.normals.astype(np.float32, copy=True)
        fixed[result.report.zero_normals] = result.normals[result.report.zero_normals]
        source = replace(mesh, normals=fixed, notes=mesh.notes + result.report.notes)
    return weld(source, result.corner_tangents), result.report
