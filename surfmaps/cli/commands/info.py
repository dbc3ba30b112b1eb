"""surfmaps info FILE: size, channels, bit depth, value range, whether it tiles; with --normal,
the settings that reproduce a supplied normal map from FILE. For FILE.ktx2: its levels,
transfer, warnings, and per level what each GPU format decodes to (the OpenGL driver's decode,
surfmaps.render.ktx2_gpu)."""

import click

from surfmaps.cli.options import INPUT_FILE, max_pixels_option
from surfmaps.cli.output import emit, json_option, reports_errors
from surfmaps.errors import EncoderUnavailableError, RenderUnavailableError
from surfmaps.files import images, ktx2
from surfmaps.maps import info, normal_fit, normals
from surfmaps.render import ktx2_gpu


def _values(values) -> str:
    return ", ".join("none" if v is None else f"{v:.6g}" for v in values)


@click.command(help="Describe an image: size, channels, bit depth, value range (of the finite "
                    "samples; NaN and Inf samples are counted) and whether it tiles "
                    "seamlessly. With --normal, fit the scale, invert flag and green "
                    "convention that best reproduce a normal map shipped with this height or "
                    "depth map. For a .ktx2 file: its levels, transfer and known faults, and per "
                    "level the normal angle each GPU format (BC7, BC5, ASTC 4x4, ETC2, EAC RG11) "
                    "decodes to, as the OpenGL driver decodes it.")
@click.argument("file", type=INPUT_FILE)
@click.option("--normal", "normal_map", type=INPUT_FILE,
              help="A normal map shipped with FILE: print the settings that reproduce it.")
@click.option("--fit-filters", is_flag=True,
              help="With --normal: also try every gradient filter, not only central.")
@max_pixels_option
@json_option
@reports_errors
def command(file, normal_map, fit_filters, max_pixels, as_json):
    if str(file).lower().endswith(".ktx2"):
        description = ktx2.describe(file, max_pixels=max_pixels)
        description["gpu"] = _gpu_view(file, description, max_pixels)
        emit(description, as_json=as_json, human="\n".join(_ktx2_lines(description)))
        return
    description = info.describe(images.read_image(file, nonfinite="keep", max_pixels=max_pixels))
    lines = [
        f"{description['path']}: {description['width']}x{description['height']}, "
        f"{description['channels']} channel(s), {description['sample_type']}",
        f"  min {_values(description['min'])}",
        f"  max {_values(description['max'])}",
    ]
    nonfinite = description["nonfinite"]
    if nonfinite["total"]:
        lines.append(f"  non-finite samples: {nonfinite['total']} ({nonfinite['nan']} NaN, "
                     f"{nonfinite['+inf']} +Inf, {nonfinite['-inf']} -Inf)")
    lines.append(
        f"  tiles seamlessly: {'yes' if description['tiles_seamlessly'] else 'no'} "
        f"(seam ratio h {description['seam_ratio']['horizontal']:.2f}, "
        f"v {description['seam_ratio']['vertical']:.2f})")
    if normal_map:
        edges = "wrap" if description["tiles_seamlessly"] else "clamp"
        filters = normals.FILTERS if fit_filters else ("central",)
        fit = normal_fit.fit_normal_map_files(file, normal_map, filters=filters, edges=edges)
        green = normal_fit.check_green_convention_file(normal_map)
        description["normal_fit"] = {"normal_map": normal_map, "edges": edges, **fit.as_dict(),
                                     "green_check": green.as_dict()}
        lines += _fit_lines(normal_map, fit, edges)
        lines.append(f"    its own slopes say: {green.convention or 'cannot tell'} "
                     f"(curl ratio {green.ratio:.3g})")
    emit(description, as_json=as_json, human="\n".join(lines))


