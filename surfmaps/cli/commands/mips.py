"""surfmaps mips TEXTURE|MODEL -o OUT: normal + roughness mip chains fitted to a GGX ground
truth, as KTX2 (UASTC), as 16-bit PNG levels, or inside the user's glTF (surfmaps.maps.mips)."""

import os

import click

from surfmaps.cli.options import INPUT_FILE, OUTPUT_FILE, max_pixels_option, resource_options
from surfmaps.cli.output import emit, json_option, log, quiet_option, reports_errors
from surfmaps.errors import UsageError
from surfmaps.files import atomic, images, ktx2, resources
from surfmaps.gltf import edit
from surfmaps.maps import mip_chains, mips

_GLTF = (".glb", ".gltf")


@click.command(help=(
    "Build every mip level of a normal map and its roughness so that far away the surface "
    "reflects what its full-resolution detail reflects: each level's roughness (and normal) "
    "is fitted per texel to the average GGX highlight of the texels it stands for "
    "(docs/mips.md). TEXTURE -o OUT.ktx2 writes the normal chain there and the roughness chain "
    "to OUT_roughness.ktx2 (UASTC, linear, zstd); -o FOLDER/ writes every level of both as "
    "16-bit PNG; MODEL.glb -o OUT.glb gives every normal texture and its metallicRoughness "
    "texture a KTX2 version (KHR_texture_basisu) with the original kept as fallback."))
@click.argument("source", type=INPUT_FILE)
@click.option("-o", "--output", required=True, type=OUTPUT_FILE,
              help="OUT.ktx2, FOLDER/ (ends with / or is a folder) or, for a glTF source, "
                   "OUT.glb / OUT.gltf.")
@click.option("--roughness", default="0.5", show_default=True,
              help="Texture only: the base roughness, a number in [0, 1] or a map (one channel, "
                   "or the G of an ORM / metallicRoughness texture) of the texture's size.")
@click.option("--rule", type=click.Choice(mip_chains.RULES), default="surfmaps",
              show_default=True,
              help="How lower levels get their roughness: surfmaps (fitted), or one of the "
                   "engines' rules, for comparison (docs/mips.md).")
@click.option("--fast", is_flag=True,
              help="Fit only the roughness (not the normal) on level 1, three quarters of the "
                   "texels: the whole chain about 1.5x faster, level 1 less exact, still at "
                   "or below every engine rule on the scoring light/view pairs (docs/mips.md).")
@click.option("--no-fallback", is_flag=True,
              help="glTF: drop the PNG/JPEG source and require KHR_texture_basisu.")
@click.option("--uastc-level", type=click.IntRange(0, 4), default=2, show_default=True,
              help="basisu's UASTC effort (0 fastest, 4 slowest).")
@resource_options
@max_pixels_option
@json_option
@quiet_option
@reports_errors
def command(source, output, roughness, rule, fast, no_fallback, uastc_level, root,
            allow_outside_root, max_pixels, as_json, quiet):
    silent = quiet or as_json
    ext = os.path.splitext(source)[1].lower()
    if ext in _GLTF:
        if os.path.splitext(output)[1].lower() not in _GLTF:
            raise UsageError("a glTF source needs a .glb or .gltf output", path=output)
        policy = resources.policy_for(source, root, allow_outside_root)
        (results,), written = edit.edit_file(
            source, output, [lambda document: mips.add_ktx2_mips(
                document, fallback=not no_fallback, rule=rule, fast=fast,
                uastc_level=uastc_level)], policy=policy)
        for result in results:
            log(result.summary(), quiet=silent)
        log(f"{source} → {output}", quiet=silent)
        emit({"input": source, "output": output, "files": written, "rule": rule,
              "materials": [r.as_dict() for r in results]}, as_json=as_json)
        return
    to_folder = output.endswith(("/", os.sep)) or os.path.isdir(output)
    if not to_folder:
        if os.path.splitext(output)[1].lower() != ".ktx2":
            raise UsageError("output must be a .ktx2 file or a folder (ending with /)",
                             path=output)
        atomic.check_output(output)
        header = images.read_header(source, max_pixels=max_pixels)  # refuse before the long fit
        ktx2.check_size(header.width, header.height, what="normal map", name=output)
    chain = mips.texture_chain(source, roughness, rule=rule, fast=fast, max_pixels=max_pixels)
    if to_folder:
        written = mips.write_png_levels(chain, output)
    else:
        written = mips.write_ktx2_pair(chain, output, uastc_level=uastc_level)
    levels = [{"level": i, "width": lv.size[1], "height": lv.size[0],
               "mean_roughness": float(lv.roughness.mean())}
              for i, lv in enumerate(chain.levels)]
    log(f"{source}: {len(levels)} levels, rule {rule}; mean roughness per level "
        + " ".join(f"{lv['mean_roughness']:.3f}" for lv in levels), quiet=silent)
    log(f"{source} → {', '.join(written)}", quiet=silent)
    emit({"input": source, "outputs": written, "rule": rule, "levels": levels},
         as_json=as_json)
