"""Baking a plan's textures: each distinct TextureSource becomes one file (PNG, or a copied JPEG).

Surface textures are the normal map (RGB) or the packed normal + height map (RGBA, docs/conventions.md
"Encodings"), at the material's bit depth; a JPEG base colour map is copied byte for byte
("textures/STEM.jpg": glTF takes JPEG as it is, and re-encoding it as PNG made a 248 KB file
1.73 MB), any other base colour map is re-encoded as an 8-bit RGB PNG (sRGB-encoded codes, as
stored); the max pyramid of a maxmip material is its atlas (surfmaps.maps.pyramid.atlas) as an RGBA
PNG at the material's bit depth.
"""

from __future__ import annotations

import os

import numpy as np

from surfmaps.files import formats, images
from surfmaps.files.formats import PNG, TEXTURE_FORMATS
from surfmaps.maps import encoding_choice
from surfmaps.material.plan import TextureSource
from surfmaps.material.surface import material_floats

TEXTURE_FOLDER = "textures"


def encoding_report(source: TextureSource) -> list[dict] | None:
    """What 8 and 16 bits cost for a surface texture (surfmaps.maps.encoding_choice: normal angle
    mean/p95/max, height error, SSIM of a lit rendering), without writing files; None for
    other kinds."""
    if source.kind != "surface":
        return None
    normal, height = material_floats(source)
    costs = encoding_choice.measure_encodings(
        normal, height if source.channels == "RGBA" else None, write_files=False)
    return [cost.as_dict() for cost in costs]


def copies_source_bytes(source: TextureSource) -> bool:
    """Whether ``source`` is written as its file's own bytes: a base colour map that is a JPEG
    (by content, surfmaps.files.formats.of_file)."""
    return source.kind == "base_color" and formats.of_file(source.base_color_map) is \
        formats.TEXTURE_FORMATS["jpeg"]


def texture_file_names(sources: list[TextureSource]) -> dict[TextureSource, str]:
    """A distinct relative file name ("textures/STEM.png", or "textures/STEM.jpg" for a copied
    JPEG) for each source."""
    names, taken = {}, set()
    for source in sources:
        stem, index = source.stem, 2
        suffix = (TEXTURE_FORMATS["jpeg"] if copies_source_bytes(source) else PNG).suffix
        name = f"{TEXTURE_FOLDER}/{stem}{suffix}"
        while name in taken:
            name, index = f"{TEXTURE_FOLDER}/{stem}_{index}{suffix}", index + 1
        taken.add(name)
        names[source] = name
    return names


def write_textures(pixels: dict[TextureSource, np.ndarray], names: dict[TextureSource, str],
                   out_dir: str) -> list[str]:
    """Write each source's texels once as ``out_dir/names[source]`` (a JPEG name, as
    ``texture_file_names`` gives a copied base colour: the source file's bytes, unchanged);
    returns the paths."""
    written = []
    if pixels:
        os.makedirs(os.path.join(out_dir, TEXTURE_FOLDER), exist_ok=True)
    for source, texels in pixels.items():
        if formats.for_path(names[source]) is TEXTURE_FORMATS["jpeg"]:
            written.append(images.copy_file(source.base_color_map,
                                            os.path.join(out_dir, names[source])))
            continue
        bits = 16 if texels.dtype == np.uint16 else 8
        written.append(images.write_image(os.path.join(out_dir, names[source]), texels, bits=bits))
    return written
