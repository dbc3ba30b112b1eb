"""The three.js plugin (viewers/three/): one source of method GLSL, the shipped bundle, and the
plugin in headless Chromium against the CPU reference (surfmaps.validate.viewer)."""

from __future__ import annotations

import base64
import json
import shutil
import signal
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from surfmaps.errors import UsageError
from surfmaps.files import images
from surfmaps.material.records import PARALLAX_METHODS
from surfmaps.render import browser, shader_sources, three_glsl, three_viewer
from surfmaps.render.asset_preview import load_gltf_asset
from surfmaps.validate.viewer import validate_three

from conftest import KHRONOS

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "viewers" / "three"
BUNDLE = ROOT / "surfmaps" / "render" / "three"
SAMPLES = ROOT / "sample_textures"

needs_chromium = pytest.mark.skipif(browser.find_chromium() is None,
                                    reason="needs headless chromium (apt-get install chromium)")
needs_esbuild = pytest.mark.skipif(
    shutil.which("node") is None or not (PACKAGE / "node_modules" / "esbuild").is_dir(),
    reason="needs node and npm ci in viewers/three (esbuild)")


def run_cli(*args, check=True):
    result = subprocess.run([sys.executable, "-m", "surfmaps.cli.main", *map(str, args)],
                            capture_output=True, text=True, cwd=ROOT, timeout=600)
    if check and result.returncode != 0:
        raise AssertionError(f"exit {result.returncode}: {result.stderr}")
    return result


# --- one source of method code ------------------------------------------------------------

def test_generated_module_is_the_shader_files():
    """viewers/three/src/generated.js is what three_glsl makes from surfmaps.frag.glsl now:
    editing the shader (or plan, parameters) without `npm run generate` fails here."""
    committed = (PACKAGE / "src" / "generated.js").read_text(encoding="utf-8")
    assert committed == three_glsl.module_text(), \
        "regenerate: python3 viewers/three/scripts/generate.py, then npm run build"


def test_bundle_holds_the_generated_glsl():
    """The shipped bundle carries the method text of the shader file, verbatim."""
    text = (BUNDLE / "viewer.js").read_text(encoding="utf-8")
    assert three_glsl.fragment_pars() in text
    for method in PARALLAX_METHODS:
        assert f"METHOD_{method.upper()}" in text


@needs_esbuild
def test_bundle_rebuilds_from_the_lockfile(tmp_path):
    """Every file the build writes (the bundle, the Basis Universal transcoder, the licences,
    the version) is the committed one, byte for byte."""
    subprocess.run(["node", "scripts/build.mjs", str(tmp_path)], cwd=PACKAGE, check=True,
                   timeout=300)
    written = sorted(path.name for path in tmp_path.iterdir())
    assert {"viewer.js", "basis_transcoder.js", "basis_transcoder.wasm",
            "LICENSE-basis_transcoder.txt"} <= set(written)
    for name in written:
        assert (tmp_path / name).read_bytes() == (BUNDLE / name).read_bytes(), name


def test_sections_are_the_method_code():
    """The helpers hold every method function, the surface section every method branch and
    nothing of the preview's own lighting or outputs."""
    part = three_glsl.sections()
    for name in ("soft_shadow", "maxmip_trace", "maxmip_soft_shadow", "fetch_surface"):
        assert f" {name}(" in part["helpers"]
    for method in set(PARALLAX_METHODS) - {"relief"}:  # relief is the marching #else
        assert f"METHOD_{method.upper()}" in part["surface"]
    assert "u_refinement_steps" in part["surface"]
    for text in part.values():
        assert "o_color" not in text and "u_light_position" not in text
        assert "textureGrad(u_surface_map" not in text
        assert "\nin " not in "\n" + text


def test_a_moved_anchor_fails_loudly():
    source = shader_sources.load_source(shader_sources.FRAGMENT_FILE)
    with pytest.raises(UsageError, match="anchor"):
        three_glsl.sections(source.replace("void main() {", "void main(void) {"))
    with pytest.raises(UsageError, match="textureGrad"):
        three_glsl.sections(source + "\n// textureGrad(u_surface_map, uv, a, b)\n")


