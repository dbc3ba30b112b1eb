"""Cost of the exact ground truth against dense sampling, per view elevation.

    python benchmarks/study.py [--size 256] [--rays 4096] [--scale 0.05] [--field smooth]

For each elevation: rays per second of ``ground_truth.first_hit`` (exact, exits included) and
of ``ground_truth.dense_first_hit`` with one sample per texel of the ray's footprint (the
cheapest dense march that could see a 1-texel wall, and still not exact) measured in the same
run, the cells walked per ray, and the largest disagreement between the two in texels.
Prints ONE table, in Markdown.
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np

from surfmaps.select import ground_truth as gt
from surfmaps.select.measure import entry_grid, view_vector
from surfmaps.study import fields


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--rays", type=int, default=4096)
    parser.add_argument("--scale", type=float, default=0.05)
    parser.add_argument("--field", default="smooth")
    args = parser.parse_args(argv)
    height = fields.make(args.field, args.size)
    side = int(math.isqrt(args.rays))
    uv = entry_grid(side, side)
    print(f"# Ground truth vs dense sampling: {args.field} {args.size}², {len(uv)} rays, "
          f"scale {args.scale:g}, azimuth 45°")
    print()
    print("| elevation | exact rays/s | cells/ray (mean / max) | dense rays/s | dense samples "
          "| max |exact − dense| (texels) |")
    print("|---|---:|---:|---:|---:|---:|")
    for elevation in (90.0, 45.0, 10.0, 2.0, 1.0):
        view = view_vector(elevation, 45.0)
        start = time.perf_counter()
        hit = gt.first_hit(height, uv, view, args.scale)
        exact_s = time.perf_counter() - start
        run = np.linalg.norm(hit.step_uv[0] * args.size)
        samples = max(8, int(math.ceil(run)))
        start = time.perf_counter()
        dense = gt.dense_first_hit(height, uv, view, args.scale, samples=samples)
        dense_s = time.perf_counter() - start
        diff = float(np.max(np.abs(dense - hit.depth)) * max(run, 1.0))
        print(f"| {elevation:g}° | {len(uv) / exact_s:,.0f} | {hit.cells.mean():.1f} / "
              f"{hit.cells.max()} | {len(uv) / dense_s:,.0f} | {samples} | {diff:.2e} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
