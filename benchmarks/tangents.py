"""Benchmark: surfmaps.mesh.tangents.compute (both modes) against MikkTSpace (npm ``mikktspace``, WebAssembly).

Mesh: ``primitives.uv_sphere(501, 1000)``, exactly 1 000 000 triangles with a u seam and one
vertex per segment at each pole; the degenerate variant adds 4000 triangles with a repeated
vertex (a, a, b), MikkTSpace's worst case: it copies a tangent to each of their corners by a
linear search over all corners, O(degenerate × triangles). Every number comes from this run on
this machine, so the ratios are what to read when the machine is shared.

    python3 benchmarks/tangents.py                 # the full table (MikkTSpace degenerate ~1-2 min)
    python3 benchmarks/tangents.py --quick         # 200k triangles, for a smoke run
    python3 benchmarks/tangents.py --no-mikktspace

MikkTSpace runs when ``node`` is on PATH and ``tests/peers/mikktspace/node_modules`` exists
(``cd tests/peers/mikktspace && npm ci``). Input is written unindexed (per corner) to a temporary
folder, timed inside node (``process.hrtime``) so file transfer is not counted, and compared per
corner with ours.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from surfmaps.mesh import primitives, tangents  # noqa: E402
from surfmaps.mesh.meshes import Mesh  # noqa: E402

PEER = REPO / "tests" / "peers" / "mikktspace"
DEGENERATE = 4000


def with_degenerate(mesh: Mesh, count: int, seed: int = 7) -> Mesh:
    rng = np.random.default_rng(seed)
    a = rng.integers(0, mesh.vertex_count, count)
    b = rng.integers(0, mesh.vertex_count, count)
    extra = np.stack([a, a, b], -1).astype(np.int32)
    # Spread them through the mesh, as a real asset has them, keeping the order of the others.
    where = np.sort(rng.integers(0, mesh.triangle_count + 1, count))
    faces = np.insert(mesh.faces, where, extra, axis=0)
    return Mesh(mesh.positions, mesh.normals, mesh.uvs, faces, name=mesh.name + "+degenerate")


def time_pair(clean: Mesh, dirty: Mesh, options: tangents.TangentOptions, repeats: int):
    """Best-of-N seconds of clean and dirty runs, interleaved so both see the same machine load,
    and the ratio of the two (best-of-N is the least noisy estimate on a shared machine)."""
    tangents.compute(clean, options)  # warm-up: page faults of the first large allocations
    tangents.compute(dirty, options)
    clean_s, dirty_s = [], []
    for _ in range(repeats):
        start = time.perf_counter()
        clean_result = tangents.compute(clean, options)
        clean_s.append(time.perf_counter() - start)
        start = time.perf_counter()
        dirty_result = tangents.compute(dirty, options)
        dirty_s.append(time.perf_counter() - start)
    return min(clean_s), min(dirty_s), min(dirty_s) / min(clean_s), clean_result, dirty_result


def time_weld(mesh: Mesh, corner_tangents: np.ndarray, repeats: int) -> float:
    seconds = []
    for _ in range(repeats):
        start = time.perf_counter()
        tangents.weld(mesh, corner_tangents)
        seconds.append(time.perf_counter() - start)
    return min(seconds)


def mikktspace_available() -> str | None:
    if shutil.which("node") is None:
        return "node not on PATH"
    if not (PEER / "node_modules" / "mikktspace").is_dir():
        return "npm mikktspace not installed (cd tests/peers/mikktspace && npm ci)"
    return None


def time_mikktspace(mesh: Mesh, repeats: int, timeout: float):
    """(best-of-N seconds, per-corner tangents (F,3,4)) or (None, reason)."""
    corners = mesh.faces.ravel()
    with tempfile.TemporaryDirectory(prefix="surfmaps-mikk-") as folder:
        for name, array in (("positions", mesh.positions), ("normals", mesh.normals),
                            ("uvs", mesh.uvs)):
            np.ascontiguousarray(array[corners], dtype="<f4").tofile(os.path.join(folder, f"{name}.f32"))
        try:
            out = subprocess.run(["node", str(PEER / "bench.js"), folder, str(repeats)], cwd=PEER,
                                 capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None, f"> {timeout:.0f} s (stopped)"
        if out.returncode != 0:
            return None, "failed: " + (out.stderr.strip().splitlines() or ["?"])[-1]
        seconds = json.loads(out.stdout.splitlines()[-1])["seconds"]
        result = np.fromfile(os.path.join(folder, "tangents.f32"), "<f4").reshape(-1, 3, 4)
    return min(seconds), result


def agreement(ours: np.ndarray, theirs: np.ndarray) -> str:
    a, b = ours[..., :3].astype(np.float64), theirs[..., :3].astype(np.float64)
    angle = np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, -1)))
    same_w = np.mean(ours[..., 3] == theirs[..., 3]) * 100
    return f"p95 {np.percentile(angle, 95):.1e}°, max {angle.max():.1e}°, w {same_w:.2f} %"


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rings", type=int, default=501)
    parser.add_argument("--segments", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--quick", action="store_true", help="a 200k-triangle sphere")
    parser.add_argument("--no-mikktspace", action="store_true")
    parser.add_argument("--mikktspace-timeout", type=float, default=300.0)
    args = parser.parse_args(argv)
    if args.quick:
        args.rings, args.segments = 201, 500

    clean = primitives.uv_sphere(args.rings, args.segments)
    dirty = with_degenerate(clean, DEGENERATE)
    rows = []  # (implementation, mesh, triangles, seconds or text, note)

    default = tangents.TangentOptions()  # MikkTSpace corner for corner
    robust = tangents.TangentOptions("robust")
    t_clean, t_dirty, ratio, clean_result, dirty_result = time_pair(clean, dirty, default, args.repeats)
    t_robust, t_robust_dirty, robust_ratio, _, _ = time_pair(clean, dirty, robust, args.repeats)
    t_weld = time_weld(clean, clean_result.corner_tangents, args.repeats)
    reported = dirty_result.report.degenerate_triangle_count
    rows += [
        ("surfmaps mikktspace (default)", "sphere", clean.triangle_count, t_clean, ""),
        ("surfmaps mikktspace (default)", f"+{DEGENERATE} degenerate", dirty.triangle_count, t_dirty,
         f"{ratio:.2f}× clean; {reported} reported"),
        ("surfmaps robust", "sphere", clean.triangle_count, t_robust, ""),
        ("surfmaps robust", f"+{DEGENERATE} degenerate", dirty.triangle_count, t_robust_dirty,
         f"{robust_ratio:.2f}× clean"),
        ("surfmaps weld (per-vertex)", "sphere", clean.triangle_count, t_weld,
         "extra, after compute"),
    ]

    missing = "skipped (--no-mikktspace)" if args.no_mikktspace else mikktspace_available()
    if missing:
        rows.append(("npm mikktspace (WASM)", "sphere", clean.triangle_count, None, missing))
    else:
        t_mikk, mikk = time_mikktspace(clean, min(args.repeats, 3), args.mikktspace_timeout)
        note = agreement(clean_result.corner_tangents, mikk) if t_mikk else mikk
        rows.append(("npm mikktspace (WASM)", "sphere", clean.triangle_count, t_mikk, note))
        t_mikk_dirty, mikk_dirty = time_mikktspace(dirty, 1, args.mikktspace_timeout)
        note = (f"{t_mikk_dirty / t_mikk:.1f}× clean; "
                + agreement(dirty_result.corner_tangents, mikk_dirty) if t_mikk_dirty and t_mikk
                else (mikk_dirty if isinstance(mikk_dirty, str) else ""))
        rows.append(("npm mikktspace (WASM)", f"+{DEGENERATE} degenerate", dirty.triangle_count,
                     t_mikk_dirty, note))

    print(f"tangent generation, {os.cpu_count()} CPU cores, best of {args.repeats} runs "
          f"(clean/degenerate interleaved; MikkTSpace: best of up to 3, degenerate: 1 run), "
          f"numpy {np.__version__}, load average {os.getloadavg()[0]:.1f}")
    header = ("implementation", "mesh", "triangles", "seconds", "M triangles/s", "vs surfmaps", "note")
    lines = [header]
    for name, mesh_name, count, seconds, note in rows:
        if seconds is None:
            lines.append((name, mesh_name, f"{count:,}", "—", "—", "—", note))
        else:
            lines.append((name, mesh_name, f"{count:,}", f"{seconds:.3f}",
                          f"{count / seconds / 1e6:.2f}", f"{seconds / t_clean:.2f}×", note))
    widths = [max(len(str(line[k])) for line in lines) for k in range(len(header))]
    for k, line in enumerate(lines):
        print("| " + " | ".join(str(cell).ljust(width) for cell, width in zip(line, widths)) + " |")
        if k == 0:
            print("|" + "|".join("-" * (width + 2) for width in widths) + "|")


if __name__ == "__main__":
    main()
