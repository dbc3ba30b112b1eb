"""Read back an OpenSceneGraph .osgt that ``surfmaps.bake.osg`` wrote, as a whole asset to
preview (``surfmaps.render.asset_preview.Asset``).

Per Geode (``osg.summary``): the geometry (VertexArray: positions with the scene translation
already applied, NormalArray, TexCoordArrayList[0]: uv v up, the tangent at generic location 6,
DrawElementsUInt TRIANGLES), the method from the fragment program's ``METHOD_<NAME>`` define
(else ``normal`` by USE_NORMAL_MAP, else ``blinn_phong`` / ``phong`` by SPECULAR_BLINN), the
flags SOFT_SHADOWS and SILHOUETTES, every material parameter from its osg::Uniform through ``surfmaps.material.parameters``,
the edges from the surface texture's WRAP_S, the surface map (unit 0) and base colour map
(unit 1) from the files their ``FileName`` names, each resolved through the resource policy
(``surfmaps.files.resources``: inside the root, a regular file, one refusal whether or not an
outside target exists), and the lights from the ``u_light_*`` uniforms.
The root MatrixTransform (the writer's y-up → z-up turn, ``osg.Y_UP_TO_Z_UP``) is undone: the
parts come back in the scene's y-up coordinates, as a glTF of the same scene, and the light
positions (written in OSG's z-up world) are turned back with its inverse.
The file holds no camera: the preview frames the asset. Only files this writer made are
understood; anything else is an InputError naming the file.
"""

from __future__ import annotations

import os

import numpy as np

from surfmaps.bake import osg
from surfmaps.errors import InputError, SurfmapsError
from surfmaps.files import images, resources
from surfmaps.material.parameters import BY_UNIFORM
from surfmaps.material.records import (
    METHODS,
    NORMAL_MAPPED_METHODS,
    PARALLAX_METHODS,
    Material,
    PointLight,
)
from surfmaps.material.surface import as_float_map, as_rgb
from surfmaps.mesh.meshes import Mesh
from surfmaps.render.asset_preview import Asset, AssetPart

#: Generic vertex attribute location of the tangent (the writer's AttribBinding).
TANGENT_LOCATION = 6


def _numbers(values, path, what) -> np.ndarray:
    try:
        array = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{what}: values are not numbers", path=path) from None
    if not np.all(np.isfinite(array)):
        raise InputError(f"{what}: values hold NaN or Inf", path=path)
    return array


def _array(entry, key, index, width, path, name):
    arrays = entry["arrays"].get(key) or []
    if index >= len(arrays) or arrays[index] is None:
        return None
    return _numbers(arrays[index]["values"], path, f"{name}.{key}").reshape(-1, width)


def _method(defines: set[str]) -> str:
    for method in METHODS:
        if f"METHOD_{method.upper()}" in defines:
            return method
    if "USE_NORMAL_MAP" in defines:
        return "normal"
    return "blinn_phong" if "SPECULAR_BLINN" in defines else "phong"


def _material(name: str, entry: dict, path: str) -> Material:
    lines = (entry.get("program") or {}).get("shaders", {}).get("FRAGMENT", [])
    defines = {line.split()[1] for line in lines if line.startswith("#define ")
               and len(line.split()) > 1}
    material = Material(name=name, method=_method(defines))
    material.shadows = "SOFT_SHADOWS" in defines
    material.silhouettes = "SILHOUETTES" in defines
    for uniform, data in entry["uniforms"].items():
        parameter = BY_UNIFORM.get(uniform)
        if parameter is None:
            continue
        values = _numbers(data["values"], path, f"{name}.{uniform}")
        if parameter.glsl == "vec3":
            value = [float(v) for v in values[:3]]
        else:
            value = float(values[0]) if len(values) else None
            value = round(value) if parameter.glsl == "int" and value is not None else value
        try:  # the range of the one table (parameters.RANGES), as every reader checks it
            setattr(material, parameter.target, parameter.check(value))
        except ValueError as error:
            raise InputError(f"{name}.{uniform}: {error}", path=path) from None
    surface = entry["textures"].get(0) or {}
    material.edges = "wrap" if surface.get("WRAP_S") in (None, "REPEAT") else "clamp"
    return material


