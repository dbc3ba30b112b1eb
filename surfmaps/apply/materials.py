"""Apply surfmaps materials to a user's glTF model: everything else of the model is kept.

For each glTF material named in the assignment, the surfmaps material's surface texture (RGB
normal, or RGBA normal + height for the parallax methods, baked as ``bake`` bakes it) is
embedded as a new image and texture and becomes the material's ``normalTexture``; its
``SURFMAPS_parallax`` extension (method, parameters, ``heightTexture``; docs/gltf-extension.md)
and ``extras.surfmaps`` (method, shininess, ambient, specular, defines) are added, mirrored under
``extras`` as the bake does; TANGENT is added (MikkTSpace, ``surfmaps.mesh.gltf_tangents``) to the
primitives of those materials that have none. The model's own base colour, metallic-roughness,
occlusion and emissive textures, every other material, node, animation, skin and buffer byte
stay as they were (``surfmaps.gltf.document`` edits the document in place; the replaced normal
texture, if any, stays in the file, unused by that material).

All checks and the validation (the GLSL preview of each applied material against the CPU
reference, ``surfmaps.validate``) run before the output is written (atomically,
``surfmaps.gltf.save``). With ``silhouettes`` each primitive of the
material gets its ``uvBounds``. Not supported yet: ``maxmip`` (its max-pyramid atlas), a UV
repeat of the map over the model's UVs.
"""

from __future__ import annotations

import copy
import os
import tempfile
import time
from dataclasses import dataclass, field

from surfmaps import validate as validate_module
from surfmaps.errors import InputError, RenderUnavailableError, UsageError
from surfmaps.files import images, outputs
from surfmaps.files.formats import PNG
from surfmaps.gltf import accessors, attributes, edit
from surfmaps.gltf import document as gltf_document
from surfmaps.gltf import save as gltf_save
from surfmaps.gltf.document import CLAMP_TO_EDGE, LINEAR, LINEAR_MIPMAP_LINEAR, REPEAT
from surfmaps.material import plan as plan_module
from surfmaps.material.parameters import EXTENSION, parallax_extension
from surfmaps.material.records import (
    AUTO,
    NORMAL_MAPPED_METHODS,
    PARALLAX_METHODS,
    PYRAMID_METHODS,
    Material,
)
from surfmaps.material.textures import texture_pixels
from surfmaps.mesh import gltf_tangents, silhouette
from surfmaps.select import budget


@dataclass
class ApplyResult:
    """What ``apply_materials`` wrote: the output files, glTF material name -> surfmaps
    material name, the tangent report per primitive, validation per applied material (its
    ``ValidationReport.as_dict``), warnings and stage seconds."""

    outputs: list[str] = field(default_factory=list)
    applied: dict[str, str] = field(default_factory=dict)
    tangents: list = field(default_factory=list)
    validation: dict[str, dict] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    seconds: dict[str, float] = field(default_factory=dict)

    def as_dict(self) -> dict:
        return {"outputs": self.outputs, "applied": self.applied,
                "tangents": [t.as_dict() for t in self.tangents],
                "validation": self.validation, "warnings": self.warnings,
                "seconds": self.seconds}


def material_index(doc, key: str) -> int:
    """The index of the glTF material named ``key`` (its ``name``, or ``materials[N]`` / ``N``
    for an index). Raises UsageError naming the model's materials."""
    entries = doc.items("materials")
    names = [entry.get("name") or f"materials[{i}]" for i, entry in enumerate(entries)]
    matches = [i for i, name in enumerate(names) if name == key]
    if len(matches) == 1:
        return matches[0]
    if len(matches) > 1:
        raise UsageError(f"{len(matches)} materials are named {key!r}; name one by index "
                         f"(materials[N])", path=doc.path)
    text = key[len("materials["):-1] if key.startswith("materials[") and key.endswith("]") \
        else key
    if text.isdigit() and int(text) < len(entries):
        return int(text)
    raise UsageError(f"no material {key!r} (materials: {', '.join(names) or 'none'})",
                     path=doc.path)


def _checked_material(material: Material, where: str) -> Material:
    if material.method == AUTO:
        material, _choice = budget.resolve_material(material)
    if material.method not in NORMAL_MAPPED_METHODS:
        raise UsageError(f"{where}: method {material.method} reads no normal map, so there is "
                         f"nothing to apply (one of {', '.join(NORMAL_MAPPED_METHODS)})")
    if material.method in PYRAMID_METHODS:
        raise UsageError(f"{where}: method {material.method} is not supported on a model yet "
                         f"(its max-pyramid atlas)")
    return material


