"""OpenSceneGraph native ASCII (.osgt, format version 161) writer, and a reader for checking.

Layout written (field names and order follow OSG 3.6's serializers, src/osgWrappers/serializers/
osg/*.cpp; the .osgt reader matches fields in that order and silently skips the rest of an
object after an unknown or out-of-order field, docs/peers.md)::

    osg::MatrixTransform "scene"   Matrix Y_UP_TO_Z_UP: the y-up scene into OSG's z-up world
      osg::Geode "mesh"          StateSet = the material (shared by UniqueID between meshes)
        StateSet: osg::Program (AttribBinding a_tangent 6 [a_binormal 7], vertex + fragment
                  osg::Shader), Texture2D per texture unit (image by relative file name,
                  WriteHint 0 2 = external; the base colour's InternalFormat GL_SRGB8_ALPHA8),
                  osg::Uniform for every parameter the shader reads
        osg::Geometry            StateSet with the per-mesh uniform u_uv_bounds (silhouettes)
          DrawElementsUInt TRIANGLES, VertexArray, NormalArray, TexCoordArrayList (uv, v up),
          VertexAttribArrayList: tangent (vec4, w = ±1) at location 6, binormal at 7, NULL pads

Mesh translations are applied to the vertex positions, in the scene's (glTF's) y-up
coordinates; the root transform turns them into OpenSceneGraph's z-up convention (osgviewer's
default camera looks along +y with +z up, so a y-up scene seen there without it is viewed from
below). The shader's world space is then z-up, so the light positions are written turned the
same way (``to_osg_world``). The shaders are the preview's
(surfmaps.render.shader_sources, specialised with the material's defines) in the compatibility profile:
the standard arrays arrive as gl_Vertex / gl_Normal / gl_MultiTexCoord0 and the per-frame
matrices come from OSG's built-ins (gl_ModelViewMatrix, gl_ProjectionMatrix and the
osg_ViewMatrix / osg_ViewMatrixInverse uniforms osgUtil::SceneView sets), so the asset stores no
value for them (plan.UNIFORMS_FRAME). Floats are written as float32 values with 9 significant digits (what OSG stores and
writes back with ``-O "precision 9"``; note the space: ``precision=9`` is ignored by 3.6.5).
"""

from __future__ import annotations

import os
import re

import numpy as np

from surfmaps import __version__
from surfmaps.errors import UsageError
from surfmaps.files.atomic import atomic_path
from surfmaps.files.srgb import GL_SRGB8_ALPHA8
from surfmaps.material.parameters import BY_UNIFORM, LIGHT_UNIFORMS
from surfmaps.material.plan import GLSL_TYPES, TEXTURE_UNITS, Plan
from surfmaps.mesh.meshes import binormals
from surfmaps.render import shader_sources

TANGENT_LOCATION = 6
BINORMAL_LOCATION = 7
#: The root MatrixTransform's matrix, as OSG stores it (row vectors: v' = v·M): +90° about x,
#: (x, y, z) → (x, −z, y), so the scene's +y (up) becomes OSG's +z (up) and its +z (toward a
#: glTF viewer's default camera) OSG's −y (toward osgviewer's).
Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, -1.0, 0.0, 0.0],
                         [0.0, 0.0, 0.0, 1.0]])


