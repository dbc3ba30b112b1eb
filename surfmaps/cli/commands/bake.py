"""surfmaps bake SCENE.toml -o OUT: shader-ready glTF / OpenSceneGraph assets of a scene."""

import click

from surfmaps.bake import scene as bake
from surfmaps.bake.textures import BAKE_TEXTURE_FORMATS
from surfmaps.cli.options import INPUT_FILE, resource_options
from surfmaps.cli.output import emit, json_option, log, quiet_option, reports_errors
from surfmaps.errors import UsageError
from surfmaps.files import resources
from surfmaps.material import inputs
from surfmaps.material.records import PRIMITIVES

_FORMAT_CHOICES = (*bake.FORMATS, "all")


@click.command(help="Bake a scene (or one material on one mesh) into shader-ready assets: "
                    "normal/height textures, tangents only where a material reads a normal map, "
                    "and each material's shader inputs. glb/gltf carry the parallax data in the "
                    "SURFMAPS_parallax extension (viewers without it still show the normal map); "
                    "osgt embeds the GLSL program and its uniforms for OpenSceneGraph.")
@click.argument("source", type=INPUT_FILE)
@click.option("-o", "--output", required=True, type=click.Path(file_okay=False),
              help="Folder to write the assets and their textures/ into.")
@click.option("--format", "formats", multiple=True, type=click.Choice(_FORMAT_CHOICES),
              help=f"Output format, repeatable; all = {', '.join(bake.FORMATS)}. "
                   f"[default: {', '.join(bake.DEFAULT_FORMATS)}]")
@click.option("--texture-format", default="png", show_default=True,
              type=click.Choice(BAKE_TEXTURE_FORMATS),
              help="ktx2: also give each glTF surface texture its mip chain as KTX2 (UASTC, "
                   "KHR_texture_basisu, the PNG kept as fallback): normals and a roughness "
                   "chain fitted so far-away levels reflect what the detail reflects, a packed "
                   "map's height by plain average (docs/mips.md). Sizes must be multiples of 4.")
@click.option("--mesh", default=None,
              help="With a material file: the mesh to bake it on (a mesh file, or quad, cube, "
                   "cylinder, sphere).")
@click.option("--no-validate", is_flag=True,
              help="Skip the preview-versus-reference check of each material (surfmaps "
                   "validate), where that check is available.")
@click.option("--previews/--no-previews", default=True, show_default=True,
              help="Write the validated views' GPU pictures to OUT/previews/ (the validation "
                   "report SCENE_validation.json is written whenever validation runs).")
@click.option("-v", "--verbose", is_flag=True,
              help="Every detail: each item left out of each format and why, the auto "
                   "choices' measurements. [default: one line per material]")
@resource_options
@json_option
@quiet_option
@reports_errors
def command(source, output, formats, texture_format, mesh, no_validate, previews, verbose, root,
            allow_outside_root, as_json, quiet):
    formats = tuple(bake.FORMATS) if "all" in formats else (tuple(formats) or bake.DEFAULT_FORMATS)
    is_scene = inputs.toml_is_scene(source)  # the library's rule; the flags are ours to name
    if is_scene and mesh is not None:
        raise UsageError(f"{source}: --mesh goes with a material file, not a scene")
    if is_scene is False and mesh is None:
        raise UsageError(f"{source}: a material file needs --mesh MESH (a mesh file or one of "
                         f"{', '.join(PRIMITIVES)})")
    policy = resources.policy_for(source, root, allow_outside_root)
    scene = inputs.load_bake_input(source, mesh, policy)
    result = bake.bake_with_models(scene, output, formats, validate=not no_validate,
                                    previews=previews, policy=policy,
                                    texture_format=texture_format)
    quiet = quiet or as_json
    for warning in result.warnings:
        log(f"warning: {warning}", quiet=quiet)
    for summary in result.material_summaries():
        log(_summary_line(summary, verbose), quiet=quiet)
    if verbose:
        _log_details(result, quiet)
    log(f"{source} → {', '.join(result.outputs)} (+{len(result.textures)} textures)", quiet=quiet)
    emit(result, as_json=as_json,
         human="\n".join(result.outputs + result.textures), quiet=quiet)


def _summary_line(summary: dict, verbose: bool = False) -> str:
    """One line per material: method, textures with their depth and what the other depth would
    cost, validation, how many items were left out (listed below it with ``verbose``)."""
    parts = [f"{summary['name']}: {summary['method']}"]
    if summary["auto"]:
        parts[0] += f" (auto: p95 ≤ {summary['auto']['error_texels']:.3g} texels)"
    for texture in summary["textures"]:
        text = texture["file"]
        if "bits" in texture:
            text += f" {texture['bits']}-bit"
            if texture.get("file_bytes"):
                text += f" {texture['file_bytes'] / 1024:.0f} KiB"
            other = texture.get("other")
            if other:
                text += (f" ({other['bits']}-bit: normals p95 {other['p95_normal_error_deg']:.3g}°, "
                         f"SSIM {other['ssim']:.4f})")
            if summary["bits_auto"]:
                text += f" [bits auto, ≤ {summary['bits_auto']['tolerance_deg']:g}°]"
        parts.append(text)
    if summary["validated"] is not None:
        parts.append("validated" if summary["validated"] else "validation FAILED")
    if summary["left_out"]:
        parts.append(f"{summary['left_out']} items left out "
                     f"({'listed below' if verbose else '-v lists them'})")
    return "; ".join(parts)


def _log_details(result, quiet: bool) -> None:
    """Every item left out (once, naming each format it concerns), the auto choices and the
    validation outcome of each material."""
    targets_by_item: dict = {}
    for target, what, why in result.left_out:
        targets_by_item.setdefault((what, why), []).append(target)
    for (what, why), targets in targets_by_item.items():
        log(f"left out ({', '.join(targets)}) {what}: {why}", quiet=quiet)
    for name, auto in result.auto.items():
        over = sum(1 for item in auto["left_out"] if item["reason"] != "costs more")
        log(f"auto {name}: {auto['chosen']} ({auto['method']}) p95 ≤ {auto['error_texels']:.3g} "
            f"texels (95 % bound) ≤ budget {auto['error_budget_texels']:g} at "
            f"≥ {auto['elevation_deg']:g}°, "
            f"{auto['fetches']:.1f} fetches (8×4 group max); left out "
            f"{len(auto['left_out'])}: {over} over budget, "
            f"{len(auto['left_out']) - over} cost more", quiet=quiet)
    for name, bits in result.bits.items():
        log(f"bits auto {name}: {bits['bits']}-bit (p95 normal error ≤ {bits['tolerance_deg']:g}°)",
            quiet=quiet)
    for name, report in result.validation.items():
        log(f"validated {name}: {'passed' if report.get('passed') else 'FAILED'}", quiet=quiet)
