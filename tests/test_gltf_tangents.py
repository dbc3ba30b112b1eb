"""surfmaps.mesh.gltf_tangents and `surfmaps tangents` on glTF (issue 13.2).

Expected tangents come from the planar UV map's own Jacobian: on a flat grid the map
(x, y) -> (u, v) is affine, so T = ∂P/∂u and B = ∂P/∂v are the columns of its inverse, found
here by least squares on the vertex values — independent of surfmaps.mesh.tangents. Tolerance 1e-5:
float32 positions/UVs of size ~1 give per-triangle T with relative error ~1e-6, and on a plane
every triangle agrees exactly, so the MikkTSpace averaging adds nothing.
"""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.gltf import accessors
from surfmaps.gltf import document as gd
from surfmaps.mesh import gltf_tangents as gt
from surfmaps.mesh.tangents import primitive_tangents

from conftest import REPO
from gltf_fixtures import build, grid, normal_material, write_glb

VALIDATOR = REPO / "tests" / "peers" / "node_modules" / "gltf-validator"


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def expected_frame(positions, uv_library):
    """(T unit (3,), w) of a planar map from xy to library (v-up) uv, by least squares."""
    xy1 = np.column_stack([positions[:, :2], np.ones(len(positions))]).astype(np.float64)
    A = np.linalg.lstsq(xy1, uv_library.astype(np.float64), rcond=None)[0][:2].T  # d(u,v)/d(x,y)
    inverse = np.linalg.inv(A)  # columns: d(x,y)/du, d(x,y)/dv
    t = np.append(inverse[:, 0], 0.0)
    b = np.append(inverse[:, 1], 0.0)
    w = np.sign(np.dot(np.cross([0, 0, 1], t), b))
    return t / np.linalg.norm(t), w


def library(uv_gltf):
    out = np.array(uv_gltf, np.float64)
    out[:, 1] = 1 - out[:, 1]
    return out


def tangents_of(path, index=0):
    doc = gd.load(path)
    prim = doc.json["meshes"][0]["primitives"][index]
    return accessors.read_accessor(doc, prim["attributes"]["TANGENT"]) if "TANGENT" in prim["attributes"] else None


def tangent_run(tmp_path, doc, blob, *flags, name="in.glb"):
    source = write_glb(tmp_path / name, doc, blob)
    out = tmp_path / f"out_{name}"
    result = run("tangents", source, "-o", out, "--json", *flags)
    assert result.exit_code == 0, result.output
    return out, json.loads(result.stdout)["meshes"]


def test_normal_texture_on_texcoord_1_uses_texcoord_1(tmp_path):
    positions, normals, uv0, indices = grid(3)
    uv1 = np.stack([positions[:, 1] / 2, positions[:, 0] / 2], -1).astype(np.float32)  # swapped axes
    materials, extra = normal_material(tex_coord=1)
    doc, blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uv0,
                                       "TEXCOORD_1": uv1}, "indices": indices, "material": 0}],
                      materials=materials, extra=extra)
    out, (entry,) = tangent_run(tmp_path, doc, blob)
    assert entry["status"] == "computed" and entry["texcoord"] == 1
    t, w = expected_frame(positions, library(uv1))
    np.testing.assert_allclose(t, [0, 1, 0], atol=1e-12)  # the fixture's own sanity
    tangents = tangents_of(out)
    np.testing.assert_allclose(tangents[:, :3], np.tile(t, (len(tangents), 1)), atol=1e-5)
    assert np.all(tangents[:, 3] == w)
    t0, _ = expected_frame(positions, library(uv0))
    assert abs(np.dot(t0, t)) < 1e-9  # TEXCOORD_0 would have given a tangent 90° away


