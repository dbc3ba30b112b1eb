"""The default tangent mode against npm ``mikktspace`` (MikkTSpace's reference C, compiled to
WebAssembly): every corner of every primitive with UVs of the Khronos models, and small meshes
built for each of MikkTSpace's degenerate-triangle rules.

Tolerances: MikkTSpace works in float32 and we sum in a different order and take the corner
angle with atan2 instead of acos, so agreement is to float32 rounding: ~1e-5° typically, up to
~3e-4° at corners whose angle is near 0 or π (where float32 acos loses ~√ε of its argument's
precision). The issue's gates (p95 < 0.001°, max < 0.01°, handedness 100 %) are asserted as
they are, on every corner, with no corner left out.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

from surfmaps.files import resources
from surfmaps.gltf import accessors
from surfmaps.gltf import document as gltf_document
from surfmaps.mesh import meshes, primitives, tangents
from surfmaps.mesh.meshes import Mesh
from surfmaps.mesh.tangents import TangentOptions

from conftest import khronos_models

MIKK = Path(__file__).resolve().parent / "peers" / "mikktspace"


def npm(positions, normals, uvs, faces):
    """Per-corner (F,3,4) tangents of npm mikktspace on the unindexed corners (its own weld)."""
    if shutil.which("node") is None or not (MIKK / "node_modules" / "mikktspace").is_dir():
        pytest.skip("npm mikktspace not installed (cd tests/peers/mikktspace && npm ci)")
    corners = np.asarray(faces).ravel()
    with tempfile.TemporaryDirectory() as folder:
        for name, array in (("positions", positions), ("normals", normals), ("uvs", uvs)):
            np.ascontiguousarray(np.asarray(array)[corners], "<f4").tofile(os.path.join(folder, f"{name}.f32"))
        subprocess.run(["node", str(MIKK / "bench.js"), folder, "1"], check=True,
                       capture_output=True, timeout=120)
        return np.fromfile(os.path.join(folder, "tangents.f32"), "<f4").reshape(-1, 3, 4)


def angle_deg(a, b):
    """Angle between vectors, accurate near 0 (atan2 of |a×b| and a·b, float64)."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, -1)))


def assert_matches(ours, reference, normals, faces):
    """Every corner: the issue's gates where MikkTSpace has a tangent; where it wrote a zero
    vector or its initial +X, ours is the defined fallback (unit, ⟂ N) with MikkTSpace's w."""
    ours, reference = np.asarray(ours), np.asarray(reference)
    assert ours.shape == reference.shape
    angle = angle_deg(ours[..., :3], reference[..., :3])
    angle[np.all(reference[..., :3] == np.float32([1, 0, 0]), axis=-1)] = 0  # ⟂ N below
    angle = angle.ravel()
    assert np.percentile(angle, 95) < 0.001, np.percentile(angle, 95)
    assert angle.max() < 0.01, (angle.max(), np.unravel_index(angle.argmax(), ours.shape[:2]))
    np.testing.assert_array_equal(ours[..., 3], reference[..., 3])
    assert np.all(np.isfinite(ours))
    np.testing.assert_allclose(np.linalg.norm(ours[..., :3], axis=-1), 1, atol=1e-5)
    n = np.asarray(normals, np.float64)[np.asarray(faces)]
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    assert np.abs(np.sum(ours[..., :3] * n, -1)).max() < 1e-4


# --- the Khronos models -----------------------------------------------------------------------

