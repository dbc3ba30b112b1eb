"""The three.js plugin's method code, generated from surfmaps' own fragment shader.

The GLSL of every parallax method lives once, in ``shaders/surfmaps.frag.glsl``. The three.js
GLTFLoader plugin (``viewers/three/``) does not keep a second copy: ``module_text()`` cuts the
method sections out of that file by fixed anchor lines, wraps them for a three.js
``onBeforeCompile`` patch and writes them, with the method variants of ``surfmaps.material.plan.needs``
and the parameter table of ``surfmaps.material.parameters``, into one ES module
(``viewers/three/src/generated.js``; ``viewers/three/scripts/generate.py`` writes it,
tests/test_viewer_three.py fails when the file and this function disagree).

Sections taken verbatim (only two calls renamed, see ``REWRITES``):
  constants     from ``#ifndef MAX_STEPS_BOUND`` up to the first ``in`` declaration
  uniforms      the method uniforms, from ``#ifdef USE_NORMAL_MAP`` / ``in vec4 v_tangent;`` up
                to the colour output (``in`` lines dropped: three.js has its own varyings)
  helpers       every global and function after the outputs, up to ``void main() {``
  surface       main's ``#ifdef USE_NORMAL_MAP`` body: tangent frame, the method's trace,
                silhouette discard, final fetch, mapped normal; wrapped in
                ``surfmaps_surface(...)``

Texture coordinates: the shader library works with v up over maps uploaded bottom row first;
three.js uploads glTF images top row first and its uvs have v down. The two renamed calls
sample the surface map at (u, 1 − v) and read pyramid row (rows − 1 − y), so the wrapped code
traces in its own v-up frame on exactly the texels the preview renderer reads, and the caller
converts the entry and the traced uv at its boundary.
"""

from __future__ import annotations

import json
from itertools import product

from surfmaps.errors import UsageError
from surfmaps.material import parameters, plan
from surfmaps.material.records import PARALLAX_METHODS, Material
from surfmaps.render import shader_sources

#: Calls renamed in the taken sections: (text, replacement, how many times the file has it).
REWRITES = (
    ("textureGrad(u_surface_map, ", "surfmaps_texture_surface(", 1),
    ("texelFetch(u_height_pyramid, ", "surfmaps_texel_pyramid(", 1),
)

#: Defines of a Plan that three.js decides instead (its own lights, colour maps and tangents).
NOT_PLUGIN_DEFINES = ("LIGHT_COUNT", "SPECULAR_PHONG", "SPECULAR_BLINN", "USE_BASE_COLOR_MAP",
                      "USE_BINORMAL_ATTRIBUTE")

#: The sampling wrappers the renamed calls go to (three.js' v-down upload, see module doc).
_SAMPLING = """\
// surfmaps' v-up uv over three.js' top-row-first upload of the same image.
vec4 surfmaps_texture_surface(vec2 uv, vec2 duv_dx, vec2 duv_dy) {
    return textureGrad(u_surface_map, vec2(uv.x, 1.0 - uv.y), duv_dx * vec2(1.0, -1.0),
                       duv_dy * vec2(1.0, -1.0));
}
#ifdef METHOD_MAXMIP
vec4 surfmaps_texel_pyramid(ivec2 texel, int level) {
    int rows = textureSize(u_height_pyramid, 0).y;
    return texelFetch(u_height_pyramid, ivec2(texel.x, rows - 1 - texel.y), level);
}
#endif
"""

_SURFACE_HEAD = """\
// main()'s USE_NORMAL_MAP body of surfmaps.frag.glsl: v_uv is the entry uv (v up), v_tangent
// the tangent with its handedness w, n_interp the unit interpolated normal and view the unit
// vector toward the eye (one common space); writes the traced uv (v up), the ray depth, the
// mapped normal, the surface texel at the traced uv and the tangent frame.
void surfmaps_surface(vec2 v_uv, vec4 v_tangent, vec3 n_interp, vec3 view, inout vec2 uv,
                      inout vec3 normal, inout float depth, out vec4 surface_out,
                      out mat3 tbn_out, out bool tbn_ok_out) {
    g_duv_dx = dFdx(v_uv);
    g_duv_dy = dFdy(v_uv);
    {
"""

_SURFACE_TAIL = """\
    surface_out = surface;
    tbn_out = tbn;
    tbn_ok_out = tbn_ok;
    }
}
"""


def _index(lines: list[str], text: str, start: int = 0) -> int:
    """Index of the first line at or after ``start`` whose stripped text is ``text``."""
    for i in range(start, len(lines)):
        if lines[i].strip() == text:
            return i
    raise UsageError(f"{shader_sources.FRAGMENT_FILE}: anchor line {text!r} not found (the three.js "
                     f"plugin's sections, surfmaps/render/three_glsl.py)")


