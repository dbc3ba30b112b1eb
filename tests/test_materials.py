"""Material and scene TOML loading: values, path resolution, and errors naming file + key path."""

from __future__ import annotations

import os

import pytest

from surfmaps.files import resources
from surfmaps.maps import normals
from surfmaps.material import records as materials
from surfmaps.material.records import Material, load_material, load_scene

from conftest import SAMPLES, error_of, write

SAMPLE_SCENE = SAMPLES / "scenes" / "sample.toml"



def test_a_material_bakes_its_normals_with_the_normal_options_defaults():
    material, options = Material(name="m"), normals.NormalOptions()
    assert (material.scale, material.filter, material.edges, material.normal_convention) == \
        (options.scale, options.filter, options.edges, options.convention)


def test_sample_scene_loads_with_every_material_resolved():
    scene = load_scene(SAMPLE_SCENE)
    assert list(scene.materials) == ["bricks", "cobblestones", "wood_planks", "rock", "bump_chart"]
    bricks = scene.materials["bricks"]
    assert bricks.method == "pom" and bricks.shadows and bricks.silhouettes
    assert bricks.max_steps == 48 and bricks.bits == 16
    assert os.path.samefile(bricks.height_map, SAMPLES / "bricks_height.png")
    assert scene.materials["wood_planks"].scale == pytest.approx(0.02)  # depth / texture_size
    assert [m.source for m in scene.meshes] == ["quad", "cube", "cylinder", "sphere", "quad"]
    assert len(scene.lights) == 2
    assert scene.lights[0].linear_attenuation == 0.05
    assert scene.camera.position == (0.0, 2.0, 10.0)


def test_material_defaults_and_name_from_file_stem(folder):
    path = write(folder, "plaster.toml", 'method = "blinn_phong"\n')
    material = load_material(path)
    assert material.name == "plaster"
    defaults = Material(name="plaster", method="blinn_phong")
    for field in ("scale", "min_steps", "max_steps", "shininess", "diffuse", "bits", "filter"):
        assert getattr(material, field) == getattr(defaults, field)
    assert material.path == path


def test_map_paths_resolve_against_the_toml_folder(folder):
    os.makedirs(os.path.join(folder, "sub"))
    path = write(folder, "sub/m.toml", 'method = "pom"\nheight_map = "../h.png"\n')
    # ../ leaves the material's own folder: the resource policy needs the root widened to
    # ``folder`` (the CLI's --root) for it (tests/test_input_policy.py tests the refusal).
    policy = resources.policy_for(path, root=folder)
    assert os.path.samefile(load_material(path, policy).height_map, os.path.join(folder, "h.png"))


def test_scene_material_file_with_overrides(folder):
    write(folder, "base.toml", 'method = "steep"\nheight_map = "h.png"\nmax_steps = 20\n')
    path = write(folder, "scene.toml", """
        [materials.wall]
        file = "base.toml"
        shadows = true
        [[meshes]]
        source = "quad"
        material = "wall"
    """)
    material = load_scene(path).materials["wall"]
    assert (material.name, material.method, material.max_steps, material.shadows) == \
        ("wall", "steep", 20, True)