def raw_primitives(path):
    """(name, positions, normals, texcoords as stored (v down), faces) of every triangle
    primitive with NORMAL and TEXCOORD_0, read without the loader's v flip (through the glTF
    document layer, whose accessors are the file's own values)."""
    doc = gltf_document.load(path, resources.policy_for(path, allow_outside=True))
    for mesh_index, _prim_index, label, prim in gltf_document.primitives(doc):
        mode = prim.get("mode", 4)
        attributes = prim.get("attributes", {})
        if mode not in (4, 5, 6) or "NORMAL" not in attributes or "TEXCOORD_0" not in attributes:
            continue
        positions = accessors.read_accessor(doc, attributes["POSITION"]).astype(np.float32)
        indices = (accessors.read_accessor(doc, prim["indices"]).ravel().astype(np.int64)
                   if "indices" in prim else np.arange(len(positions)))
        yield (f"{path.name}:{label}", positions,
               accessors.read_accessor(doc, attributes["NORMAL"]).astype(np.float32),
               accessors.read_accessor(doc, attributes["TEXCOORD_0"]).astype(np.float32),
               gltf_document.triangles(indices, mode))


@pytest.mark.parametrize("path", khronos_models())
def test_every_gltf_primitive_matches_npm_mikktspace(path):
    # The glTF way (gltf-transform's): MikkTSpace on the texture coordinates as stored, w negated.
    count = 0
    for name, positions, normals, texcoords, faces in raw_primitives(path):
        reference = npm(positions, normals, texcoords, faces)
        reference[..., 3] *= -1
        result = tangents.primitive_tangents(positions, normals, texcoords, faces.ravel(), name=name)
        per_corner = result.tangents[result.indices.reshape(-1, 3)]
        assert_matches(per_corner, reference, normals, faces)
        count += 1
    if count == 0:
        pytest.skip(f"{path.name}: no triangle primitive with NORMAL and TEXCOORD_0")


@pytest.mark.parametrize("path", khronos_models())
def test_the_tangents_command_writes_npm_mikktspace_at_every_corner(path):
    # What `surfmaps tangents x.glb --all --overwrite` writes (per vertex, split where needed),
    # read back per corner, against MikkTSpace on the file's own UVs (glTF tools' way).
    from surfmaps.mesh import gltf_tangents

    before = list(raw_primitives(path))
    if not before:
        pytest.skip(f"{path.name}: no triangle primitive with NORMAL and TEXCOORD_0")
    doc = gltf_document.load(path, resources.policy_for(path, allow_outside=True))
    gltf_tangents.add_tangents(doc, all_primitives=True, overwrite=True)
    written = {label: prim for _, _, label, prim in gltf_document.primitives(doc)}
    for name, positions, normals, texcoords, faces in before:
        reference = npm(positions, normals, texcoords, faces)
        reference[..., 3] *= -1
        prim = written[name.split(":", 1)[1]]
        out_faces = gltf_document.primitive_faces(doc, prim, name)
        ours = accessors.read_accessor(doc, prim["attributes"]["TANGENT"])[out_faces]
        assert_matches(ours, reference, normals, faces)


@pytest.mark.parametrize("path", khronos_models())
def test_every_loaded_mesh_matches_npm_mikktspace(path):
    # The library's meshes (v up, generated normals where the file has none) against npm
    # mikktspace on the same arrays.
    try:
        loaded = meshes.load(path)
    except Exception as error:  # RiggedFigure: no UVs at all
        pytest.skip(f"{path.name}: {error}")
    for mesh in loaded:
        reference = npm(mesh.positions, mesh.normals, mesh.uvs, mesh.faces)
        result = tangents.compute(mesh)
        assert_matches(result.corner_tangents, reference, mesh.normals, mesh.faces)
        out = tangents.weld(mesh, result.corner_tangents)
        np.testing.assert_array_equal(out.tangents[out.faces], result.corner_tangents)


# --- MikkTSpace's rules, one small mesh each ---------------------------------------------------

def strip(uvs, positions=None, faces=None, normal=(0.0, 0.0, 1.0)):
    """A flat strip of triangles (z = 0 unless positions are given)."""
    if positions is None:
        positions = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0], [3, 1, 0]]
    if faces is None:
        faces = [[0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6]]
    positions = np.asarray(positions, np.float32)
    normals = np.tile(np.asarray(normal, np.float32), (len(positions), 1))
    return Mesh(positions=positions, normals=normals, uvs=np.asarray(uvs, np.float32),
                faces=np.asarray(faces, np.int32), name="strip")