def test_variants_are_the_plans():
    """Every parallax method, with and without shadows and silhouettes (relief: with and
    without a tolerance), and each variant's defines name its method."""
    table = three_glsl.variants()
    assert set(table) == set(PARALLAX_METHODS)
    for method, rows in table.items():
        assert len(rows) == (8 if method == "relief" else 4)
        for row in rows:
            assert f"METHOD_{method.upper()}" in row["defines"]
            assert ("SILHOUETTES" in row["defines"]) == row["silhouettes"]
            assert ("u_uv_bounds" in row["uniforms"]) == row["silhouettes"]
            assert row["pyramid"] == (method == "maxmip")


def test_three_version_and_licence_are_named_once_each_place():
    package = json.loads((PACKAGE / "package.json").read_text())
    lock = json.loads((PACKAGE / "package-lock.json").read_text())
    version = (BUNDLE / "three-version.txt").read_text().strip()
    assert package["peerDependencies"]["three"] == version
    assert package["devDependencies"]["three"] == version
    assert lock["packages"]["node_modules/three"]["version"] == version
    assert f"three.js {version}" in (BUNDLE / "viewer.js").read_text()[:300]
    assert "MIT License" in (BUNDLE / "LICENSE-three.txt").read_text()
    assert "MIT License" in (BUNDLE / "LICENSE-mikktspace.txt").read_text()
    basis = (BUNDLE / "LICENSE-basis_transcoder.txt").read_text()
    assert "Apache License" in basis and "Binomial LLC" in basis
    assert lock["packages"]["node_modules/mikktspace"]["version"] == \
        package["devDependencies"]["mikktspace"]
    assert (BUNDLE / "viewer.js").stat().st_size < 2 << 20


# --- assets for the browser tests ---------------------------------------------------------

def _waves(size=128):
    y, x = np.mgrid[0:size, 0:size] / size
    return (0.5 + 0.25 * np.sin(2 * np.pi * 3 * x) * np.cos(2 * np.pi * 2 * y)
            + 0.2 * np.sin(2 * np.pi * 5 * (x + y))).astype(np.float32).clip(0, 1)


EVERY_METHOD = {
    "m_parallax": ("parallax", "quad", "waves.png", {"scale": 0.04}),
    "m_offset": ("offset_limited", "sphere", "rock.png", {"scale": 0.04}),
    "m_iterative": ("iterative", "cube", "waves.png", {"scale": 0.04, "iterations": 5}),
    "m_steep": ("steep", "sphere", "waves.png", {"scale": 0.05, "max_steps": 40}),
    "m_pom": ("pom", "quad", "rock.png", {"scale": 0.06, "shadows": True,
                                          "silhouettes": True}),
    "m_relief": ("relief", "cube", "waves.png", {"scale": 0.05, "refinement_steps": 6,
                                                 "refinement_tolerance_texels": 0.25}),
    "m_maxmip": ("maxmip", "sphere", "waves.png", {"scale": 0.06, "shadows": True,
                                                   "shadow_steps": 4}),
}


def _toml_value(value):
    return json.dumps(value) if not isinstance(value, bool) else str(value).lower()


