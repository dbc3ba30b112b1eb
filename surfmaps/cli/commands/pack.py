"""surfmaps pack HEIGHT -o OUT: normal (RGB) + height (A) in one RGBA texture."""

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


@click.command(help="Pack the normal map (RGB, computed from HEIGHT or given with --normal) and "
                    "the height (A) into one RGBA texture. An 8/16-bit height channel holds "
                    "[0, 1]: heights outside it are refused, never clipped (use --bits "
                    "half/float to keep them).")
@click.argument("height", type=INPUT_FILE)
@click.option("-o", "--output", required=True, type=OUTPUT_FILE,
              help="Packed RGBA map to write (.png, .tif, .exr).")
@click.option("--normal", "normal_file", type=INPUT_FILE, default=None,
              help="Use this normal map instead of computing one from HEIGHT.")
@normal_map_options(edges_default=normals.FILE_EDGES_DEFAULT)
@invert_option
@bits_option()
@png_level_option
@click.option("--report-error", is_flag=True,
              help="Decode what was written and report the quantisation error.")
@max_pixels_option
@json_option
@quiet_option
@reports_errors
def command(height, output, normal_file, filter_name, scale, depth, texture_size, edges,
            convention, invert, bits, png_level, report_error, max_pixels, as_json, quiet):
    options = build_normal_options(filter_name, scale, depth, texture_size, edges, convention)
    result = convert.height_to_maps(height, packed_path=output, options=options,
                                    bits=parse_bits(bits), measure_error=report_error,
                                    max_pixels=max_pixels, existing_normal_path=normal_file,
                                    invert=invert, png_compression=png_level)
    for warning in result.warnings:
        log(f"warning: {warning}", quiet=quiet or as_json)
    log(f"{height} → {output}", quiet=quiet or as_json)
    emit(result, as_json=as_json,
         human=quantization_table(result.quantization) if report_error else None)
