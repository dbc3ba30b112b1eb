"""Options shared by several commands. Defaults come from the library, never restated here."""

from __future__ import annotations

import click

from surfmaps.files import images, limits
from surfmaps.maps import normals

#: The type of every input-file argument: click checks nothing, so a folder, a missing or an
#: unreadable file is reported by the library (one line naming it, exit 1), not as a usage
#: error (exit 2, which is for malformed options only).
INPUT_FILE = click.Path()
#: The type of every output-file option: files.atomic.check_output checks it before any long computation.
OUTPUT_FILE = click.Path()


class PixelCount(click.ParamType):
    """A pixel limit: N (pixels), WxH (their product) or "none" (no limit)."""

    name = "PIXELS"

    def convert(self, value, param, ctx):
        if value is None or isinstance(value, int):
            return value
        text = str(value).strip().lower()
        if text == "none":
            return None
        try:
            parts = [int(p) for p in text.split("x")]
        except ValueError:
            parts = []
        if len(parts) not in (1, 2) or min(parts) < 1:
            self.fail(f"expected a pixel count N, WxH or 'none', not {value!r}", param, ctx)
        return parts[0] * (parts[1] if len(parts) == 2 else 1)


def max_pixels_option(function):
    """--max-pixels: the largest input image (width x height) decoded, checked from its header."""
    return click.option(
        "--max-pixels", type=PixelCount(), default=str(limits.DEFAULT_MAX_PIXELS),
        show_default="268435456 = 16384x16384",
        help="Refuse input images with more pixels than this (N, WxH or 'none'), checked from "
             "the file's header before decoding, so a small file that decodes to gigabytes "
             "fails at once instead of exhausting memory. A fixed number, not one derived from "
             "free memory, so the same files pass on every machine.")(function)

_DEFAULTS = normals.NormalOptions()


def normal_map_options(function=None, *, edges_default: str = _DEFAULTS.edges):
    """--filter, --scale / --depth + --texture-size, --edges, --convention.

    edges_default: the --edges default (``normal`` and ``pack`` use
    normals.FILE_EDGES_DEFAULT, "auto"). Use as @normal_map_options or
    @normal_map_options(edges_default=...).
    """
    if function is None:
        return lambda inner: normal_map_options(inner, edges_default=edges_default)
    decorators = [
        click.option("--filter", "filter_name", type=click.Choice(normals.FILTERS),
                     default=_DEFAULTS.filter, show_default=True,
                     help="Gradient filter. central is the most accurate on fine detail; "
                          "sobel5 smooths the banding of 8-bit sources."),
        click.option("--scale", type=float, default=None,
                     help=f"Relief depth in UV units (z = scale * height); the same number "
                          f"drives parallax later. [default: {_DEFAULTS.scale}]"),
        click.option("--depth", type=float, default=None,
                     help="Relief depth in world units (needs --texture-size)."),
        click.option("--texture-size", type=float, default=None,
                     help="World width covered by the texture, in the units of --depth."),
        click.option("--edges", type=click.Choice(normals.EDGE_MODES),
                     default=edges_default, show_default=True,
                     help="wrap: seamless tiling; clamp: decals; auto: wrap when the map tiles "
                          "(surfmaps info's seam test), else clamp, with a warning."),
        click.option("--convention", type=click.Choice(normals.CONVENTIONS),
                     default=_DEFAULTS.convention, show_default=True,
                     help="Green channel: opengl (+Y up) or directx (-Y)."),
    ]
    for decorator in reversed(decorators):
        function = decorator(function)
    return function


def build_normal_options(filter_name, scale, depth, texture_size, edges, convention):
    """NormalOptions from the CLI values (raises click.UsageError on contradictions)."""
    if depth is not None or texture_size is not None:
        if scale is not None:
            raise click.UsageError("give either --scale or --depth with --texture-size, not both")
        if depth is None or texture_size is None:
            raise click.UsageError("--depth and --texture-size go together")
        scale = normals.scale_from_depth(depth, texture_size)
    if scale is None:
        scale = _DEFAULTS.scale
    return normals.NormalOptions(scale=scale, filter=filter_name, edges=edges,
                                 convention=convention)


invert_option = click.option(
    "--invert", is_flag=True,
    help="The input is a depth map (white = deep): height = 1 - value.")


def bits_option(default=8):
    return click.option("--bits", type=click.Choice(["8", "16", "half", "float"]),
                        default=str(default), show_default=True,
                        help="Output sample type: 8/16-bit integer (PNG, TIFF), half/float (EXR, TIFF).")


def parse_bits(value: str):
    return int(value) if value in ("8", "16") else value


def resource_options(function):
    """--root DIR and --allow-outside-root: the resource policy (surfmaps.files.resources) for the
    files an input refers to. Passes ``root`` and ``allow_outside_root``."""
    decorators = [
        click.option("--root", type=click.Path(file_okay=False), default=None,
                     help="Folder every file an input refers to (glTF buffers and images, "
                          "paths in materials and scenes) must lie in. [default: the current "
                          "folder when the input is inside it, else the input's own folder]"),
        click.option("--allow-outside-root", is_flag=True,
                     help="Trusted input: follow references outside the root (FIFOs, devices "
                          "and kernel files are still refused)."),
    ]
    for decorator in reversed(decorators):
        function = decorator(function)
    return function
def png_level_option(function):
    """--png-level: the PNG compression level of PNG outputs."""
    return click.option(
        "--png-level", type=click.IntRange(min(images.PNG_LEVELS), max(images.PNG_LEVELS)),
        default=images.PNG_DEFAULT_LEVEL, show_default=True,
        help="PNG compression: 0 stores, 1-3 deflate with ISA-L (fast), 4-9 with zlib "
             "(smaller on very smooth maps, about 10x slower; 6 is libpng's default).")(function)
