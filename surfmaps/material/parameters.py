"""The one material → shader-parameter table: each uniform a material's values feed, the
Material field it comes from, its GLSL type, and its key in the glTF ``SURFMAPS_parallax``
extension (docs/gltf-extension.md).

Every reader and writer of material parameters goes through this table: the preview renderer's
uniform values (``uniform_values``, ``light_uniform_values``), the OSG writer's osg::Uniform
elements (the same values, flattened), the glTF writer's extension fields (``gltf_fields``)
and the glTF reader's read-back (``read_gltf_fields``). A new parameter is one row here (and
its uniform in surfmaps.material.plan's lists of what each method reads).

It sits just above surfmaps.material.records, below the input readers, so the baked-asset reader can
use it; surfmaps.material.plan re-exports it with the rest of the shader contract.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from surfmaps.errors import InputError
from surfmaps.material.records import MAX_STEPS_BOUND, Material

#: Name of the glTF material/primitive extension that carries the parallax data.
EXTENSION = "SURFMAPS_parallax"


@dataclass(frozen=True)
class Parameter:
    """One material parameter a shader reads.

    uniform: GLSL uniform name; field: Material attribute holding the value (``effective_bias``
    for the bias: None in a material means −scale/2); glsl: GLSL type ("float", "int",
    "vec3"); gltf: key in the SURFMAPS_parallax object ("shadows.steps" = key of a nested
    object), None when the extension does not carry it; stored: the Material field a read-back
    sets (the field itself unless given); low/high: the documented range of the value
    (docs/gltf-extension.md; the same bounds the material loader enforces), open at that end
    when ``low_open``/``high_open``; None = unbounded (every value must still be finite)."""

    uniform: str
    field: str
    glsl: str
    gltf: str | None = None
    stored: str | None = None
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def range_text(self) -> str:
        """The range as the docs write it, e.g. ``an integer in 1..256``, ``a number > 0``."""
        kind = "an integer" if self.glsl == "int" else "a number"
        if self.glsl == "int" and self.low is not None and self.high is not None:
            return f"{kind} in {int(self.low)}..{int(self.high)}"
        if self.low is not None and self.high is not None:
            return (f"{kind} in {'(' if self.low_open else '['}{self.low:g}, {self.high:g}"
                    f"{')' if self.high_open else ']'}")
        if self.low is not None:
            return f"{kind} {'>' if self.low_open else '≥'} {self.low:g}"
        return f"a finite {kind[2:] if kind.startswith('a ') else kind[3:]}"

    def check(self, value) -> int | float:
        """``value`` as the parameter's type when it is of that type and in range; else
        ValueError with the expected range (``range_text``)."""
        is_number = isinstance(value, (int, float)) and not isinstance(value, bool)
        if self.glsl == "int":
            is_number = is_number and float(value).is_integer()
        if not is_number or not math.isfinite(value):
            raise ValueError(f"must be {self.range_text()}, not {_shown(value)}")
        value = int(value) if self.glsl == "int" else float(value)
        low_fails = self.low is not None and (value <= self.low if self.low_open
                                              else value < self.low)
        high_fails = self.high is not None and (value >= self.high if self.high_open
                                                else value > self.high)
        if low_fails or high_fails:
            raise ValueError(f"must be {self.range_text()}, not {_shown(value)}")
        return value

    @property
    def target(self) -> str:
        return self.stored or self.field

    def value(self, material: Material):
        """The value as the renderer sets it: tuple for vec3, int or float for scalars."""
        raw = getattr(material, self.field)
        if self.glsl == "vec3":
            return tuple(raw)
        return int(raw) if self.glsl == "int" else float(raw)


#: Most binary-search steps of relief (the material loader's bound, docs/materials.md).
MAX_REFINEMENT_STEPS = 32

#: Every material parameter, in the order the glTF extension lists its fields.
PARAMETERS = (
    Parameter("u_ambient", "ambient", "vec3"),
    Parameter("u_diffuse", "diffuse", "vec3"),
    Parameter("u_specular", "specular", "vec3"),
    Parameter("u_shininess", "shininess", "float"),
    Parameter("u_scale", "scale", "float", gltf="scale", low=0.0),
    Parameter("u_bias", "effective_bias", "float", gltf="bias", stored="bias"),
    Parameter("u_iterations", "iterations", "int", gltf="iterations", low=1,
              high=MAX_STEPS_BOUND),
    Parameter("u_min_steps", "min_steps", "int", gltf="minSteps", low=1, high=MAX_STEPS_BOUND),
    Parameter("u_max_steps", "max_steps", "int", gltf="maxSteps", low=1, high=MAX_STEPS_BOUND),
    Parameter("u_refinement_steps", "refinement_steps", "int", gltf="refinementSteps", low=0,
              high=MAX_REFINEMENT_STEPS),
    Parameter("u_refinement_tolerance", "refinement_tolerance_texels", "float",
              gltf="refinementToleranceTexels", low=0.0, low_open=True),
    Parameter("u_shadow_steps", "shadow_steps", "int", gltf="shadows.steps", low=1,
              high=MAX_STEPS_BOUND),
    Parameter("u_shadow_radius", "shadow_radius_deg", "float", gltf="shadows.radiusDeg",
              low=0.0, high=90.0, low_open=True, high_open=True),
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
    nest (``{"shadows": {"steps": 8}}``). A value outside its documented range (a material
    built in code) raises InputError naming the material: a reader would refuse the asset."""
    fields = {}
    for p in PARAMETERS:
        if p.gltf is None or p.uniform not in uniforms:
            continue
        try:
            value = p.check(p.value(material))
        except ValueError as error:
            raise InputError(f"material {material.name!r}: {p.field}: {error}") from None
        head, _, tail = p.gltf.partition(".")
        if tail:
            fields.setdefault(head, {})[tail] = value
        else:
            fields[head] = value
    return fields


