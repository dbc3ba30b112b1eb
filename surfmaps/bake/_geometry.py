"""Mesh inputs of a bake: primitives, mesh files, tangents and UV bounds, by name.

Thin adapters over surfmaps.mesh.primitives, surfmaps.mesh.meshes, surfmaps.mesh.tangents and
surfmaps.mesh.silhouette (docs/conventions.md: UVs v up, tangent (V, 4) with w = ±1,
bitangent = w·cross(N, T)).
"""

from __future__ import annotations

import numpy as np

from surfmaps.mesh import meshes, primitives, scene_graph, silhouette, tangents
from surfmaps.mesh.meshes import Mesh


def primitive(name: str) -> Mesh:
    """A built-in mesh: "quad", "cube", "cylinder" or "sphere" (see surfmaps.mesh.primitives)."""
    mesh = primitives.BUILDERS[name]()
    mesh.name = mesh.name or name
    return mesh


def load_placed(path: str, policy=None) -> list[meshes.PlacedMesh]:
    """Every mesh of a mesh file with its world matrix from the file's node hierarchy
    (surfmaps.mesh.meshes.load_placed; policy: the surfmaps.files.resources.ResourcePolicy its glTF
    buffers must satisfy, default from ``path``)."""
    return meshes.load_placed(path, policy=policy)


def placed(mesh: Mesh, matrix: np.ndarray) -> Mesh:
    """``mesh`` with its vertices moved by the (4, 4) affine ``matrix``: positions by it,
    normals by its inverse transpose (re-normalised; surfmaps.mesh.scene_graph), file tangents
    dropped (the bake recomputes them on the placed geometry); a mirroring matrix (det < 0)
    reverses the winding so front faces stay counter-clockwise. The identity returns
    ``mesh`` itself. A singular matrix (a zero scale) is refused by the scene loader."""
    matrix = np.asarray(matrix, dtype=np.float64)
    if np.array_equal(matrix, np.eye(4)):
        return mesh
    faces = np.asarray(mesh.faces)
    if np.linalg.det(matrix[:3, :3]) < 0:
        faces = faces[:, ::-1]
    return Mesh(positions=scene_graph.transform_points(matrix, mesh.positions).astype(np.float32),
                normals=scene_graph.transform_directions(matrix, mesh.normals, normals=True
                                                         ).astype(np.float32),
                uvs=mesh.uvs, faces=np.ascontiguousarray(faces, dtype=np.int32), name=mesh.name,
                material=mesh.material, tangents=None,
                notes=[*mesh.notes, "placed by its node transforms"])


def with_tangents(mesh: Mesh) -> tuple[Mesh, object]:
    """``mesh`` welded with per-vertex tangents (V, 4), and the generator's report."""
    return tangents.with_tangents(mesh, tangents.TangentOptions())


def uv_bounds(mesh: Mesh) -> tuple[float, float, float, float]:
    """(umin, umax, vmin, vmax) of the whole mesh, library v-up convention (thesis 3.2)."""
    return tuple(float(x) for x in silhouette.uv_bounds(mesh).as_vec4())
