"""Bake a scene (or one material on one mesh): maps, tangents, UV bounds, then each format.

    result = bake_scene(load_scene("scene.toml"), "out", formats=("glb", "osgt"))

Steps, each timed in ``BakeResult.seconds``: ``maps`` (height -> normal/packed textures, each
distinct texture once), ``meshes`` (primitives / mesh files), ``tangents`` (only for meshes whose
material reads a normal map), ``gltf`` and ``osgt`` (the writers). What a format leaves out and
why comes from ``plan.scene_plan`` and is listed in ``BakeResult.left_out``.

Nothing is written when the scene is invalid: materials, meshes and map files are all checked
before the first byte goes out, and the output folder is checked for writability before any
computation. The outputs are written all or none (surfmaps.files.outputs.StagedFolder): staged in a
hidden folder inside the output folder, then renamed into place; when a rename fails, what was
there before is restored.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from surfmaps import validate as validate_module
from surfmaps.apply import materials as apply_materials
from surfmaps.bake import _geometry, textures
from surfmaps.bake import gltf as gltf_writer
from surfmaps.bake import osg as osg_writer
from surfmaps.errors import OutputError, RenderUnavailableError, UsageError
from surfmaps.files import outputs, resources
from surfmaps.material import plan as plan_module
from surfmaps.material.records import (
    AUTO,
    AUTO_BITS,
    PRIMITIVES,
    Material,
    Scene,
    SceneMesh,
)
from surfmaps.material.surface import resolve_material_bits, supplied_normal_warning
from surfmaps.material.textures import texture_pixels
from surfmaps.mesh.meshes import Mesh
from surfmaps.render import preview
from surfmaps.select import budget


@dataclass(frozen=True)
class AssetFormat:
    """An output format of a bake: the plan target it is planned for (surfmaps.material.plan
    TARGETS) and its writer, ``write(baked: BakedScene, path) -> list of files written``; the
    file is ``<scene stem>.<name>``."""

    target: str
    write: Callable[[BakedScene, str], list[str]]


#: Output formats by name: binary glTF, glTF JSON + .bin + textures, OpenSceneGraph ASCII.
FORMATS = {
    "glb": AssetFormat("gltf", gltf_writer.write),
    "gltf": AssetFormat("gltf", gltf_writer.write),
    "osgt": AssetFormat("osgt", osg_writer.write),
}
DEFAULT_FORMATS = ("glb",)


@dataclass
class BakedMesh:
    """One mesh ready to write: geometry (with tangents when its material needs them), the
    material's name, the scene translation and the UV bounds (library v-up) or None."""

    name: str
    material: str
    mesh: Mesh
    translation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    uv_bounds: tuple[float, float, float, float] | None = None


@dataclass
class BakedScene:
    """Everything a writer needs: the scene, its plan for that writer's target, the baked meshes
    and the texture file of each material's texture names (relative to the output folder)."""

    scene: Scene
    plan: plan_module.ScenePlan
    meshes: list[BakedMesh]
    texture_files: dict[str, dict[str, str]]  # material -> texture name -> relative path
    out_dir: str
    #: material -> its KTX2 mip chains (surfmaps.bake.textures.MipChainTextures), when the
    #: bake's texture format is "ktx2"
    mip_chains: dict[str, textures.MipChainTextures] = field(default_factory=dict)


