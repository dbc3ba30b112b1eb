"""Material and Scene records (the contract between materials, plan, bake, render and study).

A material states its relief ``scale`` once (docs/conventions.md): the normal map is baked with it and
the parallax shader runs with it, so both describe the same surface. TOML loading with key paths
in errors lives beside these records (``load_material``, ``load_scene``; the typed TOML
table reader they use is surfmaps.material.toml_table).

Methods (docs/methods.md section numbers):
  phong, blinn_phong       2.1  lighting with the mesh normal only
  normal                   2.2  normal mapping
  parallax                 2.3  Kaneko: uv += V.xy / V.z * h'
  offset_limited           2.3.4 Welsh: uv += V.xy * h'
  iterative                2.5  Premecz, slope information, ``iterations`` steps
  steep                    2.4  McGuire: linear search only
  pom                      2.4  Tatarchuk: linear search + segment refinement
  relief                   2.4  Policarpo: linear search + binary refinement
  maxmip                   -    Tevs et al. 2008: exact tracing over a max-height pyramid
                                (docs/maxmip.md; not in the thesis)

``method = "auto"`` (AUTO) is not a method: with ``error_budget`` (texels, at the grazing
elevation ``budget_elevation_deg``) the baker replaces it by the cheapest concrete method and
parameters that meet the budget on the material's own height map
(``surfmaps.select.budget.resolve_material``) before anything is planned.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field, fields

from surfmaps.errors import MaterialError
from surfmaps.files import resources
from surfmaps.maps.normals import CONVENTIONS, EDGES, FILTERS, NormalOptions
from surfmaps.material.parameters import RANGES
from surfmaps.material.toml_table import _as_number, _read_toml, _Table, _type_name
from surfmaps.mesh import scene_graph
from surfmaps.mesh.primitives import NAMES as primitive_names


@dataclass(frozen=True)
class Method:
    """One shading method: what its shader reads and does (the method registry).

    normal_map: reads the normal map (tangents, RGB surface texture, USE_NORMAL_MAP);
    height: shifts the texture coordinate by the height (RGBA surface texture, USE_HEIGHT,
    the METHOD_<NAME> define); marching: marches a ray with a step count (MAX_STEPS_BOUND);
    pyramid: traces the max pyramid of the height (u_height_pyramid, MAXMIP_ITERATIONS);
    uniforms: the method's own uniforms (surfmaps.material.plan adds the shared ones). surfmaps.material.plan
    turns these into a Plan, surfmaps.reference.methods holds each CPU tracer."""

    name: str
    normal_map: bool = False
    height: bool = False
    marching: bool = False
    pyramid: bool = False
    uniforms: tuple[str, ...] = ()

    @property
    def define(self) -> str:
        """The #define that selects the method in the shader library."""
        return f"METHOD_{self.name.upper()}"


