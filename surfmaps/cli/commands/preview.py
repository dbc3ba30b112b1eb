"""surfmaps preview INPUT -o OUT.png: a headless GLSL render of a material (or every method)."""

from __future__ import annotations

import math
import os
from dataclasses import replace

import click

from surfmaps.bake import osg_read
from surfmaps.cli.options import invert_option, resource_options
from surfmaps.cli.output import emit, json_option, log, quiet_option, reports_errors
from surfmaps.errors import UsageError
from surfmaps.files import atomic, images, resources
from surfmaps.material.records import METHODS, PRIMITIVES, PYRAMID_METHODS
from surfmaps.material.surface import surface_map_for_material
from surfmaps.render import asset_preview, preview, three_viewer
from surfmaps.render import camera as cameras
from surfmaps.select.budget import load_input

#: The largest picture (width x height) preview renders: 2^24 = 4096x4096. Measured peak RSS
#: (bricks, pom, llvmpipe): 0.51 GB at 2048^2, 1.44 GB at 4096^2 (about 86 bytes per pixel:
#: framebuffers, read-back, display copy); the issue measured 5 GB at 8192^2.
MAX_PREVIEW_PIXELS = 1 << 24
#: The largest view validate renders: 2^22 = 2048x2048. Each view also holds the CPU reference
#: and its per-pixel comparisons: 3.07 GB peak RSS measured at 2048^2 (about 730 bytes per
#: pixel), so 4096^2 would need about 12 GB.
MAX_VALIDATE_PIXELS = 1 << 22


def parse_size(value: str, max_pixels: int = MAX_PREVIEW_PIXELS) -> tuple[int, int]:
    """'512' or '640x480' -> (width, height); each side 1..8192, W x H <= max_pixels."""
    try:
        parts = [int(p) for p in value.lower().split("x")]
    except ValueError:
        parts = []
    if len(parts) == 1:
        parts *= 2
    if len(parts) != 2 or min(parts) < 1 or max(parts) > 8192:
        raise click.BadParameter(f"expected WxH (1..8192), not {value!r}")
    if parts[0] * parts[1] > max_pixels:
        side = int(max_pixels ** 0.5)
        raise click.BadParameter(
            f"{parts[0]}x{parts[1]} = {parts[0] * parts[1]} pixels is over the render limit of "
            f"{max_pixels} ({side}x{side})")
    return parts[0], parts[1]


def parse_view(value: str) -> tuple[float, float]:
    """'elev,azim' (degrees) -> (elevation, azimuth); azimuth defaults to 0."""
    try:
        parts = [float(p) for p in value.split(",")]
    except ValueError:
        parts = []
    if len(parts) == 1:
        parts.append(0.0)
    # NaN fails every comparison, so `-90 <= nan <= 90` is False; an infinite or NaN azimuth
    # is refused too (it would give the camera a NaN position).
    if len(parts) != 2 or not -90 <= parts[0] <= 90 or not math.isfinite(parts[1]):
        raise click.BadParameter(f"expected ELEVATION[,AZIMUTH] in degrees, not {value!r}")
    return parts[0], parts[1]


#: The renderers preview (and validate) can check an asset in.
VIEWERS = ("glsl", "three")


def _output_for(output: str, name: str, count: int) -> str:
    if count == 1:
        return output
    stem, ext = os.path.splitext(output)
    return f"{stem}_{name}{ext}"


@click.command(help="Render headlessly with the bundled GLSL shaders (OpenGL 3.3 through "
                    "EGL; llvmpipe works) and write the picture. INPUT is a height map "
                    "(previewed with --method, default pom), a material TOML, a scene TOML, "
                    "a glTF model (.glb/.gltf) or a baked .osgt. A scene or model is rendered "
                    "whole: its meshes placed by their nodes, each with its material and "
                    "method (a model's other materials normal-mapped from their own normalTexture; skinned "
                    "meshes in their bind pose), lit by the scene's lights or a default rig, "
                    "from the scene's camera or one framing the asset (--view orbits it). "
                    "--per-material renders each material on a quad instead, one picture per "
                    "material. --sheet renders every method side by side on the same maps, "
                    "like the thesis' figures 2.12-2.29. Exit code 3 when no OpenGL context "
                    "can be made.")
@click.argument("input_path", metavar="INPUT", type=click.Path())
@click.option("-o", "--output", required=True, type=click.Path(),
              help="Picture to write (.png, 8-bit, sRGB-encoded for display and marked so; "
                   "see --linear).")
