"""Frame time of the three.js plugin in headless Chromium next to the GLSL preview's.

    python benchmarks/three_viewer.py [--sizes 256,512] [--frames 9]

Bakes the sample scene (sample_textures/scenes/sample.toml) into a .glb in a temporary folder
and renders it whole, framed at the preview's default view, with: surfmaps' GLSL preview
(moderngl; llvmpipe here), three.js with the SURFMAPS_parallax plugin and three.js alone
(GLTFLoader: plain normal maps; the plugin's baseline, same browser and run), both in headless
Chromium (SwiftShader WebGL2). ms/frame is the median over --frames frames after a warm-up:
draw + glFinish for the GLSL preview, draw + a one-pixel read-back in Chromium (whose
gl.finish returns before its GPU process has drawn). Prints ONE table, in Markdown.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile

from surfmaps.render import asset_preview, three_viewer
from surfmaps.render.context import get_context, renderer_name

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "sample_textures", "scenes", "sample.toml")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="256,512")
    parser.add_argument("--frames", type=int, default=9)
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    with tempfile.TemporaryDirectory(prefix="surfmaps-bench-three-") as folder:
        subprocess.run([sys.executable, "-m", "surfmaps.cli.main", "bake", SCENE, "-o", folder,
                        "--format", "glb", "--no-validate", "-q"], check=True)
        asset_path = os.path.join(folder, "sample.glb")
        asset = asset_preview.load_gltf_asset(asset_path)
        rows = []
        for size in sizes:
            glsl, _ = asset_preview.render_asset(asset, size=(size, size), frames=args.frames)
            _, plugin = three_viewer.preview_three(asset_path, size=(size, size),
                                                   frames=args.frames)
            _, alone = three_viewer.preview_three(asset_path, size=(size, size),
                                                  frames=args.frames, plugin=False)
            rows.append((size, glsl.frame_ms, plugin.summary["frame_ms"],
                         alone.summary["frame_ms"]))
    print(f"GLSL preview: {renderer_name(get_context())}; Chromium: "
          f"{plugin.summary['renderer']}, three.js r{plugin.summary['three']}\n")
    print("| size | GLSL preview ms | three.js + plugin ms | three.js alone ms | plugin / alone |")
    print("|---|---|---|---|---|")
    for size, glsl_ms, plugin_ms, alone_ms in rows:
        print(f"| {size}² | {glsl_ms:.1f} | {plugin_ms:.1f} | {alone_ms:.1f} | "
              f"{plugin_ms / alone_ms:.2f} |")


if __name__ == "__main__":
    main()
