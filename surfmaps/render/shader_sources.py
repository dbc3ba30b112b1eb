"""GLSL sources of the bundled shader library, specialised with a Plan's #defines.

The library has one vertex and one fragment source (``shaders/surfmaps.vert.glsl``,
``shaders/surfmaps.frag.glsl``, loaded with importlib.resources). A material gets only the code
paths it uses: ``plan.needs(material).defines`` are inserted right after the ``#version`` line
(docs/conventions.md, "Shaders"). The same text is what the glTF/OSG writers embed, so a baked asset
and the preview run the same program::

    from surfmaps.material import plan
    from surfmaps.render import shader_sources
    sources = shader_sources.sources_for_plan(plan.needs(material, light_count=2))
    sources.vertex, sources.fragment          # str, GLSL 3.30 core

This module does not import moderngl; ``compile_program`` takes a moderngl context.
"""

from __future__ import annotations

import importlib.resources
import re
from dataclasses import dataclass, field
from functools import lru_cache

from surfmaps.errors import ShaderCompileError, UsageError

VERTEX_FILE = "surfmaps.vert.glsl"
FRAGMENT_FILE = "surfmaps.frag.glsl"
#: GLSL versions the library is written for.
GLSL_VERSIONS = ("330",)
#: Renderer-only define: the fragment writes (final u, final v, ray depth, fetch count).
STUDY_MODE = "STUDY_MODE"

_DEFINE_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


@dataclass(frozen=True)
class ShaderSources:
    """Specialised GLSL text of one program.

    vertex, fragment: complete sources (``#version`` line, then one ``#define`` per entry of
    ``defines`` in sorted order, then the library text). defines: name -> value (None = flag).
    """

    vertex: str
    fragment: str
    defines: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        return {"vertex": self.vertex, "fragment": self.fragment, "defines": self.defines}


@lru_cache(maxsize=None)
def load_source(name: str) -> str:
    """The unspecialised text of a bundled shader file (``surfmaps.vert.glsl`` ...)."""
    resource = importlib.resources.files("surfmaps.render").joinpath("shaders", name)
    try:
        return resource.read_text(encoding="utf-8")
    except FileNotFoundError as error:
        raise UsageError(f"{name}: no such bundled shader") from error


def define_lines(defines: dict) -> str:
    """``#define NAME VALUE`` lines, sorted by name, each ending in a newline."""
    lines = []
    for name in sorted(defines):
        if not _DEFINE_NAME.match(str(name)):
            raise UsageError(f"define name {name!r} is not a GLSL identifier")
        value = defines[name]
        lines.append(f"#define {name}" if value is None else f"#define {name} {value}")
    return "".join(line + "\n" for line in lines)


def specialise(source: str, defines: dict) -> str:
    """Insert ``defines`` after the first line of ``source`` (which must be ``#version``).

    The ``#line 2`` directive that follows keeps driver log line numbers equal to the file's.
    """
    first, newline, rest = source.partition("\n")
    if not first.startswith("#version"):
        raise UsageError("shader source must start with a #version line")
    return first + newline + define_lines(defines) + "#line 2\n" + rest


def sources_for_defines(defines: dict, *, study: bool = False) -> ShaderSources:
    """Specialised vertex and fragment text for a defines mapping (see ``sources_for_plan``)."""
    defines = dict(defines)
    if study:
        defines[STUDY_MODE] = None
    return ShaderSources(vertex=specialise(load_source(VERTEX_FILE), defines),
                         fragment=specialise(load_source(FRAGMENT_FILE), defines),
                         defines=defines)


def sources_for_plan(plan, *, glsl: str = "330", study: bool = False) -> ShaderSources:
    """The GLSL program a material's Plan needs (what the OSG/glTF writers embed).

    plan: ``surfmaps.material.plan.Plan``; its ``defines`` select the method and options.
    glsl: "330" (GLSL 3.30 core; the only flavour so far). study: add STUDY_MODE (fragment
    output = (u', v', ray depth, fetches) for an RGBA32F target; preview/study only).
    Uniform types for writers: matrices mat4/mat3, colours and light arrays vec3,
    ``u_uv_bounds`` vec4 (u_min, u_max, v_min, v_max), step/iteration counts int
    (``surfmaps.material.plan.GLSL_TYPES``).
    """
    if glsl not in GLSL_VERSIONS:
        raise UsageError(f"glsl must be one of {', '.join(GLSL_VERSIONS)}, not {glsl!r}")
    return sources_for_defines(plan.defines, study=study)


def _failing_file(log: str) -> str:
    lowered = log.lower()
    if "fragment" in lowered:
        return FRAGMENT_FILE
    if "vertex" in lowered:
        return VERTEX_FILE
    return f"{VERTEX_FILE}+{FRAGMENT_FILE}"


# (id(context), sorted defines) -> moderngl.Program
_PROGRAM_CACHE: dict = {}


def compile_program(ctx, defines: dict, *, study: bool = False):
    """A linked moderngl Program for ``defines``, cached per context and define set.

    Raises ShaderCompileError (file, defines, driver log) when the driver rejects the text.
    """
    key = (id(ctx), tuple(sorted((k, str(v)) for k, v in defines.items())), study)
    program = _PROGRAM_CACHE.get(key)
    if program is not None:
        return program
    sources = sources_for_defines(defines, study=study)
    try:
        program = ctx.program(vertex_shader=sources.vertex, fragment_shader=sources.fragment)
    except Exception as error:  # moderngl.Error carries the driver's log in its message
        log = str(error)
        raise ShaderCompileError(f"GLSL compile/link failed with defines {sources.defines}",
                                 path=_failing_file(log), defines=sources.defines,
                                 log=log) from error
    _PROGRAM_CACHE[key] = program
    return program
