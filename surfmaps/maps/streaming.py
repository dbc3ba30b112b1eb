"""Height file to PNG normal / packed maps with decode, normals and encode overlapped.

``convert.height_to_maps`` runs its stages one after the other: decode the whole file, compute
every band, encode every band. On a large map the decode is the longest stage and runs on one
core (a PNG's deflate stream and its row filters are sequential), so the other core waits. Here
the decoder runs on its own thread (OpenImageIO releases the GIL) and fills the height map row
band by row band, while worker threads compute and encode each band of the outputs as soon as
the rows its filter reads have arrived (ARCHITECTURE.md, "File to file in row bands").

The result is the same pixels as the staged path, code for code: the same conversion of each
decoded row, the same band formula (``packing.packed_band``), the same encoder per band. Only
the PNG bytes differ: each band is deflated on its own and, since the band above may not be
finished yet, its first row takes filter None or Sub; the first ``filter_radius`` rows are a
stored band of their own, so that the file can be written while they wait (``png.PngBands``).

Used for what it can do exactly and no more: integer files of one or two channels (an RGB
height map's gray-or-luminance rule looks at the whole image first), PNG outputs only, the
float32 normal formula, no supplied normal map and no error report. ``applies`` says whether a
conversion qualifies. Edges "auto" look at the whole map: the bands go ahead on a guess and are
redone in the rare case the whole map disagrees (``height_to_pngs``).
"""

from __future__ import annotations

import contextlib
import os
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from surfmaps.errors import ImageWriteError
from surfmaps.files import images, limits, png
from surfmaps.maps import normals, packing, seams

#: Maps smaller than this (width x height) take the staged path: their stages take a fraction
#: of a second (2048²: 0.27 s), and a batch already keeps every core busy with one file per
#: process.
MIN_PIXELS = 1 << 22
#: Rows per decoder call: small enough that a band's rows arrive soon after they are decoded.
READ_ROWS = 64
#: At least this many bands (when the map has the rows): the pipeline fills and drains in one
#: band's time, so a few large bands would leave a core idle at each end.
MIN_BANDS = 32
#: Threads that compute and encode bands beside the decoder's thread.
WORKERS = 2
#: The workers' scheduling niceness above the decoder's (Linux threads have their own): the
#: decoder is the critical path, the workers have less to do and can wait for a core.
WORKER_NICENESS = 5


def _lower_priority() -> None:
    """Make the calling thread WORKER_NICENESS nicer (nothing where threads have no niceness)."""
    with contextlib.suppress(AttributeError, OSError):
        thread = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, thread,
                       os.getpriority(os.PRIO_PROCESS, thread) + WORKER_NICENESS)


def applies(header: images.ImageHeader, options: normals.NormalOptions, outputs: list[str],
            bits, *, min_pixels: int = MIN_PIXELS) -> bool:
    """Whether ``height_to_pngs`` can convert this file exactly (see the module docstring).

    header: the height file's (``images.read_header``); outputs: the paths to write; bits: the
    outputs' sample bits (8 or 16 for PNG).
    """
    if header.pixels < min_pixels or header.channels > 2:
        return False
    if header.sample_type not in ("uint8", "uint16") or bits not in (8, 16):
        return False
    if not outputs:
        return False
    if any(Path(path).suffix.lower() != ".png" for path in outputs):
        return False
    # Integer files hold heights in [0, 1]; when the float32 formula is safe for those bounds it
    # is what the staged path chooses for the true range too (normals.needs_float64).
    return not normals.needs_float64(0.0, 1.0, options.scale, header.height, header.width)


class _Rows:
    """How many rows of the height map are decoded, and the decoder's error if it failed."""

    def __init__(self):
        self.done = 0
        self.error: BaseException | None = None
        self.finished = False
        self._changed = threading.Condition()

    def advance(self, done: int) -> None:
        with self._changed:
            self.done = done
            self._changed.notify_all()

    def fail(self, error: BaseException) -> None:
        with self._changed:
            self.error = error
            self._changed.notify_all()

    def finish(self) -> None:
        with self._changed:
            self.finished = True
            self._changed.notify_all()

    def wait_for(self, rows: int) -> bool:
        """Block until ``rows`` rows are decoded (True) or the decoder stopped short (False)."""
        with self._changed:
            self._changed.wait_for(lambda: self.done >= rows or self.error is not None
                                   or self.finished)
            return self.done >= rows and self.error is None


@dataclass
class Streamed:
    """What ``height_to_pngs`` wrote: the paths, the options with edges resolved, the seam
    ratios behind an "auto" choice (None otherwise) and the seconds (see height_to_pngs)."""

    written: list[str]
    options: normals.NormalOptions
    seam_ratios: tuple[float, float] | None
    seconds: dict