def to_osg_world(points) -> np.ndarray:
    """Scene (y-up) points (n, 3) in OSG's world under the root transform: (x, −z, y), float64."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return points @ Y_UP_TO_Z_UP[:3, :3]
#: OSG Uniform type enum of each GLSL type we write.
OSG_UNIFORM_TYPES = {"float": "FLOAT", "vec3": "FLOAT_VEC3", "vec4": "FLOAT_VEC4",
                     "vec3[]": "FLOAT_VEC3", "int": "INT", "sampler2D": "SAMPLER_2D"}

# Declarations the OSG variant replaces by OSG's own sources (compatibility profile).
_OSG_REPLACEMENTS = {
    ("in", "a_position"): "#define a_position (gl_Vertex.xyz)",
    ("in", "a_normal"): "#define a_normal gl_Normal",
    ("in", "a_uv"): "#define a_uv (gl_MultiTexCoord0.xy)",
    ("uniform", "u_model"): "#define u_model (osg_ViewMatrixInverse * gl_ModelViewMatrix)",
    ("uniform", "u_view"): "#define u_view osg_ViewMatrix",
    ("uniform", "u_projection"): "#define u_projection gl_ProjectionMatrix",
    ("uniform", "u_normal_matrix"): "#define u_normal_matrix transpose(inverse(mat3(u_model)))",
    ("uniform", "u_camera_position"): "#define u_camera_position (osg_ViewMatrixInverse[3].xyz)",
}
_OSG_PRELUDE = ("#define SURFMAPS_OSG 1\n"
                "uniform mat4 osg_ViewMatrix;\n"
                "uniform mat4 osg_ViewMatrixInverse;\n")


def _fmt(value: float) -> str:
    """A float as OSG stores it (float32) with 9 significant digits: exactly the text OSG
    writes back for that float32 with ``precision 9``, so a round trip compares equal."""
    text = f"{float(np.float32(value)):.9g}"
    return "0" if text == "-0" else text


def osg_shader_sources(plan: Plan) -> tuple[str, str]:
    """(vertex, fragment) GLSL of ``plan`` for OpenSceneGraph: the preview's specialised
    sources with ``#version 330 compatibility`` and the standard attributes and per-frame
    matrices mapped to OSG's built-ins (see the module docstring)."""
    sources = shader_sources.sources_for_plan(plan)
    return _adapt(sources.vertex), _adapt(sources.fragment)


def _adapt(source: str) -> str:
    first, _, rest = source.partition("\n")
    match = re.match(r"#version\s+(\d+)", first)
    if not match:
        raise UsageError("shader source must start with a #version line")
    lines = []
    for line in rest.split("\n"):
        declaration = re.match(r"\s*(in|uniform)\s+\w+\s+(\w+)\s*;", line)
        key = declaration.groups() if declaration else None
        lines.append(_OSG_REPLACEMENTS.get(key, line) if key else line)
    return f"#version {match.group(1)} compatibility\n" + _OSG_PRELUDE + "\n".join(lines)


class _Writer:
    def __init__(self):
        self.lines: list[str] = []
        self.depth = 0
        self.next_id = 1
        self.next_array_id = 1

    def line(self, text: str) -> None:
        self.lines.append("  " * self.depth + text)

    def open(self, text: str) -> None:
        self.line(text + " {")
        self.depth += 1

    def close(self) -> None:
        self.depth -= 1
        self.line("}")

    def unique_id(self) -> int:
        self.line(f"UniqueID {self.next_id} ")
        self.next_id += 1
        return self.next_id - 1

    def text(self) -> str:
        return "\n".join(self.lines) + "\n"


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def uniform_values(name: str, material, scene, mesh=None) -> tuple[str, int, list]:
    """(OSG type, element count, flat values) of a baked uniform: the values of the parameter
    table (surfmaps.material.parameters), flattened."""
    glsl = GLSL_TYPES[name]
    lights = scene.lights
    if name in TEXTURE_UNITS:
        return "SAMPLER_2D", 1, [TEXTURE_UNITS[name]]
    if name == "u_uv_bounds":
        return "FLOAT_VEC4", 1, [float(x) for x in mesh.uv_bounds]
    if name == "u_light_position":  # world space: OSG's z-up world (the root transform's)
        values = to_osg_world([light.position for light in lights]).ravel().tolist()
    elif name in LIGHT_UNIFORMS:
        values = [x for light in lights for x in LIGHT_UNIFORMS[name](light)]
    else:
        value = BY_UNIFORM[name].value(material)
        values = value if isinstance(value, tuple) else [value]
    count = len(lights) if glsl.endswith("[]") else 1
    return OSG_UNIFORM_TYPES[glsl], count, [float(x) for x in values]


def _write_uniform(w: _Writer, name: str, osg_type: str, count: int, values: list) -> None:
    w.open("osg::Uniform")
    w.unique_id()
    w.line(f"Name {_quote(name)} ")
    w.line(f"Type {osg_type} ")
    w.line(f"NumElements {count} ")
    kind = "IntArray" if osg_type in ("INT", "SAMPLER_2D") else "FloatArray"
    w.open(f"Elements TRUE ArrayID {w.next_array_id} {kind} {len(values)}")
    w.next_array_id += 1
    w.line(" ".join(str(int(v)) if kind == "IntArray" else _fmt(v) for v in values) + " ")
    w.close()
    w.close()
    w.line("Value OFF ")


