"""Baked assets against real consumers: the Khronos glTF validator and OpenSceneGraph.

Skipped with a reason when a peer is missing locally; `.ci/install.d/30-peers.sh` installs both
(Debian openscenegraph, `npm ci` in tests/peers) so CI runs them.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess

import numpy as np
import pytest
from test_bake import variant_scene

from surfmaps.bake import osg
from surfmaps.bake.scene import bake_scene
from surfmaps.material.records import load_scene

from conftest import KHRONOS, REPO, SAMPLES, needs_peer_data

PEERS = REPO / "tests" / "peers"
VALIDATOR = PEERS / "node_modules" / "gltf-validator"

needs_validator = pytest.mark.skipif(
    shutil.which("node") is None or not VALIDATOR.is_dir(),
    reason="gltf-validator not installed (run `npm ci` in tests/peers; .ci/run does)")
needs_osgconv = pytest.mark.skipif(
    shutil.which("osgconv") is None,
    reason="osgconv not installed (Debian package openscenegraph; .ci/run installs it)")


@pytest.fixture(scope="module")
def sample(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("sample"))
    result = bake_scene(load_scene(SAMPLES / "scenes" / "sample.toml"), out,
                        ("glb", "gltf", "osgt"), validate=False)
    return out, result


@pytest.fixture(scope="module")
def variants(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("variants"))
    out = os.path.join(folder, "out")
    result = bake_scene(variant_scene(folder), out, ("glb", "gltf", "osgt"), validate=False)
    return out, result


def validate(*files):
    run = subprocess.run(["node", str(PEERS / "validate_gltf.js"), *map(str, files)],
                         capture_output=True, text=True, timeout=120)
    reports = [json.loads(line) for line in run.stdout.splitlines() if line.strip()]
    assert run.returncode == 0, run.stdout + run.stderr
    return reports


def assert_clean(report):
    issues = report["issues"]
    unexpected = [m for m in issues["messages"] if m["code"] != "UNSUPPORTED_EXTENSION"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, unexpected
    assert not unexpected, unexpected  # only the info about our own extension
    return report


@needs_validator
def test_sample_scene_passes_the_khronos_validator(sample):
    out, _ = sample
    for report in validate(os.path.join(out, "sample.glb"), os.path.join(out, "sample.gltf")):
        assert_clean(report)
        info = report["info"]
        # external resources were really loaded and checked (docs/peers.md)
        images = [r for r in info["resources"] if r["pointer"].startswith("/images/")]
        assert len(images) == 5 and all(r.get("mimeType") == "image/png" for r in images)
        assert all("image" in r for r in images)
        assert info["drawCallCount"] == 5


@needs_validator
def test_every_method_variant_passes_the_khronos_validator(variants):
    out, _ = variants
    for report in validate(os.path.join(out, "variants.glb"), os.path.join(out, "variants.gltf")):
        assert_clean(report)


@needs_validator
def test_validator_is_really_checking(variants, tmp_path):
    """A broken copy (TANGENT w = 0) must fail, or the clean reports above prove nothing."""
    out, _ = variants
    for name in ("variants.gltf", "variants.bin"):
        shutil.copy(os.path.join(out, name), tmp_path / name)
    shutil.copytree(os.path.join(out, "textures"), tmp_path / "textures")
    doc = json.loads((tmp_path / "variants.gltf").read_text())
    accessor = doc["accessors"][doc["meshes"][2]["primitives"][0]["attributes"]["TANGENT"]]
    view = doc["bufferViews"][accessor["bufferView"]]
    blob = bytearray((tmp_path / "variants.bin").read_bytes())
    blob[view["byteOffset"] + 12: view["byteOffset"] + 16] = b"\0\0\0\0"  # w of vertex 0
    (tmp_path / "variants.bin").write_bytes(bytes(blob))
    report = validate(tmp_path / "variants.gltf")[0]
    codes = {m["code"] for m in report["issues"]["messages"]}
    assert "ACCESSOR_INVALID_SIGN" in codes


def osg_round_trip(path, work):
    """.osgt -> .osgb -> .osgt through osgconv; returns the text OSG wrote back.

    OSG_OPTIMIZER=OFF: osgconv's default optimiser renormalises normals and merges geometry,
    which is not what OSG read. "precision 9" (with a space: 3.6.5 ignores "precision=9").
    """
    env = dict(os.environ, OSG_OPTIMIZER="OFF", OSG_NOTIFY_LEVEL="WARN")
    binary, back = os.path.join(work, "rt.osgb"), os.path.join(work, "back.osgt")
    for source, target, options in ((path, binary, "precision 9"),
                                    (binary, back, "precision 9 WriteImageHint=UseExternal")):
        run = subprocess.run(["osgconv", "-O", options, source, target], capture_output=True,
                             text=True, timeout=120, env=env)
        assert run.returncode == 0 and os.path.isfile(target), run.stdout + run.stderr
        assert "Warning" not in run.stderr and "not found" not in run.stderr.lower(), run.stderr
    with open(back, encoding="utf-8") as handle:
        return handle.read()


def compare_round_trip(path, work):
    with open(path, encoding="utf-8") as handle:
        text = handle.read()
    written = osg.summary(text)
    back = osg_round_trip(path, work)
    read_back = osg.summary(back)
    # the root transform to OSG's z-up survives, as the writer's exact matrix
    assert back.split("{", 1)[0].split()[-1] == "osg::MatrixTransform"
    np.testing.assert_array_equal(osg.root_matrix(back), osg.Y_UP_TO_Z_UP)
    np.testing.assert_array_equal(osg.root_matrix(text), osg.Y_UP_TO_Z_UP)
    assert list(read_back) == list(written)
    for name in written:
        for field in ("program", "uniforms", "textures", "arrays", "primitives"):
            assert read_back[name][field] == written[name][field], (name, field)
    return written


@needs_osgconv
def test_sample_scene_survives_an_openscenegraph_round_trip(sample, tmp_path):
    out, _ = sample
    written = compare_round_trip(os.path.join(out, "sample.osgt"), str(tmp_path))
    assert len(written) == 5
    for entry in written.values():  # the comparison saw real content, not two empty trees
        assert entry["program"]["shaders"]["FRAGMENT"] and entry["uniforms"]
        assert entry["arrays"]["VertexArray"][0]["values"]
        assert entry["textures"][0]["file"].startswith("textures/")


@needs_osgconv
def test_every_method_variant_survives_an_openscenegraph_round_trip(variants, tmp_path):
    out, _ = variants
    compare_round_trip(os.path.join(out, "variants.osgt"), str(tmp_path))


@needs_osgconv
@pytest.mark.parametrize("before, after", [
    ('              Type FLOAT ', '              Typ FLOAT '),          # misspelt field
    ('Name "u_scale" \n', 'Name "u_scale" \n              Bogus 1 \n'),  # stray field
])
def test_round_trip_comparison_catches_what_osg_silently_skips(variants, tmp_path, before, after):
    out, _ = variants
    shutil.copytree(os.path.join(out, "textures"), tmp_path / "textures")
    text = open(os.path.join(out, "variants.osgt"), encoding="utf-8").read()
    assert before in text
    broken = tmp_path / "broken.osgt"
    broken.write_text(text.replace(before, after, 1))
    written = osg.summary(broken.read_text())
    read_back = osg.summary(osg_round_trip(str(broken), str(tmp_path)))
    assert read_back != written


# ------------------------------------------------------------------------------------------
# One frame through OpenSceneGraph itself: the .osgt round trip cannot see a field that OSG
# reads "successfully" into the wrong meaning (a quoted AttribBinding name, say), a frame can.

needs_capture = pytest.mark.skipif(
    shutil.which("osgautocapture") is None or shutil.which("xvfb-run") is None,
    reason="osgautocapture (openscenegraph) or xvfb-run (xvfb) not installed")


def osg_frame(path, work, size=192):
    """Render ``path`` in OSG offscreen from its default camera -> RGB. No ``.rot`` turn: the
    file is z-up itself (its root MatrixTransform), so the default camera (looking along +y,
    +z up) sees the scene's front, as a glTF viewer sees the y-up glTF."""
    from surfmaps.files import images

    png = os.path.join(work, "frame.png")
    run = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 640x480x24", "osgautocapture",
                          "--window", "0", "0", str(size), str(size), "--filename", png,
                          str(path)], capture_output=True, text=True, timeout=120,
                         env=dict(os.environ, OSG_NOTIFY_LEVEL="WARN"))
    log = run.stdout + run.stderr
    assert run.returncode == 0 and os.path.isfile(png), log
    return images.read_image(png).pixels[:, :, :3], log


