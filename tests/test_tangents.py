"""Tangent frames: hand-computed tiny meshes, MikkTSpace on the Khronos models, properties."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from surfmaps.errors import MeshError, UsageError
from surfmaps.mesh import meshes, primitives, tangents
from surfmaps.mesh.meshes import Mesh
from surfmaps.mesh.tangents import TangentOptions, common

from conftest import KHRONOS

MODELS = ("NormalTangentTest", "NormalTangentMirrorTest")


def mesh(positions, uvs, faces, normals=None, name="t"):
    positions = np.asarray(positions, np.float32)
    if normals is None:
        normals = np.tile([0.0, 0.0, 1.0], (len(positions), 1))
    return Mesh(positions=positions, normals=np.asarray(normals, np.float32),
                uvs=np.asarray(uvs, np.float32), faces=np.asarray(faces, np.int32), name=name)


def corner(result, face, k):
    return result.corner_tangents[face, k]


def angle_deg(a, b):
    """Angle between vectors, accurate near 0 (atan2 of |a×b| and a·b, float64)."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, -1)))


def assert_valid_frames(result, normals, faces, given=None):
    """given: the input normals, where they may differ from ``normals`` (the unit ones)."""
    t = result.corner_tangents
    assert t.dtype == np.float32 and t.shape == (len(faces), 3, 4)
    assert np.all(np.isfinite(t))
    np.testing.assert_allclose(np.linalg.norm(t[..., :3], axis=-1), 1.0, atol=1e-5)
    n = np.asarray(normals, np.float64)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = n / length
    perpendicular = np.abs(np.sum(t[..., :3] * n[faces], -1))
    checked = np.ones(np.shape(faces), bool)
    if result.report.mode == "mikktspace":
        # MikkTSpace projects with the normal as given (v − (n·v)n), which is a projection
        # only for |n| = 1; normals within tangents.UNIT_AS_GIVEN of unit are used as given.
        off = np.abs(np.linalg.norm(np.asarray(normals if given is None else given, np.float64),
                                    axis=1) - 1)
        as_given = (off > 1e-6) & (off <= tangents.UNIT_AS_GIVEN)
        checked &= ~as_given[faces]
    assert perpendicular[checked].max(initial=0) < 1e-5
    assert set(np.unique(t[..., 3])) <= {-1.0, 1.0}


# --- hand-computed cases ---------------------------------------------------------------------

def test_right_triangle_tangent_is_du_direction():
    m = mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0], [1, 0], [0, 1]], [[0, 1, 2]])
    r = tangents.compute(m)
    np.testing.assert_allclose(r.corner_tangents[0], [[1, 0, 0, 1]] * 3, atol=1e-7)
    assert r.report.degenerate_triangle_count == 0 and r.report.mirrored_triangle_count == 0


@pytest.mark.parametrize("mode", tangents.MODES)
def test_vertex_of_degenerate_triangles_only_gets_a_tangent_across_its_normal(mode):
    # Vertex 3 is used only by a triangle with two corners at one position (MARK_DEGENERATE),
    # and its normal is +X: MikkTSpace's initial +X would be a singular frame (B = N × T = 0).
    m = mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 0], [1, 0], [0, 1], [0.5, 0.5]],
             [[0, 1, 2], [3, 3, 0]])
    m.normals[3] = (1, 0, 0)
    r = tangents.compute(m, TangentOptions(mode))
    t = r.corner_tangents[1, 0]
    assert abs(np.dot(t[:3], [1, 0, 0])) < 1e-6 and abs(np.linalg.norm(t[:3]) - 1) < 1e-6
    assert 3 in r.report.fallback_vertices
    if mode != "robust":
        assert t[3] == -1  # MikkTSpace's w there