def _add_uv_bounds(doc, materials: set[int]) -> None:
    """The SURFMAPS_parallax ``uvBounds`` of every primitive of ``materials`` (silhouettes):
    [u_min, u_max, v_min, v_max] of the TEXCOORD_0 its triangles use, in glTF's v-down UVs
    (docs/gltf-extension.md), on the primitive and mirrored under its extras."""
    for _m, _p, label, prim in gltf_document.primitives(doc):
        if prim.get("material") not in materials or "TEXCOORD_0" not in prim["attributes"]:
            continue
        faces = gltf_document.primitive_faces(doc, prim, label)
        if len(faces) == 0:
            continue
        low, high = silhouette.used_uv_range(
            accessors.read_accessor(doc, prim["attributes"]["TEXCOORD_0"]), faces, label)
        bounds = {"uvBounds": [float(low[0]), float(high[0]), float(low[1]), float(high[1])]}
        gltf_document.set_extension(doc, prim, EXTENSION, bounds)
        extras = prim.get("extras") if isinstance(prim.get("extras"), dict) else {}
        extras[EXTENSION] = dict(bounds)
        prim["extras"] = extras


def _split_off_primitives_without_uvs(doc, materials: set[int], warnings: list[str]) -> None:
    """Primitives of the ``materials`` being applied that have no TEXCOORD_0 (the UV set the
    applied normal and height textures are read with; a textured material on such a primitive
    is an error to the Khronos validator) keep their material as it was: they are moved to a
    copy of it, appended to ``materials``, with a warning per material. Raises UsageError when
    none of a material's primitives has TEXCOORD_0 (there is nothing to apply it to)."""
    entries = doc.items("materials")
    without: dict[int, list] = {}
    used: dict[int, int] = {}
    for _m, _p, label, prim in gltf_document.primitives(doc):
        index = prim.get("material")
        if index in materials:
            used[index] = used.get(index, 0) + 1
            if "TEXCOORD_0" not in prim["attributes"]:
                without.setdefault(index, []).append((label, prim))
    for index, members in without.items():
        name = entries[index].get("name") or f"materials[{index}]"
        if len(members) == used[index]:
            raise UsageError(f"{name}: none of its primitives has TEXCOORD_0, the UV set the "
                             f"applied normal texture is read with", path=doc.path)
        doc.json["materials"].append(copy.deepcopy(entries[index]))
        kept = len(doc.json["materials"]) - 1
        for _label, prim in members:
            prim["material"] = kept
        labels = gltf_tangents.labelled([label for label, _ in members])
        warnings.append(f"{labels}: no TEXCOORD_0, so not given {name!r}: it stays as it was "
                        f"there (a copy, materials[{kept}])")


def _png_bytes(texels) -> bytes:
    bits = 16 if texels.dtype.itemsize == 2 else 8
    with tempfile.TemporaryDirectory() as folder:
        path = images.write_image(os.path.join(folder, "texture" + PNG.suffix), texels,
                                  bits=bits)
        with open(path, "rb") as handle:
            return handle.read()


@dataclass
class PreparedModel:
    """A model with materials applied in memory, checked and validated, not yet written."""

    doc: object
    result: ApplyResult


def apply_materials(model: str | os.PathLike, assignments: dict[str, Material],
                    output: str | os.PathLike, *, validate: bool = True, policy=None
                    ) -> ApplyResult:
    """Write ``model`` to ``output`` (.glb or .gltf) with the surfmaps materials of
    ``assignments`` (glTF material name or index -> Material) applied (see the module doc).

    Raises UsageError (unknown material, a method with nothing to apply), MeshError /
    InputError (the model), ValidationFailedError (a preview disagrees with the reference;
    nothing is written), OutputError before any work when ``output``'s folder cannot be made
    (it is made when missing). Without an OpenGL context validation is skipped with a
    warning."""
    outputs.check_output_folder(os.path.dirname(os.path.abspath(os.fspath(output))))
    prepared = prepare(model, assignments, validate=validate, policy=policy)
    return write(prepared, output)


