"""Benchmark: height map -> packed RGBA normal map, in memory and file to file.

Prints one table. For each size (default 2048² and 8192²):
  * floor: one numpy pass reading the float32 height and writing the RGBA8 output (the memory-
    bandwidth floor); every in-memory row's ratio is its time over this floor, same run;
  * in-memory height -> packed RGBA8, per filter (MP/s), with each filter's mean angular error
    on an analytic field (h = 0.5 + 0.4 sin(2πx/8) sin(2πy/8), scale 0.02 at 256²: an 8-texel
    period, the finest detail where the filters differ) against its exact normals;
  * file to file (16-bit PNG height in -> 8-bit RGBA PNG out) as `surfmaps pack` runs it (its
    default edges "auto", the default PNG level): overlapped (decode beside compute and encode,
    surfmaps/maps/streaming.py) against the staged path (one stage after the other) in the same run,
    each stage's seconds, the output's size, and the decode and the encode alone (images.read_height
    of the source; images.write_image of the packed array to a new file);
  * baselines in the same run: the same RGBA arrays written with OpenImageIO's default PNG
    settings (libpng: adaptive filters, zlib level 6) and with the writer surfmaps had before
    ISA-L (band-parallel zlib level 1, no row filters), their sizes, whether OpenImageIO, OpenCV
    (its own libpng) and Pillow (zlib + its own unfiltering) all decode our output bit-exactly,
    the same input decoded by OpenCV and Pillow next to OpenImageIO, and NVIDIA Texture Tools'
    `nvcompress -tonormal` (clamp and -repeat) on the same input when it is installed (Debian
    libnvtt-bin).
Usage: python benchmarks/normals.py [--sizes 2048,8192] [--repeats 3] [--no-baselines]
       [--no-nvcompress]
Scratch files go to a temporary folder (or --workdir), never into the repository.
"""

from __future__ import annotations

import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib
from concurrent.futures import ThreadPoolExecutor

import cv2
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from surfmaps.files import images
from surfmaps.maps import convert, normals, packing  # noqa: E402


def realistic_height(size: int, seed: int = 0) -> np.ndarray:
    """A non-repeating rock-like field: 1/f noise at 1024², resized, plus fine detail."""
    rng = np.random.default_rng(seed)
    base = 1024
    frequency = np.fft.fftfreq(base) * base
    radius = np.hypot(frequency[:, None], frequency[None, :])
    amplitude = np.where(radius > 0, (radius + 1e-9) ** -1.2, 0.0)
    field = np.real(np.fft.ifft2(np.fft.fft2(rng.standard_normal((base, base))) * amplitude))
    field = cv2.resize(field.astype(np.float32), (size, size), interpolation=cv2.INTER_CUBIC)
    field += 0.02 * rng.standard_normal((size, size)).astype(np.float32) * np.float32(np.ptp(field))
    field -= field.min()
    field /= field.max()
    return field


def filter_error_deg(filter_name: str, size: int = 256, period: float = 8.0,
                     scale: float = 0.02) -> float:
    """Mean angle (degrees) between a filter's normals and the exact ones on a periodic sine."""
    row, col = np.mgrid[0:size, 0:size].astype(np.float64)
    w = 2 * np.pi / period
    height = 0.5 + 0.4 * np.sin(w * col) * np.sin(w * row)
    exact = np.stack([-scale * size * 0.4 * w * np.cos(w * col) * np.sin(w * row),
                      scale * size * 0.4 * w * np.sin(w * col) * np.cos(w * row),
                      np.ones_like(height)], -1)
    exact /= np.linalg.norm(exact, axis=-1, keepdims=True)
    result = normals.from_height(height.astype(np.float32),
                                 normals.NormalOptions(scale=scale, filter=filter_name))
    return float(packing.angle_between_deg(result, exact).mean())