#: Every method, in the order of the module doc (the one list: the tuples below derive from it).
METHOD_TABLE = {m.name: m for m in (
    Method("phong"),
    Method("blinn_phong"),
    Method("normal", normal_map=True),
    Method("parallax", normal_map=True, height=True, uniforms=("u_scale", "u_bias")),
    Method("offset_limited", normal_map=True, height=True, uniforms=("u_scale", "u_bias")),
    Method("iterative", normal_map=True, height=True,
           uniforms=("u_scale", "u_bias", "u_iterations")),
    Method("steep", normal_map=True, height=True, marching=True,
           uniforms=("u_scale", "u_min_steps", "u_max_steps")),
    Method("pom", normal_map=True, height=True, marching=True,
           uniforms=("u_scale", "u_min_steps", "u_max_steps")),
    Method("relief", normal_map=True, height=True, marching=True,
           uniforms=("u_scale", "u_min_steps", "u_max_steps", "u_refinement_steps")),
    Method("maxmip", normal_map=True, height=True, pyramid=True,
           uniforms=("u_scale", "u_height_pyramid")),
)}
METHODS = tuple(METHOD_TABLE)
#: Methods that shift the texture coordinate (they read the height map).
PARALLAX_METHODS = tuple(m.name for m in METHOD_TABLE.values() if m.height)
#: Methods that trace the max pyramid of the height map (surfmaps.maps.pyramid; docs/maxmip.md).
PYRAMID_METHODS = tuple(m.name for m in METHOD_TABLE.values() if m.pyramid)
#: Methods that march a ray through the height field with a step count.
MARCHING_METHODS = tuple(m.name for m in METHOD_TABLE.values() if m.marching)
#: Methods that read a normal map.
NORMAL_MAPPED_METHODS = tuple(m.name for m in METHOD_TABLE.values() if m.normal_map)
#: The ``method`` value that asks the baker to choose (needs ``error_budget``).
AUTO = "auto"
#: Default grazing elevation (degrees) an ``error_budget`` holds at (and at every view above).
DEFAULT_BUDGET_ELEVATION_DEG = 10.0
#: ``bits = "auto"``: choose 8 or 16 bits per material by the encoding error.
AUTO_BITS = "auto"
#: The p95 angle (degrees) between a normal and its encoded code that ``bits = "auto"``
#: accepts by default: 8-bit codes give about 0.2-0.3° (half a code per component), well below
#: what a lit surface shows; a tolerance under ~0.2° asks for 16 bits.
DEFAULT_BITS_TOLERANCE_DEG = 0.5
MAX_LIGHTS = 8
#: Half-angle (degrees) of maxmip's disc light (``shadow_radius_deg``), the study's soft-shadow
#: truth's default (surfmaps.study.runner.StudyOptions.soft_radius_deg).
DEFAULT_SHADOW_RADIUS_DEG = 5.0
#: Compile-time cap of the maxmip traversal loop (docs/maxmip.md, "The traversal": its iteration budget). Each
#: ray is allowed the iterations it can need, surfmaps.reference.maxmip.iteration_budget (about
#: 2·(ℓx + ℓy) + 4·(W + H) cells, ℓ the texels crossed: a ray grazing a plateau cannot skip
#: cells), at most this; a ray whose budget is under the cap always finishes (2^17: Λ up to
#: ~45,000 texels along a diagonal at any map size; scale 0.5 at 0.5° is 29,300 on 512²), one
#: beyond it may stop short and is flagged not converged. It was 2048 until issue 14 (spikes at
#: scale 0.5 and 0.5°: 20 % of rays short). Rays that hit sooner leave the loop sooner.
MAXMIP_ITERATIONS = 1 << 17
#: Built-in mesh sources a scene may name instead of a file (surfmaps.mesh.primitives.NAMES).
PRIMITIVES = primitive_names
#: How a material's normal map is made when it sets nothing: the library's normal options.
_NORMALS = NormalOptions()
#: The method of a material that names none (a bare height map, too).
DEFAULT_METHOD = "pom"