def test_rotated_uvs_tangent_follows_u():
    # u = −y, v = x: ∂P/∂u = −Y, ∂P/∂v = +X = cross(Z, −Y): right-handed, w = +1.
    m = mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0], [0, 1], [-1, 0]], [[0, 1, 2]])
    np.testing.assert_allclose(tangents.compute(m).corner_tangents[0], [[0, -1, 0, 1]] * 3, atol=1e-7)


def test_determinant_not_the_printed_plus():
    # A sheared map where the thesis' printed M = Δu21·Δv31 + Δu31·Δv21 has the wrong sign:
    # Δu21=1, Δv21=1, Δu31=1, Δv31=2 → determinant +1, printed formula +3... and for
    # Δu31=3, Δv31=2: determinant −1 (mirrored), printed +5. T must still be ∂P/∂u.
    p = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    uv = [[0, 0], [1, 1], [3, 2]]
    # P = A·(u, v): solve A from the two edges: A·(1,1) = (1,0,0), A·(3,2) = (0,1,0).
    basis = np.linalg.solve(np.array([[1, 1], [3, 2]], float), np.array([[1, 0], [0, 1]], float))
    dp_du = basis[0]  # (∂x/∂u, ∂y/∂u)
    r = tangents.compute(mesh(p, uv, [[0, 1, 2]]))
    expected = np.array([dp_du[0], dp_du[1], 0]) / np.linalg.norm(dp_du)
    np.testing.assert_allclose(r.corner_tangents[0, :, :3], [expected] * 3, atol=1e-6)
    assert np.all(r.corner_tangents[0, :, 3] == -1)  # determinant 1·2 − 3·1 = −1: mirrored
    assert r.report.mirrored_triangle_count == 1


def test_quad_tangent_plus_x_one_vertex_each():
    out, report = tangents.with_tangents(primitives.quad())
    assert out.vertex_count == 4
    np.testing.assert_allclose(out.tangents, [[1, 0, 0, 1]] * 4, atol=1e-7)
    assert report.degenerate_triangle_count == 0


def mirrored_quad():
    """Two unit quads side by side; the right one's u runs backwards (mirror line at x = 0)."""
    positions = [[-1, -1, 0], [0, -1, 0], [1, -1, 0], [-1, 1, 0], [0, 1, 0], [1, 1, 0]]
    uvs = [[0, 0], [1, 0], [0, 0], [0, 1], [1, 1], [0, 1]]
    faces = [[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4]]
    return mesh(positions, uvs, faces, name="mirrored")


def test_mirrored_quad_two_tangents_on_the_mirror_line():
    m = mirrored_quad()
    r = tangents.compute(m)
    left, right = r.corner_tangents[:2], r.corner_tangents[2:]
    np.testing.assert_allclose(left.reshape(-1, 4), [[1, 0, 0, 1]] * 6, atol=1e-7)
    np.testing.assert_allclose(right.reshape(-1, 4), [[-1, 0, 0, -1]] * 6, atol=1e-7)
    assert r.report.mirrored_triangle_count == 2
    out = tangents.weld(m, r.corner_tangents)
    assert out.vertex_count == 8  # the two mirror-line vertices are split
    np.testing.assert_array_equal(out.tangents[out.faces], r.corner_tangents)
    mirror_line = np.flatnonzero(out.positions[:, 0] == 0)
    assert len(mirror_line) == 4
    assert sorted(out.tangents[mirror_line, 3].tolist()) == [-1, -1, 1, 1]
    # The bitangent is +Y on both halves: B = w·cross(N, T).
    b = meshes.binormals(out.normals, out.tangents)
    np.testing.assert_allclose(b, [[0, 1, 0]] * 8, atol=1e-7)


def with_extra(base, positions, uvs, faces):
    n0 = base.vertex_count
    return mesh(np.vstack([base.positions, positions]), np.vstack([base.uvs, uvs]),
                np.vstack([base.faces, np.asarray(faces) + n0]))


