"""Mip-chain error per level for every rule on real normal maps, the time of `surfmaps mips`,
and KTX2 size against PNG (docs/mips.md).

    python3 benchmarks/mips.py [--size 512] [--roughness 0.3] [--time-size 4096]
                               [--json out.json] [--svg plot.svg] [--quick]

Maps: the five sample height maps turned into normals at their materials' scales
(sample_textures/scenes/materials/*.toml), Bevy's parallax-cube normal map (348², not a power
of two) and the Lantern's normal map (Khronos; a ``--size`` crop of its 2048²), each with a
constant base roughness. For each map and level ≥ 1: the relative L1 error
(``mip_chains.level_error``) of each anchor rule and of surfmaps' fitted lobes against the
ground truth on the 24 scoring pairs (``light_view_pairs``), the same on 48 held-out pairs
neither the scoring nor the fitting set holds (``held_out_pairs``), and the best single
roughness per texel with the mean normal kept (exhaustive search over 128 values: the issue's
"best lobe"). Last rows: wall time of ``surfmaps mips`` on a ``--time-size``² map (the
cobblestones normal map tiled), with ``--rule renormalize`` in the same run as the baseline,
and the KTX2 file sizes next to the PNGs of level 0.

One Markdown table; ratios are against the best anchor of the same map and level.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from surfmaps.files import images, srgb
from surfmaps.maps import ggx_fit, normals
from surfmaps.maps import mip_chains as mc

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAMPLES = os.path.join(REPO, "sample_textures")
# ../shared/peer-data beside the checkout (CONTRIBUTING.md); from a worktree one level deeper.
PEER = next((p for p in (os.path.join(os.path.dirname(REPO), "shared", "peer-data"),
                         os.path.join(os.path.dirname(os.path.dirname(REPO)), "shared",
                                      "peer-data")) if os.path.isdir(p)),
            os.path.join(os.path.dirname(REPO), "shared", "peer-data"))
BEVY = os.path.join(PEER, "bevy", "parallax_cube", "cube_normal.png")
LANTERN = os.path.join(PEER, "khronos", "Lantern", "Lantern_normal.png")
MAPS = ("bricks", "cobblestones", "rock", "wood_planks", "bump_chart")
NTT = os.path.join(PEER, "khronos", "NormalTangentTest", "NormalTangentTest.glb")
# Held-out maps: real normal maps no rule was tuned on, run once after the rule was final.
# The NormalTangentTest normal texture (NormalTangentMirrorTest holds the same image) around
# two of its hemispheres, and two Lantern crops disjoint from the tuned centre crop.
HELD_OUT_CROPS = {"ntt_bumps": (NTT, 100, 150), "lantern_top_left": (LANTERN, 0, 0),
                  "lantern_bottom_left": (LANTERN, 1536, 0)}


def _scale(name: str) -> float:
    text = open(os.path.join(SAMPLES, "scenes", "materials", f"{name}.toml")).read()
    match = re.search(r"^scale\s*=\s*([0-9.]+)", text, re.M)
    if match:
        return float(match.group(1))
    depth = float(re.search(r"^depth\s*=\s*([0-9.]+)", text, re.M).group(1))
    size = float(re.search(r"^texture_size\s*=\s*([0-9.]+)", text, re.M).group(1))
    return depth / size


def sample_normal(name: str, size: int) -> np.ndarray:
    height, _ = images.read_height(os.path.join(SAMPLES, f"{name}_height.png"))
    normal = normals.from_height(height, normals.NormalOptions(scale=_scale(name)))
    return normal[:size, :size]


def maps(size: int, quick: bool) -> dict:
    out = {name: sample_normal(name, size) for name in (MAPS[:2] if quick else MAPS)}
    if os.path.isfile(BEVY):
        out["bevy_cube"] = mc.unit_normals(images.read_image(BEVY).pixels, encoded=True)
    if os.path.isfile(LANTERN) and not quick:
        pixels = images.read_image(LANTERN).pixels
        h, w = pixels.shape[:2]
        top, left = (h - size) // 2, (w - size) // 2
        out["lantern"] = mc.unit_normals(pixels[top:top + size, left:left + size],
                                         encoded=True)
    return out


def _glb_normal_pixels(path: str) -> np.ndarray:
    from surfmaps.gltf import document as gd

    doc = gd.load(path)
    texture = doc.items("textures")[doc.items("materials")[0]["normalTexture"]["index"]]
    return images.read_image_bytes(gd.image_bytes(doc, texture["source"]), suffix=".png",
                                   name=path).pixels


def held_out_maps(size: int) -> dict:
    """The held-out maps (HELD_OUT_CROPS): size² crops at (top, left), unit normals."""
    out = {}
    for name, (path, top, left) in HELD_OUT_CROPS.items():
        if not os.path.isfile(path):
            continue
        pixels = (_glb_normal_pixels(path) if path.endswith(".glb")
                  else images.read_image(path).pixels)
        out[name] = mc.unit_normals(pixels[top:top + size, left:left + size], encoded=True)
    return out


def measure_map(normal: np.ndarray, roughness: float) -> list[dict]:
    """Per level ≥ 1: every rule's error on the scoring and the held-out pairs, the best
    mean-normal roughness, and the seconds the surfmaps chain took."""
    base = mc.roughness_map(roughness, normal.shape[:2])
    levels = mc.footprint_levels(normal, base)
    sizes = [lv.size for lv in levels[1:]]
    start = time.perf_counter()
    chain = mc.build_chain(normal, base, rule="surfmaps", levels=levels)
    fit_seconds = time.perf_counter() - start
    held = ggx_fit.held_out_pairs()
    truths = mc.ground_truth(normal, base, sizes)
    held_truths = mc.ground_truth(normal, base, sizes, *held)
    rows = []
    for i, (level, truth, held_truth) in enumerate(zip(levels[1:], truths, held_truths), 1):
        row = {"level": i, "size": level.size, "score": {}, "held": {}}
        for rule in mc.ANCHOR_RULES:
            r = mc.anchor_roughness(rule, level)
            row["score"][rule] = mc.level_error(level.normal, r, truth)
            row["held"][rule] = mc.level_error(level.normal, r, held_truth, *held)
        ours = chain.levels[i]
        row["score"]["surfmaps"] = mc.level_error(ours.normal, ours.roughness, truth)
        row["held"]["surfmaps"] = mc.level_error(ours.normal, ours.roughness, held_truth, *held)
        best_r = ggx_fit.best_lobe_roughness(level.normal, truth, samples=128)
        row["best_lobe"] = mc.level_error(level.normal, best_r, truth)
        rows.append(row)
    rows[0]["fit_seconds"] = fit_seconds
    return rows


def time_cli(size: int, folder: str, guard_size: int = 1024) -> dict:
    """Wall seconds of `surfmaps mips` on a size² tiled map for the surfmaps rule and the
    renormalise-only baseline (with the 1-minute load average after each), the file sizes, and
    the fit alone with and without the guard on a guard_size² crop."""
    tile = sample_normal("cobblestones", 512)
    reps = -(-size // 512)
    big = np.tile(tile, (reps, reps, 1))[:size, :size]
    png8 = os.path.join(folder, "big8.png")
    png16 = os.path.join(folder, "big16.png")
    images.write_image(png8, normals.encode(big, 8), bits=8)
    images.write_image(png16, normals.encode(big, 16), bits=16)
    out = {"size": size, "png8_bytes": os.path.getsize(png8),
           "png16_bytes": os.path.getsize(png16)}
    for rule in ("renormalize", "surfmaps"):
        target = os.path.join(folder, f"{rule}.ktx2")
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "surfmaps.cli.main", "mips", png8, "-o", target,
                        "--rule", rule, "--roughness", "0.3", "-q"], check=True)
        out[f"{rule}_seconds"] = time.perf_counter() - start
        out[f"{rule}_load"] = os.getloadavg()[0]
        out[f"{rule}_ktx2_bytes"] = os.path.getsize(target)
        out[f"{rule}_roughness_ktx2_bytes"] = os.path.getsize(target.replace(".ktx2",
                                                                            "_roughness.ktx2"))
    # The fit alone in this process, with and without the guard (its cost).
    out["guard_size"] = guard_size
    for guard in (False, True):
        start = time.perf_counter()
        mc.build_chain(big[:guard_size, :guard_size], 0.3, guard=guard)
        out[f"fit_guard_{guard}_seconds"] = time.perf_counter() - start
    return out


def uastc_level0_error(normal: np.ndarray, folder: str) -> dict:
    """p50/p95/max angle (degrees) between a map's level-0 normals and their UASTC encoding
    read back through opengl-basisu (RGBA8), next to 8-bit quantisation alone."""
    from surfmaps.files import ktx2

    h, w = (normal.shape[0] // 4) * 4, (normal.shape[1] // 4) * 4
    normal = normal[:h, :w]
    codes = normals.encode(normal, 8)
    path = ktx2.encode_levels(os.path.join(folder, "level0.ktx2"), [codes])
    back = normals.decode(ktx2.transcode(open(path, "rb").read(), 0)[..., :3])

    def stats(other):
        angle = np.degrees(np.arccos(np.clip(np.sum(other * normal, -1), -1.0, 1.0)))
        return {"p50": float(np.percentile(angle, 50)), "p95": float(np.percentile(angle, 95)),
                "max": float(angle.max())}

    return {"uastc": stats(back), "codes8": stats(normals.decode(codes))}


def strip(normal: np.ndarray, roughness: float, level: int, path: str, *, scale: int = 4) -> None:
    """A picture of one level as a distant view sees it, under one light/view pair (view 45°
    up, light at its mirror): truth (the footprint mean of the full-resolution highlight) |
    renormalise-only | surfmaps, side by side, each level texel drawn as scale × scale pixels,
    tone-mapped x / (1 + x) on a shared exposure, then sRGB-encoded: a picture for people
    (8-bit PNG with an sRGB chunk)."""
    base = mc.roughness_map(roughness, normal.shape[:2])
    chain = mc.build_chain(normal, base, rule="surfmaps")
    levels = mc.footprint_levels(normal, base)
    lights, views = ggx_fit.light_view_pairs()
    pick = slice(8, 9)  # the 45° ring's first view, mirror light
    light, view = lights[pick], views[pick]
    size = levels[level].size
    truth = mc.ground_truth(normal, base, [size], light, view)[0][..., 0]
    plain = ggx_fit.ggx_specular(levels[level].normal, levels[level].roughness, light, view)[..., 0]
    ours = ggx_fit.ggx_specular(chain.levels[level].normal, chain.levels[level].roughness, light,
                           view)[..., 0]
    exposure = 1.0 / max(float(np.percentile(truth, 99)), 1e-6)
    panels = []
    for image in (truth, plain, ours):
        mapped = (image * exposure) / (1.0 + image * exposure)
        panels.append(np.kron(mapped, np.ones((scale, scale), np.float32)))
        panels.append(np.ones((panels[-1].shape[0], 4), np.float32))
    picture = srgb.from_linear(np.clip(np.concatenate(panels[:-1], axis=1), 0, 1))
    images.write_image(path, picture, bits=8, srgb=True)


def _svg(results: dict, path: str) -> None:
    """Median (over maps) scoring error per level for each rule, log scale, as SVG."""
    rules = list(mc.ANCHOR_RULES) + ["surfmaps"]
    depth = max(len(rows) for rows in results.values())
    med = {rule: [statistics.median(rows[i]["score"][rule] for rows in results.values()
                                    if len(rows) > i) for i in range(depth)] for rule in rules}
    width, height, pad = 640, 360, 50
    lo, hi = np.log10(min(min(v) for v in med.values()) * 0.8), np.log10(
        max(max(v) for v in med.values()) * 1.2)
    x = lambda i: pad + (width - 2 * pad) * i / max(depth - 1, 1)
    y = lambda e: height - pad - (height - 2 * pad) * (np.log10(e) - lo) / (hi - lo)
    colours = ["#888", "#d62728", "#ff7f0e", "#9467bd", "#2ca02c", "#1f77b4"]
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             'font-family="sans-serif" font-size="11">',
             f'<rect width="{width}" height="{height}" fill="white"/>',
             f'<text x="{pad}" y="20">median relative L1 error per level (log scale), '
             f'{len(results)} maps</text>']
    for i in range(depth):
        parts.append(f'<text x="{x(i) - 4:.0f}" y="{height - pad + 16}">{i + 1}</text>')
    for e in (0.01, 0.03, 0.1, 0.3, 1.0):
        if lo <= np.log10(e) <= hi:
            parts.append(f'<line x1="{pad}" x2="{width - pad}" y1="{y(e):.1f}" y2="{y(e):.1f}" '
                         'stroke="#eee"/>')
            parts.append(f'<text x="8" y="{y(e) + 4:.1f}">{e:g}</text>')
    for k, rule in enumerate(rules):
        points = " ".join(f"{x(i):.1f},{y(v):.1f}" for i, v in enumerate(med[rule]))
        parts.append(f'<polyline points="{points}" fill="none" stroke="{colours[k]}" '
                     f'stroke-width="{3 if rule == "surfmaps" else 1.5}"/>')
        parts.append(f'<text x="{width - pad + 4 - 120}" y="{40 + 14 * k}" '
                     f'fill="{colours[k]}">{rule}</text>')
    parts.append(f'<text x="{width / 2 - 20:.0f}" y="{height - 8}">level</text></svg>')
    with open(path, "w") as handle:
        handle.write("\n".join(parts))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", type=int, default=512, help="crop of each map (texels)")
    parser.add_argument("--roughness", type=float, default=0.3)
    parser.add_argument("--time-size", type=int, default=4096)
    parser.add_argument("--guard-size", type=int, default=1024,
                        help="crop the guard's cost is timed on")
    parser.add_argument("--json", help="write every number here")
    parser.add_argument("--svg", help="write the error-per-level plot here")
    parser.add_argument("--quick", action="store_true", help="three maps, 1024² timing")
    args = parser.parse_args()
    if args.quick:
        args.time_size = min(args.time_size, 1024)
    results = {name: measure_map(normal, args.roughness)
               for name, normal in maps(args.size, args.quick).items()}
    held_maps = {} if args.quick else {
        name: measure_map(normal, args.roughness) for name, normal in
        held_out_maps(args.size).items()}
    with tempfile.TemporaryDirectory() as folder:
        timing = time_cli(args.time_size, folder, min(args.guard_size, args.time_size))
        uastc = {name: uastc_level0_error(normal, folder)
                 for name, normal in maps(args.size, args.quick).items()}
    rules = list(mc.ANCHOR_RULES)
    head = ["map", "level", "size"] + rules + ["best anchor", "surfmaps", "anchor/surfmaps",
                                              "best lobe (r only)", "held-out: best anchor",
                                              "held-out: surfmaps", "held-out ratio"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    blank = [""] * (len(head) - 3)
    for group, label in ((results, "all"), (held_maps, "held-out maps")):
        if not group:
            continue
        ratios, held_ratios, wins, score_wins, total, lobe_ok = [], [], 0, 0, 0, 0
        for name, rows in group.items():
            for row in rows:
                best = min(row["score"][r] for r in rules)
                held_best = min(row["held"][r] for r in rules)
                ours, held_ours = row["score"]["surfmaps"], row["held"]["surfmaps"]
                ratios.append(best / max(ours, 1e-12))
                held_ratios.append(held_best / max(held_ours, 1e-12))
                total += 1
                score_wins += ours <= best
                wins += ours <= best and held_ours <= held_best
                lobe_ok += ours <= 1.15 * row["best_lobe"]
                h, w = row["size"]
                lines.append("| " + " | ".join(
                    [name, str(row["level"]), f"{w}x{h}"]
                    + [f"{row['score'][r]:.3f}" for r in rules]
                    + [f"{best:.3f}", f"**{ours:.3f}**", f"{best / max(ours, 1e-12):.2f}x",
                       f"{row['best_lobe']:.3f}", f"{held_best:.3f}", f"{held_ours:.3f}",
                       f"{held_best / max(held_ours, 1e-12):.2f}x"]) + " |")
        lines.append(f"| **{label}** | median | | " + " | ".join(
            [""] * len(rules) + ["", "", f"**{statistics.median(ratios):.2f}x**", "", "", "",
                                 f"**{statistics.median(held_ratios):.2f}x**"]) + " |")
        lines.append(f"| **{label}** | ≤ every anchor (scoring pairs) | {score_wins}/{total} | "
                     + " | ".join(blank) + " |")
        lines.append(f"| **{label}** | ≤ every anchor (both pair sets) | {wins}/{total} | "
                     + " | ".join(blank) + " |")
        lines.append(f"| **{label}** | within 15 % of best r-only lobe | {lobe_ok}/{total} | "
                     + " | ".join(blank) + " |")
    t = timing
    lines.append(f"| time {t['size']}² | renormalize (baseline) | {t['renormalize_seconds']:.1f} s"
                 f" (load {t['renormalize_load']:.1f}) | " + " | ".join(blank) + " |")
    lines.append(f"| time {t['size']}² | surfmaps | {t['surfmaps_seconds']:.1f} s "
                 f"({t['surfmaps_seconds'] / t['renormalize_seconds']:.1f}x, load "
                 f"{t['surfmaps_load']:.1f}) | " + " | ".join(blank) + " |")
    lines.append(f"| time {t['guard_size']}² | fit in process, no guard / guard | "
                 f"{t['fit_guard_False_seconds']:.1f} / {t['fit_guard_True_seconds']:.1f} s "
                 f"({t['fit_guard_True_seconds'] / t['fit_guard_False_seconds']:.2f}x) | "
                 + " | ".join(blank) + " |")
    lines.append(f"| size {t['size']}² | normal KTX2 / PNG 8-bit / PNG 16-bit | "
                 f"{t['surfmaps_ktx2_bytes'] / 1e6:.2f} / {t['png8_bytes'] / 1e6:.2f} / "
                 f"{t['png16_bytes'] / 1e6:.2f} MB | " + " | ".join(blank) + " |")
    lines.append(f"| size {t['size']}² | roughness KTX2 (surfmaps / renormalize) | "
                 f"{t['surfmaps_roughness_ktx2_bytes'] / 1e6:.2f} / "
                 f"{t['renormalize_roughness_ktx2_bytes'] / 1e6:.2f} MB | "
                 + " | ".join(blank) + " |")
    for name, u in uastc.items():
        lines.append(f"| uastc {name} | level-0 angle p50 / p95 / max (8-bit codes alone) | "
                     f"{u['uastc']['p50']:.2f} / {u['uastc']['p95']:.2f} / {u['uastc']['max']:.1f}° "
                     f"({u['codes8']['p50']:.2f} / {u['codes8']['p95']:.2f} / "
                     f"{u['codes8']['max']:.2f}°) | " + " | ".join(blank) + " |")
    print("\n".join(lines))
    if args.json:
        with open(args.json, "w") as handle:
            json.dump({"maps": results, "held_out_maps": held_maps, "timing": timing, "uastc": uastc,
                       "roughness": args.roughness,
                       "size": args.size}, handle, indent=1)
    if args.svg:
        _svg(results, args.svg)


if __name__ == "__main__":
    main()
