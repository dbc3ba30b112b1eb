"""surfmaps unpack PACKED -o DIR: split a packed RGBA map into normal and height maps."""

import os

import click

from surfmaps import io
from surfmaps.cli.options import png_level_option
from surfmaps.cli.output import emit, json_option, log, quiet_option, reports_errors
from surfmaps.errors import ImageFormatError


@click.command(help="Split a packed RGBA map into NAME_normal and NAME_height files in DIR, "
                    "at the packed file's bit depth.")
@click.argument("packed", type=click.Path(dir_okay=False))
@click.option("-o", "--output", required=True, type=click.Path(file_okay=False),
              help="Folder to write into (created if missing).")
@png_level_option
@json_option
@quiet_option
@reports_errors
def command(packed, output, png_level, as_json, quiet):
    image = io.read_image(packed)
    if image.channels != 4:
        raise ImageFormatError(f"a packed map has 4 channels (RGBA), this has {image.channels}",
                               path=packed)
    os.makedirs(output, exist_ok=True)
    stem, ext = os.path.splitext(os.path.basename(packed))
    bits = image.bits if image.sample_type in ("uint8", "uint16") else image.sample_type
    # The RGB codes are copied as stored (no decode/re-encode), so unpacking is lossless.
    normal_path = os.path.join(output, f"{stem}_normal{ext}")
    height_path = os.path.join(output, f"{stem}_height{ext}")
    io.write_image(normal_path, image.pixels[:, :, :3], bits=bits, png_compression=png_level)
    io.write_image(height_path, image.pixels[:, :, 3], bits=bits, png_compression=png_level)
    log(f"{packed} → {normal_path}, {height_path}", quiet=quiet or as_json)
    emit({"input": packed, "outputs": [normal_path, height_path]}, as_json=as_json)