@pytest.mark.parametrize("body, key, fragment", [
    ('method = "pom"\nheight_map = "h.png"\nmax_step = 4\n', "max_step",
     "unknown key; did you mean 'max_steps'?"),
    ('method = "pom"\nheight_map = "h.png"\nmin_steps = 16\nmax_steps = 8\n', "max_steps",
     "must be ≥ min_steps"),
    ('method = "pom"\nheight_map = "h.png"\nmin_steps = "8"\n', "min_steps",
     "must be an integer in 1..256, not '8'"),
    ('method = "pom"\nheight_map = "h.png"\nshadows = 1\n', "shadows", "must be true or false"),
    ('method = "pom"\nheight_map = "h.png"\nmax_steps = 1000\n', "max_steps",
     "must be an integer in 1..256, not 1000"),
    ('method = "pom"\nheight_map = "h.png"\nscale = -0.1\n', "scale", "must be a number in [0, 10], not -0.1"),
    ('method = "pom"\nheight_map = "h.png"\ndiffuse = [1, 0]\n', "diffuse",
     "must be 3 numbers in [0, 1], not [1, 0]"),
    ('method = "pom"\nheight_map = "h.png"\ndiffuse = [1, 0, 2]\n', "diffuse",
     "must be 3 numbers in [0, 1], not [1, 0, 2]"),
    ('method = "pom"\nheight_map = "missing.png"\n', "height_map", "no such file: missing.png"),
    ('method = "pom"\n', "height_map", "is missing: method pom reads a height map"),
    ('method = "pomm"\n', "method", "must be one of"),
    ('method = "pom"\nheight_map = "h.png"\nbits = 12\n', "bits", "must be 8 or 16"),
    ('method = "pom"\nheight_map = "h.png"\nfilter = "box"\n', "filter", "must be one of"),
    ('method = "pom"\nheight_map = "h.png"\nscale = 0.1\ndepth = 1\ntexture_size = 2\n',
     "scale", "not both"),
    ('method = "pom"\nheight_map = "h.png"\ndepth = 1\n', "depth", "go together"),
])
def test_material_errors_name_file_and_key(folder, body, key, fragment):
    path = write(folder, "m.toml", body)
    message = error_of(load_material, path)
    assert message.startswith(f"{path}: {key}: "), message
    assert fragment in message
    assert "\n" not in message


def scene_text(extra="", material="[materials.bricks]\nmethod = \"pom\"\nheight_map = \"h.png\"\n",
               meshes='[[meshes]]\nsource = "quad"\nmaterial = "bricks"\n'):
    return material + meshes + extra


@pytest.mark.parametrize("text, key, fragment", [
    (scene_text(material='[materials.bricks]\nmethod = "pom"\nheight_map = "h.png"\n'
                         'min_steps = 40\nmax_steps = 32\n'),
     "materials.bricks.max_steps", "must be ≥ min_steps"),
    (scene_text(meshes='[[meshes]]\nsource = "quad"\nmaterial = "brick"\n'),
     "meshes[0].material", "names no material of this scene: 'brick'"),
    (scene_text(meshes='[[meshes]]\nsource = "teapot.obj"\nmaterial = "bricks"\n'),
     "meshes[0].source", "no such file: teapot.obj"),
    (scene_text(meshes='[[meshes]]\nmaterial = "bricks"\n'), "meshes[0].source", "is missing"),
    (scene_text(meshes=""), "meshes", "is missing"),
    (scene_text("".join('[[lights]]\nposition = [0, 0, 1]\n' for _ in range(9))), "lights",
     "must hold 1..8 lights, not 9"),
    (scene_text('[[lights]]\nposition = [0, 0]\n'), "lights[0].position",
     "must be 3 numbers in [-1e6, 1e6], not [0, 0]"),
    (scene_text('[[lights]]\nconstant_attenuation = 0\n'), "lights[0].constant_attenuation",
     "must not all be 0"),
    (scene_text('[[lights]]\nlinear_attenuation = -1\n'), "lights[0].linear_attenuation",
     "must be a number in [0, 1e6], not -1"),
    (scene_text('[camera]\nfov_deg = 0\n'), "camera.fov_deg",
     "must be a number in (0, 179], not 0"),
    (scene_text('[camera]\nposition = [0, 0, 0]\n'), "camera.target", "must differ"),
    (scene_text('[camera]\nzoom = 2\n'), "camera.zoom", "unknown key"),
    (scene_text('[extra]\n'), "extra", "unknown key"),
    (scene_text(material='[materials.bricks]\nfile = "nope.toml"\n'),
     "materials.bricks.file", "no such file: nope.toml"),
    (scene_text(material='materials = 3\n'), "materials", "must be a table"),
])
def test_scene_errors_name_file_and_key_path(folder, text, key, fragment):
    path = write(folder, "scene.toml", text)
    message = error_of(load_scene, path)
    assert message.startswith(f"{path}: {key}: "), message
    assert fragment in message


