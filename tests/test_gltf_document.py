"""surfmaps.gltf.document: faithful round trips of real models, strict spec checks (issue 13.1, 16.5)."""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps.cli.main import cli
from surfmaps.errors import MeshError
from surfmaps.gltf import accessors
from surfmaps.gltf import document as gd
from surfmaps.gltf import save as gltf_save

from conftest import KHRONOS, REPO, khronos_models, needs_peer_data
from gltf_fixtures import build, grid, write_glb, write_gltf

VALIDATOR = REPO / "tests" / "peers" / "node_modules" / "gltf-validator"
MODELS = sorted(p for p in KHRONOS.glob("*/*") if p.suffix in (".glb", ".gltf"))
LANTERN = KHRONOS / "Lantern"
BOX = KHRONOS / "BoxTextured" / "BoxTextured.glb"
needs_validator = pytest.mark.skipif(
    shutil.which("node") is None or not VALIDATOR.is_dir(),
    reason="gltf-validator not installed (run `npm ci` in tests/peers; .ci/run does)")


def run(*args):
    return CliRunner().invoke(cli, [str(a) for a in args])


def validate(*files):
    out = subprocess.run(["node", str(REPO / "tests" / "peers" / "validate_gltf.js"), *map(str, files)],
                         capture_output=True, text=True, timeout=300)
    reports = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
    assert out.returncode == 0, out.stdout + out.stderr
    return reports


def problems(report):
    """(errors, warnings, the set of their codes) of one validator report."""
    issues = report["issues"]
    codes = {m["code"] for m in issues["messages"] if m["severity"] <= 1}
    return issues["numErrors"], issues["numWarnings"], codes


#: Top-level arrays that ``tangents`` must write back exactly as they were.
UNCHANGED = ("nodes", "scenes", "materials", "textures", "samplers", "animations", "skins",
             "cameras", "extensionsUsed", "extensionsRequired", "asset", "scene", "extras",
             "extensions")


def corner_values(doc, prim, name):
    """An attribute per triangle corner: comparable across a vertex split."""
    return accessors.read_accessor(doc, prim["attributes"][name], normalize=False)[
        gd.primitive_faces(doc, prim, "")]


def assert_only_tangents_differ(source, result):
    a, b = gd.load(source), gd.load(result)
    for key in UNCHANGED:
        assert a.json.get(key) == b.json.get(key), key
    assert len(a.items("meshes")) == len(b.items("meshes"))
    assert len(a.items("images")) == len(b.items("images"))
    for index in range(len(a.items("images"))):
        assert gd.image_bytes(a, index) == gd.image_bytes(b, index)  # bytes, not pixels
    for ma, mb in zip(a.items("meshes"), b.items("meshes")):
        assert len(ma["primitives"]) == len(mb["primitives"])
        assert {k: v for k, v in ma.items() if k != "primitives"} == \
            {k: v for k, v in mb.items() if k != "primitives"}
        for pa, pb in zip(ma["primitives"], mb["primitives"]):
            assert set(pa["attributes"]) - {"TANGENT"} == set(pb["attributes"]) - {"TANGENT"}
            assert pa.get("material") == pb.get("material") and pa.get("extras") == pb.get("extras")
            assert len(pa.get("targets") or []) == len(pb.get("targets") or [])
            if pa.get("mode", 4) not in (4, 5, 6):
                continue
            for name in set(pa["attributes"]) - {"TANGENT"}:
                np.testing.assert_array_equal(corner_values(a, pa, name), corner_values(b, pb, name))
    for animation_a, animation_b in zip(a.items("animations"), b.items("animations")):
        for sa, sb in zip(animation_a["samplers"], animation_b["samplers"]):
            for key in ("input", "output"):
                np.testing.assert_array_equal(accessors.read_accessor(a, sa[key]), accessors.read_accessor(b, sb[key]))
    for skin_a, skin_b in zip(a.items("skins"), b.items("skins")):
        if "inverseBindMatrices" in skin_a:
            np.testing.assert_array_equal(accessors.read_accessor(a, skin_a["inverseBindMatrices"]),
                                          accessors.read_accessor(b, skin_b["inverseBindMatrices"]))
    return a, b


