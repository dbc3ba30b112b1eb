"""A baked surfmaps asset read back strictly (issue 16 items 1, 4, 6): every malformed
property, index, image or extension value is one line, never a traceback; ``validate`` fails on
NaN statistics and prints valid JSON; a bake writes its outputs all or none."""

from __future__ import annotations

import base64
import copy
import json
import os
import random
import struct
import zlib

import numpy as np
import pytest
from click.testing import CliRunner

from surfmaps import validate
from surfmaps.bake import scene as bake
from surfmaps.cli.main import cli
from surfmaps.errors import InputError, OutputError, SurfmapsError
from surfmaps.files import images
from surfmaps.material import gltf_read, inputs
from surfmaps.material.records import Material, Scene, SceneMesh


def _bake(folder, formats=("gltf",), method="pom", **material):
    heights = np.linspace(0, 1, 256, dtype=np.float32).reshape(16, 16)
    images.write_image(folder / "h.png", heights, bits=8)
    material = Material(name="m", method=method, height_map=str(folder / "h.png"), shadows=True,
                        **material)
    scene = Scene(materials={"m": material},
                  meshes=[SceneMesh(source="quad", material="m")], path=str(folder / "s.toml"))
    return bake.bake_scene(scene, folder / "out", formats, validate=False)


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    folder = tmp_path_factory.mktemp("asset")
    _bake(folder)
    return folder / "out"


def _write(baked, document, name="m.gltf"):
    path = baked / name
    path.write_text(json.dumps(document).replace('"__1e400__"', "1e400"))
    return path


def test_the_baked_asset_reads_back(baked):
    (asset,) = gltf_read.read_materials(baked / "s.gltf")
    assert asset.material.method == "pom" and asset.material.shadows
    assert asset.surface_map.shape == (16, 16, 4)


def test_randomly_mistyped_assets_fail_with_one_clean_error(baked):
    """Any property of the baked document replaced by a value of another type or an
    out-of-range index: either it still reads or one SurfmapsError line naming the file comes
    out (what validate and preview print), never another exception."""
    document = json.loads((baked / "s.gltf").read_text())
    values = [None, -1, 0, 3, 10**9, 1e300, -1e9, "x", [], {}, [1], 1.5, True, "../x", {"a": 1},
              "data:image/png;base64,AAAA", "/etc/passwd"]

    def paths(node, prefix=()):
        yield prefix
        items = node.items() if isinstance(node, dict) else \
            enumerate(node) if isinstance(node, list) else ()
        for key, value in items:
            yield from paths(value, prefix + (key,))

    every = [p for p in paths(document) if p][:]
    # weigh the parts the asset reader itself reads (materials, textures, images, samplers)
    ours = [p for p in every if p[0] in ("materials", "textures", "images", "samplers")]
    rng = random.Random(1)
    outcomes = {"read": 0, "refused": 0}
    for _ in range(300):
        mutated = copy.deepcopy(document)
        for _ in range(rng.randint(1, 2)):
            where, target = rng.choice(ours if rng.random() < 0.8 else every), mutated
            try:
                for key in where[:-1]:
                    target = target[key]
                target[where[-1]] = copy.deepcopy(rng.choice(values))
            except (KeyError, IndexError, TypeError):
                pass
        path = _write(baked, mutated)
        try:
            inputs.load_input(path)
            outcomes["read"] += 1
        except SurfmapsError as error:
            assert str(error).startswith(str(path)) and "\n" not in str(error), error
            outcomes["refused"] += 1
    assert outcomes["refused"] > 100 and outcomes["read"] > 0, outcomes  # both paths ran