@dataclass
class BakeResult:
    """What a bake wrote. outputs: asset files; textures: texture files; plans: per target;
    left_out: (target, what, why); seconds: stage -> seconds; tangent_reports: per mesh;
    auto: per ``method = "auto"`` material, the method chosen, its measured error and fetches
    at the budget's elevation and what it left out (``resolve_auto``)."""

    outputs: list[str] = field(default_factory=list)
    textures: list[str] = field(default_factory=list)
    plans: dict[str, plan_module.ScenePlan] = field(default_factory=dict)
    left_out: list[tuple[str, str, str]] = field(default_factory=list)
    seconds: dict[str, float] = field(default_factory=dict)
    tangent_reports: list = field(default_factory=list)
    validation: dict[str, dict] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    previews: list[str] = field(default_factory=list)
    #: material -> what ``method = "auto"`` chose (surfmaps.select.budget.auto_report)
    auto: dict[str, dict] = field(default_factory=dict)
    #: material -> ``bits = "auto"``'s choice and every depth's cost (surfmaps.maps.encoding_choice)
    bits: dict[str, dict] = field(default_factory=dict)
    #: texture file (relative) -> bits written and what 8 / 16 bits cost (error, SSIM)
    encodings: dict[str, dict] = field(default_factory=dict)
    #: material -> its method and the texture files (relative) it reads
    materials: dict[str, dict] = field(default_factory=dict)

    def as_dict(self) -> dict:
        return {
            "outputs": self.outputs, "textures": self.textures,
            "plans": {target: p.as_dict() for target, p in self.plans.items()},
            "left_out": [{"format": t, "what": w, "why": y} for t, w, y in self.left_out],
            "seconds": self.seconds, "validation": self.validation, "warnings": self.warnings,
            "previews": self.previews, "auto": self.auto, "bits": self.bits,
            "encodings": self.encodings, "materials": self.materials,
        }

    def material_summaries(self) -> list[dict]:
        """One record per baked material, for a one-line report: name, method, textures
        (file, bits, and what the other depth would cost), validation (True / False / None when
        not run), how many items each format left out, and the auto choices."""
        summaries = []
        for name, info in self.materials.items():
            textures = []
            for file in info["textures"]:
                entry = self.encodings.get(file)
                if entry is None:
                    textures.append({"file": file})
                    continue
                costs = {cost["bits"]: cost for cost in entry["costs"]}
                other = costs.get(8 if entry["bits"] == 16 else 16)
                textures.append({"file": file, "bits": entry["bits"],
                                 "file_bytes": entry.get("file_bytes"), "other": other})
            validation = self.validation.get(name)
            summaries.append({
                "name": name, "method": info["method"], "textures": textures,
                "validated": None if validation is None else bool(validation.get("passed")),
                "left_out": len({(what, why) for _, what, why in self.left_out
                                 if what.startswith(f"{name}: ")}),
                "auto": self.auto.get(name), "bits_auto": self.bits.get(name)})
        return summaries


def prepare_meshes(scene: Scene, scene_plan: plan_module.ScenePlan, seconds: dict,
                   reports: list, policy=None) -> list[BakedMesh]:
    """Load/build every scene mesh, add tangents where the plan wants them, and UV bounds.
    policy: the surfmaps.files.resources.ResourcePolicy a mesh file's buffers must satisfy."""
    baked = []
    for index, item in enumerate(scene.meshes):
        start = time.perf_counter()
        # a mesh file's node world matrices, then the entry's rotation and scale (its
        # translation stays the writers' node translation)
        rotate_scale = item.matrix()
        rotate_scale[:3, 3] = 0.0
        if item.source in PRIMITIVES:
            loaded = [_geometry.placed(_geometry.primitive(item.source), rotate_scale)]
        else:
            loaded = [_geometry.placed(p.mesh, rotate_scale @ p.matrix)
                      for p in _geometry.load_placed(item.source,
                                                     _mesh_policy(item.source, policy))]
        seconds["meshes"] = seconds.get("meshes", 0.0) + time.perf_counter() - start
        plan = scene_plan.plans[item.material]
        for part, mesh in enumerate(loaded):
            start = time.perf_counter()
            if scene_plan.mesh_tangents[index]:
                mesh, report = _geometry.with_tangents(mesh)
                reports.append(report)
            else:
                mesh.tangents = None
            seconds["tangents"] = seconds.get("tangents", 0.0) + time.perf_counter() - start
            bounds = _geometry.uv_bounds(mesh) if plan.needs_uv_bounds else None
            name = item.name or mesh.name or f"mesh{index}"
            if len(loaded) > 1:
                name = f"{name}_{part}"
            baked.append(BakedMesh(name=name, material=item.material, mesh=mesh,
                                   translation=tuple(item.translation), uv_bounds=bounds))
    names = [m.name for m in baked]
    for i, mesh in enumerate(baked):  # OSG and glTF viewers find nodes by name: keep them unique
        if names.count(mesh.name) > 1:
            mesh.name = f"{mesh.name}_{i}"
    return baked


def _mesh_policy(source: str, policy):
    """The policy for a mesh file's buffers: the scene's, for a mesh inside its root (every mesh
    a scene names is); a mesh named by the user outside it (``--mesh``) gets its own
    (``resources.policy_for(source)``, with the same trust)."""
    if policy is None or policy.inside(os.path.dirname(os.path.realpath(source))):
        return policy
    return resources.policy_for(source, allow_outside=policy.allow_outside)