def bake_scene(folder: Path, materials: dict, fmt: str = "glb") -> Path:
    """A scene with one mesh per material (name -> (method, mesh, height file, keys)),
    baked without the GLSL check; returns the asset."""
    folder.mkdir(parents=True, exist_ok=True)
    images.write_image(folder / "waves.png", _waves(), bits=16)
    shutil.copy(SAMPLES / "rock_height.png", folder / "rock.png")
    lines = []
    for i, (name, (method, mesh, height, keys)) in enumerate(materials.items()):
        lines.append(f"[materials.{name}]")
        lines.append(f'method = "{method}"')
        lines.append(f'height_map = "{height}"')
        lines += [f"{key} = {_toml_value(value)}" for key, value in keys.items()]
    for i, (name, (method, mesh, height, keys)) in enumerate(materials.items()):
        lines += ["[[meshes]]", f'name = "{name}_mesh"', f'source = "{mesh}"',
                  f'material = "{name}"', f"translation = [{2.5 * (i % 4) - 3.75}, "
                                          f"{-2.5 * (i // 4)}, 0.0]"]
    lines += ["[[lights]]", "position = [3.0, 4.0, 6.0]"]
    (folder / "scene.toml").write_text("\n".join(lines) + "\n")
    run_cli("bake", folder / "scene.toml", "-o", folder / "out", "--format", fmt,
            "--no-validate", "-q")
    return folder / "out" / f"scene.{fmt}"


def _strip(asset: Path, target: Path) -> Path:
    """A copy of the .gltf ``asset`` with SURFMAPS_parallax removed everywhere."""
    doc = json.loads(asset.read_text())
    for owner in doc.get("materials", []) + [p for m in doc["meshes"] for p in m["primitives"]]:
        for key in ("extensions", "extras"):
            owner.get(key, {}).pop("SURFMAPS_parallax", None)
            if key in owner and not owner[key]:
                del owner[key]
    doc["extensionsUsed"] = [e for e in doc.get("extensionsUsed", []) if e != "SURFMAPS_parallax"]
    if not doc["extensionsUsed"]:
        del doc["extensionsUsed"]
    target.write_text(json.dumps(doc))
    return target


def _add_buffer(doc: dict, data: bytes) -> int:
    """A new buffer (data: URI) and a buffer view over it; returns the view's index."""
    doc["buffers"].append({"byteLength": len(data), "uri": "data:application/octet-stream;"
                           "base64," + base64.b64encode(data).decode()})
    doc["bufferViews"].append({"buffer": len(doc["buffers"]) - 1, "byteLength": len(data)})
    return len(doc["bufferViews"]) - 1


@pytest.fixture(scope="module")
def every_method(tmp_path_factory):
    return bake_scene(tmp_path_factory.mktemp("three_every"), EVERY_METHOD)


# --- the plugin in headless Chromium ------------------------------------------------------

@needs_chromium
def test_every_method_traces_as_the_reference(every_method):
    """Every parallax method (POM with shadows and silhouettes, relief with a tolerance, maxmip
    with shadows) on a quad, a sphere and a cube: the plugin's traced uv within the GLSL
    check's gates, fetch counts equal, no console message."""
    result = validate_three(str(every_method))
    assert result.console == []
    assert {r.method for r in result.reports} == set(PARALLAX_METHODS)
    for report in result.reports:
        assert report.passed, (report.material, report.view, report.failures)
        assert report.pixels > 50
        # stricter than the gates: what SwiftShader measures (docs/measurements.md)
        assert report.fetch_agreement >= 0.999 and report.uv_p99_texels < 1e-3


@needs_chromium
def test_sample_scene_through_the_cli(tmp_path):
    run_cli("bake", SAMPLES / "scenes" / "sample.toml", "-o", tmp_path, "--format", "glb",
            "--no-validate", "-q")
    result = run_cli("validate", tmp_path / "sample.glb", "--viewer", "three", "--json")
    report = json.loads(result.stdout)
    assert report["passed"] and report["console"] == []
    assert {r["material"] for r in report["reports"]} == {"bricks", "cobblestones",
                                                         "wood_planks", "rock"}
    picture = tmp_path / "three.png"
    result = run_cli("preview", tmp_path / "sample.glb", "-o", picture, "--viewer", "three",
                     "--size", "160x120", "--json")
    assert json.loads(result.stdout)[0]["frame_ms"] > 0
    image = images.read_image(picture).pixels
    assert image.shape[:2] == (120, 160) and image.std() > 0.02


