"""Node transforms (surfmaps.mesh.scene_graph) against hand-computed matrices and trimesh's graph."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from surfmaps.errors import MaterialError, MeshError
from surfmaps.material.records import load_scene
from surfmaps.mesh import meshes, scene_graph

from conftest import KHRONOS, needs_peer_data

# float64 compositions of a few exact rotations: equal to ~1e-15; 1e-12 leaves room.
EXACT = 1e-12


def test_quaternion_turns_x_into_y_about_z():
    s = math.sqrt(0.5)  # 90° about z: (0, 0, sin 45°, cos 45°)
    r = scene_graph.quaternion_matrix([0, 0, s, s])
    assert np.allclose(r, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=EXACT)
    # an unnormalised quaternion is the same rotation; the zero one the identity
    assert np.allclose(scene_graph.quaternion_matrix([0, 0, 3, 3]), r, atol=EXACT)
    assert np.array_equal(scene_graph.quaternion_matrix([0, 0, 0, 0]), np.eye(3))


def test_trs_is_translate_rotate_scale_in_that_order():
    s = math.sqrt(0.5)
    m = scene_graph.trs_matrix([1, 2, 3], [0, 0, s, s], [2, 3, 4])
    # p = (1, 1, 1): scaled (2, 3, 4), turned 90° about z (-3, 2, 4), moved (-2, 4, 7)
    assert np.allclose(scene_graph.transform_points(m, [[1, 1, 1]]), [[-2, 4, 7]], atol=EXACT)
    assert np.allclose(scene_graph.trs_matrix(scale=2.0)[:3, :3], 2 * np.eye(3))


def test_euler_degrees_rotate_about_x_then_y_then_z():
    # [90, 0, 90]: Rx(90) takes y to z and keeps x; Rz(90) then takes x to y and keeps z
    r = scene_graph.quaternion_matrix(scene_graph.euler_quaternion([90, 0, 90]))
    assert np.allclose(r @ [1, 0, 0], [0, 1, 0], atol=EXACT)
    assert np.allclose(r @ [0, 1, 0], [0, 0, 1], atol=EXACT)
    q = scene_graph.euler_quaternion([0, 30, 0])
    assert np.allclose(q, [0, math.sin(math.radians(15)), 0, math.cos(math.radians(15))])


def test_gltf_matrix_is_column_major_and_children_compose():
    # BoxTextured's root: columns (1,0,0), (0,0,-1), (0,1,0): y -> -z, z -> y
    root = {"matrix": [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1], "children": [1]}
    child = {"translation": [0, 2, 0], "scale": [3, 3, 3], "mesh": 0}
    gltf = {"scenes": [{"nodes": [0]}], "nodes": [root, child]}
    world = scene_graph.world_matrices(gltf)
    assert np.allclose(world[0] @ [0, 1, 0, 0], [0, 0, -1, 0])
    # child point (0, 1, 0): scaled (0, 3, 0), moved (0, 5, 0), root: (0, 0, -5)
    assert np.allclose(world[1] @ [0, 1, 0, 1], [0, 0, -5, 1], atol=EXACT)
    (instance,) = scene_graph.mesh_instances(gltf)
    assert instance.node == 1 and instance.mesh == 0 and not instance.skinned


def test_cycles_and_bad_indices_are_errors():
    cycle = {"scenes": [{"nodes": [0]}], "nodes": [{"children": [1]}, {"children": [0]}]}
    with pytest.raises(MeshError, match="reached twice"):
        scene_graph.world_matrices(cycle, path="c.gltf")
    with pytest.raises(MeshError, match="out of range"):
        scene_graph.world_matrices({"scenes": [{"nodes": [4]}], "nodes": []})
    # no scenes: the nodes no node names as a child are the roots
    loose = {"nodes": [{"children": [1], "translation": [1, 0, 0]}, {"translation": [0, 1, 0]}]}
    assert np.allclose(scene_graph.world_matrices(loose)[1][:3, 3], [1, 1, 0])


def test_directions_follow_the_inverse_transpose_and_zero_scale_is_defined():
    m = scene_graph.trs_matrix(scale=[2, 1, 1])
    # the plane x = y has normal (1, -1, 0)/√2; stretched by 2 in x it becomes x = 2y, normal
    # (1, -2, 0)/√5
    n = scene_graph.transform_directions(m, [[1, -1, 0]], normals=True)
    assert np.allclose(n, [[1 / math.sqrt(5), -2 / math.sqrt(5), 0]], atol=EXACT)
    flat = scene_graph.trs_matrix(scale=[1, 1, 0])
    out = scene_graph.transform_directions(flat, [[0, 0, 1]], normals=True)
    assert np.array_equal(out, [[0, 0, 0]]) and np.all(np.isfinite(out))


@needs_peer_data(KHRONOS / "Lantern" / "Lantern.gltf")
def test_lantern_world_matrices_equal_trimesh_scene_graph():
    trimesh = pytest.importorskip("trimesh")
    path = f"{KHRONOS}/Lantern/Lantern.gltf"
    placed = meshes.load_placed(path)
    scene = trimesh.load(path)
    assert len(placed) == 3
    by_name = {name: scene.graph[name][0] for name in scene.graph.nodes_geometry}
    with open(path) as handle:
        nodes = json.load(handle)["nodes"]
    for item in placed:
        expected = by_name[nodes[item.node]["name"]]
        # trimesh composes the same float64 TRS: equal to rounding
        assert np.allclose(item.matrix, expected, atol=1e-9), nodes[item.node]["name"]
    ours = np.concatenate([scene_graph.transform_points(p.matrix, p.mesh.positions)
                           for p in placed])
    # positions are float32 in the file: bounds agree to float32 rounding of ~25-unit values
    assert np.allclose([ours.min(0), ours.max(0)], scene.bounds, atol=1e-5)


def test_scene_meshes_take_rotation_and_scale(tmp_path):
    toml = tmp_path / "scene.toml"
    toml.write_text('[materials.m]\nmethod = "blinn_phong"\n'
                    '[[meshes]]\nsource = "quad"\nmaterial = "m"\ntranslation = [1, 0, 0]\n'
                    'rotation = [0, 0, 90]\nscale = 2\n'
                    '[[meshes]]\nsource = "quad"\nmaterial = "m"\n'
                    'rotation = [0, 0, 1, 1]\nscale = [1, 2, 3]\n')
    first, second = load_scene(toml).meshes
    # Euler z 90°, uniform 2, then +x 1: (1, 0, 0) -> (2, 0, 0) -> (0, 2, 0) -> (1, 2, 0)
    assert np.allclose(first.matrix() @ [1, 0, 0, 1], [1, 2, 0, 1], atol=EXACT)
    # the quaternion is normalised: (0, 0, 1, 1)/√2 is 90° about z too
    assert np.allclose(second.matrix() @ [0, 1, 0, 1], [-2, 0, 0, 1], atol=EXACT)
    bad = tmp_path / "bad.toml"
    for value, problem in (("[1, 2]", "3 or 4 numbers"), ("[0, 0, 0, 0]", "must not be zero")):
        bad.write_text(f'[materials.m]\nmethod = "phong"\n[[meshes]]\nsource = "quad"\n'
                       f'material = "m"\nrotation = {value}\n')
        with pytest.raises(MaterialError, match=problem):
            load_scene(bad)
    bad.write_text('[materials.m]\nmethod = "phong"\n[[meshes]]\nsource = "quad"\n'
                   'material = "m"\nscale = 0\n')
    with pytest.raises(MaterialError, match="non-zero"):
        load_scene(bad)
