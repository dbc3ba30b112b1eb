"""Per-vertex tangents: MikkTSpace corner for corner by default (glTF's and the bakers' standard).

Per triangle (thesis §2.2, after Gath 2006 and Stehlík 2007), with ``Δp21 = p2 − p1``,
``Δu31 = u3 − u1`` and so on::

    T = (Δv31·Δp21 − Δv21·Δp31) / M        B = (−Δu31·Δp21 + Δu21·Δp31) / M
    M = Δu21·Δv31 − Δu31·Δv21

M is the determinant of the UV Jacobian. The thesis prints ``M = Δu21·Δv31 + Δu31·Δv21``; that
sign is a typo (docs/conventions.md): with ``+`` the tangent points the wrong way on about half the
triangles of a real mesh. ``T = ∂P/∂u`` and ``B = ∂P/∂v`` with v up (the library's UVs); the
shader rebuilds ``B = w·cross(N, T)`` (glTF's rule), w = sign(M).

Per vertex, two modes (docs/tangents.md):

``mikktspace`` (default)
    Mikkelsen's reference mikktspace.c (what npm ``mikktspace``, Blender, Substance, xNormal and
    glTF tooling run), reproduced rule for rule in ``surfmaps.mesh.tangents.mikk``: its weld, its
    degenerate and GROUP_WITH_ANY triangles, its per-vertex groups, its angle weights and its
    DegenEpilogue. A normal map baked against MikkTSpace tangents shows no seam. Where no
    triangle gives MikkTSpace a tangent, it writes its initial space, +X with w = −1 (a corner
    of a zero-UV-area triangle that no group reaches; a vertex used only by degenerate
    triangles), or a zero vector (a group whose contributions vanish). Both become +X made
    ⟂ N (unchanged where +X already is), or Duff et al.'s tangent (2017) where N ∥ X, with
    MikkTSpace's w, so no frame is singular; both are listed as fallback vertices.
``robust``
    ``surfmaps.mesh.tangents.robust``: the same weighting with relative degeneracy thresholds, so
    float32 slivers cannot steer a vertex. For tangents of maps that were not baked against
    MikkTSpace (normal maps this library derives from height maps), not for baked assets.

No tangent is ever zero, NaN or non-unit. ``compute`` works per corner; ``weld`` turns corner
tangents into vertex tangents, splitting vertices at seams; ``primitive_tangents`` does both
for one glTF primitive's arrays.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from surfmaps.errors import MeshError, UsageError
from surfmaps.mesh.meshes import Mesh, area_weighted_normals
from surfmaps.mesh.tangents.common import _row_ids, orthonormal_tangent
from surfmaps.mesh.tangents.common import unit_rows as _unit_rows
from surfmaps.mesh.tangents.mikk import mikktspace
from surfmaps.mesh.tangents.robust import robust_corners

__all__ = ["MODES", "TangentOptions", "TangentReport", "TangentResult", "PrimitiveTangents",
           "compute", "weld", "with_tangents", "primitive_tangents"]

#: The modes.
MODES = ("mikktspace", "robust")
#: An input normal is reported as non-unit when its length is off by more than this.
NORMAL_LENGTH_TOLERANCE = 1e-3
#: The MikkTSpace mode uses a normal as given (as MikkTSpace does) when its length is within
#: this of 1 (float32-normalised data: ~1e-7; NormalTangentMirrorTest: 3.4e-5), else
#: normalises it (and reports it). MikkTSpace's projection v − (n·v)n leaves a component
#: (1 − |n|²)(n̂·v) along n̂, so its tangents are ⟂ N only to that order; ours are the same.
UNIT_AS_GIVEN = NORMAL_LENGTH_TOLERANCE


@dataclass(frozen=True)
class TangentOptions:
    """How tangents are computed.

    mode: "mikktspace" (default; MikkTSpace corner for corner) or "robust" (relative degeneracy
    thresholds; see the module docstring for where each serves).
    """

    mode: str = "mikktspace"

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
# input checks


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


def _fallback_tangents(normals: np.ndarray) -> np.ndarray:
    """+X made ⟂ each unit normal (Gram–Schmidt), or Duff et al.'s tangent where N ∥ X; (k,3) float32."""
    n = np.asarray(normals, np.float64)
    t = np.zeros_like(n)
    t[:, 0] = 1.0
    t -= n[:, :1] * n
    unit, length = _unit_rows(t)
    parallel = length < 1e-3
    if parallel.any():
        unit[parallel] = orthonormal_tangent(n[parallel])
    return unit.astype(np.float32)


