"""A material's surface texels: what the shaders sample, from its height (and normal) map files.

``surface_map_from_height`` builds the float RGBA surface map (RGB = n · 0.5 + 0.5, A =
height); ``surface_map_for_material`` reads a material's files into it (or the RGB normal
map); ``material_height`` is the height a baked texture stores (quantised to the material's
bits); ``as_float_map`` / ``as_rgb`` turn integer texels (what a bake writes, what a baked
asset holds) into float maps, and ``base_color_for_material`` reads a base colour map.
Maps are linear data, row 0 = top (conventions.md).
"""

from __future__ import annotations

import numpy as np

from surfmaps import io, normals
from surfmaps.errors import UsageError
from surfmaps.materials import NORMAL_MAPPED_METHODS, PARALLAX_METHODS, Material


def normal_options(source) -> normals.NormalOptions:
    """The options a normal map is baked with from a material (or a plan.TextureSource, or
    anything with ``scale``, ``filter`` and ``edges``): OpenGL convention, the relief scale
    that the parallax uses too (conventions.md)."""
    return normals.NormalOptions(scale=float(source.scale), filter=source.filter,
                                 edges=source.edges)


def surface_map_from_height(height: np.ndarray, scale: float, *, filter: str = "central",
                            edges: str = "wrap") -> np.ndarray:
    """The float RGBA surface map the shaders sample: RGB = n * 0.5 + 0.5, A = height.

    height: (H, W) float in [0, 1], row 0 = top. The normal is ``normals.from_height`` with the
    same ``scale`` as the parallax (conventions.md), OpenGL convention. Returns (H, W, 4) float32.
    """
    return _from_height(height, normals.NormalOptions(scale=float(scale), filter=filter,
                                                      edges=edges))


def _from_height(height: np.ndarray, options: normals.NormalOptions) -> np.ndarray:
    height = np.asarray(height, dtype=np.float32)
    if height.ndim != 2:
        raise UsageError(f"height must be (H, W), got shape {height.shape}")
    normal = normals.from_height(height, options)
    return np.concatenate([normal * 0.5 + 0.5, height[..., None]], axis=2).astype(np.float32)


def base_color_for_material(material: Material) -> np.ndarray | None:
    """The material's base colour map as (H, W, 3) float32 in [0, 1] (grey maps repeated),
    or None when it has none. Row 0 = top; values are used as stored (linear)."""
    if not material.base_color_map:
        return None
    pixels = io.read_image(material.base_color_map).pixels
    return as_rgb(pixels)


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
        height, _ = io.read_height(material.height_map)
    if material.normal_map:
        rgb = io.read_image(material.normal_map).pixels[..., :3]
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
    height, _image = io.read_height(material.height_map)
    top = float(2 ** material.bits - 1)
    return (io.quantize(np.asarray(height, dtype=np.float32), material.bits) / top
            ).astype(np.float32)
