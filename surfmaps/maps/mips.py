"""Mip chains to files: one texture to KTX2 (or to a folder of 16-bit PNG levels), and every
normal texture of a user's glTF, in place (docs/mips.md).

``texture_chain`` reads a normal map (RGB, or the RGB of a packed RGBA map) and a roughness
(constant, map, or an ORM/metallicRoughness texture's G) and builds the chain
(``mip_chains.build_chain``). ``write_ktx2_pair`` writes it as two KTX2 files (normal, and the
roughness as gray RGB beside it); ``write_png_levels`` writes every level of both, uncompressed,
as 16-bit PNG (``NAME_normal_L<i>.png``, ``NAME_roughness_L<i>.png``), all or none.

``add_ktx2_mips`` edits a ``gltf_document.GltfDocument``: each material's normal texture and its
metallicRoughness texture get KTX2 versions holding the fitted chains through
KHR_texture_basisu, the original image kept as the fallback ``source`` unless told otherwise;
the metallicRoughness chain keeps its other channels (occlusion in R, metallic in B: level 0
as stored, lower levels their plain footprint means) and its own size, which may differ from
the normal texture's (its roughness is resampled to the normal's size for the fit, and the
fitted roughness back to each of its levels). Everything else in the document stays as
it was (``gltf_save.save`` writes it).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from surfmaps.errors import ImageFormatError, InputError, UsageError
from surfmaps.files import formats, images, ktx2, limits, outputs
from surfmaps.gltf import document as gltf_document
from surfmaps.maps import mip_chains, normals


@dataclass
class TextureChain:
    """A built chain and what it came from: ``chain`` (mip_chains.Chain), ``name`` (file stem)."""

    chain: mip_chains.Chain
    name: str

    @property
    def levels(self) -> list:
        return self.chain.levels


def _read(path: str, max_pixels) -> np.ndarray:
    return images.read_image(path, max_pixels=max_pixels).pixels


def texture_chain(texture: str, roughness="0.5", *, rule: str = "surfmaps", fast: bool = False,
                  max_pixels=limits.DEFAULT_MAX_PIXELS) -> TextureChain:
    """Read a normal map and a roughness and build its chain.

    texture: a normal map file (RGB codes, or a packed RGBA map whose RGB is the normal).
    roughness: a number in [0, 1] (as text or float) or a file: one channel, or the G channel
    of an RGB(A) file (glTF metallicRoughness / ORM); a file of another size than the normal
    map is resampled to it (``mip_chains.roughness_map``, edges clamped). rule: one of
    ``mip_chains.RULES``; fast: ``mip_chains.build_chain``'s (no normal fit on level 1).
    """
    pixels = _read(texture, max_pixels)
    if pixels.shape[2] < 3:
        raise ImageFormatError("a normal map needs 3 or 4 channels, this has "
                               f"{pixels.shape[2]}", path=texture)
    normal = mip_chains.unit_normals(pixels, encoded=True, what="normal map")
    value = _number(roughness)
    if value is None:
        rough_pixels = _read(os.fspath(roughness), max_pixels)
        try:
            # RGB(A): the G channel (ORM / metallicRoughness); gray or gray + alpha: gray.
            base = mip_chains.roughness_map(
                rough_pixels if rough_pixels.shape[2] >= 3 else rough_pixels[..., 0],
                normal.shape[:2])
        except InputError as error:
            raise type(error)(error.reason, path=os.fspath(roughness)) from None
    else:
        try:
            base = mip_chains.roughness_map(value, normal.shape[:2])
        except UsageError as error:
            raise UsageError(error.reason, path=texture) from None
    chain = mip_chains.build_chain(normal, base, rule=rule, fast=fast)
    return TextureChain(chain, os.path.splitext(os.path.basename(texture))[0])


def _number(value):
    if isinstance(value, (int, float)):
        return float(value)
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


def normal_codes(level: mip_chains.Level, bits: int) -> np.ndarray:
    """(h, w, 3) unsigned codes of a level's normals (docs/conventions.md §8)."""
    return normals.encode(level.normal, bits)