def _write_array(w: _Writer, osg_class: str, data: np.ndarray) -> None:
    w.open(osg_class)
    w.unique_id()
    w.line("Binding BIND_PER_VERTEX ")
    w.open(f"vector {len(data)}")
    for row in data:
        w.line(" ".join(_fmt(x) for x in row) + " ")
    w.close()
    w.close()


def _write_program(w: _Writer, name: str, plan: Plan) -> None:
    vertex, fragment = osg_shader_sources(plan)
    w.open("osg::Program")
    w.unique_id()
    w.line(f"Name {_quote(name)} ")
    bindings = [("a_tangent", TANGENT_LOCATION)] if plan.needs_tangents else []
    if plan.needs_binormals:
        bindings.append(("a_binormal", BINORMAL_LOCATION))
    if bindings:
        w.open(f"AttribBinding {len(bindings)}")
        for attribute, location in bindings:
            # a bare word: OSG reads this key with `is >> string`, which keeps quotes as part
            # of the name (a quoted "a_tangent" binds nothing and the tangent reads (0,0,0,1))
            w.line(f"{attribute} {location} ")
        w.close()
    w.open("Shaders 2")
    for kind, source in (("VERTEX", vertex), ("FRAGMENT", fragment)):
        w.open("osg::Shader")
        w.unique_id()
        w.line(f"Type {kind} ")
        source_lines = source.split("\n")
        if source_lines and source_lines[-1] == "":
            source_lines.pop()
        w.open(f"ShaderSource {len(source_lines)}")
        for text in source_lines:
            w.line(_quote(text))
        w.close()
        w.close()
    w.close()
    w.close()
    w.line("Value OFF ")


def _write_texture(w: _Writer, relative: str, edges: str, shared: dict,
                   srgb_encoded: bool = False) -> None:
    """One Texture2D (or a reference to the one already written for ``relative``). A base
    colour texture (``srgb_encoded``) gets the user-defined internal format GL_SRGB8_ALPHA8,
    so OSG uploads it as sRGB and the GPU decodes it before the shader, as in the preview
    (docs/colour.md). It is written as its number: OSG 3.6's GL enum names have no entry for
    it (the name reads back as ZERO), the number survives .osgt and .osgb round trips."""
    if relative in shared:  # the same texture object: a reference by UniqueID
        w.open("osg::Texture2D")
        w.line(f"UniqueID {shared[relative]} ")
        w.close()
        w.line("Value OFF ")
        return
    wrap = "REPEAT" if edges == "wrap" else "CLAMP_TO_EDGE"
    w.open("osg::Texture2D")
    shared[relative] = w.unique_id()
    w.line(f"Name {_quote(os.path.splitext(os.path.basename(relative))[0])} ")
    w.line(f"WRAP_S {wrap} ")
    w.line(f"WRAP_T {wrap} ")
    w.line(f"WRAP_R {wrap} ")
    w.line("MIN_FILTER LINEAR_MIPMAP_LINEAR ")
    w.line("MAG_FILTER LINEAR ")
    if srgb_encoded:
        w.line("InternalFormatMode USE_USER_DEFINED_FORMAT ")
        w.line(f"InternalFormat {GL_SRGB8_ALPHA8} ")
    w.open("Image TRUE")
    w.line("ClassName osg::Image ")
    w.unique_id()
    w.line(f"FileName {_quote(relative)} ")
    w.line("WriteHint 0 2 ")
    w.close()
    w.close()
    w.line("Value OFF ")