@needs_chromium
def test_without_the_extension_the_plugin_changes_nothing(tmp_path):
    asset = bake_scene(tmp_path / "a", {"m": EVERY_METHOD["m_pom"]}, fmt="gltf")
    plain = str(_strip(asset, asset.with_name("plain.gltf")))
    with_plugin, _ = three_viewer.preview_three(plain, size=(96, 96), frames=1)
    without, _ = three_viewer.preview_three(plain, size=(96, 96), frames=1, plugin=False)
    assert np.array_equal(with_plugin, without)


@needs_chromium
def test_relief_is_drawn_at_grazing_views_only(tmp_path):
    """Head-on (the baked quad faces view 0,0) the plugin's picture is the stripped asset's
    where the view ray is straight down (the picture's centre: no offset there); at a grazing
    view (15° above the quad) it differs clearly."""
    keys = {"scale": 0.08, "max_steps": 64}
    asset = bake_scene(tmp_path / "b", {"m": ("relief", "quad", "waves.png", keys)}, fmt="gltf")
    plain = str(_strip(asset, asset.with_name("plain.gltf")))
    pictures = {}
    for view in ((0.0, 0.0), (75.0, 0.0)):
        pictures[view] = [three_viewer.preview_three(path, view=view, size=(128, 128),
                                                     frames=1)[0]
                          for path in (str(asset), plain)]
    relief, flat = pictures[(0.0, 0.0)]
    centre = np.abs(relief - flat)[60:68, 60:68, :3]
    assert centre.mean() < 2 / 255 and centre.max() <= 6 / 255
    relief, flat = pictures[(75.0, 0.0)]
    covered = (relief[..., 3] > 0.5) | (flat[..., 3] > 0.5)
    grazing = np.abs(relief - flat)[..., :3][covered].mean()
    assert grazing > 0.04 and grazing > 10 * centre.mean()


@needs_chromium
def test_texture_transform_and_texcoord_1(tmp_path):
    """A normal texture on TEXCOORD_1 with a KHR_texture_transform: the plugin traces in that
    texture's transformed uv (entry uv spans the repeat) and still matches the reference."""
    asset = bake_scene(tmp_path / "c", {"m": EVERY_METHOD["m_steep"]}, fmt="gltf")
    doc = json.loads(asset.read_text())
    primitive = doc["meshes"][0]["primitives"][0]
    primitive["attributes"]["TEXCOORD_1"] = primitive["attributes"]["TEXCOORD_0"]
    material = doc["materials"][0]
    transform = {"scale": [2.0, 2.0], "offset": [0.25, 0.0]}
    material["normalTexture"].update(texCoord=1, extensions={"KHR_texture_transform":
                                                             transform})
    for owner in ("extensions", "extras"):
        material[owner]["SURFMAPS_parallax"]["heightTexture"]["texCoord"] = 1
    doc["extensionsUsed"].append("KHR_texture_transform")
    moved = asset.with_name("moved.gltf")
    moved.write_text(json.dumps(doc))
    studies, records, page = three_viewer.study_three(str(moved), load_gltf_asset(str(moved)),
                                                      [(30.0, 20.0)], size=(96, 96))
    assert page.logs == [] and len(records) == 1
    entry = studies[0].entry
    mine = np.abs(entry[..., 3] + 1) < 0.5
    assert entry[mine][:, 0].max() > 1.5  # u' = 2u + 0.25 over u in [0, 1]
    result = validate_three(str(moved), size=(96, 96))
    assert result.passed, [r.failures for r in result.reports]


