"""The one table of material and scene values and the one material → shader-parameter table.

``RANGES``: the type and range of every numeric key of a material or scene file (TOML key, or
``lights.KEY`` / ``camera.KEY`` / ``meshes.KEY`` for a scene's), the one place a range is
written. The TOML loader (surfmaps.material.records), the glTF writer (``gltf_fields``) and
the glTF and OSG readers (``read_gltf_fields``) all check values with it, and every range is
bounded, so that no value can make the work unbounded (``budget_elevation_deg`` 1e-300 made
``method = "auto"`` trace rays of 10^300 texels).

``PARAMETERS``: each uniform a material's values feed, the Material field it comes from and its
key in the glTF ``SURFMAPS_parallax`` extension (docs/gltf-extension.md); its GLSL type is its
field's kind in ``RANGES``. Every reader and writer of material parameters goes through it: the
preview renderer's uniform values (``uniform_values``, ``light_uniform_values``), the OSG
writer's osg::Uniform elements (the same values, flattened), the glTF writer's extension
fields (``gltf_fields``) and the glTF reader's read-back (``read_gltf_fields``). A new parameter
is one row in each table (and its uniform in surfmaps.material.plan's lists of what each method
reads).

It sits below surfmaps.material.records (whose loader reads ``RANGES``), so it imports nothing
of the records: a material is read by attribute name.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from surfmaps.errors import InputError

#: Name of the glTF material/primitive extension that carries the parallax data.
EXTENSION = "SURFMAPS_parallax"

#: Upper bound of every step or iteration count (the shaders' compile-time loop bound).
MAX_STEPS_BOUND = 256
#: Most binary-search steps of relief (docs/materials.md).
MAX_REFINEMENT_STEPS = 32
#: Deepest relief, in UV units (10 texture widths): deeper than any surface a parallax method
#: can show, and it bounds the texels a view ray crosses, Λ = scale · N · cot(elevation).
MAX_SCALE = 10.0
#: Lowest elevation an error budget can be stated at (degrees): the study's lowest view
#: (surfmaps.select.measure.ELEVATIONS_DEG). Λ grows as cot(elevation): at 1e-300° it is
#: 10^302 texels and the measurement never ends.
MIN_BUDGET_ELEVATION_DEG = 1.0
#: Bound of world coordinates and of every other magnitude without a natural limit (light
#: and camera positions, translations, depths): far beyond any scene, well inside float32.
COORDINATE_BOUND = 1e6


@dataclass(frozen=True)
class Range:
    """The type and range of one value: kind "int", "float" or "vec3" (three floats, each in
    the range); low/high: the bounds, open at that end when ``low_open``/``high_open``."""

    kind: str
    low: float
    high: float
    low_open: bool = False
    high_open: bool = False

    def text(self) -> str:
        """The range as the docs write it: ``an integer in 1..256``, ``a number in (0, 90)``,
        ``3 numbers in [0, 1]``."""
        if self.kind == "int":
            return f"an integer in {int(self.low)}..{int(self.high)}"
        interval = (f"{'(' if self.low_open else '['}{_bound(self.low)}, {_bound(self.high)}"
                    f"{')' if self.high_open else ']'}")
        return f"3 numbers in {interval}" if self.kind == "vec3" else f"a number in {interval}"

    def contains(self, value: float) -> bool:
        """Whether the finite number ``value`` lies in the range."""
        low_fails = value <= self.low if self.low_open else value < self.low
        high_fails = value >= self.high if self.high_open else value > self.high
        return not (low_fails or high_fails)

    def check(self, value):
        """``value`` as the range's type (int, float, or a tuple of 3 floats) when it is of
        that type, finite and in range; else ValueError ``must be <text>, not <value>``."""
        items = value if self.kind == "vec3" else [value]
        if self.kind == "vec3" and not (isinstance(value, (list, tuple)) and len(value) == 3):
            items = None
        numbers = [_finite(item) for item in items or [None]]
        if any(n is None or not self.contains(n) or (self.kind == "int" and not n.is_integer())
               for n in numbers):
            raise ValueError(f"must be {self.text()}, not {_shown(value)}")
        if self.kind == "int":
            return int(numbers[0])
        return tuple(numbers) if self.kind == "vec3" else numbers[0]


def _bound(x: float) -> str:
    """A bound as the docs write it: 10, 0.5, 1e6, -1e6."""
    return f"{x:g}".replace("e+0", "e").replace("e+", "e").replace("e-0", "e-")


def _finite(value) -> float | None:
    """``value`` as a finite float, or None for a boolean, a non-number, NaN, ±inf or an
    integer too large for a float."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    try:
        number = float(value)
    except OverflowError:
        return None
    return number if math.isfinite(number) else None


def _steps(low: int = 1) -> Range:
    return Range("int", low, MAX_STEPS_BOUND)


_COLOUR = Range("vec3", 0.0, 1.0)
_LIGHT_COLOUR = Range("vec3", 0.0, 1000.0)
_POINT = Range("vec3", -COORDINATE_BOUND, COORDINATE_BOUND)
_ATTENUATION = Range("float", 0.0, COORDINATE_BOUND)