@dataclass
class Material:
    """One surface material.

    height_map: path of the height map the normal (and height) textures are baked from.
    scale: relief depth in UV units; bias: Kaneko/Welsh offset (None = -scale/2, thesis 2.3.3).
    iterations: iterative parallax steps. min_steps/max_steps: view-dependent linear-search
    step counts (more steps at grazing views). refinement_steps: binary-search steps (relief).
    refinement_tolerance_texels: relief only; None = exactly ``refinement_steps`` bisections;
    a number > 0 = bisect until the bracket's sideways extent in texels is within it, at most
    ``refinement_steps`` times (per pixel: n = clamp(ceil(log2(B / tol)), 0, refinement_steps),
    B = max(|PV.x|·W, |PV.y|·H) / m; surfmaps.reference.parallax.refinement_count).
    shadows: soft self-shadowing (thesis 3.1.4) with shadow_steps samples; for maxmip a disc
    light instead: shadow_steps directions over a cone of half-angle ``shadow_radius_deg``
    (degrees, in (0, 90); maxmip with shadows only), each light ray traced through the max
    pyramid (docs/maxmip.md).
    silhouettes: discard fragments whose shifted UV leaves the mesh's UV bounds (thesis 3.2).
    error_budget: with method "auto", the p95 UV error in texels the chosen method may have at
    ``budget_elevation_deg`` (degrees above the surface, in (0, 90]) and every view above it.
    filter, edges, bits: how the normal/height maps are baked (edges "wrap" for tiling
    textures, "clamp" for decals). bits: 8, 16, or "auto": the smallest depth whose p95 normal
    encoding error is at most ``bits_tolerance_deg`` degrees (surfmaps.maps.encoding_choice).
    invert: the height map is a depth map (white = deep): height = 1 - value.
    normal_convention: green convention of a supplied ``normal_map`` ("opengl" or "directx");
    a DirectX map is flipped to OpenGL (glTF's convention) when it is read. Colours are linear RGB in [0, 1]. Map paths are as given in
    code, or resolved against the folder of the TOML file they were read from.
    """

    name: str
    method: str = DEFAULT_METHOD
    height_map: str | None = None
    base_color_map: str | None = None
    normal_map: str | None = None
    scale: float = _NORMALS.scale
    bias: float | None = None
    iterations: int = 4
    min_steps: int = 8
    max_steps: int = 32
    refinement_steps: int = 5
    refinement_tolerance_texels: float | None = None
    shadows: bool = False
    shadow_steps: int = 8
    shadow_radius_deg: float = DEFAULT_SHADOW_RADIUS_DEG
    silhouettes: bool = False
    filter: str = _NORMALS.filter
    edges: str = _NORMALS.edges
    bits: int | str = 16
    bits_tolerance_deg: float = DEFAULT_BITS_TOLERANCE_DEG
    invert: bool = False
    normal_convention: str = _NORMALS.convention
    shininess: float = 32.0
    ambient: tuple[float, float, float] = (0.1, 0.1, 0.1)
    diffuse: tuple[float, float, float] = (0.8, 0.8, 0.8)
    specular: tuple[float, float, float] = (0.3, 0.3, 0.3)
    error_budget: float | None = None
    budget_elevation_deg: float = DEFAULT_BUDGET_ELEVATION_DEG
    #: The TOML file the material came from (None when built in code).
    path: str | None = None

    @property
    def effective_bias(self) -> float:
        return -self.scale / 2 if self.bias is None else self.bias


@dataclass
class PointLight:
    """A point light (thesis 2.1): colours and attenuation 1 / (kc + kl d + kq d^2)."""

    position: tuple[float, float, float] = (0.0, 0.0, 3.0)
    ambient: tuple[float, float, float] = (0.1, 0.1, 0.1)
    diffuse: tuple[float, float, float] = (1.0, 1.0, 1.0)
    specular: tuple[float, float, float] = (1.0, 1.0, 1.0)
    constant_attenuation: float = 1.0
    linear_attenuation: float = 0.0
    quadratic_attenuation: float = 0.0


@dataclass
class Camera:
    """A perspective camera looking from ``position`` at ``target``."""

    position: tuple[float, float, float] = (0.0, 0.0, 3.0)
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov_deg: float = 45.0


@dataclass
class SceneMesh:
    """A mesh in a scene: a file path or a built-in primitive ("quad", "cube", "cylinder",
    "sphere"), the name of its material, and its placement: translation, rotation as a unit
    quaternion [x, y, z, w] (a TOML ``rotation`` of 3 numbers is Euler degrees about the fixed
    X, then Y, then Z axes, turned into this quaternion on load) and per-axis scale. A mesh
    file's own node transforms apply first (surfmaps.mesh.scene_graph)."""

    source: str
    material: str
    translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    name: str | None = None
    rotation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)

    def matrix(self):
        """(4, 4) float64 placement ``T · R · S`` (scene_graph.trs_matrix)."""
        return scene_graph.trs_matrix(self.translation, self.rotation, self.scale)

    @property
    def placed(self) -> bool:
        """Whether the placement is more than a translation."""
        return tuple(self.rotation) != (0.0, 0.0, 0.0, 1.0) or tuple(self.scale) != (1.0,) * 3


