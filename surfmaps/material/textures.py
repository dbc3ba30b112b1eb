"""The integer texels of a plan's texture sources: what a bake writes and what an edited
model embeds (docs/conventions.md, "Encodings").

Surface textures are the normal map (RGB) or the packed normal + height map (RGBA) at the
material's bit depth; a base colour map is 8-bit RGB (its sRGB-encoded codes, as stored); the
max pyramid of a maxmip material is its atlas (surfmaps.maps.pyramid.atlas) as RGBA codes at
the material's bit depth.
"""

from __future__ import annotations

import numpy as np

from surfmaps.files import images
from surfmaps.maps import packing, pyramid
from surfmaps.material.plan import TextureSource
from surfmaps.material.surface import material_floats, read_source_height


def texture_pixels(source: TextureSource) -> np.ndarray:
    """The integer texels of ``source``: (H, W, 3|4) uint8/uint16, or (H, W, 3) uint8 colour."""
    if source.kind == "base_color":
        image = images.read_image(source.base_color_map)
        rgb = image.pixels[:, :, :3] if image.channels >= 3 else np.repeat(image.pixels[:, :, :1],
                                                                          3, axis=2)
        return images.quantize(rgb, 8)
    if source.kind == "pyramid":
        return pyramid_pixels(read_source_height(source.height_map, invert=source.invert),
                              source.bits)
    normal, height = material_floats(source)
    return packing.pack(normal, height if source.channels == "RGBA" else None, bits=source.bits)


def pyramid_pixels(height: np.ndarray, bits: int) -> np.ndarray:
    """The max-pyramid atlas (surfmaps.maps.pyramid.atlas) of ``height`` (H, W) in [0, 1], row 0 =
    top, as (rows, cols, 4) ``bits``-bit codes, row 0 = top. Built from the same codes the
    packed map's A channel stores (round(h·(2^bits − 1))), so every bound is exact for the
    texture the shader samples (the maximum of codes needs no rounding)."""
    codes = images.quantize(np.asarray(height, dtype=np.float32), bits)
    return np.ascontiguousarray(pyramid.atlas(pyramid.build(codes))[::-1])
