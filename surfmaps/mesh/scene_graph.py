"""Node transforms: local matrices from TRS or ``matrix``, and world matrices down a hierarchy.

Matrices are (4, 4) float64, row-major numpy acting on column vectors (``p' = M @ p``), as in
``surfmaps.render.camera``. glTF 2.0 (spec 3.5.2-3.5.3) stores ``matrix`` column-major and
``rotation`` as a unit quaternion ``[x, y, z, w]``; a node's local matrix is ``T · R · S`` and
its world matrix is ``parent_world · local``, from the roots of the chosen scene down.

Scene ``[[meshes]]`` entries use the same record: ``translation``, ``rotation`` as a quaternion
``[x, y, z, w]`` or as Euler angles in degrees ``[x, y, z]`` (rotate about X, then Y, then Z,
all about the fixed world axes: ``R = Rz · Ry · Rx``) and ``scale`` (one number or three).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from surfmaps.errors import MeshError


def quaternion_matrix(quaternion) -> np.ndarray:
    """(3, 3) float64 rotation of a quaternion ``[x, y, z, w]`` (normalised first; the zero
    quaternion is the identity, its only defined answer). Standard formula, e.g. Shoemake 1985:
    R = I + 2w[v]x + 2[v]x² for the unit quaternion (v, w)."""
    q = np.asarray(quaternion, dtype=np.float64).reshape(4)
    norm = float(np.linalg.norm(q))
    if not math.isfinite(norm) or norm == 0.0:
        return np.eye(3)
    x, y, z, w = q / norm
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def euler_quaternion(degrees) -> np.ndarray:
    """Quaternion ``[x, y, z, w]`` (float64, unit) of Euler angles ``[x, y, z]`` in degrees,
    applied about the fixed world axes X first, then Y, then Z: ``R = Rz · Ry · Rx``."""
    ax, ay, az = (math.radians(float(a)) / 2 for a in np.asarray(degrees).reshape(3))
    qx = np.array([math.sin(ax), 0.0, 0.0, math.cos(ax)])
    qy = np.array([0.0, math.sin(ay), 0.0, math.cos(ay)])
    qz = np.array([0.0, 0.0, math.sin(az), math.cos(az)])
    return _multiply(qz, _multiply(qy, qx))


def _multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product a·b of quaternions [x, y, z, w] (rotation b first, then a)."""
    (ax, ay, az, aw), (bx, by, bz, bw) = a, b
    return np.array([aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz])


def trs_matrix(translation=(0.0, 0.0, 0.0), rotation=(0.0, 0.0, 0.0, 1.0),
               scale=(1.0, 1.0, 1.0)) -> np.ndarray:
    """(4, 4) float64 ``T · R · S`` (glTF's order): translation (3,), rotation quaternion
    ``[x, y, z, w]`` (4,), scale (3,) or a number."""
    m = np.eye(4)
    s = np.broadcast_to(np.asarray(scale, dtype=np.float64), (3,))
    m[:3, :3] = quaternion_matrix(rotation) * s[None, :]
    m[:3, 3] = np.asarray(translation, dtype=np.float64).reshape(3)
    return m


def node_matrix(node: dict) -> np.ndarray:
    """(4, 4) float64 local matrix of a glTF node: its column-major ``matrix`` or ``T·R·S``
    (missing properties are the identity)."""
    if "matrix" in node:
        return np.asarray(node["matrix"], dtype=np.float64).reshape(4, 4).T
    return trs_matrix(node.get("translation", (0.0, 0.0, 0.0)),
                      node.get("rotation", (0.0, 0.0, 0.0, 1.0)),
                      node.get("scale", (1.0, 1.0, 1.0)))


def world_matrices(gltf: dict, scene: int | None = None, *, path=None) -> dict[int, np.ndarray]:
    """World matrix of every node reachable from a scene's roots: node index -> (4, 4) float64.

    gltf: the glTF JSON (dict). scene: scene index (default ``gltf["scene"]``, else 0; a file
    without scenes uses every node that no node names as a child as a root). Raises MeshError
    (naming ``path``) for a cycle, a node with two parents or an index out of range."""
    nodes = gltf.get("nodes") or []
    scenes = gltf.get("scenes") or []
    if scenes:
        index = gltf.get("scene", 0) if scene is None else scene
        if not 0 <= index < len(scenes):
            raise MeshError(f"scene {index} does not exist ({len(scenes)} scenes)", path=path)
        roots = list(scenes[index].get("nodes") or [])
    else:
        children = {c for node in nodes for c in node.get("children") or []}
        roots = [i for i in range(len(nodes)) if i not in children]
    world: dict[int, np.ndarray] = {}
    stack = [(root, np.eye(4)) for root in reversed(roots)]
    while stack:
        index, parent = stack.pop()
        if not isinstance(index, int) or not 0 <= index < len(nodes):
            raise MeshError(f"node index {index!r} out of range ({len(nodes)} nodes)", path=path)
        if index in world:
            raise MeshError(f"nodes[{index}] is reached twice (a cycle or two parents)",
                            path=path)
        world[index] = parent @ node_matrix(nodes[index])
        for child in reversed(nodes[index].get("children") or []):
            stack.append((child, world[index]))
    return world


@dataclass
class MeshInstance:
    """One placement of a glTF mesh: the node, the mesh index, its world matrix (4, 4) float64
    and whether the node is skinned (drawn in its bind pose: the mesh's own vertices placed by
    this node's world matrix, no joint matrices)."""

    node: int
    mesh: int
    matrix: np.ndarray
    skinned: bool = False


def mesh_instances(gltf: dict, scene: int | None = None, *, path=None) -> list[MeshInstance]:
    """Every node of the scene that holds a mesh, in node order, with its world matrix."""
    nodes = gltf.get("nodes") or []
    world = world_matrices(gltf, scene, path=path)
    return [MeshInstance(node=i, mesh=int(nodes[i]["mesh"]), matrix=world[i],
                         skinned="skin" in nodes[i])
            for i in sorted(world) if "mesh" in nodes[i]]


def transform_points(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(N, 3) points moved by a (4, 4) affine matrix; float64."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    m = np.asarray(matrix, dtype=np.float64)
    return p @ m[:3, :3].T + m[:3, 3]


def transform_directions(matrix: np.ndarray, vectors: np.ndarray, *, normals: bool = False
                         ) -> np.ndarray:
    """(N, 3) unit directions under a (4, 4) affine matrix: tangents by its linear part,
    ``normals=True`` by the inverse transpose; re-normalised (a zero result stays zero).
    float64. A singular linear part (zero scale) maps every normal to zero."""
    linear = np.asarray(matrix, dtype=np.float64)[:3, :3]
    if normals:
        if abs(np.linalg.det(linear)) < 1e-300:
            return np.zeros((len(np.asarray(vectors).reshape(-1, 3)), 3))
        linear = np.linalg.inv(linear).T
    v = np.asarray(vectors, dtype=np.float64).reshape(-1, 3) @ linear.T
    length = np.linalg.norm(v, axis=1, keepdims=True)
    return np.divide(v, length, out=np.zeros_like(v), where=length > 0)
