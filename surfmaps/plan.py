"""What a material's method needs: the single source of "leave out what the scene does not need".

``needs(material, light_count)`` returns a Plan naming the textures (and their channels), vertex
attributes, uniforms and shader #defines to bake for that material, and what was left out and
why. The GLSL sources (surfmaps/render/shaders), the glTF and OSG writers and the preview all
read the same Plan, so an attribute or uniform that a method does not use is neither baked nor
declared.

Names (the shader contract):
  attributes  a_position (vec3), a_normal (vec3), a_uv (vec2), a_tangent (vec4, w = ±1)
  textures    u_surface_map: RGB normal, or RGBA normal + height; u_base_color_map (optional)
  defines     LIGHT_COUNT n; SPECULAR_PHONG or SPECULAR_BLINN; USE_NORMAL_MAP; USE_HEIGHT;
              METHOD_<NAME> (e.g. METHOD_POM); MAX_STEPS_BOUND (compile-time loop bound);
              SOFT_SHADOWS; SILHOUETTES; USE_BASE_COLOR_MAP
  uniforms    see UNIFORMS_* below
"""

from __future__ import annotations

from dataclasses import dataclass, field

from surfmaps.errors import UsageError
from surfmaps.materials import (
    MARCHING_METHODS,
    MAX_LIGHTS,
    METHODS,
    NORMAL_MAPPED_METHODS,
    PARALLAX_METHODS,
    Material,
)

#: Compile-time bound of every sampling loop; runtime step counts are clamped to it.
MAX_STEPS_BOUND = 256

UNIFORMS_ALWAYS = ("u_model", "u_view", "u_projection", "u_normal_matrix", "u_camera_position",
                   "u_ambient", "u_diffuse", "u_specular", "u_shininess")
UNIFORMS_LIGHTS = ("u_light_position", "u_light_ambient", "u_light_diffuse", "u_light_specular",
                   "u_light_attenuation")
UNIFORMS_BY_METHOD = {
    "parallax": ("u_scale", "u_bias"),
    "offset_limited": ("u_scale", "u_bias"),
    "iterative": ("u_scale", "u_bias", "u_iterations"),
    "steep": ("u_scale", "u_min_steps", "u_max_steps"),
    "pom": ("u_scale", "u_min_steps", "u_max_steps"),
    "relief": ("u_scale", "u_min_steps", "u_max_steps", "u_refinement_steps"),
}
UNIFORMS_SHADOWS = ("u_shadow_steps",)
UNIFORMS_SILHOUETTES = ("u_uv_bounds",)


@dataclass
class Plan:
    """What to bake for one material.

    textures: texture name -> channel string ("RGB", "RGBA"); attributes: vertex attribute
    names; uniforms: uniform names the shader reads; defines: #define name -> value (None for a
    bare flag); needs_tangents / needs_height / needs_uv_bounds: shortcuts;
    left_out: (what, why) pairs for the bake report.
    """

    material: str
    method: str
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

    def as_dict(self) -> dict:
        return {
            "material": self.material, "method": self.method, "textures": self.textures,
            "attributes": self.attributes, "uniforms": self.uniforms, "defines": self.defines,
            "left_out": [{"what": what, "why": why} for what, why in self.left_out],
        }


def needs(material: Material, light_count: int = 1, *, lighting: str | None = None) -> Plan:
    """The Plan for ``material`` lit by ``light_count`` point lights (1..8).

    lighting: "phong" or "blinn_phong" specular; defaults to the method itself for the two
    lighting-only methods and to Blinn-Phong for the rest.
    """
    method = material.method
    if method not in METHODS:
        raise UsageError(f"{material.name}: unknown method {method!r}")
    if not 1 <= light_count <= MAX_LIGHTS:
        raise UsageError(f"{material.name}: light count must be 1..{MAX_LIGHTS}, not {light_count}")
    lighting = lighting or ("phong" if method == "phong" else "blinn_phong")
    plan = Plan(material=material.name, method=method)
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
    else:
        plan.left_out.append(("tangents and normal/height texture",
                              f"method {method} lights with the mesh normal only"))
    if parallax:
        plan.defines["USE_HEIGHT"] = None
        plan.defines[f"METHOD_{method.upper()}"] = None
        plan.uniforms.extend(UNIFORMS_BY_METHOD[method])
        if method in MARCHING_METHODS:
            plan.defines["MAX_STEPS_BOUND"] = MAX_STEPS_BOUND
    if material.shadows:
        if parallax:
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
    return plan