def roughness_codes(level: mip_chains.Level, bits: int) -> np.ndarray:
    """(h, w) unsigned codes of a level's perceptual roughness."""
    return images.quantize(level.roughness, bits)


def roughness_path(normal_path: str) -> str:
    """Where the roughness KTX2 goes beside a normal KTX2: ``NAME_roughness.ktx2``."""
    stem, ext = os.path.splitext(normal_path)
    return f"{stem}_roughness{ext or '.ktx2'}"


def write_ktx2_pair(chain: TextureChain, path: str, *, uastc_level: int = 2) -> list[str]:
    """Write the normal chain to ``path`` and the roughness chain (gray RGB) beside it
    (``roughness_path``), each a UASTC KTX2 with every level; returns both paths. Both are
    encoded before either is written (each write atomic)."""
    normal_levels = [normal_codes(lv, 8) for lv in chain.levels]
    rough_levels = [np.repeat(roughness_codes(lv, 8)[..., None], 3, axis=2)
                    for lv in chain.levels]
    second = roughness_path(path)
    rough = ktx2.encode_levels_bytes(rough_levels, uastc_level=uastc_level,
                                     what="roughness map", name=second)
    normal = ktx2.encode_levels_bytes(normal_levels, uastc_level=uastc_level, what="normal map",
                                      name=path)
    # Both encoded before either is written: a failed encode leaves neither file.
    ktx2.write_bytes(second, rough)
    ktx2.write_bytes(path, normal)
    return [path, second]


def write_png_levels(chain: TextureChain, folder: str, *, png_compression=images.PNG_DEFAULT_LEVEL
                     ) -> list[str]:
    """Every level of both chains as 16-bit PNG in ``folder``: ``NAME_normal_L<i>.png`` (RGB
    codes) and ``NAME_roughness_L<i>.png`` (one channel), all written or none."""
    with outputs.StagedFolder(folder) as staged:
        for i, level in enumerate(chain.levels):
            images.write_image(staged.path(f"{chain.name}_normal_L{i}.png"), normal_codes(level, 16),
                           bits=16, png_compression=png_compression)
            images.write_image(staged.path(f"{chain.name}_roughness_L{i}.png"),
                           roughness_codes(level, 16), bits=16, png_compression=png_compression)
        return staged.commit()


# ---------------------------------------------------------------------------------------------
# glTF


@dataclass
class MaterialResult:
    """What ``add_ktx2_mips`` did for one material: ``status`` ("converted", "skipped"),
    the textures it gave KTX2 chains, and notes (why skipped, what was assumed)."""

    material: int
    name: str
    status: str
    textures: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    levels: int = 0

    def as_dict(self) -> dict:
        return {"material": self.material, "name": self.name, "status": self.status,
                "textures": list(self.textures), "levels": self.levels,
                "notes": list(self.notes)}

    def summary(self) -> str:
        label = self.name or f"material {self.material}"
        if self.status == "converted":
            return (f"{label}: {len(self.textures)} texture(s) → KTX2, {self.levels} levels "
                    f"(textures {', '.join(map(str, self.textures))})")
        return f"{label}: skipped ({'; '.join(self.notes)})"


def _texture_pixels(doc, texture_index: int, what: str) -> tuple[np.ndarray, int]:
    textures = doc.items("textures")
    if not isinstance(texture_index, int) or not 0 <= texture_index < len(textures):
        raise doc.fail(f"{what} names texture {texture_index}, which does not exist")
    source = textures[texture_index].get("source")
    if not isinstance(source, int):
        raise ImageFormatError(f"{what}: texture {texture_index} has no PNG/JPEG source",
                               path=doc.path)
    data = gltf_document.image_bytes(doc, source)
    name = f"{doc.path} images[{source}]"
    # The format by the bytes' signature (the texture-format table), whatever the image claims.
    texture_format = formats.of_bytes(data)
    suffix = (texture_format if texture_format and texture_format.decoder else formats.PNG).suffix
    return images.read_image_bytes(data, suffix=suffix, name=name).pixels, source


def _ktx2_bytes(levels: list, what: str, uastc_level: int) -> bytes:
    return ktx2.encode_levels_bytes(levels, uastc_level=uastc_level, what=what)


