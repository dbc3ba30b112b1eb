"""A material's surface texels: what the shaders sample, from its height (and normal) map files.

``surface_map_from_height`` builds the float RGBA surface map (RGB = n · 0.5 + 0.5, A =
height); ``surface_map_for_material`` reads a material's files into it (or the RGB normal
map); ``material_height`` is the height a baked texture stores (quantised to the material's
bits); ``as_float_map`` / ``as_rgb`` turn integer texels (what a bake writes, what a baked
asset holds) into float maps, and ``base_color_for_material`` reads a base colour map.
Maps are linear data, row 0 = top (docs/conventions.md); base colour maps are sRGB-encoded (glTF's
``baseColorTexture``): ``base_color_codes`` gives the 8-bit codes the preview's sRGB texture
stores and ``base_color_linear`` their decoded linear values (docs/colour.md).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from surfmaps.errors import UsageError
from surfmaps.files import images, srgb
from surfmaps.maps import encoding_choice, normal_fit, normals
from surfmaps.material.records import (
    AUTO,
    AUTO_BITS,
    NORMAL_MAPPED_METHODS,
    PARALLAX_METHODS,
    Material,
)


def normal_options(source) -> normals.NormalOptions:
    """The options a normal map is baked with from a material (or a plan.TextureSource, or
    anything with ``scale``, ``filter`` and ``edges``): OpenGL convention, the relief scale
    that the parallax uses too (docs/conventions.md)."""
    return normals.NormalOptions(scale=float(source.scale), filter=source.filter,
                                 edges=source.edges)


def surface_map_from_height(height: np.ndarray, scale: float, *, filter: str = "central",
                            edges: str = "wrap") -> np.ndarray:
    """The float RGBA surface map the shaders sample: RGB = n * 0.5 + 0.5, A = height.

    height: (H, W) float in [0, 1], row 0 = top. The normal is ``normals.from_height`` with the
    same ``scale`` as the parallax (docs/conventions.md), OpenGL convention. Returns (H, W, 4) float32.
    """
    return _from_height(height, normals.NormalOptions(scale=float(scale), filter=filter,
                                                      edges=edges))


def _from_height(height: np.ndarray, options: normals.NormalOptions) -> np.ndarray:
    height = np.asarray(height, dtype=np.float32)
    if height.ndim != 2:
        raise UsageError(f"height must be (H, W), got shape {height.shape}")
    normal = normals.from_height(height, options)
    return np.concatenate([normal * 0.5 + 0.5, height[..., None]], axis=2).astype(np.float32)


def read_source_height(path, *, invert: bool = False) -> np.ndarray:
    """(H, W) float32 heights of a height map file; ``invert`` reads a depth map (white =
    deep) as height = 1 - value (docs/conventions.md, "Height, depth and scale")."""
    height, _ = images.read_height(path)
    return (np.float32(1.0) - height) if invert else height


def read_supplied_rgb(path, convention: str = "opengl") -> np.ndarray:
    """(H, W, 3) float32 encoded texels (n · 0.5 + 0.5) of a supplied normal map, in the OpenGL
    convention the shaders and glTF use: a DirectX map's green is flipped (g -> 1 - g, which
    negates n.y and nothing else). UsageError naming the file for fewer than 3 channels."""
    image = images.read_image(path)
    if image.channels < 3:
        raise UsageError(f"a normal map needs 3 channels, has {image.channels}", path=path)
    rgb = np.array(image.pixels[..., :3], dtype=np.float32)
    if convention == "directx":
        rgb[..., 1] = np.float32(1.0) - rgb[..., 1]
    elif convention != "opengl":
        raise UsageError(f"normal_convention must be opengl or directx, not {convention!r}")
    return rgb


def supplied_normal_warning(material: Material) -> str | None:
    """A warning when a material's supplied ``normal_map`` looks like the other green
    convention than its ``normal_convention`` says (normal_fit.check_green_convention: the curl
    of the slopes it implies, read after the declared conversion), else None (it agrees, or the
    map cannot tell: flat or separable relief)."""
    if not material.normal_map:
        return None
    normal = normals.decode(read_supplied_rgb(material.normal_map, material.normal_convention))
    check = normal_fit.check_green_convention(normal)
    if check.convention != "directx":
        return None
    other = "opengl" if material.normal_convention == "directx" else "directx"
    return (f"{material.normal_map}: its green channel looks inverted for normal_convention = "
            f"\"{material.normal_convention}\" (the slopes it implies curl {1 / check.ratio:.3g}× "
            f"less read the other way); if it is a {other} map, say normal_convention = "
            f"\"{other}\"")


def material_floats(source) -> tuple[np.ndarray, np.ndarray | None]:
    """The float (H, W, 3) unit normals and (H, W) heights (or None) a material (or a
    plan.TextureSource) bakes: the normal from its supplied ``normal_map`` (its
    ``normal_convention``) or from its height map (``scale``, ``filter``, ``edges``)."""
    height = None
    if source.height_map:
        height = read_source_height(source.height_map, invert=source.invert)
    if source.normal_map:
        normal = normals.decode(read_supplied_rgb(source.normal_map, source.normal_convention))
        if height is not None and height.shape != normal.shape[:2]:
            raise UsageError(f"height map {source.height_map} and normal map "
                             f"{source.normal_map} differ in size")
        return normal, height
    if height is None:
        raise UsageError(f"{getattr(source, 'name', source.kind)}: needs a height_map")
    return normals.from_height(height, normal_options(source)), height


def resolve_material_bits(material: Material) -> tuple[Material, dict | None]:
    """``material`` with ``bits = "auto"`` replaced by the smallest bit depth whose p95 normal
    encoding error is within ``bits_tolerance_deg`` (a copy), and a report of the choice with
    every depth's measured cost (surfmaps.maps.encoding_choice); ``(material, None)`` when its bits
    are already concrete. A method that reads no normal map gets 8 (nothing is encoded)."""
    if material.bits != AUTO_BITS:
        return material, None
    costs = []
    bits = 8
    if material.method in NORMAL_MAPPED_METHODS or material.method == AUTO:
        normal, height = material_floats(material)
        with_height = material.method in PARALLAX_METHODS or material.method == AUTO
        costs = encoding_choice.measure_encodings(normal, height if with_height else None)
        bits = encoding_choice.choose_bits(costs, material.bits_tolerance_deg).bits
    report = {"bits": bits, "tolerance_deg": material.bits_tolerance_deg,
              "costs": [cost.as_dict() for cost in costs]}
    return replace(material, bits=bits), report


def concrete_bits(material: Material) -> int:
    """``material.bits`` once ``bits = "auto"`` has been resolved (ValueError before)."""
    if material.bits == AUTO_BITS:
        raise ValueError(f"{material.name}: bits = \"auto\" has not been resolved")
    return int(material.bits)


def base_color_for_material(material: Material) -> np.ndarray | None:
    """The material's base colour map as (H, W, 3) float32 in [0, 1] (grey maps repeated),
    or None when it has none. Row 0 = top; values as stored: sRGB-encoded, not yet decoded
    (``base_color_linear`` decodes them)."""
    if not material.base_color_map:
        return None
    pixels = images.read_image(material.base_color_map).pixels
    return as_rgb(pixels)


def base_color_codes(pixels: np.ndarray) -> np.ndarray:
    """Base colour texels (H, W[, C]), integer codes or floats in [0, 1] -> (H, W, 3) uint8: the
    sRGB-encoded 8-bit codes an sRGB8 texture holds (round(value · 255); grey repeated, alpha
    dropped; uint8 input is returned unchanged, 16-bit codes are rounded to 8 bits)."""
    rgb = np.asarray(pixels)
    if rgb.dtype == np.uint8:
        rgb = rgb[..., None] if rgb.ndim == 2 else rgb
        rgb = np.repeat(rgb[..., :1], 3, axis=2) if rgb.shape[2] < 3 else rgb[..., :3]
        return np.ascontiguousarray(rgb)
    return images.quantize(np.nan_to_num(as_rgb(rgb), nan=0.0), 8)


def base_color_linear(pixels: np.ndarray) -> np.ndarray:
    """Base colour texels (as ``base_color_codes`` takes them) -> (H, W, 3) float64 linear
    RGB: the 8-bit codes decoded by the IEC 61966-2-1 transfer function (surfmaps.files.srgb), i.e.
    what the preview's GL_SRGB8_ALPHA8 texture returns per texel before filtering."""
    return srgb.to_linear(base_color_codes(pixels).astype(np.float64) / 255.0)


