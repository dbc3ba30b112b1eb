"""Make the sample height maps in this folder from procedural code (run: python make_samples.py).

Every map is 512 x 512, 16-bit PNG, linear heights in [0, 1] (1 = highest), and tiles
seamlessly: noise comes from filtering white noise in the Fourier domain (periodic by
construction) and cell patterns use wrapped distances. The random seed is fixed, so the files are
reproducible byte for byte.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

SIZE = 512
HERE = Path(__file__).resolve().parent


def periodic_noise(size: int, rng: np.random.Generator, low: float, high: float,
                   exponent: float = 1.0) -> np.ndarray:
    """Band-limited periodic noise in [0, 1]: white noise filtered to frequencies low..high
    (cycles per tile) with a 1/f^exponent amplitude falloff."""
    frequency = np.fft.fftfreq(size) * size
    radius = np.hypot(frequency[:, None], frequency[None, :])
    band = (radius >= low) & (radius <= high)
    amplitude = np.zeros_like(radius)
    amplitude[band] = radius[band] ** -exponent
    spectrum = np.fft.fft2(rng.standard_normal((size, size))) * amplitude
    noise = np.real(np.fft.ifft2(spectrum))
    return (noise - noise.min()) / (np.ptp(noise) + 1e-12)


def smoothstep(edge0: float, edge1: float, x: np.ndarray) -> np.ndarray:
    t = np.clip((x - edge0) / (edge1 - edge0), 0.0, 1.0)
    return t * t * (3 - 2 * t)


def bricks(rng: np.random.Generator) -> np.ndarray:
    """Running-bond bricks (8 courses x 4 bricks a tile) with bevelled edges and mortar grooves,
    the thesis' example material."""
    rows, cols = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64)
    course_height = SIZE / 8
    brick_width = SIZE / 4
    course = np.floor(rows / course_height)
    x = (cols + (course % 2) * brick_width / 2) % SIZE
    in_x = x % brick_width
    in_y = rows % course_height
    mortar = 5.0
    edge = np.minimum.reduce([in_x, brick_width - in_x, in_y, course_height - in_y])
    profile = smoothstep(mortar / 2, mortar / 2 + 6, edge)
    brick_id = course * 4 + np.floor(x / brick_width)
    per_brick = np.random.default_rng(7).uniform(0.9, 1.0, 64)[brick_id.astype(int) % 64]
    grain = periodic_noise(SIZE, rng, 8, 64)
    height = 0.2 + profile * (per_brick * 0.72 + 0.08 * grain)
    return np.clip(height, 0, 1)


def cobblestones(rng: np.random.Generator) -> np.ndarray:
    """Rounded stones on wrapped Voronoi cells, sand in between."""
    count = 40
    centres = rng.uniform(0, SIZE, (count, 2))
    rows, cols = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64)
    nearest = np.full((SIZE, SIZE), np.inf)
    second = np.full((SIZE, SIZE), np.inf)
    for cy, cx in centres:  # 40 cells: a loop over cells, each step vectorised over pixels
        dy = np.abs(rows - cy)
        dx = np.abs(cols - cx)
        distance = np.hypot(np.minimum(dy, SIZE - dy), np.minimum(dx, SIZE - dx))
        second = np.where(distance < nearest, nearest, np.minimum(second, distance))
        nearest = np.minimum(nearest, distance)
    border = (second - nearest) / 2
    dome = np.sqrt(np.clip(border / 30.0, 0, 1))
    sand = periodic_noise(SIZE, rng, 32, 200) * 0.1
    return np.clip(0.15 + sand + dome * 0.8, 0, 1)


def wood_planks(rng: np.random.Generator) -> np.ndarray:
    """Horizontal planks (6 a tile) with grooves between them and wavy grain."""
    rows, cols = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64)
    plank_height = SIZE / 8
    in_plank = rows % plank_height
    groove = smoothstep(1.0, 5.0, np.minimum(in_plank, plank_height - in_plank))
    warp = periodic_noise(SIZE, rng, 1, 6) * 12.0
    plank = np.floor(rows / plank_height)
    grain = 0.5 + 0.5 * np.sin(2 * np.pi * (rows + warp) / 9.0 + plank * 1.7)
    fibres = periodic_noise(SIZE, rng, 40, 160)
    height = 0.3 + groove * (0.55 + 0.08 * grain + 0.07 * fibres)
    return np.clip(height, 0, 1)


def rock(rng: np.random.Generator) -> np.ndarray:
    """A rock / noise field: fractal (1/f) periodic noise."""
    return periodic_noise(SIZE, rng, 1, 128, exponent=1.2)


def bump_chart(rng: np.random.Generator) -> np.ndarray:
    """A test chart of hemispherical bumps (4 x 4 a tile) on a flat ground at 0."""
    rows, cols = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64)
    cell = SIZE / 4
    dy = rows % cell - cell / 2 + 0.5
    dx = cols % cell - cell / 2 + 0.5
    radius = cell * 0.4
    return np.sqrt(np.clip(1 - (dx * dx + dy * dy) / radius**2, 0, 1))


SAMPLES = {
    "bricks_height.png": bricks,
    "cobblestones_height.png": cobblestones,
    "wood_planks_height.png": wood_planks,
    "rock_height.png": rock,
    "bump_chart_height.png": bump_chart,
}


def main(folder: Path = HERE) -> None:
    sys.path.insert(0, str(HERE.parent))
    from surfmaps.files import images

    for index, (name, make) in enumerate(SAMPLES.items()):
        height = make(np.random.default_rng(1000 + index)).astype(np.float32)
        images.write_image(folder / name, height, bits=16, png_compression=9)
        print(f"wrote {folder / name}")


if __name__ == "__main__":
    main()
