"""surfmaps info FILE: size, channels, bit depth, value range, whether it tiles."""

import click

from surfmaps import info, io
from surfmaps.cli.output import emit, json_option, reports_errors


@click.command(help="Describe an image: size, channels, bit depth, value range and whether it "
                    "tiles seamlessly.")
@click.argument("file", type=click.Path(dir_okay=False))
@json_option
@reports_errors
def command(file, as_json):
    description = info.describe(io.read_image(file, nonfinite="clean"))
    lines = [
        f"{description['path']}: {description['width']}x{description['height']}, "
        f"{description['channels']} channel(s), {description['sample_type']}",
        f"  min {', '.join(f'{v:.6g}' for v in description['min'])}",
        f"  max {', '.join(f'{v:.6g}' for v in description['max'])}",
        f"  tiles seamlessly: {'yes' if description['tiles_seamlessly'] else 'no'} "
        f"(seam ratio h {description['seam_ratio']['horizontal']:.2f}, "
        f"v {description['seam_ratio']['vertical']:.2f})",
    ]
    emit(description, as_json=as_json, human="\n".join(lines))
