"""glTF 2.0 writer (pygltflib): .glb (one file, textures embedded) or .gltf + .bin + textures.

Per mesh one node (the scene translation) and one primitive with POSITION (with min/max), NORMAL,
TEXCOORD_0 (v flipped to glTF's v-down, docs/conventions.md) when a texture reads it, TANGENT (VEC4 float, w = ±1) only when
the material's Plan reads a normal map, and indices. Every buffer view starts on a 4-byte
boundary; attributes are not interleaved (no byteStride needed).

Materials are metallic-roughness PBR approximations of the Phong parameters (base colour =
diffuse, metallic 0, roughness from the shininess) with ``normalTexture`` = the surface map
(linear data; viewers ignore its alpha). The parallax data (method, parameters, where the height
is) go in the ``SURFMAPS_parallax`` extension on the material, the UV bounds in the same
extension on the primitive; it is listed in ``extensionsUsed`` and never in
``extensionsRequired`` (every viewer still shows a correct normal-mapped mesh), and mirrored
under ``extras`` for tools that drop unknown extensions (glTF-Transform). Schema:
docs/gltf-extension.md. References: glTF 2.0 specification, sections 3.6 (buffers), 3.7.2.1
(mesh attributes), 3.9 (materials).

A bake with KTX2 mip chains (``BakedScene.mip_chains``, surfmaps.bake.textures) gives the surface
texture a ``KHR_texture_basisu`` source (its KTX2) beside the PNG ``source`` (the fallback), and
the material a ``metallicRoughnessTexture`` that carries the roughness chain the same way
(roughnessFactor 1: the texture's G is the roughness). The extension is listed in
``extensionsUsed`` only: a viewer without it shows the PNGs, the same material at level 0.
"""

from __future__ import annotations

import base64
import json
import math
import os

import numpy as np
import pygltflib as g

from surfmaps import __version__
from surfmaps.files import formats
from surfmaps.files.atomic import atomic_path
from surfmaps.files.formats import PNG
from surfmaps.gltf.document import (
    BASISU_EXTENSION,
    CLAMP_TO_EDGE,
    LINEAR,
    LINEAR_MIPMAP_LINEAR,
    REPEAT,
)
from surfmaps.maps.pyramid import ATLAS_LAYOUT
from surfmaps.material.parameters import EXTENSION, gltf_uv_bounds, parallax_extension
from surfmaps.material.records import PARALLAX_METHODS, Material

#: glTF sampler enums.
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
FLOAT, UNSIGNED_SHORT, UNSIGNED_INT = 5126, 5123, 5125


def roughness_from_shininess(shininess: float) -> float:
    """Blinn-Phong exponent -> GGX roughness, the usual α = sqrt(2 / (n + 2)) mapping."""
    return float(min(1.0, max(0.0, math.sqrt(2.0 / (shininess + 2.0)))))


def max_pyramid_entry(relative: str, material: Material, out_dir: str, binary: bool) -> dict:
    """The extension's ``maxPyramid`` object (docs/gltf-extension.md): the max-pyramid atlas
    PNG of a maxmip material. Not a glTF texture: only our extension reads it, and the Khronos
    validator reports a texture that no core property uses (UNUSED_OBJECT). A .gltf refers to
    the file beside it, a .glb embeds it as a data URI (one file)."""
    uri = relative
    if binary:
        with open(os.path.join(out_dir, relative), "rb") as handle:
            uri = f"data:{PNG.mime_type};base64," + base64.b64encode(handle.read()).decode("ascii")
    return {"uri": uri, "mimeType": PNG.mime_type, "layout": ATLAS_LAYOUT,
            "bits": int(material.bits)}


class _Buffer:
    """One binary buffer made of 4-byte-aligned views."""

    def __init__(self):
        self.chunks: list[bytes] = []
        self.length = 0

    def add(self, data: bytes) -> tuple[int, int]:
        pad = (-self.length) % 4
        if pad:
            self.chunks.append(b"\0" * pad)
            self.length += pad
        offset = self.length
        self.chunks.append(data)
        self.length += len(data)
        return offset, len(data)

    def blob(self) -> bytes:
        data = b"".join(self.chunks)
        return data + b"\0" * ((-len(data)) % 4)


