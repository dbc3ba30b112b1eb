"""The study's height fields: (H, W) float32 in [0, 1], row 0 = top, all tiling (periodic).

Each is chosen to stress one weakness of the linear-search methods:

- ``smooth``: band-limited noise (Fourier-filtered white noise, radial frequencies ≤ N/32
  cycles per map), the easy case.
- ``walls``: flat ground (0) with 1-texel walls (1) every 16 texels in both directions and
  1-texel spikes at the cell centres: features a step longer than a texel jumps over.
- ``steps``: terraces of constant height with sharp 1-texel edges (a Voronoi-free checker of
  plateaus at 4 levels).
- ``white``: independent uniform heights per texel (the worst case for any sampling).
- ``grooves``: a plateau at 1 cut by 2-texel-wide grooves to 0 every 16 texels.
- ``const0``, ``const_half``, ``const1``: constant maps (the exact hit is closed-form).
- ``ramp16``: a sawtooth ramp in u quantised to 16 bits (closed-form hits away from the seam).
- ``smooth8``: ``smooth`` quantised to 8 bits (the 8-bit error floor, docs/conventions.md).
- ``sample:<name>``: a map from sample_textures/ (surfmaps.files.images.read_height), resampled to N.

Texel-frequency fields of issue 14 (``EXACTNESS_FIELDS``, not in the default grid: they are
where maxmip's walk is slowest, measured by benchmarks/maxmip_fields.py):

- ``checker``: a 0/1 checkerboard at texel frequency (every cell corner a peak or a pit).
- ``spikes``: 0 ground with N single-texel spikes of height 1 at random texels.
- ``fbm``: periodic fractional Brownian noise (amplitude ∝ f^−1.5), normalised.
- ``terrace8``: a ramp along u over [0, ¼] quantised to 8 bits: 64 plateaus, 4 texels wide
  at 256² (a ray along v grazes one plateau for its whole run).

Fixed seeds: the same name and size give the same field byte for byte.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from surfmaps.files import images

#: The synthetic fields, in report order.
SYNTHETIC_FIELDS = ("smooth", "walls", "steps", "white", "grooves", "const0", "const_half",
                    "const1", "ramp16", "smooth8")
#: Issue 14's texel-frequency fields (module doc); ``make`` builds them at any (rows, cols).
EXACTNESS_FIELDS = ("checker", "spikes", "fbm", "terrace8")
#: Where the sample materials live (the repository's sample_textures/).
SAMPLE_DIR = Path(__file__).resolve().parents[2] / "sample_textures"


def smooth(size: int, *, seed: int = 7, cutoff: float | None = None) -> np.ndarray:
    """Band-limited periodic noise normalised to [0, 1]: white noise with every Fourier
    component above ``cutoff`` cycles per map (default size/32, at least 2) removed."""
    rng = np.random.default_rng(seed)
    cutoff = max(2.0, size / 32) if cutoff is None else float(cutoff)
    noise = rng.standard_normal((size, size))
    f = np.fft.fftfreq(size) * size
    radius = np.hypot(f[:, None], f[None, :])
    field = np.fft.ifft2(np.fft.fft2(noise) * (radius <= cutoff)).real
    return _normalise(field)


def walls(size: int, *, period: int = 16) -> np.ndarray:
    """0 ground, 1-texel walls of height 1 on rows and columns ≡ 0 (mod period), and a
    1-texel spike of height 1 at the centre of each cell."""
    h = np.zeros((size, size), dtype=np.float32)
    h[::period, :] = 1.0
    h[:, ::period] = 1.0
    half = period // 2
    h[half::period, half::period] = 1.0
    return h


def steps(size: int, *, period: int = 16) -> np.ndarray:
    """Terraces: plateaus of period × period texels at heights {0, ⅓, ⅔, 1} in a 2×2
    pattern, sharp 1-texel edges between them."""
    r = (np.arange(size) // period) % 2
    levels = np.array([[0.0, 2.0 / 3.0], [1.0 / 3.0, 1.0]], dtype=np.float32)
    return levels[r[:, None], r[None, :]]


def white(size: int, *, seed: int = 11) -> np.ndarray:
    """Independent uniform heights in [0, 1] per texel."""
    return np.random.default_rng(seed).random((size, size)).astype(np.float32)


def grooves(size: int, *, period: int = 16, width: int = 2) -> np.ndarray:
    """A plateau at 1 with ``width``-texel grooves of depth 1 (to 0) along rows and columns
    every ``period`` texels."""
    h = np.ones((size, size), dtype=np.float32)
    for k in range(width):
        h[k::period, :] = 0.0
        h[:, k::period] = 0.0
    return h


def constant(size: int, value: float) -> np.ndarray:
    """Every texel ``value``."""
    return np.full((size, size), value, dtype=np.float32)


def ramp16(size: int) -> np.ndarray:
    """h = column/(size − 1) along u (a sawtooth with its cliff at the wrap), quantised to
    16 bits: round(h·65535)/65535."""
    h = np.arange(size, dtype=np.float64) / (size - 1)
    h = np.round(h * 65535.0) / 65535.0
    return np.tile(h.astype(np.float32), (size, 1))


def checker(rows: int, cols: int | None = None) -> np.ndarray:
    """0/1 checkerboard at texel frequency: h = (row + column) mod 2."""
    cols = rows if cols is None else cols
    return ((np.arange(rows)[:, None] + np.arange(cols)[None, :]) % 2).astype(np.float32)


def spikes(rows: int, cols: int | None = None, *, seed: int = 3) -> np.ndarray:
    """0 ground with ``rows`` single-texel spikes of height 1 at random texels."""
    cols = rows if cols is None else cols
    rng = np.random.default_rng(seed)
    h = np.zeros((rows, cols), dtype=np.float32)
    h[rng.integers(0, rows, rows), rng.integers(0, cols, rows)] = 1.0
    return h


def fbm(rows: int, cols: int | None = None, *, seed: int = 5, beta: float = 1.5) -> np.ndarray:
    """Periodic fractional Brownian noise: random Fourier phases, amplitude ∝ f^−beta
    (beta 1.5: a fractal surface), normalised to [0, 1]."""
    cols = rows if cols is None else cols
    rng = np.random.default_rng(seed)
    fy = np.fft.fftfreq(rows)[:, None] * rows
    fx = np.fft.fftfreq(cols)[None, :] * cols
    radius = np.hypot(fx, fy)
    radius[0, 0] = 1.0
    spectrum = (rng.standard_normal((rows, cols))
                + 1j * rng.standard_normal((rows, cols))) / radius ** beta
    spectrum[0, 0] = 0.0
    return _normalise(np.fft.ifft2(spectrum).real)


def terrace8(rows: int, cols: int | None = None, *, top: float = 0.25) -> np.ndarray:
    """A ramp along u from 0 to ``top`` quantised to 8 bits (plateaus constant along v)."""
    cols = rows if cols is None else cols
    ramp = np.arange(cols, dtype=np.float64) / max(cols - 1, 1) * top
    return np.tile(quantised(ramp, 8), (rows, 1))


def quantised(field: np.ndarray, bits: int) -> np.ndarray:
    """round(h·(2^bits − 1))/(2^bits − 1): the map a ``bits``-bit height file holds."""
    top = float(2 ** bits - 1)
    return (np.round(np.asarray(field, dtype=np.float64) * top) / top).astype(np.float32)


def sample_names() -> list[str]:
    """Names ("sample:bricks", ...) of the sample materials found in sample_textures/."""
    if not SAMPLE_DIR.is_dir():
        return []
    return [f"sample:{p.name[:-len('_height.png')]}"
            for p in sorted(SAMPLE_DIR.glob("*_height.png"))]


def load_sample(name: str, size: int) -> np.ndarray:
    """A sample material's height (sample_textures/<name>_height.png) resampled to size² with
    area averaging (cv2.INTER_AREA; cubic when enlarging), clipped to [0, 1]."""
    import cv2  # third-party, heavy: only when a sample map is resampled

    height, _image = images.read_height(SAMPLE_DIR / f"{name}_height.png")
    if height.shape != (size, size):
        enlarge = size > max(height.shape)
        height = cv2.resize(height, (size, size),
                            interpolation=cv2.INTER_CUBIC if enlarge else cv2.INTER_AREA)
    return np.clip(height, 0.0, 1.0).astype(np.float32)


def make(name: str, size: int) -> np.ndarray:
    """The named field (module doc) at size² texels, (size, size) float32 in [0, 1] (the
    EXACTNESS_FIELDS builders also take (rows, cols) directly)."""
    if name.startswith("sample:"):
        return load_sample(name.split(":", 1)[1], size)
    builders = {
        "smooth": lambda: smooth(size),
        "walls": lambda: walls(size),
        "steps": lambda: steps(size),
        "white": lambda: white(size),
        "grooves": lambda: grooves(size),
        "const0": lambda: constant(size, 0.0),
        "const_half": lambda: constant(size, 0.5),
        "const1": lambda: constant(size, 1.0),
        "ramp16": lambda: ramp16(size),
        "smooth8": lambda: quantised(smooth(size), 8),
        "checker": lambda: checker(size),
        "spikes": lambda: spikes(size),
        "fbm": lambda: fbm(size),
        "terrace8": lambda: terrace8(size),
    }
    if name not in builders:
        raise ValueError(f"unknown field {name!r}; known: {', '.join(SYNTHETIC_FIELDS)}, "
                         f"sample:<name>")
    return builders[name]().astype(np.float32)


def _normalise(field: np.ndarray) -> np.ndarray:
    low, high = float(field.min()), float(field.max())
    return ((field - low) / (high - low if high > low else 1.0)).astype(np.float32)