def with_shaders(text, vertex, fragment):
    import re

    def block(lines):
        return "ShaderSource %d {\n%s\n}\n" % (len(lines),
                                                "\n".join(f'"{line}"' for line in lines))
    text = re.sub(r"(Type VERTEX \n\s*)ShaderSource \d+ \{.*?\n\s*\}\n",
                  lambda m: m.group(1) + block(vertex), text, flags=re.S)
    return re.sub(r"(Type FRAGMENT \n\s*)ShaderSource \d+ \{.*?\n\s*\}\n",
                  lambda m: m.group(1) + block(fragment), text, flags=re.S)


@needs_capture
def test_osg_delivers_the_tangent_array_to_the_bound_attribute(variants, tmp_path):
    """Our own vertex/fragment pair that shows a_tangent raw: an unbound attribute reads the
    default (0, 0, 0, 1) and the frame would be grey."""
    out, _ = variants
    shutil.copytree(os.path.join(out, "textures"), tmp_path / "textures")
    text = open(os.path.join(out, "variants.osgt"), encoding="utf-8").read()
    probe = tmp_path / "probe.osgt"
    probe.write_text(with_shaders(
        text,
        ["#version 330 compatibility", "in vec4 a_tangent;", "out vec4 v_t;", "void main() {",
         "v_t = a_tangent;", "gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;", "}"],
        ["#version 330 compatibility", "in vec4 v_t;", "out vec4 o_color;", "void main() {",
         "o_color = vec4(0.5 + 0.5 * v_t.xyz, 1.0);", "}"]))
    frame, log = osg_frame(str(probe), str(tmp_path))
    quads = (frame[:, :, 0] > 0.95) & (np.abs(frame[:, :, 1] - 0.5) < 0.02)  # T = (1, 0, 0)
    assert quads.mean() > 0.05, log


@needs_capture
def test_sample_scene_renders_in_openscenegraph_without_glsl_errors(sample, tmp_path):
    out, _ = sample
    frame, log = osg_frame(os.path.join(out, "sample.osgt"), str(tmp_path))
    assert "error" not in log.lower(), log
    background = frame[0, 0]
    covered = np.abs(frame - background).max(axis=2) > 0.02
    assert covered.mean() > 0.1  # the meshes were drawn by the program, not dropped


MIRROR = KHRONOS / "NormalTangentMirrorTest" / "NormalTangentMirrorTest.glb"


@needs_validator
@needs_osgconv
@needs_peer_data(MIRROR)
def test_material_on_a_real_mesh_file_passes_both_peers(tmp_path):
    from surfmaps.bake.scene import bake_material
    from surfmaps.material.records import load_material

    material = load_material(SAMPLES / "scenes" / "materials" / "bricks.toml")
    result = bake_material(material, str(MIRROR), tmp_path / "out", ("glb", "osgt"),
                           validate=False)
    assert_clean(validate(tmp_path / "out" / "bricks.glb")[0])
    compare_round_trip(str(tmp_path / "out" / "bricks.osgt"), str(tmp_path))
    assert result.plans["gltf"].mesh_tangents == [True]