@dataclass
class SceneModel:
    """A user's glTF model (``[[models]]``) and which of its materials get which of the
    scene's materials: glTF material name (or ``materials[N]``) -> scene material name. The
    bake writes the model with those materials applied (surfmaps.apply.models)."""

    source: str
    apply: dict[str, str] = field(default_factory=dict)


@dataclass
class Scene:
    """Materials by name, meshes that use them, up to MAX_LIGHTS point lights and a camera;
    models: glTF models whose materials get scene materials applied."""

    materials: dict[str, Material] = field(default_factory=dict)
    meshes: list[SceneMesh] = field(default_factory=list)
    lights: list[PointLight] = field(default_factory=lambda: [PointLight()])
    camera: Camera = field(default_factory=Camera)
    path: str | None = None
    models: list[SceneModel] = field(default_factory=list)


# --------------------------------------------------------------------------------------------
# TOML loading. Every error is a MaterialError "FILE: KEY.PATH: problem", raised before anything
# is written, so a bad scene never leaves half a bake behind.

_COLOR_KEYS = ("ambient", "diffuse", "specular")
_MATERIAL_KEYS = ("name", "method", "height_map", "base_color_map", "normal_map", "scale",
                  "depth", "texture_size", "bias", "iterations", "min_steps", "max_steps",
                  "refinement_steps", "refinement_tolerance_texels", "shadows", "shadow_steps",
                  "shadow_radius_deg", "silhouettes", "filter", "edges", "bits", "bits_tolerance_deg",
                  "invert", "normal_convention", "shininess",
                  "error_budget", "budget_elevation_deg") + _COLOR_KEYS
_LIGHT_KEYS = ("position", "ambient", "diffuse", "specular", "constant_attenuation",
               "linear_attenuation", "quadratic_attenuation")
_CAMERA_KEYS = ("position", "target", "up", "fov_deg")
_MESH_KEYS = ("source", "material", "translation", "rotation", "scale", "name")
_SCENE_KEYS = ("materials", "meshes", "models", "lights", "camera")
_MODEL_KEYS = ("source", "apply")


