"""Silhouette UV bounds: the thesis' vec4 (Umin, Umax, Vmin, Vmax) of a mesh's extreme vertices.

Parallax occlusion mapping with silhouettes (thesis 3.2) discards a fragment whose shifted UV
leaves the UV rectangle the surface covers. That rectangle is the min/max of the UVs of the
vertices the triangles use, per mesh, per material (union of the primitives that share it) or per
connected UV island (a tighter test where one mesh holds several charts).

All bounds are in the library's UV space: v up (docs/conventions.md). A glTF writer converts with
``as_gltf_vec4`` (v_gltf = 1 − v, so the v range flips and swaps). UVs outside [0, 1] (a tiling
texture) are kept as they are, unwrapped, and flagged: a shader must then compare the unwrapped,
un-``fract``-ed UV against them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from surfmaps.errors import MeshError, UsageError
from surfmaps.mesh.meshes import Mesh
from surfmaps.mesh.tangents.common import weld_ids

#: UVs within this distance outside [0, 1] still count as inside (float noise at the borders).
UNIT_TOLERANCE = 1e-6


@dataclass(frozen=True)
class UVBounds:
    """The UV rectangle of a set of triangles, library v-up UV units.

    umin ≤ umax, vmin ≤ vmax; name: what it covers (mesh, material or island); triangle_count:
    triangles inside; outside_unit: some UV leaves [0, 1] (tiling), with ``tiles`` (nu, nv) the
    number of unit tiles the rectangle touches along u and v; notes: human explanations.
    """

    umin: float
    umax: float
    vmin: float
    vmax: float
    name: str = ""
    triangle_count: int = 0
    outside_unit: bool = False
    tiles: tuple[int, int] = (1, 1)
    notes: tuple[str, ...] = field(default_factory=tuple)

    def as_vec4(self) -> np.ndarray:
        """(Umin, Umax, Vmin, Vmax) float32, v up: the thesis' uniform."""
        return np.array([self.umin, self.umax, self.vmin, self.vmax], np.float32)

    def as_gltf_vec4(self) -> np.ndarray:
        """(Umin, Umax, Vmin, Vmax) float32 in glTF's v-down UVs: (umin, umax, 1 − vmax, 1 − vmin)."""
        return np.array([self.umin, self.umax, 1 - self.vmax, 1 - self.vmin], np.float32)

    def contains(self, uvs: np.ndarray) -> np.ndarray:
        """Whether each UV (N,2), v up, lies inside the rectangle (borders included)."""
        uvs = np.asarray(uvs)
        return ((uvs[:, 0] >= self.umin) & (uvs[:, 0] <= self.umax)
                & (uvs[:, 1] >= self.vmin) & (uvs[:, 1] <= self.vmax))

    def as_dict(self) -> dict:
        return {"name": self.name, "umin": self.umin, "umax": self.umax, "vmin": self.vmin,
                "vmax": self.vmax, "triangles": self.triangle_count,
                "outside_unit": self.outside_unit, "tiles": list(self.tiles),
                "notes": list(self.notes)}


def _make(uv_min: np.ndarray, uv_max: np.ndarray, name: str, triangles: int) -> UVBounds:
    umin, vmin = (float(x) for x in uv_min)
    umax, vmax = (float(x) for x in uv_max)
    outside = (umin < -UNIT_TOLERANCE or vmin < -UNIT_TOLERANCE
               or umax > 1 + UNIT_TOLERANCE or vmax > 1 + UNIT_TOLERANCE)
    tiles = (1, 1)
    notes: tuple[str, ...] = ()
    if outside:
        def span(lo, hi):
            return max(1, math.ceil(hi - UNIT_TOLERANCE) - math.floor(lo + UNIT_TOLERANCE))

        tiles = (span(umin, umax), span(vmin, vmax))
        notes = (f"UVs leave [0, 1] (u {umin:.6g}..{umax:.6g}, v {vmin:.6g}..{vmax:.6g}, "
                 f"{tiles[0]}×{tiles[1]} tiles): a tiling texture; these bounds are in unwrapped "
                 "UV units, so the silhouette test must compare the UV before any fract/wrap",)
    return UVBounds(umin, umax, vmin, vmax, name=name, triangle_count=int(triangles),
                    outside_unit=outside, tiles=tiles, notes=notes)


def used_uv_range(uvs: np.ndarray, faces: np.ndarray, name: str = "mesh"
                  ) -> tuple[np.ndarray, np.ndarray]:
    """The silhouette rule (thesis 3.2, per mesh): (min, max) as (2,) float64 over the UVs
    that the triangles use; vertices no triangle uses are ignored. uvs (V, 2) in either v
    convention (the result is in the same one), faces (F, 3) indices. MeshError naming
    ``name`` when there is no triangle."""
    faces = np.asarray(faces)
    if faces.size == 0:
        raise MeshError("no triangles: UV bounds need at least one", path=name)
    uvs = np.asarray(uvs, dtype=np.float64)
    used = np.zeros(len(uvs), bool)
    used[faces.ravel()] = True
    return uvs[used].min(axis=0), uvs[used].max(axis=0)