def height_to_pngs(path: str, *, normal_path: str | None, packed_path: str | None,
                   options: normals.NormalOptions, bits: int, invert: bool = False,
                   png_compression: int = images.PNG_DEFAULT_LEVEL,
                   max_pixels: int | None = limits.DEFAULT_MAX_PIXELS) -> Streamed:
    """Convert a height file to an RGB normal PNG and/or an RGBA packed PNG, stages overlapped.

    The same codes as ``packing.height_to_packed(images.read_height(path)[0], options, bits)``
    (height = 1 - value when invert). Both outputs are written all or none, atomically; nothing
    is written when the file turns out corrupt or truncated (ImageReadError, raised when the
    decoder reaches the damage). Edges "auto" are decided by the seam test of the whole map
    (``seams.SeamSums``, fed as the rows arrive, the same numbers as ``seams.seam_ratio``);
    until the last row is in, the bands are computed with a guess from the rows so far (the
    horizontal seam), and all of them again when the guess was wrong. seconds: "decode" the
    decoder's wall time, "compute" and "encode" the bands' work summed over threads (they
    overlap the decode; each band goes to its file as soon as the bands before it are there),
    "write" ending and renaming the files after the last band, "redone" 1.0 when the edge guess
    was wrong.
    """
    seconds = {"compute": 0.0, "encode": 0.0, "redone": 0.0}
    with images.ImageRows(path, max_pixels=max_pixels) as source:
        rows, cols = source.header.height, source.header.width
        height = np.empty((rows, cols), np.float32)
        dtype = np.uint8 if bits == 8 else np.uint16
        targets = [(target, channels) for target, channels in ((normal_path, 3), (packed_path, 4))
                   if target is not None]
        band_rows = min(png.rows_per_band(cols, max(c for _, c in targets), dtype),
                        max(1, -(-rows // MIN_BANDS)))
        radius = normals.filter_radius(options.filter)
        # Band 0 is the first `radius` rows alone, stored: with wrap edges they read the map's
        # last rows, and a hole of known size for them lets every later band go to the file
        # as soon as it is encoded.
        writers = {target: png.PngBands(rows, cols, channels, dtype, level=png_compression,
                                         band_rows=band_rows, lead_rows=radius)
                   for target, channels in targets}
        ranges = next(iter(writers.values())).band_ranges
        decoded = _Rows()
        edges = _Edges(options.edges, rows if options.edges != "auto"
                       else min(rows, 2 * band_rows + radius))

        def needed(band, mode):  # rows that must be decoded before the band's filter can run
            start, stop = ranges[band]
            if mode == "wrap" and start < radius:
                return rows  # it reads the map's last rows
            return min(rows, stop + radius)

        def decode():
            started = time.perf_counter()
            try:
                for start in range(0, rows, READ_ROWS):
                    stop = min(rows, start + READ_ROWS)
                    band = height[start:stop]
                    source.read(start, stop, 1, out=band[:, :, None])
                    if invert:
                        np.subtract(np.float32(1.0), band, out=band)
                    decoded.advance(stop)
            except BaseException as error:  # handed to the caller's thread below
                decoded.fail(error)
            finally:
                seconds["decode"] = time.perf_counter() - started
                decoded.finish()

        def measure_seams():  # beside the decoder, in whole chunks (seams.SeamSums.add_chunks)
            for start in range(0, rows, seams.CHUNK_ROWS):
                stop = min(rows, start + seams.CHUNK_ROWS)
                if not decoded.wait_for(stop):
                    break
                edges.sums.add(height[start:stop])
                edges.offer(stop)
            edges.offer(rows)  # done, or the decoder failed: nobody waits for a guess forever

        lock = threading.Lock()

        def work(band, mode):
            if not decoded.wait_for(needed(band, mode)):
                return
            start, stop = ranges[band]
            began = time.perf_counter()
            out = np.empty((stop - start, cols, 4 if packed_path else 3), dtype)
            packing.packed_band(height, start, stop, replace(options, edges=mode), bits, out)
            computed = time.perf_counter()
            for target, channels in targets:
                samples = out if channels == out.shape[2] else np.ascontiguousarray(out[:, :, :3])
                try:
                    writers[target].encode(band, samples)
                except OSError as error:  # the band went to the file, and the disk said no
                    raise ImageWriteError(f"cannot write: {error.strerror or error}",
                                          path=target) from None
            with lock:
                seconds["compute"] += computed - began
                seconds["encode"] += time.perf_counter() - computed

        def run_all(mode_of):
            # In the order their rows arrive; a wrapped first band comes last.
            order = sorted(range(len(ranges)), key=lambda band: needed(band, "wrap"))
            with ThreadPoolExecutor(max_workers=WORKERS, initializer=_lower_priority) as pool:
                for _ in pool.map(lambda band: work(band, mode_of()), order):
                    pass

        threads = [threading.Thread(target=decode, name="surfmaps-decode", daemon=True)]
        if edges.sums is not None:
            threads.append(threading.Thread(target=measure_seams, name="surfmaps-seams",
                                            daemon=True))
        ratios = None
        with images.png_band_files(writers.items()):
            for thread in threads:
                thread.start()
            try:
                run_all(edges.guess)
            finally:
                for thread in threads:
                    thread.join()
            if decoded.error is not None:
                raise decoded.error
            if edges.sums is not None:
                ratios = edges.sums.ratios()
                final = normals.edges_for_seams(*ratios)
                if final != edges.guess():
                    seconds["redone"] = 1.0
                    for writer in writers.values():
                        writer.reset()
                    run_all(lambda: final)
                edges.mode = final
            started = time.perf_counter()  # until the files are ended and renamed
        seconds["write"] = time.perf_counter() - started
    return Streamed(list(writers), replace(options, edges=edges.mode), ratios, seconds)


class _Edges:
    """The edge mode of the bands: given, or for "auto" a guess made once ``rows_for_guess``
    rows are decoded (wrap when the horizontal seam of those rows passes the seam test)."""

    def __init__(self, mode: str, rows_for_guess: int):
        self.mode = mode
        self.sums = seams.SeamSums() if mode == "auto" else None
        self._rows_for_guess = rows_for_guess
        self._made = threading.Event()
        if mode != "auto":
            self._made.set()

    def offer(self, measured_rows: int) -> None:
        """Called as the seam sums take rows: makes the guess once enough rows are in."""
        if self._made.is_set() or measured_rows < self._rows_for_guess:
            return
        horizontal, _ = self.sums.ratios()
        self.mode = normals.edges_for_seams(horizontal, 0.0)  # the vertical seam is not in yet
        self._made.set()

    def guess(self) -> str:
        self._made.wait()
        return self.mode
