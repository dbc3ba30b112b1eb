"""Read back what surfmaps.bake.gltf wrote: each material's record and its texels, so
``surfmaps preview`` and ``surfmaps validate`` can check a baked .glb/.gltf asset itself.

The material comes from ``extras.surfmaps`` (method, shininess, ambient, specular), the PBR
base colour factor (diffuse) and the ``SURFMAPS_parallax`` extension (docs/gltf-extension.md),
falling back to its ``extras`` mirror; the surface map is the image behind ``normalTexture``
(RGB normal, A = height for parallax methods), decoded exactly as baked.

The file is read by ``surfmaps.gltf.document.load`` (strict glTF checks; every image URI through
the resource policy, so an image outside the root, a ``file:`` URI or a FIFO is refused before
anything is opened) and images by ``gltf_document.image_bytes`` (``data:`` URIs size-checked
before decoding). The reader is strict too: every property it uses is checked for its type
and range (extension values against the parameter table, ``surfmaps.material.parameters``), every index
against its array, and each image's header dimensions against ``MAX_IMAGE_PIXELS`` before it is
decoded; each problem is one InputError line naming the file and the property.
"""

from __future__ import annotations

import math
import os
import struct
from dataclasses import dataclass

import numpy as np

from surfmaps.errors import ImageReadError, ImageTooLargeError, InputError
from surfmaps.files import images, limits, resources
from surfmaps.files.formats import PNG, TEXTURE_FORMATS
from surfmaps.gltf import document as gltf_document
from surfmaps.material.parameters import EXTENSION, RANGES, read_gltf_fields
from surfmaps.material.records import METHODS, PARALLAX_METHODS, Material

#: The most pixels an image of an asset may declare in its header: the image reader's own limit
#: (2^28 = 16384²). Checked from the PNG/JPEG header in the asset's bytes before anything is
#: decoded, so a small PNG that inflates to gigabytes fails at once.
MAX_IMAGE_PIXELS = limits.DEFAULT_MAX_PIXELS
#: JPEG start-of-frame markers (baseline, progressive, lossless …; not DHT/JPG/DAC).
_JPEG_SOF = frozenset(range(0xC0, 0xD0)) - {0xC4, 0xC8, 0xCC}


@dataclass
class AssetMaterial:
    """One baked material: the Material record, its surface map (H, W, 3|4) float32 in [0, 1]
    (None for lighting-only methods) and its base colour map (or None)."""

    material: Material
    surface_map: np.ndarray | None
    base_color_map: np.ndarray | None


def read_materials(path: str | os.PathLike,
                   policy: resources.ResourcePolicy | None = None) -> list[AssetMaterial]:
    """Every material of a glTF 2.0 asset baked by surfmaps (.glb or .gltf).

    policy: where image and buffer URIs may point (surfmaps.files.resources; default
    ``resources.policy_for(path)``). Raises InputError (MeshError / ResourceError for the
    document and its references) naming the file, one line, when it cannot be read, a
    property has the wrong type or range, an index points past its array, an image is missing
    or too large, or a material carries no surfmaps method (an asset from another tool).
    """
    path = os.fspath(path)
    document = gltf_document.load(path, policy)
    entries = document.json.get("materials", [])
    if not isinstance(entries, list):
        raise InputError("materials: must be an array", path=path)
    found = []
    for index, entry in enumerate(entries):
        found.append(read_material(document, index, entry))
    if not found:
        raise InputError("the asset has no materials", path=path)
    return found


def _object(value, what: str, path: str, *, default=None) -> dict:
    if value is None and default is not None:
        return default
    if not isinstance(value, dict):
        raise InputError(f"{what}: must be an object", path=path)
    return value


def _numbers(value, count: int, what: str, path: str, *, low: float, high: float | None):
    """``count`` finite numbers in [low, high] (a tuple of floats), else InputError."""
    if (not isinstance(value, list) or len(value) < count
            or any(isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
                   for v in value[:count])):
        raise InputError(f"{what}: must be a list of {count} finite numbers", path=path)
    numbers = tuple(float(v) for v in value[:count])
    if any(v < low or (high is not None and v > high) for v in numbers):
        bounds = f"in [{low:g}, {high:g}]" if high is not None else f"≥ {low:g}"
        raise InputError(f"{what}: components must be {bounds}", path=path)
    return numbers


