"""Seconds to bake the sample scene (maps + tangents + both formats) and the share of each stage.

    python3 benchmarks/bake.py [--repeats 3] [--validate] [--scene sample_textures/scenes/sample.toml]

Each repeat bakes into a fresh temporary folder (median of the repeats is printed). Baseline,
measured in the same run: writing the same surface textures alone with
``convert.height_to_maps`` (what ``surfmaps normal`` / ``pack`` do per file), so the table shows
what the bake adds on top of the maps. Prints one Markdown table; stages come from
``BakeResult.seconds`` (maps: read heights, normals, pack, PNG encode, each distinct texture
once; meshes: primitives / mesh files; tangents; gltf: .glb and .gltf writers; osgt).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time

from surfmaps.bake.scene import bake_scene
from surfmaps.maps import convert, normals
from surfmaps.material.plan import scene_plan
from surfmaps.material.records import load_scene

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def bake_once(scene, validate: bool) -> tuple[float, dict]:
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        result = bake_scene(scene, out, ("glb", "gltf", "osgt"), validate=validate)
        return time.perf_counter() - start, result.seconds


def maps_baseline(scene) -> float:
    """Write each distinct surface texture of the scene with convert.height_to_maps."""
    sources = scene_plan(scene, "gltf").textures
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        for i, source in enumerate(sources):
            options = normals.NormalOptions(scale=source.scale, filter=source.filter or "central",
                                            edges=source.edges)
            target = os.path.join(out, f"{i}.png")
            convert.height_to_maps(source.height_map, options=options, bits=source.bits,
                                   **({"packed_path": target} if source.channels == "RGBA"
                                      else {"normal_path": target}))
        return time.perf_counter() - start


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scene", default=os.path.join(REPO, "sample_textures", "scenes",
                                                        "sample.toml"))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--validate", action="store_true",
                        help="also run surfmaps.validate per material (needs OpenGL)")
    args = parser.parse_args(argv)
    scene = load_scene(args.scene)
    bake_once(scene, False)  # warm-up: imports, file cache
    totals, stages = [], []
    for _ in range(args.repeats):
        total, seconds = bake_once(scene, args.validate)
        totals.append(total)
        stages.append(seconds)
    baseline = statistics.median(maps_baseline(scene) for _ in range(args.repeats))
    total = statistics.median(totals)
    names = sorted({name for s in stages for name in s}, key=lambda n: -statistics.median(
        s.get(n, 0.0) for s in stages))
    sources = len(scene_plan(scene, "gltf").textures)
    print(f"bake of {os.path.relpath(args.scene, REPO)}: {len(scene.meshes)} meshes, "
          f"{len(scene.materials)} materials, {sources} distinct textures, formats glb + gltf + "
          f"osgt; median of {args.repeats} (python {sys.version.split()[0]}, {os.cpu_count()} "
          f"cores)\n")
    print("| stage | seconds | share of bake |")
    print("|---|---:|---:|")
    accounted = 0.0
    for name in names:
        seconds = statistics.median(s.get(name, 0.0) for s in stages)
        accounted += seconds
        print(f"| {name} | {seconds:.3f} | {100 * seconds / total:.1f} % |")
    print(f"| other (planning, folders) | {max(0.0, total - accounted):.3f} | "
          f"{100 * max(0.0, total - accounted) / total:.1f} % |")
    print(f"| **bake total** | **{total:.3f}** | 100 % |")
    print(f"| baseline: same textures with convert.height_to_maps | {baseline:.3f} | "
          f"{100 * baseline / total:.1f} % |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