def _fit_lines(normal_map, fit, edges):
    flat = next(c for c in fit.candidates if c.scale == 0.0) if any(
        c.scale == 0.0 for c in fit.candidates) else None
    settings = f"--scale {fit.scale:.4g} --convention {fit.convention} --edges {edges}"
    if fit.filter != "central":
        settings += f" --filter {fit.filter}"
    if fit.invert:
        settings += " --invert"
    lines = [f"  reproduces {normal_map} with: {settings}",
             f"    angle to it: mean {fit.mean_deg:.2f}°, p50 {fit.p50_deg:.2f}°, "
             f"p95 {fit.p95_deg:.2f}°, max {fit.max_deg:.1f}° ({fit.texels} texels)"]
    if fit.invert:
        lines.append("    FILE is a depth map (white = deep): height = 1 - depth")
    if flat is not None:
        lines.append(f"    (a flat map would be {flat.mean_deg:.2f}° off on average)")
    return lines


def _gpu_view(file, description, max_pixels):
    """ktx2_gpu.gpu_view, or {"decoder": None, "reason": why} without OpenGL/opengl-basisu."""
    if description.get("transcoder") is None:
        return {"decoder": None, "reason": "opengl-basisu is not installed"}
    try:
        return ktx2_gpu.gpu_view(file, description, max_pixels=max_pixels)
    except (RenderUnavailableError, EncoderUnavailableError) as error:
        return {"decoder": None, "reason": str(error)}


def _ktx2_lines(d):
    lines = [f"{d['path']}: KTX2 {d['width']}x{d['height']}, {d['codec']} {d['channels']}, "
             f"{d['transfer']} transfer, {d['supercompression']} supercompression, "
             f"{len(d['levels'])} level(s)"]
    gpu = d.get("gpu") or {}
    rows = gpu.get("levels")
    angles = d.get("normal_map") is not False
    unit = "angle to RGBA8 p95/max °" if angles else "|code - RGBA8| mean/max"
    if rows:
        lines.append(f"  decoded by the OpenGL driver ({gpu['decoder']}); {unit}:")
        names = ktx2_gpu.TARGETS
        lines.append("  " + "  ".join([f"{'level':>5}", f"{'size':>11}", f"{'bytes':>8}",
                                       f"{'RGBA8 |n|-1':>11}"]
                                      + [f"{ktx2_gpu.LABELS[n]:>11}" for n in names]))
    for i, level in enumerate(d["levels"]):
        if not rows:
            text = (f"  level {level['level']}: {level['width']}x{level['height']}, "
                    f"{level['bytes']} B")
            if "unit_length_error" in level:
                text += f", RGBA8 |n| error {level['unit_length_error']:.4f}"
            lines.append(text)
            continue
        cells = [f"{level['level']:>5}", f"{level['width']}x{level['height']:<0}".rjust(11),
                 f"{level['bytes']:>8}", f"{level.get('unit_length_error', 0):>11.4f}"]
        for name in ktx2_gpu.TARGETS:
            cell = rows[i][name]
            if cell is None:
                cells.append(f"{'-':>11}")
            elif angles:
                cells.append(f"{cell['p95_deg']:.1f}/{cell['max_deg']:.1f}".rjust(11))
            else:
                cells.append(f"{cell['code_mean']:.1f}/{cell['code_max']}".rjust(11))
        lines.append("  " + "  ".join(cells))
    if d.get("transcoder") is None:
        lines.append("  (install opengl-basisu to see what each GPU format decodes to)")
    elif not rows:
        lines.append(f"  (what each GPU format decodes to needs OpenGL: {gpu.get('reason')})")
    else:
        lacking = [f"{ktx2_gpu.LABELS[n]}: {why}" for n, why in gpu["targets"].items() if why]
        lines += [f"  ({text})" for text in lacking]
        lines.append("  (ETC2 RGBA is RGBA8 ETC2 EAC; EAC RG11 and BC5 hold R, G only: z is "
                     "rebuilt from them)")
    lines += [f"  warning: {w}" for w in d["warnings"]]
    return lines
