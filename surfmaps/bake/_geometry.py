"""Mesh inputs of a bake: primitives, mesh files, tangents and UV bounds, by name.

Thin adapters over surfmaps.primitives, surfmaps.meshes, surfmaps.tangents and
surfmaps.silhouette (conventions.md: UVs v up, tangent (V, 4) with w = ±1,
bitangent = w·cross(N, T)).
"""

from __future__ import annotations

import numpy as np

from surfmaps import meshes, primitives, silhouette, tangents
from surfmaps.meshes import Mesh



def primitive(name: str) -> Mesh:
    """A built-in mesh: "quad", "cube", "cylinder" or "sphere" (see surfmaps.primitives)."""
    mesh = primitives.BUILDERS[name]()
    mesh.name = mesh.name or name
    return mesh


def load_meshes(path: str, policy=None) -> list[Mesh]:
    """Every triangle mesh of a mesh file (surfmaps.meshes.load; policy: the
    surfmaps.resources.ResourcePolicy its glTF buffers must satisfy, default from ``path``)."""
    return list(meshes.load(path, policy=policy))


def with_tangents(mesh: Mesh) -> tuple[Mesh, object]:
    """``mesh`` welded with per-vertex tangents (V, 4), and the generator's report."""
    return tangents.with_tangents(mesh, tangents.TangentOptions())


def binormals(normals: np.ndarray, tangent_array: np.ndarray) -> np.ndarray:
    """B = w · cross(N, T), (V, 3) float32."""
    return meshes.binormals(normals, tangent_array)


def uv_bounds(mesh: Mesh) -> tuple[float, float, float, float]:
    """(umin, umax, vmin, vmax) of the whole mesh, library v-up convention (thesis 3.2)."""
    return tuple(float(x) for x in silhouette.uv_bounds(mesh).as_vec4())
