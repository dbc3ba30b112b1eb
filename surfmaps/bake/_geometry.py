"""Mesh inputs of a bake: primitives, mesh files, tangents and UV bounds.

The real implementations live in surfmaps.primitives, surfmaps.meshes.load, surfmaps.tangents
and surfmaps.silhouette. Until those modules exist (or when they fail to import) the small
fallbacks below stand in, so a bake runs end to end; each fallback follows the same contract
(conventions.md: UVs v up, tangent (V, 4) with w = ±1, bitangent = w·cross(N, T)).
"""

from __future__ import annotations

import importlib

import numpy as np

from surfmaps.errors import MeshError
from surfmaps.meshes import Mesh


def _optional(name: str):
    try:
        return importlib.import_module(name)
    except ImportError:
        return None


def primitive(name: str) -> Mesh:
    """A built-in mesh: "quad" (1×1 in XY, facing +Z), "cube", "cylinder" or "sphere"."""
    module = _optional("surfmaps.primitives")
    function = {"quad": "quad", "cube": "cube", "cylinder": "cylinder", "sphere": "uv_sphere"}[name]
    if module is not None and hasattr(module, function):
        mesh = getattr(module, function)()
    else:
        mesh = {"quad": _quad, "cube": _cube, "cylinder": _cylinder, "sphere": _sphere}[name]()
    mesh.name = mesh.name or name
    return mesh


def load_meshes(path: str) -> list[Mesh]:
    """Every triangle mesh of a mesh file (surfmaps.meshes.load)."""
    module = _optional("surfmaps.meshes")
    if module is None or not hasattr(module, "load"):
        raise MeshError("mesh files need surfmaps.meshes.load, which is not available yet",
                        path=path)
    return list(module.load(path))


def with_tangents(mesh: Mesh) -> tuple[Mesh, object]:
    """``mesh`` with per-vertex tangents (V, 4), and the generator's report (or None)."""
    module = _optional("surfmaps.tangents")
    if module is not None and hasattr(module, "with_tangents"):
        options = module.TangentOptions() if hasattr(module, "TangentOptions") else None
        result = module.with_tangents(mesh, options) if options is not None \
            else module.with_tangents(mesh)
        return result if isinstance(result, tuple) else (result, None)
    if mesh.tangents is not None:
        return mesh, None
    return _fallback_tangents(mesh), None


def binormals(normals: np.ndarray, tangents: np.ndarray) -> np.ndarray:
    """B = w · cross(N, T), (V, 3) float32."""
    module = _optional("surfmaps.tangents")
    if module is not None and hasattr(module, "binormals"):
        return np.asarray(module.binormals(normals, tangents), dtype=np.float32)
    return (tangents[:, 3:4] * np.cross(normals, tangents[:, :3])).astype(np.float32)


def uv_bounds(mesh: Mesh) -> tuple[float, float, float, float]:
    """(umin, umax, vmin, vmax) of the whole mesh, library v-up convention (thesis 3.2)."""
    module = _optional("surfmaps.silhouette")
    if module is not None and hasattr(module, "uv_bounds"):
        bounds = module.uv_bounds(mesh)
        return tuple(float(x) for x in (bounds.as_vec4() if hasattr(bounds, "as_vec4")
                                        else bounds))
    uv = np.asarray(mesh.uvs, dtype=np.float64)
    return (float(uv[:, 0].min()), float(uv[:, 0].max()),
            float(uv[:, 1].min()), float(uv[:, 1].max()))


# ------------------------------------------------------------------------------------------
# Fallbacks.

def _mesh(name, positions, normals, uvs, faces) -> Mesh:
    return Mesh(positions=np.asarray(positions, np.float32),
                normals=np.asarray(normals, np.float32), uvs=np.asarray(uvs, np.float32),
                faces=np.asarray(faces, np.int32), name=name)


def _quad() -> Mesh:
    positions = [(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)]
    return _mesh("quad", positions, [(0, 0, 1)] * 4, [(0, 0), (1, 0), (1, 1), (0, 1)],
                 [(0, 1, 2), (0, 2, 3)])