def _material_from(table: _Table, default_name: str, base: Material | None = None) -> Material:
    """A Material from a TOML table; ``base`` supplies values the table does not set."""
    m = base or Material(name=default_name)
    name = table.string("name", m.name)
    if not name:
        raise table.error("name", "must not be empty")
    method = table.string("method", m.method, METHODS + (AUTO,))
    if table.has("scale") and (table.has("depth") or table.has("texture_size")):
        raise table.error("scale", "give either scale or depth with texture_size, not both")
    if table.has("depth") != table.has("texture_size"):
        raise table.error("depth" if table.has("depth") else "texture_size",
                          "depth and texture_size go together")
    if table.has("depth"):
        depth = table.ranged("depth", None)
        size = table.ranged("texture_size", None)
        scale = depth / size
        try:
            RANGES["scale"].check(scale)
        except ValueError as error:
            raise table.error("depth", f"depth / texture_size = scale {error}") from None
    else:
        scale = table.ranged("scale", m.scale)
    bias = table.ranged("bias", m.bias)
    iterations = table.ranged("iterations", m.iterations)
    min_steps = table.ranged("min_steps", m.min_steps)
    max_steps = table.ranged("max_steps", m.max_steps)
    if max_steps < min_steps:
        raise table.error("max_steps" if table.has("max_steps") else "min_steps",
                          f"must be ≥ min_steps (max_steps {max_steps} < min_steps {min_steps})"
                          if table.has("max_steps") else
                          f"must be ≤ max_steps (min_steps {min_steps} > max_steps {max_steps})")
    refinement_steps = table.ranged("refinement_steps", m.refinement_steps)
    refinement_tolerance = table.ranged("refinement_tolerance_texels",
                                        m.refinement_tolerance_texels)
    if method != "relief":
        if table.has("refinement_tolerance_texels"):
            raise table.error("refinement_tolerance_texels",
                              f'goes with method = "relief" (its binary search), not {method!r}')
        refinement_tolerance = None  # a file's tolerance does not survive another method
    shadows = table.boolean("shadows", m.shadows)
    shadow_steps = table.ranged("shadow_steps", m.shadow_steps)
    shadow_radius = table.ranged("shadow_radius_deg", m.shadow_radius_deg)
    if table.has("shadow_radius_deg"):
        if method != "maxmip" or not shadows:
            raise table.error("shadow_radius_deg",
                              f'goes with method = "maxmip" and shadows = true (its disc light), '
                              f"not method {method!r} with shadows = "
                              f"{'true' if shadows else 'false'}")
    elif method != "maxmip":
        # a file's radius does not survive another method
        shadow_radius = DEFAULT_SHADOW_RADIUS_DEG
    silhouettes = table.boolean("silhouettes", m.silhouettes)
    filter_name = table.string("filter", m.filter, FILTERS)
    edges = table.string("edges", m.edges, EDGES)
    if table.has("bits") and table.data["bits"] == AUTO_BITS:
        bits = AUTO_BITS
    else:
        bits = m.bits if m.bits == AUTO_BITS and not table.has("bits") else \
            table.integer("bits", m.bits, 8, 16)
        if bits not in (8, 16, AUTO_BITS):
            raise table.error("bits", f'must be 8 or 16, not {bits}')
    bits_tolerance = table.ranged("bits_tolerance_deg", m.bits_tolerance_deg)
    if table.has("bits_tolerance_deg") and bits != AUTO_BITS:
        raise table.error("bits_tolerance_deg", f'goes with bits = "auto", not bits = {bits}')
    invert = table.boolean("invert", m.invert)
    normal_convention = table.string("normal_convention", m.normal_convention, CONVENTIONS)
    shininess = table.ranged("shininess", m.shininess)
    colors = {key: table.ranged(key, getattr(m, key)) for key in _COLOR_KEYS}
    height_map = table.file("height_map") or m.height_map
    normal_map = table.file("normal_map") or m.normal_map
    base_color_map = table.file("base_color_map") or m.base_color_map
    error_budget = table.ranged("error_budget", m.error_budget)
    budget_elevation = table.ranged("budget_elevation_deg", m.budget_elevation_deg)
    if method == AUTO and error_budget is None:
        raise table.error("error_budget" if not table.has("method") else "method",
                          'method = "auto" needs error_budget (the p95 UV error in texels '
                          'allowed at budget_elevation_deg)')
    if method != AUTO:
        for key in ("error_budget", "budget_elevation_deg"):
            if table.has(key):
                raise table.error(key, f'goes with method = "auto", not {method!r}')
        error_budget = None  # a file's budget does not survive a concrete override
    if (method in PARALLAX_METHODS or method == AUTO) and height_map is None:
        raise table.error("height_map", f"is missing: method {method} reads a height map")
    if method == "normal" and height_map is None and normal_map is None:
        raise table.error("height_map", "is missing: method normal needs a height_map (or a "
                                        "normal_map)")
    return Material(name=name, method=method, height_map=height_map,
                    base_color_map=base_color_map, normal_map=normal_map, scale=scale, bias=bias,
                    iterations=iterations, min_steps=min_steps, max_steps=max_steps,
                    refinement_steps=refinement_steps,
                    refinement_tolerance_texels=refinement_tolerance, shadows=shadows,
                    shadow_steps=shadow_steps, shadow_radius_deg=shadow_radius,
                    silhouettes=silhouettes, filter=filter_name,
                    edges=edges, bits=bits, bits_tolerance_deg=bits_tolerance, invert=invert,
                    normal_convention=normal_convention, shininess=shininess, error_budget=error_budget,
                    budget_elevation_deg=budget_elevation, path=table.path, **colors)