def test_collinear_uv_triangle_contributes_nothing():
    quad = primitives.quad()
    # A flap hinged on the quad's edge 1–2 (x = 1), bent along +Z, with UVs on one line.
    extra = with_extra(quad, [[1.0, 0.0, 1.0]], [[1.0, 0.5]], [[-3, -2, 0]])
    extra.faces[-1] = [1, 2, 4]
    extra.normals[4] = [1, 0, 0]
    for mode in ("robust",):  # MikkTSpace's answer here: test_mikktspace_rules_match_npm
        r = tangents.compute(extra, TangentOptions(mode))
        np.testing.assert_array_equal(r.corner_tangents[:2],
                                      tangents.compute(quad, TangentOptions(mode)).corner_tangents)
        assert r.report.degenerate_triangles.tolist() == [2]
        assert r.report.degenerate_reasons["zero_uv_area"] == 1
        assert r.report.fallback_vertices.tolist() == [4]  # only used by the flap


def test_zero_area_triangle_is_degenerate_in_robust_mode():
    quad = primitives.quad()
    # Collinear positions on the quad's bottom edge, with a proper UV footprint.
    m = with_extra(quad, [[0.0, -1.0, 0.0]], [[0.2, 0.3]], [[0, 0, 0]])
    m.faces[-1] = [0, 1, 4]
    robust = TangentOptions("robust")
    r = tangents.compute(m, robust)
    assert r.report.degenerate_triangles.tolist() == [2]
    assert r.report.degenerate_reasons == {"repeated_vertex": 0, "zero_position_area": 1,
                                           "zero_uv_area": 0}
    np.testing.assert_array_equal(r.corner_tangents[:2], tangents.compute(quad, robust).corner_tangents)
    # Vertex 4 has no valid triangle: a fallback tangent ⟂ N (+Z) = +X, w = +1.
    np.testing.assert_allclose(r.corner_tangents[2, 2], [1, 0, 0, 1], atol=1e-7)
    assert r.report.fallback_vertices.tolist() == [4]
    # MikkTSpace's compat rules look at |M|, |T·M|, |B·M| and repeated vertices only.
    assert tangents.compute(m, TangentOptions("mikktspace")).report.degenerate_triangle_count == 0


def test_repeated_vertex_and_vertex_only_used_by_degenerate_triangles():
    quad = primitives.quad()
    m = with_extra(quad, [[3, 3, 0]], [[0.2, 0.2]], [[0, 0, 0]])
    m.faces[-1] = [4, 4, 2]
    m.normals[4] = [0, 1, 0]
    r = tangents.compute(m, TangentOptions("robust"))  # MikkTSpace's: test_mikktspace_rules_match_npm
    assert r.report.degenerate_reasons["repeated_vertex"] == 1
    assert r.report.fallback_vertices.tolist() == [4]
    t = r.corner_tangents[2, 0]
    assert abs(np.dot(t[:3], [0, 1, 0])) < 1e-7 and np.isclose(np.linalg.norm(t[:3]), 1)
    assert t[3] == 1
    # Corner 2 is vertex 2 of the quad: it takes that vertex's tangent (+X).
    np.testing.assert_allclose(r.corner_tangents[2, 2], [1, 0, 0, 1], atol=1e-7)
    assert_valid_frames(r, m.normals, m.faces)


def alternating_fan(twist_deg=20.0):
    """An open fan of three triangles around vertex 0: +, − (u mirrored), + (UVs rotated)."""
    angles = np.radians([0, 60, 120, 180])
    rim = np.c_[np.cos(angles), np.sin(angles), np.zeros(4)]
    positions = np.vstack([[0, 0, 0], rim, rim[[1, 2]]])         # 5, 6: copies of 2, 3
    uvs = np.vstack([[0.5, 0.5], rim[:, :2] * 0.4 + 0.5, rim[[1, 2], :2] * 0.4 + 0.5])
    uvs[5:, 0] = 1 - uvs[5:, 0]                                   # the mirrored middle triangle
    turn = np.radians(twist_deg)
    rotation = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
    uvs[[3, 4]] = (uvs[[3, 4]] - 0.5) @ rotation.T + 0.5          # the last triangle's T turns
    return mesh(positions, uvs, [[0, 1, 2], [0, 5, 6], [0, 3, 4]], name="fan")


