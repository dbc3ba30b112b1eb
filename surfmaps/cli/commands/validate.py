"""surfmaps validate INPUT: each material's GLSL preview against the CPU reference."""

from __future__ import annotations

import click

from surfmaps import validate
from surfmaps.cli.commands.preview import MAX_VALIDATE_PIXELS, VIEWERS, parse_size
from surfmaps.cli.options import invert_option, resource_options
from surfmaps.cli.output import emit, fail, json_option, log, quiet_option, reports_errors
from surfmaps.errors import UsageError
from surfmaps.files import resources
from surfmaps.material.records import METHODS
from surfmaps.render import asset_preview
from surfmaps.select.budget import load_input
from surfmaps.validate import asset as asset_validate
from surfmaps.validate import viewer as viewer_validate


@click.command(help="Render each material of INPUT (a height map, a material TOML, a scene "
                    "TOML or a .glb/.gltf model: a baked asset with the texels it holds, or "
                    "anyone's model, whose other materials are checked normal-mapped from "
                    "their own normalTexture) on the flat preview quad at 90°, 45° and 10° "
                    "elevation and compare "
                    "every pixel with the independent numpy reference of the same method: "
                    "colour and uv error, texture-fetch counts, coverage (silhouettes), "
                    "NaN/Inf count, frame time. Catches driver and shader bugs before an asset "
                    "ships. Exit code 4 when a material fails its tolerances (documented in "
                    "surfmaps.validate), 3 when no OpenGL context can be made.")
@click.argument("input_path", metavar="INPUT", type=click.Path())
@click.option("--method", type=click.Choice(METHODS), default=None,
              help="Override the material's method (a bare height map defaults to pom).")
@click.option("--scale", type=float, default=None, help="Override the relief depth (UV units).")
@invert_option
@click.option("--size", default="128x128", show_default=True,
              help="Render size WxH of each view (each side up to 8192, at most 2048x2048 "
                   "pixels: a view and its CPU reference take about 730 bytes per pixel).")
@click.option("--viewer", type=click.Choice(VIEWERS), default="glsl", show_default=True,
              help="three: check a glTF model through the three.js SURFMAPS_parallax plugin in "
                   "headless Chromium instead: per material and view of the whole model, the "
                   "plugin's traced uv, fetch counts and silhouettes against the CPU reference "
                   "under the same gates, and no console warning or error (exit code 3 "
                   "without Chromium).")
@resource_options
@json_option
@quiet_option
@reports_errors
def command(input_path, method, scale, invert, size, viewer, root, allow_outside_root, as_json,
            quiet):
    width, height = parse_size(size, MAX_VALIDATE_PIXELS)
    policy = resources.policy_for(input_path, root, allow_outside_root)
    if viewer == "three":
        _three(input_path, policy, (width, height), method, scale, invert, as_json, quiet)
        return
    if input_path.lower().endswith((".glb", ".gltf")) and method is None and scale is None \
            and not invert:
        # what the Khronos validator rejects in the attributes the materials read
        asset_validate.check_attributes(input_path, policy=policy)
        # any glTF model: each material with its own maps (a surfmaps method, else normal
        # mapping from its normalTexture), per material on the quad
        found, notes = asset_preview.gltf_materials(input_path, policy=policy)
        for note in notes:
            log(f"{input_path}: {note}", quiet=quiet or as_json)
        reports = []
        for material, surface, base in found:  # progress on stderr: a model takes a while
            reports.append(validate.validate_material(material, surface, size=(width, height),
                                                      base_color_map=base))
            log(f"{input_path}: material {len(reports)}/{len(found)} {material.name}: "
                f"{_verdict(reports[-1].passed)}", quiet=quiet or as_json)

        def part_done(report, done, total):
            log(f"{input_path}: part view {done}/{total} {report.mesh} [{report.material}] "
                f"{report.view[0]:g}°/{report.view[1]:g}°: {_verdict(report.passed)}",
                quiet=quiet or as_json)

        # and the whole model as placed: each traceable part against the reference
        reports += asset_validate.validate_asset(
            asset_preview.load_gltf_asset(input_path, policy=policy), size=(width, height),
            progress=part_done)
    else:
        loaded = load_input(input_path, method=method, scale=scale, invert=invert or None,
                            policy=policy)
        reports = [validate.validate_material(material, loaded.surface_maps.get(material.name),
                                              lights=loaded.lights, size=(width, height),
                                              base_color_map=loaded.base_color_maps.get(
                                                  material.name))
                   for material in loaded.materials]
    emit(reports, as_json=as_json, human="\n".join(_summary(r) for r in reports), quiet=quiet)
    failed = list(dict.fromkeys(r.material for r in reports if not r.passed))
    if failed:
        fail(f"{input_path}: validation failed for {', '.join(failed)}", 4)
    parts = sum(isinstance(r, asset_validate.PartReport) for r in reports)
    log(f"{input_path}: {len(reports) - parts} material(s) passed"
        + (f", and {parts} part view(s) of the whole model" if parts else ""),
        quiet=quiet or as_json)


def _verdict(passed: bool) -> str:
    return "PASS" if passed else "FAIL"


def _summary(report) -> str:
    if not isinstance(report, asset_validate.PartReport):
        return report.summary()
    return (f"{report.mesh} [{report.material}] ({report.method}) placed, view "
            f"{report.view[0]:g}°/{report.view[1]:g}°: {report.pixels} pixels, fetches equal "
            f"{100 * report.fetch_agreement:.2f} %, uv p99 {report.uv_p99_texels:.2e} texel: "
            + ("PASS" if report.passed else "FAIL: " + "; ".join(report.failures)))


def _three(input_path, policy, size, method, scale, invert, as_json, quiet) -> None:
    """validate --viewer three: the plugin in headless Chromium (surfmaps.validate.viewer)."""
    if not input_path.lower().endswith((".glb", ".gltf")) or method is not None \
            or scale is not None or invert:
        raise UsageError(f"{input_path}: --viewer three checks a glTF model as baked (no "
                         f"--method, --scale or --invert)")
    result = viewer_validate.validate_three(input_path, size=size, policy=policy)
    human = [_summary(r) for r in result.reports]
    human += [f"console {line}" for line in result.console]
    emit(result, as_json=as_json, human="\n".join(human), quiet=quiet)
    if not result.reports:
        fail(f"{input_path}: no material with SURFMAPS_parallax for the three.js plugin to "
             f"trace", 4)
    failed = list(dict.fromkeys(r.material for r in result.reports if not r.passed))
    if result.console:
        failed.append(f"{len(result.console)} console warning(s)/error(s)")
    if failed:
        fail(f"{input_path}: three.js validation failed for {', '.join(failed)}", 4)
    log(f"{input_path}: {len(result.reports)} material view(s) passed through the three.js "
        f"plugin (three.js r{result.three}; {result.renderer})", quiet=quiet or as_json)