def _attach(doc, texture_index: int, image_index: int, fallback: bool) -> None:
    texture = doc.json["textures"][texture_index]
    gltf_document.set_extension(doc, texture, gltf_document.BASISU_EXTENSION,
                                {"source": image_index},
                                required=not fallback)
    if not fallback:
        texture.pop("source", None)


def _edge_modes(doc, texture_index: int) -> tuple[str, str]:
    """(rows, columns) edge modes of a texture for ``mip_chains.resample``: its sampler's wrapT
    and wrapS (default REPEAT, glTF 2.0 §5.26); CLAMP_TO_EDGE and MIRRORED_REPEAT read as
    "clamp" (at half a texel beyond the edge a mirror reads the edge texel itself)."""
    texture = doc.items("textures")[texture_index]
    samplers = doc.items("samplers")
    index = texture.get("sampler")
    sampler = samplers[index] if isinstance(index, int) and 0 <= index < len(samplers) else {}
    return tuple("wrap" if sampler.get(key, gltf_document.REPEAT) == gltf_document.REPEAT
                 else "clamp" for key in ("wrapT", "wrapS"))


def _metallic_roughness_levels(mr_pixels: np.ndarray, chain, factor: float, edge) -> list:
    """The metallicRoughness chain at the texture's own size, as 8-bit (h, w, 3) codes per
    level: level 0 as stored; below, R and B (occlusion, metallic) the footprint means of the
    stored texture and G the fitted roughness ÷ ``factor``, taken from the normal chain's level
    of the same size, or else from its coarsest level at least as large in both axes, brought
    to this size by ``mip_chains.resample`` (footprint means). A level at least as large as
    the normal map in both axes keeps the footprint mean of the stored G (no normal detail lies
    inside its texels)."""
    rgb0 = mr_pixels[..., :3] if mr_pixels.shape[2] >= 3 else np.repeat(mr_pixels[..., :1], 3,
                                                                         axis=2)
    rgb0 = rgb0.astype(np.float32)
    sizes = mip_chains.level_sizes(*rgb0.shape[:2])
    normal_sizes = [level.size for level in chain.levels]
    out = [images.quantize(np.clip(rgb0, 0.0, 1.0), 8)]
    for size, means in zip(sizes[1:], mip_chains.footprint_means(rgb0, sizes[1:])):
        rgb = means.astype(np.float32)
        base_h, base_w = normal_sizes[0]
        if not (size[0] >= base_h and size[1] >= base_w):
            fits = [i for i, (h, w) in enumerate(normal_sizes) if h >= size[0] and w >= size[1]]
            source = chain.levels[max(fits) if fits else 0].roughness
            rough = mip_chains.resample(source, size, edge)
            rgb[..., 1] = np.clip(rough / max(factor, 1e-6), 0.0, 1.0)
        out.append(images.quantize(np.clip(rgb, 0.0, 1.0), 8))
    return out