@pytest.mark.parametrize("command", ["validate", "preview"])
def test_mutated_assets_through_validate_and_preview_are_one_line(baked, command, tmp_path):
    """The commands themselves on mutated assets (tiny renders): exit 0, 4 (a failed
    comparison) or 3 (no OpenGL), else exactly one ``surfmaps:`` line and exit 1; never an
    exception out of the command."""
    document = json.loads((baked / "s.gltf").read_text())
    material = document["materials"][0]
    extension = material["extensions"]["SURFMAPS_parallax"]
    edits = [lambda: extension.update(maxSteps=10**9), lambda: extension.update(scale=-1),
             lambda: material["normalTexture"].update(index=3),
             lambda: document["textures"][0].update(source="0"),
             lambda: document["images"][0].update(uri="pipe.png"),
             lambda: document["images"][0].update(uri="/etc/passwd"),
             lambda: material.update(extras=[]), lambda: document.update(materials={}),
             lambda: None]
    if not (baked / "pipe.png").exists():
        os.mkfifo(baked / "pipe.png")
    for edit in edits:
        document = json.loads((baked / "s.gltf").read_text())
        material = document["materials"][0]
        extension = material["extensions"]["SURFMAPS_parallax"]
        edit()
        path = _write(baked, document)
        argv = [command, str(path), "--size", "16x16"]
        if command == "preview":
            argv += ["-o", str(tmp_path / "p.png")]
        result = CliRunner().invoke(cli, argv)
        assert isinstance(result.exception, (SystemExit, type(None))), result.exception
        if result.exit_code == 1:
            lines = [line for line in result.stderr.splitlines() if line.strip()]
            assert len(lines) == 1 and lines[0].startswith("surfmaps: "), result.stderr
        else:
            assert result.exit_code in (0, 3, 4), (result.exit_code, result.stderr)


def _extension(document):
    return document["materials"][0]["extensions"]["SURFMAPS_parallax"]


@pytest.mark.parametrize("edit, key", [
    (lambda e: e.update(maxSteps=10**9), "maxSteps"),
    (lambda e: e.update(minSteps=0), "minSteps"),
    (lambda e: e.update(minSteps=40, maxSteps=8), "minSteps"),
    (lambda e: e.update(scale=-1), "scale"),
    (lambda e: e.update(scale="0.05"), "scale"),
    (lambda e: e.update(maxSteps=7.5), "maxSteps"),
    (lambda e: e.update(maxSteps=True), "maxSteps"),
    (lambda e: e["shadows"].update(steps=10**9), "shadows.steps"),
    (lambda e: e["shadows"].update(steps=0), "shadows.steps"),
    (lambda e: e.update(scale="__1e400__"), "scale"),  # a literal json.loads reads as inf
    (lambda e: e.update(shadows=3), "shadows"),
    (lambda e: e.update(silhouettes="yes"), "silhouettes"),
])
def test_extension_values_outside_the_documented_ranges_are_refused(baked, edit, key):
    document = json.loads((baked / "s.gltf").read_text())
    edit(_extension(document))
    path = _write(baked, document)
    with pytest.raises(InputError) as caught:
        gltf_read.read_materials(path)
    message = str(caught.value)
    assert f"SURFMAPS_parallax.{key}" in message and "\n" not in message, message
    # and the command: one line, exit 1, before any rendering
    result = CliRunner().invoke(cli, ["validate", str(path)])
    assert result.exit_code == 1 and result.stderr.count("\n") == 1, result.stderr


@pytest.mark.parametrize("edit, words", [
    (lambda d: d["materials"][0]["normalTexture"].update(index=7), "normalTexture.index"),
    (lambda d: d["materials"][0]["normalTexture"].update(index="0"), "normalTexture.index"),
    (lambda d: d["textures"][0].pop("source"), "has no image"),
    (lambda d: d["textures"][0].update(source=5), "source"),
    (lambda d: d["textures"][0].update(sampler=9), "sampler"),
    (lambda d: d["images"][0].update(uri="missing.png"), "no such file|not found"),
    (lambda d: d["images"][0].update(uri="../../x.png"), "refers outside the root"),
    (lambda d: d["materials"][0]["pbrMetallicRoughness"].update(baseColorFactor=[1, 2, 1, 1]),
     "baseColorFactor"),
    (lambda d: d["materials"][0]["extras"]["surfmaps"].update(shininess=-1), "shininess"),
    (lambda d: d["materials"][0]["extras"]["surfmaps"].update(ambient="red"), "ambient"),
])
def test_wrong_types_indices_and_missing_images_are_one_line(baked, edit, words):
    document = json.loads((baked / "s.gltf").read_text())
    edit(document)
    path = _write(baked, document)
    with pytest.raises(SurfmapsError, match=words) as caught:
        gltf_read.read_materials(path)
    assert "\n" not in str(caught.value)