def load_material(path: str | os.PathLike,
                  policy: resources.ResourcePolicy | None = None) -> Material:
    """Read one material TOML file (keys: see docs/materials.md).

    Map paths are resolved against the file's folder through ``policy`` (surfmaps.files.resources;
    default ``resources.policy_for(path)``): each must be a regular file inside the root.
    The name defaults to the file's stem. Raises MaterialError "FILE: KEY: problem" on unknown
    keys, wrong types, out-of-range values, missing files or invalid TOML, ResourceError
    "FILE: KEY 'value': problem" on a path the policy refuses.
    """
    data, path = _read_toml(path)
    stem = os.path.splitext(os.path.basename(path))[0]
    return _material_from(_Table(data, path, "", _MATERIAL_KEYS, policy), stem)


def load_scene(path: str | os.PathLike, policy: resources.ResourcePolicy | None = None) -> Scene:
    """Read a scene TOML file: [materials.NAME] tables, [[meshes]], up to 8 [[lights]], [camera].

    A material table either holds the material's keys, or ``file = "x.toml"`` naming a material
    file (resolved against the scene's folder) whose values the table's other keys override.
    Meshes name a built-in primitive (quad, cube, cylinder, sphere) or a mesh file, and a
    material of the scene. Raises MaterialError naming the file and the key path, e.g.
    ``scene.toml: materials.bricks.max_steps: must be ≥ min_steps``. Every path (maps, mesh
    sources, material files and the paths inside those) goes through ``policy``
    (surfmaps.files.resources; default ``resources.policy_for(path)``), one policy for the scene.
    """
    data, path = _read_toml(path)
    policy = policy or resources.policy_for(path)
    top = _Table(data, path, "", _SCENE_KEYS, policy)
    if not isinstance(data.get("materials", {}), dict):
        raise top.error("materials", f"must be a table, not {_type_name(data['materials'])}")
    if not data.get("materials"):
        raise top.error("materials", "is missing: a scene needs at least one [materials.NAME]")
    materials: dict[str, Material] = {}
    for name, value in data["materials"].items():
        key_path = f"materials.{name}"
        if not isinstance(value, dict):
            raise MaterialError(f"{key_path}: must be a table, not {_type_name(value)}", path=path)
        table = _Table(value, path, key_path, _MATERIAL_KEYS + ("file",), policy)
        base = None
        if table.has("file"):
            base = load_material(table.file("file"), policy)
            base.name = name
            table.data = {k: v for k, v in value.items() if k != "file"}
        material = _material_from(table, name, base)
        if table.has("name") and material.name != name:
            raise table.error("name", f"must equal the table's name {name!r} (or be left out)")
        material.name = name
        materials[name] = material

    models = []
    for table in top.table_list("models", _MODEL_KEYS) or []:
        if table.string("source") is None:
            raise table.error("source", "is missing: a glTF model (.glb or .gltf)")
        source = table.file("source")
        if not source.lower().endswith((".glb", ".gltf")):
            raise table.error("source", f"must be a glTF model (.glb or .gltf), not {source}")
        assignments = table.data.get("apply")
        if not isinstance(assignments, dict) or not assignments:
            raise table.error("apply", "must be a table naming at least one of the model's "
                                       "materials = a material of this scene")
        for gltf_name, name in assignments.items():
            if not isinstance(name, str) or name not in materials:
                raise table.error("apply", f"{gltf_name} = {name!r} names no material of this "
                                           f"scene (materials: {', '.join(materials)})")
        models.append(SceneModel(source=source, apply=dict(assignments)))

    mesh_tables = top.table_list("meshes", _MESH_KEYS)
    if not mesh_tables and not models:
        raise top.error("meshes", "is missing: a scene needs at least one [[meshes]] (or "
                                  "[[models]])")
    meshes = []
    for table in mesh_tables or []:
        source = table.string("source")
        if source is None:
            raise table.error("source", f"is missing: a mesh file or one of "
                                        f"{', '.join(PRIMITIVES)}")
        if source not in PRIMITIVES:
            source = table.file("source")
        material = table.string("material")
        if material is None:
            raise table.error("material", "is missing")
        if material not in materials:
            raise table.error("material", f"names no material of this scene: {material!r} "
                                          f"(materials: {', '.join(materials)})")
        meshes.append(SceneMesh(source=source, material=material,
                                translation=table.ranged("translation", (0.0, 0.0, 0.0),
                                                         "meshes.translation"),
                                name=table.string("name"), rotation=_rotation(table),
                                scale=_scale(table)))

    light_tables = top.table_list("lights", _LIGHT_KEYS)
    if light_tables is None:
        lights = [PointLight()]
    else:
        if not 1 <= len(light_tables) <= MAX_LIGHTS:
            raise top.error("lights", f"must hold 1..{MAX_LIGHTS} lights, not {len(light_tables)}")
        lights = [_light_from(table) for table in light_tables]

    camera_table = top.table("camera", _CAMERA_KEYS)
    camera = Camera() if camera_table is None else _camera_from(camera_table)
    return Scene(materials=materials, meshes=meshes, lights=lights, camera=camera, path=path,
                 models=models)


