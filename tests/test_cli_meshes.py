"""surfmaps tangents / surfmaps bounds: outputs, reports, bad inputs (exit 1, one line, no file)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.mesh import meshes, primitives


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


@pytest.fixture
def sphere_glb(tmp_path):
    path = tmp_path / "sphere.glb"
    meshes.save([primitives.uv_sphere(8, 12)], path)
    return path


@pytest.mark.parametrize("ext", ["glb", "obj", "npz"])
def test_tangents_writes_the_mesh_with_tangents(tmp_path, sphere_glb, ext):
    out = tmp_path / f"out.{ext}"
    # glTF → glTF edits the document and skips primitives without a normal texture (issue 13):
    # the sphere has no material, so --all asks for its tangents.
    result = run("tangents", sphere_glb, "-o", out, "--json", *(["--all"] if ext == "glb" else []))
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    # issue 13: MikkTSpace is the default mode
    assert report["mode"] == "mikktspace" and report["meshes"][0]["triangles"] == 2 * 12 * 7
    (mesh,) = meshes.load(out)
    if ext != "obj":
        assert mesh.tangents.shape == (mesh.vertex_count, 4)
        np.testing.assert_allclose(np.linalg.norm(mesh.tangents[:, :3], axis=1), 1, atol=1e-6)


def test_tangents_human_output(tmp_path, sphere_glb):
    result = run("tangents", sphere_glb, "-o", tmp_path / "o.glb", "--mode", "mikktspace",
                 "--all")
    assert result.exit_code == 0
    assert "0 mirrored" in result.stderr and "→" in result.stderr


def test_tangents_reports_splits_and_computed_normals(tmp_path):
    # Two quads side by side, the right one's u mirrored, no normals in the file.
    source = tmp_path / "mirror.obj"
    source.write_text("v -1 -1 0\nv 0 -1 0\nv 1 -1 0\nv -1 1 0\nv 0 1 0\nv 1 1 0\n"
                      "vt 0 0\nvt 1 0\nvt 0 0\nvt 0 1\nvt 1 1\nvt 0 1\n"
                      "f 1/1 2/2 5/5\nf 1/1 5/5 4/4\nf 2/2 3/3 6/6\nf 2/2 6/6 5/5\n")
    result = run("tangents", source, "-o", tmp_path / "out.npz", "--json")
    assert result.exit_code == 0, result.output
    (summary,) = json.loads(result.stdout)["meshes"]
    assert summary["mirrored_triangles"] == 2 and summary["output_vertices"] == 8
    assert any("area-weighted" in note for note in summary["mesh_notes"])
    assert any("split 2 vertices" in note for note in summary["mesh_notes"])
    human = run("tangents", source, "-o", tmp_path / "out.glb")
    assert "note: tangents: split 2 vertices" in human.stderr


def test_bounds_per_mesh_material_island(tmp_path):
    cube = primitives.cube()
    cube.material = "box"
    path = tmp_path / "cube.glb"
    meshes.save([cube], path)
    result = run("bounds", path, "--json")
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert data["convention"] == "v up"
    assert [data["bounds"][0][k] for k in ("umin", "umax", "vmin", "vmax")] == [0, 1, 0, 1]
    assert len(json.loads(run("bounds", path, "--per", "island", "--json").stdout)["bounds"]) == 6
    material = json.loads(run("bounds", path, "--per", "material", "--json").stdout)["bounds"]
    assert [b["name"] for b in material] == ["box"]
    human = run("bounds", path)
    assert "u 0..1  v 0..1" in human.stdout


NO_UV_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


@pytest.mark.parametrize("command", ["tangents", "bounds"])
@pytest.mark.parametrize("name, content", [
    ("missing.glb", None),
    ("corrupt.glb", "not a glb at all"),
    ("nouv.obj", NO_UV_OBJ),
    ("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"),
])
def test_bad_inputs_exit_1_one_line_no_output(tmp_path, command, name, content):
    source = tmp_path / name
    if content is not None:
        source.write_text(content)
    out = tmp_path / "out.glb"
    args = [command, source] + (["-o", out] if command == "tangents" else [])
    result = run(*args)
    assert result.exit_code == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and str(source) in lines[0] and lines[0].startswith("surfmaps: ")
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ([name] if content is not None else [])


def test_unsupported_output_is_a_usage_error(tmp_path, sphere_glb):
    result = run("tangents", sphere_glb, "-o", tmp_path / "out.fbx")
    assert result.exit_code == 2 and "unsupported output format" in result.stderr
    assert not (tmp_path / "out.fbx").exists()


def test_tangents_writes_gltf_from_any_input(tmp_path):
    source = tmp_path / "quad.obj"
    source.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                      "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1/1/1 2/2/2 3/3/3\nf 1/1/1 3/3/3 4/4/4\n")
    result = run("tangents", source, "-o", tmp_path / "quad.gltf")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "quad.bin").is_file()
    (mesh,) = meshes.load(tmp_path / "quad.gltf")
    np.testing.assert_allclose(mesh.tangents, [[1, 0, 0, 1]] * 4, atol=1e-6)