@pytest.mark.parametrize("transform", [
    {"rotation": 0.7},
    {"rotation": -2.0, "scale": [2.0, 0.5], "offset": [0.3, 0.1]},
    {"scale": [-1.0, 1.0]},  # a mirror: flips the tangent and w
])
def test_khr_texture_transform_is_followed(tmp_path, transform):
    positions, normals, uvs, indices = grid(3)
    materials, extra = normal_material(transform=transform)
    doc, blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs},
                        "indices": indices, "material": 0}], materials=materials, extra=extra)
    out, (entry,) = tangent_run(tmp_path, doc, blob)
    assert entry["texture_transform"] is True
    # The rule (docs/tangents.md): uv' = T·R·S·uv in glTF's v-down space,
    # R = [[cos r, sin r], [−sin r, cos r]], then v flipped to the library's v up.
    r = transform.get("rotation", 0.0)
    sx, sy = transform.get("scale", (1.0, 1.0))
    ox, oy = transform.get("offset", (0.0, 0.0))
    u = uvs[:, 0].astype(np.float64) * sx
    v = uvs[:, 1].astype(np.float64) * sy
    transformed = np.stack([np.cos(r) * u + np.sin(r) * v + ox, -np.sin(r) * u + np.cos(r) * v + oy], -1)
    t, w = expected_frame(positions, library(transformed))
    tangents = tangents_of(out)
    np.testing.assert_allclose(tangents[:, :3], np.tile(t, (len(tangents), 1)), atol=1e-5)
    assert np.all(tangents[:, 3] == w)
    # The same as tangents of a copy whose UVs were transformed beforehand, with no extension.
    plain, plain_blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals,
                                      "TEXCOORD_0": transformed.astype(np.float32)},
                       "indices": indices, "material": 0}], materials=normal_material()[0],
                     extra=normal_material()[1])
    out_plain, _ = tangent_run(tmp_path, plain, plain_blob, name="plain.glb")
    np.testing.assert_allclose(tangents_of(out_plain), tangents, atol=1e-6)
    untransformed, _ = expected_frame(positions, library(uvs))
    assert np.dot(untransformed, t) < 0.99  # ignoring the transform would be visibly wrong


def authored_doc(tangent):
    positions, normals, uvs, indices = grid(2)
    materials, extra = normal_material()
    authored = np.tile(np.float32(tangent), (len(positions), 1))
    return build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs,
                                  "TANGENT": authored}, "indices": indices, "material": 0}],
                 materials=materials, extra=extra), authored


def test_authored_tangents_are_kept_and_compared(tmp_path):
    (doc, blob), authored = authored_doc([0, 1, 0, 1])  # 90° off the true +X
    out, (entry,) = tangent_run(tmp_path, doc, blob)
    assert entry["status"] == "kept"
    np.testing.assert_array_equal(tangents_of(out), authored)
    angles = entry["authored_tangents"]["angle_deg"]
    np.testing.assert_allclose([angles["p50"], angles["p95"], angles["max"]], 90, atol=1e-4)
    assert entry["authored_tangents"]["handedness_agreement"] == 1.0
    assert entry["authored_tangents"]["corners"] == 3 * 8


def test_authored_tangents_overwritten_on_request(tmp_path):
    (doc, blob), _ = authored_doc([1, 0, 0, -1])  # right direction, wrong handedness
    out, (entry,) = tangent_run(tmp_path, doc, blob, "--overwrite")
    assert entry["status"] == "replaced"
    assert entry["authored_tangents"]["handedness_agreement"] == 0.0
    assert entry["authored_tangents"]["angle_deg"]["max"] < 1e-4
    np.testing.assert_allclose(tangents_of(out), [[1, 0, 0, 1]] * 9, atol=1e-6)
    assert len(gd.load(out).items("accessors")) == len(doc["accessors"])  # replaced in its slot


def test_human_report_names_kept_and_skipped(tmp_path):
    (doc, blob), _ = authored_doc([0, 1, 0, 1])
    source = write_glb(tmp_path / "a.glb", doc, blob)
    result = run("tangents", source, "-o", tmp_path / "b.glb")
    assert result.exit_code == 0
    assert "kept from TEXCOORD_0" in result.stderr and "p95 90°" in result.stderr


