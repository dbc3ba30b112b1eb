"""Read back what surfmaps.bake.gltf wrote: each material's record and its texels, so
``surfmaps preview`` and ``surfmaps validate`` can check a baked .glb/.gltf asset itself.

The material comes from ``extras.surfmaps`` (method, shininess, ambient, specular), the PBR
base colour factor (diffuse) and the ``SURFMAPS_parallax`` extension (docs/gltf-extension.md),
falling back to its ``extras`` mirror; the surface map is the image behind ``normalTexture``
(RGB normal, A = height for parallax methods), decoded exactly as baked.
"""

from __future__ import annotations

import base64
import os
from dataclasses import dataclass
from urllib.parse import unquote

import numpy as np

from surfmaps import io
from surfmaps.errors import InputError
from surfmaps.materials import METHODS, Material
from surfmaps.parameters import EXTENSION, read_gltf_fields

_CLAMP_TO_EDGE = 33071


@dataclass
class AssetMaterial:
    """One baked material: the Material record, its surface map (H, W, 3|4) float32 in [0, 1]
    (None for lighting-only methods) and its base colour map (or None)."""

    material: Material
    surface_map: np.ndarray | None
    base_color_map: np.ndarray | None


def read_materials(path: str | os.PathLike) -> list[AssetMaterial]:
    """Every material of a glTF 2.0 asset baked by surfmaps (.glb or .gltf).

    Raises InputError naming the file when it cannot be read or a material carries no
    surfmaps method (an asset from another tool).
    """
    import pygltflib  # third-party, heavy: only when an asset is read

    path = os.fspath(path)
    if not os.path.isfile(path):
        raise InputError("no such file", path=path)
    try:
        document = pygltflib.GLTF2().load(path)
    except Exception as error:  # pygltflib raises whatever its parser hit
        raise InputError(f"cannot read glTF: {error}", path=path) from None
    blob = document.binary_blob() if path.lower().endswith(".glb") else None
    found = []
    for index, entry in enumerate(document.materials or []):
        name = entry.name or f"material_{index}"
        extras = entry.extras or {}
        record = extras.get("surfmaps") or {}
        method = record.get("method")
        if method not in METHODS:
            raise InputError(f"materials[{index}] ({name}): no surfmaps method in its extras "
                             f"(not baked by surfmaps?)", path=path)
        parallax = (entry.extensions or {}).get(EXTENSION) or extras.get(EXTENSION) or {}
        material = _material(name, method, record, entry, parallax)
        surface = base = None
        if entry.normalTexture is not None:
            surface, repeat = _texture_pixels(document, blob, path, entry.normalTexture.index)
            material.edges = "wrap" if repeat else "clamp"
        pbr = entry.pbrMetallicRoughness
        if pbr is not None and pbr.baseColorTexture is not None:
            base, _ = _texture_pixels(document, blob, path, pbr.baseColorTexture.index)
        found.append(AssetMaterial(material, surface, base))
    if not found:
        raise InputError("the asset has no materials", path=path)
    return found


def _material(name, method, record, entry, parallax) -> Material:
    material = Material(name=name, method=method)
    pbr = entry.pbrMetallicRoughness
    if pbr is not None and pbr.baseColorFactor:
        material.diffuse = tuple(float(c) for c in pbr.baseColorFactor[:3])
    for key in ("ambient", "specular"):
        if key in record:
            setattr(material, key, tuple(float(c) for c in record[key]))
    if "shininess" in record:
        material.shininess = float(record["shininess"])
    read_gltf_fields(parallax, material)  # the parameter table (surfmaps.parameters)
    material.silhouettes = bool(parallax.get("silhouettes", False))
    return material


def _texture_pixels(document, blob, path, texture_index) -> tuple[np.ndarray, bool]:
    texture = document.textures[texture_index]
    image = document.images[texture.source]
    label = f"{path}#images[{texture.source}]"
    if image.bufferView is not None:
        view = document.bufferViews[image.bufferView]
        data = bytes(blob[view.byteOffset or 0:(view.byteOffset or 0) + view.byteLength])
    elif image.uri and image.uri.startswith("data:"):
        data = base64.b64decode(image.uri.split(",", 1)[1])
    elif image.uri:
        file_path = os.path.join(os.path.dirname(path), unquote(image.uri))
        with open(file_path, "rb") as handle:
            data = handle.read()
    else:
        raise InputError(f"images[{texture.source}] has neither data nor a URI", path=path)
    # by content: a .gltf's JPEG base colour is a uri without mimeType; texels stay as stored
    # (a base colour sRGB-encoded: the preview and the reference decode it, docs/colour.md)
    suffix = ".jpg" if data.startswith(io.JPEG_SIGNATURE) else ".png"
    pixels = io.read_image_bytes(data, suffix=suffix, name=label).pixels
    repeat = True
    if texture.sampler is not None:
        sampler = document.samplers[texture.sampler]
        repeat = sampler.wrapS != _CLAMP_TO_EDGE
    return pixels, repeat
