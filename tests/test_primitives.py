"""Built-in meshes: shapes, unit normals, v-up UVs in [0, 1], real seams, orientation."""

from __future__ import annotations

import numpy as np
import pytest

from surfmaps.mesh import primitives, tangents

ALL = [primitives.quad(), primitives.cube(), primitives.cylinder(), primitives.cylinder(5),
       primitives.uv_sphere(), primitives.uv_sphere(3, 4)]


@pytest.mark.parametrize("mesh", ALL, ids=lambda m: m.name)
def test_contract(mesh):
    assert mesh.positions.dtype == mesh.normals.dtype == mesh.uvs.dtype == np.float32
    assert mesh.faces.dtype == np.int32 and mesh.faces.shape[1] == 3
    assert mesh.positions.shape == mesh.normals.shape == (mesh.vertex_count, 3)
    assert mesh.uvs.shape == (mesh.vertex_count, 2)
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1, atol=1e-6)
    assert mesh.uvs.min() >= 0 and mesh.uvs.max() <= 1
    lo, hi = mesh.positions.min(0), mesh.positions.max(0)
    # An odd polygon (cylinder(5)) is centred on its axis, not on its bounding box.
    np.testing.assert_allclose((lo + hi) / 2, 0, atol=0.2 if mesh.name == "cylinder5" else 1e-6)
    np.testing.assert_allclose((lo[1] + hi[1]) / 2, 0, atol=1e-6)
    assert 1.9 < (hi - lo).max() <= 2.0 + 1e-6
    assert mesh.faces.min() >= 0 and mesh.faces.max() < mesh.vertex_count


@pytest.mark.parametrize("mesh", ALL, ids=lambda m: m.name)
def test_winding_faces_outward_and_uv_map_keeps_orientation(mesh):
    p = mesh.positions[mesh.faces].astype(np.float64)
    geometric = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert np.all(np.einsum("ij,ij->i", geometric, mesh.normals[mesh.faces].mean(1)) > 0)
    uv = mesh.uvs[mesh.faces].astype(np.float64)
    det = ((uv[:, 1, 0] - uv[:, 0, 0]) * (uv[:, 2, 1] - uv[:, 0, 1])
           - (uv[:, 2, 0] - uv[:, 0, 0]) * (uv[:, 1, 1] - uv[:, 0, 1]))
    assert np.all(det > 0)  # no mirrored or degenerate triangle: w = +1 everywhere
    report = tangents.compute(mesh).report
    assert report.degenerate_triangle_count == 0 and report.mirrored_triangle_count == 0


def test_quad_layout():
    q = primitives.quad()
    np.testing.assert_array_equal(q.positions, [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]])
    np.testing.assert_array_equal(q.uvs, [[0, 0], [1, 0], [1, 1], [0, 1]])
    np.testing.assert_array_equal(q.normals, [[0, 0, 1]] * 4)
    out, _ = tangents.with_tangents(q)
    np.testing.assert_array_equal(out.tangents, [[1, 0, 0, 1]] * 4)


def test_counts():
    assert (primitives.cube().vertex_count, primitives.cube().triangle_count) == (24, 12)
    s = primitives.uv_sphere(rings=5, segments=7)
    assert s.vertex_count == 6 * 8 and s.triangle_count == 2 * 7 * (5 - 1)
    c = primitives.cylinder(10)
    assert c.triangle_count == 2 * 10 + 2 * 10


def test_seams_are_duplicated_vertices():
    s = primitives.uv_sphere(6, 8)
    seam_start = np.flatnonzero(s.uvs[:, 0] == 0)
    seam_end = np.flatnonzero(s.uvs[:, 0] == 1)
    interior = lambda idx: idx[np.abs(s.positions[idx, 1]) < 0.999]  # noqa: E731
    np.testing.assert_allclose(s.positions[interior(seam_start)], s.positions[interior(seam_end)],
                               atol=1e-6)
    # Each pole is one vertex per segment, with u at the segment's centre.
    north = np.flatnonzero(s.positions[:, 1] == 1)
    used = np.intersect1d(north, s.faces)
    assert len(used) == 8
    np.testing.assert_allclose(np.sort(s.uvs[used, 0]), (np.arange(8) + 0.5) / 8, atol=1e-6)
    # The cube shares no vertex between faces.
    c = primitives.cube()
    face_of_vertex = c.faces // 4
    assert np.all(face_of_vertex == face_of_vertex[:, :1])
    assert np.bincount(face_of_vertex[:, 0]).tolist() == [2] * 6


def test_arguments_are_checked():
    with pytest.raises(ValueError, match="segments"):
        primitives.cylinder(2)
    with pytest.raises(ValueError, match="rings"):
        primitives.uv_sphere(1, 8)