def read_material(document, index: int, entry) -> AssetMaterial:
    """Material ``index`` (its JSON ``entry``) of a loaded surfmaps asset, read strictly (see
    the module doc); InputError naming the file and the property otherwise."""
    path = document.path
    where = f"materials[{index}]"
    entry = _object(entry, where, path)
    name = entry.get("name", f"material_{index}")
    if not isinstance(name, str) or not name:
        raise InputError(f"{where}.name: must be a non-empty string", path=path)
    extras = _object(entry.get("extras"), f"{where}.extras", path, default={})
    record = extras.get("surfmaps")
    method = record.get("method") if isinstance(record, dict) else None
    if not isinstance(method, str) or method not in METHODS:
        raise InputError(f"{where} ({name}): no surfmaps method in its extras "
                         f"(not baked by surfmaps?)", path=path)
    extensions = _object(entry.get("extensions"), f"{where}.extensions", path, default={})
    if EXTENSION in extensions:
        parallax, parallax_where = extensions[EXTENSION], f"{where}.extensions.{EXTENSION}"
    else:
        parallax, parallax_where = extras.get(EXTENSION, {}), f"{where}.extras.{EXTENSION}"
    material = Material(name=name, method=method)
    pbr = _object(entry.get("pbrMetallicRoughness"), f"{where}.pbrMetallicRoughness", path,
                  default={})
    if "baseColorFactor" in pbr:
        material.diffuse = _numbers(pbr["baseColorFactor"], 4, f"{where}.pbrMetallicRoughness."
                                    "baseColorFactor", path, low=0.0, high=1.0)[:3]
    for key in ("ambient", "specular", "shininess"):  # the ranges of parameters.RANGES
        if key in record:
            try:
                setattr(material, key, RANGES[key].check(record[key]))
            except ValueError as error:
                raise InputError(f"{where}.extras.surfmaps.{key}: {error}", path=path) from None
    read_gltf_fields(parallax, material, path=path, where=parallax_where)  # the parameter table
    material.silhouettes = bool(parallax.get("silhouettes", False))
    surface = base = None
    if "normalTexture" in entry:
        info = _object(entry["normalTexture"], f"{where}.normalTexture", path)
        surface, repeat = texture_pixels(document, info, f"{where}.normalTexture")
        material.edges = "wrap" if repeat else "clamp"
        channels = 4 if method in PARALLAX_METHODS else 3
        if surface.shape[2] < channels:
            raise InputError(f"{where}.normalTexture: an image of {surface.shape[2]} channel(s); "
                             f"method {method} needs {channels} (RGB normal"
                             f"{', A height' if channels == 4 else ''})", path=path)
    elif method in PARALLAX_METHODS or method == "normal":
        raise InputError(f"{where} ({name}): method {method} needs a normalTexture", path=path)
    if "baseColorTexture" in pbr:
        info = _object(pbr["baseColorTexture"], f"{where}.pbrMetallicRoughness.baseColorTexture",
                       path)
        base, _ = texture_pixels(document, info,
                                  f"{where}.pbrMetallicRoughness.baseColorTexture")
        if base.shape[2] < 3:
            raise InputError(f"{where}.pbrMetallicRoughness.baseColorTexture: an image of "
                             f"{base.shape[2]} channel(s), not RGB(A)", path=path)
    return AssetMaterial(material, surface, base)


def colour_factor(value, what: str, path: str) -> tuple[float, float, float]:
    """The RGB of a glTF colour factor (RGBA, finite, in [0, 1]); InputError otherwise."""
    return _numbers(value, 4, what, path, low=0.0, high=1.0)[:3]


