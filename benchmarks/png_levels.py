"""PNG size and encode time per ``--png-level``, on the sample height maps packed as
``surfmaps pack`` writes them, against OpenImageIO's default PNG writer (libpng: adaptive row
filters, zlib level 6).

    python3 benchmarks/png_levels.py [--repeats 3] [--maps bricks,rock]

For each sample map (sample_textures/*_height.png): its packed RGBA8 normal + height map
(central differences, scale 0.05, edges wrap, 8-bit codes), then every level 0–9 of
``images.write_image`` and OpenImageIO's default, each into a temporary folder. Prints one
Markdown table: bytes per level as a ratio to OpenImageIO's file, the smallest level, and the
encode time as a ratio to level 1's (best of ``repeats``; the machines are shared: read the
ratios, not the seconds). This is where README.md's figures on ``--png-level`` come from
(docs/measurements.md, "PNG levels").
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from surfmaps.files import images  # noqa: E402
from surfmaps.material.surface import surface_map_from_height  # noqa: E402

LEVELS = tuple(range(10))


def _oiio_default_png(path: str, packed: np.ndarray) -> None:
    import OpenImageIO as oiio

    spec = oiio.ImageSpec(packed.shape[1], packed.shape[0], packed.shape[2], oiio.UINT8)
    spec.attribute("oiio:UnassociatedAlpha", 1)
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(np.ascontiguousarray(packed))
    out.close()


def _best(function, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def measure(name: str, folder: str, repeats: int) -> dict:
    """{level: (bytes, seconds)} and the OpenImageIO file's bytes for sample map ``name``."""
    height, _image = images.read_height(REPO / "sample_textures" / f"{name}_height.png")
    packed = images.quantize(surface_map_from_height(height, 0.05), 8)  # RGB normal, A height
    out = {}
    for level in LEVELS:
        path = os.path.join(folder, f"{name}_{level}.png")
        seconds = _best(lambda: images.write_image(path, packed, bits=8, png_compression=level),
                        repeats)
        out[level] = (os.path.getsize(path), seconds)
    reference = os.path.join(folder, f"{name}_oiio.png")
    _oiio_default_png(reference, packed)
    return {"levels": out, "oiio": os.path.getsize(reference), "shape": packed.shape}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--maps", default="bricks,bump_chart,cobblestones,rock,wood_planks")
    args = parser.parse_args()
    print(f"packed RGBA8 PNG per level vs OpenImageIO's default (load average "
          f"{os.getloadavg()[0]:.1f}; best of {args.repeats})")
    print("| map | size | " + " | ".join(f"L{level}" for level in LEVELS)
          + " | smallest | time L9 / L1 | time L6 / L1 |")
    print("|---|---|" + "---|" * len(LEVELS) + "---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for name in args.maps.split(","):
            result = measure(name, folder, args.repeats)
            levels, oiio = result["levels"], result["oiio"]
            ratios = " | ".join(f"{levels[level][0] / oiio:.3f}" for level in LEVELS)
            smallest = min(LEVELS, key=lambda level: levels[level][0])
            print(f"| {name} | {result['shape'][1]}² | {ratios} | L{smallest} | "
                  f"{levels[9][1] / levels[1][1]:.1f}x | {levels[6][1] / levels[1][1]:.1f}x |")


if __name__ == "__main__":
    main()