def _lights(entry: dict, path: str, to_scene: np.ndarray) -> list[PointLight] | None:
    """The lights of a Geode's uniforms; ``to_scene`` (4, 4) row-vector matrix from the file's
    world to scene coordinates (the inverse of its root transform)."""
    uniforms = entry["uniforms"]
    if "u_light_position" not in uniforms:
        return None
    count = len(_numbers(uniforms["u_light_position"]["values"], path, "lights")) // 3

    def get(key, default):
        if key not in uniforms:
            return np.tile(default, (count, 1))
        return _numbers(uniforms[key]["values"], path, key).reshape(-1, 3)[:count]

    position = get("u_light_position", None)
    position = np.column_stack([position, np.ones(len(position))]) @ to_scene
    if not np.all(np.isfinite(position)) or np.any(np.abs(position[:, 3] - 1) > 1e-9):
        raise InputError("the root transform is not affine", path=path)
    position = position[:, :3]
    ambient = get("u_light_ambient", (0.1, 0.1, 0.1))
    diffuse = get("u_light_diffuse", (1.0, 1.0, 1.0))
    specular = get("u_light_specular", (1.0, 1.0, 1.0))
    attenuation = get("u_light_attenuation", (1.0, 0.0, 0.0))
    return [PointLight(position=tuple(position[i]), ambient=tuple(ambient[i]),
                       diffuse=tuple(diffuse[i]), specular=tuple(specular[i]),
                       constant_attenuation=float(attenuation[i][0]),
                       linear_attenuation=float(attenuation[i][1]),
                       quadratic_attenuation=float(attenuation[i][2]))
            for i in range(count)]


def load_osgt_asset(path: str | os.PathLike,
                    policy: resources.ResourcePolicy | None = None) -> Asset:
    """The parts of a surfmaps .osgt (see the module doc), in scene coordinates, with the
    file's lights and no camera. policy: the surfmaps.files.resources.ResourcePolicy its
    texture files must satisfy (default ``resources.policy_for(path)``). Raises InputError
    (ResourceError for a refused texture) naming the file."""
    path = os.fspath(path)
    policy = policy or resources.policy_for(path)
    try:
        text = resources.read_bytes(path, name=path).decode("utf-8")
        geodes = osg.summary(text)
        matrix = osg.root_matrix(text)
        if abs(np.linalg.det(matrix[:3, :3])) < 1e-12:
            raise ValueError("the root Matrix is singular")
        to_scene = np.linalg.inv(matrix)
    except SurfmapsError:
        raise
    except (UnicodeDecodeError, ValueError, KeyError, IndexError, TypeError) as error:
        raise InputError(f"cannot read .osgt: {type(error).__name__}: {error}",
                         path=path) from None
    parts, lights, maps = [], None, {}
    for name, entry in geodes.items():
        positions = _array(entry, "VertexArray", 0, 3, path, name)
        if positions is None or not entry.get("primitives"):
            continue
        faces = np.concatenate([_numbers(p["indices"], path, f"{name}.indices")
                                for p in entry["primitives"] if p["mode"] == "TRIANGLES"]
                               ).reshape(-1, 3).astype(np.int32)
        if len(faces) and (faces.min() < 0 or faces.max() >= len(positions)):
            raise InputError(f"{name}: triangle indices out of range", path=path)
        tangents = _array(entry, "VertexAttribArrayList", TANGENT_LOCATION, 4, path, name)
        normals = _array(entry, "NormalArray", 0, 3, path, name)
        uvs = _array(entry, "TexCoordArrayList", 0, 2, path, name)
        for what, array, width in (("normals", normals, 3), ("uvs", uvs, 2),
                                   ("tangents", tangents, 4)):
            if (array is None and what != "tangents") or (
                    array is not None and array.shape != (len(positions), width)):
                raise InputError(f"{name}: {what} missing or not one per vertex", path=path)
        mesh = Mesh(positions=positions.astype(np.float32), normals=normals.astype(np.float32),
                    uvs=uvs.astype(np.float32),
                    faces=faces, name=f"{os.path.basename(path)}:{name}",
                    tangents=None if tangents is None else tangents.astype(np.float32))
        material = _material(name, entry, path)
        surface = base = None
        for unit, texture in entry["textures"].items():
            file = texture.get("file")
            if file is None:
                continue
            resolved = os.fspath(resources.resolve(
                policy, path, file.strip('"'), what=f"{name}: texture unit {unit} FileName",
                is_uri=False))
            if resolved not in maps:
                maps[resolved] = images.read_image(resolved).pixels
            if unit == 0 and material.method in NORMAL_MAPPED_METHODS:
                surface = as_float_map(maps[resolved])
                if material.method not in PARALLAX_METHODS:
                    surface = np.ascontiguousarray(surface[..., :3])
            elif unit == 1:
                base = as_rgb(maps[resolved])
                material.base_color_map = resolved
        if material.method in NORMAL_MAPPED_METHODS and (surface is None or tangents is None):
            raise InputError(f"{name}: method {material.method} without its surface texture or "
                             f"tangents", path=path)
        lights = lights or _lights(entry, path, to_scene)
        parts.append(AssetPart(mesh=mesh, material=material, model=np.eye(4),
                               surface_map=surface, base_color_map=base))
    if not parts:
        raise InputError("no surfmaps geometry in the file", path=path)
    return Asset(path=path, parts=parts, lights=lights, camera=None)
