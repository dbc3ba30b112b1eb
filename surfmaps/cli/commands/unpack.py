"""surfmaps unpack PACKED -o DIR: split a packed RGBA map into normal and height maps."""

import click

from surfmaps.cli.options import INPUT_FILE, max_pixels_option, png_level_option
from surfmaps.cli.output import emit, json_option, log, quiet_option, reports_errors
from surfmaps.files import ktx2
from surfmaps.maps import convert


@click.command(help="Split a packed RGBA map into NAME_normal and NAME_height files in DIR, "
                    "at the packed file's bit depth (codes copied as stored: lossless). Both "
                    "files are written or neither. A .ktx2 file: every level, transcoded to "
                    "RGBA8, as NAME_L<i>.png.")
@click.argument("packed", type=INPUT_FILE)
@click.option("-o", "--output", required=True, type=click.Path(),
              help="Folder to write into (created if missing).")
@max_pixels_option
@png_level_option
@json_option
@quiet_option
@reports_errors
def command(packed, output, max_pixels, png_level, as_json, quiet):
    if str(packed).lower().endswith(".ktx2"):  # every level, transcoded to RGBA8, as PNG
        written = ktx2.unpack_levels(packed, output)
        log(f"{packed} → {len(written)} levels in {output}", quiet=quiet or as_json)
        emit({"input": packed, "outputs": written}, as_json=as_json)
        return
    normal_path, height_path = convert.packed_to_maps(packed, output, max_pixels=max_pixels,
                                                      png_compression=png_level)
    log(f"{packed} → {normal_path}, {height_path}", quiet=quiet or as_json)
    emit({"input": packed, "outputs": [normal_path, height_path]}, as_json=as_json)
