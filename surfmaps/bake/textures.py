"""Baking a plan's textures: each distinct TextureSource becomes one file (PNG, or a copied JPEG).

Surface textures are the normal map (RGB) or the packed normal + height map (RGBA, docs/conventions.md
"Encodings"), at the material's bit depth; a JPEG base colour map is copied byte for byte
("textures/STEM.jpg": glTF takes JPEG as it is, and re-encoding it as PNG made a 248 KB file
1.73 MB), any other base colour map is re-encoded as an 8-bit RGB PNG (sRGB-encoded codes, as
stored); the max pyramid of a maxmip material is its atlas (surfmaps.maps.pyramid.atlas) as an RGBA
PNG at the material's bit depth.

With the texture format "ktx2" (``bake --texture-format ktx2``) each material's surface texture
also gets its mip chain as KTX2 (``mip_chain_textures``): the normal levels fitted to the
material's GGX roughness (surfmaps.maps.mip_chains, docs/mips.md), the height of a packed map
in A by its plain footprint mean, and beside it a metallicRoughness texture whose G carries the
roughness chain (level 0 the material's roughness; R = 1, B = 0: no occlusion, not metallic),
as KTX2 with a level-0 PNG. The PNGs stay: they are the glTF's fallback (KHR_texture_basisu)
and what an .osgt refers to.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from surfmaps.files import formats, images, ktx2
from surfmaps.files.formats import PNG, TEXTURE_FORMATS
from surfmaps.maps import encoding_choice, mip_chains, normals
from surfmaps.material.plan import TextureSource
from surfmaps.material.surface import material_floats

TEXTURE_FOLDER = "textures"

#: The texture formats a bake writes its surface textures in: PNG alone, or PNG plus the KTX2
#: mip chains (rows of the texture-format table).
BAKE_TEXTURE_FORMATS = ("png", "ktx2")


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
        suffix = (TEXTURE_FORMATS["jpeg"] if copies_source_bytes(source) else PNG).suffix
        stem = _free_stem(f"{TEXTURE_FOLDER}/{source.stem}", (suffix,), taken)
        names[source] = f"{stem}{suffix}"
    return names


def _free_stem(base: str, endings: tuple[str, ...], taken: set) -> str:
    """The first of ``base``, ``base_2``, ``base_3`` … that no ``stem + ending`` of ``taken``
    uses; those names are added to ``taken``."""
    stem, index = base, 2
    while any(stem + ending in taken for ending in endings):
        stem, index = f"{base}_{index}", index + 1
    taken.update(stem + ending for ending in endings)
    return stem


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


@dataclass(frozen=True)
class MipChainTextures:
    """The KTX2 textures of one material's surface texture (relative file names): ``normal``
    (the surface map's chain: RGB normal, A height for a packed map), ``roughness`` (a
    metallicRoughness chain, G = roughness) and ``roughness_fallback`` (its level 0 as PNG)."""

    normal: str
    roughness: str
    roughness_fallback: str


def chain_levels(texels: np.ndarray, roughness: float, what: str
                 ) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """The levels of a surface texture's two KTX2 chains, as 8-bit codes, level 0 first.

    texels: (H, W, 3|4) uint8/uint16 surface texels (RGB normal codes, A height); roughness:
    the material's perceptual GGX roughness. Returns (surface levels: (h, w, 3|4) uint8, the
    ``mip_chains.build_chain`` normals fitted to that roughness and, for RGBA, the footprint
    mean of the height; metallicRoughness levels: (h, w, 3) uint8, R 255, G the level's
    roughness, B 0). ImageFormatError (naming ``what``, the map it comes from) unless H and W
    are multiples of 4.
    """
    height, width = texels.shape[:2]
    ktx2.check_size(width, height, what="its surface texture", name=what)
    peak = float(np.iinfo(texels.dtype).max)
    values = texels.astype(np.float32) / np.float32(peak)
    normal = mip_chains.unit_normals(values, encoded=True, what=what)
    chain = mip_chains.build_chain(normal, roughness)
    sizes = [level.size for level in chain.levels]
    heights = None
    if texels.shape[2] == 4:
        heights = [values[..., 3]] + mip_chains.footprint_means(values[..., 3], sizes[1:])
    surface, metallic_roughness = [], []
    for i, level in enumerate(chain.levels):
        codes = normals.encode(level.normal, 8)
        if heights is not None:
            codes = np.concatenate([codes, images.quantize(
                np.clip(heights[i], 0.0, 1.0).astype(np.float32), 8)[..., None]], axis=2)
        surface.append(codes)
        rough = images.quantize(np.clip(level.roughness, 0.0, 1.0).astype(np.float32), 8)
        metallic_roughness.append(np.stack(
            [np.full_like(rough, 255), rough, np.zeros_like(rough)], axis=2))
    return surface, metallic_roughness


def mip_chain_textures(surfaces: dict[str, tuple[TextureSource, float]],
                       pixels: dict[TextureSource, np.ndarray],
                       names: dict[TextureSource, str]
                       ) -> tuple[dict[str, MipChainTextures], dict[str, bytes | np.ndarray]]:
    """The KTX2 textures of each material's surface texture (module doc), computed, not written.

    surfaces: material -> (its surface TextureSource, its GGX roughness in [0, 1]); pixels and
    names as ``write_textures`` takes them. Returns (material -> MipChainTextures, relative
    file name -> what ``write_mip_chains`` writes there: a KTX2 file's bytes, encoded here
    through the texture-format table's chain encoder, or the PNG's (h, w, 3) uint8 codes).
    Materials sharing a surface texture and roughness share the files. ImageFormatError when
    a surface texture's size is not a multiple of 4 (KHR_texture_basisu);
    EncoderUnavailableError without the basisu encoder.
    """
    encode_chain = TEXTURE_FORMATS["ktx2"].encode_chain
    by_key: dict[tuple[TextureSource, float], MipChainTextures] = {}
    files: dict[str, bytes | np.ndarray] = {}
    taken = set(names.values())
    out = {}
    for material, (source, roughness) in surfaces.items():
        roughness = round(float(np.clip(roughness, mip_chains.MIN_ROUGHNESS, 1.0)), 6)
        key = (source, roughness)
        if key not in by_key:
            endings = {"normal": ".ktx2", "roughness": "_roughness.ktx2",
                       "fallback": "_roughness.png"}
            stem = _free_stem(os.path.splitext(names[source])[0], tuple(endings.values()),
                              taken)
            relative = {part: stem + ending for part, ending in endings.items()}
            surface, metallic_roughness = chain_levels(
                pixels[source], roughness, source.normal_map or source.height_map)
            files[relative["normal"]] = encode_chain(surface, f"{names[source]} (KTX2)")
            files[relative["roughness"]] = encode_chain(
                metallic_roughness, f"{names[source]} roughness (KTX2)")
            files[relative["fallback"]] = metallic_roughness[0]
            by_key[key] = MipChainTextures(relative["normal"], relative["roughness"],
                                           relative["fallback"])
        out[material] = by_key[key]
    return out, files


def write_mip_chains(files: dict[str, bytes | np.ndarray], out_dir: str) -> list[str]:
    """Write ``mip_chain_textures``' files under ``out_dir`` (KTX2 bytes as they are, the PNG
    8-bit); returns the paths."""
    written = []
    for relative, data in files.items():
        path = os.path.join(out_dir, relative)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if isinstance(data, bytes):
            written.append(ktx2.write_bytes(path, data))
        else:
            written.append(images.write_image(path, data, bits=8))
    return written
