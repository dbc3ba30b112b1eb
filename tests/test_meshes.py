"""Mesh loading and saving: glTF read exactly (v flipped once), OBJ/PLY via trimesh, checks."""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pytest

from surfmaps.errors import MeshError, UsageError
from surfmaps.gltf import document as gltf_document
from surfmaps.mesh import meshes, primitives, tangents
from surfmaps.mesh.meshes import Mesh

from conftest import KHRONOS, REPO

VALIDATOR = REPO / "tests" / "peers" / "node_modules" / "gltf-validator"

TWO_MATERIAL_OBJ = """\
o board
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.5 0.5
usemtl red
f 1/1 2/2 3/3
usemtl blue
f 1/5 3/3 4/4
"""


def khronos_file(model):
    path = KHRONOS / model / f"{model}.glb"
    if not path.is_file():
        pytest.skip(f"peer data {path} absent (../shared/peer-data beside the repository, or "
                    "SURFMAPS_PEER_DATA)")
    return path


# --- glTF ------------------------------------------------------------------------------------

def test_gltf_attributes_exactly_and_v_flipped_once():
    path = khronos_file("NormalTangentTest")
    reference = np.load(path.parent / "mikktspace_corner_tangents.npz")
    (mesh,) = meshes.load(path)
    assert (mesh.vertex_count, mesh.triangle_count) == (3983, 7774)
    np.testing.assert_array_equal(mesh.positions, reference["p0_positions"])
    np.testing.assert_array_equal(mesh.normals, reference["p0_normals"])
    np.testing.assert_array_equal(mesh.uvs[:, 0], reference["p0_uvs_gltf"][:, 0])
    np.testing.assert_array_equal(mesh.uvs[:, 1], 1 - reference["p0_uvs_gltf"][:, 1])
    np.testing.assert_array_equal(mesh.faces, reference["p0_faces"])
    assert mesh.tangents is None and mesh.material == "material0"
    assert mesh.name.startswith("NormalTangentTest.glb:")


def test_gltf_tangents_are_read():
    (mesh,) = meshes.load(khronos_file("NormalTangentMirrorTest"))
    assert (mesh.vertex_count, mesh.triangle_count) == (2770, 5240)
    assert mesh.tangents.shape == (2770, 4) and int(np.sum(mesh.tangents[:, 3] == -1)) == 80


def test_reference_npz_loads_with_v_flipped():
    path = khronos_file("NormalTangentTest").parent / "mikktspace_corner_tangents.npz"
    (mesh,) = meshes.load(path)
    (glb,) = meshes.load(path.parent / "NormalTangentTest.glb")
    np.testing.assert_array_equal(mesh.uvs, glb.uvs)


@pytest.mark.parametrize("ext", [".glb", ".npz", ".obj"])
def test_round_trip(tmp_path, ext):
    sphere, _ = tangents.with_tangents(primitives.uv_sphere(6, 9))
    sphere.material = "stone"
    quad, _ = tangents.with_tangents(primitives.quad())
    quad.material = "wood"
    target = tmp_path / f"out{ext}"
    meshes.save([sphere, quad], target)
    back = meshes.load(target)
    assert len(back) == 2
    if ext == ".obj":  # trimesh returns OBJ groups sorted by name
        back = sorted(back, key=lambda m: "uv_sphere" not in m.name)
    for a, b in zip([sphere, quad], back):
        # Per corner: trimesh drops the vertices no face uses (the sphere's spare pole copies).
        for name in ("positions", "normals", "uvs"):
            np.testing.assert_allclose(getattr(b, name)[b.faces], getattr(a, name)[a.faces],
                                       atol=1e-6)
        if ext != ".obj":
            np.testing.assert_array_equal(b.faces, a.faces)
            assert b.material == a.material  # OBJ: usemtl only, no .mtl written
        if ext != ".obj":
            np.testing.assert_allclose(b.tangents, a.tangents, atol=1e-7)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temp file left
    if ext == ".npz":
        data = np.load(target)
        np.testing.assert_allclose(data["p1_binormals"], [[0, 1, 0]] * 4, atol=1e-7)
    if ext == ".obj":
        assert "#tangent 1 0 0 1" in target.read_text()


