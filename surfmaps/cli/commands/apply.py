"""surfmaps apply MODEL -m NAME=MATERIAL.toml -o OUT: surfmaps materials on a user's glTF model."""

from __future__ import annotations

import click

from surfmaps.apply import materials as apply
from surfmaps.cli.options import resource_options
from surfmaps.cli.output import emit, json_option, log, quiet_option, reports_errors
from surfmaps.errors import UsageError
from surfmaps.files import resources
from surfmaps.material.records import load_material


def parse_assignment(value: str) -> tuple[str, str]:
    """'GLTF_MATERIAL=MATERIAL.toml' -> (glTF material name or index, material file)."""
    name, sep, path = value.rpartition("=")
    if not sep or not name or not path:
        raise click.BadParameter(f"expected GLTF_MATERIAL=MATERIAL.toml, not {value!r}")
    return name, path


@click.command(help=(
    "Apply surfmaps materials to materials of a glTF model and write the model with "
    "everything else kept: each named material gets the surfmaps normal map (RGBA normal + "
    "height for the parallax methods) as its normalTexture, the SURFMAPS_parallax extension "
    "and extras, and its primitives get MikkTSpace TANGENTs where they have none; its base "
    "colour, metallic-roughness, occlusion and emissive textures stay, and so do every other "
    "material, node, skin and animation. Each applied material's GLSL preview is checked "
    "against the CPU reference before anything is written (exit code 4 on a failure)."))
@click.argument("model", type=click.Path(dir_okay=False))
@click.option("-m", "--material", "assignments", multiple=True, required=True,
              metavar="GLTF_MATERIAL=MATERIAL.toml",
              help="The model's material (its name, or materials[N]) and the surfmaps "
                   "material file to apply to it; repeat for more.")
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False),
              help="Model to write: .glb, or .gltf (+ .bin, its external images beside it).")
@click.option("--no-validate", is_flag=True, help="Skip the preview-vs-reference check.")
@resource_options
@json_option
@quiet_option
@reports_errors
def command(model, assignments, output, no_validate, root, allow_outside_root, as_json, quiet):
    pairs = [parse_assignment(value) for value in assignments]
    names = [name for name, _ in pairs]
    if len(set(names)) != len(names):
        raise UsageError("a material of the model is named twice with --material")
    # each material file's maps go through --root / --allow-outside-root like the model's files
    chosen = {name: load_material(path, resources.policy_for(path, root, allow_outside_root))
              for name, path in pairs}
    policy = resources.policy_for(model, root, allow_outside_root)
    result = apply.apply_materials(model, chosen, output, validate=not no_validate,
                                   policy=policy)
    silent = quiet or as_json
    for warning in result.warnings:
        log(f"{model}: {warning}", quiet=silent)
    for name, material in result.applied.items():
        check = result.validation.get(name, {}).get("passed")
        verdict = "validated" if check else "not validated"
        log(f"{model} [{name}] ← {material} ({verdict})", quiet=silent)
    for report in result.tangents:
        if report.status != "skipped":
            log(report.summary(), quiet=silent)
    emit(result.as_dict(), as_json=as_json, human="\n".join(result.outputs), quiet=quiet)
