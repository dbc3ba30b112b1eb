"""The bundled GLSL library: specialisation, offline compile of every variant (glslang), the
program declaring exactly the plan's names, compile errors and the compile cache."""

from __future__ import annotations

import itertools
import shutil
import subprocess
import sys

import pytest

from surfmaps.errors import ShaderCompileError, UsageError
from surfmaps.material import plan
from surfmaps.material.records import METHODS, PARALLAX_METHODS, Material
from surfmaps.render import shader_sources


def _material(method, shadows=False, silhouettes=False, base=False):
    return Material(name="m", method=method, shadows=shadows, silhouettes=silhouettes,
                    base_color_map="base.png" if base else None)


def test_defines_go_right_after_version_with_line_directive():
    text = shader_sources.specialise("#version 330 core\nvoid main() {}\n",
                              {"B": None, "A": 3})
    assert text.splitlines() == ["#version 330 core", "#define A 3", "#define B", "#line 2",
                                 "void main() {}"]


def test_specialise_refuses_a_source_without_version_and_bad_names():
    with pytest.raises(UsageError):
        shader_sources.specialise("void main() {}\n", {})
    with pytest.raises(UsageError):
        shader_sources.define_lines({"NOT VALID": None})


def test_sources_for_plan_carry_the_plan_defines():
    p = plan.needs(_material("pom", shadows=True), light_count=3)
    sources = shader_sources.sources_for_plan(p)
    for name, value in p.defines.items():
        line = f"#define {name}" if value is None else f"#define {name} {value}"
        assert line in sources.vertex.splitlines()
        assert line in sources.fragment.splitlines()
    assert shader_sources.STUDY_MODE not in sources.defines
    assert "#define STUDY_MODE" in shader_sources.sources_for_plan(p, study=True).fragment
    with pytest.raises(UsageError):
        shader_sources.sources_for_plan(p, glsl="120")


def test_import_surfmaps_render_modules_does_not_import_moderngl():
    code = ("import sys, surfmaps, surfmaps.render.shader_sources, surfmaps.render.preview, "
            "surfmaps.reference, surfmaps.validate; "
            "sys.exit(1 if 'moderngl' in sys.modules else 0)")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


VARIANTS = [(method, shadows, silhouettes, lights, lighting)
            for method in METHODS
            for shadows, silhouettes in ((False, False), (True, True))
            for lights, lighting in ((1, None), (8, "phong"))
            if not ((shadows or silhouettes) and method not in PARALLAX_METHODS)]


@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslang-tools not installed")
def test_every_variant_compiles_offline_with_glslang(tmp_path):
    """The reference GLSL front end accepts every method x option x light-count variant
    (independent of the driver the other tests use)."""
    paths = []
    for index, (method, shadows, silhouettes, lights, lighting) in enumerate(VARIANTS):
        p = plan.needs(_material(method, shadows, silhouettes, base=index % 2 == 0), lights,
                       lighting=lighting)
        for study in (False, True):
            sources = shader_sources.sources_for_plan(p, study=study)
            for stage, text in (("vert", sources.vertex), ("frag", sources.fragment)):
                path = tmp_path / f"{method}_{index}_{int(study)}.{stage}"
                path.write_text(text)
                paths.append(str(path))
    run = subprocess.run(["glslangValidator", *paths], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-1000:]


# --- tests below need an OpenGL context ----------------------------------------------------

@pytest.fixture(scope="module")
def ctx():
    from surfmaps.render import context

    if not context.available():
        pytest.skip("no OpenGL 3.3 context (EGL) on this machine")
    return context.get_context()


@pytest.mark.parametrize("method", METHODS)
def test_program_declares_exactly_the_plan_names(ctx, method):
    """Active uniforms and attributes of the linked program == plan.uniforms/attributes: a
    uniform the method does not use does not exist in the program (and none is missing)."""
    options = [(False, False, False)]
    if method in PARALLAX_METHODS:
        options.append((True, True, True))
    for shadows, silhouettes, base in options:
        p = plan.needs(_material(method, shadows, silhouettes, base), light_count=2)
        program = shader_sources.compile_program(ctx, p.defines)
        names = set(program)
        assert names - set(p.attributes) == set(p.uniforms), (method, shadows)
        active = names & {"a_position", "a_normal", "a_uv", "a_tangent"}
        # Lighting-only methods never read the uv: the driver may drop a_uv, nothing else.
        assert active <= set(p.attributes) and set(p.attributes) - active <= {"a_uv"}


def test_binormal_attribute_variant_links(ctx):
    p = plan.needs(_material("pom"), 1, target="osgt", binormal=True)
    assert "a_binormal" in p.attributes
    program = shader_sources.compile_program(ctx, p.defines)
    assert "a_binormal" in set(program)


def test_compile_error_carries_file_defines_and_driver_log(ctx):
    defines = {"LIGHT_COUNT": "not_a_number", "SPECULAR_BLINN": None}
    with pytest.raises(ShaderCompileError) as info:
        shader_sources.compile_program(ctx, defines)
    error = info.value
    assert error.path == shader_sources.FRAGMENT_FILE
    assert error.defines["LIGHT_COUNT"] == "not_a_number"
    assert error.log and error.exit_code == 1


def test_compile_cache_returns_the_same_program(ctx):
    p = plan.needs(_material("steep"), 1)
    first = shader_sources.compile_program(ctx, p.defines)
    assert shader_sources.compile_program(ctx, dict(p.defines)) is first
    assert shader_sources.compile_program(ctx, p.defines, study=True) is not first


def test_bundled_sources_load_through_importlib_resources():
    for name in (shader_sources.VERTEX_FILE, shader_sources.FRAGMENT_FILE):
        assert shader_sources.load_source(name).startswith("#version 330 core")
    with pytest.raises(UsageError):
        shader_sources.load_source("missing.glsl")


def test_fragment_loops_sample_with_explicit_gradients():
    """Inside loops only textureGrad/textureLod may sample (docs/conventions.md)."""
    text = shader_sources.load_source(shader_sources.FRAGMENT_FILE)
    assert "texture(" not in text.replace("textureGrad(", "").replace("textureLod(", "")


def test_variants_list_covers_every_method():
    assert {v[0] for v in VARIANTS} == set(METHODS)
    assert any(v[1] for v in VARIANTS) and any(v[3] == 8 for v in VARIANTS)
    assert len(list(itertools.chain(VARIANTS))) == len(VARIANTS)