def _cube() -> Mesh:
    positions, normals, uvs, faces = [], [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = np.zeros(3)
            n[axis] = sign
            u = np.zeros(3)
            u[(axis + 1) % 3] = 1.0
            v = np.cross(n, u)
            base = len(positions)
            for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                positions.append(0.5 * n + (du - 0.5) * u + (dv - 0.5) * v)
                normals.append(n)
                uvs.append((du, dv))
            faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return _mesh("cube", positions, normals, uvs, faces)


def _cylinder(segments: int = 32, radius: float = 0.5, height: float = 1.0) -> Mesh:
    angles = np.linspace(0.0, 2 * np.pi, segments + 1)
    positions, normals, uvs, faces = [], [], [], []
    for i, a in enumerate(angles):
        for j, z in enumerate((-height / 2, height / 2)):
            positions.append((radius * np.cos(a), radius * np.sin(a), z))
            normals.append((np.cos(a), np.sin(a), 0.0))
            uvs.append((i / segments, float(j)))
    for i in range(segments):
        a, b, c, d = 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1
        faces += [(a, b, c), (a, c, d)]
    return _mesh("cylinder", positions, normals, uvs, faces)


def _sphere(rings: int = 16, segments: int = 32, radius: float = 0.5) -> Mesh:
    positions, normals, uvs, faces = [], [], [], []
    for r in range(rings + 1):
        theta = np.pi * r / rings
        for s in range(segments + 1):
            phi = 2 * np.pi * s / segments
            n = (np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), -np.cos(theta))
            positions.append(tuple(radius * x for x in n))
            normals.append(n)
            uvs.append((s / segments, r / rings))
    width = segments + 1
    for r in range(rings):
        for s in range(segments):
            a, b = r * width + s, r * width + s + 1
            c, d = a + width, b + width
            if r > 0:
                faces.append((a, b, d))
            if r < rings - 1:
                faces.append((a, d, c))
    return _mesh("sphere", positions, normals, uvs, faces)


def _fallback_tangents(mesh: Mesh) -> Mesh:
    """Per-vertex tangents: UV-Jacobian per triangle (determinant M = Δu21·Δv31 − Δu31·Δv21,
    conventions.md), summed per vertex, Gram-Schmidt against N, w from the bitangent side."""
    p, n, uv, f = mesh.positions.astype(np.float64), mesh.normals.astype(np.float64), \
        mesh.uvs.astype(np.float64), mesh.faces
    dp21, dp31 = p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]]
    duv21, duv31 = uv[f[:, 1]] - uv[f[:, 0]], uv[f[:, 2]] - uv[f[:, 0]]
    det = duv21[:, 0] * duv31[:, 1] - duv31[:, 0] * duv21[:, 1]
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)[:, None]
    t = (duv31[:, 1:2] * dp21 - duv21[:, 1:2] * dp31) * inv
    b = (-duv31[:, 0:1] * dp21 + duv21[:, 0:1] * dp31) * inv
    tan, bit = np.zeros_like(p), np.zeros_like(p)
    for corner in range(3):
        np.add.at(tan, f[:, corner], t)
        np.add.at(bit, f[:, corner], b)
    tan -= n * np.sum(n * tan, axis=1, keepdims=True)
    length = np.linalg.norm(tan, axis=1, keepdims=True)
    bad = length[:, 0] < 1e-12
    if bad.any():  # no UV gradient: any unit vector ⟂ N
        helper = np.where(np.abs(n[bad, 0:1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]])
        tan[bad] = helper - n[bad] * np.sum(n[bad] * helper, axis=1, keepdims=True)
        length[bad] = np.linalg.norm(tan[bad], axis=1, keepdims=True)
    tan /= length
    w = np.where(np.sum(np.cross(n, tan) * bit, axis=1) < 0.0, -1.0, 1.0)
    mesh.tangents = np.hstack([tan, w[:, None]]).astype(np.float32)
    return mesh