@click.option("--method", type=click.Choice(METHODS), default=None,
              help="Override the material's method (a bare height map defaults to pom).")
@click.option("--scale", type=float, default=None,
              help="Override the relief depth in UV units (drives normals and parallax).")
@invert_option
@click.option("--size", default="{}x{}".format(*preview.PICTURE_SIZE), show_default=True,
              help="Picture size WxH (each side up to 8192, at most 4096x4096 pixels: "
                   "about 86 bytes of memory per pixel).")
@click.option("--view", default=None,
              help="Camera ELEVATION,AZIMUTH in degrees (90 = straight down; 0 azimuth looks "
                   "along +v, or at a model's front). A whole asset is framed from there. "
                   "[default: the scene's camera; a model 20,30; else 45,30]")
@click.option("--lights", "light_count", type=click.IntRange(1, 8), default=None,
              help="N white lights around the surface instead of the scene's (default 1; a "
                   "model: a three-light rig).")
@click.option("--mesh", type=click.Choice(PRIMITIVES),
              default="quad", show_default=True,
              help="Mesh to render each material on (a scene or model without --sheet is "
                   "rendered whole unless a mesh other than quad is named).")
@click.option("--per-material", is_flag=True,
              help="A scene or model: one picture per material on --mesh, not the whole asset.")
@click.option("--sheet", is_flag=True, help="One cell per method, side by side.")
@click.option("--linear", is_flag=True,
              help="Write the rendered linear light, clamped to [0, 1], with no display "
                   "encoding (for analysis: what validation compares).")
@click.option("--viewer", type=click.Choice(VIEWERS), default="glsl", show_default=True,
              help="glsl: surfmaps' own renderer; three: a whole glTF model through the "
                   "three.js SURFMAPS_parallax plugin in headless Chromium (three.js' PBR "
                   "shading, the same camera and lights; exit code 3 without Chromium).")
@resource_options
@json_option
@quiet_option
@reports_errors
def command(input_path, output, method, scale, invert, size, view, light_count, mesh,
            per_material, sheet, linear, viewer, root, allow_outside_root, as_json, quiet):
    width, height = parse_size(size)
    atomic.check_output(output)  # a missing or read-only folder fails before any render
    policy = resources.policy_for(input_path, root, allow_outside_root)
    is_model = input_path.lower().endswith((".glb", ".gltf"))
    whole = not (sheet or per_material or mesh != "quad")
    if viewer == "three":
        if not (is_model and whole) or method is not None or scale is not None or invert:
            raise UsageError(f"{input_path}: --viewer three previews a whole glTF model as "
                             f"baked (no --per-material, --sheet, --mesh, --method, --scale "
                             f"or --invert)")
        _three_preview(input_path, policy, output, view, light_count, (width, height),
                       as_json, quiet)
        return
    if input_path.lower().endswith(".osgt"):
        if not whole or method is not None or scale is not None or invert:
            raise UsageError(f"{input_path}: an .osgt asset is previewed whole, as baked "
                             f"(no --per-material, --sheet, --mesh, --method, --scale or "
                             f"--invert)")
        _whole_asset(input_path, osg_read.load_osgt_asset(input_path, policy), output, view,
                     light_count, (width, height), linear, as_json, quiet)
        return
    if whole and is_model:
        if method is not None or scale is not None or invert:
            raise UsageError(f"{input_path}: --method, --scale and --invert do not apply to a "
                             f"whole model (a baked asset or anyone's); add --per-material "
                             f"for a surfmaps-baked asset's materials")
        _whole_asset(input_path, asset_preview.load_gltf_asset(input_path, policy=policy),
                     output, view, light_count, (width, height), linear, as_json, quiet)
        return
    if is_model and method is None and scale is None and not invert:
        loaded = asset_preview.model_input(input_path, policy=policy)  # any model, its own maps
    else:
        loaded = load_input(input_path, method=method, scale=scale, invert=invert or None,
                            policy=policy)
    lights = (preview.ring_lights(light_count) if light_count
              else loaded.lights or preview.ring_lights(1))
    camera = cameras.camera_for_view(*parse_view(view or "45,30"))
    if loaded.scene is not None and whole:
        # a scene: all its meshes in one picture, from its camera unless --view is given
        _whole_asset(input_path, asset_preview.load_scene_asset(loaded.scene), output, view,
                     light_count, (width, height), linear, as_json, quiet)
        return
    geometry = preview.mesh_for(mesh)
    if sheet:  # checked before any picture is written
        for name, baked in loaded.surface_maps.items():
            if baked.shape[2] < 4:
                raise UsageError(f"{input_path}: {name}: the baked asset has no height "
                                 f"channel, so --sheet cannot show the parallax methods")
    results = []
    for material in loaded.materials:
        path = _output_for(output, material.name, len(loaded.materials))
        sheet_material = material
        if sheet and material.method not in ("parallax", "offset_limited", "iterative", "steep",
                                             "pom", "relief"):
            sheet_material = replace(material, method="pom")  # the sheet needs heights
        surface = loaded.surface_maps.get(material.name)
        if surface is None or sheet_material is not material:
            surface = surface_map_for_material(sheet_material)
        # the pyramid tracers need a tiling map: a clamp-edged decal's sheet leaves them out
        methods = [m for m in METHODS
                   if m not in PYRAMID_METHODS or sheet_material.edges != "clamp"]
        base = loaded.base_color_maps.get(material.name)
        if sheet:
            image, renders = preview.contact_sheet(geometry, sheet_material, methods, lights,
                                                   camera, surface_map=surface,
                                                   size=(width, height), mipmaps=True,
                                                   base_color_map=base)
        else:
            render = preview.render(geometry, material, lights, camera, surface_map=surface,
                                    size=(width, height), mipmaps=True, base_color_map=base)
            image, renders = render.image, [render]
        images.write_image(path, preview.to_display(image, linear), bits=8, srgb=not linear)
        entry = {"material": material.name, "output": path, "renderer": renders[0].renderer,
                 "frames": [{"method": m, "frame_ms": r.frame_ms, "defines": r.defines}
                            for m, r in zip(methods if sheet else [material.method], renders)]}
        results.append(entry)
        timing = ", ".join(f"{f['method']} {f['frame_ms']:.1f} ms" for f in entry["frames"])
        log(f"{input_path} [{material.name}] → {path} ({timing}; {entry['renderer']})",
            quiet=quiet or as_json)
    emit(results, as_json=as_json, human="\n".join(r["output"] for r in results), quiet=quiet)