def _light_from(table: _Table) -> PointLight:
    d = PointLight()
    values = {key: table.ranged(key, getattr(d, key), f"lights.{key}") for key in _LIGHT_KEYS}
    if not any(values[k] > 0 for k in ("constant_attenuation", "linear_attenuation",
                                        "quadratic_attenuation")):
        raise table.error("constant_attenuation", "the three attenuation factors must not all "
                                                  "be 0 (1 / (kc + kl d + kq d²) would divide by 0)")
    return PointLight(**values)


def _camera_from(table: _Table) -> Camera:
    d = Camera()
    camera = Camera(**{key: table.ranged(key, getattr(d, key), f"camera.{key}")
                       for key in _CAMERA_KEYS})
    if camera.position == camera.target:
        raise table.error("target", "must differ from position")
    if not any(camera.up):
        raise table.error("up", "must not be the zero vector")
    return camera


def as_dict(record) -> dict:
    """A Material/Scene/… record as plain JSON-ready data."""
    if isinstance(record, (list, tuple)):
        return [as_dict(r) for r in record]
    if hasattr(record, "__dataclass_fields__"):
        return {f.name: as_dict(getattr(record, f.name)) for f in fields(record)}
    if isinstance(record, dict):
        return {k: as_dict(v) for k, v in record.items()}
    return record


def _rotation(table: _Table) -> tuple[float, float, float, float]:
    """A mesh's ``rotation``: 4 numbers = quaternion [x, y, z, w] (normalised; not zero),
    3 numbers = Euler degrees [x, y, z] about the fixed X, then Y, then Z axes."""
    numbers = table.numbers("rotation", (3, 4), RANGES["meshes.rotation"])
    if numbers is None:
        return (0.0, 0.0, 0.0, 1.0)
    if len(numbers) == 3:
        q = scene_graph.euler_quaternion(numbers)
    else:
        norm = math.sqrt(sum(n * n for n in numbers))
        if norm < 1e-12:
            raise table.error("rotation", "the quaternion [x, y, z, w] must not be zero")
        q = [n / norm for n in numbers]
    return tuple(float(x) for x in q)


def _scale(table: _Table) -> tuple[float, float, float]:
    """A mesh's ``scale``: one number (uniform) or three, each non-zero."""
    if table.has("scale") and _as_number(table.data["scale"]) is not None:
        value = (table.ranged("scale", 1.0, "meshes.scale"),) * 3
    else:
        value = tuple(table.numbers("scale", (3,), RANGES["meshes.scale"]) or (1.0, 1.0, 1.0))
    if any(v == 0 for v in value):
        raise table.error("scale", f"must be non-zero on every axis, not {list(value)}")
    return tuple(float(v) for v in value)