@needs_chromium
def test_skinned_mesh(tmp_path):
    """A skinned primitive (one joint, turned away from the bind pose): three.js skins the
    tangent frame and the plugin's trace still matches the reference."""
    asset = bake_scene(tmp_path / "d", {"m": EVERY_METHOD["m_pom"]}, fmt="gltf")
    doc = json.loads(asset.read_text())
    primitive = doc["meshes"][0]["primitives"][0]
    count = doc["accessors"][primitive["attributes"]["POSITION"]]["count"]
    joints = _add_buffer(doc, bytes(4 * count))
    weights = _add_buffer(doc, struct.pack("<4f", 1, 0, 0, 0) * count)
    inverse = _add_buffer(doc, struct.pack("<16f", *np.eye(4).ravel()))
    for view, kind, ctype, n in ((joints, "VEC4", 5121, count), (weights, "VEC4", 5126, count),
                                 (inverse, "MAT4", 5126, 1)):
        doc["accessors"].append({"bufferView": view, "componentType": ctype, "count": n,
                                 "type": kind})
    primitive["attributes"].update(JOINTS_0=len(doc["accessors"]) - 3,
                                   WEIGHTS_0=len(doc["accessors"]) - 2)
    doc["nodes"].append({"name": "joint", "rotation": [0.0, 0.2588190, 0.0, 0.9659258]})
    joint = len(doc["nodes"]) - 1
    mesh_node = next(i for i, n in enumerate(doc["nodes"]) if n.get("mesh") == 0)
    doc["nodes"][mesh_node]["skin"] = 0
    doc["skins"] = [{"joints": [joint], "inverseBindMatrices": len(doc["accessors"]) - 1}]
    doc["scenes"][doc.get("scene", 0)]["nodes"].append(joint)
    skinned = asset.with_name("skinned.gltf")
    skinned.write_text(json.dumps(doc))
    result = validate_three(str(skinned), size=(96, 96))
    assert result.console == [] and result.reports
    assert all(r.passed for r in result.reports), [r.failures for r in result.reports]


@needs_chromium
def test_view_serves_a_page_without_console_messages(every_method):
    """surfmaps view: 127.0.0.1, a free port, the URL on stdout; a headless browser loads the
    page with no console warning or error; Ctrl-C stops it with exit code 0."""
    ready = view_in_chromium(every_method)
    assert "7 material(s)" in ready, ready