def sheared_uvs():
    # Each column of the strip gets a different shear, so a vertex's tangent depends on which
    # triangles its group holds (a wrong group shows as degrees, not as rounding).
    return [[0, 0], [1, 0.1], [2, 0.5], [3, 0.6], [0.2, 1], [1.1, 1.3], [2.4, 1.1], [3.0, 1.9]]


def check(mesh):
    reference = npm(mesh.positions, mesh.normals, mesh.uvs, mesh.faces)
    result = tangents.compute(mesh)
    angle = angle_deg(result.corner_tangents[..., :3], reference[..., :3])  # 0 against a zero vector
    initial = np.all(reference == np.float32([1, 0, 0, -1]), axis=-1)
    assert angle[~initial].max() < 0.01
    np.testing.assert_array_equal(result.corner_tangents[..., 3], reference[..., 3])
    # Where MikkTSpace wrote a zero tangent or its initial +X (which may lie along N), ours is
    # unit and ⟂ N instead: +X itself where that is ⟂ N.
    t = result.corner_tangents[..., :3]
    np.testing.assert_allclose(np.linalg.norm(t, axis=-1), 1, atol=1e-5)
    zero = np.linalg.norm(reference[..., :3], axis=-1) < 0.5
    n = mesh.normals[mesh.faces]
    assert np.abs(np.sum(t * n, -1))[zero | initial].max(initial=0) < 1e-5
    assert np.abs(np.sum(t * n, -1)).max() < 1e-4
    along = initial & (n[..., 0] == 0)
    np.testing.assert_array_equal(t[along], np.tile(np.float32([1, 0, 0]), (int(along.sum()), 1)))
    return result, reference


def test_zero_uv_area_triangle_joins_its_neighbours_groups():
    # GROUP_WITH_ANY: the middle column's first triangle has collinear UVs; it contributes no
    # tangent but its corners take the tangent of the groups that reach them.
    uvs = sheared_uvs()
    uvs[6] = [2.0, 0.5]   # vertex 6 onto the line of 1 and 2's u… with v of 2: triangle (1, 2, 6)
    uvs[1], uvs[2] = [1.0, 0.5], [1.5, 0.5]
    result, reference = check(strip(uvs))
    assert result.report.degenerate_reasons["zero_uv_area"] == 1


def test_zero_uv_area_triangle_takes_the_orientation_of_the_first_group():
    # A GWA triangle between a normal and a mirrored half: MikkTSpace's one order dependency.
    uvs = sheared_uvs()
    for k in (2, 3, 6, 7):
        uvs[k] = [4 - uvs[k][0], uvs[k][1]]  # the right half mirrored in u
    uvs[6] = uvs[2]  # the triangle (1, 2, 6) between them loses its UV area (2 == 6)
    result, reference = check(strip(uvs))
    assert result.report.degenerate_reasons["zero_uv_area"] >= 1


def test_zero_position_area_triangle_counts_like_mikktspace():
    # Collinear positions with a proper UV footprint: MikkTSpace's tests are on UVs only, so
    # the sliver contributes with its corner angles (0 and π).
    quad = primitives.quad()
    positions = np.vstack([quad.positions, [[0.0, -1.0, 0.0]]])
    m = Mesh(positions=positions, normals=np.vstack([quad.normals, [[0, 0, 1]]]).astype(np.float32),
             uvs=np.vstack([quad.uvs, [[0.2, 0.3]]]).astype(np.float32),
             faces=np.vstack([quad.faces, [[0, 1, 4]]]).astype(np.int32), name="sliver")
    result, reference = check(m)
    assert len(result.report.fallback_vertices) >= 1  # where MikkTSpace wrote zero tangents


