"""The architecture as a test: layers that only point down, no library code that knows the
CLI, one method registry and one material -> shader-parameter table, and a sample-scene bake
that stays byte-for-byte what it was when the code was moved around.

The layer list itself is the ``[tool.importlinter]`` contract in pyproject.toml, one folder a
layer, and ARCHITECTURE.md's "Layers" table states the same list (a test below compares
them); ``lint-imports`` (PyPI import-linter, in the ``test`` extra) checks the imports.
"""

from __future__ import annotations

import ast
import hashlib
import importlib.util
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO, SAMPLES

LIBRARY = REPO / "surfmaps"
CLI = LIBRARY / "cli"
#: sha256 of every file a --no-validate bake of the sample scene writes (see regenerate()).
SAMPLE_BAKE_HASHES = Path(__file__).with_name("sample_bake.sha256.json")


def _python_files(folder: Path):
    return sorted(p for p in folder.rglob("*.py") if "__pycache__" not in p.parts)


def _imports(tree):
    """(module name, line, inside a function) for every import statement of ``tree``; a
    relative import is reported with leading dots."""
    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            inside = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef))
            if isinstance(child, ast.Import):
                for alias in child.names:
                    yield alias.name, child.lineno, in_function
            elif isinstance(child, ast.ImportFrom):
                module = "." * child.level + (child.module or "")
                for alias in child.names:
                    yield f"{module}.{alias.name}" if module else alias.name, child.lineno, \
                        in_function
            yield from visit(child, inside)
    yield from visit(tree, False)


def test_the_layers_contract_is_kept():
    """lint-imports over pyproject's contract: every import of surfmaps points down."""
    if importlib.util.find_spec("importlinter") is None:
        pytest.skip("import-linter is not installed (pip install -e '.[test]')")
    # the lint-imports console script's entry point, run by the interpreter under test
    command = [sys.executable, "-c", "import sys; from importlinter.cli import "
               "lint_imports_command; sys.exit(lint_imports_command())", "--no-cache"]
    run = subprocess.run(command, cwd=REPO, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-2000:]
    assert "1 kept, 0 broken" in run.stdout, run.stdout[-2000:]


def _library_files():
    """Every module of the library below the CLI (surfmaps/ less surfmaps/cli/)."""
    return [p for p in _python_files(LIBRARY) if CLI not in p.parents]


def test_the_library_never_imports_the_cli():
    """The CLI is the top layer of the contract; this states the same rule without
    import-linter, so it holds on a machine without the test extra."""
    offenders = []
    for path in _library_files():
        for module, line, _inside in _imports(ast.parse(path.read_text(encoding="utf-8"))):
            if module == "surfmaps.cli" or module.startswith("surfmaps.cli."):
                offenders.append(f"{path.relative_to(REPO)}:{line} imports {module}")
    assert not offenders, offenders


def _contract_layers() -> list[str]:
    text = (REPO / "pyproject.toml").read_text(encoding="utf-8")
    block = re.search(r"^layers = \[\n(.*?)^\]", text, re.M | re.S).group(1)
    return re.findall(r'"([^"]+)"', block)


def test_architecture_states_the_contract():
    """ARCHITECTURE.md's layer table names the contract's layers, in its order: each row's
    first cell is the layer, its folders separated by `` | `` as in pyproject."""
    text = (REPO / "ARCHITECTURE.md").read_text(encoding="utf-8")
    section = text.split("## Layers", 1)[1].split("\n## ", 1)[0]
    rows = [line.split("|")[1:-1] for line in section.splitlines() if line.startswith("| `")]
    stated = [" | ".join(re.findall(r"`([a-z_]+)(?:/|\.py)`", cells[0])) for cells in rows]
    assert stated == _contract_layers()


def test_every_error_is_defined_once_and_in_the_readme_table():
    """errors.py is the one home of surfmaps' exceptions, and the README's exit-code table
    names every one of them in the row of its exit code."""
    import surfmaps.errors as errors

    elsewhere = []
    for path in _python_files(LIBRARY):
        if path.name == "errors.py":
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ClassDef) and any(
                    getattr(base, "id", getattr(base, "attr", "")).endswith(("Error", "Exception",
                                                                              "Interrupt"))
                    for base in node.bases):
                elsewhere.append(f"{path.relative_to(REPO)}:{node.lineno} {node.name}")
    assert not elsewhere, elsewhere
    defined = {name: cls for name, cls in vars(errors).items()
               if isinstance(cls, type) and issubclass(cls, BaseException)
               and cls.__module__ == errors.__name__}
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    rows = {int(m.group(1)): set(re.findall(r"`(\w+)`", m.group(2)))
            for m in re.finditer(r"^\| (\d+) \|[^|]*\|(.*)\|$", readme, re.M)}
    stated = {name: code for code, names in rows.items() for name in names}
    assert stated == {name: cls.exit_code for name, cls in defined.items()}