def view_in_chromium(asset) -> str:
    """Run `surfmaps view ASSET --no-browser`, open its page in headless Chromium, and return
    the command's "page ready" line once the page says so; asserts that the page logged no
    console warning or error and that the command stopped cleanly on SIGINT."""
    server = subprocess.Popen([sys.executable, "-m", "surfmaps.cli.main", "view",
                               str(asset), "--no-browser"], cwd=ROOT, text=True,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        url = server.stdout.readline().strip()
        assert url.startswith("http://127.0.0.1:") and url.endswith("/")
        with browser.Chromium(url, "view test") as chromium:
            ready = ""
            while "page" not in ready:
                ready = server.stderr.readline()
                assert ready, "view exited"
        assert "page ready" in ready, ready
        assert chromium.console() == []
    finally:
        server.send_signal(signal.SIGINT)
        _, rest = server.communicate(timeout=30)
    assert server.returncode == 0, rest
    assert "warn" not in rest and "error" not in rest
    return ready


def test_chromium_missing_is_exit_code_3(every_method, monkeypatch):
    monkeypatch.setenv("SURFMAPS_CHROMIUM", "surfmaps-no-such-chromium")
    result = run_cli("validate", every_method, "--viewer", "three", check=False)
    assert result.returncode == 3
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith(f"surfmaps: {every_method}: no Chromium")


@needs_chromium
def test_missing_tangents_are_computed_as_surfmaps_does(tmp_path):
    """A primitive without TANGENT gets npm mikktspace's (in the bundle): the tangent-space
    view the plugin traces with is the one of the asset's own, surfmaps-written MikkTSpace
    TANGENT, pixel for pixel."""
    asset = bake_scene(tmp_path / "e", {"m": EVERY_METHOD["m_steep"]}, fmt="gltf")
    doc = json.loads(asset.read_text())
    del doc["meshes"][0]["primitives"][0]["attributes"]["TANGENT"]
    bare = asset.with_name("bare.gltf")
    bare.write_text(json.dumps(doc))
    views = []
    for path in (asset, bare):
        studies, records, page = three_viewer.study_three(str(path), load_gltf_asset(str(path)),
                                                          [(25.0, 40.0)], size=(96, 96))
        assert page.logs == [] and len(records) == 1
        views.append(studies[0])
    mine = np.abs(views[0].entry[..., 3] + 1) < 0.5
    assert mine.sum() > 500
    assert np.array_equal(mine, np.abs(views[1].entry[..., 3] + 1) < 0.5)
    assert np.abs(views[0].view_t[mine] - views[1].view_t[mine]).max() < 1e-4


@needs_chromium
def test_a_console_warning_fails_the_validation(tmp_path):
    """An extension the plugin cannot draw (the height in another channel) is left to three.js
    with a console warning, and that fails validate --viewer three (exit code 4)."""
    asset = bake_scene(tmp_path / "f", {"m": EVERY_METHOD["m_parallax"],
                                        "n": EVERY_METHOD["m_steep"]}, fmt="gltf")
    doc = json.loads(asset.read_text())
    for owner in ("extensions", "extras"):
        doc["materials"][0][owner]["SURFMAPS_parallax"]["heightTexture"]["channel"] = 0
    odd = asset.with_name("odd.gltf")
    odd.write_text(json.dumps(doc))
    result = run_cli("validate", odd, "--viewer", "three", "--json", check=False)
    assert result.returncode == 4
    report = json.loads(result.stdout)
    assert report["reports"] and all(r["passed"] for r in report["reports"])  # n is fine
    assert len(report["console"]) == 1
    assert "the height is not in the normal texture's alpha" in report["console"][0]
    assert "1 console warning(s)/error(s)" in result.stderr


@needs_chromium
def test_the_gates_catch_a_shifted_trace(every_method, monkeypatch):
    """The comparison is not vacuous: the plugin's traced uv moved by 0.05 texel fails."""
    real = three_viewer.study_three

    def shifted(*args, **kwargs):
        studies, records, page = real(*args, **kwargs)
        for study in studies:
            study.trace[..., 0] += np.float32(0.05 / 128)  # the waves map is 128 texels wide
        return studies, records, page

    monkeypatch.setattr(three_viewer, "study_three", shifted)
    result = validate_three(str(every_method))
    waves = [r for r in result.reports if r.material != "m_offset" and r.material != "m_pom"]
    assert waves and not any(r.passed for r in waves)
    assert all(any("uv p99" in f for f in r.failures) for r in waves)


@needs_chromium
def test_the_trace_moves_the_other_maps_through_their_own_transforms(tmp_path):
    """Base colour map untransformed, normal texture scaled 2× and offset: the base colour is
    read at the traced point, raw uv' = (traced normal uv − offset) / 2 (each map's own
    KHR_texture_transform)."""
    colour = np.stack([_waves(), 1 - _waves(), np.full((128, 128), 0.5, np.float32)], axis=2)
    (tmp_path / "g").mkdir()
    images.write_image(tmp_path / "g" / "colour.png", colour, bits=8)
    keys = dict(EVERY_METHOD["m_pom"][3], base_color_map="colour.png")
    asset = bake_scene(tmp_path / "g", {"m": ("pom", "quad", "waves.png", keys)}, fmt="gltf")
    doc = json.loads(asset.read_text())
    material = doc["materials"][0]
    assert "baseColorTexture" in material["pbrMetallicRoughness"]
    material["normalTexture"]["extensions"] = {"KHR_texture_transform": {
        "scale": [2.0, 2.0], "offset": [0.25, 0.0]}}
    doc.setdefault("extensionsUsed", []).append("KHR_texture_transform")
    moved = asset.with_name("moved.gltf")
    moved.write_text(json.dumps(doc))
    studies, records, page = three_viewer.study_three(str(moved), load_gltf_asset(str(moved)),
                                                      [(35.0, 25.0)], size=(96, 96))
    assert page.logs == [] and len(records) == 1
    study = studies[0]
    mine = np.abs(study.entry[..., 3] + 1) < 0.5
    traced = study.trace[mine][:, :2].astype(np.float64)
    traced_down = np.stack([traced[:, 0], 1 - traced[:, 1]], axis=1)
    expected = (traced_down - [0.25, 0.0]) / 2
    shift = np.abs(traced - study.entry[mine][:, :2]).max()
    assert shift > 1e-3  # the trace moved the normal texture's uv
    assert np.abs(study.map_uv[mine][:, :2] - expected).max() < 1e-5


@needs_chromium
@pytest.mark.gl
def test_preview_three_draws_the_glsl_previews_view(every_method):
    """--viewer three frames the asset as the GLSL preview does: the same pixels covered (up to
    the silhouettes and edge pixels' float rounding)."""
    pytest.importorskip("moderngl")
    from surfmaps.errors import RenderUnavailableError
    from surfmaps.render import asset_preview
    asset = load_gltf_asset(str(every_method))
    try:
        glsl, _ = asset_preview.render_asset(asset, view=(25.0, 35.0), size=(128, 96))
    except RenderUnavailableError:
        pytest.skip("no OpenGL context here")
    three, _ = three_viewer.preview_three(str(every_method), view=(25.0, 35.0), size=(128, 96),
                                          frames=1)
    glsl_covered, three_covered = glsl.image[..., 3] > 0.5, three[..., 3] > 0.5
    assert glsl_covered.sum() > 1000
    assert (glsl_covered != three_covered).mean() < 0.002  # measured: 2 of 12288 pixels


@needs_chromium
def test_morphed_mesh(tmp_path):
    """A morph target (positions moved along the normal, weight 0.7): three.js morphs positions
    and normals and the plugin's trace still matches the reference."""
    asset = bake_scene(tmp_path / "h", {"m": EVERY_METHOD["m_relief"]}, fmt="gltf")
    doc = json.loads(asset.read_text())
    primitive = doc["meshes"][0]["primitives"][0]
    count = doc["accessors"][primitive["attributes"]["POSITION"]]["count"]
    delta = np.zeros((count, 3), np.float32)
    delta[:, 1] = 0.2 * np.sin(np.arange(count))  # a different lift per vertex
    view = _add_buffer(doc, delta.tobytes())
    doc["accessors"].append({"bufferView": view, "componentType": 5126, "count": count,
                             "type": "VEC3", "min": delta.min(axis=0).tolist(),
                             "max": delta.max(axis=0).tolist()})
    primitive["targets"] = [{"POSITION": len(doc["accessors"]) - 1}]
    doc["meshes"][0]["weights"] = [0.7]
    morphed = asset.with_name("morphed.gltf")
    morphed.write_text(json.dumps(doc))
    result = validate_three(str(morphed), size=(96, 96))
    assert result.console == [] and result.reports
    assert all(r.passed for r in result.reports), [r.failures for r in result.reports]


#: Public sample models whose own glTF materials the brightness check draws.
BRIGHTNESS_MODELS = ("BoxTextured", "CesiumMan", "Fox")


@needs_chromium
@pytest.mark.slow
@pytest.mark.parametrize("name", BRIGHTNESS_MODELS)
def test_the_preview_is_as_bright_as_three_js(tmp_path, name):
    """The GLSL whole-asset preview of a public model (sRGB-encoded, its materials with glTF's
    defaults) has the mean brightness of the same view in three.js through the plugin page,
    within 10 % (measured 0.98–1.01; before the glTF defaults it was 0.77–0.84)."""
    model = KHRONOS / name / f"{name}.glb"
    if not model.exists():
        pytest.skip(f"peer data {model} absent (../shared/peer-data, or SURFMAPS_PEER_DATA)")
    means = []
    for viewer in ("glsl", "three"):
        out = tmp_path / f"{viewer}.png"
        run_cli("preview", model, "-o", out, "--view", "15,30", "--viewer", viewer,
                "--allow-outside-root", "-q")
        rgb = images.read_image(out).pixels[..., :3] * 255.0
        covered = rgb.sum(axis=-1) > 0
        means.append(float(rgb[covered].mean()))
    assert abs(means[0] / means[1] - 1.0) <= 0.10, means