def _write_material_stateset(w: _Writer, name: str, baked, shared_textures: dict) -> None:
    scene, plan = baked.scene, baked.plan.plans[name]
    material = scene.materials[name]
    files = baked.texture_files.get(name, {})
    w.open("osg::StateSet")
    w.unique_id()
    w.line(f"Name {_quote(name)} ")
    w.line("DataVariance STATIC ")
    w.open("AttributeList 1")
    _write_program(w, name, plan)
    w.close()
    units = sorted((TEXTURE_UNITS[t], t) for t in plan.textures)
    if units:
        count = units[-1][0] + 1
        by_unit = dict(units)
        w.open(f"TextureModeList {count}")
        for unit in range(count):
            if unit in by_unit:
                w.open("Data 1")
                w.line("GL_TEXTURE_2D ON ")
                w.close()
            else:
                w.line("Data 0 ")
        w.close()
        w.open(f"TextureAttributeList {count}")
        for unit in range(count):
            if unit in by_unit:
                w.open("Data 1")
                _write_texture(w, files[by_unit[unit]], material.edges, shared_textures,
                               srgb_encoded=by_unit[unit] == "u_base_color_map")
                w.close()
            else:
                w.line("Data 0 ")
        w.close()
    uniforms = [u for u in plan.baked_uniforms if u != "u_uv_bounds"]
    w.open(f"UniformList {len(uniforms)}")
    for uniform in uniforms:
        _write_uniform(w, uniform, *uniform_values(uniform, material, scene))
    w.close()
    w.close()


def _write_geometry(w: _Writer, item, plan: Plan) -> None:
    mesh = item.mesh
    w.open("osg::Geometry")
    w.unique_id()
    w.line(f"Name {_quote(item.name)} ")
    w.line("DataVariance STATIC ")
    if plan.needs_uv_bounds and item.uv_bounds is not None:
        w.open("StateSet TRUE")
        w.open("osg::StateSet")
        w.unique_id()
        w.line("DataVariance STATIC ")
        w.open("UniformList 1")
        _write_uniform(w, "u_uv_bounds", "FLOAT_VEC4", 1, [float(x) for x in item.uv_bounds])
        w.close()
        w.close()
        w.close()
    faces = np.asarray(mesh.faces, np.int64).reshape(-1, 3)
    w.open("PrimitiveSetList 1")
    w.open("osg::DrawElementsUInt")
    w.unique_id()
    w.line("Mode TRIANGLES ")
    w.open(f"vector {faces.size}")
    for triangle in faces:
        w.line(" ".join(str(int(i)) for i in triangle) + " ")
    w.close()
    w.close()
    w.close()
    positions = np.asarray(mesh.positions, np.float64) + np.asarray(item.translation, np.float64)
    normals = np.asarray(mesh.normals, np.float64)
    normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    w.open("VertexArray TRUE")
    _write_array(w, "osg::Vec3Array", positions)
    w.close()
    w.open("NormalArray TRUE")
    _write_array(w, "osg::Vec3Array", normals)
    w.close()
    w.open("TexCoordArrayList 1")
    _write_array(w, "osg::Vec2Array", np.asarray(mesh.uvs, np.float64))
    w.close()
    if plan.needs_tangents:
        tangents = np.asarray(mesh.tangents, np.float64).copy()
        tangents[:, :3] /= np.linalg.norm(tangents[:, :3], axis=1, keepdims=True)
        tangents[:, 3] = np.where(tangents[:, 3] < 0, -1.0, 1.0)
        arrays = {TANGENT_LOCATION: ("osg::Vec4Array", tangents)}
        if plan.needs_binormals:
            binormal = binormals(normals, tangents, dtype=np.float64)
            arrays[BINORMAL_LOCATION] = ("osg::Vec3Array", binormal)
        count = max(arrays) + 1
        w.open(f"VertexAttribArrayList {count}")
        for location in range(count):
            if location in arrays:
                _write_array(w, *arrays[location])
            else:
                w.line("NULL ")
        w.close()
    w.close()


def render(baked) -> str:
    """The .osgt text of a BakedScene (surfmaps.bake.scene)."""
    w = _Writer()
    w.lines += ["#Ascii Scene ", "#Version 161 ", f"#Generator surfmaps {__version__} ", ""]
    scene = baked.scene
    w.open("osg::MatrixTransform")
    w.unique_id()
    w.line(f"Name {_quote(os.path.splitext(os.path.basename(scene.path or 'scene'))[0])} ")
    w.open(f"Children {len(baked.meshes)}")
    stateset_ids: dict[str, int] = {}
    shared_textures: dict[str, int] = {}
    for item in baked.meshes:
        w.open("osg::Geode")
        w.unique_id()
        w.line(f"Name {_quote(item.name)} ")
        w.open("StateSet TRUE")
        if item.material in stateset_ids:
            w.open("osg::StateSet")
            w.line(f"UniqueID {stateset_ids[item.material]} ")
            w.close()
        else:
            stateset_ids[item.material] = w.next_id
            _write_material_stateset(w, item.material, baked, shared_textures)
        w.close()
        w.open("Drawables 1")
        _write_geometry(w, item, baked.plan.plans[item.material])
        w.close()
        w.close()
    w.close()
    w.open("Matrix")  # after Children: the order of OSG's MatrixTransform serializer
    for row in Y_UP_TO_Z_UP:
        w.line(" ".join(_fmt(x) for x in row) + " ")
    w.close()
    w.close()
    return w.text()


