"""What a material's method needs: the single source of "leave out what the scene does not need".

``needs(material, light_count)`` returns a Plan naming the textures (and their channels), vertex
attributes, uniforms and shader #defines to bake for that material, and what was left out and
why. The GLSL sources (surfmaps/render/shaders), the glTF and OSG writers and the preview all
read the same Plan, so an attribute or uniform that a method does not use is neither baked nor
declared.

Names (the shader contract):
  attributes  a_position (vec3), a_normal (vec3), a_uv (vec2), a_tangent (vec4, w = ±1)
  textures    u_surface_map: RGB normal, or RGBA normal + height; u_base_color_map (optional);
              u_height_pyramid: the max pyramid of the height (maxmip only; surfmaps.maps.pyramid)
  defines     LIGHT_COUNT n; SPECULAR_PHONG or SPECULAR_BLINN; USE_NORMAL_MAP; USE_HEIGHT;
              METHOD_<NAME> (e.g. METHOD_POM); SURFMAPS_MARCHING (a method of the table that
              marches with a step count); MAX_STEPS_BOUND (compile-time loop bound);
              SOFT_SHADOWS (the thesis' stepped shadow); MAXMIP_SHADOWS (maxmip with
              shadows: light rays traced through the pyramid); SILHOUETTES; USE_BASE_COLOR_MAP; MAXMIP_ITERATIONS (maxmip's
              compile-time loop bound); REFINEMENT_TOLERANCE (relief with
              refinement_tolerance_texels: bisect until the bracket is that narrow in texels)
  uniforms    see UNIFORMS_* below
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from surfmaps.errors import UsageError
from surfmaps.material.parameters import MAX_STEPS_BOUND, PARAMETERS
from surfmaps.material.records import (
    MARCHING_METHODS,
    MAX_LIGHTS,
    MAXMIP_ITERATIONS,
    METHOD_TABLE,
    METHODS,
    NORMAL_MAPPED_METHODS,
    PARALLAX_METHODS,
    PYRAMID_METHODS,
    Material,
    Scene,
)
from surfmaps.material.surface import concrete_bits

#: Target formats of a bake. None = no file format (the preview renderer).
TARGETS = ("gltf", "osgt")
#: Whether a target format stores a per-vertex binormal array next to TANGENT. glTF never does
#: (the bitangent is rebuilt from TANGENT.w, glTF 2.0 spec 3.7.2.1); an OSG asset does only when
#: its shader reads one (osgFX::BumpMapping style, location 7): ours rebuild B = w·cross(N, T).
TARGET_STORES_BINORMAL = {"gltf": False, "osgt": True}

UNIFORMS_ALWAYS = ("u_model", "u_view", "u_projection", "u_normal_matrix", "u_camera_position",
                   "u_ambient", "u_diffuse", "u_specular", "u_shininess")
UNIFORMS_LIGHTS = ("u_light_position", "u_light_ambient", "u_light_diffuse", "u_light_specular",
                   "u_light_attenuation")
#: Each parallax method's own uniforms (surfmaps.material.records.METHOD_TABLE, the method registry).
UNIFORMS_BY_METHOD = {m.name: m.uniforms for m in METHOD_TABLE.values() if m.height}
#: Channels string of the max pyramid texture: level 0 holds each bilinear cell's four corner
#: heights (RGBA), levels >= 1 the maxima of each cell's 2 x 2 children
#: (surfmaps.maps.pyramid.texture_levels).
PYRAMID_CHANNELS = "RGBA"
#: Relief's texel stopping tolerance: only for a relief material that sets one (without it the
#: shader bisects exactly u_refinement_steps times and declares no such uniform).
UNIFORMS_REFINEMENT_TOLERANCE = ("u_refinement_tolerance",)
UNIFORMS_SHADOWS = ("u_shadow_steps",)
#: maxmip's shadows (MAXMIP_SHADOWS): u_shadow_steps directions over a disc light of half-angle
#: u_shadow_radius degrees, each traced through the max pyramid (docs/maxmip.md).
UNIFORMS_MAXMIP_SHADOWS = ("u_shadow_steps", "u_shadow_radius")
UNIFORMS_SILHOUETTES = ("u_uv_bounds",)
#: Uniforms the renderer sets every frame from the camera and the node's transform: a baked
#: asset stores no value for them (OSG maps them to its built-ins, glTF to its node/camera).
UNIFORMS_FRAME = ("u_model", "u_view", "u_projection", "u_normal_matrix", "u_camera_position")
#: GLSL type of every uniform and attribute name above (arrays of LIGHT_COUNT for u_light_*);
#: a material parameter's is its kind in the one table (parameters.PARAMETERS / RANGES: step
#: and iteration counts are ints, the shaders clamp and mix them in float).
GLSL_TYPES = {
    "a_position": "vec3", "a_normal": "vec3", "a_uv": "vec2", "a_tangent": "vec4",
    "a_binormal": "vec3",
    "u_model": "mat4", "u_view": "mat4", "u_projection": "mat4", "u_normal_matrix": "mat3",
    "u_camera_position": "vec3",
    "u_light_position": "vec3[]", "u_light_ambient": "vec3[]", "u_light_diffuse": "vec3[]",
    "u_light_specular": "vec3[]", "u_light_attenuation": "vec3[]",
    "u_surface_map": "sampler2D", "u_base_color_map": "sampler2D",
    "u_height_pyramid": "sampler2D",
    "u_uv_bounds": "vec4",
    # renderer only (USE_EMISSIVE): a glTF model's emissive light in the preview, never baked
    "u_emissive": "vec3", "u_emissive_map": "sampler2D",
    # the material's own parameters have their types in their table
    **{p.uniform: p.glsl for p in PARAMETERS},
}
#: Texture unit of each texture name (OSG Texture2D unit, sampler uniform value).
TEXTURE_UNITS = {"u_surface_map": 0, "u_base_color_map": 1, "u_height_pyramid": 2}


@dataclass
class Plan:
    """What to bake for one material.

    textures: texture name -> channel string ("RGB", "RGBA"); attributes: vertex attribute
    names; uniforms: uniform names the shader reads; defines: #define name -> value (None for a
    bare flag); needs_tangents / needs_height / needs_uv_bounds: shortcuts;
    left_out: (what, why) pairs for the bake report; target: the file format planned for
    (None: the preview).
    """

    material: str
    method: str
    target: str | None = None
    textures: dict[str, str] = field(default_factory=dict)
    attributes: list[str] = field(default_factory=list)
    uniforms: list[str] = field(default_factory=list)
    defines: dict[str, object] = field(default_factory=dict)
    left_out: list[tuple[str, str]] = field(default_factory=list)

    @property
    def needs_tangents(self) -> bool:
        return "a_tangent" in self.attributes

    @property
    def needs_height(self) -> bool:
        return self.textures.get("u_surface_map") == "RGBA"

    @property
    def needs_uv_bounds(self) -> bool:
        return "u_uv_bounds" in self.uniforms

    @property
    def needs_binormals(self) -> bool:
        return "a_binormal" in self.attributes

    @property
    def baked_uniforms(self) -> list[str]:
        """The uniforms whose values a baked asset stores (all but the per-frame ones)."""
        return [u for u in self.uniforms if u not in UNIFORMS_FRAME]

    def as_dict(self) -> dict:
        return {
            "material": self.material, "method": self.method, "target": self.target,
            "textures": self.textures,
            "attributes": self.attributes, "uniforms": self.uniforms, "defines": self.defines,
            "left_out": [{"what": what, "why": why} for what, why in self.left_out],
        }


def needs(material: Material, light_count: int = 1, *, lighting: str | None = None,
          target: str | None = None, binormal: bool = False) -> Plan:
    """The Plan for ``material`` lit by ``light_count`` point lights (1..8).

    lighting: "phong" or "blinn_phong" specular; defaults to the method itself for the two
    lighting-only methods and to Blinn-Phong for the rest.
    target: "gltf", "osgt" or None (the preview). binormal: the shader reads a per-vertex
    binormal (``a_binormal``) instead of rebuilding it; honoured only where the target format
    stores one (TARGET_STORES_BINORMAL) and the method uses tangents.
    """
    if target is not None and target not in TARGETS:
        raise UsageError(f"{material.name}: unknown target {target!r} (one of {', '.join(TARGETS)})")
    method = material.method
    if method == "auto":
        raise UsageError(f"{material.name}: method auto must be resolved to a concrete method "
                         f"before planning (surfmaps.select.budget.resolve_material; the baker "
                         f"does this)")
    if method not in METHODS:
        raise UsageError(f"{material.name}: unknown method {method!r}")
    if not 1 <= light_count <= MAX_LIGHTS:
        raise UsageError(f"{material.name}: light count must be 1..{MAX_LIGHTS}, not {light_count}")
    lighting = lighting or ("phong" if method == "phong" else "blinn_phong")
    plan = Plan(material=material.name, method=method, target=target)
    plan.attributes = ["a_position", "a_normal", "a_uv"]
    plan.uniforms = list(UNIFORMS_ALWAYS) + list(UNIFORMS_LIGHTS)
    plan.defines = {"LIGHT_COUNT": light_count,
                    "SPECULAR_PHONG" if lighting == "phong" else "SPECULAR_BLINN": None}
    parallax = method in PARALLAX_METHODS
    if method in NORMAL_MAPPED_METHODS:
        plan.attributes.append("a_tangent")
        plan.textures["u_surface_map"] = "RGBA" if parallax else "RGB"
        plan.uniforms.append("u_surface_map")
        plan.defines["USE_NORMAL_MAP"] = None
        if not parallax:
            plan.left_out.append(("height channel", f"method {method} does not read heights"))
        if binormal and TARGET_STORES_BINORMAL.get(target, False):
            plan.attributes.append("a_binormal")
            plan.defines["USE_BINORMAL_ATTRIBUTE"] = None
        elif target == "gltf":
            plan.left_out.append(("binormal array", "glTF rebuilds the bitangent from "
                                                    "TANGENT.w"))
        else:
            plan.left_out.append(("binormal array", "the shader rebuilds B = w·cross(N, T)"))
    else:
        plan.left_out.append(("tangents and normal/height texture",
                              f"method {method} lights with the mesh normal only"))
    if parallax:
        plan.defines["USE_HEIGHT"] = None
        plan.defines[METHOD_TABLE[method].define] = None
        plan.uniforms.extend(UNIFORMS_BY_METHOD[method])
        if method in MARCHING_METHODS:
            plan.defines["SURFMAPS_MARCHING"] = None
            plan.defines["MAX_STEPS_BOUND"] = MAX_STEPS_BOUND
        tolerance = getattr(material, "refinement_tolerance_texels", None)
        if method == "relief" and tolerance is not None:
            plan.defines["REFINEMENT_TOLERANCE"] = None
            plan.uniforms.extend(UNIFORMS_REFINEMENT_TOLERANCE)
        elif method == "relief":
            plan.left_out.append(("refinement tolerance", "refinement_tolerance_texels is "
                                  "not set: exactly refinement_steps bisections"))
        elif tolerance is not None:
            plan.left_out.append(("refinement tolerance", f"method {method} has no binary "
                                                          f"search"))
        if method in PYRAMID_METHODS:
            if material.edges == "clamp":
                raise UsageError(f"{material.name}: method {method} needs edges = wrap (its max "
                                 f"pyramid bounds a tiling map)")
            plan.textures["u_height_pyramid"] = PYRAMID_CHANNELS
            plan.defines["MAXMIP_ITERATIONS"] = MAXMIP_ITERATIONS
        else:
            plan.left_out.append(("max pyramid", f"method {method} does not trace it"))
    if material.shadows:
        if method in PYRAMID_METHODS:
            # The light rays are traced through the max pyramid (a disc light of
            # u_shadow_steps directions); the thesis' stepped shadow is not compiled.
            plan.defines["MAXMIP_SHADOWS"] = None
            plan.defines.setdefault("MAX_STEPS_BOUND", MAX_STEPS_BOUND)
            plan.uniforms.extend(u for u in UNIFORMS_MAXMIP_SHADOWS if u not in plan.uniforms)
            plan.left_out.append(("stepped soft shadow", f"method {method} traces its light "
                                                         f"rays through the max pyramid"))
        elif parallax:
            plan.defines["SOFT_SHADOWS"] = None
            plan.defines.setdefault("MAX_STEPS_BOUND", MAX_STEPS_BOUND)
            plan.uniforms.extend(u for u in UNIFORMS_SHADOWS if u not in plan.uniforms)
            if "u_scale" not in plan.uniforms:
                plan.uniforms.append("u_scale")
        else:
            plan.left_out.append(("soft shadows", f"method {method} has no height field"))
    else:
        plan.left_out.append(("shadow uniforms", "shadows are off"))
    if material.silhouettes:
        if parallax:
            plan.defines["SILHOUETTES"] = None
            plan.uniforms.extend(UNIFORMS_SILHOUETTES)
        else:
            plan.left_out.append(("silhouette UV bounds", f"method {method} does not shift UVs"))
    else:
        plan.left_out.append(("silhouette UV bounds", "silhouettes are off"))
    if material.base_color_map:
        plan.textures["u_base_color_map"] = "RGB"
        plan.uniforms.append("u_base_color_map")
        plan.defines["USE_BASE_COLOR_MAP"] = None
    if target == "gltf" and not plan.textures:
        # A glTF viewer reads UVs only through textures (the validator calls an unread
        # TEXCOORD_0 an unused object); shader-carrying formats keep a_uv for the shader.
        plan.attributes.remove("a_uv")
        plan.left_out.append(("texture coordinates", "no texture of the material reads them"))
    return plan


@dataclass(frozen=True)
class TextureSource:
    """Everything that decides a baked texture's texels, so equal sources are written once.

    kind: "surface" (normal from ``height_map`` or ``normal_map``, plus the height in A when
    ``channels`` is "RGBA"), "base_color", or "pyramid" (the max pyramid of ``height_map`` at
    ``bits``, surfmaps.maps.pyramid); the rest as in Material.
    """

    kind: str
    channels: str
    height_map: str | None = None
    normal_map: str | None = None
    base_color_map: str | None = None
    scale: float = 0.0
    filter: str = "central"
    edges: str = "wrap"
    bits: int = 8
    invert: bool = False
    normal_convention: str = "opengl"

    @property
    def stem(self) -> str:
        """A file-name stem that says what the texture is."""
        source = self.height_map or self.normal_map or self.base_color_map or self.kind
        stem = os.path.splitext(os.path.basename(source))[0]
        if stem.endswith("_height"):
            stem = stem[: -len("_height")]
        if self.kind == "pyramid":
            return f"{stem}_maxmip"
        suffix = {"RGBA": "normal_height", "RGB": "normal"}[self.channels] \
            if self.kind == "surface" else "base_color"
        return f"{stem}_{suffix}"


def texture_sources(material: Material, plan: Plan) -> dict[str, TextureSource]:
    """The TextureSource of each texture ``plan`` bakes for ``material`` (by texture name)."""
    sources = {}
    for name, channels in plan.textures.items():
        if name == "u_surface_map":
            from_height = material.normal_map is None
            sources[name] = TextureSource(
                kind="surface", channels=channels,
                height_map=material.height_map if from_height or channels == "RGBA" else None,
                normal_map=None if from_height else material.normal_map,
                # scale and filter decide the texels only when the normal comes from heights
                scale=float(material.scale) if from_height else 0.0,
                filter=material.filter if from_height else "",
                edges=material.edges, bits=concrete_bits(material),
                invert=material.invert if material.height_map else False,
                normal_convention="opengl" if from_height else material.normal_convention)
        elif name == "u_height_pyramid":
            sources[name] = TextureSource(kind="pyramid", channels=channels,
                                          height_map=material.height_map, filter="",
                                          edges=material.edges, bits=concrete_bits(material),
                                          invert=material.invert)
        elif name == "u_base_color_map":
            sources[name] = TextureSource(kind="base_color", channels=channels,
                                          base_color_map=material.base_color_map, filter="",
                                          edges=material.edges, bits=8)
    return sources


@dataclass
class ScenePlan:
    """What a bake of a whole scene writes, for one target format.

    plans: material name -> Plan, for the materials some mesh uses; textures: the distinct
    TextureSources, each written once, in first-use order; material_textures: material name ->
    texture name -> TextureSource; mesh_tangents: per scene mesh, whether it gets tangents;
    left_out: (what, why) pairs covering the whole scene.
    """

    target: str | None
    light_count: int
    plans: dict[str, Plan] = field(default_factory=dict)
    textures: list[TextureSource] = field(default_factory=list)
    material_textures: dict[str, dict[str, TextureSource]] = field(default_factory=dict)
    mesh_tangents: list[bool] = field(default_factory=list)
    left_out: list[tuple[str, str]] = field(default_factory=list)

    def as_dict(self) -> dict:
        return {
            "target": self.target, "light_count": self.light_count,
            "materials": {name: plan.as_dict() for name, plan in self.plans.items()},
            "textures": [{"stem": t.stem, "kind": t.kind, "channels": t.channels,
                          "bits": t.bits} for t in self.textures],
            "mesh_tangents": self.mesh_tangents,
            "left_out": [{"what": what, "why": why} for what, why in self.left_out],
        }


def scene_plan(scene: Scene, target: str | None = None, *, binormal: bool = False) -> ScenePlan:
    """The ScenePlan of ``scene`` for ``target``: one Plan per used material, shared textures
    once, tangents only on meshes whose material reads a normal map, and the report of what was
    left out and why (unused materials, tangents, channels, uniforms, binormals, duplicates)."""
    light_count = len(scene.lights)
    result = ScenePlan(target=target, light_count=light_count)
    used = []
    for mesh in scene.meshes:
        if mesh.material not in scene.materials:
            raise UsageError(f"mesh {mesh.name or mesh.source}: no material {mesh.material!r}")
        if mesh.material not in used:
            used.append(mesh.material)
    for name in scene.materials:
        if name not in used:
            result.left_out.append((f"material {name}", "no mesh uses it"))
    seen: dict[TextureSource, str] = {}
    for name in used:
        material = scene.materials[name]
        plan = needs(material, light_count, target=target, binormal=binormal)
        result.plans[name] = plan
        result.left_out.extend((f"{name}: {what}", why) for what, why in plan.left_out)
        sources = texture_sources(material, plan)
        result.material_textures[name] = sources
        for source in sources.values():
            if source in seen:
                result.left_out.append((f"{name}: second copy of texture {source.stem}",
                                        f"identical to the one baked for {seen[source]}"))
            else:
                seen[source] = name
                result.textures.append(source)
    for index, mesh in enumerate(scene.meshes):
        wants = result.plans[mesh.material].needs_tangents
        result.mesh_tangents.append(wants)
        if not wants:
            result.left_out.append((f"mesh {mesh.name or index}: tangents",
                                    f"material {mesh.material} reads no normal map"))
    return result