@pytest.mark.parametrize("flags", [(), ("--all", "--overwrite")], ids=["default", "all-overwrite"])
@pytest.mark.parametrize("model", khronos_models())
def test_tangents_round_trip_keeps_everything_but_tangents(tmp_path, model, flags):
    outputs = []
    for ext in (".glb", ".gltf"):
        target = tmp_path / ext[1:] / f"{model.stem}{ext}"
        target.parent.mkdir()
        result = run("tangents", model, "-o", target, "--json", *flags)
        assert result.exit_code == 0, result.output
        report = json.loads(result.stdout)
        _, out = assert_only_tangents_differ(model, target)
        statuses = [m["status"] for m in report["meshes"]]
        for entry, (_, _, _, prim) in zip(report["meshes"], gd.primitives(out)):
            if entry["status"] in ("computed", "replaced"):
                tangent = accessors.read_accessor(out, prim["attributes"]["TANGENT"])
                np.testing.assert_allclose(np.linalg.norm(tangent[:, :3], axis=1), 1, atol=1e-5)
                assert set(np.unique(tangent[:, 3])) <= {-1.0, 1.0}
        if flags:
            assert all(s in ("computed", "replaced", "skipped") for s in statuses)
        outputs.append(target)
    if shutil.which("node") is not None and VALIDATOR.is_dir():
        before, *after = validate(model, *outputs)
        errors, warnings, codes = problems(before)
        for report in after:
            e, w, c = problems(report)
            # No new errors or warnings: the inputs' own ones (CesiumMan's and RiggedFigure's
            # unnormalised weights) stay; NormalTangentTest's "generated tangent space" goes.
            assert e <= errors and w <= warnings and c <= codes, (report["file"], c - codes)


@needs_peer_data(KHRONOS)
def test_the_shared_models_cover_what_the_check_needs():
    """The round trip above means something only if the models carry the features."""
    docs = {p.stem: gd.load(p) for p in MODELS}
    assert any(d.items("skins") and d.items("animations") for d in docs.values())
    assert any(not d.items("buffers")[0].get("uri") is None for d in docs.values())  # a .gltf + .bin
    assert any(d.image_files for d in docs.values())  # external images
    assert any("TANGENT" in p["attributes"] for d in docs.values() for *_, p in gd.primitives(d))
    assert any(any("matrix" in n or "rotation" in n or "translation" in n for n in d.items("nodes"))
               for d in docs.values())


@needs_peer_data(LANTERN)
def test_gltf_output_beside_its_input_keeps_image_references(tmp_path):
    source = LANTERN
    for item in source.iterdir():
        shutil.copy(item, tmp_path / item.name)
    result = run("tangents", tmp_path / "Lantern.gltf", "-o", tmp_path / "Lantern_t.gltf", "--overwrite")
    assert result.exit_code == 0, result.output
    written = json.loads((tmp_path / "Lantern_t.gltf").read_text())
    assert [i["uri"] for i in written["images"]] == \
        [i["uri"] for i in json.loads((source / "Lantern.gltf").read_text())["images"]]
    assert written["buffers"] == [{"byteLength": written["buffers"][0]["byteLength"],
                                   "uri": "Lantern_t.bin"}]
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary left


@needs_peer_data(LANTERN)
def test_gltf_output_elsewhere_copies_images(tmp_path):
    (tmp_path / "out").mkdir()
    result = run("tangents", LANTERN / "Lantern.gltf", "-o",
                 tmp_path / "out" / "l.gltf")
    assert result.exit_code == 0, result.output
    for name in ("Lantern_normal.png", "Lantern_emissive.png", "l.bin", "l.gltf"):
        assert (tmp_path / "out" / name).is_file()
    assert (tmp_path / "out" / "Lantern_normal.png").read_bytes() == \
        (LANTERN / "Lantern_normal.png").read_bytes()


# --- malformed input: refused, one line naming the file ------------------------------------


def quad_doc():
    positions, normals, uvs, indices = grid(1)
    return build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs},
                   "indices": indices}])


def _stride_too_small(doc):
    doc["bufferViews"][0]["byteStride"] = 8  # POSITION VEC3 FLOAT is 12 bytes


def _float_indices(doc):
    doc["accessors"][3]["componentType"] = 5126


def _accessor_too_long(doc):
    doc["accessors"][0]["count"] = 1000


def _view_past_buffer(doc):
    doc["bufferViews"][1]["byteLength"] = 10**6


def _unknown_required(doc):
    doc["extensionsUsed"] = doc["extensionsRequired"] = ["EXT_unknown_magic"]


def _draco(doc):
    doc["extensionsUsed"] = ["KHR_draco_mesh_compression"]


def _misaligned(doc):
    doc["accessors"][0]["byteOffset"] = 2


def _index_out_of_range(doc):
    doc["accessors"][3]["componentType"] = 5121  # reinterpret uint32 bytes as uint8: fine …
    doc["accessors"][3]["count"] = 6
    doc["accessors"][0]["count"] = doc["accessors"][1]["count"] = doc["accessors"][2]["count"] = 1


def _unequal_counts(doc):
    doc["accessors"][1]["count"] = 2


