"""Reading what the user named: a height map, a material, a scene or a baked asset.

One rule says whether a TOML file is a scene or a material (``toml_is_scene``), and both
entry points follow it: ``load_input`` (what ``preview`` and ``validate`` work on: materials,
and a scene's lights and camera) and ``load_bake_input`` (the Scene a bake writes). A
``method = "auto"`` material comes back as it is; surfmaps.select.budget resolves it.
Errors are typed (surfmaps.errors) and name the file.

Every file an input refers to (map paths, mesh sources, material files, a baked asset's
images) is resolved through one ``surfmaps.files.resources.ResourcePolicy``, built once from the
file the user named (``policy`` arguments; default ``resources.policy_for(path)``) and passed
down to every nested scene and material file.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field, replace

from surfmaps.errors import ImageReadError, MaterialError, SurfmapsError, UsageError
from surfmaps.files import resources
from surfmaps.material import gltf_read, toml_table
from surfmaps.material.records import (
    DEFAULT_METHOD,
    METHODS,
    PRIMITIVES,
    Camera,
    Material,
    PointLight,
    Scene,
    SceneMesh,
    load_material,
    load_scene,
)


def toml_is_scene(path) -> bool | None:
    """Whether the TOML file at ``path`` is a scene: it has a top-level ``materials`` table or
    ``[[meshes]]`` (a material file has neither). None when it cannot be read or parsed (the
    loaders then report why, with the file's name)."""
    try:  # bounded and non-blocking: a FIFO named as the input cannot hang this check
        data = toml_table.parse_toml(resources.read_bytes(path), os.fspath(path))
    except SurfmapsError:
        return None
    return "meshes" in data or "materials" in data


@dataclass
class PreviewInput:
    """What ``surfmaps preview`` / ``validate`` work on: materials, and the scene's lights and
    camera when the input was a scene (else None: the caller's defaults apply)."""

    materials: list[Material]
    lights: list[PointLight] | None = None
    camera: Camera | None = None
    scene: object | None = None
    #: Texels by material name, for a baked asset (what the bake wrote; else built from files).
    surface_maps: dict = field(default_factory=dict)
    base_color_maps: dict = field(default_factory=dict)


def load_input(path, *, method: str | None = None, scale: float | None = None,
               invert: bool | None = None,
               policy: resources.ResourcePolicy | None = None) -> PreviewInput:
    """Materials to preview from ``path``: a scene TOML (every material a mesh uses, with the
    scene's lights and camera), a material TOML (``surfmaps.material.records.load_material``), a
    baked .glb/.gltf asset (its materials and the texels it holds,
    ``surfmaps.material.gltf_read``), or a height map image (a material of method ``method`` or
    DEFAULT_METHOD). ``method``, ``scale`` and ``invert`` (the height map is a depth map)
    override the file's values when given. A
    ``method = "auto"`` material stays as it is (surfmaps.select.budget.resolve_input resolves
    it). policy: where the files the input refers to may lie (surfmaps.files.resources; default
    ``resources.policy_for(path)``). Raises MaterialError / UsageError / ResourceError."""
    if method is not None and method not in METHODS:
        raise UsageError(f"unknown method {method!r} (one of {', '.join(METHODS)})")
    path = os.fspath(path)
    policy = policy or resources.policy_for(path)
    lights = camera = None
    surface_maps, base_color_maps = {}, {}
    if path.lower().endswith((".glb", ".gltf")):
        assets = gltf_read.read_materials(path, policy)
        found = [asset.material for asset in assets]
        surface_maps = {a.material.name: a.surface_map for a in assets
                        if a.surface_map is not None}
        base_color_maps = {a.material.name: a.base_color_map for a in assets
                           if a.base_color_map is not None}
    elif path.lower().endswith(".toml"):
        if toml_is_scene(path):  # unreadable (None): load_material reports the problem
            scene = load_scene(path, policy)
            used = []
            for mesh in scene.meshes:
                if mesh.material not in used:
                    used.append(mesh.material)
            found = [scene.materials[name] for name in used]
            lights, camera = list(scene.lights), scene.camera
        else:
            found = [load_material(path, policy)]
    else:
        stem = os.path.splitext(os.path.basename(path))[0]
        if not os.path.isfile(path):
            raise ImageReadError("no such file", path=path)
        found = [Material(name=stem[:-len("_height")] if stem.endswith("_height") else stem,
                          method=method or DEFAULT_METHOD, height_map=path)]
    changes = {}
    if method is not None:
        changes["method"] = method
    if scale is not None:
        if not scale >= 0:
            raise UsageError(f"scale must be >= 0, not {scale}")
        changes["scale"] = float(scale)
    if invert is not None:
        changes["invert"] = bool(invert)
    found = [replace(m, **changes) for m in found]
    if is_scene_input := (camera is not None):
        scene.materials = {**scene.materials, **{m.name: m for m in found}}
    if changes and surface_maps:
        # The asset's texels were baked for its own method and scale (an RGB-only normal map
        # has no heights to march): render the asset as it is.
        raise UsageError(f"{path}: a method, scale or invert override does not apply to a "
                         f"baked asset")
    return PreviewInput(materials=found, lights=lights, camera=camera,
                        scene=scene if is_scene_input else None, surface_maps=surface_maps,
                        base_color_maps=base_color_maps)


def load_bake_input(path: str, mesh: str | None = None,
                    policy: resources.ResourcePolicy | None = None) -> Scene:
    """A Scene from a scene TOML, or from a material TOML plus a mesh (a mesh file or one of
    surfmaps.material.records.PRIMITIVES); ``toml_is_scene`` tells which. Paths inside the TOML go
    through ``policy`` (default ``resources.policy_for(path)``); ``mesh`` is named by the user,
    not referred to. Raises UsageError when a scene comes with a mesh or a material without
    one, MaterialError / ResourceError on a bad file."""
    policy = policy or resources.policy_for(path)
    is_scene = toml_is_scene(path)
    if is_scene is None:
        is_scene = mesh is None  # unreadable: let the loader report the problem
    if is_scene:
        if mesh is not None:
            raise UsageError(f"{path}: a mesh goes with a material file, not a scene")
        return load_scene(path, policy)
    if mesh is None:
        raise UsageError(f"{path}: a material file needs a mesh (a mesh file or one of "
                         f"{', '.join(PRIMITIVES)})")
    material = load_material(path, policy)
    if mesh not in PRIMITIVES and not os.path.isfile(mesh):
        raise MaterialError("no such file", path=mesh)
    return Scene(materials={material.name: material},
                 meshes=[SceneMesh(source=mesh, material=material.name)], path=path)
