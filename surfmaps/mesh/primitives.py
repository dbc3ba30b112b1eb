"""Analytic test meshes: quad, cube, cylinder and UV sphere, built in code.

Every primitive is centred at the origin, about 2 units across, with unit normals and v-up UVs in
[0, 1] (docs/conventions.md). UV seams are real seams: vertices on a seam are duplicated, one copy per
side, so positions repeat where UVs jump. Triangles wind counter-clockwise seen from outside, and
the UV mapping preserves orientation, so every tangent frame is right-handed (w = +1): the front
(+Z side) of each primitive has its tangent along +X and its bitangent along +Y, like the quad.
Curved primitives use +Y as their axis (glTF is y-up).
"""

from __future__ import annotations

import numpy as np

from surfmaps.mesh.meshes import Mesh


def _mesh(positions, normals, uvs, faces, name) -> Mesh:
    return Mesh(
        positions=np.ascontiguousarray(positions, dtype=np.float32),
        normals=np.ascontiguousarray(normals, dtype=np.float32),
        uvs=np.ascontiguousarray(uvs, dtype=np.float32),
        faces=np.ascontiguousarray(faces, dtype=np.int32),
        name=name,
    )


def quad() -> Mesh:
    """A 2×2 square in the XY plane facing +Z: 4 vertices, 2 triangles.

    u runs along +X and v along +Y, so its tangent is +X with w = +1 and its bitangent +Y.
    """
    positions = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]
    normals = [[0, 0, 1]] * 4
    uvs = [[0, 0], [1, 0], [1, 1], [0, 1]]
    return _mesh(positions, normals, uvs, [[0, 1, 2], [0, 2, 3]], "quad")