def test_alternating_fan_keeps_mikktspace_groups():
    # MikkTSpace merges corners of one handedness only through shared edges: the two '+'
    # triangles at vertex 0 are separated by the '−' one, so each keeps its own tangent.
    r = tangents.compute(alternating_fan())
    at_centre = r.corner_tangents[:, 0]
    np.testing.assert_allclose(at_centre[0], [1, 0, 0, 1], atol=1e-6)
    np.testing.assert_allclose(at_centre[1], [-1, 0, 0, -1], atol=1e-6)
    turned = np.radians(-20)
    np.testing.assert_allclose(at_centre[2], [np.cos(turned), np.sin(turned), 0, 1], atol=1e-6)


def test_welded_bowtie_keeps_both_fans():
    # Two triangles meeting only at one vertex that exists twice with identical attributes:
    # the weld merges it, but the two fans stay apart (as in MikkTSpace).
    positions = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0], [-1, 0, 0], [0, -1, 0]]
    uvs = [[0.5, 0.5], [0.9, 0.5], [0.5, 0.9], [0.5, 0.5], [0.5, 0.9], [0.1, 0.5]]
    m = mesh(positions, uvs, [[0, 1, 2], [3, 4, 5]])
    r = tangents.compute(m)
    assert r.report.welded_vertex_count == 5
    np.testing.assert_allclose(r.corner_tangents[0, 0], [1, 0, 0, 1], atol=1e-6)
    np.testing.assert_allclose(r.corner_tangents[1, 0], [0, 1, 0, 1], atol=1e-6)


def test_degenerate_triangles_never_change_the_others():
    sphere = primitives.uv_sphere(6, 8)
    rng = np.random.default_rng(1)
    junk = rng.integers(0, sphere.vertex_count, (40, 1))
    degenerate = np.hstack([junk, junk, rng.integers(0, sphere.vertex_count, (40, 1))])
    more = mesh(sphere.positions, sphere.uvs, np.vstack([sphere.faces, degenerate]),
                normals=sphere.normals)
    for mode in tangents.MODES:
        clean = tangents.compute(sphere, TangentOptions(mode)).corner_tangents
        r = tangents.compute(more, TangentOptions(mode))
        np.testing.assert_array_equal(r.corner_tangents[:len(clean)], clean)
        assert r.report.degenerate_triangle_count == 40


def test_zero_and_non_unit_normals_are_reported_and_handled():
    m = primitives.quad()
    m.normals[0] = 0
    m.normals[1] *= 2.0
    out, report = tangents.with_tangents(m)
    assert report.zero_normals.tolist() == [0] and report.non_unit_normals.tolist() == [1]
    np.testing.assert_allclose(out.normals[0], [0, 0, 1], atol=1e-7)  # area-weighted
    np.testing.assert_allclose(out.tangents, [[1, 0, 0, 1]] * 4, atol=1e-7)
    assert any("zero normals" in note for note in out.notes)


def test_modes_and_options():
    with pytest.raises(UsageError):
        TangentOptions(mode="fast")
    assert TangentOptions().mode == "mikktspace"  # issue 13: MikkTSpace is the default
    sphere = primitives.uv_sphere(8, 12)
    a = tangents.compute(sphere, TangentOptions("robust")).corner_tangents
    b = tangents.compute(sphere, TangentOptions("mikktspace")).corner_tangents
    assert angle_deg(a[..., :3], b[..., :3]).max() < 1e-4


def test_rejects_bad_arrays():
    m = primitives.quad()
    m.positions[0, 0] = np.nan
    with pytest.raises(MeshError, match="NaN"):
        tangents.compute(m)
    m = primitives.quad()
    m.faces[0, 0] = 9
    with pytest.raises(MeshError, match="out of range"):
        tangents.compute(m)