def best_of(repeats: int, function):
    times = []
    result = None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), result


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="2048,8192")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--no-baselines", action="store_true")
    parser.add_argument("--no-nvcompress", action="store_true",
                        help="skip nvcompress (minutes at 8192²), keep the other baselines")
    parser.add_argument("--workdir", default=None, help="scratch folder (default: a temp folder)")
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    workdir = args.workdir or tempfile.mkdtemp(prefix="surfmaps-bench-")
    os.makedirs(workdir, exist_ok=True)
    rows = []  # (size, case, seconds, note)

    for size in sizes:
        height = realistic_height(size)
        output = np.empty((size, size, 4), np.uint8)
        floor, _ = best_of(args.repeats, lambda: np.copyto(output, height[:, :, None],
                                                           casting="unsafe"))
        rows.append((size, "floor: one numpy pass f32 -> RGBA8", floor, "ratio base"))
        for filter_name in normals.FILTERS:
            options = normals.NormalOptions(filter=filter_name)
            seconds, _ = best_of(args.repeats,
                                 lambda: packing.height_to_packed(height, options, bits=8))
            rows.append((size, f"in memory, {filter_name}", seconds,
                         f"{seconds / floor:.1f}x floor; mean error "
                         f"{filter_error_deg(filter_name):.2f}° on 8-texel sine"))

        source = os.path.join(workdir, f"height_{size}.png")
        images.write_image(source, height, bits=16, png_compression=6)
        target = os.path.join(workdir, f"packed_{size}.png")
        # As `surfmaps pack HEIGHT -o OUT` runs it: the command's default edges ("auto"), the
        # default PNG level; overlapped (surfmaps/maps/streaming.py) and, as the baseline in the same
        # run, staged (decode all, compute all, encode all), interleaved.
        file_options = normals.NormalOptions(edges=normals.FILE_EDGES_DEFAULT)
        runs = {True: [], False: []}
        for _ in range(args.repeats):
            for stream in (False, True):  # the streamed file is the one checked below
                if os.path.exists(target):
                    os.remove(target)  # each run writes a new file, as a first conversion does
                start = time.perf_counter()
                result = convert.height_to_maps(source, packed_path=target, bits=8,
                                                options=file_options, stream=stream)
                runs[stream].append((time.perf_counter() - start, result.seconds))
        total, stages = min(runs[True], key=lambda run: run[0])
        staged_total, staged_stages = min(runs[False], key=lambda run: run[0])
        ours = os.path.getsize(target)
        for stage in ("decode", "compute", "encode"):
            rows.append((size, f"file to file, staged: {stage}", staged_stages[stage],
                         f"{100 * staged_stages[stage] / staged_total:.0f}% of the staged total"))
        rows.append((size, "file to file, staged (baseline)", staged_total,
                     f"edges {file_options.edges}; decode, compute, encode one after the other"))
        rows.append((size, "file to file, overlapped: decode (wall)", stages["decode"],
                     "the decoder's thread; compute and encode run beside it"))
        for stage in ("compute", "encode"):
            rows.append((size, f"file to file, overlapped: {stage} (work)", stages[stage],
                         "summed over the worker threads"))
        rows.append((size, "file to file, overlapped: write after last band", stages["write"],
                     f"edges guessed {'wrongly, bands redone' if stages['redone'] else 'right'}"))
        rows.append((size, "file to file: total (surfmaps pack)", total,
                     f"{staged_total / total:.2f}x faster than staged; output {ours / 1e6:.1f} MB "
                     f"(PNG level {images.PNG_DEFAULT_LEVEL})"
                     + ("; goal ≤ 2.0 s at 8192²" if size == 8192 else "")))
        decoded_height, _ = images.read_height(source)
        packed = packing.height_to_packed(decoded_height, file_options, bits=8)
        seconds, _ = best_of(args.repeats, lambda: images.read_height(source))
        rows.append((size, "decode alone: images.read_height", seconds, "16-bit gray PNG to float32"))
        encode_target = os.path.join(workdir, f"encoded_{size}.png")

        def encode_alone():
            if os.path.exists(encode_target):
                os.remove(encode_target)
            images.write_image(encode_target, packed, bits=8)

        encode_seconds, _ = best_of(args.repeats, encode_alone)
        rows.append((size, "encode alone: images.write_image RGBA8", encode_seconds,
                     "the packed map to a new PNG file" + ("; goal ≤ 0.6 s at 8192²"
                                                           if size == 8192 else "")))
        os.remove(encode_target)
        stages = dict(staged_stages, encode=encode_seconds)

        if not args.no_baselines:
            # The pixels surfmaps pack wrote: from the 16-bit height as decoded from the file.
            readers = _decoders_agree(target, packed)
            rows.append((size, "check: decoders read our output", float("nan"), readers))
            oiio_png = os.path.join(workdir, "oiio.png")
            seconds, _ = best_of(1, lambda: _oiio_default_png(oiio_png, packed))
            rows.append((size, "baseline: OIIO default PNG encode", seconds,
                         f"{seconds / stages['encode']:.1f}x our encode; ours is "
                         f"{ours / os.path.getsize(oiio_png):.3f}x its size"))
            old_png = os.path.join(workdir, "old.png")
            seconds, _ = best_of(1, lambda: _unfiltered_zlib1_png(old_png, packed))
            rows.append((size, "baseline: previous writer (zlib 1, no filter)", seconds,
                         f"{seconds / stages['encode']:.1f}x our encode; ours is "
                         f"{ours / os.path.getsize(old_png):.3f}x its size"))
            for name, decode in (("OIIO", _decode_oiio), ("OpenCV", _decode_opencv),
                                 ("Pillow", _decode_pillow)):
                seconds, _ = best_of(args.repeats, lambda: decode(source))
                rows.append((size, f"decode 16-bit source: {name}", seconds,
                             "raw samples, no float conversion"))
            for path in (oiio_png, old_png):
                os.remove(path)
            nvcompress = shutil.which("nvcompress")
            if args.no_nvcompress:
                pass
            elif nvcompress:
                for flag in ([], ["-repeat"]):
                    seconds, ok = best_of(1, lambda: subprocess.run(
                        [nvcompress, "-tonormal", *flag, source, os.path.join(workdir, "nv.dds")],
                        capture_output=True).returncode == 0)
                    name = "clamp" if not flag else "repeat"
                    rows.append((size, f"baseline: nvcompress -tonormal ({name})", seconds,
                                 f"{seconds / total:.1f}x our total" if ok else "failed"))
            else:
                rows.append((size, "baseline: nvcompress -tonormal", float("nan"),
                             "not installed (Debian libnvtt-bin)"))
        for path in (source, target):
            os.remove(path)

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"height -> packed RGBA8 normal map ({os.cpu_count()} cores, load average "
          f"{load:.1f} at the end, best of {args.repeats}; baselines one run)")
    print(f"| {'size':>5} | {'case':<46} | {'seconds':>8} | {'MP/s':>7} | note |")
    print(f"|{'-' * 7}|{'-' * 48}|{'-' * 10}|{'-' * 9}|------|")
    for size, case, seconds, note in rows:
        rate = size * size / 1e6 / seconds if seconds == seconds and seconds > 0 else float("nan")
        print(f"| {size:>5} | {case:<46} | {seconds:>8.3f} | {rate:>7.1f} | {note} |")
    if not args.workdir:
        shutil.rmtree(workdir, ignore_errors=True)