def compute(mesh: Mesh, options: TangentOptions = TangentOptions(), *, v_down: bool = False) -> TangentResult:
    """Per-corner tangents (MikkTSpace by default; see the module docstring for the modes).

    mesh: positions (V,3) float32, normals (V,3) (normalised here), uvs (V,2), faces (F,3) int.
    ``v_down``: the UVs are glTF's as stored (v down) rather than the library's (v up); the
    MikkTSpace mode then runs on them unchanged and negates w, as glTF tools do. Returns a
    TangentResult: ``corner_tangents`` (F,3,4) float32, per corner xyz unit and ⟂ the unit
    vertex normal, w = ±1 (bitangent = w·cross(N, T), T = ∂P/∂u, B along ∂P/∂v with v up).
    Vectorised and linear in the mesh apart from sorts (see the modes' modules).
    """
    _validate(mesh)
    faces = np.ascontiguousarray(mesh.faces, dtype=np.int64)
    face_count, vertex_count = len(faces), len(mesh.positions)
    positions = np.asarray(mesh.positions, dtype=np.float32)
    uvs = np.asarray(mesh.uvs, dtype=np.float32)
    normals, zero_normals, non_unit_normals = _repair_normals(mesh, positions, faces)

    if options.mode == "robust":
        if v_down:
            uvs = uvs * np.float32([1, -1])  # exact: the same derivatives with v up
        corner_tangents, fallback, degenerate, orient, reasons, welded_count = robust_corners(
            positions, normals, uvs, faces.astype(np.int32 if vertex_count < 2**31 else np.int64))
        mirrored = int((~degenerate & ~orient).sum())
    else:
        # The weld compares the input normals bit for bit, as MikkTSpace does (replaced ones
        # where they were zero); the projections use the unit normals.
        # Normals within UNIT_AS_GIVEN of unit length are used as given, like MikkTSpace (it
        # projects with v − (n·v)n, |n| unchecked); the others are normalised first.
        weld_normals = np.asarray(mesh.normals, dtype=np.float32)  # read only below
        if len(zero_normals):
            weld_normals = weld_normals.copy()
            weld_normals[zero_normals] = normals[zero_normals]
        length = np.sqrt(np.einsum("ij,ij->i", weld_normals.astype(np.float64), weld_normals))
        as_given = np.abs(length - 1) <= UNIT_AS_GIVEN
        projection_normals = (weld_normals if as_given.all()
                              else np.where(as_given[:, None], weld_normals, normals))
        raw = mikktspace(positions, projection_normals, uvs, faces, weld_normals=weld_normals)
        corner_tangents = raw.tangents
        if v_down:
            corner_tangents[..., 3] *= -1
        fallback = ~raw.framed.ravel()
        flat = corner_tangents.reshape(-1, 4)
        unframed = np.flatnonzero(fallback)  # few: the squared lengths of those only
        if len(unframed):  # MikkTSpace's zero vectors and its initial +X (w = −1), which may
            # lie along N: +X made ⟂ N (the same +X where it already is), w kept
            flat[unframed, :3] = _fallback_tangents(normals[faces.ravel()[unframed]])
        # A group whose vOs lies along the normal: MikkTSpace normalises rounding noise there and
        # may leave the tangent plane; ours is then projected into it (or the fallback).
        check = np.flatnonzero(raw.suspect.ravel())
        if len(check):
            n = normals[faces.ravel()[check]].astype(np.float64)
            t = flat[check, :3].astype(np.float64)
            off = np.abs(np.einsum("ij,ij->i", t, n)) > 1e-5
            if off.any():
                t, n = t[off], n[off]
                t -= np.einsum("ij,ij->i", t, n)[:, None] * n
                unit, length = _unit_rows(t)
                lost = length < 1e-6
                unit[lost] = _fallback_tangents(n[lost])
                flat[check[off], :3] = unit.astype(np.float32)
        degenerate = raw.degenerate | raw.group_with_any
        reasons = {"repeated_vertex": int(raw.degenerate.sum()), "zero_position_area": 0,
                   "zero_uv_area": int(raw.group_with_any.sum())}
        mirrored = int((~degenerate & (raw.orient == v_down)).sum())
        welded_count = raw.welded_count

    report = TangentReport(
        mode=options.mode,
        name=mesh.name,
        triangle_count=face_count,
        vertex_count=vertex_count,
        welded_vertex_count=welded_count,
        mirrored_triangle_count=mirrored,
        degenerate_triangles=np.flatnonzero(degenerate),
        degenerate_reasons=reasons,
        fallback_vertices=np.unique(faces.ravel()[fallback]).astype(np.int64),
        zero_normals=zero_normals,
        non_unit_normals=non_unit_normals,
    )
    if len(zero_normals):
        report.notes.append(f"{len(zero_normals)} zero normals replaced by area-weighted face normals")
    return TangentResult(corner_tangents=corner_tangents, normals=normals, report=report)


