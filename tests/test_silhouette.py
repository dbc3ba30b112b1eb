"""Silhouette UV bounds per mesh, material and island; tiling UVs; properties."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfmaps.errors import MeshError, UsageError
from surfmaps.mesh import primitives, silhouette
from surfmaps.mesh.meshes import Mesh


def mesh(positions, uvs, faces, material=None, name="m"):
    positions = np.asarray(positions, np.float32)
    return Mesh(positions=positions, normals=np.tile(np.float32([0, 0, 1]), (len(positions), 1)),
                uvs=np.asarray(uvs, np.float32), faces=np.asarray(faces, np.int32),
                name=name, material=material)


def test_quad_bounds_and_vec4():
    b = silhouette.uv_bounds(primitives.quad())
    assert (b.umin, b.umax, b.vmin, b.vmax) == (0, 1, 0, 1)
    assert b.as_vec4().dtype == np.float32 and b.as_vec4().tolist() == [0, 1, 0, 1]
    assert not b.outside_unit and b.tiles == (1, 1) and b.triangle_count == 2


def test_extreme_used_vertices_only_and_gltf_conversion():
    m = mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]],
             [[0.2, 0.1], [0.7, 0.3], [0.4, 0.6], [0.99, 0.99]], [[0, 1, 2]])
    b = silhouette.uv_bounds(m)
    np.testing.assert_allclose(b.as_vec4(), [0.2, 0.7, 0.1, 0.6], atol=1e-7)  # vertex 3 unused
    np.testing.assert_allclose(b.as_gltf_vec4(), [0.2, 0.7, 0.4, 0.9], atol=1e-7)
    assert b.contains(np.array([[0.3, 0.2], [0.8, 0.2]])).tolist() == [True, False]


def test_tiling_uvs_are_flagged():
    m = mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[-0.5, 0], [2.5, 0], [0, 1]], [[0, 1, 2]])
    b = silhouette.uv_bounds(m)
    assert b.outside_unit and b.tiles == (4, 1)
    assert (b.umin, b.umax) == (-0.5, 2.5)
    assert "tiling" in b.notes[0] and b.as_dict()["outside_unit"] is True


def two_islands():
    # Two quads sharing positions along x = 1 but with different UVs there: a seam.
    positions = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                 [1, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0]]
    uvs = [[0, 0], [0.4, 0], [0.4, 0.5], [0, 0.5],
           [0.6, 0.5], [1, 0.5], [1, 1], [0.6, 1]]
    faces = [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]
    return mesh(positions, uvs, faces)


def test_islands_split_at_uv_seams():
    islands = silhouette.island_bounds(two_islands())
    np.testing.assert_allclose([b.as_vec4() for b in islands], [[0, 0.4, 0, 0.5], [0.6, 1, 0.5, 1]],
                               atol=1e-7)
    assert [b.triangle_count for b in islands] == [2, 2]
    assert islands[0].name == "m island 0"


def test_islands_join_across_hard_normal_edges_not_at_single_points():
    m = two_islands()
    m.uvs[4], m.uvs[7] = m.uvs[1], m.uvs[2]  # same UV on both sides: one chart
    m.normals[4:] = [1, 0, 0]
    assert len(silhouette.island_bounds(m)) == 1
    m = two_islands()
    m.uvs[4] = m.uvs[1]  # only one shared (position, uv) point: still two charts
    assert len(silhouette.island_bounds(m)) == 2


def test_primitive_islands():
    assert len(silhouette.island_bounds(primitives.cube())) == 6
    assert len(silhouette.island_bounds(primitives.cylinder(8))) == 3
    assert len(silhouette.island_bounds(primitives.uv_sphere(5, 6))) == 1


def test_material_bounds_union():
    a = mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0], [0.5, 0], [0, 0.5]], [[0, 1, 2]], "stone")
    b = mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0.5, 0.5], [1, 0.5], [0.5, 1]], [[0, 1, 2]], "stone")
    c = mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0.1, 0.1], [0.2, 0.1], [0.1, 0.2]], [[0, 1, 2]])
    per_material = silhouette.material_bounds([a, b, c])
    assert [x.name for x in per_material] == ["stone", "(no material)"]
    assert per_material[0].as_vec4().tolist() == [0, 1, 0, 1] and per_material[0].triangle_count == 2
    assert len(silhouette.bounds([a, b, c], per="mesh")) == 3
    assert len(silhouette.bounds([a, b, c], per="island")) == 3
    with pytest.raises(UsageError):
        silhouette.bounds([a], per="face")


def test_no_triangles_is_an_error():
    with pytest.raises(MeshError):
        silhouette.uv_bounds(mesh([[0, 0, 0]], [[0, 0]], np.zeros((0, 3))))


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), vertex_count=st.integers(3, 30),
       face_count=st.integers(1, 30), spread=st.sampled_from([1.0, 3.0]))
def test_property_bounds_contain_every_used_uv(seed, vertex_count, face_count, spread):
    rng = np.random.default_rng(seed)
    uvs = np.round(rng.uniform(-spread + 1, spread, (vertex_count, 2)) * 4) / 4
    m = mesh(rng.normal(size=(vertex_count, 3)).round(), uvs,
             rng.integers(0, vertex_count, (face_count, 3)))
    whole = silhouette.uv_bounds(m)
    used = m.uvs[m.faces.ravel()]
    assert whole.contains(used).all()
    assert whole.outside_unit == bool((used < 0).any() or (used > 1).any())
    islands = silhouette.island_bounds(m)
    assert sum(b.triangle_count for b in islands) == face_count
    for b in islands:
        assert whole.umin <= b.umin <= b.umax <= whole.umax
        assert whole.vmin <= b.vmin <= b.vmax <= whole.vmax
    labels, count = silhouette.island_labels(m)
    for k in range(count):
        corners = m.uvs[m.faces[labels == k].ravel()]
        assert islands[k].contains(corners).all()