def resolve_auto(scene: Scene, result: BakeResult | None = None) -> Scene:
    """``scene`` with every used ``method = "auto"`` material replaced by the concrete one
    ``surfmaps.select.budget.resolve_material`` chooses (a copy; the input is not changed).

    Each choice is recorded in ``result.auto`` (and its time in ``result.seconds["auto"]``).
    Raises MaterialError when no method meets a material's budget."""
    def resolve(material):
        start = time.perf_counter()
        concrete, choice = budget.resolve_material(material)
        return concrete, budget.auto_report(concrete, choice, time.perf_counter() - start)

    return _resolve_used(scene, lambda m: m.method == AUTO, resolve, result, "auto")


def resolve_bits(scene: Scene, result: BakeResult | None = None) -> Scene:
    """``scene`` with every used ``bits = "auto"`` material given the smallest bit depth whose
    p95 normal encoding error is within its ``bits_tolerance_deg`` (a copy). Each choice and
    the measured cost of every depth go to ``result.bits``."""
    return _resolve_used(scene, lambda m: m.bits == AUTO_BITS, resolve_material_bits, result,
                         "bits")


def _resolve_used(scene: Scene, pending, resolve, result: BakeResult | None, what: str) -> Scene:
    """``scene`` (a copy) with each material a mesh uses and ``pending(material)`` says is not
    concrete replaced by ``resolve(material)[0]``; the report ``resolve`` returns beside it goes
    to ``result.<what>[name]`` and the time to ``result.seconds[what]``."""
    used = [m.material for m in scene.meshes]
    names = [n for n, m in scene.materials.items() if pending(m) and n in used]
    if not names:
        return scene
    materials = dict(scene.materials)
    for name in names:
        start = time.perf_counter()
        materials[name], report = resolve(scene.materials[name])
        if result is not None:
            getattr(result, what)[name] = report
            result.seconds[what] = result.seconds.get(what, 0.0) + time.perf_counter() - start
    return replace(scene, materials=materials)


def bake_scene(scene: Scene, out_dir: str | os.PathLike,
               formats: tuple[str, ...] = DEFAULT_FORMATS, *, validate: bool = True,
               previews: bool = True, policy=None, texture_format: str = "png") -> BakeResult:
    """Bake ``scene`` into ``out_dir`` in each of ``formats`` (see FORMATS).

    Textures are written once under ``out_dir/textures/`` and shared by every format (a .glb
    also embeds them). validate: render each material's preview against the CPU reference
    (surfmaps.validate) with the texels about to be written, before anything is written;
    a failure raises ValidationFailedError (exit code 4), no OpenGL context only adds a warning.
    previews: write each validated view's GPU picture to ``out_dir/previews/``. Validation also
    writes its report (per material and view: error statistics, NaN count, coverage, frame time,
    renderer) as ``out_dir/<scene>_validation.json``.
    A ``method = "auto"`` material is first resolved to the cheapest method meeting its
    ``error_budget`` (``resolve_auto``; the choice is in ``BakeResult.auto``).
    policy: the surfmaps.files.resources.ResourcePolicy mesh files' buffers must satisfy (the one
    the scene was loaded with; default: each mesh file's own).
    texture_format: one of surfmaps.bake.textures.BAKE_TEXTURE_FORMATS; "ktx2" adds each
    surface texture's fitted mip chains as KTX2 to the glTF outputs (surfmaps.bake.textures,
    docs/mips.md), the PNGs kept as their fallback; it needs a glb or gltf format.
    Returns a BakeResult; raises SurfmapsError subclasses before writing anything when an input
    is bad, OutputError before any computation when ``out_dir`` cannot be
    written. The outputs are written all or none: a failure while writing leaves ``out_dir``
    as it was.
    """
    formats = tuple(dict.fromkeys(formats))
    for fmt in formats:
        if fmt not in FORMATS:
            raise UsageError(f"unknown format {fmt!r} (one of {', '.join(FORMATS)})")
    if texture_format not in textures.BAKE_TEXTURE_FORMATS:
        raise UsageError(f"unknown texture format {texture_format!r} (one of "
                         f"{', '.join(textures.BAKE_TEXTURE_FORMATS)})")
    if texture_format == "ktx2" and not any(FORMATS[f].target == "gltf" for f in formats):
        raise UsageError("KTX2 textures go into glTF (KHR_texture_basisu): bake a glb or "
                         "gltf too")
    out_dir = os.fspath(out_dir)
    outputs.check_output_folder(out_dir)  # before minutes of auto, maps and validation
    result = BakeResult()
    # Plan, shaders and writers see concrete bit depths and methods only (bits first: the
    # method choice measures the height as the texture will store it).
    scene = resolve_bits(scene, result)
    scene = resolve_auto(scene, result)
    used = dict.fromkeys(item.material for item in scene.meshes)
    for name in used:
        warning = supplied_normal_warning(scene.materials[name])
        if warning:
            result.warnings.append(warning)
    for fmt in formats:
        target = FORMATS[fmt].target
        if target not in result.plans:
            result.plans[target] = plan_module.scene_plan(scene, target)
    any_plan = next(iter(result.plans.values()))
    seconds = result.seconds

    # Everything that can fail on input is done before the first write.
    meshes = prepare_meshes(scene, any_plan, seconds, result.tangent_reports, policy)

    start = time.perf_counter()
    sources = []
    for scene_plan in result.plans.values():
        sources.extend(s for s in scene_plan.textures if s not in sources)
    names = textures.texture_file_names(sources)
    for name, material_plan in any_plan.plans.items():
        result.materials[name] = {
            "method": scene.materials[name].method,
            "textures": [names[source] for source in
                         any_plan.material_textures.get(name, {}).values()]}
    pixels = {source: texture_pixels(source) for source in sources}
    seconds["maps"] = time.perf_counter() - start
    chains, chain_files = {}, {}
    if texture_format == "ktx2":
        start = time.perf_counter()
        gltf_plan = result.plans["gltf"]
        surfaces = {name: (by_name["u_surface_map"], gltf_writer.roughness_from_shininess(
                        scene.materials[name].shininess))
                    for name, by_name in gltf_plan.material_textures.items()
                    if "u_surface_map" in by_name}
        chains, chain_files = textures.mip_chain_textures(surfaces, pixels, names)
        for name, chain in chains.items():
            result.materials[name]["textures"] += [chain.normal, chain.roughness,
                                                   chain.roughness_fallback]
        seconds["mip_chains"] = time.perf_counter() - start
    start = time.perf_counter()
    for source in sources:
        costs = textures.encoding_report(source)
        if costs is not None:
            result.encodings[names[source]] = {"bits": source.bits, "costs": costs}
    seconds["encodings"] = time.perf_counter() - start

    if validate:
        start = time.perf_counter()
        reports = _validate_materials(scene, any_plan, pixels, result, keep_images=previews)
        seconds["validate"] = time.perf_counter() - start

    try:
        with outputs.StagedFolder(out_dir, prefix=".bake-") as staged:
            _write_outputs(staged, scene, formats, meshes, pixels, names,
                           reports if validate else [], validate and previews, result,
                           chains, chain_files)
            staged.commit()
    except OSError as error:  # a full disk or a folder made read-only meanwhile
        raise OutputError(f"cannot write ({error.strerror or error}); nothing was "
                                  f"written", path=out_dir) from None
    for target, scene_plan in result.plans.items():
        result.left_out.extend((target, what, why) for what, why in scene_plan.left_out)
    return result