def test_primitives_without_uvs_or_normal_texture_or_triangles_are_skipped(tmp_path):
    positions, normals, uvs, indices = grid(2)
    materials, extra = normal_material()
    materials = materials + [{"name": "plain"}, {"normalTexture": {"index": 0, "texCoord": 1}}]
    base = {"POSITION": positions, "NORMAL": normals}
    doc, blob = build([
        {"attributes": {**base, "TEXCOORD_0": uvs}, "indices": indices, "material": 0},
        {"attributes": dict(base), "indices": indices, "material": 0},
        {"attributes": {**base, "TEXCOORD_0": uvs}, "indices": indices, "material": 1},
        {"attributes": {**base, "TEXCOORD_0": uvs}, "indices": indices, "material": 2},
        {"attributes": {**base, "TEXCOORD_0": uvs}, "material": 0, "mode": 0},
        {"attributes": {"POSITION": positions, "TEXCOORD_0": uvs}, "indices": indices, "material": 0},
    ], materials=materials, extra=extra)
    out, entries = tangent_run(tmp_path, doc, blob)
    assert [e["status"] for e in entries] == ["computed"] + ["skipped"] * 5
    reasons = [e.get("reason", "") for e in entries]
    assert "no TEXCOORD_0" in reasons[1]
    assert "no normal texture" in reasons[2]
    assert "no TEXCOORD_1" in reasons[3]  # never silently from TEXCOORD_0
    assert "mode POINTS" in reasons[4]
    assert "no NORMAL" in reasons[5]
    written = gd.load(out)
    assert ["TANGENT" in p["attributes"] for *_, p in gd.primitives(written)] == [True] + [False] * 5
    _, entries = tangent_run(tmp_path, doc, blob, "--all", name="again.glb")
    assert [e["status"] for e in entries][:3] == ["computed", "skipped", "computed"]


def test_mirror_line_split_copies_every_attribute(tmp_path):
    # Two quads side by side, u = |x|: the vertices on x = 0 are shared by both handedness.
    positions = np.float32([[-1, 0, 0], [0, 0, 0], [1, 0, 0], [-1, 1, 0], [0, 1, 0], [1, 1, 0]])
    normals = np.tile(np.float32([0, 0, 1]), (6, 1))
    uvs = np.stack([np.abs(positions[:, 0]), 1 - positions[:, 1]], -1).astype(np.float32)
    color = np.random.default_rng(1).random((6, 4)).astype(np.float32)
    uv1 = np.random.default_rng(2).random((6, 2)).astype(np.float32)
    morph = (np.arange(18, dtype=np.float32).reshape(6, 3) / 10)
    indices = np.uint16([0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4])
    materials, extra = normal_material()
    doc, blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs,
                                       "TEXCOORD_1": uv1, "COLOR_0": color},
                        "targets": [{"POSITION": morph}], "indices": indices, "material": 0}],
                      materials=materials, extra=extra)
    doc["meshes"][0]["weights"] = [0.5]
    out, (entry,) = tangent_run(tmp_path, doc, blob)
    assert entry["split_vertices"] == 2 and entry["mirrored_triangles"] == 2
    before, after = gd.load(write_glb(tmp_path / "in.glb", doc, blob)), gd.load(out)
    pa, pb = before.json["meshes"][0]["primitives"][0], after.json["meshes"][0]["primitives"][0]
    fa, fb = gd.primitive_faces(before, pa, ""), gd.primitive_faces(after, pb, "")
    for name in ("POSITION", "NORMAL", "TEXCOORD_0", "TEXCOORD_1", "COLOR_0"):
        np.testing.assert_array_equal(accessors.read_accessor(before, pa["attributes"][name])[fa],
                                      accessors.read_accessor(after, pb["attributes"][name])[fb])
    np.testing.assert_array_equal(accessors.read_accessor(before, pa["targets"][0]["POSITION"])[fa],
                                  accessors.read_accessor(after, pb["targets"][0]["POSITION"])[fb])
    corners = accessors.read_accessor(after, pb["attributes"]["TANGENT"])[fb]
    left = positions[fa].mean(axis=1)[:, 0] < 0
    np.testing.assert_allclose(corners[left], [[[-1, 0, 0, -1]] * 3] * 2, atol=1e-6)
    np.testing.assert_allclose(corners[~left], [[[1, 0, 0, 1]] * 3] * 2, atol=1e-6)
    if shutil.which("node") and VALIDATOR.is_dir():
        run_ = subprocess.run(["node", str(REPO / "tests" / "peers" / "validate_gltf.js"),
                               str(tmp_path / "in.glb"), str(out)], capture_output=True, text=True,
                              timeout=120)
        source, written = (json.loads(line)["issues"] for line in run_.stdout.splitlines())
        assert written["numErrors"] == 0, written["messages"]
        codes = [{m["code"] for m in r["messages"] if m["severity"] <= 1} for r in (source, written)]
        # The input warns that tangents are missing (MESH_PRIMITIVE_GENERATED_TANGENT_SPACE); the
        # output only keeps the fixture's own embedded data: image warning.
        assert codes[1] == {"DATA_URI_GLB"} and codes[1] <= codes[0]