def _whole_asset(input_path, asset, output, view, light_count, size, linear, as_json,
                 quiet) -> None:
    """Render a whole scene or model into ``output`` (sRGB-encoded, or ``linear``) and report it."""
    lights = None
    if light_count:
        lights = preview.ring_lights(light_count)
    result, camera = asset_preview.render_asset(
        asset, view=parse_view(view) if view else None, lights=lights, size=size)
    images.write_image(output, preview.to_display(result.image, linear), bits=8, srgb=not linear)
    for note in asset.notes:
        log(f"{input_path}: {note}", quiet=quiet or as_json)
    log(f"{input_path} → {output} ({len(asset.parts)} meshes, {result.frame_ms:.1f} ms; "
        f"{result.renderer})", quiet=quiet or as_json)
    emit([{"scene": input_path, "output": output, "renderer": result.renderer,
           "frame_ms": result.frame_ms, "meshes": len(asset.parts), "notes": asset.notes,
           "camera": {"position": list(camera.position), "target": list(camera.target),
                      "fov_deg": camera.fov_deg}}],
         as_json=as_json, human=output, quiet=quiet)


def _three_preview(input_path, policy, output, view, light_count, size, as_json,
                   quiet) -> None:
    """A whole glTF model through the three.js plugin in headless Chromium."""
    image, page = three_viewer.preview_three(
        input_path, policy=policy, view=parse_view(view) if view else None,
        lights=preview.ring_lights(light_count) if light_count else None, size=size)
    images.write_image(output, image[..., :3], bits=8, srgb=True)  # three.js encodes sRGB
    renderer = page.summary.get("renderer", "")
    for entry in page.logs:
        log(f"{input_path}: browser {entry.get('level')}: {entry.get('text')}",
            quiet=quiet or as_json)
    log(f"{input_path} → {output} (three.js {page.summary.get('three')}, "
        f"{page.summary.get('frame_ms', float('nan')):.1f} ms; {renderer})",
        quiet=quiet or as_json)
    emit([{"scene": input_path, "output": output, "viewer": "three", "renderer": renderer,
           "three": page.summary.get("three"), "frame_ms": page.summary.get("frame_ms"),
           "materials": page.summary.get("materials", []), "console": page.logs}],
         as_json=as_json, human=output, quiet=quiet)
