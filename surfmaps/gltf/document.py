"""A glTF 2.0 document that is edited, not rebuilt (issue 13.1, 16.1, 16.5).

``load`` reads a .glb or .gltf into ``GltfDocument``: the JSON exactly as parsed (a plain dict,
so every property — extras, unknown extensions, key order, values left at their defaults — is
written back as it was) plus the bytes of every buffer. pygltflib's typed model is not used for
the document because its round trip is not faithful: it writes defaults the file did not have
(``texCoord: 0``, ``alphaMode``, ``scale``, factors …) and drops what its classes do not know.
The GLB container is parsed here, strictly (magic, version, lengths, chunk order).

Every reference goes through ``surfmaps.files.resources`` (the one resource policy): buffer and image
URIs must resolve to regular files inside the root; ``data:`` URIs are size-checked before they
are decoded. Nothing is fetched by pygltflib or any other loader.

The document is checked against the glTF 2.0 rules a reader relies on (``validate``):
``extensionsRequired`` ⊆ ``SUPPORTED_EXTENSIONS``; Draco and meshopt compression refused (their
data cannot be edited faithfully); buffer views inside their buffers, byteStride in 4..252, a
multiple of 4 and ≥ the element it strides over; accessors with a valid componentType/type,
aligned offsets and every element inside their buffer view; sparse accessors in range; index
accessors unsigned byte/short/int scalars; the attributes of a primitive of one count.
Malformed input raises MeshError (or ResourceError for references) naming the file, one line.

Edits: ``read_accessor`` (numpy, sparse applied, normalised integers as float32 on request),
``add_accessor`` (new data appended to the document's new-data area), ``set_accessor`` (replace
an accessor in its slot, so every reference to the index stays valid) live with the
``GltfDocument`` record in ``surfmaps.gltf.accessors`` and are re-exported here. ``save`` (in
``surfmaps.gltf.save``) writes .glb or .gltf (+ one .bin, external images copied beside it or
kept where they are) atomically: every file is first written to a temporary file in its target
folder, and only when all of them are complete are they renamed into place (the .gltf last).
"""

from __future__ import annotations

import json
import os
import struct

import numpy as np

from surfmaps.errors import MeshError
from surfmaps.files import resources
from surfmaps.gltf.accessors import (
    COMPONENT_DTYPES,
    COMPONENT_NAMES,
    FLOAT,
    INDEX_COMPONENTS,
    TYPE_SHAPES,
    UNSIGNED_INT,
    GltfDocument,
    _append_view,
    _view_bytes,
    element_size,
    read_accessor,
)

MODE_NAMES = {0: "POINTS", 1: "LINES", 2: "LINE_LOOP", 3: "LINE_STRIP", 4: "TRIANGLES",
              5: "TRIANGLE_STRIP", 6: "TRIANGLE_FAN"}