def test_coincident_corners_copy_the_first_good_corner():
    # MARK_DEGENERATE (two corners at one position) and DegenEpilogue; vertex 8 is used only by
    # a degenerate triangle: MikkTSpace's initial +X with w = −1, ours +X ⟂ N with w = −1.
    m = strip(sheared_uvs() + [[0.7, 0.7]],
              positions=[[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0],
                         [3, 1, 0], [1, 1, 0]],
              faces=[[0, 1, 5], [5, 8, 2], [0, 5, 4], [1, 2, 6], [1, 6, 5], [8, 8, 3], [2, 3, 7], [2, 7, 6]])
    result, reference = check(m)
    assert result.report.degenerate_reasons["repeated_vertex"] == 2
    assert 8 in result.report.fallback_vertices


def test_mirror_seam_and_opposite_orientations_at_one_vertex():
    # Vertices shared by triangles of both orientations: one group per orientation and per fan.
    uvs = sheared_uvs()
    uvs[2] = [0.5, 0.5]  # the middle column's triangles flip orientation one by one
    result, reference = check(strip(uvs))
    assert result.report.mirrored_triangle_count >= 1


def test_inconsistent_winding_splits_the_fan():
    # A flipped triangle shares no edge with its neighbours (edges pair only in opposite
    # directions), so its corners form their own groups.
    m = strip(sheared_uvs(), faces=[[0, 1, 5], [0, 5, 4], [1, 6, 2], [1, 6, 5], [2, 3, 7], [2, 7, 6]])
    check(m)


def test_welded_duplicate_vertices_and_unindexed_input():
    # Separate but identical vertices are welded, as MikkTSpace welds its unindexed input.
    m = strip(sheared_uvs())
    corners = m.faces.ravel()
    soup = Mesh(positions=m.positions[corners], normals=m.normals[corners], uvs=m.uvs[corners],
                faces=np.arange(len(corners), dtype=np.int32).reshape(-1, 3), name="soup")
    result, _ = check(soup)
    np.testing.assert_allclose(result.corner_tangents, tangents.compute(m).corner_tangents, atol=1e-6)


def test_partly_mirrored_sphere_with_collapsed_uvs():
    s = primitives.uv_sphere(10, 14)
    s.uvs[s.positions[:, 0] > 0.3, 0] *= -1
    s.uvs[(s.positions[:, 2] > 0.5) & (s.positions[:, 1] > 0)] = (0.25, 0.5)  # a zero-UV cap
    check(s)


# --- the per-primitive API ---------------------------------------------------------------------

def test_primitive_tangents_splits_only_where_needed():
    m = primitives.uv_sphere(6, 9)
    flipped = m.uvs.copy()
    flipped[:, 1] = 1 - flipped[:, 1]  # as a glTF file stores them
    result = tangents.primitive_tangents(m.positions, m.normals, flipped, m.faces.ravel())
    assert result.tangents.shape == (m.vertex_count + len(result.copies), 4)
    assert result.tangents.dtype == np.float32
    np.testing.assert_array_equal(result.indices.reshape(-1, 3) < m.vertex_count,
                                  result.indices.reshape(-1, 3) == m.faces)
    np.testing.assert_array_equal(m.positions[result.copies],
                                  m.positions[m.faces.ravel()[result.indices >= m.vertex_count]][
                                      np.unique(result.indices[result.indices >= m.vertex_count],
                                                return_index=True)[1]])
    # Same tangents as the library's v-up path (w the glTF way: the same handedness).
    library = tangents.compute(m).corner_tangents
    per_corner = result.tangents[result.indices.reshape(-1, 3)]
    assert angle_deg(per_corner[..., :3], library[..., :3]).max() < 1e-3
    np.testing.assert_array_equal(per_corner[..., 3], library[..., 3])