def _shown(value) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:40] + "…"


def read_gltf_fields(fields: dict, material: Material, *, path=None,
                     where: str = EXTENSION) -> Material:
    """Set ``material``'s parameters from a SURFMAPS_parallax object (what ``gltf_fields``
    wrote; absent keys keep the material's defaults); a ``shadows`` object turns shadows on.
    Every value is checked against its documented range (``Parameter.check``;
    docs/gltf-extension.md), as is minSteps ≤ maxSteps and ``silhouettes`` being a boolean:
    InputError ``path: where.key: must be …`` (one line) otherwise. Returns ``material``."""
    if not isinstance(fields, dict):
        raise InputError(f"{where}: must be an object", path=path)
    if "shadows" in fields and not isinstance(fields["shadows"], dict):
        raise InputError(f"{where}.shadows: must be an object", path=path)
    for p in PARAMETERS:
        if p.gltf is None:
            continue
        head, _, tail = p.gltf.partition(".")
        holder = fields.get(head) if tail else fields
        key = tail or head
        if isinstance(holder, dict) and key in holder:
            try:
                setattr(material, p.target, p.check(holder[key]))
            except ValueError as error:
                raise InputError(f"{where}.{p.gltf}: {error}", path=path) from None
    if ("minSteps" in fields or "maxSteps" in fields) and material.min_steps > material.max_steps:
        raise InputError(f"{where}.minSteps: must be ≤ maxSteps ({material.min_steps} > "
                         f"{material.max_steps})", path=path)
    if not isinstance(fields.get("silhouettes", False), bool):
        raise InputError(f"{where}.silhouettes: must be true or false", path=path)
    if "shadows" in fields:
        material.shadows = True
    return material


#: Channel of the surface texture that holds the height (packed RGBA: A).
HEIGHT_CHANNEL = 3


def parallax_extension(material: Material, plan, height_texture: int) -> dict:
    """The material's SURFMAPS_parallax object (docs/gltf-extension.md): method, height
    texture, and the parameters its program reads (the table above); plan: its surfmaps.material.plan.Plan."""
    ext = {"method": material.method,
           "heightTexture": {"index": height_texture, "texCoord": 0, "channel": HEIGHT_CHANNEL},
           **gltf_fields(material, plan.uniforms)}
    if plan.needs_uv_bounds:
        ext["silhouettes"] = True
    return ext


def gltf_uv_bounds(bounds) -> list[float]:
    """Library (umin, umax, vmin, vmax), v up -> glTF's v down: (umin, umax, 1-vmax, 1-vmin)."""
    umin, umax, vmin, vmax = (float(x) for x in bounds)
    return [umin, umax, 1.0 - vmax, 1.0 - vmin]