def _decoders_agree(path: str, packed: np.ndarray) -> str:
    """Which of OpenImageIO, OpenCV and Pillow decode the PNG at path to exactly ``packed``."""
    results = []
    for name, decode in (("OIIO", _decode_oiio), ("OpenCV", _decode_opencv),
                         ("Pillow", _decode_pillow)):
        decoded = decode(path)
        if name == "OpenCV":
            decoded = decoded[..., [2, 1, 0, 3]]  # BGRA
        exact = decoded.shape == packed.shape and np.array_equal(decoded, packed)
        results.append(f"{name} {'bit-exact' if exact else 'DIFFERS'}")
    return ", ".join(results)


def _decode_oiio(path: str) -> np.ndarray:
    import OpenImageIO as oiio

    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)
    image = oiio.ImageInput.open(path, config)
    pixels = image.read_image(0, 0, 0, image.spec().nchannels, oiio.UNKNOWN)
    image.close()
    return np.asarray(pixels)


def _decode_opencv(path: str) -> np.ndarray:
    return cv2.imread(path, cv2.IMREAD_UNCHANGED)


def _decode_pillow(path: str) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as image:
        return np.asarray(image)


def _unfiltered_zlib1_png(path: str, packed: np.ndarray) -> None:
    """The PNG writer surfmaps had before ISA-L: filter None on every row, bands of ~8 MB
    deflated by zlib level 1 on all cores and joined by sync flushes (the same scheme as today's
    surfmaps/files/png.py, which supplies the Adler-32 combination)."""
    from surfmaps.files import png

    height, width, channels = packed.shape
    rows = np.zeros((height, 1 + width * channels), np.uint8)
    rows[:, 1:] = packed.reshape(height, -1)
    per_band = max(1, (8 << 20) // rows.shape[1])
    starts = list(range(0, height, per_band))

    def band(start):
        data = memoryview(np.ascontiguousarray(rows[start:start + per_band])).cast("B")
        deflate = zlib.compressobj(1, zlib.DEFLATED, -15)
        last = start == starts[-1]
        body = deflate.compress(data) + deflate.flush(zlib.Z_FINISH if last else zlib.Z_SYNC_FLUSH)
        return body, zlib.adler32(data), len(data)

    with ThreadPoolExecutor(os.cpu_count()) as pool:
        pieces = list(pool.map(band, starts))
    adler = 1
    for _, piece_adler, length in pieces:
        adler = png.adler32_combine(adler, piece_adler, length)

    def chunk(kind, payload):
        crc = zlib.crc32(payload, zlib.crc32(kind))
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", crc)

    with open(path, "wb") as handle:
        handle.write(b"\x89PNG\r\n\x1a\n")
        handle.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)))
        handle.write(chunk(b"IDAT", b"\x78\x01"))
        for body, _, _ in pieces:
            handle.write(chunk(b"IDAT", body))
        handle.write(chunk(b"IDAT", struct.pack(">I", adler)))
        handle.write(chunk(b"IEND", b""))


def _oiio_default_png(path: str, packed: np.ndarray) -> None:
    import OpenImageIO as oiio

    spec = oiio.ImageSpec(packed.shape[1], packed.shape[0], 4, oiio.UINT8)
    spec.attribute("oiio:UnassociatedAlpha", 1)
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(packed)
    out.close()


if __name__ == "__main__":
    main()