def test_the_house_shape():
    """Folders by family (issue 20's goals): at most 12 layers, one folder or errors.py each;
    at most 2 loose modules beside __init__.py and errors.py; no module over 600 lines; no
    alias module (``sys.modules[...] = ...``)."""
    layers = _contract_layers()
    assert len(layers) <= 12, layers
    for layer in layers:
        for name in layer.split(" | "):
            assert (LIBRARY / name).is_dir() or (LIBRARY / f"{name}.py").is_file(), name
    loose = sorted(p.name for p in LIBRARY.glob("*.py")
                   if p.name not in ("__init__.py", "errors.py"))
    assert len(loose) <= 2, loose
    long = {str(p.relative_to(REPO)): n for p in _python_files(LIBRARY)
            if (n := len(p.read_text(encoding="utf-8").splitlines())) > 600}
    assert not long, long
    aliases = [str(p.relative_to(REPO)) for p in _python_files(LIBRARY)
               if re.search(r"sys\.modules\[[^]]*\]\s*=", p.read_text(encoding="utf-8"))]
    assert not aliases, aliases


def test_no_function_level_imports_of_our_own_modules():
    """A module's header shows what it depends on: imports of surfmaps modules sit at the top
    (heavy third-party modules such as moderngl may still be imported where they are used)."""
    offenders = []
    for path in _python_files(LIBRARY):
        for module, line, inside in _imports(ast.parse(path.read_text(encoding="utf-8"))):
            if inside and (module.startswith(("surfmaps", ".")) or module == "surfmaps"):
                offenders.append(f"{path.relative_to(REPO)}:{line} imports {module}")
    assert not offenders, offenders


_FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


def test_no_library_error_message_names_a_cli_flag():
    """The library does not know its CLI: no string in a ``raise`` of surfmaps/ (nor a
    returned warning of normals) names a command-line flag; the CLI words its own."""
    offenders = []
    for path in _library_files():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if not isinstance(node, ast.Raise) or node.exc is None:
                continue
            for part in ast.walk(node.exc):
                if isinstance(part, ast.Constant) and isinstance(part.value, str) \
                        and _FLAG.search(part.value):
                    offenders.append(f"{path.relative_to(REPO)}:{node.lineno}: {part.value!r}")
    from surfmaps.maps import normals

    warning = normals.banding_warning(8, False, "central")
    assert warning and not _FLAG.search(warning), warning
    assert not offenders, offenders


def test_the_flag_pattern_finds_flags_and_nothing_else():
    # the check above can fail: it sees flags, not dashes in prose or negative numbers
    assert _FLAG.search("a material file needs --mesh MESH")
    assert _FLAG.search("--per: expected mesh")
    assert not _FLAG.search("B = w·cross(N, T) -- a note, −1 and -1e-3, x--y")


def test_the_cpu_registry_has_every_normal_mapped_method_and_nothing_else():
    from surfmaps.material.records import NORMAL_MAPPED_METHODS, PYRAMID_METHODS
    from surfmaps.reference import maxmip, methods, parallax

    assert set(methods.METHOD_FUNCTIONS) == set(NORMAL_MAPPED_METHODS)
    assert methods.METHOD_FUNCTIONS["maxmip"] is maxmip.maxmip
    for method in NORMAL_MAPPED_METHODS:
        shadow = methods.shadow_function(method)
        expected = maxmip.soft_shadow if method in PYRAMID_METHODS else parallax.soft_shadow
        assert shadow is expected, method


def test_every_method_of_the_registry_is_planned_traced_and_compiled():
    """materials.METHOD_TABLE is the one list: plan compiles each parallax method's define,
    the CPU reference traces every normal-mapped one, and the GLSL library has its branch."""
    from surfmaps.material import plan
    from surfmaps.material.records import METHOD_TABLE, Material
    from surfmaps.reference import methods

    fragment = (LIBRARY / "render" / "shaders" / "surfmaps.frag.glsl").read_text()
    for name, method in METHOD_TABLE.items():
        planned = plan.needs(Material(name="m", method=name, height_map="h.png"))
        assert planned.needs_tangents == method.normal_map, name
        assert planned.needs_height == method.height, name
        assert ("u_height_pyramid" in planned.textures) == method.pyramid, name
        assert ("MAX_STEPS_BOUND" in planned.defines) == method.marching, name
        assert set(method.uniforms) <= set(planned.uniforms) | set(planned.textures), name
        assert (name in methods.METHOD_FUNCTIONS) == method.normal_map, name
        if method.height:
            assert method.define in planned.defines and method.define in fragment, name