def _second_node(document, **node):
    document["nodes"].append({"mesh": 0, **node})
    document["scenes"][0]["nodes"].append(len(document["nodes"]) - 1)


@pytest.mark.parametrize("edit, words", [
    (lambda d: d.update(scene="0"), 'scene "0" does not name one of the 1 scenes'),
    (lambda d: d.update(scenes={"nodes": [0]}), "scenes must be an array of objects"),
    (lambda d: d["scenes"][0].update(nodes="0"), "scenes[0].nodes must be an array"),
    (lambda d: d["nodes"][0].update(matrix=[1, 2, 3]), "nodes[0].matrix must be 16 finite"),
    (lambda d: d["nodes"][0].update(matrix=["1"] * 16), "nodes[0].matrix must be 16 finite"),
    (lambda d: d["nodes"][0].update(rotation=[0, 0, "x", 1]), "nodes[0].rotation must be 4"),
    (lambda d: d["nodes"][0].update(mesh="x"), 'nodes[0].mesh "x" does not name one of'),
    (lambda d: d["nodes"][0].update(children=[7]), "nodes[0].children: 7 does not name"),
    (lambda d: d["materials"][0].update(normalTexture=[0]), "normalTexture must be an object"),
    (lambda d: d["materials"][0]["normalTexture"].update(texCoord=-1), "texCoord must be"),
    (lambda d: d["materials"][0].update(pbrMetallicRoughness=[]),
     "pbrMetallicRoughness must be an object"),
    (lambda d: d["accessors"].append({"componentType": 5126, "type": "VEC3", "count": 10**19}),
     "elements without a bufferView would take"),
])
def test_the_scene_graph_is_read_strictly_by_every_reader(baked, edit, words, tmp_path):
    """The whole-asset preview read the scene graph outside the strict reader: these gave
    TypeError, KeyError, ValueError, AttributeError or MemoryError tracebacks (issue 21,
    item 7). Now gltf_document.load refuses them, one line, for every command."""
    from surfmaps.gltf import document as gltf_document
    from surfmaps.render import asset_preview

    document = json.loads((baked / "s.gltf").read_text())
    edit(document)
    path = _write(baked, document)
    for read in (gltf_document.load, asset_preview.load_gltf_asset,
                 asset_preview.gltf_materials):
        with pytest.raises(SurfmapsError) as caught:
            read(path)
        assert words in str(caught.value) and "\n" not in str(caught.value), caught.value
    result = CliRunner().invoke(cli, ["preview", str(path), "-o", str(tmp_path / "p.png")])
    assert result.exit_code == 1 and result.stderr.count("\n") == 1, result.stderr
    assert words in result.stderr and not (tmp_path / "p.png").exists()


@pytest.mark.parametrize("placement", [{"matrix": [0] * 16}, {"scale": [0, 0, 0]},
                                       {"matrix": [1e308] * 16}])
def test_singular_or_overflowing_world_matrices_are_left_out_of_the_preview(baked, placement):
    """A node matrix of zeros (singular: its normal matrix, the inverse transpose, does not
    exist) raised LinAlgError from the renderer; a zero scale is legal glTF and draws nothing,
    so such a part is left out with a note, and a model of nothing else is one error."""
    from surfmaps.render import asset_preview

    document = json.loads((baked / "s.gltf").read_text())
    document["nodes"][0].update(placement)
    only = _write(baked, document)
    with pytest.raises(InputError, match="no mesh node has a world matrix that can be drawn"):
        asset_preview.load_gltf_asset(only)
    _second_node(document, translation=[2, 0, 0])
    asset = asset_preview.load_gltf_asset(_write(baked, document))
    assert len(asset.parts) == 1
    assert any(note.startswith("nodes[0]: its world matrix is singular") for note in asset.notes)
    assert np.isfinite(asset_preview.world_points(asset)).all()