def sections(source: str | None = None) -> dict[str, str]:
    """The four sections of the fragment shader the plugin uses (module doc), rewritten."""
    text = source if source is not None else shader_sources.load_source(shader_sources.FRAGMENT_FILE)
    for old, _new, count in REWRITES:
        if text.count(old) != count:
            raise UsageError(f"{shader_sources.FRAGMENT_FILE}: {old!r} occurs {text.count(old)} times, "
                             f"the three.js plugin expects {count}")
    lines = text.splitlines()
    constants = lines[_index(lines, "#ifndef MAX_STEPS_BOUND"):
                      _index(lines, "in vec3 v_world_position;")]
    tangent_in = _index(lines, "in vec4 v_tangent;")
    if lines[tangent_in - 1].strip() != "#ifdef USE_NORMAL_MAP":
        raise UsageError(f"{shader_sources.FRAGMENT_FILE}: 'in vec4 v_tangent;' is no longer the "
                         f"first line under #ifdef USE_NORMAL_MAP")
    output = _index(lines, "layout(location = 0) out vec4 o_color;", tangent_in)
    uniforms = [line for line in lines[tangent_in - 1:output]
                if not line.lstrip().startswith("in ")]
    main = _index(lines, "void main() {", output)
    helpers = lines[_index(lines, "#endif", output) + 1:main]
    body_start = _index(lines, "#ifdef USE_NORMAL_MAP", main) + 1
    body = lines[body_start:_index(lines, "#endif  // USE_NORMAL_MAP", body_start)]
    taken = {"constants": constants, "uniforms": uniforms, "helpers": helpers,
             "surface": body}
    result = {}
    for name, chunk in taken.items():
        joined = "\n".join(chunk) + "\n"
        for old, new, _count in REWRITES:
            joined = joined.replace(old, new)
        result[name] = joined
    return result


def fragment_pars(source: str | None = None) -> str:
    """Everything the plugin inserts before three.js' ``void main()``: constants, uniforms,
    the sampling wrappers, helpers and ``surfmaps_surface``."""
    part = sections(source)
    return (part["constants"] + part["uniforms"] + _SAMPLING + part["helpers"] + _SURFACE_HEAD
            + part["surface"] + _SURFACE_TAIL)


def variants() -> dict:
    """method -> list of {shadows, silhouettes, tolerance, defines, uniforms}: the Plan of each
    parallax method with each option, as the plugin compiles it (``NOT_PLUGIN_DEFINES``
    dropped; uniforms = the Plan's ones that a material or primitive value feeds)."""
    fed = {p.uniform for p in parameters.PARAMETERS if p.gltf is not None}
    fed.update(plan.UNIFORMS_SILHOUETTES)
    table = {}
    for method in PARALLAX_METHODS:
        rows = []
        tolerances = (False, True) if method == "relief" else (False,)
        for shadows, silhouettes, tolerance in product((False, True), (False, True),
                                                       tolerances):
            material = Material(name=method, method=method, shadows=shadows,
                                silhouettes=silhouettes,
                                refinement_tolerance_texels=0.5 if tolerance else None)
            p = plan.needs(material)
            rows.append({
                "shadows": shadows, "silhouettes": silhouettes, "tolerance": tolerance,
                "defines": {k: v for k, v in p.defines.items() if k not in NOT_PLUGIN_DEFINES},
                "uniforms": [u for u in p.uniforms if u in fed],
                "pyramid": "u_height_pyramid" in p.textures,
            })
        table[method] = rows
    return table


def parameter_table() -> list[dict]:
    """The glTF-carried rows of ``surfmaps.material.parameters.PARAMETERS``: uniform, key ("a.b"
    nests), GLSL type, range."""
    return [{"uniform": p.uniform, "key": p.gltf, "glsl": p.glsl, "low": p.range.low, "high": p.range.high}
            for p in parameters.PARAMETERS if p.gltf is not None]


def module_text(source: str | None = None) -> str:
    """The generated ES module (``viewers/three/src/generated.js``)."""
    data = {"extension": parameters.EXTENSION, "fragmentPars": fragment_pars(source),
            "variants": variants(), "parameters": parameter_table()}
    lines = ["// GENERATED by viewers/three/scripts/generate.py from surfmaps/render/shaders/"
             "surfmaps.frag.glsl,",
             "// surfmaps.material.plan.needs and surfmaps.material.parameters (surfmaps/render/three_glsl.py). "
             "Do not edit:",
             "// tests/test_viewer_three.py fails when this file and its sources disagree."]
    for name, value in data.items():
        lines.append(f"export const {name} = {json.dumps(value, indent=1)};")
    return "\n".join(lines) + "\n"
