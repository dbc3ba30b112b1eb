"""Frame time and texture fetches per method: the thesis' tables 1 and 2, measured here.

    python benchmarks/render.py [--sizes 512,1024] [--frames 5] [--lights 1]

Renders a relief material (sample_textures/rock_height.png, or a synthetic field if absent)
on a quad that fills the whole picture at 45° elevation, per method and step count, next to a
plain Phong frame measured in the same run. ms/frame is the median wall clock of draw +
glFinish over --frames frames after one warm-up (GL timer queries are unreliable on llvmpipe,
docs/peers.md). Fetches per pixel (min/mean/max of the shader's own study-mode counter) at the
first size. Prints ONE table, in Markdown.
"""

from __future__ import annotations

import argparse
import os
import sys
from dataclasses import replace

import numpy as np

from surfmaps.material import surface as surface_module
from surfmaps.material.records import Camera, Material, PointLight
from surfmaps.mesh import primitives
from surfmaps.render import preview
from surfmaps.render.context import get_context, renderer_name

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLE = os.path.join(HERE, "..", "sample_textures", "rock_height.png")

#: (label, parameters) rows; each a Material override on a pom base.
CONFIGS = [
    ("phong", "", dict(method="phong")),
    ("normal", "", dict(method="normal")),
    ("parallax", "", dict(method="parallax")),
    ("offset_limited", "", dict(method="offset_limited")),
    ("iterative", "2 iterations", dict(method="iterative", iterations=2)),
    ("iterative", "5 iterations", dict(method="iterative", iterations=5)),
    ("steep", "32 steps", dict(method="steep", min_steps=32, max_steps=32)),
    ("pom", "8 steps", dict(method="pom", min_steps=8, max_steps=8)),
    ("pom", "32 steps", dict(method="pom", min_steps=32, max_steps=32)),
    ("pom", "128 steps", dict(method="pom", min_steps=128, max_steps=128)),
    ("pom", "8-32 steps by N·V", dict(method="pom", min_steps=8, max_steps=32)),
    ("pom", "20 steps + 5 shadow", dict(method="pom", min_steps=20, max_steps=20, shadows=True,
                                       shadow_steps=5)),
    ("pom", "20 steps + 20 shadow", dict(method="pom", min_steps=20, max_steps=20, shadows=True,
                                        shadow_steps=20)),
    ("pom", "20 steps, silhouettes", dict(method="pom", min_steps=20, max_steps=20,
                                         silhouettes=True)),
    ("relief", "32 steps + 5 bisections", dict(method="relief", min_steps=32, max_steps=32,
                                               refinement_steps=5)),
    ("maxmip", "exact (max pyramid)", dict(method="maxmip")),
    ("maxmip", "+ 5 shadow", dict(method="maxmip", shadows=True, shadow_steps=5)),
]


def _height() -> np.ndarray:
    if os.path.exists(SAMPLE):
        from surfmaps.files import images

        height, _ = images.read_height(SAMPLE)
        return height
    y, x = np.mgrid[0:512, 0:512] / 512.0
    return (0.5 + 0.25 * np.sin(12 * np.pi * x) * np.sin(10 * np.pi * y)).astype(np.float32)


def _scene():
    """A quad large enough to fill a 45° view, its uv tiled 4 times."""
    mesh = primitives.flat_quad(6.0)
    mesh.uvs = mesh.uvs * 4.0
    camera = Camera(position=(0.0, -2.0, 2.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 1.0),
                    fov_deg=45.0)
    return mesh, camera


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="512,1024")
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--lights", type=int, default=1)
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    ctx = get_context()
    base = Material(name="rock", scale=0.05)
    surface = surface_module.surface_map_from_height(_height(), base.scale)
    mesh, camera = _scene()
    lights = preview.ring_lights(args.lights) if args.lights > 1 else \
        [PointLight(position=(-2.0, -1.0, 2.0))]
    rows = []
    phong_ms = {}
    for label, params, overrides in CONFIGS:
        material = replace(base, **overrides)
        times = {}
        for size in sizes:
            result = preview.render(mesh, material, lights, camera, surface_map=surface,
                                    size=(size, size), frames=args.frames, ctx=ctx)
            times[size] = result.frame_ms
            if label == "phong":
                phong_ms[size] = result.frame_ms
        study = preview.render(mesh, material, lights, camera, surface_map=surface,
                               size=(sizes[0], sizes[0]), study=True, frames=1, ctx=ctx)
        fetches = study.image[..., 3][study.coverage]
        coverage = float(study.coverage.mean())
        rows.append((label, params, times, fetches, coverage))
    head = sizes[0]
    print(f"# Render benchmark on {renderer_name(ctx)}, {args.lights} light(s), "
          f"median of {args.frames} frames, 45° view filling the frame")
    print()
    cells = [f"{s}² ms" for s in sizes]
    print("| method | parameters | " + " | ".join(cells) + f" | × Phong ({head}²) "
          f"| fetches/px min / mean / max | coverage |")
    print("|---|---|" + "---:|" * len(sizes) + "---:|---:|---:|")
    for label, params, times, fetches, coverage in rows:
        ratio = times[head] / phong_ms[head] if phong_ms.get(head) else float("nan")
        f = (f"{fetches.min():.0f} / {fetches.mean():.1f} / {fetches.max():.0f}"
             if fetches.size else "-")
        print(f"| {label} | {params} | " + " | ".join(f"{times[s]:.1f}" for s in sizes)
              + f" | {ratio:.1f} | {f} | {100 * coverage:.0f} % |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