@pytest.mark.parametrize("breaks, message", [
    (_stride_too_small, "byteStride 8 .* smaller than one VEC3 of FLOAT"),
    (_float_indices, "indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"),
    (_accessor_too_long, r"accessors\[0\] reads .* bytes of bufferViews\[0\]"),
    (_view_past_buffer, r"bufferViews\[1\] ends at byte"),
    (_unknown_required, "requires extension EXT_unknown_magic"),
    (_draco, "KHR_draco_mesh_compression compressed data is not supported"),
    (_misaligned, "byteOffset must be a non-negative multiple of 4"),
    (_index_out_of_range, "index .* out of range"),
    (_unequal_counts, "attributes have different counts"),
])
@pytest.mark.parametrize("command", ["tangents", "bounds"])
def test_malformed_gltf_is_refused(tmp_path, breaks, message, command):
    doc, blob = quad_doc()
    breaks(doc)
    path = write_glb(tmp_path / "bad.glb", doc, blob)
    with pytest.raises(MeshError, match=message):
        gd.load(path) if breaks is not _index_out_of_range else \
            gd.primitive_faces(gd.load(path), gd.load(path).json["meshes"][0]["primitives"][0], "p")
    out = tmp_path / "out.glb"
    result = run(command, path, *(["-o", out, "--all"] if command == "tangents" else []))
    assert result.exit_code == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"surfmaps: {path}: "), lines
    assert not out.exists()


@pytest.mark.parametrize("data, message", [
    (b"glTF" + (2).to_bytes(4, "little") + (999).to_bytes(4, "little") + b"\0" * 8, "GLB header says 999"),
    (b"glTF" + (1).to_bytes(4, "little") + (20).to_bytes(4, "little") + b"\0" * 8, "GLB version 1"),
    (b'{"asset": {"version": "1.0"}}', "not a glTF 2.0 file"),
    (b'{"asset": {"version": "2.0"}, "x": NaN}', "invalid JSON"),
])
def test_broken_containers(tmp_path, data, message):
    path = tmp_path / "broken.glb"
    path.write_bytes(data)
    with pytest.raises(MeshError, match=message):
        gd.load(path)


def test_json_errors_do_not_quote_the_file(tmp_path):
    path = tmp_path / "secret.gltf"
    path.write_text("password=hunter2\n")
    with pytest.raises(MeshError) as info:
        gd.load(path)
    assert "hunter2" not in str(info.value) and "password" not in str(info.value)


def test_sparse_and_normalized_accessors_read_per_spec(tmp_path):
    positions, normals, uvs, indices = grid(1)
    doc, blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs},
                        "indices": indices}])
    blob = bytearray(blob)
    # UNSIGNED_BYTE normalised colours (255 → 1.0, 51 → 0.2), and a sparse override of vertex 2.
    start = len(blob)
    blob.extend(bytes([255, 0, 51, 255] * 4))
    sparse_start = len(blob)
    blob.extend((2).to_bytes(4, "little") + np.float32([7, 8, 9]).tobytes())
    doc["bufferViews"] += [{"buffer": 0, "byteOffset": start, "byteLength": 16},
                           {"buffer": 0, "byteOffset": sparse_start, "byteLength": 16}]
    doc["accessors"].append({"bufferView": 4, "componentType": 5121, "normalized": True,
                             "count": 4, "type": "VEC4"})
    doc["accessors"].append({"componentType": 5126, "count": 4, "type": "VEC3",
                             "sparse": {"count": 1, "indices": {"bufferView": 5, "componentType": 5125},
                                        "values": {"bufferView": 5, "byteOffset": 4}}})
    doc["buffers"][0]["byteLength"] = len(blob)
    loaded = gd.load(write_glb(tmp_path / "s.glb", doc, blob))
    np.testing.assert_allclose(accessors.read_accessor(loaded, 4), [[1, 0, 0.2, 1]] * 4, atol=1e-7)
    np.testing.assert_array_equal(accessors.read_accessor(loaded, 4, normalize=False), [[255, 0, 51, 255]] * 4)
    np.testing.assert_array_equal(accessors.read_accessor(loaded, 5), [[0, 0, 0], [0, 0, 0], [7, 8, 9], [0, 0, 0]])


def test_interleaved_views_read_through_their_stride(tmp_path):
    positions, normals, uvs, indices = grid(1)
    interleaved = np.hstack([positions, normals]).astype(np.float32)  # 24-byte stride
    doc, blob = build([{"attributes": {"POSITION": interleaved[:, :3].copy()}, "indices": indices}])
    blob = interleaved.tobytes() + blob[positions.nbytes:]
    doc["bufferViews"][0].update(byteLength=interleaved.nbytes, byteStride=24)
    doc["accessors"].append({"bufferView": 0, "byteOffset": 12, "componentType": 5126,
                             "count": 4, "type": "VEC3"})
    doc["bufferViews"][1]["byteOffset"] = interleaved.nbytes
    doc["buffers"][0]["byteLength"] = len(blob)
    loaded = gd.load(write_glb(tmp_path / "i.glb", doc, blob))
    np.testing.assert_array_equal(accessors.read_accessor(loaded, 0), positions)
    np.testing.assert_array_equal(accessors.read_accessor(loaded, 2), normals)