#: Every numeric key of a material or scene file -> its type and range (docs/materials.md).
RANGES = {
    "scale": Range("float", 0.0, MAX_SCALE),
    "depth": Range("float", 0.0, COORDINATE_BOUND),
    "texture_size": Range("float", 0.0, COORDINATE_BOUND, low_open=True),
    "bias": Range("float", -MAX_SCALE, MAX_SCALE),
    "iterations": _steps(),
    "min_steps": _steps(),
    "max_steps": _steps(),
    "refinement_steps": Range("int", 0, MAX_REFINEMENT_STEPS),
    # each bisection halves the bracket: the count stays ≤ refinement_steps at any tolerance
    "refinement_tolerance_texels": Range("float", 0.0, 1e4, low_open=True),
    "shadow_steps": _steps(),
    "shadow_radius_deg": Range("float", 0.0, 90.0, low_open=True, high_open=True),
    "bits_tolerance_deg": Range("float", 0.0, 90.0, low_open=True),
    "shininess": Range("float", 0.0, 10000.0, low_open=True),
    "ambient": _COLOUR,
    "diffuse": _COLOUR,
    "specular": _COLOUR,
    "error_budget": Range("float", 0.0, 1e4, low_open=True),
    "budget_elevation_deg": Range("float", MIN_BUDGET_ELEVATION_DEG, 90.0),
    "lights.position": _POINT,
    "lights.ambient": _LIGHT_COLOUR,
    "lights.diffuse": _LIGHT_COLOUR,
    "lights.specular": _LIGHT_COLOUR,
    "lights.constant_attenuation": _ATTENUATION,
    "lights.linear_attenuation": _ATTENUATION,
    "lights.quadratic_attenuation": _ATTENUATION,
    "camera.position": _POINT,
    "camera.target": _POINT,
    "camera.up": _POINT,
    "camera.fov_deg": Range("float", 0.0, 179.0, low_open=True),
    "meshes.translation": _POINT,
    # each component: of a quaternion [x, y, z, w], Euler degrees [x, y, z], or a scale
    "meshes.rotation": Range("float", -COORDINATE_BOUND, COORDINATE_BOUND),
    "meshes.scale": Range("float", -COORDINATE_BOUND, COORDINATE_BOUND),
}


@dataclass(frozen=True)
class Parameter:
    """One material parameter a shader reads.

    uniform: GLSL uniform name; field: Material attribute holding the value (``effective_bias``
    for the bias: None in a material means −scale/2); gltf: key in the SURFMAPS_parallax
    object ("shadows.steps" = key of a nested object), None when the extension does not carry
    it; stored: the Material field a read-back sets and the key of its range in ``RANGES``
    (the field itself unless given)."""

    uniform: str
    field: str
    gltf: str | None = None
    stored: str | None = None

    @property
    def target(self) -> str:
        return self.stored or self.field

    @property
    def range(self) -> Range:
        """The value's type and range (``RANGES``)."""
        return RANGES[self.target]

    @property
    def glsl(self) -> str:
        """The uniform's GLSL type: "int", "float" or "vec3" (its range's kind)."""
        return self.range.kind

    def check(self, value) -> int | float:
        """``value`` as the parameter's type when it is of that type and in range; else
        ValueError with the expected range (``Range.check``)."""
        return self.range.check(value)

    def value(self, material):
        """The value as the renderer sets it: tuple for vec3, int or float for scalars."""
        raw = getattr(material, self.field)
        if self.glsl == "vec3":
            return tuple(raw)
        return int(raw) if self.glsl == "int" else float(raw)


#: Every material parameter, in the order the glTF extension lists its fields.
PARAMETERS = (
    Parameter("u_ambient", "ambient"),
    Parameter("u_diffuse", "diffuse"),
    Parameter("u_specular", "specular"),
    Parameter("u_shininess", "shininess"),
    Parameter("u_scale", "scale", gltf="scale"),
    Parameter("u_bias", "effective_bias", gltf="bias", stored="bias"),
    Parameter("u_iterations", "iterations", gltf="iterations"),
    Parameter("u_min_steps", "min_steps", gltf="minSteps"),
    Parameter("u_max_steps", "max_steps", gltf="maxSteps"),
    Parameter("u_refinement_steps", "refinement_steps", gltf="refinementSteps"),
    Parameter("u_refinement_tolerance", "refinement_tolerance_texels",
              gltf="refinementToleranceTexels"),
    Parameter("u_shadow_steps", "shadow_steps", gltf="shadows.steps"),
    Parameter("u_shadow_radius", "shadow_radius_deg", gltf="shadows.radiusDeg"),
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


def uniform_values(material) -> dict:
    """uniform -> value of every material parameter (``Parameter.value``); the refinement
    tolerance only when the material sets one (None = exactly refinement_steps bisections)."""
    return {p.uniform: p.value(material) for p in PARAMETERS
            if getattr(material, p.field) is not None}


def light_uniform_values(lights) -> dict:
    """uniform -> [(x, y, z) per light] of every light uniform."""
    return {name: [tuple(get(light)) for light in lights] for name, get in LIGHT_UNIFORMS.items()}


def gltf_fields(material, uniforms) -> dict:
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
    """The value in a message: as TOML and JSON write a boolean, else its repr, cut to 40."""
    text = ("true" if value else "false") if isinstance(value, bool) else repr(value)
    return text if len(text) <= 40 else text[:40] + "…"


def read_gltf_fields(fields: dict, material, *, path=None, where: str = EXTENSION):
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


def parallax_extension(material, plan, height_texture: int) -> dict:
    """The material's SURFMAPS_parallax object (docs/gltf-extension.md): method, height
    texture, and the parameters its program reads (the table above). material: a
    surfmaps.material.records.Material; plan: its surfmaps.material.plan.Plan."""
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
