"""Small glTF files built in code for the document, tangent and hostile-input tests."""

from __future__ import annotations

import json
import struct

import numpy as np

_TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4"}
_COMPONENTS = {np.dtype(np.float32): 5126, np.dtype(np.uint32): 5125, np.dtype(np.uint16): 5123,
               np.dtype(np.uint8): 5121}


def grid(n: int = 3, size: float = 2.0):
    """A flat (n+1)² vertex grid in the z = 0 plane, normals +Z, glTF UVs (x, 1 − y)/size:
    positions (V,3), normals (V,3), uvs_gltf (V,2) float32 and indices (F·3,) uint32."""
    y, x = np.mgrid[0:n + 1, 0:n + 1].astype(np.float32) * (size / n)
    positions = np.stack([x.ravel(), y.ravel(), np.zeros(x.size, np.float32)], -1)
    normals = np.tile(np.float32([0, 0, 1]), (len(positions), 1))
    uvs = np.stack([positions[:, 0] / size, 1 - positions[:, 1] / size], -1).astype(np.float32)
    quads = []
    for r in range(n):
        for c in range(n):
            a = r * (n + 1) + c
            quads += [a, a + 1, a + n + 2, a, a + n + 2, a + n + 1]
    return positions, normals, uvs, np.array(quads, np.uint32)


def build(primitives, *, materials=None, extra=None):
    """A glTF document and its one buffer. primitives: list of dicts with ``attributes``
    (name -> array), optional ``indices`` (array), ``targets`` (list of name -> array),
    ``material`` (int), ``mode``. Returns
    (document dict, bytes); buffers[0] has no uri yet."""
    blob = bytearray()
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [{"mesh": 0}], "meshes": [{"primitives": []}], "accessors": [],
           "bufferViews": [], "buffers": []}

    def accessor(array, target):
        array = np.ascontiguousarray(array)
        blob.extend(b"\0" * (-len(blob) % 4))
        doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob),
                                   "byteLength": array.nbytes, "target": target})
        blob.extend(array.tobytes())
        width = 1 if array.ndim == 1 else array.shape[1]
        entry = {"bufferView": len(doc["bufferViews"]) - 1,
                 "componentType": _COMPONENTS[array.dtype], "count": len(array),
                 "type": _TYPES[width]}
        if target == 34962 and width == 3:
            entry["min"] = array.min(axis=0).tolist()
            entry["max"] = array.max(axis=0).tolist()
        doc["accessors"].append(entry)
        return len(doc["accessors"]) - 1

    for prim in primitives:
        out = {"attributes": {k: accessor(v, 34962) for k, v in prim["attributes"].items()}}
        if "indices" in prim:
            out["indices"] = accessor(prim["indices"], 34963)
        if "targets" in prim:
            out["targets"] = [{k: accessor(v, 34962) for k, v in t.items()} for t in prim["targets"]]
        for key in ("material", "mode"):
            if key in prim:
                out[key] = prim[key]
        doc["meshes"][0]["primitives"].append(out)
    if materials:
        doc["materials"] = materials
    doc["buffers"].append({"byteLength": len(blob)})
    doc.update(extra or {})
    return doc, bytes(blob)


def write_gltf(folder, name, doc, blob, bin_uri="data.bin"):
    """Write ``name`` (.gltf) and its buffer file ``bin_uri`` into folder; returns the path."""
    doc = json.loads(json.dumps(doc))
    doc["buffers"][0]["uri"] = bin_uri
    (folder / bin_uri).write_bytes(blob)
    path = folder / name
    path.write_text(json.dumps(doc))
    return path


def write_glb(path, doc, blob):
    """Write a .glb with one BIN chunk; returns the path."""
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    blob = bytes(blob) + b"\0" * (-len(blob) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
    path.write_bytes(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)
    return path


def normal_material(tex_coord=None, transform=None):
    """A material whose normalTexture uses ``tex_coord`` (omitted: default 0), optionally under
    KHR_texture_transform ``transform``; plus the texture/image/sampler it names (image data URI)."""
    info = {"index": 0}
    if tex_coord is not None:
        info["texCoord"] = tex_coord
    if transform is not None:
        info["extensions"] = {"KHR_texture_transform": transform}
    png = ("data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42m"
           "P8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==")
    extra = {"textures": [{"source": 0}], "images": [{"uri": png}]}
    if transform is not None:
        extra["extensionsUsed"] = ["KHR_texture_transform"]
    return [{"normalTexture": info}], extra