def as_rgb(pixels: np.ndarray) -> np.ndarray:
    """(H, W[, C]) texels -> (H, W, 3) float32 in [0, 1] (integer codes divided by their
    maximum; grey repeated; alpha dropped)."""
    pixels = np.asarray(pixels)
    if pixels.dtype.kind == "u":
        pixels = pixels.astype(np.float64) / np.iinfo(pixels.dtype).max
    pixels = pixels.astype(np.float32)
    if pixels.ndim == 2:
        pixels = pixels[..., None]
    if pixels.shape[2] < 3:
        pixels = np.repeat(pixels[..., :1], 3, axis=2)
    return np.ascontiguousarray(pixels[..., :3])


def as_float_map(pixels: np.ndarray) -> np.ndarray:
    """Texels as float32 in [0, 1]: integer codes divide by their type's maximum."""
    pixels = np.asarray(pixels)
    if pixels.dtype.kind == "u":
        return (pixels.astype(np.float64) / np.iinfo(pixels.dtype).max).astype(np.float32)
    return pixels.astype(np.float32)


def surface_map_for_material(material: Material) -> np.ndarray | None:
    """The float (H, W, 3|4) surface map of ``material`` from its files, or None when the
    method reads none: the normal from ``normal_map`` or from ``height_map`` (``scale``,
    ``filter``, ``edges``), the height from ``height_map`` in A for parallax methods."""
    if material.method not in NORMAL_MAPPED_METHODS:
        return None
    height = None
    if material.height_map:
        height = read_source_height(material.height_map, invert=material.invert)
    if material.normal_map:
        rgb = read_supplied_rgb(material.normal_map, material.normal_convention)
        if height is not None:
            return np.concatenate([rgb, height[..., None]], axis=2).astype(np.float32)
        if material.method in PARALLAX_METHODS:
            raise UsageError(f"{material.name}: method {material.method} needs a height_map")
        return rgb.astype(np.float32)
    if height is None:
        raise UsageError(f"{material.name}: method {material.method} needs a height_map")
    return _from_height(height, normal_options(material))


def material_height(material):
    """The height the shader samples for ``material``: its height map quantised to its
    ``bits`` (the packed texture's A channel), as float32 in [0, 1], row 0 = top."""
    height = read_source_height(material.height_map, invert=material.invert)
    bits = concrete_bits(material)
    top = float(2 ** bits - 1)
    return (images.quantize(np.asarray(height, dtype=np.float32), bits) / top).astype(np.float32)