def write(baked, path: str) -> list[str]:
    """Write ``baked`` as an .osgt file; texture files are referenced relative to its folder."""
    path = os.fspath(path)
    with atomic_path(path) as temp:
        with open(temp, "w", encoding="utf-8") as handle:
            handle.write(render(baked))
    return [path]


# ------------------------------------------------------------------------------------------
# Reading back (what OSG wrote after a round trip, or what we wrote), for field-by-field checks.

_TOKEN = re.compile(r'"((?:[^"\\]|\\.)*)"|(\{)|(\})|(\n)|([^\s{}"]+)')


class _Quoted(str):
    """A token that was a quoted string in the file (compares equal to its text; ``raw`` keeps
    the quotes, so a summary can tell ``"a_tangent"`` from ``a_tangent``)."""

    @property
    def raw(self) -> str:
        return '"' + self + '"'


def _raw(token: str) -> str:
    return token.raw if isinstance(token, _Quoted) else str(token)


def parse(text: str) -> list:
    """The .osgt text as nested statements: each is (tokens, children) where tokens are the
    words of one line (quoted strings unquoted, as _Quoted) and children the statements inside
    its braces (None when the line opens no block). Header lines (#...) are skipped."""
    stack, current, tokens = [], [], []

    def flush(children=None):
        nonlocal tokens
        if tokens or children is not None:
            current.append((tokens, children))
        tokens = []

    for match in _TOKEN.finditer(text):
        string, opening, closing, newline, word = match.groups()
        if string is not None:
            tokens.append(_Quoted(re.sub(r"\\(.)", r"\1", string)))
        elif opening:
            block: list = []
            current.append((tokens, block))
            tokens = []
            stack.append(current)
            current = block
        elif closing:
            flush()
            current = stack.pop()
        elif newline:
            flush()
        elif word.startswith("#") and not tokens:
            # a header line: skip to the end of the line
            tokens = ["#"]
        else:
            tokens.append(word)
    flush()
    return [s for s in current if s[0][:1] != ["#"]]


def _field(block: list, name: str):
    for tokens, children in block:
        if tokens and tokens[0] == name:
            return tokens, children
    return None, None


def _objects(block: list, ids: dict) -> list:
    """The osg:: objects directly in ``block``, references by UniqueID resolved."""
    found = []
    for tokens, children in block:
        if tokens and tokens[0].startswith("osg::") and children is not None:
            id_tokens, _ = _field(children, "UniqueID")
            uid = id_tokens[1] if id_tokens else None
            if uid is not None and len(children) == 1 and uid in ids:
                found.append((tokens[0], ids[uid]))
                continue
            if uid is not None:
                ids[uid] = children
            found.append((tokens[0], children))
        elif tokens == ["NULL"]:
            found.append(("NULL", None))
    return found


def _value_list(children: list) -> list[str]:
    return [t for tokens, _ in children for t in tokens]


def root_matrix(text: str) -> np.ndarray:
    """The (4, 4) float64 Matrix of the file's root MatrixTransform, as OSG stores it (row
    vectors), or the identity for a root Group. ValueError when the matrix is malformed."""
    for kind, block in _objects(parse(text), {}):
        if kind != "osg::MatrixTransform":
            continue
        _, rows = _field(block, "Matrix")
        if rows is None:
            return np.eye(4)
        matrix = np.array([[float(x) for x in tokens] for tokens, _ in rows], dtype=np.float64)
        if matrix.shape != (4, 4) or not np.all(np.isfinite(matrix)):
            raise ValueError(f"root Matrix is not 4x4 finite numbers ({matrix.shape})")
        return matrix
    return np.eye(4)


