"""OBJ face indices are checked against the OBJ rules before trimesh reads the file."""

import pytest

from surfmaps.errors import MeshError
from surfmaps.mesh import meshes

HEADER = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"


@pytest.mark.parametrize("faces", ["f 1 2 3\n", "f 1/1 2/2 3/3\n", "f 1/1/1 2/2/1 3/3/1\n",
                                   "f 1//1 2//1 3//1\n", "f -3/-3 -2/-2 -1/-1\n"])
def test_valid_references_pass(faces):
    meshes.check_obj_indices(HEADER + faces, "ok.obj")


@pytest.mark.parametrize("faces, problem", [
    ("f 0/0/0 1/1/1 2/2/1\n", "face index 0 in the v column: OBJ indices start at 1"),
    ("f 1/0 2/2 3/3\n", "face index 0 in the vt column"),
    ("f 1 2 4\n", "face index 4 refers past the 3 'v' lines"),
    ("f 1/1/2 2/2/1 3/3/1\n", "face index 2 refers past the 1 'vn' lines"),
    ("f -4 -1 -2\n", "face index -4 refers past the 3 'v' lines"),
])
def test_invalid_references_are_refused_naming_the_file(faces, problem):
    with pytest.raises(MeshError, match=problem) as caught:
        meshes.check_obj_indices(HEADER + faces, "bad.obj")
    assert str(caught.value).startswith("bad.obj: ")


def test_load_refuses_an_obj_with_index_zero(tmp_path):
    path = tmp_path / "zero.obj"
    path.write_text(HEADER + "f 0/0/0 1/1/1 2/2/1\n")
    with pytest.raises(MeshError, match="OBJ indices start at 1"):
        meshes.load(path)