def test_names_survive_round_trips(tmp_path):
    quad = primitives.quad()
    meshes.save([quad], tmp_path / "a.glb")
    (a,) = meshes.load(tmp_path / "a.glb")
    assert a.name == "a.glb:quad"
    meshes.save([a], tmp_path / "b.glb")
    assert meshes.load(tmp_path / "b.glb")[0].name == "b.glb:quad"


@pytest.mark.skipif(shutil.which("node") is None or not VALIDATOR.is_dir(),
                    reason="Khronos glTF-Validator not installed (npm ci in tests/peers)")
def test_saved_glb_passes_the_khronos_validator(tmp_path):
    mesh, _ = tangents.with_tangents(primitives.cylinder(12))
    target = tmp_path / "cylinder.glb"
    meshes.save([mesh], target)
    out = subprocess.run(["node", str(REPO / "tests" / "peers" / "validate_gltf.js"), str(target)],
                         capture_output=True, text=True, timeout=60)
    report = json.loads(out.stdout.splitlines()[0])
    assert report["issues"]["numErrors"] == 0, report["issues"]["messages"]
    assert report["issues"]["numWarnings"] == 0, report["issues"]["messages"]


def test_draco_primitives_are_rejected_not_read_as_zeros(tmp_path):
    import pygltflib

    meshes.save([primitives.quad()], tmp_path / "q.glb")
    doc = pygltflib.GLTF2().load(str(tmp_path / "q.glb"))
    doc.meshes[0].primitives[0].extensions = {"KHR_draco_mesh_compression": {"bufferView": 0,
                                                                             "attributes": {}}}
    doc.save_binary(str(tmp_path / "draco.glb"))
    with pytest.raises(MeshError, match="KHR_draco_mesh_compression"):
        meshes.load(tmp_path / "draco.glb")


def test_gltf_with_external_buffer(tmp_path):
    import pygltflib

    meshes.save([primitives.quad()], tmp_path / "q.glb")
    doc = pygltflib.GLTF2().load(str(tmp_path / "q.glb"))
    (tmp_path / "my data.bin").write_bytes(doc.binary_blob())
    doc.buffers[0].uri = "my%20data.bin"
    doc.set_binary_blob(b"")
    doc.save_json(str(tmp_path / "q.gltf"))
    (mesh,) = meshes.load(tmp_path / "q.gltf")
    np.testing.assert_array_equal(mesh.uvs, primitives.quad().uvs)


def test_triangle_strips_and_fans():
    strip = gltf_document.triangles(np.arange(5), 5)
    np.testing.assert_array_equal(strip, [[0, 1, 2], [1, 3, 2], [2, 3, 4]])
    fan = gltf_document.triangles(np.arange(5), 6)
    np.testing.assert_array_equal(fan, [[0, 1, 2], [0, 2, 3], [0, 3, 4]])


# --- OBJ / PLY -------------------------------------------------------------------------------

def test_obj_material_groups_keep_their_uvs_and_get_normals(tmp_path):
    path = tmp_path / "board.obj"
    path.write_text(TWO_MATERIAL_OBJ)
    (tmp_path / "board.mtl").write_text("newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n")
    path.write_text("mtllib board.mtl\n" + TWO_MATERIAL_OBJ)
    loaded = meshes.load(path)
    assert sorted(m.material for m in loaded) == ["blue", "red"]
    for m in loaded:
        assert m.triangle_count == 1
        np.testing.assert_allclose(m.normals, [[0, 0, 1]] * m.vertex_count, atol=1e-7)
        assert any("area-weighted" in note for note in m.notes)
    blue = next(m for m in loaded if m.material == "blue")
    # OBJ is v up already: no flip.
    assert sorted(map(tuple, blue.uvs.tolist())) == [(0.0, 1.0), (0.5, 0.5), (1.0, 1.0)]