def _two_textured_materials(folder, second_image: bytes):
    """A model of two grids side by side: material 0 normal-maps with a 1×1 PNG, material 1
    with ``second_image`` (an image file beside the model)."""
    import gltf_fixtures as gf

    positions, normals, uvs, indices = gf.grid(2)
    materials, extra = gf.normal_material()
    (folder / "second.ktx2").write_bytes(second_image)
    extra["images"].append({"uri": "second.ktx2"})
    extra["textures"].append({"source": 1})
    materials = [dict(materials[0], name="png"), {"name": "ktx", "normalTexture": {"index": 1}}]
    moved = positions + np.float32([3, 0, 0])
    doc, blob = gf.build([{"attributes": {"POSITION": p, "NORMAL": normals, "TEXCOORD_0": uvs},
                           "indices": indices, "material": m}
                          for m, p in enumerate((positions, moved))],
                         materials=materials, extra=extra)
    doc["nodes"] = [{"mesh": 0}]
    return gf.write_gltf(folder, "two.gltf", doc, blob)


#: The first bytes of a KTX2 file (its identifier), then some of a header.
KTX2 = b"\xabKTX 20\xbb\r\n\x1a\n" + bytes(64)


@pytest.mark.parametrize("image", [KTX2, b"\x89PNG\r\n\x1a\n-cut", b"RIFF\x00\x00\x00\x00WEBPVP8 "])
def test_an_image_the_preview_cannot_decode_is_left_out_with_a_note(tmp_path, image):
    """One KTX2 (or corrupt, or WebP) texture stopped the whole preview with exit 1 (issue 21,
    item 13): that material is drawn without it (lit only) and the rest as usual."""
    from surfmaps.render import asset_preview

    path = _two_textured_materials(tmp_path, image)
    asset = asset_preview.load_gltf_asset(path)
    methods = sorted((part.material.name, part.material.method) for part in asset.parts)
    assert methods == [("ktx", "blinn_phong"), ("png", "normal")]
    (note,) = [n for n in asset.notes if "drawn without it" in n]
    assert note.startswith("ktx.normalTexture: ") and "images[1]" in note, note
    found, notes = asset_preview.gltf_materials(path)
    assert [m.method for m, _s, _b in found] == ["normal", "blinn_phong"]
    assert any("drawn without it" in n for n in notes)


def test_an_undecodable_image_is_still_an_error_where_it_is_ours(baked):
    """A baked surfmaps material's own surface texture is read strictly: one line."""
    document = json.loads((baked / "s.gltf").read_text())
    document["images"][0]["uri"] = "second.ktx2"
    (baked / "second.ktx2").write_bytes(KTX2)
    with pytest.raises(SurfmapsError, match="not a PNG or JPEG image"):
        gltf_read.read_materials(_write(baked, document))


@pytest.mark.parametrize("uniform, value, words", [
    ("u_max_steps", "100000000", "u_max_steps: must be an integer in 1..256, not 100000000"),
    ("u_scale", "1e30", "u_scale: must be a number in [0, 10], not 1e+30"),
])
def test_baked_osgt_uniforms_are_checked_against_the_one_table(tmp_path, uniform, value, words):
    """The OSG reader set any uniform value it found (1e8 steps, a scale of 1e30); it checks
    them with parameters.RANGES now, as the TOML loader and the glTF reader do."""
    from surfmaps.bake import osg_read

    _bake(tmp_path, formats=("osgt",))
    (path,) = (tmp_path / "out").glob("*.osgt")
    text = path.read_text()
    start = text.index("{", text.index(f'Name "{uniform}"')) + 1
    bad = tmp_path / "out" / "bad.osgt"
    bad.write_text(text[:start] + f"\n {value} \n" + text[text.index("}", start):])
    assert osg_read.load_osgt_asset(path).parts  # the baked one reads
    with pytest.raises(InputError) as caught:
        osg_read.load_osgt_asset(bad)
    assert words in str(caught.value) and "\n" not in str(caught.value)


def _png_header_only(width, height):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6,
                                                              0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"")) + chunk(b"IEND", b""))


def test_image_bomb_in_a_data_uri_is_refused_from_its_header(baked):
    """A data: PNG that claims 20000² RGBA texels (6.4 GB as float32) is refused before any
    decoding: the header says so."""
    document = json.loads((baked / "s.gltf").read_text())
    bomb = base64.b64encode(_png_header_only(20000, 20000)).decode()
    document["images"][0] = {"uri": "data:image/png;base64," + bomb, "mimeType": "image/png"}
    path = _write(baked, document)
    with pytest.raises(InputError, match="20000x20000 pixels, more than"):
        gltf_read.read_materials(path)