def _write_outputs(staged: outputs.StagedFolder, scene: Scene, formats, meshes, pixels: dict,
                   names: dict, reports: list, previews: bool, result: BakeResult,
                   chains: dict, chain_files: dict) -> None:
    """Write every output of the bake into ``staged``'s staging folder; ``result`` lists the
    final paths (what ``staged.commit`` moves them to). chains / chain_files: the KTX2 mip
    chains (``textures.mip_chain_textures``), empty for a PNG bake."""
    stage = staged.stage
    seconds = result.seconds
    start = time.perf_counter()
    result.textures = [staged.final(p) for p in textures.write_textures(pixels, names, stage)]
    result.textures += [staged.final(p) for p in textures.write_mip_chains(chain_files, stage)]
    for source, name in names.items():
        if name in result.encodings:
            result.encodings[name]["file_bytes"] = os.path.getsize(os.path.join(stage, name))
    if previews and reports:
        folder = os.path.dirname(staged.path(os.path.join("previews", "x")))
        for report in reports:
            result.previews.extend(staged.final(p) for p in
                                   validate_module.write_previews(report, folder))
    seconds["maps"] += time.perf_counter() - start

    stem = os.path.splitext(os.path.basename(scene.path or "scene"))[0]
    if reports and result.validation:
        report_path = staged.path(f"{stem}_validation.json")
        with open(report_path, "w", encoding="utf-8") as handle:
            # NaN/Infinity as null plus a flag: the report stays valid JSON
            json.dump(outputs.finite_json(json.loads(json.dumps(result.validation, default=str))),
                      handle, indent=2, allow_nan=False)
        result.outputs.append(staged.final(report_path))
    for fmt in formats:
        target = FORMATS[fmt].target
        scene_plan = result.plans[target]
        texture_files = {material: {name: names[source] for name, source in by_name.items()}
                         for material, by_name in scene_plan.material_textures.items()}
        baked = BakedScene(scene=scene, plan=scene_plan, meshes=meshes,
                           texture_files=texture_files, out_dir=stage,
                           mip_chains=chains if target == "gltf" else {})
        start = time.perf_counter()
        path = staged.path(f"{stem}.{fmt}")
        result.outputs.extend(staged.final(p) for p in FORMATS[fmt].write(baked, path))
        seconds[target] = seconds.get(target, 0.0) + time.perf_counter() - start