def test_obj_objects_are_separate_meshes(tmp_path):
    text = ("o zeta\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n"
            "o alpha\nv 0 0 1\nv 1 0 1\nv 0 1 1\nvt 0 0\nvt 1 0\nvt 0 1\nf 4/4 5/5 6/6\n")
    loaded = meshes.load(write(tmp_path, "two.obj", text))
    assert sorted(m.name for m in loaded) == ["two.obj:alpha", "two.obj:zeta"]
    assert all(m.triangle_count == 1 for m in loaded)


def test_ply_with_s_t(tmp_path):
    path = tmp_path / "tri.ply"
    path.write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nproperty float s\nproperty float t\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n"
                    "0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n")
    (mesh,) = meshes.load(path)
    np.testing.assert_array_equal(mesh.uvs, [[0, 0], [1, 0], [0, 1]])
    r = tangents.compute(mesh)
    np.testing.assert_allclose(r.corner_tangents[0], [[1, 0, 0, 1]] * 3, atol=1e-7)


def test_area_weighted_normals():
    # Vertex 0 is shared by a big triangle in z = 0 and a small one in x = 0.
    positions = [[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 1, 0], [0, 0, 1]]
    faces = [[0, 1, 2], [0, 3, 4]]
    n = meshes.area_weighted_normals(positions, faces)
    expected = np.array([1 * 1, 0, 16]) / np.linalg.norm([1, 0, 16])
    np.testing.assert_allclose(n[0], expected, atol=1e-6)
    assert n.dtype == np.float32
    np.testing.assert_allclose(n[1], [0, 0, 1], atol=1e-7)


# --- rejections ------------------------------------------------------------------------------

def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize("name, text, message", [
    ("nouv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "no texture coordinates"),
    ("points.obj", "v 0 0 0\nv 1 0 0\n", "no triangle"),
    ("empty.obj", "", "no triangle"),
    ("bad.glb", "this is not a glb", "cannot read mesh"),
    ("bad.gltf", "{ not json", "cannot read mesh"),
])
def test_bad_files_name_the_file(tmp_path, name, text, message):
    path = write(tmp_path, name, text)
    with pytest.raises(MeshError, match=message) as info:
        meshes.load(path)
    assert str(info.value).startswith(str(path))
    assert "\n" not in str(info.value)


def test_missing_and_unsupported(tmp_path):
    with pytest.raises(MeshError, match="file not found"):
        meshes.load(tmp_path / "nothing.glb")
    with pytest.raises(MeshError, match="unsupported mesh format"):
        meshes.load(write(tmp_path, "a.stl", "solid"))
    with pytest.raises(UsageError, match="unsupported output format"):
        meshes.save([primitives.quad()], tmp_path / "a.fbx")


def npz(tmp_path, **changes):
    quad = primitives.quad()
    arrays = {"p0_positions": quad.positions, "p0_normals": quad.normals, "p0_uvs": quad.uvs,
              "p0_faces": quad.faces}
    arrays.update(changes)
    path = tmp_path / "bad.npz"
    np.savez(path, **arrays)
    return path


def test_out_of_range_indices_nan_positions_rejected(tmp_path):
    with pytest.raises(MeshError, match="out of range"):
        meshes.load(npz(tmp_path, p0_faces=np.array([[0, 1, 7]], np.int32)))
    positions = primitives.quad().positions.copy()
    positions[2, 1] = np.inf
    with pytest.raises(MeshError, match="NaN or Inf"):
        meshes.load(npz(tmp_path, p0_positions=positions))
    uvs = primitives.quad().uvs.copy()
    uvs[0, 0] = np.nan
    with pytest.raises(MeshError, match="texture coordinates hold NaN"):
        meshes.load(npz(tmp_path, p0_uvs=uvs))


def test_gltf_out_of_range_index_rejected(tmp_path):
    bad = Mesh(positions=primitives.quad().positions, normals=primitives.quad().normals,
               uvs=primitives.quad().uvs, faces=np.array([[0, 1, 9]], np.int32), name="bad")
    meshes.save([bad], tmp_path / "bad.glb")
    with pytest.raises(MeshError, match="out of range") as info:
        meshes.load(tmp_path / "bad.glb")
    assert str(tmp_path / "bad.glb") in str(info.value)
