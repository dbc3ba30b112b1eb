"""maxmip's fetch cost and exactness against POM-128 on issue 14's wider set of fields.

Prints one table: per field (the study's smooth and walls, and the texel-frequency fields of
surfmaps.study.fields.EXACTNESS_FIELDS at 256², fBm at 128 × 64 (non-square) and a
checkerboard at 100 × 60 (not a power of two)), scale and view: maxmip's mean / max fetches
per pixel, POM-128's (the baseline, measured on the same rays in the same run), their ratio,
POM-128's p95 UV error, maxmip's largest UV error against the exact ground truth and its share
of rays not converged. 32 × 32 rays on the study's entry grid, orthographic views.

Usage: python benchmarks/maxmip_fields.py [--rays 32] [--scales 0.05,0.2] [--elevations 10,2,1]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from surfmaps.material.records import Material
from surfmaps.reference import parallax
from surfmaps.reference.maxmip import maxmip
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import ground_truth as gt
from surfmaps.select import metrics
from surfmaps.select.measure import entry_grid, surface_map, view_vector
from surfmaps.study import fields


def field_set():
    out = [(name, fields.make(name, 256)) for name in ("smooth", "walls")]
    for name in getattr(fields, "EXACTNESS_FIELDS", ()):
        out.append((name, fields.make(name, 256)))
    if hasattr(fields, "fbm"):
        out.append(("fbm 128×64", fields.fbm(64, 128)))
        out.append(("checker 100×60", fields.checker(60, 100)))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rays", type=int, default=32)
    parser.add_argument("--scales", default="0.05,0.2")
    parser.add_argument("--elevations", default="10,2,1")
    args = parser.parse_args()
    scales = [float(s) for s in args.scales.split(",")]
    elevations = [float(e) for e in args.elevations.split(",")]
    uv = entry_grid(args.rays, args.rays)
    print("| field | scale | view | maxmip fetches mean / max | POM-128 mean / max | ratio of "
          "means | POM-128 p95 (texel) | maxmip max error (texel) | maxmip not converged | "
          "maxmip ms |")
    print("|---|---:|---|---|---|---:|---:|---:|---:|---:|")
    for name, height in field_set():
        for scale in scales:
            sampler = SurfaceSampler(surface_map(height, scale))
            for elevation in elevations:
                for azimuth in (0.0, 45.0):
                    v = view_vector(elevation, azimuth)
                    view = np.tile(v, (len(uv), 1))
                    truth = gt.first_hit(height, uv, v, scale)
                    start = time.perf_counter()
                    mm = maxmip(uv, view, sampler, Material(name="m", method="maxmip",
                                                             scale=scale))
                    ms = (time.perf_counter() - start) * 1e3
                    pom = parallax.pom(uv, view, sampler, Material(
                        name="p", method="pom", scale=scale, min_steps=128, max_steps=128))
                    m_mm = metrics.view_metrics(uv, mm.uv, mm.depth, truth, height.shape)
                    m_pom = metrics.view_metrics(uv, pom.uv, pom.depth, truth, height.shape)
                    converged = getattr(mm, "converged", None)
                    not_conv = "n/a" if converged is None else f"{100 * (~converged).mean():.2f} %"
                    print(f"| {name} | {scale:g} | {elevation:g}°/{azimuth:g}° | "
                          f"{mm.fetches.mean():.1f} / {mm.fetches.max()} | "
                          f"{pom.fetches.mean():.1f} / {pom.fetches.max()} | "
                          f"{mm.fetches.mean() / pom.fetches.mean():.2f} | "
                          f"{m_pom['uv_error_texels']['p95']:.3g} | "
                          f"{m_mm['uv_error_texels']['max']:.2g} | {not_conv} | {ms:.0f} |",
                          flush=True)


if __name__ == "__main__":
    main()
