"""Meshes: the small ``Mesh`` record every module shares, and loading through trimesh/pygltflib.

UVs are stored in the library's v-up convention (conventions.md): glTF's v is flipped on read and
on write, nowhere else.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Mesh:
    """One triangle mesh (one glTF primitive).

    positions (V, 3) float32; normals (V, 3) float32 unit; uvs (V, 2) float32, v up;
    faces (F, 3) int32 indices into the vertex arrays; name: source name (file, primitive);
    material: the source's material name, if any. tangents (V, 4) float32 (xyz unit ⟂ normal,
    w = ±1, bitangent = w·cross(N, T)) when computed or read.
    """

    positions: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray
    faces: np.ndarray
    name: str = ""
    material: str | None = None
    tangents: np.ndarray | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def vertex_count(self) -> int:
        return len(self.positions)

    @property
    def triangle_count(self) -> int:
        return len(self.faces)
