"""A bake places its meshes: a mesh file's node hierarchy and a scene entry's rotation/scale."""

from __future__ import annotations

import numpy as np
import pytest

from surfmaps.bake import _geometry  # the private adapter, tested directly
from surfmaps.bake.scene import bake_scene
from surfmaps.files import resources
from surfmaps.material.inputs import load_bake_input
from surfmaps.mesh import meshes, scene_graph

from conftest import KHRONOS, SAMPLES, needs_peer_data, write

LANTERN = KHRONOS / "Lantern" / "Lantern.gltf"
BRICKS = SAMPLES / "scenes" / "materials" / "bricks.toml"


def test_rotated_scaled_quad_is_baked_in_place(tmp_path):
    scene = write(tmp_path, "scene.toml", f'''
        [materials.bricks]
        file = "{BRICKS}"
        [[meshes]]
        source = "quad"
        material = "bricks"
        rotation = [90, 0, 0]
        scale = 2
        translation = [0, 0, 1]
        ''')
    # the scene in tmp_path names the repo's sample material: a trusted, outside reference
    trusted = resources.policy_for(scene, allow_outside=True)
    bake_scene(load_bake_input(scene, None, trusted), tmp_path / "out", ("glb",),
               validate=False)
    (mesh,) = meshes.load(tmp_path / "out" / "scene.glb")
    # by hand: corners (±1, ±1, 0) scaled to (±2, ±2, 0), turned about x (y -> z): (±2, 0, ±2)
    # the translation stays the node's. float32 positions of exact values: 1e-6.
    assert np.allclose(np.abs(mesh.positions), [2, 0, 2], atol=1e-6)
    assert np.allclose(mesh.normals, [0, -1, 0], atol=1e-6)  # +z turned to -y
    assert np.allclose(mesh.tangents, [1, 0, 0, 1], atol=1e-5)  # u still along +x


@needs_peer_data(LANTERN)
def test_mesh_file_nodes_are_baked_in_world_space(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    bake_scene(load_bake_input(str(BRICKS), str(LANTERN)), tmp_path, ("glb",),
               validate=False)
    baked = meshes.load_placed(tmp_path / "bricks.glb")
    assert len(baked) == 3
    points = np.concatenate([scene_graph.transform_points(p.matrix, p.mesh.positions)
                             for p in baked])
    # trimesh's scene graph places the source's three nodes; positions are float32 (~25 units)
    expected = trimesh.load(LANTERN).bounds
    assert np.allclose([points.min(0), points.max(0)], expected, atol=1e-4)
    # normals follow the nodes' 180° turn about y: unit and finite
    for item in baked:
        assert np.allclose(np.linalg.norm(item.mesh.normals, axis=1), 1, atol=1e-5)


def test_mirroring_placement_keeps_front_faces(tmp_path):
    quad = _geometry.primitive("quad")
    mirrored = _geometry.placed(quad, scene_graph.trs_matrix(scale=[-1, 1, 1]))
    tri = mirrored.positions[mirrored.faces]
    face_normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    # the mirrored quad still faces +z, and its winding says so
    assert np.allclose(mirrored.normals, [0, 0, 1]) and np.all(face_normal[:, 2] > 0)
    assert _geometry.placed(quad, np.eye(4)) is quad