def _split(faces: np.ndarray, corner_tangents: np.ndarray, normals: np.ndarray):
    """Vertex tangents from corner tangents: (tangents (V+k,4), source (k,) int64, new_index (3F,)).

    Each vertex takes its first corner's tangent; every further distinct tangent (bit for bit)
    at a vertex becomes a copy of it appended at V + i (source[i] = the vertex copied), and the
    corners using it are re-indexed. Unused vertices get the fallback ⟂ N with w = +1.
    """
    vertex_count = len(normals)
    flat = np.ascontiguousarray(corner_tangents.reshape(-1, 4) + np.float32(0.0))
    vertex = faces.ravel()
    owner = np.full(vertex_count, -1, np.int64)
    owner[vertex[::-1]] = np.arange(len(vertex) - 1, -1, -1)  # the first corner wins
    normals = np.asarray(normals, dtype=np.float32)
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
        source = vertex[differs[first]].astype(np.int64)
        new_index[differs] = vertex_count + ids
        tangents = np.vstack([tangents, flat[differs[first]]])
    return tangents, source, new_index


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
    if corner_tangents.shape != (len(faces), 3, 4):
        raise MeshError(f"corner tangents must be ({len(faces)}, 3, 4), not {corner_tangents.shape}",
                        path=mesh.name or "mesh")
    tangents, source, new_index = _split(faces, corner_tangents, mesh.normals)
    notes = list(mesh.notes)
    if len(source):
        notes.append(f"tangents: split {len(np.unique(source))} vertices at tangent or handedness "
                     f"seams ({len(source)} copies added)")
    every = np.concatenate([np.arange(len(mesh.positions)), source])
    return replace(
        mesh,
        positions=np.ascontiguousarray(mesh.positions[every]),
        normals=np.ascontiguousarray(mesh.normals[every]),
        uvs=np.ascontiguousarray(mesh.uvs[every]),
        faces=new_index.reshape(-1, 3).astype(np.int32),
        tangents=tangents,
        notes=notes,
    )


@dataclass
class PrimitiveTangents:
    """Tangents of one glTF primitive (``primitive_tangents``).

    tangents (V+k, 4) float32: rows 0..V−1 belong to the primitive's own vertices (xyz unit,
    w = ±1 in glTF's convention); row V+i to a copy of vertex ``copies[i]`` (k ≥ 0; k = 0 unless
    some vertex needs two tangents: a UV mirror line or a MikkTSpace tangent seam through a
    shared vertex). indices (3F,) int64: the triangle list re-indexed to use the copies (equal
    to the input where k = 0). report: a TangentReport.
    """

    tangents: np.ndarray
    copies: np.ndarray
    indices: np.ndarray
    report: TangentReport


def primitive_tangents(positions, normals, texcoords, indices=None,
                       options: TangentOptions = TangentOptions(), *, v_down: bool = True,
                       name: str = "primitive") -> PrimitiveTangents:
    """MikkTSpace (by default) tangents for one triangle primitive's arrays.

    positions (V,3), normals (V,3), texcoords (V,2) float32; indices (3F,) int or None
    (non-indexed: 0..V−1). ``v_down`` (default True): texcoords are glTF's as stored (v down),
    and w comes back in glTF's convention (MikkTSpace on the stored values, w negated, as glTF
    tools do); False for v-up UVs. Returns PrimitiveTangents. Raises MeshError (naming
    ``name``) on bad arrays.
    """
    positions = np.asarray(positions, np.float32)
    count = len(positions)
    flat = np.arange(count, dtype=np.int64) if indices is None else np.asarray(indices).astype(np.int64).ravel()
    if len(flat) % 3:
        raise MeshError(f"{len(flat)} indices are not a whole number of triangles", path=name)
    mesh = Mesh(positions=positions, normals=np.asarray(normals, np.float32),
                uvs=np.asarray(texcoords, np.float32), faces=flat.reshape(-1, 3), name=name)
    result = compute(mesh, options, v_down=v_down)
    tangents, copies, new_index = _split(mesh.faces.astype(np.int64), result.corner_tangents,
                                         result.normals)
    return PrimitiveTangents(tangents=tangents, copies=copies, indices=new_index, report=result.report)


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