def test_failed_multi_file_write_leaves_nothing(tmp_path, monkeypatch):
    doc, blob = quad_doc()
    loaded = gd.load(write_gltf(tmp_path, "q.gltf", doc, blob))
    (tmp_path / "out").mkdir()
    calls = []

    def failing_replace(source, target):
        calls.append(target)
        if len(calls) == 2:  # the .bin went in, the .gltf fails
            raise OSError("disk full")
        return real_replace(source, target)

    import surfmaps.gltf.save as gs
    real_replace = gs.os.replace
    monkeypatch.setattr(gs.os, "replace", failing_replace)
    with pytest.raises(OSError):
        gltf_save.save(loaded, tmp_path / "out" / "q.gltf")
    assert list((tmp_path / "out").iterdir()) == []


def test_randomly_mistyped_documents_fail_with_one_clean_error(tmp_path):
    """Any property replaced by a value of another JSON type: either the file still works or a
    SurfmapsError (one line naming the file) comes out, never another exception."""
    import copy
    import random

    from surfmaps.errors import SurfmapsError
    from surfmaps.mesh import gltf_tangents, meshes

    from gltf_fixtures import normal_material

    positions, normals, uvs, indices = grid(2)
    materials, extra = normal_material(transform={"rotation": 0.3})
    doc, blob = build([{"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs},
                        "indices": indices, "material": 0}], materials=materials, extra=extra)
    values = [None, -1, 0, 3, 10**9, "x", [], {}, [1], 1.5, True, "../x", {"a": 1}]

    def paths(node, prefix=()):
        yield prefix
        items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
        for key, value in items:
            yield from paths(value, prefix + (key,))

    every = list(paths(doc))[1:]
    rng = random.Random(0)
    for _ in range(300):
        mutated = copy.deepcopy(doc)
        for _ in range(rng.randint(1, 2)):
            where, target = rng.choice(every), mutated
            try:
                for key in where[:-1]:
                    target = target[key]
                target[where[-1]] = copy.deepcopy(rng.choice(values))
            except (KeyError, IndexError, TypeError):
                pass  # the path vanished under the first mutation
        path = write_glb(tmp_path / "m.glb", mutated, blob)
        try:
            loaded = gd.load(path)
            gltf_tangents.add_tangents(loaded, all_primitives=True)
            gltf_save.save(loaded, tmp_path / "o.glb")
            meshes.load(path)
        except SurfmapsError as error:
            assert str(error).startswith(str(path)) and "\n" not in str(error)


@needs_peer_data(BOX, LANTERN)
def test_material_edits_touch_only_the_material(tmp_path):
    """add or replace normalTexture / our extension on one material of a real model."""
    source = BOX
    doc = gd.load(source)
    png = (LANTERN / "Lantern_baseColor.png").read_bytes()
    image = gd.add_image(doc, png, "image/png", name="surface")
    texture = gd.add_texture(doc, image, {"wrapS": 10497, "wrapT": 10497})
    gd.set_normal_texture(doc, 0, texture, scale=0.5)
    gd.set_extension(doc, doc.json["materials"][0], "SURFMAPS_parallax", {"scale": 0.05})
    from surfmaps.mesh import gltf_tangents

    # The material now has a normal map, so its primitive needs tangents (else the validator
    # warns MESH_PRIMITIVE_GENERATED_TANGENT_SPACE).
    assert [r.status for r in gltf_tangents.add_tangents(doc)] == ["computed"]
    before = gd.load(source)
    for ext in (".glb", ".gltf"):
        out = tmp_path / f"edited{ext}"
        gltf_save.save(doc, out)
        after = gd.load(out)
        for key in ("nodes", "scenes", "animations", "skins", "asset"):
            assert after.json.get(key) == before.json.get(key), key
        material, old = after.json["materials"][0], before.json["materials"][0]
        assert {k: v for k, v in material.items() if k not in ("normalTexture", "extensions")} == old
        assert material["normalTexture"] == {"index": texture, "scale": 0.5}
        assert material["extensions"] == {"SURFMAPS_parallax": {"scale": 0.05}}
        assert after.json["extensionsUsed"] == ["SURFMAPS_parallax"]
        assert gd.image_bytes(after, image) == png
        assert gd.image_bytes(after, 0) == gd.image_bytes(before, 0)
        if shutil.which("node") and VALIDATOR.is_dir():
            (report,) = validate(out)
            errors, warnings, codes = problems(report)
            assert errors == 0 and codes <= {"IMAGE_FEATURES_UNSUPPORTED"}, codes  # BoxTextured's own
