"""surfmaps info FILE: size, channels, bit depth, value range, whether it tiles."""

import click

from surfmaps import info, io
from surfmaps.cli.options import INPUT_FILE, max_pixels_option
from surfmaps.cli.output import emit, json_option, reports_errors


def _values(values) -> str:
    return ", ".join("none" if v is None else f"{v:.6g}" for v in values)


@click.command(help="Describe an image: size, channels, bit depth, value range (of the finite "
                    "samples; NaN and Inf samples are counted) and whether it tiles "
                    "seamlessly.")
@click.argument("file", type=INPUT_FILE)
@max_pixels_option
@json_option
@reports_errors
def command(file, max_pixels, as_json):
    description = info.describe(io.read_image(file, nonfinite="keep", max_pixels=max_pixels))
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
    emit(description, as_json=as_json, human="\n".join(lines))