#: Cube faces as (normal, u axis, v axis) with cross(u, v) = normal, so UVs keep orientation.
_CUBE_FACES = np.array([
    [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
    [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
    [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
    [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
], dtype=np.float64)


def cube() -> Mesh:
    """A 2×2×2 cube (±1 on each axis): 24 vertices (4 per face, split at every edge), 12 triangles.

    Each face maps the whole UV square [0, 1]², with tangent = its u axis and w = +1; the +Z face
    has tangent +X and bitangent +Y.
    """
    corners = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64)  # (u, v) per face
    normal, u_axis, v_axis = _CUBE_FACES[:, 0], _CUBE_FACES[:, 1], _CUBE_FACES[:, 2]
    s = corners * 2 - 1  # (4, 2) in [-1, 1]
    positions = (normal[:, None] + s[None, :, :1] * u_axis[:, None] + s[None, :, 1:] * v_axis[:, None])
    normals = np.repeat(normal[:, None], 4, axis=1)
    uvs = np.broadcast_to(corners, (6, 4, 2))
    base = (np.arange(6) * 4)[:, None, None]
    faces = (base + np.array([[0, 1, 2], [0, 2, 3]])).reshape(-1, 3)
    return _mesh(positions.reshape(-1, 3), normals.reshape(-1, 3), uvs.reshape(-1, 2), faces, "cube")


def _grid_faces(rows: int, cols: int) -> np.ndarray:
    """Two CCW (in UV) triangles per cell of a (rows+1)×(cols+1) vertex grid whose row r+1 lies
    below row r in v. Returns (rows·cols, 2, 3) int64: [lower triangle, upper triangle]."""
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    top_left = r * (cols + 1) + c
    top_right = top_left + 1
    bottom_left = top_left + (cols + 1)
    bottom_right = bottom_left + 1
    lower = np.stack([bottom_left, bottom_right, top_right], -1)
    upper = np.stack([bottom_left, top_right, top_left], -1)
    return np.stack([lower, upper], -2).reshape(rows * cols, 2, 3)


def cylinder(segments: int = 32) -> Mesh:
    """A closed cylinder of radius 1 and height 2 around +Y, with flat caps.

    Side: (segments+1)·2 vertices (the u = 0/1 seam at the front-back line is duplicated), u around
    the axis (angle θ = 2πu, point (sin θ, y, cos θ), so u increases toward +X at the front) and
    v = (y + 1)/2. Caps: a planar projection of the disk into [0, 1]², one centre vertex and
    segments+1 rim vertices each, split from the side (hard edge). segments >= 3.
    """
    if segments < 3:
        raise ValueError(f"segments: a cylinder needs at least 3, not {segments}")
    u = np.arange(segments + 1) / segments
    theta = 2 * np.pi * u
    sin, cos = np.sin(theta), np.cos(theta)
    ys = np.array([1.0, -1.0])  # row 0 top (v = 1), row 1 bottom (v = 0)
    side_p = np.stack([np.broadcast_to(sin, (2, segments + 1)),
                       np.broadcast_to(ys[:, None], (2, segments + 1)),
                       np.broadcast_to(cos, (2, segments + 1))], -1).reshape(-1, 3)
    side_n = side_p * np.array([1.0, 0.0, 1.0])
    side_uv = np.stack(np.broadcast_arrays(u[None, :], (ys[:, None] + 1) / 2), -1).reshape(-1, 2)
    side_f = _grid_faces(1, segments).reshape(-1, 3)

    parts_p, parts_n, parts_uv, parts_f = [side_p], [side_n], [side_uv], [side_f]
    offset = len(side_p)
    k = np.arange(segments)
    for y in (1.0, -1.0):
        rim = np.stack([sin, np.full_like(sin, y), cos], -1)
        p = np.vstack([[0.0, y, 0.0], rim])
        n = np.broadcast_to([0.0, y, 0.0], p.shape)
        # Top cap seen from above: +X right, -Z up in UV; bottom cap seen from below: +X right, +Z up.
        uv = np.stack([0.5 + p[:, 0] / 2, 0.5 - y * p[:, 2] / 2], -1)
        if y > 0:
            f = np.stack([np.zeros(segments, int), 1 + k, 2 + k], -1)
        else:
            f = np.stack([np.zeros(segments, int), 2 + k, 1 + k], -1)
        parts_p.append(p), parts_n.append(n), parts_uv.append(uv), parts_f.append(f + offset)
        offset += len(p)
    return _mesh(np.vstack(parts_p), np.vstack(parts_n), np.vstack(parts_uv),
                 np.vstack(parts_f), f"cylinder{segments}")


def uv_sphere(rings: int = 32, segments: int = 64) -> Mesh:
    """A unit sphere (radius 1, poles on ±Y) as a latitude/longitude grid.

    (rings+1)·(segments+1) vertices: u = θ/2π around the axis (point (sin φ sin θ, cos φ,
    sin φ cos θ)), v = 1 − φ/π from the south pole (v = 0) to the north pole (v = 1). The u = 0/1
    seam is duplicated; each pole is one vertex per segment (u at the segment's centre), so every
    triangle has a proper UV footprint. 2·segments·(rings−1) triangles: rings=501, segments=1000
    gives exactly 1 000 000. rings >= 2, segments >= 3.
    """
    if rings < 2 or segments < 3:
        raise ValueError(f"rings >= 2 and segments >= 3 needed, not rings={rings}, segments={segments}")
    u = np.arange(segments + 1) / segments
    v = 1 - np.arange(rings + 1) / rings
    uu, vv = np.meshgrid(u, v)  # (rings+1, segments+1), row 0 = north pole
    # Pole vertices take the centre u of the one triangle they belong to.
    uu[0, :-1] += 0.5 / segments
    uu[-1, :-1] += 0.5 / segments
    theta = 2 * np.pi * uu
    phi = np.pi * (1 - vv)
    positions = np.stack([np.sin(phi) * np.sin(theta), np.cos(phi), np.sin(phi) * np.cos(theta)], -1)
    positions = positions.reshape(-1, 3)
    positions[:segments + 1] = [0.0, 1.0, 0.0]
    positions[-(segments + 1):] = [0.0, -1.0, 0.0]
    normals = positions / np.linalg.norm(positions, axis=1, keepdims=True)
    uvs = np.stack([uu, vv], -1).reshape(-1, 2)

    cells = _grid_faces(rings, segments).reshape(rings, segments, 2, 3)
    top = cells[0, :, 0]         # lower triangle of the top band: (row 1 i, row 1 i+1, pole i)
    top = np.stack([top[:, 0], top[:, 1], top[:, 2] - 1], -1)
    bottom = cells[-1, :, 1]     # upper triangle of the bottom band: (pole i, row i+1, row i)
    middle = cells[1:-1].reshape(-1, 3)
    faces = np.vstack([top, middle, bottom])
    return _mesh(positions, normals, uvs, faces, f"uv_sphere{rings}x{segments}")


#: The built-in meshes by the name a scene (or ``--mesh``) gives them: the one list of
#: primitive names (surfmaps.material.records.PRIMITIVES is this tuple).
BUILDERS = {"quad": quad, "cube": cube, "cylinder": cylinder, "sphere": uv_sphere}
NAMES = tuple(BUILDERS)


def flat_quad(half_size: float = 1.0) -> Mesh:
    """The preview/validation quad: z = 0, x, y in [-half_size, half_size], uv in [0, 1]²
    (u along +x, v along +y, v up), normal +z, tangent (1, 0, 0, w = +1). Two triangles."""
    s = float(half_size)
    positions = np.array([[-s, -s, 0], [s, -s, 0], [s, s, 0], [-s, s, 0]], dtype=np.float32)
    uvs = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float32)
    normals = np.tile(np.float32([0, 0, 1]), (4, 1))
    tangents = np.tile(np.float32([1, 0, 0, 1]), (4, 1))
    faces = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
    return Mesh(positions=positions, normals=normals, uvs=uvs, faces=faces, name="flat_quad",
                tangents=tangents)