def test_unindexed_mesh_is_welded_like_mikktspace():
    sphere = primitives.uv_sphere(6, 10)
    corners = sphere.faces.ravel()
    soup = mesh(sphere.positions[corners], sphere.uvs[corners],
                np.arange(len(corners)).reshape(-1, 3), normals=sphere.normals[corners])
    a = tangents.compute(sphere).corner_tangents
    r = tangents.compute(soup)
    assert r.report.welded_vertex_count == len(np.unique(sphere.faces))  # corners re-welded
    assert angle_deg(a[..., :3], r.corner_tangents[..., :3]).max() < 1e-4
    np.testing.assert_array_equal(a[..., 3], r.corner_tangents[..., 3])


def test_weld_keeps_vertex_order_without_seams():
    sphere = primitives.uv_sphere(5, 7)
    out, _ = tangents.with_tangents(sphere)
    assert out.vertex_count == sphere.vertex_count
    np.testing.assert_array_equal(out.faces, sphere.faces)
    np.testing.assert_array_equal(out.positions, sphere.positions)
    assert out.tangents.dtype == np.float32 and out.tangents.shape == (sphere.vertex_count, 4)


def test_primitive_fronts_have_tangent_plus_x():
    for m in (primitives.cube(), primitives.cylinder(16), primitives.uv_sphere(16, 32)):
        out, report = tangents.with_tangents(m)
        front = np.flatnonzero((out.normals[:, 2] > 0.999))
        assert len(front), m.name
        np.testing.assert_allclose(out.tangents[front, :3], [[1, 0, 0]] * len(front), atol=2e-2)
        assert np.all(out.tangents[:, 3] == 1) and report.mirrored_triangle_count == 0