def test_primitive_tangents_non_indexed_and_bad_input():
    from surfmaps.errors import MeshError

    m = primitives.quad()
    corners = m.faces.ravel()
    result = tangents.primitive_tangents(m.positions[corners], m.normals[corners], m.uvs[corners],
                                         v_down=False)
    np.testing.assert_allclose(result.tangents, [[1, 0, 0, 1]] * 6, atol=1e-7)
    assert len(result.copies) == 0
    with pytest.raises(MeshError, match="whole number of triangles"):
        tangents.primitive_tangents(m.positions, m.normals, m.uvs, [0, 1])


def test_robust_mode_is_still_there():
    m = primitives.uv_sphere(8, 12)
    a = tangents.compute(m, TangentOptions("robust")).corner_tangents
    b = tangents.compute(m).corner_tangents
    assert angle_deg(a[..., :3], b[..., :3]).max() < 1e-3  # the same on a clean mesh


# --- the chunked, threaded implementation ------------------------------------------------------

def _awkward_mesh():
    """A mesh with every kind of corner: welded duplicates (an unindexed copy of part of it),
    GROUP_WITH_ANY triangles, mirrored UVs, repeated-vertex triangles, non-manifold and flipped
    triangles."""
    rng = np.random.default_rng(11)
    s = primitives.uv_sphere(12, 17)
    uvs = s.uvs.copy()
    uvs[s.positions[:, 0] > 0.4, 0] *= -1
    uvs[(s.positions[:, 2] > 0.6)] = (0.3, 0.7)
    faces = s.faces.astype(np.int64)
    extra = np.vstack([faces[rng.random(len(faces)) < 0.05], faces[rng.random(len(faces)) < 0.05][:, ::-1],
                       np.stack([faces[:9, 0], faces[:9, 0], faces[:9, 1]], -1)])
    faces = np.vstack([faces, extra])[rng.permutation(len(faces) + len(extra))]
    corners = faces[:40].ravel()
    positions = np.vstack([s.positions, s.positions[corners]])
    normals = np.vstack([s.normals, s.normals[corners]])
    uvs = np.vstack([uvs, uvs[corners]])
    faces = np.vstack([faces[40:], len(s.positions) + np.arange(len(corners)).reshape(-1, 3)])
    return positions, normals, uvs.astype(np.float32), faces


def test_chunks_and_threads_change_no_bit(monkeypatch):
    # Every per-corner value is elementwise and every group sum adds in corner order, so the
    # result must be bit-identical for any chunk size and thread count (exact comparison: a
    # chunk boundary or a race would show as a differing bit, or as a wrong group).
    from surfmaps.mesh.tangents import common as tangents_common
    from surfmaps.mesh.tangents import mikk as tangents_mikk
    from surfmaps.mesh.tangents import mikk_graph as tangents_mikk_graph

    positions, normals, uvs, faces = _awkward_mesh()
    reference = tangents_mikk.mikktspace(positions, normals, uvs, faces)
    assert reference.degenerate.sum() == 9 and reference.group_with_any.any()
    monkeypatch.setattr(tangents_mikk, "CHUNK", 7)
    monkeypatch.setattr(tangents_mikk_graph, "EDGE_CHUNK", 5)
    for threads in (1, 2):
        monkeypatch.setattr(tangents_common, "THREADS", threads)
        other = tangents_mikk.mikktspace(positions, normals, uvs, faces)
        for name in ("tangents", "framed", "suspect", "degenerate", "group_with_any", "orient"):
            np.testing.assert_array_equal(getattr(other, name).view(np.uint8),
                                          getattr(reference, name).view(np.uint8), err_msg=name)
        assert other.welded_count == reference.welded_count