def test_error_inside_an_included_material_file_names_that_file(folder):
    included = write(folder, "bad.toml", 'method = "pom"\nheight_map = "h.png"\nmax_steps = 0\n')
    path = write(folder, "scene.toml", scene_text(material='[materials.b]\nfile = "bad.toml"\n',
                                                  meshes='[[meshes]]\nsource = "quad"\n'
                                                         'material = "b"\n'))
    message = error_of(load_scene, path)
    assert message.startswith(f"{included}: max_steps: must be an integer in 1..256"), message


def test_invalid_toml_and_missing_file(folder):
    path = write(folder, "broken.toml", "method = \n")
    assert error_of(load_material, path).startswith(f"{path}: invalid TOML: ")
    missing = os.path.join(folder, "absent.toml")
    assert error_of(load_scene, missing) == f"{missing}: no such file"


@pytest.mark.parametrize("value", ["[" * 50000 + "]" * 50000,
                                   "{a = " * 50000 + "}" * 50000])
def test_deeply_nested_toml_is_one_error_not_a_recursion_error(folder, value):
    # tomllib recurses once per level: 50,000 levels raised RecursionError (issue 21, item 6).
    path = write(folder, "deep.toml", f'method = "normal"\nx = {value}\n')
    for load in (load_material, load_scene):
        assert error_of(load, path) == \
            f"{path}: invalid TOML: arrays or inline tables nested too deeply"


def test_a_binary_file_named_as_a_toml_says_what_it_is(folder):
    png = os.path.join(folder, "material.toml")
    with open(png, "wb") as handle:
        handle.write((SAMPLES / "bricks_height.png").read_bytes())
    assert error_of(load_material, png) == \
        f"{png}: not a TOML file: it is a PNG image, not text"
    latin = os.path.join(folder, "latin.toml")
    with open(latin, "wb") as handle:
        handle.write('name = "pierre à"\n'.encode("latin-1"))
    assert error_of(load_material, latin) == f"{latin}: not a TOML file: not UTF-8 text (byte 15)"


def test_the_docs_range_table_is_the_one_table():
    from surfmaps.material.parameters import RANGES

    text = (SAMPLES.parent / "docs" / "materials.md").read_text(encoding="utf-8")
    section = text.split("## Ranges", 1)[1].split("\n## ", 1)[0]
    rows = [line.split("|")[1:3] for line in section.splitlines() if line.startswith("| `")]
    assert {key.strip().strip("`"): value.strip() for key, value in rows} == \
        {key: value.text() for key, value in RANGES.items()}


def test_every_numeric_key_has_a_bounded_range_and_the_loader_uses_it(folder):
    """Each material key of RANGES is refused one past each of its bounds, through the TOML
    loader, with the table's own words (the loader holds no ranges of its own)."""
    import math

    from surfmaps.material.parameters import RANGES

    material_keys = [k for k in RANGES if "." not in k and k not in ("depth", "texture_size")]
    assert all(math.isfinite(r.low) and math.isfinite(r.high) for r in RANGES.values())
    method = {"refinement_tolerance_texels": "relief", "shadow_radius_deg": "maxmip",
              "error_budget": "auto", "budget_elevation_deg": "auto"}
    extra = {"maxmip": "shadows = true\n", "auto": "error_budget = 1\n"}
    for key in material_keys:
        r = RANGES[key]
        step = 1 if r.kind == "int" else max(abs(r.high), 1.0) * 1e-3
        for outside in (r.low - step if not r.low_open else r.low,
                        r.high + step if not r.high_open else r.high):
            value = int(outside) if r.kind == "int" else outside
            shown = f"[{value!r}, 0.5, 0.5]" if r.kind == "vec3" else repr(value)
            m = method.get(key, "pom")
            head = extra.get(m, "") if key != "error_budget" else ""
            if key == "bits_tolerance_deg":
                head = 'bits = "auto"\n'
            path = write(folder, "m.toml", f'method = "{m}"\nheight_map = "h.png"\n{head}'
                                           f"{key} = {shown}\n")
            message = error_of(load_material, path)
            assert message.startswith(f"{path}: {key}: must be {r.text()}, not "), message


def test_as_dict_is_plain_data():
    scene = load_scene(SAMPLE_SCENE)
    data = materials.as_dict(scene)
    assert data["materials"]["rock"]["method"] == "iterative"
    assert data["lights"][1]["position"] == [-6.0, 2.0, 4.0]
