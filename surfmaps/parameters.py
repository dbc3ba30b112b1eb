"""The one material → shader-parameter table: each uniform a material's values feed, the
Material field it comes from, its GLSL type, and its key in the glTF ``SURFMAPS_parallax``
extension (docs/gltf-extension.md).

Every reader and writer of material parameters goes through this table: the preview renderer's
uniform values (``uniform_values``, ``light_uniform_values``), the OSG writer's osg::Uniform
elements (the same values, flattened), the glTF writer's extension fields (``gltf_fields``)
and the glTF reader's read-back (``read_gltf_fields``). A new parameter is one row here (and
its uniform in surfmaps.plan's lists of what each method reads).

It sits just above surfmaps.materials, below the input readers, so the baked-asset reader can
use it; surfmaps.plan re-exports it with the rest of the shader contract.
"""

from __future__ import annotations

from dataclasses import dataclass

from surfmaps.materials import Material

#: Name of the glTF material/primitive extension that carries the parallax data.
EXTENSION = "SURFMAPS_parallax"


@dataclass(frozen=True)
class Parameter:
    """One material parameter a shader reads.

    uniform: GLSL uniform name; field: Material attribute holding the value (``effective_bias``
    for the bias: None in a material means −scale/2); glsl: GLSL type ("float", "int",
    "vec3"); gltf: key in the SURFMAPS_parallax object ("shadows.steps" = key of a nested
    object), None when the extension does not carry it; stored: the Material field a read-back
    sets (the field itself unless given)."""

    uniform: str
    field: str
    glsl: str
    gltf: str | None = None
    stored: str | None = None

    @property
    def target(self) -> str:
        return self.stored or self.field

    def value(self, material: Material):
        """The value as the renderer sets it: tuple for vec3, int or float for scalars."""
        raw = getattr(material, self.field)
        if self.glsl == "vec3":
            return tuple(raw)
        return int(raw) if self.glsl == "int" else float(raw)


#: Every material parameter, in the order the glTF extension lists its fields.
PARAMETERS = (
    Parameter("u_ambient", "ambient", "vec3"),
    Parameter("u_diffuse", "diffuse", "vec3"),
    Parameter("u_specular", "specular", "vec3"),
    Parameter("u_shininess", "shininess", "float"),
    Parameter("u_scale", "scale", "float", gltf="scale"),
    Parameter("u_bias", "effective_bias", "float", gltf="bias", stored="bias"),
    Parameter("u_iterations", "iterations", "int", gltf="iterations"),
    Parameter("u_min_steps", "min_steps", "int", gltf="minSteps"),
    Parameter("u_max_steps", "max_steps", "int", gltf="maxSteps"),
    Parameter("u_refinement_steps", "refinement_steps", "int", gltf="refinementSteps"),
    Parameter("u_refinement_tolerance", "refinement_tolerance_texels", "float",
              gltf="refinementToleranceTexels"),
    Parameter("u_shadow_steps", "shadow_steps", "int", gltf="shadows.steps"),
    Parameter("u_shadow_radius", "shadow_radius_deg", "float", gltf="shadows.radiusDeg"),
)
BY_UNIFORM = {p.uniform: p for p in PARAMETERS}

#: Light uniforms (arrays of LIGHT_COUNT vec3): uniform -> the light's three values.
LIGHT_UNIFORMS = {
    "u_light_position": lambda light: light.position,
    "u_light_ambient": lambda light: light.ambient,
    "u_light_diffuse": lambda light: light.diffuse,
    "u_light_specular": lambda light: light.specular,
    "u_light_attenuation": lambda light: (light.constant_attenuation, light.linear_attenuation,
                                          light.quadratic_attenuation),
}


def uniform_values(material: Material) -> dict:
    """uniform -> value of every material parameter (``Parameter.value``); the refinement
    tolerance only when the material sets one (None = exactly refinement_steps bisections)."""
    return {p.uniform: p.value(material) for p in PARAMETERS
            if getattr(material, p.field) is not None}


def light_uniform_values(lights) -> dict:
    """uniform -> [(x, y, z) per light] of every light uniform."""
    return {name: [tuple(get(light)) for light in lights] for name, get in LIGHT_UNIFORMS.items()}


def gltf_fields(material: Material, uniforms) -> dict:
    """The SURFMAPS_parallax fields of ``material`` for a program reading ``uniforms``: each
    parameter with a glTF key whose uniform the program reads, in table order; "a.b" keys
    nest (``{"shadows": {"steps": 8}}``)."""
    fields = {}
    for p in PARAMETERS:
        if p.gltf is None or p.uniform not in uniforms:
            continue
        head, _, tail = p.gltf.partition(".")
        if tail:
            fields.setdefault(head, {})[tail] = p.value(material)
        else:
            fields[head] = p.value(material)
    return fields


def read_gltf_fields(fields: dict, material: Material) -> Material:
    """Set ``material``'s parameters from a SURFMAPS_parallax object (what ``gltf_fields``
    wrote; absent keys keep the material's defaults); a ``shadows`` object turns shadows on.
    Returns ``material``."""
    for p in PARAMETERS:
        if p.gltf is None:
            continue
        head, _, tail = p.gltf.partition(".")
        holder = fields.get(head) if tail else fields
        key = tail or head
        if isinstance(holder, dict) and key in holder:
            setattr(material, p.target, int(holder[key]) if p.glsl == "int"
                    else float(holder[key]))
    if "shadows" in fields:
        material.shadows = True
    return material
