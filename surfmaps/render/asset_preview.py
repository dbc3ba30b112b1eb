"""Preview a whole asset: every mesh placed by its nodes, each with its material and method.

An asset is a glTF 2.0 model (.glb/.gltf: baked by surfmaps or anyone's) or a scene TOML.
``load_gltf_asset`` turns a model into ``AssetPart``s: one per (mesh node, triangle primitive),
placed by the node's world matrix (``surfmaps.mesh.scene_graph``). A material that carries a
surfmaps method (``extras.surfmaps``) keeps it, with its ``SURFMAPS_parallax`` parameters and
the RGBA texels behind its ``normalTexture``; any other material is drawn with method
``normal`` from its own ``normalTexture`` (RGB), or ``blinn_phong`` without one, and its
``baseColorFactor`` / ``baseColorTexture`` as diffuse colour; ``emissiveFactor`` ×
``emissiveTexture`` is added unlit (``gltf_emissive``). Skinned meshes are drawn in their
bind pose: the mesh's own vertices placed by its node's world matrix, no joint matrices.

The preview world is z-up (``surfmaps.render.camera``): a glTF model (y-up, spec 3.4) is turned
by +90° about x (its +y becomes +z, its front +z faces the azimuth-0 camera on -y) and scaled
and moved so that its vertices fit the unit sphere at the origin; ``frame_camera`` then frames
that sphere from any (elevation, azimuth). A scene keeps its own coordinates, lights and camera.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field, replace

import numpy as np

from surfmaps.errors import ImageReadError, InputError, UsageError
from surfmaps.gltf import document as gltf_document
from surfmaps.material import gltf_read
from surfmaps.material import plan as plan_module
from surfmaps.material.inputs import PreviewInput
from surfmaps.material.records import (
    METHODS,
    NORMAL_MAPPED_METHODS,
    PARALLAX_METHODS,
    PRIMITIVES,
    Camera,
    Material,
    PointLight,
)
from surfmaps.material.surface import as_float_map, as_rgb, surface_map_for_material
from surfmaps.mesh import meshes, scene_graph, tangents
from surfmaps.mesh.meshes import Mesh
from surfmaps.render import camera as camera_module
from surfmaps.render import preview

#: glTF's y-up frame -> the preview's z-up frame: +90° about x (y -> z, z -> -y).
Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0],
                         [0.0, 0.0, 0.0, 1.0]])
#: Default view of a model (elevation, azimuth in degrees).
DEFAULT_VIEW = (20.0, 30.0)


@dataclass
class AssetPart:
    """One mesh to draw: the Mesh in its own space, its material, the model matrix (4, 4)
    float64 into the preview world, and its surface map (H, W, 3|4) / base colour (H, W, 3)
    float32 texels in [0, 1] (None where the method reads none); emissive: None, or (factor
    (3,) linear RGB, sRGB-encoded texels (H, W, 3) or None), the light it gives off
    (``gltf_emissive``)."""

    mesh: Mesh
    material: Material
    model: np.ndarray
    surface_map: np.ndarray | None = None
    base_color_map: np.ndarray | None = None
    emissive: tuple | None = None


@dataclass
class Asset:
    """What ``render_asset`` draws: parts, the asset's lights and camera (None: the default
    rig and an automatically framed camera) and notes (e.g. skinned meshes in bind pose)."""

    path: str
    parts: list[AssetPart]
    lights: list | None = None
    camera: Camera | None = None
    notes: list[str] = field(default_factory=list)


def world_points(asset: Asset) -> np.ndarray:
    """(N, 3) float64: every vertex of every part in the preview world."""
    return np.concatenate([scene_graph.transform_points(part.model, part.mesh.positions)
                           for part in asset.parts])


def _normalising(points: np.ndarray) -> np.ndarray:
    """(4, 4) uniform scale + translation taking ``points`` into the unit sphere at the origin
    (``bounding_sphere``). A single point (zero radius) is only moved."""
    centre, radius = bounding_sphere(points)
    s = 1.0 / radius if radius > 0 and math.isfinite(radius) else 1.0
    m = np.eye(4) * s
    m[3, 3] = 1.0
    m[:3, 3] = -s * centre
    return m


def bounding_sphere(points: np.ndarray) -> tuple[np.ndarray, float]:
    """(centre (3,), radius) of ``points``: the middle of their bounding box and the farthest
    point from it (an enclosing sphere, not the minimal one)."""
    centre = (points.min(axis=0) + points.max(axis=0)) / 2
    return centre, float(np.max(np.linalg.norm(points - centre, axis=1)))


def frame_camera(points: np.ndarray, elevation_deg: float, azimuth_deg: float, *,
                 aspect: float = 1.0, fov_deg: float = 45.0, margin: float = 1.05) -> Camera:
    """A camera orbiting the bounding sphere of ``points`` (N, 3) at (elevation, azimuth)
    (``camera.camera_for_view``'s angles), far enough that the whole sphere times ``margin``
    fits the narrower of the vertical and horizontal fields of view: d = r·margin / sin(fov/2).
    """
    centre, radius = bounding_sphere(np.asarray(points, dtype=np.float64))
    radius = radius if radius > 0 else 1.0
    half_v = math.radians(fov_deg) / 2
    half = min(half_v, math.atan(math.tan(half_v) * aspect))
    return camera_module.camera_for_view(elevation_deg, azimuth_deg,
                                         distance=radius * margin / math.sin(half),
                                         fov_deg=fov_deg, target=tuple(centre))


def default_lights(azimuth_deg: float = DEFAULT_VIEW[1], distance: float = 3.0
                   ) -> list[PointLight]:
    """The default rig around the origin, for a camera at ``azimuth_deg``: a key light 40° to
    the camera's left and 45° up (diffuse 0.85), a fill 50° to its right and 15° up (0.35) and
    a rim light behind the asset, 30° up (0.3); ambient 0.12 on the key only, specular 0.5 on
    the key, 0.1 on the others. Point lights without attenuation, ``distance`` from the origin.
    """
    # camera_for_view's azimuth a sits at polar angle a - 90° in the xy plane
    facing = azimuth_deg - 90.0
    rig = ((facing - 40.0, 45.0, 0.85, 0.12, 0.5), (facing + 50.0, 15.0, 0.35, 0.0, 0.1),
           (facing + 180.0, 30.0, 0.3, 0.0, 0.1))
    lights = []
    for polar, elevation, diffuse, ambient, specular in rig:
        a, e = math.radians(polar), math.radians(elevation)
        lights.append(PointLight(position=(distance * math.cos(e) * math.cos(a),
                                           distance * math.cos(e) * math.sin(a),
                                           distance * math.sin(e)),
                                 ambient=(ambient,) * 3, diffuse=(diffuse,) * 3,
                                 specular=(specular,) * 3))
    return lights


# glTF models -------------------------------------------------------------------------------

#: baseColorFactor of a glTF material that gives none (glTF 2.0, 5.22.2): the texture as it is.
GLTF_BASE_COLOR_FACTOR = (1.0, 1.0, 1.0)


def _texture_texels(doc, cache: dict, info, notes: list, what: str):
    """(texels, repeat) of a textureInfo, or (None, True) without one, when its texture has no
    PNG/JPEG source or when its image cannot be decoded (ImageReadError: KTX2, WebP, corrupt),
    each noted. Read strictly by ``gltf_read.texture_pixels`` (indices, header-first size
    check; references through the resource policy, which still refuses); what the preview
    cannot draw is noted."""
    if not isinstance(info, dict) or "index" not in info:
        return None, True
    textures = doc.items("textures")
    index = info["index"]
    if (isinstance(index, int) and not isinstance(index, bool) and 0 <= index < len(textures)
            and isinstance(textures[index], dict) and "source" not in textures[index]):
        notes.append(f"{what}: texture {index} has no PNG/JPEG source; not drawn")
        return None, True
    if info.get("texCoord", 0) != 0:
        notes.append(f"{what}: uses TEXCOORD_{info['texCoord']}; the preview samples TEXCOORD_0")
    if "KHR_texture_transform" in (info.get("extensions") or {}):
        notes.append(f"{what}: KHR_texture_transform is not applied in the preview")
    try:
        return gltf_read.texture_pixels(doc, info, what, cache=cache)
    except ImageReadError as error:  # KTX2, WebP, a corrupt file: the rest is still drawn
        notes.append(f"{what}: {error.path}: {error.reason}; drawn without it")
        return None, True


def gltf_material(doc, index: int | None, cache: dict, notes: list
                  ) -> tuple[Material, np.ndarray | None, np.ndarray | None]:
    """(Material, surface map, base colour map) of glTF material ``index`` (None: the spec's
    default material). A surfmaps material keeps its method and SURFMAPS_parallax parameters
    (surfmaps.material.parameters) and the RGBA of its normal texture; any other one normal-maps with
    the RGB of its own normalTexture (method "normal"), or is lit without (method
    "blinn_phong"). baseColorFactor -> diffuse, baseColorTexture -> base colour texels."""
    if index is None:
        return Material(name="default", method="blinn_phong"), None, None
    entry = doc.items("materials")[index]
    if not isinstance(entry, dict):
        raise InputError(f"materials[{index}]: must be an object", path=doc.path)
    name = entry.get("name") or f"material{index}"
    extras = entry.get("extras") if isinstance(entry.get("extras"), dict) else {}
    record = extras.get("surfmaps") if isinstance(extras.get("surfmaps"), dict) else {}
    if record.get("method") in METHODS:
        # a surfmaps material: the strict reader of baked assets (parameter ranges, indices)
        baked = gltf_read.read_material(doc, index, entry)
        material, normal_texels, base_texels = baked.material, baked.surface_map, \
            baked.base_color_map
        repeat = material.edges == "wrap"
    pbr = entry.get("pbrMetallicRoughness") or {}
    if not isinstance(pbr, dict):
        raise InputError(f"materials[{index}].pbrMetallicRoughness: must be an object",
                         path=doc.path)
    if record.get("method") not in METHODS:
        normal_texels, repeat = _texture_texels(doc, cache, entry.get("normalTexture"), notes,
                                                f"{name}.normalTexture")
        base_texels, _ = _texture_texels(doc, cache, pbr.get("baseColorTexture"), notes,
                                         f"{name}.baseColorTexture")
        material = Material(name=name, method="normal" if normal_texels is not None
                            else "blinn_phong")
        scale = (entry.get("normalTexture") or {}).get("scale", 1.0)
        if normal_texels is not None and scale != 1.0:
            notes.append(f"{name}: normalTexture.scale {scale} is drawn as 1")
    material.edges = "wrap" if repeat else "clamp"
    factor = pbr.get("baseColorFactor")
    if factor and record.get("method") not in METHODS:  # (the strict reader set it already)
        material.diffuse = gltf_read.colour_factor(factor, f"materials[{index}]."
                                                   "pbrMetallicRoughness.baseColorFactor",
                                                   doc.path)
    elif record.get("method") not in METHODS:
        material.diffuse = GLTF_BASE_COLOR_FACTOR  # glTF's default, not Material's 0.8
    if record.get("method") not in METHODS:
        # glTF has no ambient colour: ambient light is reflected by the base colour, as
        # three.js' AmbientLight does with a standard material
        material.ambient = material.diffuse
    surface = None
    if material.method in NORMAL_MAPPED_METHODS:
        if normal_texels is None:
            raise InputError(f"materials[{index}] ({name}): method {material.method} needs a "
                             f"normalTexture", path=doc.path)
        surface = as_float_map(normal_texels)
        if surface.ndim == 2 or surface.shape[2] < 3:
            raise InputError(f"materials[{index}] ({name}): the normal texture is not RGB",
                             path=doc.path)
        needs_height = material.method in PARALLAX_METHODS
        if needs_height and surface.shape[2] < 4:
            raise InputError(f"materials[{index}] ({name}): method {material.method} needs a "
                             f"height in the normal texture's alpha", path=doc.path)
        surface = np.ascontiguousarray(surface[..., :4 if needs_height else 3])
    base = None
    if base_texels is not None:
        base = as_rgb(base_texels)
        # the plan draws a base colour map when the material names one
        material.base_color_map = f"{doc.path}#baseColorTexture"
    return material, surface, base


def gltf_emissive(doc, index: int | None, cache: dict, notes: list) -> tuple | None:
    """The light glTF material ``index`` gives off: (emissiveFactor (3,) float64, linear RGB,
    emissiveTexture texels (H, W, 3) float32 as stored, sRGB-encoded, or None), or None when
    it emits nothing (no material, or emissiveFactor absent or zero: the spec's default is
    black, which a texture alone does not change). Drawn unlit, added to the lit colour, as
    glTF viewers do; KHR_materials_emissive_strength is noted and drawn as 1."""
    if index is None:
        return None
    entry = doc.items("materials")[index]
    name = entry.get("name") or f"material{index}"
    factor = entry.get("emissiveFactor")
    if factor is None:
        return None
    rgb = np.asarray(gltf_read.emissive_factor(factor, f"materials[{index}].emissiveFactor",
                                               doc.path), dtype=np.float64)
    if not rgb.any():
        return None
    if "KHR_materials_emissive_strength" in (entry.get("extensions") or {}):
        notes.append(f"{name}: KHR_materials_emissive_strength is drawn as 1")
    texels, _ = _texture_texels(doc, cache, entry.get("emissiveTexture"), notes,
                                f"{name}.emissiveTexture")
    return rgb, None if texels is None else as_rgb(texels)


def gltf_materials(path, *, policy=None) -> tuple[list[tuple[Material, np.ndarray | None,
                                                             np.ndarray | None]], list[str]]:
    """Every material of a glTF model as ``gltf_material`` reads it, in index order:
    ([(Material, surface map, base colour map)], notes). Raises InputError for a model
    without materials."""
    doc = gltf_document.load(os.fspath(path), policy)
    notes: list[str] = []
    cache: dict = {}
    found = [gltf_material(doc, index, cache, notes)
             for index in range(len(doc.items("materials")))]
    if not found:
        raise InputError("the model has no materials", path=doc.path)
    return found, list(dict.fromkeys(notes))


def model_input(path, *, policy=None) -> PreviewInput:
    """A glTF model's materials as ``surfmaps.material.inputs.PreviewInput`` (what the per-material
    preview and validation take): ``gltf_materials``' materials, surface and base colour
    maps by material name (a surfmaps material's as baked, anyone's from its own textures)."""
    found, _notes = gltf_materials(path, policy=policy)
    materials, surface_maps, base_color_maps = [], {}, {}
    for material, surface, base in found:
        if material.name in surface_maps or any(m.name == material.name for m in materials):
            continue  # two materials of one name: the first is shown
        materials.append(material)
        if surface is not None:
            surface_maps[material.name] = surface
        if base is not None:
            base_color_maps[material.name] = base
    return PreviewInput(materials=materials, surface_maps=surface_maps,
                        base_color_maps=base_color_maps)


def load_gltf_asset(path, *, policy=None) -> Asset:
    """The parts of a glTF model (see the module doc), in the preview world (z-up, inside the
    unit sphere). Raises MeshError / InputError naming the file."""
    path = os.fspath(path)
    doc = gltf_document.load(path, policy)
    placed = meshes.load_placed(path, doc=doc, require_uvs=False)
    notes: list[str] = []
    cache: dict = {}
    materials: dict = {}
    emissives: dict = {}
    with_tangents: dict = {}
    parts = []
    for item in placed:
        if not _drawable(item.matrix):
            notes.append(f"nodes[{item.node}]: its world matrix is singular (a zero scale) or "
                         f"not finite; not drawn")
            continue
        if item.material_index not in materials:
            materials[item.material_index] = gltf_material(doc, item.material_index, cache,
                                                           notes)
            emissives[item.material_index] = gltf_emissive(doc, item.material_index, cache,
                                                           notes)
        material, surface, base = materials[item.material_index]
        emissive = emissives[item.material_index]
        mesh = item.mesh
        notes.extend(f"{mesh.name}: {note}" for note in mesh.notes)
        if any("no texture coordinates" in note for note in mesh.notes) and (
                surface is not None or base is not None):
            # nothing to sample the maps with: lit with the material's colours only
            material, surface, base = replace(material, method="blinn_phong",
                                              base_color_map=None), None, None
            emissive = None if emissive is None else (emissive[0], None)
        if material.method in NORMAL_MAPPED_METHODS and mesh.tangents is None:
            if id(mesh) not in with_tangents:  # one MikkTSpace run per primitive
                with_tangents[id(mesh)] = tangents.with_tangents(mesh)[0]
            mesh = with_tangents[id(mesh)]
        parts.append(AssetPart(mesh=mesh, material=material,
                               model=Y_UP_TO_Z_UP @ item.matrix, surface_map=surface,
                               base_color_map=base, emissive=emissive))
    if not parts:
        raise InputError("no mesh node has a world matrix that can be drawn (each is singular "
                         "or not finite)", path=path)
    if any(item.skinned for item in placed):
        notes.insert(0, "skinned meshes are drawn in their bind pose (no skinning)")
    asset = Asset(path=path, parts=parts, notes=list(dict.fromkeys(notes)))
    fit = _normalising(world_points(asset))
    for part in asset.parts:
        part.model = fit @ part.model
    return asset


def _drawable(matrix: np.ndarray) -> bool:
    """Whether a (4, 4) world matrix places a mesh visibly: finite, and its linear part
    invertible (the normal matrix is its inverse transpose; a zero scale, legal in glTF,
    flattens the mesh to nothing), also after the points are moved by it (no overflow)."""
    if not np.isfinite(matrix).all():
        return False
    with np.errstate(over="ignore", invalid="ignore"):
        determinant = np.linalg.det(matrix[:3, :3])
    return bool(np.isfinite(determinant) and determinant != 0.0)


# scenes ------------------------------------------------------------------------------------


def load_scene_asset(scene, *, surface_maps: dict | None = None) -> Asset:
    """The parts of a ``surfmaps.material.records.Scene``: each ``[[meshes]]`` entry's placement
    (``SceneMesh.matrix``) times the world matrix of every node of a mesh file
    (``meshes.load_placed``); primitives at the identity. Scene coordinates, lights and camera
    are kept. surface_maps: material name -> texels (default built from the material's files).
    """
    maps = dict(surface_maps or {})
    notes, parts = [], []
    for entry in scene.meshes:
        material = scene.materials[entry.material]
        if material.name not in maps:
            maps[material.name] = surface_map_for_material(material)
        placement = entry.matrix()
        if entry.source in PRIMITIVES:
            placed = [meshes.PlacedMesh(mesh=preview.mesh_for(entry.source), matrix=np.eye(4))]
        else:
            placed = meshes.load_placed(entry.source)
        needs = plan_module.needs(material, max(1, len(scene.lights)))
        for item in placed:
            mesh = item.mesh
            if needs.needs_tangents and mesh.tangents is None:
                mesh = tangents.with_tangents(mesh)[0]
            if item.skinned:
                notes.append("skinned meshes are drawn in their bind pose (no skinning)")
            parts.append(AssetPart(mesh=mesh, material=material,
                                   model=placement @ item.matrix,
                                   surface_map=maps[material.name]))
    return Asset(path=scene.path or "scene", parts=parts, lights=list(scene.lights),
                 camera=scene.camera, notes=list(dict.fromkeys(notes)))


# rendering ---------------------------------------------------------------------------------


def render_asset(asset: Asset, *, view: tuple[float, float] | None = None, lights=None,
                 size=preview.PICTURE_SIZE, frames: int = 1, mipmaps: bool = True, ctx=None
                 ) -> tuple[preview.RenderResult, Camera]:
    """Render every part of ``asset`` in one picture; returns (RenderResult, the camera used).

    Camera: ``view`` (elevation, azimuth) frames the asset automatically (``frame_camera``);
    without it the asset's camera, else DEFAULT_VIEW framed. lights: default the asset's, else
    ``default_lights`` placed for the view's azimuth around the framed sphere.
    """
    if not asset.parts:
        raise UsageError(f"{asset.path}: nothing to draw")
    width, height = int(size[0]), int(size[1])
    if width < 1 or height < 1:
        raise UsageError(f"size must be positive, not {size}")
    points = world_points(asset)
    camera = asset_camera(asset, view, (width, height))
    if not lights:
        if asset.lights:
            lights = asset.lights
        else:
            azimuth = (view or DEFAULT_VIEW)[1]
            centre, radius = bounding_sphere(points)
            lights = [_moved(light, centre, radius) for light in default_lights(azimuth)]
    result = preview.render_parts(
        [(p.mesh, p.material, p.model, p.surface_map, p.base_color_map, p.emissive)
         for p in asset.parts],
        camera, lights, size=(width, height), frames=frames, mipmaps=mipmaps, ctx=ctx)
    return result, camera


def asset_camera(asset: Asset, view: tuple[float, float] | None, size) -> Camera:
    """The camera ``render_asset`` uses: ``view`` (elevation, azimuth) framed on the asset,
    else the asset's camera, else DEFAULT_VIEW framed. size: (width, height) pixels."""
    if view is None and asset.camera is not None:
        return asset.camera
    elevation, azimuth = view if view is not None else DEFAULT_VIEW
    return frame_camera(world_points(asset), elevation, azimuth,
                        aspect=int(size[0]) / int(size[1]))


def _moved(light, centre: np.ndarray, radius: float):
    """A default-rig light (placed around the unit sphere) around a sphere of ``radius`` at
    ``centre`` instead."""
    r = radius if radius > 0 else 1.0
    position = tuple(float(x) for x in centre + r * np.asarray(light.position))
    return type(light)(position=position, ambient=light.ambient, diffuse=light.diffuse,
                       specular=light.specular)
