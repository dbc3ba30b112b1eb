"""Batch throughput: files/s and MP/s at --jobs 1 and --jobs 2, where the time goes, overhead.

    python3 benchmarks/batch.py [--count 200] [--size 1024] [--jobs 1 2]

Generates ``count`` seeded 16-bit PNG height maps of ``size``² (smooth relief plus fine noise, so
PNG compression works as hard as on real scans) in a temporary folder, then runs the same plan
at each worker count into a fresh output folder (the first count is the baseline of the
speed-up), and finally a ``-u`` run over the finished batch (no work: the manifest check alone).
Prints one Markdown table. Columns:

- decode / compute / encode: share of the jobs' summed stage time (``ConvertResult.seconds``).
- overhead: everything that is not decode/compute/encode, per file and as a share of that work:
  planning, hashing the input for the manifest, process hand-off and pool start, journaling and
  manifest compaction. With several workers it is ``jobs × wall − work``, so it also holds idle
  workers at the end and the slowdown of cores shared with other processes.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import os
import tempfile
import time

import numpy as np

from surfmaps import batch
from surfmaps.files import images


def _write_height(args) -> None:
    path, seed, size = args
    rng = np.random.default_rng(seed)
    axis = np.arange(size, dtype=np.float32) / size
    fx, fy = rng.integers(1, 5, size=2)
    relief = (np.sin(2 * np.pi * fx * axis)[None, :] * np.cos(2 * np.pi * fy * axis)[:, None])
    height = 0.5 + 0.4 * relief + rng.normal(0.0, 0.01, (size, size)).astype(np.float32)
    images.write_image(path, np.clip(height, 0, 1).astype(np.float32), bits=16)


def make_library(folder: str, count: int, size: int) -> None:
    """count 16-bit PNG height maps of size² in folder (written on all cores)."""
    with cf.ProcessPoolExecutor() as pool:
        list(pool.map(_write_height, [(os.path.join(folder, f"map{i:04d}_height.png"), i, size)
                                      for i in range(count)]))


def measure(library: str, output: str, jobs: int, *, update: bool = False) -> dict:
    """Plan and run one batch; wall seconds, stage sums and counts."""
    start = time.perf_counter()
    plan = batch.plan(library, output)
    planning = time.perf_counter() - start
    summary = batch.run(plan, jobs=jobs, update=update)
    wall = time.perf_counter() - start
    if summary.failed:
        raise SystemExit(f"benchmark batch failed: {summary.failures[:3]}")
    return {"wall": wall, "planning": planning, "stages": summary.stage_seconds,
            "done": summary.done, "skipped": summary.up_to_date, "files": len(plan.jobs)}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=200)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--jobs", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="surfmaps-bench-") as scratch:
        library = os.path.join(scratch, "library")
        os.mkdir(library)
        make_library(library, args.count, args.size)
        megapixels = args.count * args.size * args.size / 1e6
        rows = []
        for jobs in args.jobs:
            result = measure(library, os.path.join(scratch, f"out-j{jobs}"), jobs)
            rows.append((f"--jobs {jobs}", jobs, result))
        last = args.jobs[-1]
        result = measure(library, os.path.join(scratch, f"out-j{last}"), last, update=True)
        rows.append((f"-u, done (--jobs {last})", last, result))

    print(f"surfmaps batch: {args.count} maps of {args.size}² (16-bit PNG height → 8-bit PNG "
          f"normal), {os.cpu_count()} cores (shared with other work: numbers are noisy)\n")
    print("| run | wall s | files/s | MP/s | speed-up | decode | compute | encode "
          "| overhead ms/file | overhead / work |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    baseline = rows[0][2]["wall"]
    for label, jobs, result in rows:
        stages = result["stages"]
        work = sum(stages.get(stage, 0.0) for stage in ("decode", "compute", "encode"))
        overhead = jobs * result["wall"] - work
        n = result["files"]
        if result["done"]:
            shares = [f"{100 * stages.get(s, 0.0) / work:.0f} %" for s in ("decode", "compute",
                                                                             "encode")]
            rate = f"{n / result['wall']:.2f}"
            mps = f"{megapixels / result['wall']:.1f}"
            speedup = f"{baseline / result['wall']:.2f}×"
            share = f"{100 * overhead / work:.1f} %"
        else:
            shares, rate, mps, speedup, share = ["–"] * 3, "–", "–", "–", "(no work)"
        print(f"| {label} | {result['wall']:.2f} | {rate} | {mps} | {speedup} | "
              f"{' | '.join(shares)} | {1000 * overhead / n:.1f} | {share} |")


if __name__ == "__main__":
    main()