def bake_material(material: Material, mesh: str, out_dir: str | os.PathLike,
                  formats: tuple[str, ...] = DEFAULT_FORMATS, *, validate: bool = True
                  ) -> BakeResult:
    """Bake one material on one mesh (a mesh file or a primitive name)."""
    scene = Scene(materials={material.name: material},
                  meshes=[SceneMesh(source=mesh, material=material.name)],
                  path=material.path or material.name)
    return bake_scene(scene, out_dir, formats, validate=validate)


def _validate_materials(scene: Scene, scene_plan, pixels: dict, result: BakeResult, *,
                        keep_images: bool = False) -> list:
    """surfmaps.validate per used material, on the texels the bake is about to write; returns
    the reports (raises ValidationFailedError on the first failure)."""
    reports = []
    for name in scene_plan.plans:
        sources = scene_plan.material_textures.get(name, {})
        surface = pixels.get(sources["u_surface_map"]) if "u_surface_map" in sources else None
        base = pixels.get(sources["u_base_color_map"]) if "u_base_color_map" in sources else None
        try:
            report = validate_module.validate_material(scene.materials[name], surface,
                                                       base_color_map=base,
                                                       keep_images=keep_images,
                                                       picture_size=preview.PICTURE_SIZE)
        except RenderUnavailableError as error:
            result.warnings.append(f"validation skipped (no OpenGL): {error}")
            return reports
        result.validation[name] = report.as_dict() if hasattr(report, "as_dict") else \
            {"passed": report.passed}
        validate_module.check(report)
        reports.append(report)
    return reports


def bake_with_models(scene: Scene, out_dir: str | os.PathLike,
                     formats: tuple[str, ...] = DEFAULT_FORMATS, *, validate: bool = True,
                     previews: bool = True, policy=None, texture_format: str = "png"
                     ) -> BakeResult:
    """``bake_scene`` for a scene that may also name ``[[models]]``: every model is loaded,
    checked, applied and validated first, then the scene's meshes are baked (when it has any)
    and each model is written as ``out_dir/<model stem>.<glb|gltf>`` for each glTF format
    (``<stem>_model`` when that is the scene's own name); an .osgt is never made from a user's
    model (listed in ``left_out``). policy: the surfmaps.files.resources.ResourcePolicy of every file
    the scene and its models refer to. texture_format: ``bake_scene``'s, for the scene's
    meshes; a model's textures stay as ``apply`` writes them (``left_out`` says so; ``surfmaps
    mips`` turns a written model's textures into KTX2). Returns the BakeResult with the
    models' files, validation and warnings added."""
    prepared = [(model, apply_materials.prepare(model.source,
                                {gltf: scene.materials[name] for gltf, name in
                                 model.apply.items()}, validate=validate, policy=policy))
                for model in scene.models]
    result = bake_scene(scene, out_dir, formats, validate=validate, previews=previews,
                        policy=policy, texture_format=texture_format) \
        if scene.meshes else BakeResult()
    out_dir = os.fspath(out_dir)
    os.makedirs(out_dir, exist_ok=True)
    scene_stem = os.path.splitext(os.path.basename(scene.path or "scene"))[0]
    for model, ready in prepared:
        stem = os.path.splitext(os.path.basename(model.source))[0]
        if stem == scene_stem and scene.meshes:
            stem = f"{stem}_model"
        for fmt in dict.fromkeys(formats):
            if fmt == "osgt":
                result.left_out.append(("osgt", f"model {model.source}",
                                        "a user's glTF model is written as glTF only"))
                continue
            if texture_format == "ktx2":
                result.left_out.append((fmt, f"model {model.source}: KTX2 textures",
                                        "a model's textures are written as apply writes them "
                                        "(PNG); run surfmaps mips on the written model"))
            apply_materials.write(ready, os.path.join(out_dir, f"{stem}.{fmt}"))
        result.outputs.extend(ready.result.outputs)
        result.warnings.extend(f"{model.source}: {w}" for w in ready.result.warnings)
        for key, report in ready.result.validation.items():
            result.validation[f"{stem}:{key}"] = report
    return result