def _look_at_rotation(position, target, up) -> list[float]:
    """Quaternion (x, y, z, w) turning a glTF camera (looks down -Z, +Y up) toward target."""
    forward = np.asarray(target, np.float64) - np.asarray(position, np.float64)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(up, np.float64))
    if np.linalg.norm(right) < 1e-9:  # up parallel to the view: any perpendicular will do
        right = np.cross(forward, [1.0, 0.0, 0.0] if abs(forward[0]) < 0.9 else [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    m = np.column_stack([right, true_up, -forward])
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 0.5 / math.sqrt(trace + 1.0)
        q = [(m[2, 1] - m[1, 2]) * s, (m[0, 2] - m[2, 0]) * s, (m[1, 0] - m[0, 1]) * s, 0.25 / s]
    else:
        i = int(np.argmax([m[0, 0], m[1, 1], m[2, 2]]))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
        q[i] = 0.25 * s
        q[j] = (m[j, i] + m[i, j]) / s
        q[k] = (m[k, i] + m[i, k]) / s
    q = np.asarray(q) / np.linalg.norm(q)
    return [float(x) for x in q]


def build(baked, *, binary: bool, bin_name: str | None = None) -> tuple[g.GLTF2, bytes]:
    """The glTF document and its binary buffer for a BakedScene (surfmaps.bake.scene)."""
    scene, scene_plan = baked.scene, baked.plan
    doc = g.GLTF2(asset=g.Asset(version="2.0", generator=f"surfmaps {__version__}"))
    buffer = _Buffer()

    def view(data: bytes, target: int | None = None) -> int:
        offset, length = buffer.add(data)
        doc.bufferViews.append(g.BufferView(buffer=0, byteOffset=offset, byteLength=length,
                                            target=target))
        return len(doc.bufferViews) - 1

    def accessor(array: np.ndarray, kind: str, *, minmax=False, target=ARRAY_BUFFER,
                 component=FLOAT) -> int:
        index = view(np.ascontiguousarray(array).tobytes(), target)
        acc = g.Accessor(bufferView=index, byteOffset=0, componentType=component,
                         count=int(len(array) if array.ndim > 1 else array.size), type=kind)
        if minmax:
            acc.min = [float(x) for x in array.min(axis=0)]
            acc.max = [float(x) for x in array.max(axis=0)]
        doc.accessors.append(acc)
        return len(doc.accessors) - 1

    # Textures: one image + texture per distinct file, one sampler per edge mode.
    samplers: dict[str, int] = {}
    file_texture: dict[str, int] = {}

    def image(relative: str) -> int:
        name = os.path.splitext(os.path.basename(relative))[0]
        mime_type = formats.for_path(relative).mime_type
        if binary:
            with open(os.path.join(baked.out_dir, relative), "rb") as handle:
                entry = g.Image(name=name, mimeType=mime_type, bufferView=view(handle.read()))
        else:  # a file beside the .gltf: its suffix says what it is; KTX2 says it too
            entry = g.Image(name=name, uri=relative,
                            mimeType=mime_type if mime_type == "image/ktx2" else None)
        doc.images.append(entry)
        return len(doc.images) - 1

    def texture(relative: str, edges: str, ktx2_relative: str | None = None) -> int:
        if relative in file_texture:
            return file_texture[relative]
        if edges not in samplers:
            wrap = REPEAT if edges == "wrap" else CLAMP_TO_EDGE
            doc.samplers.append(g.Sampler(magFilter=LINEAR, minFilter=LINEAR_MIPMAP_LINEAR,
                                          wrapS=wrap, wrapT=wrap))
            samplers[edges] = len(doc.samplers) - 1
        entry = g.Texture(sampler=samplers[edges], source=image(relative),
                          name=os.path.splitext(os.path.basename(relative))[0])
        if ktx2_relative is not None:
            entry.extensions = {BASISU_EXTENSION: {"source": image(ktx2_relative)}}
        doc.textures.append(entry)
        file_texture[relative] = len(doc.textures) - 1
        return file_texture[relative]

    # Materials.
    material_index: dict[str, int] = {}
    uses_extension = uses_basisu = False
    for name, plan in scene_plan.plans.items():
        material = scene.materials[name]
        files = baked.texture_files.get(name, {})
        chains = baked.mip_chains.get(name) if "u_surface_map" in files else None
        pbr = g.PbrMetallicRoughness(baseColorFactor=[*map(float, material.diffuse), 1.0],
                                     metallicFactor=0.0,
                                     roughnessFactor=roughness_from_shininess(material.shininess))
        if chains is not None:
            pbr.roughnessFactor = 1.0
            pbr.metallicRoughnessTexture = g.TextureInfo(index=texture(
                chains.roughness_fallback, material.edges, chains.roughness))
            uses_basisu = True
        if "u_base_color_map" in files:
            pbr.baseColorTexture = g.TextureInfo(index=texture(files["u_base_color_map"],
                                                               material.edges))
        entry = g.Material(name=name, pbrMetallicRoughness=pbr)
        extras = {"surfmaps": {"method": material.method, "shininess": float(material.shininess),
                               "ambient": [float(x) for x in material.ambient],
                               "specular": [float(x) for x in material.specular],
                               # A bare flag (#define X) is written as true: pygltflib drops
                               # None values when it serialises, which lost METHOD_* flags.
                               "defines": {key: True if value is None else value
                                           for key, value in plan.defines.items()}}}
        if "u_surface_map" in files:
            surface = texture(files["u_surface_map"], material.edges,
                              chains.normal if chains is not None else None)
            entry.normalTexture = g.NormalMaterialTexture(index=surface, texCoord=0, scale=1.0)
            if material.method in PARALLAX_METHODS:
                ext = parallax_extension(material, plan, surface)
                if "u_height_pyramid" in files:
                    ext["maxPyramid"] = max_pyramid_entry(files["u_height_pyramid"],
                                                          material, baked.out_dir, binary)
                entry.extensions = {EXTENSION: ext}
                extras[EXTENSION] = json.loads(json.dumps(ext))
                uses_extension = True
        entry.extras = extras
        doc.materials.append(entry)
        material_index[name] = len(doc.materials) - 1

    # Meshes and nodes.
    for item in baked.meshes:
        mesh, plan = item.mesh, scene_plan.plans[item.material]
        positions = np.asarray(mesh.positions, np.float32)
        normals = np.asarray(mesh.normals, np.float32)
        normals = (normals / np.linalg.norm(normals, axis=1, keepdims=True)).astype(np.float32)
        uvs = np.asarray(mesh.uvs, np.float32).copy()
        uvs[:, 1] = 1.0 - uvs[:, 1]  # library v up -> glTF v down
        attributes = g.Attributes(POSITION=accessor(positions, "VEC3", minmax=True),
                                  NORMAL=accessor(normals, "VEC3"))
        if "a_uv" in plan.attributes:
            attributes.TEXCOORD_0 = accessor(uvs, "VEC2")
        if plan.needs_tangents:
            tangents = np.asarray(mesh.tangents, np.float32).copy()
            xyz = tangents[:, :3]
            tangents[:, :3] = xyz / np.linalg.norm(xyz, axis=1, keepdims=True)
            tangents[:, 3] = np.where(tangents[:, 3] < 0, -1.0, 1.0)
            attributes.TANGENT = accessor(tangents, "VEC4")
        faces = np.asarray(mesh.faces).reshape(-1)
        small = mesh.vertex_count < 65536
        indices = accessor(faces.astype(np.uint16 if small else np.uint32), "SCALAR",
                           target=ELEMENT_ARRAY_BUFFER,
                           component=UNSIGNED_SHORT if small else UNSIGNED_INT)
        primitive = g.Primitive(attributes=attributes, indices=indices, mode=4,
                                material=material_index[item.material])
        if item.uv_bounds is not None and plan.needs_uv_bounds:
            ext = {"uvBounds": gltf_uv_bounds(item.uv_bounds)}
            primitive.extensions = {EXTENSION: ext}
            primitive.extras = {EXTENSION: dict(ext)}
            uses_extension = True
        doc.meshes.append(g.Mesh(name=item.name, primitives=[primitive]))
        node = g.Node(name=item.name, mesh=len(doc.meshes) - 1)
        if any(item.translation):
            node.translation = [float(x) for x in item.translation]
        doc.nodes.append(node)

    camera = scene.camera
    doc.cameras.append(g.Camera(type="perspective", name="camera", perspective=g.Perspective(
        yfov=math.radians(camera.fov_deg), znear=0.01, zfar=1000.0)))
    doc.nodes.append(g.Node(name="camera", camera=0, translation=[float(x) for x in camera.position],
                            rotation=_look_at_rotation(camera.position, camera.target, camera.up)))
    doc.scenes.append(g.Scene(name=os.path.splitext(os.path.basename(scene.path or "scene"))[0],
                              nodes=list(range(len(doc.nodes)))))
    doc.scenes[0].extras = {"surfmaps": {
        "lights": [{"position": list(map(float, light.position)),
                    "ambient": list(map(float, light.ambient)),
                    "diffuse": list(map(float, light.diffuse)),
                    "specular": list(map(float, light.specular)),
                    "attenuation": [float(light.constant_attenuation),
                                    float(light.linear_attenuation),
                                    float(light.quadratic_attenuation)]}
                   for light in scene.lights]}}
    doc.scene = 0
    doc.extensionsUsed = [EXTENSION] * uses_extension + [BASISU_EXTENSION] * uses_basisu
    blob = buffer.blob()
    doc.buffers.append(g.Buffer(byteLength=len(blob), uri=None if binary else bin_name))
    return doc, blob


def write(baked, path: str) -> list[str]:
    """Write ``baked`` as ``path`` (.glb: binary, textures embedded; .gltf: JSON + .bin beside
    it, textures by relative URI). Returns the files written (not counting textures)."""
    path = os.fspath(path)
    binary = path.lower().endswith(".glb")
    if binary:
        doc, blob = build(baked, binary=True)
        doc.set_binary_blob(blob)
        with atomic_path(path) as temp:
            doc.save_binary(temp)
        return [path]
    bin_path = os.path.splitext(path)[0] + ".bin"
    doc, blob = build(baked, binary=False, bin_name=os.path.basename(bin_path))
    with atomic_path(bin_path) as temp:
        with open(temp, "wb") as handle:
            handle.write(blob)
    with atomic_path(path) as temp:
        with open(temp, "w", encoding="utf-8") as handle:
            handle.write(doc.to_json(indent=1))
    return [path, bin_path]
