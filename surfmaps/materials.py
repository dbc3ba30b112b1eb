"""Material and Scene records (the contract between materials, plan, bake, render and study).

A material states its relief ``scale`` once (conventions.md): the normal map is baked with it and
the parallax shader runs with it, so both describe the same surface. TOML loading with key paths
in errors lives beside these records (``load_material``, ``load_scene``).

Methods (methods.md section numbers):
  phong, blinn_phong       2.1  lighting with the mesh normal only
  normal                   2.2  normal mapping
  parallax                 2.3  Kaneko: uv += V.xy / V.z * h'
  offset_limited           2.3.4 Welsh: uv += V.xy * h'
  iterative                2.5  Premecz, slope information, ``iterations`` steps
  steep                    2.4  McGuire: linear search only
  pom                      2.4  Tatarchuk: linear search + segment refinement
  relief                   2.4  Policarpo: linear search + binary refinement
"""

from __future__ import annotations

from dataclasses import dataclass, field

METHODS = ("phong", "blinn_phong", "normal", "parallax", "offset_limited", "iterative", "steep",
           "pom", "relief")
#: Methods that shift the texture coordinate (they read the height map).
PARALLAX_METHODS = ("parallax", "offset_limited", "iterative", "steep", "pom", "relief")
#: Methods that march a ray through the height field with a step count.
MARCHING_METHODS = ("steep", "pom", "relief")
#: Methods that read a normal map.
NORMAL_MAPPED_METHODS = ("normal",) + PARALLAX_METHODS
MAX_LIGHTS = 8


@dataclass
class Material:
    """One surface material.

    height_map: path of the height map the normal (and height) textures are baked from.
    scale: relief depth in UV units; bias: Kaneko/Welsh offset (None = -scale/2, thesis 2.3.3).
    iterations: iterative parallax steps. min_steps/max_steps: view-dependent linear-search
    step counts (more steps at grazing views). refinement_steps: binary-search steps (relief).
    shadows: soft self-shadowing (thesis 3.1.4) with shadow_steps samples.
    silhouettes: discard fragments whose shifted UV leaves the mesh's UV bounds (thesis 3.2).
    filter, bits: how the normal/height maps are baked. Colours are linear RGB in [0, 1].
    """

    name: str
    method: str = "pom"
    height_map: str | None = None
    base_color_map: str | None = None
    normal_map: str | None = None
    scale: float = 0.05
    bias: float | None = None
    iterations: int = 4
    min_steps: int = 8
    max_steps: int = 32
    refinement_steps: int = 5
    shadows: bool = False
    shadow_steps: int = 8
    silhouettes: bool = False
    filter: str = "central"
    bits: int = 16
    shininess: float = 32.0
    ambient: tuple[float, float, float] = (0.1, 0.1, 0.1)
    diffuse: tuple[float, float, float] = (0.8, 0.8, 0.8)
    specular: tuple[float, float, float] = (0.3, 0.3, 0.3)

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
    "sphere"), the name of its material, and a translation."""

    source: str
    material: str
    translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    name: str | None = None


@dataclass
class Scene:
    """Materials by name, meshes that use them, up to MAX_LIGHTS point lights and a camera."""

    materials: dict[str, Material] = field(default_factory=dict)
    meshes: list[SceneMesh] = field(default_factory=list)
    lights: list[PointLight] = field(default_factory=lambda: [PointLight()])
    camera: Camera = field(default_factory=Camera)
    path: str | None = None
