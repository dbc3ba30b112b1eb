"""The vertex attributes a primitive's material reads, checked as the Khronos glTF validator
checks them (its errors, not its warnings), so that ``surfmaps validate`` fails what the
validator rejects (issue 21, item 15):

- MESH_PRIMITIVE_TOO_FEW_TEXCOORDS: a texture of the material (``normalTexture``,
  ``occlusionTexture``, ``emissiveTexture``, ``pbrMetallicRoughness.baseColorTexture`` and
  ``metallicRoughnessTexture``, ``SURFMAPS_parallax.heightTexture``) is read with
  ``TEXCOORD_<texCoord>``, which the primitive must have;
- MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT: TEXCOORD_n is VEC2 FLOAT or normalised
  UNSIGNED_BYTE / UNSIGNED_SHORT, NORMAL VEC3 FLOAT, TANGENT VEC4 FLOAT (glTF 2.0, 3.7.2.1),
  plus the integer formats KHR_mesh_quantization allows in a file that uses it;
- ACCESSOR_VECTOR3_NON_UNIT and ACCESSOR_INVALID_SIGN (the tangent frame a normal texture
  is read in; the validator checks every primitive's): every NORMAL and TANGENT.xyz of unit
  length within ``UNIT_LENGTH_THRESHOLD`` and TANGENT.w exactly ±1.
"""

from __future__ import annotations

import numpy as np

from surfmaps.gltf import document as gltf_document
from surfmaps.gltf.accessors import FLOAT, GltfDocument, read_accessor

#: How far from 1 the validator lets a NORMAL or TANGENT.xyz length be (its
#: unitLengthThresholdVec3, "slightly greater than the maximum error from signed 8-bit
#: quantization").
UNIT_LENGTH_THRESHOLD = 0.00674
_BYTE, _UNSIGNED_BYTE, _SHORT, _UNSIGNED_SHORT = 5120, 5121, 5122, 5123
_EITHER = (False, True)
#: attribute family -> (type, component type -> the allowed ``normalized`` values): core glTF
#: 2.0 (3.7.2.1), and what KHR_mesh_quantization adds when the file uses it.
_FORMATS = {"NORMAL": ("VEC3", {FLOAT: (False,)}), "TANGENT": ("VEC4", {FLOAT: (False,)}),
            "TEXCOORD": ("VEC2", {FLOAT: (False,), _UNSIGNED_BYTE: (True,),
                                  _UNSIGNED_SHORT: (True,)})}
_QUANTIZED = {"NORMAL": {_BYTE: (True,), _SHORT: (True,)},
              "TANGENT": {_BYTE: (True,), _SHORT: (True,)},
              "TEXCOORD": {_BYTE: _EITHER, _UNSIGNED_BYTE: _EITHER, _SHORT: _EITHER,
                           _UNSIGNED_SHORT: _EITHER}}
_TEXTURES = (("normalTexture",), ("occlusionTexture",), ("emissiveTexture",),
             ("pbrMetallicRoughness", "baseColorTexture"),
             ("pbrMetallicRoughness", "metallicRoughnessTexture"),
             ("extensions", "SURFMAPS_parallax", "heightTexture"))


def texture_bindings(material: dict) -> dict[str, int]:
    """The material's textures and the UV set each is read with: binding name (as the
    validator names it, e.g. ``normalTexture``) -> texCoord."""
    found = {}
    for path in _TEXTURES:
        holder = material
        for key in path:
            holder = holder.get(key) if isinstance(holder, dict) else None
        if isinstance(holder, dict):
            found[path[-1]] = holder.get("texCoord", 0)
    return found


def problems(doc: GltfDocument) -> list[str]:
    """Every validator error of the module doc in the primitives' attributes (the UV sets
    their materials' textures need; NORMAL, TANGENT, TEXCOORD formats and values), one line
    each: ``meshes[m].primitives[p]: …``. ``doc`` is a loaded document
    (indices and accessors already checked by ``gltf_document.load``)."""
    materials = doc.items("materials")
    accessors = doc.items("accessors")
    quantized = "KHR_mesh_quantization" in (doc.json.get("extensionsUsed") or [])
    found = []
    for _m, _p, label, prim in gltf_document.primitives(doc):
        index = prim.get("material")
        bindings = {} if index is None else texture_bindings(materials[index])
        attributes = prim["attributes"]
        for binding, tex_coord in bindings.items():
            if f"TEXCOORD_{tex_coord}" not in attributes:
                found.append(f"{label}: material {index} reads its {binding} with "
                             f"TEXCOORD_{tex_coord}, which the primitive does not have")
        for name, accessor_index in attributes.items():
            family = "TEXCOORD" if name.startswith("TEXCOORD_") else name
            if family not in _FORMATS:
                continue
            kind, components = _FORMATS[family]
            if quantized:
                components = {**components, **_QUANTIZED[family]}
            accessor = accessors[accessor_index]
            component = accessor["componentType"]
            if accessor["type"] != kind or component not in components or \
                    bool(accessor.get("normalized", False)) not in components[component]:
                found.append(f"{label}: {name} is {accessor['type']} of component type "
                             f"{component}{' normalised' if accessor.get('normalized') else ''}, "
                             f"not a valid {name} format")
            elif family in ("NORMAL", "TANGENT"):
                found += _unit_problems(doc, label, name, accessor_index)
    return found


def _unit_problems(doc, label: str, name: str, index: int) -> list[str]:
    """ACCESSOR_VECTOR3_NON_UNIT / ACCESSOR_INVALID_SIGN of a NORMAL or TANGENT accessor."""
    values = read_accessor(doc, index).astype(np.float64)
    length = np.linalg.norm(values[:, :3], axis=1)
    found = []
    off = ~(np.abs(length - 1) <= UNIT_LENGTH_THRESHOLD)  # NaN counts as off
    if off.any():
        first = int(np.argmax(off))
        found.append(f"{label}: {name}: {int(off.sum())} of {len(values)} are not of unit "
                     f"length (first: element {first}, length {length[first]:.4g})")
    if name == "TANGENT":
        sign = ~np.isin(values[:, 3], (-1.0, 1.0))
        if sign.any():
            first = int(np.argmax(sign))
            found.append(f"{label}: TANGENT: {int(sign.sum())} w components are not ±1 "
                         f"(first: element {first}, w {values[first, 3]:.4g})")
    return found