def emissive_factor(value, what: str, path: str) -> tuple[float, float, float]:
    """A glTF emissiveFactor (RGB, finite, in [0, 1]); InputError otherwise."""
    return _numbers(value, 3, what, path, low=0.0, high=1.0)


def _index(value, array: list, what: str, path: str) -> int:
    """``value`` as an index into ``array``, else one InputError line."""
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < len(array):
        raise InputError(f"{what}: {_shown(value)} is not an index of the {len(array)} "
                         f"entries there", path=path)
    return value


def _shown(value) -> str:
    text = repr(value)
    return text if len(text) <= 30 else text[:30] + "…"


def texture_pixels(document, info: dict, what: str, *, cache: dict | None = None
                   ) -> tuple[np.ndarray, bool]:
    """(texels as stored, float32 (H, W, C) in [0, 1]; whether the sampler repeats) of a
    textureInfo ``info``: every index checked against its array and the image's header
    dimensions before it is decoded. cache: image index -> texels, shared between calls."""
    path = document.path
    textures = document.items("textures")
    texture_index = _index(info.get("index"), textures, f"{what}.index", path)
    texture = _object(textures[texture_index], f"textures[{texture_index}]", path)
    if "source" not in texture:
        raise InputError(f"textures[{texture_index}]: has no image (source)", path=path)
    image_entries = document.items("images")
    image_index = _index(texture["source"], image_entries, f"textures[{texture_index}].source", path)
    label = f"{path}#images[{image_index}]"
    if cache is not None and image_index in cache:
        pixels = cache[image_index]
    else:
        data = gltf_document.image_bytes(document, image_index)
        suffix = check_image_header(data, name=label)
        pixels = images.read_image_bytes(data, suffix=suffix, name=label).pixels
        if cache is not None:
            cache[image_index] = pixels
    repeat = True
    if "sampler" in texture:
        samplers = document.items("samplers")
        sampler_index = _index(texture["sampler"], samplers, f"textures[{texture_index}].sampler",
                               path)
        sampler = _object(samplers[sampler_index], f"samplers[{sampler_index}]", path)
        repeat = sampler.get("wrapS", gltf_document.REPEAT) != gltf_document.CLAMP_TO_EDGE
    return pixels, repeat


def check_image_header(data: bytes, *, name: str, max_pixels: int = MAX_IMAGE_PIXELS) -> str:
    """The file suffix (".png" / ".jpg") of an encoded PNG or JPEG image whose header
    declares width·height ≤ ``max_pixels``, read from the header alone (PNG: IHDR; JPEG: the
    first start-of-frame marker) before anything is decoded. Raises ImageReadError naming
    ``name`` for any other format (KTX2, WebP …: not decodable here), a truncated header or a
    zero side, ImageTooLargeError for too many pixels."""
    if PNG.matches(data):
        if len(data) < 24 or data[12:16] != b"IHDR":
            raise ImageReadError("truncated PNG (no IHDR header)", path=name)
        width, height = struct.unpack(">II", data[16:24])
        suffix = PNG.suffix
    elif data[:2] == b"\xff\xd8":
        width = height = None
        position = 2
        while position + 4 <= len(data):
            if data[position] != 0xFF:
                break
            marker = data[position + 1]
            if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7 or marker == 0xFF:
                position += 1 if marker == 0xFF else 2
                continue
            length = struct.unpack(">H", data[position + 2:position + 4])[0]
            if marker in _JPEG_SOF:
                if position + 9 > len(data):
                    break
                height, width = struct.unpack(">HH", data[position + 5:position + 9])
                break
            position += 2 + length
        if width is None:
            raise ImageReadError("truncated JPEG (no frame header)", path=name)
        suffix = TEXTURE_FORMATS["jpeg"].suffix
    else:
        raise ImageReadError("not a PNG or JPEG image", path=name)
    if width == 0 or height == 0:
        raise ImageReadError(f"image of {width}x{height} pixels", path=name)
    if width * height > max_pixels:
        raise ImageTooLargeError(f"image of {width}x{height} pixels, more than the {max_pixels} "
                                 f"allowed", path=name)
    return suffix