def uv_bounds(mesh: Mesh) -> UVBounds:
    """Bounds of every UV the mesh's triangles use (``used_uv_range``): what the bake writes,
    the preview draws with and validation checks against.

    mesh.uvs (V,2) v up, mesh.faces (F,3). Returns UVBounds named after the mesh; raises
    MeshError for a mesh without triangles.
    """
    low, high = used_uv_range(mesh.uvs, mesh.faces, mesh.name or "mesh")
    return _make(low, high, mesh.name, len(mesh.faces))


def mesh_bounds(meshes: list[Mesh]) -> list[UVBounds]:
    """``uv_bounds`` of each mesh (each glTF primitive, OBJ group...), in order."""
    return [uv_bounds(mesh) for mesh in meshes]


def material_bounds(meshes: list[Mesh]) -> list[UVBounds]:
    """One UVBounds per material: the union over the meshes (primitives) that use it.

    Meshes without a material are grouped under the name "(no material)". Order: first use.
    """
    groups: dict[str, list[UVBounds]] = {}
    for mesh in meshes:
        groups.setdefault(mesh.material or "(no material)", []).append(uv_bounds(mesh))
    result = []
    for name, parts in groups.items():
        lo = np.min([[b.umin, b.vmin] for b in parts], axis=0)
        hi = np.max([[b.umax, b.vmax] for b in parts], axis=0)
        result.append(_make(lo, hi, name, sum(b.triangle_count for b in parts)))
    return result


def island_labels(mesh: Mesh) -> tuple[np.ndarray, int]:
    """The connected UV island (chart) of each triangle.

    Two triangles are in one island when they share an edge whose two end vertices have the same
    position AND the same UV on both sides (bit-equal): a UV seam (same positions, different
    UVs) separates islands, a hard normal edge (same positions and UVs, different normals) does
    not, and charts touching at a single point stay apart. Returns (labels (F,) int64 in [0, n),
    n), islands numbered in order of their first triangle. Vectorised: one weld, one sort of the
    edges, scipy's connected components.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    faces = np.asarray(mesh.faces, dtype=np.int64)
    face_count = len(faces)
    welded, count = weld_ids(mesh.positions, mesh.uvs)
    wf = faces if welded is None else welded[faces]
    a = wf.ravel()
    b = wf[:, [1, 2, 0]].ravel()
    edge = np.minimum(a, b) * count + np.maximum(a, b)
    owner = np.repeat(np.arange(face_count), 3)
    order = np.argsort(edge, kind="stable")
    shared = np.flatnonzero(edge[order][1:] == edge[order][:-1])
    rows, cols = owner[order][shared], owner[order][shared + 1]
    graph = coo_matrix((np.ones(len(rows), np.int8), (rows, cols)), shape=(face_count, face_count))
    _, label = connected_components(graph, directed=False)
    _, first, inverse = np.unique(label, return_index=True, return_inverse=True)
    rank = np.empty(len(first), np.int64)
    rank[np.argsort(first, kind="stable")] = np.arange(len(first))
    return rank[inverse.ravel()], len(first)


def island_bounds(mesh: Mesh) -> list[UVBounds]:
    """UVBounds of each connected UV island (see ``island_labels``), in order of first triangle.

    Named "<mesh> island K". Vectorised: one sort of the corners by island, then reduceat.
    """
    faces = np.asarray(mesh.faces, dtype=np.int64)
    if faces.size == 0:
        raise MeshError("no triangles: UV bounds need at least one", path=mesh.name or "mesh")
    labels, count = island_labels(mesh)
    corner_label = np.repeat(labels, 3)
    order = np.argsort(corner_label, kind="stable")
    uv = np.asarray(mesh.uvs, dtype=np.float64)[faces.ravel()[order]]
    starts = np.flatnonzero(np.concatenate([[True], np.diff(corner_label[order]) != 0]))
    lo = np.minimum.reduceat(uv, starts, axis=0)
    hi = np.maximum.reduceat(uv, starts, axis=0)
    triangles = np.bincount(labels, minlength=count)
    prefix = mesh.name or "mesh"
    return [_make(lo[k], hi[k], f"{prefix} island {k}", triangles[k]) for k in range(count)]


def bounds(meshes: list[Mesh], per: str = "mesh") -> list[UVBounds]:
    """Bounds per "mesh", "material" or "island" (islands of every mesh, in mesh order)."""
    if per == "mesh":
        return mesh_bounds(meshes)
    if per == "material":
        return material_bounds(meshes)
    if per == "island":
        return [b for mesh in meshes for b in island_bounds(mesh)]
    raise UsageError(f"per: expected mesh, material or island, not {per!r}")