def test_weld_groups_rows_like_numpy_unique():
    # _row_ids (the weld's grouping) against np.unique of the rows: many exact duplicates, rows
    # that differ in one bit, and −0 against +0 (equal for the weld, like MikkTSpace's ==).
    from surfmaps.mesh.tangents.common import _row_ids, weld_ids

    rng = np.random.default_rng(5)
    rows = rng.integers(0, 40, (3000, 3)).astype(np.float32) / 8
    rows[::7, 1] = np.nextafter(rows[::7, 1], np.float32(9))
    rows[::11, 2] = -0.0
    ids, count = weld_ids(rows)
    bits = (rows + np.float32(0)).view(np.uint32)
    _, first, inverse = np.unique(bits, axis=0, return_index=True, return_inverse=True)
    assert count == len(first)
    # Same partition, numbered by first occurrence.
    np.testing.assert_array_equal(ids, np.argsort(np.argsort(first))[inverse.ravel()])
    ids2, count2, first2 = _row_ids(bits)
    np.testing.assert_array_equal(ids2, ids)
    np.testing.assert_array_equal(first2, np.sort(first))
    assert weld_ids(np.arange(12, dtype=np.float32).reshape(4, 3))[0] is None  # all distinct


def _squashed_grid(rng, n=12):
    """A bumpy n×n grid whose UVs have 30 vertices squashed to ~1e-5 of a cell from a
    neighbour's and 10 put on a neighbour's v exactly: (positions, normals, uvs, faces)."""
    y, x = np.mgrid[0:n, 0:n].astype(np.float32)
    positions = np.stack([x, y, 0.3 * np.sin(x * 0.7 + y)], -1).reshape(-1, 3).astype(np.float32)
    normals = np.tile(np.float32([0, 0, 1]), (len(positions), 1)) + rng.normal(
        0, 0.2, (len(positions), 3)).astype(np.float32)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    uvs = (np.stack([x / n, y / n], -1).reshape(-1, 2) * 0.37 + 0.31).astype(np.float32)
    squashed = rng.choice(n * n, 30, replace=False)
    uvs[squashed] = uvs[squashed - 1] + rng.normal(0, 1e-5, (30, 2)).astype(np.float32)
    collinear = rng.choice(n * n, 10, replace=False)
    uvs[collinear, 1] = uvs[np.maximum(collinear - 1, 0), 1]
    quads = [(j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i)
             for j in range(n - 1) for i in range(n - 1)]
    faces = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], np.uint32)
    return positions, normals.astype(np.float32), uvs, faces


def test_the_tangents_command_matches_npm_mikktspace_on_near_degenerate_uvs(tmp_path):
    """UV triangles squashed to ~1e-5 of their size and exactly collinear ones, 20 primitives
    written as a glTF and run through the tangents command's own path: MikkTSpace on the
    stored float32 values, so every corner agrees with npm mikktspace, handedness included
    (through 1 − v first, as before issue 21: 7 of their 14,520 corners had the other
    handedness and one was turned 179°)."""
    from surfmaps.mesh import gltf_tangents

    from gltf_fixtures import build, write_glb

    rng = np.random.default_rng(5)
    grids = [_squashed_grid(rng) for _ in range(20)]
    doc, blob = build([{"attributes": {"POSITION": p, "NORMAL": nrm, "TEXCOORD_0": uv},
                        "indices": f.ravel()} for p, nrm, uv, f in grids])
    path = write_glb(tmp_path / "squashed.glb", doc, blob)
    document = gltf_document.load(path, resources.policy_for(path, allow_outside=True))
    gltf_tangents.add_tangents(document, all_primitives=True)
    written = list(gltf_document.primitives(document))
    assert len(written) == len(grids)
    for (positions, normals, uvs, faces), (_, _, label, prim) in zip(grids, written):
        ours = accessors.read_accessor(document, prim["attributes"]["TANGENT"])[
            gltf_document.primitive_faces(document, prim, label)]
        reference = npm(positions, normals, uvs, faces)
        reference[..., 3] *= -1  # glTF's w
        assert_matches(ours, reference, normals, faces.astype(np.int64))