def test_image_header_check_reads_png_and_jpeg_sizes():
    import cv2

    assert gltf_read.check_image_header(_png_header_only(3, 5), name="x") == ".png"
    ok, jpeg = cv2.imencode(".jpg", np.zeros((7, 9), np.uint8))
    assert gltf_read.check_image_header(jpeg.tobytes(), name="x", max_pixels=63) == ".jpg"
    with pytest.raises(InputError, match="9x7 pixels"):
        gltf_read.check_image_header(jpeg.tobytes(), name="x", max_pixels=62)
    with pytest.raises(InputError, match="not a PNG or JPEG"):
        gltf_read.check_image_header(b"GIF89a....", name="x")


def test_fifo_image_uri_does_not_hang(baked):
    document = json.loads((baked / "s.gltf").read_text())
    fifo = baked / "pipe.png"
    if not fifo.exists():
        os.mkfifo(fifo)
    document["images"][0]["uri"] = "pipe.png"
    with pytest.raises(SurfmapsError, match="not a regular file"):
        gltf_read.read_materials(_write(baked, document))


# -- validate: NaN statistics fail, JSON stays JSON --------------------------------------------

def test_a_nan_statistic_fails_the_view():
    """A NaN in the reference makes every colour statistic NaN; NaN > tolerance is False, so
    before this check such a view passed."""
    gpu = np.ones((4, 4, 4), np.float32)
    cpu = gpu.copy()
    cpu[..., 0] = np.nan
    study = np.zeros((4, 4, 4), np.float32)
    stats = validate.compare_view(gpu, study, cpu, study, (4, 4))
    assert not stats["passed"]
    assert any("non-finite statistics" in f and "color_p99" in f for f in stats["failures"])
    clean = validate.compare_view(gpu, study, gpu.copy(), study, (4, 4))
    assert clean["passed"], clean["failures"]


def _strict_loads(text):
    def refuse(name):
        raise ValueError(f"bare {name} in JSON")
    return json.loads(text, parse_constant=refuse)


def test_json_output_has_no_bare_nan(capsys):
    from surfmaps.cli.output import emit

    emit([{"color_p99": float("nan"), "uv": [1.0, float("inf")], "ok": 1.5,
           "nested": {"x": float("-inf")}}], as_json=True)
    parsed = _strict_loads(capsys.readouterr().out)
    assert parsed[0]["color_p99"] is None and parsed[0]["uv"] == [1.0, None]
    assert parsed[0]["nonfinite_fields"] == {"color_p99": "NaN", "uv[1]": "Infinity"}
    assert parsed[0]["nested"] == {"x": None, "nonfinite_fields": {"x": "-Infinity"}}
    assert parsed[0]["ok"] == 1.5


# -- bake: writable output checked first, outputs all or none -----------------------------------

def test_unwritable_output_is_refused_before_any_computation(tmp_path, monkeypatch):
    (tmp_path / "file").write_text("x")

    def never(*args, **kwargs):
        raise AssertionError("computed before the output folder was checked")

    monkeypatch.setattr(bake, "texture_pixels", never)
    monkeypatch.setattr(bake, "resolve_auto", never)
    scene = Scene(materials={"m": Material(name="m", method="phong")},
                  meshes=[SceneMesh(source="quad", material="m")])
    for out in (tmp_path / "file", tmp_path / "file" / "below"):
        with pytest.raises(OutputError, match="not a folder"):
            bake.bake_scene(scene, out, ("glb",), validate=False)
    result = CliRunner().invoke(cli, ["study", "-o", str(tmp_path / "file" / "below"), "--quick"])
    assert result.exit_code == 1 and "not a folder" in result.stderr
    assert result.stderr.count("\n") == 1