def add_ktx2_mips(doc, *, fallback: bool = True, rule: str = "surfmaps", fast: bool = False,
                  uastc_level: int = 2) -> list[MaterialResult]:
    """Give every material's normal texture and metallicRoughness texture a KTX2 (UASTC)
    version holding the chains of ``rule``, through KHR_texture_basisu (module doc).

    Roughness the chain starts from: ``roughnessFactor`` (default 1) times the texture's G
    channel, where the material has one; the KTX2's G is the level's roughness divided by the
    factor (clipped to 1), so the shader's product gives the fitted roughness. A material
    without a metallicRoughness texture keeps its constant roughness and gets only its normal
    chain (notes say so). Normal texture ``scale`` is applied before fitting and undone in the
    stored codes. A metallicRoughness texture of another size than the normal texture is
    resampled to the normal's size for the fit (``mip_chains.roughness_map``, edge modes from its
    sampler, ``_edge_modes``) and gets its chain at its own size
    (``_metallic_roughness_levels``). A material with a texture whose size is not a multiple of
    4 is left as it was (status "skipped", with the reason). Each texture is converted once, for
    the first material that uses it (a note names the others). fallback: keep the PNG/JPEG as
    the texture's ``source``; without it the source is removed and the extension required.
    fast: ``mip_chains.build_chain``'s (no normal fit on level 1).
    """
    results = []
    done: dict[int, int] = {}
    for index, material in enumerate(doc.items("materials")):
        name = str(material.get("name") or "")
        result = MaterialResult(index, name, "skipped")
        results.append(result)
        normal_info = material.get("normalTexture")
        if not isinstance(normal_info, dict):
            result.notes.append("no normal texture")
            continue
        t_normal = normal_info.get("index")
        if t_normal in done:
            result.notes.append(f"normal texture {t_normal} already converted for material "
                                f"{done[t_normal]}")
            continue
        pbr = material.get("pbrMetallicRoughness") or {}
        mr_info = pbr.get("metallicRoughnessTexture")
        t_mr = mr_info.get("index") if isinstance(mr_info, dict) else None
        factor = float(pbr.get("roughnessFactor", 1.0))
        scale = float(normal_info.get("scale", 1.0))
        pixels, _ = _texture_pixels(doc, t_normal, f"materials[{index}].normalTexture")
        height, width = pixels.shape[:2]
        if width % 4 or height % 4:
            result.notes.append(f"normal texture is {width} x {height}, not a multiple of 4 "
                                "(KHR_texture_basisu)")
            continue
        codes = pixels[..., :3] * 2.0 - 1.0
        codes[..., :2] *= scale
        normal = mip_chains.unit_normals(codes)
        mr_pixels = None
        edge = ("clamp", "clamp")
        if t_mr is not None and t_mr in done:
            result.notes.append(f"metallicRoughness texture {t_mr} already converted: its "
                                "roughness chain is not refitted")
            t_mr = None
        if t_mr is not None:
            mr_pixels, _ = _texture_pixels(doc, t_mr, f"materials[{index}].metallicRoughness")
            mr_height, mr_width = mr_pixels.shape[:2]
            if mr_width % 4 or mr_height % 4:
                result.notes.append(f"metallicRoughness texture is {mr_width} x {mr_height}, "
                                    "not a multiple of 4 (KHR_texture_basisu)")
                continue
            green = mr_pixels[..., 1] if mr_pixels.shape[2] > 1 else mr_pixels[..., 0]
            edge = _edge_modes(doc, t_mr)
            if (mr_height, mr_width) != (height, width):
                result.notes.append(f"metallicRoughness texture is {mr_width} x {mr_height}, "
                                    f"the normal texture {width} x {height}: its roughness "
                                    f"resampled to the normal's size (edges: {edge[1]} in S, "
                                    f"{edge[0]} in T) for the fit")
            base = mip_chains.roughness_map(np.clip(green * factor, 0.0, 1.0), (height, width),
                                            edge=edge)
        else:
            base = mip_chains.roughness_map(min(max(factor, 0.0), 1.0), (height, width))
            result.notes.append("no metallicRoughness texture: the constant roughness "
                                f"{factor:g} is what the normal chain was fitted to")
        chain = mip_chains.build_chain(normal, base, rule=rule, fast=fast)
        stored = []
        for level in chain.levels:
            n = level.normal.copy()
            if scale != 1.0 and scale != 0.0:
                n[..., :2] /= scale
            stored.append(normals.encode(mip_chains.unit_normals(n), 8))
        label = f"{doc.path} materials[{index}]"
        image = gltf_document.add_image(doc, _ktx2_bytes(stored, f"{label} normal texture",
                                                         uastc_level),
                                        "image/ktx2", name=f"{name or index}_normal_mips")
        _attach(doc, t_normal, image, fallback)
        done[t_normal] = index
        result.textures.append(t_normal)
        if mr_pixels is not None:
            levels = _metallic_roughness_levels(mr_pixels, chain, factor, edge)
            image = gltf_document.add_image(
                doc, _ktx2_bytes(levels, f"{label} metallicRoughness texture", uastc_level),
                "image/ktx2", name=f"{name or index}_metallicRoughness_mips")
            _attach(doc, t_mr, image, fallback)
            done[t_mr] = index
            result.textures.append(t_mr)
        result.status = "converted"
        result.levels = len(chain.levels)
    return results
