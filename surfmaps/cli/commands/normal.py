"""surfmaps normal HEIGHT -o OUT: a height map to a tangent-space normal map."""

import click

from surfmaps.cli.options import (
    INPUT_FILE,
    OUTPUT_FILE,
    bits_option,
    build_normal_options,
    invert_option,
    max_pixels_option,
    normal_map_options,
    parse_bits,
    png_level_option,
)
from surfmaps.cli.output import (
    emit,
    json_option,
    log,
    quantization_table,
    quiet_option,
    reports_errors,
)
from surfmaps.maps import convert, normals


@click.command(help="Turn a height map into a tangent-space normal map (RGB).")
@click.argument("height", type=INPUT_FILE)
@click.option("-o", "--output", required=True, type=OUTPUT_FILE,
              help="Normal map to write (.png, .tif, .exr).")
@normal_map_options(edges_default=normals.FILE_EDGES_DEFAULT)
@invert_option
@bits_option()
@png_level_option
@click.option("--clean-nonfinite", is_flag=True,
              help="Replace NaN/Inf texels of float inputs instead of rejecting the file.")
@click.option("--report-error", is_flag=True,
              help="Decode what was written and report the quantisation error.")
@max_pixels_option
@json_option
@quiet_option
@reports_errors
def command(height, output, filter_name, scale, depth, texture_size, edges, convention, invert,
            bits, png_level, clean_nonfinite, report_error, max_pixels, as_json, quiet):
    options = build_normal_options(filter_name, scale, depth, texture_size, edges, convention)
    result = convert.height_to_maps(height, normal_path=output, options=options,
                                    bits=parse_bits(bits), measure_error=report_error,
                                    max_pixels=max_pixels, invert=invert,
                                    png_compression=png_level,
                                    nonfinite="clean" if clean_nonfinite else "reject")
    for warning in result.warnings:
        log(f"warning: {warning}", quiet=quiet or as_json)
    log(f"{height} → {output}", quiet=quiet or as_json)
    emit(result, as_json=as_json,
         human=quantization_table(result.quantization) if report_error else None)