def _snapshot(folder):
    return {p.relative_to(folder).as_posix(): p.read_bytes()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_a_failed_move_restores_what_was_there(tmp_path, monkeypatch):
    """Bake once, then bake again with the third move into place failing: the folder holds
    exactly the first bake's bytes, and no staging folder is left."""
    _bake(tmp_path, ("gltf", "osgt"))
    before = _snapshot(tmp_path / "out")
    real_replace, calls = os.replace, []

    def flaky(source, target):
        # Only the moves from the staging folder into place count (not the writers' own
        # temporary-to-file renames inside the staging folder, nor the backups).
        into_place = ".bake-" in os.fspath(source) and ".bake-" not in os.fspath(target) \
            and "/.previous/" not in os.fspath(target)
        if into_place:
            calls.append(target)
            if len(calls) == 3:
                raise OSError(28, "No space left on device")
        return real_replace(source, target)

    monkeypatch.setattr(os, "replace", flaky)
    with pytest.raises(OutputError, match="No space left on device") as caught:
        _bake(tmp_path, ("gltf", "osgt"), scale=0.08)  # different bytes from the first bake
    assert "\n" not in str(caught.value)
    monkeypatch.setattr(os, "replace", real_replace)
    assert _snapshot(tmp_path / "out") == before
    assert not [p for p in (tmp_path / "out").iterdir() if p.name.startswith(".")]


def test_a_full_disk_while_writing_leaves_nothing(tmp_path, monkeypatch):
    real_write = images.write_image

    def full(path, *args, **kwargs):
        if ".bake-" in os.fspath(path):  # the bake's staged outputs, not the test's input
            raise OSError(28, "No space left on device")
        return real_write(path, *args, **kwargs)

    monkeypatch.setattr(images, "write_image", full)
    with pytest.raises(OutputError, match="No space left"):
        _bake(tmp_path)
    assert not (tmp_path / "out").exists()  # made by the bake, removed again


def test_a_successful_rebake_replaces_every_output(tmp_path):
    _bake(tmp_path, ("gltf",))
    first = _snapshot(tmp_path / "out")
    result = _bake(tmp_path, ("gltf",), scale=0.08)
    second = _snapshot(tmp_path / "out")
    assert set(second) == set(first) and second["s.gltf"] != first["s.gltf"]
    assert all(os.path.isfile(p) for p in result.outputs + result.textures)
    assert not [p for p in (tmp_path / "out").iterdir() if p.name.startswith(".")]


@pytest.mark.parametrize("factor", ["white", [1, 2, 0], [0.5, "x", 0], [1, 1], [True, 0, 0],
                                    ["__1e400__", 0, 0]])
def test_a_malformed_emissive_factor_is_one_line(baked, factor):
    """The whole-asset preview draws emissiveFactor (issue 21 item 12): read strictly."""
    from surfmaps.render import asset_preview

    document = json.loads((baked / "s.gltf").read_text())
    document["materials"][0]["emissiveFactor"] = factor
    path = _write(baked, document)
    with pytest.raises(SurfmapsError, match="emissiveFactor") as caught:
        asset_preview.load_gltf_asset(path)
    assert "\n" not in str(caught.value) and str(caught.value).startswith(str(path))


@pytest.mark.parametrize("rows", [
    ["0 0 0 0"] * 4,                                   # singular: no scene coordinates
    ["1 0 0 0", "0 0 1 0", "0 -1 0 0"],                # three rows
    ["1 0 0 0", "0 x 1 0", "0 -1 0 0", "0 0 0 1"],     # not a number
    ["1 0 0 0", "0 0 1 0", "0 -1 0 0", "0 0 1 0"],     # projective: not affine
    ["1 0 0 0", "0 0 1 0", "0 -1 0 0", "0 0 0 1e400"],  # overflows to Inf
])
def test_a_malformed_osgt_root_matrix_is_one_line(tmp_path, rows):
    """The .osgt's root MatrixTransform (OSG's z-up, issue 21 item 18) read back strictly."""
    import re

    from surfmaps.bake import osg_read

    _bake(tmp_path, formats=("osgt",))
    path = tmp_path / "out" / "s.osgt"
    text = path.read_text()
    text = re.sub(r"Matrix \{\n(.*?)\n  \}", "Matrix {\n" + "\n".join(rows) + "\n  }", text,
                  flags=re.S)
    path.write_text(text)
    with pytest.raises(SurfmapsError) as caught:
        osg_read.load_osgt_asset(path)
    assert "\n" not in str(caught.value) and str(caught.value).startswith(str(path))