#: Extensions whose data this layer keeps faithfully when it edits (their JSON is carried
#: verbatim and none of them changes how vertex data is stored, except KHR_mesh_quantization,
#: whose integer attributes ``read_accessor`` reads). A file that *requires* anything else is
#: refused, as the glTF spec asks of a loader.
SUPPORTED_EXTENSIONS = frozenset({
    "KHR_texture_transform", "KHR_mesh_quantization", "KHR_texture_basisu", "EXT_texture_webp",
    "EXT_texture_avif", "KHR_lights_punctual", "KHR_materials_unlit", "KHR_materials_emissive_strength",
    "KHR_materials_clearcoat", "KHR_materials_ior", "KHR_materials_sheen",
    "KHR_materials_specular", "KHR_materials_transmission", "KHR_materials_volume",
    "KHR_materials_iridescence", "KHR_materials_anisotropy", "KHR_materials_dispersion",
    "KHR_materials_variants", "KHR_xmp_json_ld", "SURFMAPS_parallax",
})
#: Compressed geometry: refused wherever it appears (its accessors hold no plain data).
COMPRESSION_EXTENSIONS = frozenset({"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                                    "KHR_meshopt_compression"})

_JSON_CHUNK, _BIN_CHUNK = 0x4E4F534A, 0x004E4942

#: glTF sampler values (glTF 2.0 spec 5.26: the OpenGL enums).
REPEAT, CLAMP_TO_EDGE, LINEAR, LINEAR_MIPMAP_LINEAR = 10497, 33071, 9729, 9987
#: The Khronos extension that gives a texture a KTX2 (Basis Universal) source beside or
#: instead of its PNG/JPEG ``source``.
BASISU_EXTENSION = "KHR_texture_basisu"


# ------------------------------------------------------------------------------------------
# loading and checking


def load(path: str | os.PathLike, policy: resources.ResourcePolicy | None = None) -> GltfDocument:
    """Read and check a .glb/.gltf file; references resolved through ``policy`` (default
    ``resources.policy_for(path)``). Raises MeshError / ResourceError naming the file."""
    path = os.fspath(path)
    policy = policy or resources.policy_for(path)
    data = resources.read_bytes(path)
    blob = None
    if data[:4] == b"glTF":
        text, blob = _parse_glb(data, path)
    else:
        text = data
    try:
        document = json.loads(text.decode("utf-8"), parse_constant=_no_constant)
    except (UnicodeDecodeError, ValueError, RecursionError) as error:
        # The position only: never echo the file's text (it may not be ours to show).
        where = f" at line {error.lineno} column {error.colno}" if hasattr(error, "lineno") else ""
        raise MeshError(f"cannot read mesh: not a glTF file (invalid JSON{where})", path=path) from None
    if not isinstance(document, dict):
        raise MeshError("not a glTF file (the JSON is not an object)", path=path)
    asset = document.get("asset")
    version = str(asset.get("version", "")) if isinstance(asset, dict) else ""
    if not version.startswith("2."):
        raise MeshError(f"not a glTF 2.0 file (asset.version {version[:10]!r})", path=path)
    doc = GltfDocument(path=path, json=document, buffers=[], policy=policy)
    try:
        _check_extensions(doc)
        doc.buffers = [_buffer_bytes(doc, index, entry, blob)
                       for index, entry in enumerate(doc.items("buffers"))]
        validate(doc)
        _check_images(doc)
    except (TypeError, AttributeError, KeyError, IndexError, ValueError) as error:
        # A property of the wrong JSON type somewhere the checks above did not expect it.
        raise MeshError(f"malformed glTF document ({type(error).__name__} while checking it)",
                        path=path) from None
    return doc


def _check_images(doc: GltfDocument) -> None:
    path, policy = doc.path, doc.policy
    for index, image in enumerate(doc.items("images")):
        uri = image.get("uri")
        if isinstance(uri, str) and uri.startswith("data:"):
            resources.check_data_uri(uri, referring_file=path, what=f"images[{index}].uri")
        elif uri is not None:
            doc.image_files[index] = resources.resolve(policy, path, uri, what=f"images[{index}].uri")
        else:
            _view(doc, image.get("bufferView"), f"images[{index}]")


def _no_constant(name):
    raise ValueError(f"{name} is not JSON")


def _parse_glb(data: bytes, path: str) -> tuple[bytes, bytes | None]:
    """(JSON chunk, BIN chunk or None) of a GLB container, every length checked."""
    if len(data) < 20:
        raise MeshError("truncated GLB (shorter than its header)", path=path)
    magic, version, length = struct.unpack_from("<III", data, 0)
    if version != 2:
        raise MeshError(f"GLB version {version} (only 2 is glTF 2.0)", path=path)
    if length != len(data):
        raise MeshError(f"GLB header says {length} bytes, the file has {len(data)}", path=path)
    offset, chunks = 12, []
    while offset < length:
        if offset + 8 > length:
            raise MeshError("truncated GLB chunk header", path=path)
        size, kind = struct.unpack_from("<II", data, offset)
        if offset + 8 + size > length:
            raise MeshError("a GLB chunk runs past the end of the file", path=path)
        chunks.append((kind, data[offset + 8:offset + 8 + size]))
        offset += 8 + size + (-size % 4 if offset + 8 + size < length else 0)
    if not chunks or chunks[0][0] != _JSON_CHUNK:
        raise MeshError("GLB does not start with a JSON chunk", path=path)
    binary = [payload for kind, payload in chunks[1:] if kind == _BIN_CHUNK]
    if len(binary) > 1 or (binary and chunks[1][0] != _BIN_CHUNK):
        raise MeshError("GLB must hold at most one BIN chunk, right after the JSON", path=path)
    return chunks[0][1], (binary[0] if binary else None)


def _check_extensions(doc: GltfDocument) -> None:
    used = doc.json.get("extensionsUsed") or []
    required = doc.json.get("extensionsRequired") or []
    if not isinstance(used, list) or not isinstance(required, list):
        raise doc.fail("extensionsUsed/extensionsRequired must be arrays")
    compressed = sorted(set(map(str, used)) & COMPRESSION_EXTENSIONS)
    for mesh in doc.items("meshes"):
        for prim in (mesh or {}).get("primitives") or []:
            compressed += sorted(set((prim or {}).get("extensions") or {}) & COMPRESSION_EXTENSIONS)
    for view in doc.items("bufferViews"):
        compressed += sorted(set((view or {}).get("extensions") or {}) & COMPRESSION_EXTENSIONS)
    if compressed:
        raise doc.fail(f"{compressed[0]} compressed data is not supported: it cannot be edited "
                       "faithfully (decompress it first, e.g. gltf-transform copy)")
    unknown = sorted(set(map(str, required)) - SUPPORTED_EXTENSIONS)
    if unknown:
        raise doc.fail(f"requires extension {', '.join(unknown)}, which surfmaps does not "
                       "support (glTF readers must refuse a file whose required extension "
                       "they do not know)")


def _buffer_bytes(doc: GltfDocument, index: int, entry, blob: bytes | None) -> bytes:
    what = f"buffers[{index}]"
    if not isinstance(entry, dict):
        raise doc.fail(f"{what} is not an object")
    length = entry.get("byteLength")
    if not _count(length):
        raise doc.fail(f"{what}.byteLength must be a positive integer")
    uri = entry.get("uri")
    if uri is None:
        if index != 0 or blob is None:
            raise doc.fail(f"{what} has no uri and is not the GLB's binary chunk")
        data = blob
    elif isinstance(uri, str) and uri.startswith("data:"):
        _, data = resources.check_data_uri(uri, referring_file=doc.path, what=f"{what}.uri")
    else:
        resolved = resources.resolve(doc.policy, doc.path, uri, what=f"{what}.uri")
        data = resources.read_bytes(resolved, name=doc.path)
    if len(data) < length:
        raise doc.fail(f"{what} holds {len(data)} bytes, byteLength says {length}")
    return bytes(data[:length])


def _count(value, minimum: int = 1) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= minimum


def validate(doc: GltfDocument) -> None:
    """Check buffer views, accessors and primitives against the glTF 2.0 rules (see module)."""
    views = doc.items("bufferViews")
    for index, view in enumerate(views):
        what = f"bufferViews[{index}]"
        buffer = view.get("buffer") if isinstance(view, dict) else None
        if not _count(buffer, 0) or buffer >= len(doc.buffers):
            raise doc.fail(f"{what}.buffer does not name a buffer")
        offset, length = view.get("byteOffset", 0), view.get("byteLength")
        if not _count(offset, 0) or not _count(length):
            raise doc.fail(f"{what}: byteOffset/byteLength must be non-negative integers")
        if offset + length > len(doc.buffers[buffer]):
            raise doc.fail(f"{what} ends at byte {offset + length}, past the end of buffers[{buffer}] "
                           f"({len(doc.buffers[buffer])} bytes)")
        stride = view.get("byteStride")
        if stride is not None and (not _count(stride, 4) or stride > 252 or stride % 4):
            raise doc.fail(f"{what}.byteStride {stride} must be a multiple of 4 in 4..252")
    for index in range(len(doc.items("accessors"))):
        _check_accessor(doc, index)
    for key in ("meshes", "nodes", "materials", "textures", "images", "animations", "skins"):
        if key in doc.json and (not isinstance(doc.json[key], list)
                                or len(_entries(doc.json[key])) != len(doc.json[key])):
            raise doc.fail(f"{key} must be an array of objects")
    for m, mesh in enumerate(doc.items("meshes")):
        prims = mesh.get("primitives")
        if not isinstance(prims, list) or not prims:
            raise doc.fail(f"meshes[{m}].primitives must be a non-empty array")
        for p, prim in enumerate(prims):
            _check_primitive(doc, f"meshes[{m}].primitives[{p}]", prim)
    _check_scene_graph(doc)
    for index, material in enumerate(doc.items("materials")):
        _check_material_textures(doc, f"materials[{index}]", material)


def _index_of(doc: GltfDocument, value, key: str, what: str) -> None:
    """``value`` must index an entry of the document's ``key`` array (MeshError naming what)."""
    if not _count(value, 0) or value >= len(doc.items(key)):
        raise doc.fail(f"{what} {_shown(value)} does not name one of the {len(doc.items(key))} "
                       f"{key}")


def _shown(value) -> str:
    text = json.dumps(value)
    return text if len(text) <= 20 else text[:20] + "…"


#: Node properties that hold a fixed number of finite numbers (glTF 2.0, 5.25).
_NODE_NUMBERS = {"matrix": 16, "translation": 3, "rotation": 4, "scale": 3}


def _check_scene_graph(doc: GltfDocument) -> None:
    """``scene`` names a scene; ``scenes`` is an array of objects whose ``nodes`` name nodes;
    every node's ``mesh``, ``skin``, ``camera`` and ``children`` name entries that exist, and
    its ``matrix`` / ``translation`` / ``rotation`` / ``scale`` are 16 / 3 / 4 / 3 finite
    numbers. (Cycles and nodes with two parents: surfmaps.mesh.scene_graph.world_matrices.)"""
    scenes = doc.json.get("scenes", [])
    if not isinstance(scenes, list) or len(_entries(scenes)) != len(scenes):
        raise doc.fail("scenes must be an array of objects")
    if "scene" in doc.json:
        _index_of(doc, doc.json["scene"], "scenes", "scene")
    for index, scene in enumerate(scenes):
        roots = scene.get("nodes", [])
        if not isinstance(roots, list):
            raise doc.fail(f"scenes[{index}].nodes must be an array of node indices")
        for root in roots:
            _index_of(doc, root, "nodes", f"scenes[{index}].nodes:")
    for index, node in enumerate(doc.items("nodes")):
        what = f"nodes[{index}]"
        for key, target in (("mesh", "meshes"), ("skin", "skins"), ("camera", "cameras")):
            if key in node:
                _index_of(doc, node[key], target, f"{what}.{key}")
        children = node.get("children", [])
        if not isinstance(children, list):
            raise doc.fail(f"{what}.children must be an array of node indices")
        for child in children:
            _index_of(doc, child, "nodes", f"{what}.children:")
        for key, length in _NODE_NUMBERS.items():
            if key not in node:
                continue
            value = node[key]
            if not (isinstance(value, list) and len(value) == length
                    and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                            and np.isfinite(v) for v in value)):
                raise doc.fail(f"{what}.{key} must be {length} finite numbers")


#: A material's textureInfo properties (glTF 2.0, 5.19, 5.22): key path -> name in messages.
_TEXTURE_INFOS = (("normalTexture",), ("occlusionTexture",), ("emissiveTexture",),
                  ("pbrMetallicRoughness", "baseColorTexture"),
                  ("pbrMetallicRoughness", "metallicRoughnessTexture"))


def _check_material_textures(doc: GltfDocument, what: str, material: dict) -> None:
    """``pbrMetallicRoughness`` is an object, and each textureInfo of the material is an object
    whose ``index`` names a texture and whose ``texCoord`` is a non-negative integer."""
    if not isinstance(material.get("pbrMetallicRoughness", {}), dict):
        raise doc.fail(f"{what}.pbrMetallicRoughness must be an object")
    for path in _TEXTURE_INFOS:
        holder, name = material, ".".join(path)
        for key in path[:-1]:
            holder = holder.get(key, {})
        if path[-1] not in holder:
            continue
        info = holder[path[-1]]
        if not isinstance(info, dict):
            raise doc.fail(f"{what}.{name} must be an object")
        _index_of(doc, info.get("index"), "textures", f"{what}.{name}.index")
        if not _count(info.get("texCoord", 0), 0):
            raise doc.fail(f"{what}.{name}.texCoord must be a non-negative integer")


def _check_accessor(doc: GltfDocument, index: int) -> None:
    what = f"accessors[{index}]"
    accessor = doc.items("accessors")[index]
    if not isinstance(accessor, dict):
        raise doc.fail(f"{what} is not an object")
    component, kind, count = accessor.get("componentType"), accessor.get("type"), accessor.get("count")
    if component not in COMPONENT_DTYPES:
        raise doc.fail(f"{what}.componentType {component!r} is not a glTF component type")
    if kind not in TYPE_SHAPES:
        raise doc.fail(f"{what}.type {kind!r} is not a glTF accessor type")
    if not _count(count):
        raise doc.fail(f"{what}.count must be a positive integer")
    if accessor.get("normalized") and component in (FLOAT, UNSIGNED_INT):
        raise doc.fail(f"{what}: normalized {COMPONENT_NAMES[component]} is not allowed")
    itemsize = np.dtype(COMPONENT_DTYPES[component]).itemsize
    size = element_size(accessor)
    if "bufferView" in accessor:
        view = _view(doc, accessor["bufferView"], what)
        offset = accessor.get("byteOffset", 0)
        if not _count(offset, 0) or (offset + view.get("byteOffset", 0)) % itemsize:
            raise doc.fail(f"{what}.byteOffset must be a non-negative multiple of {itemsize}")
        stride = view.get("byteStride") or size
        if stride < size:
            raise doc.fail(f"{what}: byteStride {stride} of bufferViews[{accessor['bufferView']}] "
                           f"is smaller than one {kind} of {COMPONENT_NAMES[component]} ({size} bytes)")
        end = offset + stride * (count - 1) + size
        if end > view["byteLength"]:
            raise doc.fail(f"{what} reads {end} bytes of bufferViews[{accessor['bufferView']}], "
                           f"which holds {view['byteLength']}")
    elif "byteOffset" in accessor:
        raise doc.fail(f"{what} has a byteOffset but no bufferView")
    elif count * size > resources.MAX_RESOURCE_BYTES:  # all zeros (or sparse): made in memory
        raise doc.fail(f"{what}: {count} elements without a bufferView would take {count * size} "
                       f"bytes, more than the {resources.MAX_RESOURCE_BYTES} allowed")
    sparse = accessor.get("sparse")
    if sparse is not None:
        sparse_count = sparse.get("count") if isinstance(sparse, dict) else None
        if not _count(sparse_count) or sparse_count > count:
            raise doc.fail(f"{what}.sparse.count must be 1..{count}")
        for part, part_size in (("indices", None), ("values", size)):
            block = sparse.get(part)
            if not isinstance(block, dict):
                raise doc.fail(f"{what}.sparse.{part} is missing")
            if part == "indices":
                if block.get("componentType") not in INDEX_COMPONENTS:
                    raise doc.fail(f"{what}.sparse.indices.componentType must be unsigned byte, "
                                   "short or int")
                part_size = np.dtype(COMPONENT_DTYPES[block["componentType"]]).itemsize
            view = _view(doc, block.get("bufferView"), f"{what}.sparse.{part}")
            offset = block.get("byteOffset", 0)
            if not _count(offset, 0) or offset + part_size * sparse_count > view["byteLength"]:
                raise doc.fail(f"{what}.sparse.{part} reads past the end of its buffer view")


def _view(doc: GltfDocument, index, what: str) -> dict:
    views = doc.items("bufferViews")
    if not _count(index, 0) or index >= len(views):
        raise doc.fail(f"{what}.bufferView does not name a buffer view")
    return views[index]


def _accessor_index(doc: GltfDocument, index, what: str) -> int:
    if not _count(index, 0) or index >= len(doc.items("accessors")):
        raise doc.fail(f"{what} does not name an accessor")
    return index


def _check_primitive(doc: GltfDocument, what: str, prim) -> None:
    if not isinstance(prim, dict) or not isinstance(prim.get("attributes"), dict):
        raise doc.fail(f"{what} has no attributes")
    mode = prim.get("mode", 4)
    if mode not in MODE_NAMES:
        raise doc.fail(f"{what}.mode {mode!r} is not a glTF primitive mode")
    counts = {}
    for name, index in prim["attributes"].items():
        counts[name] = doc.items("accessors")[_accessor_index(doc, index, f"{what}.attributes.{name}")]["count"]
    if len(set(counts.values())) > 1:
        raise doc.fail(f"{what}: its attributes have different counts "
                       f"({', '.join(f'{k} {v}' for k, v in sorted(counts.items()))})")
    for t, target in enumerate(prim.get("targets") or []):
        for name, index in (target or {}).items():
            _accessor_index(doc, index, f"{what}.targets[{t}].{name}")
    if "indices" in prim:
        accessor = doc.items("accessors")[_accessor_index(doc, prim["indices"], f"{what}.indices")]
        component = accessor["componentType"]
        if component not in INDEX_COMPONENTS or accessor["type"] != "SCALAR" or accessor.get("normalized"):
            raise doc.fail(f"{what}.indices: accessors[{prim['indices']}] is "
                           f"{accessor['type']} {COMPONENT_NAMES.get(component, component)}; indices "
                           "must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT")
    material = prim.get("material")
    if material is not None and (not _count(material, 0) or material >= len(doc.items("materials"))):
        raise doc.fail(f"{what}.material does not name a material")


# ------------------------------------------------------------------------------------------
# images, textures and extensions (accessors: surfmaps.gltf.accessors)


def image_bytes(doc: GltfDocument, index: int) -> bytes:
    """The encoded bytes of image ``index`` (PNG, JPEG …, never decoded here): from its buffer
    view, its data: URI (size-checked) or its file (resolved through the policy at load)."""
    image = doc.items("images")[index]
    if index in doc.image_files:
        return resources.read_bytes(doc.image_files[index], name=doc.path)
    uri = image.get("uri")
    if isinstance(uri, str):
        return resources.check_data_uri(uri, referring_file=doc.path, what=f"images[{index}].uri")[1]
    view = image.get("bufferView")
    _view(doc, view, f"images[{index}]")  # checks the index
    return bytes(_view_bytes(doc, view))


def add_image(doc: GltfDocument, data: bytes, mime_type: str, *, name: str | None = None) -> int:
    """Embed encoded image bytes (PNG, JPEG …, stored unchanged) as a new image in a buffer
    view; returns its index. A .gltf output keeps it in its .bin."""
    image = {"bufferView": _append_view(doc, bytes(data), None), "mimeType": mime_type}
    if name:
        image["name"] = name
    doc.json.setdefault("images", []).append(image)
    return len(doc.json["images"]) - 1


def add_texture(doc: GltfDocument, image: int, sampler: dict | None = None) -> int:
    """A new texture of ``image``, with a new sampler when ``sampler`` (a glTF sampler dict) is
    given; returns the texture index."""
    texture = {"source": image}
    if sampler is not None:
        doc.json.setdefault("samplers", []).append(dict(sampler))
        texture["sampler"] = len(doc.json["samplers"]) - 1
    doc.json.setdefault("textures", []).append(texture)
    return len(doc.json["textures"]) - 1


def set_normal_texture(doc: GltfDocument, material: int, texture: int, *, tex_coord: int = 0,
                       scale: float | None = None) -> None:
    """Add or replace ``materials[material].normalTexture``; every other property of the
    material stays as it was. The replaced texture, if any, is left in the document."""
    info = {"index": texture}
    if tex_coord:
        info["texCoord"] = tex_coord
    if scale is not None:
        info["scale"] = float(scale)
    doc.json["materials"][material]["normalTexture"] = info


def set_extension(doc: GltfDocument, owner: dict, name: str, value: dict, *,
                  required: bool = False) -> None:
    """Add or replace extension ``name`` on ``owner`` (a material, texture info, node … dict of
    ``doc``) and list it in ``extensionsUsed`` (and ``extensionsRequired`` if ``required``)."""
    extensions = owner.get("extensions")
    if not isinstance(extensions, dict):
        extensions = owner["extensions"] = {}
    extensions[name] = value
    for key, wanted in (("extensionsUsed", True), ("extensionsRequired", required)):
        if wanted and name not in doc.json.setdefault(key, []):
            doc.json[key].append(name)


def _entries(value) -> list[dict]:
    """The object entries of a JSON array (anything else yields nothing)."""
    return [v for v in value if isinstance(v, dict)] if isinstance(value, list) else []


def accessor_references(doc: GltfDocument) -> dict[int, int]:
    """How many places name each accessor: primitive attributes, indices and morph targets,
    animation samplers, skins and EXT_mesh_gpu_instancing node attributes."""
    counts: dict[int, int] = {}

    def note(index):
        if isinstance(index, int):
            counts[index] = counts.get(index, 0) + 1

    for mesh in _entries(doc.items("meshes")):
        for prim in _entries(mesh.get("primitives")):
            for index in list(prim["attributes"].values()) + [prim.get("indices")]:
                note(index)
            for target in _entries(prim.get("targets")):
                for index in target.values():
                    note(index)
    for animation in _entries(doc.items("animations")):
        for sampler in _entries(animation.get("samplers")):
            note(sampler.get("input"))
            note(sampler.get("output"))
    for skin in _entries(doc.items("skins")):
        note(skin.get("inverseBindMatrices"))
    for node in _entries(doc.items("nodes")):
        extensions = node.get("extensions")
        instancing = extensions.get("EXT_mesh_gpu_instancing") if isinstance(extensions, dict) else None
        attributes = instancing.get("attributes") if isinstance(instancing, dict) else None
        for index in (attributes.values() if isinstance(attributes, dict) else ()):
            note(index)
    return counts


# ------------------------------------------------------------------------------------------
# primitives


def primitives(doc: GltfDocument):
    """Every primitive: yields (mesh index, primitive index, label, primitive dict); the label
    is ``meshes[m].primitives[p]`` plus the mesh name when it has one."""
    for m, mesh in enumerate(doc.items("meshes")):
        for p, prim in enumerate(mesh.get("primitives") or []):
            name = mesh.get("name")
            label = f"meshes[{m}].primitives[{p}]" + (f" ({name})" if name else "")
            yield m, p, label, prim


def triangles(indices: np.ndarray, mode: int) -> np.ndarray:
    """(F,3) int64 triangles from a glTF index list: TRIANGLES, TRIANGLE_STRIP (every other
    triangle flipped to keep the winding) or TRIANGLE_FAN; a trailing partial triangle is dropped."""
    indices = np.asarray(indices, np.int64)
    if mode == 4:
        usable = len(indices) - len(indices) % 3
        return indices[:usable].reshape(-1, 3)
    if len(indices) < 3:
        return np.zeros((0, 3), np.int64)
    k = np.arange(len(indices) - 2)
    if mode == 5:
        even = k % 2 == 0
        b = np.where(even, indices[k + 1], indices[k + 2])
        c = np.where(even, indices[k + 2], indices[k + 1])
        return np.stack([indices[k], b, c], -1)
    return np.stack([np.full(len(k), indices[0]), indices[k + 1], indices[k + 2]], -1)


def primitive_faces(doc: GltfDocument, prim: dict, label: str) -> np.ndarray:
    """The (F,3) int64 triangles of a triangle-mode primitive, every index checked against the
    vertex count (MeshError naming the primitive otherwise)."""
    count = doc.items("accessors")[prim["attributes"]["POSITION"]]["count"]
    if "indices" in prim:
        indices = read_accessor(doc, prim["indices"]).ravel().astype(np.int64)
        if indices.size and indices.max() >= count:
            raise doc.fail(f"{label}: index {int(indices.max())} out of range (its attributes "
                           f"hold {count} vertices)")
    else:
        indices = np.arange(count, dtype=np.int64)
    return triangles(indices, prim.get("mode", 4))