def write(prepared: PreparedModel, output: str | os.PathLike) -> ApplyResult:
    """Save a prepared model (atomically, ``gltf_save.save``); returns its ApplyResult with
    the files written added to ``outputs``."""
    start = time.perf_counter()
    prepared.result.outputs.extend(gltf_save.save(prepared.doc, output))
    prepared.result.seconds["write"] = prepared.result.seconds.get("write", 0.0) + \
        time.perf_counter() - start
    return prepared.result


def prepare(model: str | os.PathLike, assignments: dict[str, Material], *,
            validate: bool = True, policy=None) -> PreparedModel:
    """Everything ``apply_materials`` does but the write: load, check, bake the textures,
    validate, edit the document in memory."""
    doc, (result,) = edit.open_and_edit(
        model, [lambda doc: _apply(doc, assignments, validate)], policy=policy)
    return PreparedModel(doc=doc, result=result)


def _apply(doc, assignments: dict[str, Material], validate: bool) -> ApplyResult:
    """The edit ``prepare`` runs on the open document: check, bake, validate, change it."""
    started = time.perf_counter()
    result = ApplyResult()
    if not assignments:
        raise UsageError("no material to apply", path=doc.path)
    problems_before = set(attributes.problems(doc))
    chosen: dict[int, tuple[str, Material]] = {}
    for key, material in assignments.items():
        index = material_index(doc, key)
        if index in chosen:
            raise UsageError(f"materials[{index}] is assigned twice", path=doc.path)
        chosen[index] = (key, _checked_material(material, f"{doc.path}: {key}"))
    baked = {}
    for index, (key, material) in chosen.items():
        plan = plan_module.needs(material, 1)
        source = plan_module.texture_sources(material, plan)["u_surface_map"]
        baked[index] = (plan, texture_pixels(source))
    result.seconds["textures"] = time.perf_counter() - started

    if validate:
        start = time.perf_counter()
        for index, (key, material) in chosen.items():
            try:
                report = validate_module.validate_material(material, baked[index][1])
            except RenderUnavailableError as error:
                result.warnings.append(f"validation skipped (no OpenGL): {error}")
                break
            result.validation[key] = report.as_dict()
            validate_module.check(report)
        result.seconds["validate"] = time.perf_counter() - start

    _split_off_primitives_without_uvs(doc, set(chosen), result.warnings)
    for index, (key, material) in chosen.items():
        plan, texels = baked[index]
        entry = doc.items("materials")[index]
        wrap = REPEAT if material.edges == "wrap" else CLAMP_TO_EDGE
        image = gltf_document.add_image(doc, _png_bytes(texels), PNG.mime_type,
                                        name=f"{material.name}_surfmaps")
        texture = gltf_document.add_texture(doc, image, {
            "magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR, "wrapS": wrap, "wrapT": wrap})
        gltf_document.set_normal_texture(doc, index, texture)
        if material.method in PARALLAX_METHODS:
            ext = parallax_extension(material, plan, texture)
        else:
            ext = {"method": material.method}
        gltf_document.set_extension(doc, entry, EXTENSION, ext)
        extras = entry.get("extras") if isinstance(entry.get("extras"), dict) else {}
        extras["surfmaps"] = {
            "method": material.method, "shininess": float(material.shininess),
            "ambient": [float(x) for x in material.ambient],
            "specular": [float(x) for x in material.specular],
            "defines": {k: True if v is None else v for k, v in plan.defines.items()},
            "material": material.name}
        extras[EXTENSION] = dict(ext)
        entry["extras"] = extras
        result.applied[entry.get("name") or f"materials[{index}]"] = material.name

    _add_uv_bounds(doc, {i for i, (_k, m) in chosen.items() if m.silhouettes})
    start = time.perf_counter()
    result.tangents = gltf_tangents.add_tangents(doc, materials=set(chosen))
    result.warnings += [f"{labels}: no tangents: {reason}" for labels, reason in
                        gltf_tangents.skipped_by_reason(result.tangents,
                                                        ignore=("not a material asked for",))]
    result.seconds["tangents"] = time.perf_counter() - start
    # the safety net of "no output gains a validator error its input did not have"
    gained = [p for p in attributes.problems(doc) if p not in problems_before]
    if gained:
        more = f" (and {len(gained) - 1} more)" if len(gained) > 1 else ""
        raise InputError(f"applying would make an invalid glTF: {gained[0]}{more}",
                         path=doc.path)
    result.seconds["prepare"] = time.perf_counter() - started
    return result