def test_orthonormal_fallback_is_unit_and_perpendicular():
    rng = np.random.default_rng(3)
    n = rng.normal(size=(500, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    n[:3] = [[0, 0, 1], [0, 0, -1], [1, 0, 0]]
    t = common.orthonormal_tangent(n)
    np.testing.assert_allclose(np.linalg.norm(t, axis=1), 1, atol=1e-12)
    assert np.abs(np.sum(t * n, 1)).max() < 1e-12
    np.testing.assert_allclose(t[0], [1, 0, 0])


def test_report_as_dict_is_json_ready():
    import json

    r = tangents.compute(mirrored_quad()).report
    data = json.loads(json.dumps(r.as_dict()))
    assert data["mirrored_triangles"] == 2 and data["degenerate_triangles"]["count"] == 0
    assert "mirrored" in r.summary()


# --- against MikkTSpace ----------------------------------------------------------------------

def khronos(model):
    folder = KHRONOS / model
    if not (folder / "mikktspace_corner_tangents.npz").is_file():
        pytest.skip(f"peer data {folder} absent (../shared/peer-data beside the repository, or "
                    "SURFMAPS_PEER_DATA)")
    return folder


@pytest.mark.parametrize("mode", tangents.MODES)
@pytest.mark.parametrize("model", MODELS)
def test_matches_mikktspace_per_corner(model, mode):
    folder = khronos(model)
    reference = np.load(folder / "mikktspace_corner_tangents.npz")
    loaded = meshes.load(folder / f"{model}.glb")
    assert len(loaded) == 1
    m = loaded[0]
    np.testing.assert_array_equal(m.faces, reference["p0_faces"])
    np.testing.assert_array_equal(m.positions, reference["p0_positions"])
    r = tangents.compute(m, TangentOptions(mode))
    ref = reference["p0_corner_tangents"]
    angle = angle_deg(r.corner_tangents[..., :3], ref[..., :3]).ravel()
    assert np.percentile(angle, 95) < 0.01
    assert angle.max() < 0.1
    assert np.mean(r.corner_tangents[..., 3] == ref[..., 3]) == 1.0
    assert_valid_frames(r, m.normals, m.faces)
    out = tangents.weld(m, r.corner_tangents)
    np.testing.assert_array_equal(out.tangents[out.faces], r.corner_tangents)


def test_matches_blenders_exported_tangents():
    folder = khronos("NormalTangentMirrorTest")
    m = meshes.load(folder / "NormalTangentMirrorTest.glb")[0]
    assert m.tangents is not None and int(np.sum(m.tangents[:, 3] < 0)) == 80
    out, _ = tangents.with_tangents(m)
    assert out.vertex_count == m.vertex_count  # Blender already split the mirror lines
    angle = angle_deg(out.tangents[:, :3], m.tangents[:, :3])
    assert np.percentile(angle, 95) < 0.01 and angle.max() < 0.1
    np.testing.assert_array_equal(out.tangents[:, 3], m.tangents[:, 3])


# --- properties ------------------------------------------------------------------------------

@st.composite
def random_meshes(draw):
    vertex_count = draw(st.integers(3, 12))
    face_count = draw(st.integers(1, 16))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    grid = draw(st.sampled_from([None, 2, 4]))  # coarse grids make coincident/collinear cases
    positions = rng.normal(size=(vertex_count, 3))
    uvs = rng.uniform(-1, 2, size=(vertex_count, 2))
    if grid:
        positions = np.round(positions * grid) / grid
        uvs = np.round(uvs * grid) / grid
    faces = rng.integers(0, vertex_count, size=(face_count, 3))
    normal_kind = draw(st.sampled_from(["random", "area", "zero"]))
    if normal_kind == "random":
        normals = rng.normal(size=(vertex_count, 3))
    else:
        normals = meshes.area_weighted_normals(positions, faces).astype(np.float64)
        if normal_kind == "zero":
            normals[0] = 0
    return mesh(positions, uvs, faces, normals=normals)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(m=random_meshes(), mode=st.sampled_from(tangents.MODES))
def test_property_frames_are_always_valid(m, mode):
    r = tangents.compute(m, TangentOptions(mode))
    assert_valid_frames(r, r.normals, m.faces, given=m.normals)
    out = tangents.weld(m, r.corner_tangents)
    np.testing.assert_array_equal(out.tangents[out.faces], r.corner_tangents)
    np.testing.assert_array_equal(out.positions[out.faces], m.positions[m.faces])
    b = meshes.binormals(r.normals[m.faces].reshape(-1, 3), r.corner_tangents.reshape(-1, 4))
    np.testing.assert_allclose(np.linalg.norm(b, axis=1), 1, atol=1e-5)  # no singular frame


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_property_planar_affine_map_gives_exact_du(seed):
    """Any non-degenerate affine UV map of a plane: T = ∂P/∂u and B = w·cross(N, T) = ∂P/∂v.

    The normal is either side of the plane, with the winding made to agree with it; then the
    UV orientation of each face is that side, and w (= sign of the UV determinant, as in
    MikkTSpace) must make the rebuilt bitangent point along ∂P/∂v.
    """
    rng = np.random.default_rng(seed)
    jacobian = rng.normal(size=(3, 2))  # P = J · (u, v)
    normal = np.cross(jacobian[:, 0], jacobian[:, 1])
    if np.linalg.norm(normal) < 0.1:
        return
    side = rng.choice([-1.0, 1.0])
    normal = side * normal / np.linalg.norm(normal)
    uvs = rng.uniform(0, 1, size=(6, 2))
    positions = uvs @ jacobian.T
    faces = np.array([[0, 1, 2], [2, 3, 4], [1, 4, 5], [0, 2, 4]])
    det = [np.linalg.det(np.c_[uvs[f[1]] - uvs[f[0]], uvs[f[2]] - uvs[f[0]]]) for f in faces]
    longest = [max(np.sum((uvs[f[i]] - uvs[f[i - 1]]) ** 2) for i in range(3)) for f in faces]
    if min(abs(d) / l for d, l in zip(det, longest)) < 0.05:
        return  # a sliver: float32 rounding (ours and MikkTSpace's) exceeds the tolerance below
    faces = np.array([f if d * side > 0 else f[[0, 2, 1]] for f, d in zip(faces, det)])
    m = mesh(positions, uvs, faces, normals=np.tile(normal, (6, 1)))
    r = tangents.compute(m)
    if r.report.degenerate_triangle_count:
        return
    expected = jacobian[:, 0] / np.linalg.norm(jacobian[:, 0])
    assert angle_deg(r.corner_tangents[..., :3], expected).max() < 1e-3
    assert np.all(r.corner_tangents[..., 3] == side)
    b = meshes.binormals(np.tile(normal, (12, 1)), r.corner_tangents.reshape(-1, 4))
    assert np.all(b @ jacobian[:, 1] > 0)


# --- against the npm mikktspace package itself (when installed) -----------------------------

MIKK = Path(__file__).resolve().parent / "peers" / "mikktspace"


def npm_mikktspace(m):
    """Per-corner tangents from npm mikktspace (WebAssembly), via tests/peers/mikktspace/bench.js."""
    import os
    import shutil
    import subprocess
    import tempfile

    if shutil.which("node") is None or not (MIKK / "node_modules" / "mikktspace").is_dir():
        pytest.skip("npm mikktspace not installed (cd tests/peers/mikktspace && npm ci)")
    corners = m.faces.ravel()
    with tempfile.TemporaryDirectory() as folder:
        for name in ("positions", "normals", "uvs"):
            np.ascontiguousarray(getattr(m, name)[corners], "<f4").tofile(os.path.join(folder, f"{name}.f32"))
        subprocess.run(["node", str(MIKK / "bench.js"), folder, "1"], check=True,
                       capture_output=True, timeout=60)
        return np.fromfile(os.path.join(folder, "tangents.f32"), "<f4").reshape(-1, 3, 4)


def partly_mirrored_sphere():
    s = primitives.uv_sphere(12, 16)
    s.uvs[s.positions[:, 0] > 0.3, 0] *= -1  # a mirrored cap: seams where handedness flips
    s.name = "partly mirrored sphere"
    return s


@pytest.mark.parametrize("make", [partly_mirrored_sphere, mirrored_quad, primitives.cube,
                                  lambda: primitives.cylinder(9), alternating_fan],
                         ids=["mirrored-sphere", "mirrored-quad", "cube", "cylinder", "fan"])
@pytest.mark.peers
def test_agrees_with_npm_mikktspace(make):
    m = make()
    reference = npm_mikktspace(m)
    for mode in tangents.MODES:
        ours = tangents.compute(m, TangentOptions(mode)).corner_tangents
        assert angle_deg(ours[..., :3], reference[..., :3]).max() < 1e-3
        np.testing.assert_array_equal(ours[..., 3], reference[..., 3])


@pytest.mark.peers
def test_where_mikktspace_has_no_frame_we_still_give_one():
    # A zero-area triangle with a valid UV footprint: MikkTSpace writes zero tangents on two of
    # its corners; we give the vertex's tangent (or the fallback), unit and ⟂ N.
    quad = primitives.quad()
    m = with_extra(quad, [[0.0, -1.0, 0.0]], [[0.2, 0.3]], [[0, 0, 0]])
    m.faces[-1] = [0, 1, 4]
    reference = npm_mikktspace(m)
    assert (np.linalg.norm(reference[2, :, :3], axis=-1) < 0.5).sum() == 2
    for mode in tangents.MODES:
        r = tangents.compute(m, TangentOptions(mode))
        assert_valid_frames(r, m.normals, m.faces)
        np.testing.assert_array_equal(r.corner_tangents[:2], reference[:2])