def summary(text: str) -> dict:
    """Every field the writer sets, read from .osgt text: per Geode (by name) the material's
    program (attribute bindings, shader sources by type), uniforms (type, count, values),
    textures (unit -> file name, wrap, filters, internal format), and the geometry's arrays
    and indices.
    Floats as written (strings), so comparisons see any change of digits."""
    ids: dict = {}
    root = parse(text)
    result = {}
    groups = _objects(root, ids)
    for _, group in groups:
        _, children = _field(group, "Children")
        for _, geode in _objects(children or [], ids):
            name_tokens, _ = _field(geode, "Name")
            entry = {"uniforms": {}, "textures": {}, "program": None, "arrays": {}}
            _, stateset_block = _field(geode, "StateSet")
            for _, stateset in _objects(stateset_block or [], ids):
                _read_stateset(stateset, ids, entry)
            _, drawables = _field(geode, "Drawables")
            for _, geometry in _objects(drawables or [], ids):
                _read_geometry(geometry, ids, entry)
            result[name_tokens[1] if name_tokens else str(len(result))] = entry
    return result


def _read_stateset(stateset, ids, entry) -> None:
    _, attributes = _field(stateset, "AttributeList")
    for kind, attribute in _objects(attributes or [], ids):
        if kind == "osg::Program":
            _, binding = _field(attribute, "AttribBinding")
            _, shader_block = _field(attribute, "Shaders")
            shaders = {}
            for _, shader in _objects(shader_block or [], ids):
                type_tokens, _ = _field(shader, "Type")
                _, source = _field(shader, "ShaderSource")
                shaders[type_tokens[1] if type_tokens else "?"] = [
                    tokens[0] if tokens else "" for tokens, _ in (source or [])]
            entry["program"] = {
                # raw tokens: a quoted attribute name is a different (wrong) name to OSG
                "bindings": {_raw(tokens[0]): tokens[1] for tokens, _ in (binding or [])},
                "shaders": shaders}
    _, texture_list = _field(stateset, "TextureAttributeList")
    for unit, (tokens, data) in enumerate(texture_list or []):
        for _, texture in _objects(data or [], ids):
            _, image = _field(texture, "Image")
            file_tokens, _ = _field(image or [], "FileName")
            entry["textures"][unit] = {
                "file": file_tokens[1] if file_tokens else None,
                **{key: (_field(texture, key)[0] or [None, None])[1]
                   for key in ("WRAP_S", "WRAP_T", "MIN_FILTER", "MAG_FILTER",
                               "InternalFormatMode", "InternalFormat")}}
    _, uniform_list = _field(stateset, "UniformList")
    for _, uniform in _objects(uniform_list or [], ids):
        name = _field(uniform, "Name")[0]
        type_tokens = _field(uniform, "Type")[0]
        count = _field(uniform, "NumElements")[0]
        elements_tokens, elements = _field(uniform, "Elements")
        entry["uniforms"][name[1] if name else "?"] = {
            "type": type_tokens[1] if type_tokens else None,
            "count": count[1] if count else None,
            "array": elements_tokens[4] if elements_tokens and len(elements_tokens) > 4 else None,
            "values": _value_list(elements or [])}


def _read_geometry(geometry, ids, entry) -> None:
    _, stateset_block = _field(geometry, "StateSet")
    for _, stateset in _objects(stateset_block or [], ids):
        _read_stateset(stateset, ids, entry)
    _, primitives = _field(geometry, "PrimitiveSetList")
    entry["primitives"] = []
    for kind, primitive in _objects(primitives or [], ids):
        mode = _field(primitive, "Mode")[0]
        _, vector = _field(primitive, "vector")
        entry["primitives"].append({"kind": kind, "mode": mode[1] if mode else None,
                                    "indices": _value_list(vector or [])})

    def array(block):
        objects = _objects(block or [], ids)
        out = []
        for kind, data in objects:
            if data is None:
                out.append(None)
                continue
            binding = _field(data, "Binding")[0]
            _, vector = _field(data, "vector")
            out.append({"kind": kind, "binding": binding[1] if binding else None,
                        "values": _value_list(vector or [])})
        return out

    for key in ("VertexArray", "NormalArray", "TexCoordArrayList", "VertexAttribArrayList"):
        _, block = _field(geometry, key)
        if block is not None:
            entry["arrays"][key] = array(block)
