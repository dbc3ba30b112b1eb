"""What each GPU format makes of level 0 of the benchmark maps
(docs/mips.md, "KTX2: what encodes and why"): the angle between the normal a target decodes to and the RGBA8 transcode's.

    python3 benchmarks/ktx2_targets.py [--size 512] [--json out.json]

Maps: those of benchmarks/mips.py (the five sample height maps at their materials' scales,
Bevy's parallax-cube normal map and a ``--size`` crop of the Lantern's, where the peer data is
present). Each map's level 0 alone is encoded as UASTC (``ktx2.encode_levels_bytes``, as
``surfmaps mips`` does), transcoded by opengl-basisu to every target and decoded by the OpenGL
driver (``surfmaps.render.ktx2_gpu``). One Markdown table of p95 / max degrees per target.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile

from surfmaps.files import ktx2
from surfmaps.maps import normals
from surfmaps.render import context, ktx2_gpu

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mips  # noqa: E402  (benchmarks/mips.py: the same maps)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--json")
    args = parser.parse_args()
    results = {}
    with tempfile.TemporaryDirectory() as folder:
        for name, normal in mips.maps(args.size, quick=False).items():
            path = os.path.join(folder, f"{name}.ktx2")
            ktx2.encode_levels(path, [normals.encode(normal, 8)])
            description = ktx2.describe(path, normal_map=True)
            view = ktx2_gpu.gpu_view(path, description)
            results[name] = {"size": normal.shape[:2], **view["levels"][0]}
    names = ktx2_gpu.TARGETS
    print(f"decoder: {context.renderer_name()}; level 0, angle to the RGBA8 transcode, "
          "p95 / max degrees\n")
    print("| map | size | " + " | ".join(ktx2_gpu.LABELS[n] for n in names) + " |")
    print("|---|---|" + "---|" * len(names))
    for name, row in results.items():
        cells = [f"{row[n]['p95_deg']:.2f} / {row[n]['max_deg']:.1f}" for n in names]
        print(f"| {name} | {row['size'][1]}² | " + " | ".join(cells) + " |")
    if args.json:
        with open(args.json, "w") as handle:
            json.dump(results, handle, indent=2)


if __name__ == "__main__":
    main()