def test_texture_transform_matrix_and_uvs():
    np.testing.assert_allclose(gt.texture_transform_matrix({"rotation": np.pi / 2}), [[0, 1], [-1, 0]],
                               atol=1e-15)
    assert gt.texture_transform_matrix(None) is None
    uv = gt.tangent_uvs(np.float32([[0.25, 0.0]]), np.array([[0.0, 1.0], [-1.0, 0.0]]))
    np.testing.assert_allclose(uv, [[0.0, -0.25]])  # (0.25, 0) → (0, −0.25), still v down
    stored = np.float32([[0.1, 0.7]])
    np.testing.assert_array_equal(gt.tangent_uvs(stored, None), stored)  # bit for bit


# Three float32 UVs on one line as stored (v down): twice their area is exactly 0, but after
# v → 1 − v (float32) it is 9.3e-10, a triangle with a UV footprint and a handedness of its own.
COLLINEAR_AS_STORED = [[0.765625, 0.03959287703037262], [0.78125, 0.0448787696659565],
                       [0.796875, 0.050164662301540375]]


def test_tangents_run_mikktspace_on_the_stored_uvs(tmp_path):
    """MikkTSpace on the file's own v-down values (glTF tools' way), not on 1 − v: which triangles
    have zero UV area, and so the handedness of their corners, must be MikkTSpace's."""
    stored = np.float32(COLLINEAR_AS_STORED)
    t21, t31 = stored[1] - stored[0], stored[2] - stored[0]
    assert t21[0] * t31[1] - t21[1] * t31[0] == 0
    flipped = stored * np.float32([1, -1]) + np.float32([0, 1])
    f21, f31 = flipped[1] - flipped[0], flipped[2] - flipped[0]
    assert f21[0] * f31[1] - f21[1] * f31[0] != 0  # the case the flip got wrong
    positions, normals, uvs, indices = grid(2)
    faces = indices.reshape(-1, 3)
    uvs[faces[3]] = stored  # one triangle's corners get those UVs (its vertices are its own below)
    corners = faces.ravel()
    positions, normals, uvs = positions[corners], normals[corners], uvs[corners]
    indices = np.arange(len(corners), dtype=np.uint32)
    materials, extra = normal_material()
    doc, blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs},
                        "indices": indices, "material": 0}], materials=materials, extra=extra)
    out, (entry,) = tangent_run(tmp_path, doc, blob)
    assert entry["degenerate_triangles"]["reasons"]["zero_uv_area"] == 1  # as MikkTSpace sees it
    # Corner for corner what MikkTSpace on the stored values gives (primitive_tangents, which
    # tests/test_tangents_mikk.py holds against npm mikktspace), w the glTF way.
    expected = primitive_tangents(positions, normals, uvs, indices)
    written = gd.load(out)
    prim = written.json["meshes"][0]["primitives"][0]
    corners = accessors.read_accessor(written, prim["indices"]).ravel()
    np.testing.assert_array_equal(accessors.read_accessor(written, prim["attributes"]["TANGENT"])[corners],
                                  expected.tangents[expected.indices])


def test_compare_tangents_hand_computed():
    faces = np.array([[0, 1, 2]])
    authored = np.float32([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 0, 1]])  # the last is unusable
    corners = np.float32([[[1, 0, 0, 1], [1, 0, 0, -1], [1, 0, 0, 1]]])
    result = gt.compare_tangents(authored, corners, faces)
    assert result["corners"] == 2 and result["unusable"] == 1
    assert result["angle_deg"]["max"] == pytest.approx(90) and result["angle_deg"]["p50"] == pytest.approx(45)
    assert result["handedness_agreement"] == 0.5