def test_the_parameter_table_names_the_contract_types():
    """Every parameter's uniform is a uniform of the shader contract, of the same GLSL type,
    and every uniform a method reads from the material is in the table."""
    from surfmaps.material import parameters, plan

    for p in parameters.PARAMETERS:
        assert plan.GLSL_TYPES[p.uniform] == p.glsl, p
    read = set(plan.UNIFORMS_ALWAYS) | set(plan.UNIFORMS_SHADOWS) \
        | set(plan.UNIFORMS_MAXMIP_SHADOWS) | set(plan.UNIFORMS_REFINEMENT_TOLERANCE) \
        | {u for names in plan.UNIFORMS_BY_METHOD.values() for u in names}
    from_material = read - set(plan.UNIFORMS_FRAME) - set(plan.TEXTURE_UNITS)
    assert from_material == set(parameters.BY_UNIFORM)
    assert set(parameters.LIGHT_UNIFORMS) == set(plan.UNIFORMS_LIGHTS)


def test_the_parameter_table_round_trips_through_the_gltf_fields():
    """Writer and reader use the same table: a material with every parameter away from its
    default comes back from its SURFMAPS_parallax fields with those values (exact: ints are
    ints, floats are written and read as Python floats)."""
    from surfmaps.material import parameters
    from surfmaps.material.records import Material

    source = Material(name="m", method="relief", scale=0.0625, bias=-0.01, iterations=7,
                      min_steps=5, max_steps=27, refinement_steps=6,
                      refinement_tolerance_texels=0.25, shadows=True, shadow_steps=11,
                      shadow_radius_deg=3.5)
    every = {p.uniform for p in parameters.PARAMETERS}
    fields = parameters.gltf_fields(source, every)
    assert fields["shadows"] == {"steps": 11, "radiusDeg": 3.5}
    assert list(fields) == ["scale", "bias", "iterations", "minSteps", "maxSteps",
                            "refinementSteps", "refinementToleranceTexels", "shadows"]
    back = parameters.read_gltf_fields(json.loads(json.dumps(fields)), Material(name="m"))
    for p in parameters.PARAMETERS:
        if p.gltf is not None:
            assert getattr(back, p.target) == getattr(source, p.target), p.uniform
    assert back.shadows is True
    # only what the program reads is written
    assert parameters.gltf_fields(source, {"u_scale"}) == {"scale": 0.0625}


def test_preview_and_osg_uniform_values_come_from_the_same_table():
    from surfmaps.bake import osg
    from surfmaps.material import parameters
    from surfmaps.material.records import Material, PointLight, Scene

    material = Material(name="m", method="pom", scale=0.04, diffuse=(0.5, 0.25, 0.125))
    scene = Scene(materials={"m": material}, lights=[PointLight(position=(1.0, 2.0, 3.0)),
                                                     PointLight(linear_attenuation=0.5)])
    values = {**parameters.uniform_values(material),
              **parameters.light_uniform_values(scene.lights)}
    for name, value in values.items():
        _type, count, flat = osg.uniform_values(name, material, scene)
        if name == "u_light_position":  # world space: OSG's z-up world, (x, y, z) → (x, −z, y)
            value = [(x, -z, y) for x, y, z in value]
        expected = [float(x) for x in (value if isinstance(value, (tuple, list)) else [value])
                    for x in (x if isinstance(x, tuple) else [x])]
        assert flat == expected, name
        assert count == (len(scene.lights) if name in parameters.LIGHT_UNIFORMS else 1)
    assert values["u_bias"] == -0.02  # effective_bias: -scale / 2 when bias is None


def _bake_hashes(out: Path) -> dict:
    from surfmaps.bake.scene import bake_scene
    from surfmaps.material.records import load_scene

    bake_scene(load_scene(SAMPLES / "scenes" / "sample.toml"), out, ("glb", "gltf", "osgt"),
               validate=False)
    return {p.relative_to(out).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(out.rglob("*")) if p.is_file()}


def test_the_sample_scene_bakes_to_the_recorded_bytes(tmp_path):
    """A regression lock, not a correctness proof (the bake's own tests check the contents):
    the sample scene's glb, gltf + bin, osgt and textures are byte-identical to the recorded
    hashes. They were recorded with main's code before the layering refactor and unchanged by
    it. A change that means to alter the bytes (a new encoder, exact tangents) regenerates
    them: ``python tests/test_layers.py --regenerate``, and says so in its commit."""
    recorded = json.loads(SAMPLE_BAKE_HASHES.read_text(encoding="utf-8"))
    assert _bake_hashes(tmp_path / "out") == recorded


def regenerate() -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        hashes = _bake_hashes(Path(folder) / "out")
    SAMPLE_BAKE_HASHES.write_text(json.dumps(hashes, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {SAMPLE_BAKE_HASHES} ({len(hashes)} files)")


if __name__ == "__main__":
    if sys.argv[1:] != ["--regenerate"]:
        sys.exit("usage: python tests/test_layers.py --regenerate")
    regenerate()
