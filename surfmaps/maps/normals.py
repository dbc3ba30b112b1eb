"""Height map -> tangent-space normal map through image gradients.

The surface (docs/conventions.md, "Height, depth and scale") is ``z(u, v) = scale * h(u, v)`` over the
unit UV square, ``scale`` being the relief depth in UV units; the same number later drives
parallax. Its normal is ``normalize(-scale * dh/du, -scale * dh/dv, 1)`` with
``dh/du = W * dh/dcolumn`` and ``dh/dv = -H * dh/drow`` (v points up, rows go down).
Normals are returned in the OpenGL convention (+Y = green = toward the top row); DirectX negates
green on output and nothing else.

Each filter's kernel is normalised so a linear ramp gives its exact per-texel slope, so the
strength does not change with the filter: central differences (the default: the most accurate on
fine detail), Sobel 3x3, Scharr 3x3, Sobel 5x5 (wider kernels smooth the banding of 8-bit
sources). References: Sobel & Feldman 1968; Scharr 2000 (optimal 3x3 derivative kernels);
Jähne, Digital Image Processing, ch. 12 (normalised derivative filters).
"""

from __future__ import annotations

import dataclasses
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import cv2
import numpy as np

from surfmaps.errors import InputError, UsageError
from surfmaps.files.images import quantize
from surfmaps.maps import seams

FILTERS = ("central", "sobel3", "scharr", "sobel5")
EDGES = ("wrap", "clamp")
#: What NormalOptions.edges accepts: EDGES, or "auto" = wrap when the map tiles, clamp when it
#: does not (resolve_edges).
EDGE_MODES = ("auto", *EDGES)
#: The edges of file-to-file conversions (normal, pack, batch) when none are given.
FILE_EDGES_DEFAULT = "auto"
CONVENTIONS = ("opengl", "directx")


@dataclass(frozen=True)
class NormalOptions:
    """How to turn heights into normals.

    scale: relief depth in UV units (z = scale * h); must be >= 0. 0 gives a flat map.
    filter: one of FILTERS. edges: "wrap" (tiling, the default), "clamp" (decals) or "auto"
    (wrap when the map tiles, else clamp; see resolve_edges).
    convention: "opengl" (+Y up, the default) or "directx" (green negated).
    """

    scale: float = 0.05
    filter: str = "central"
    edges: str = "wrap"
    convention: str = "opengl"

    def __post_init__(self):
        if not np.isfinite(self.scale) or self.scale < 0:
            raise UsageError(f"scale must be a finite number >= 0, not {self.scale}")
        if self.filter not in FILTERS:
            raise UsageError(f"filter must be one of {', '.join(FILTERS)}, not {self.filter!r}")
        if self.edges not in EDGE_MODES:
            raise UsageError(f"edges must be one of {', '.join(EDGE_MODES)}, not {self.edges!r}")
        if self.convention not in CONVENTIONS:
            raise UsageError(
                f"convention must be one of {', '.join(CONVENTIONS)}, not {self.convention!r}"
            )


def resolve_edges(height: np.ndarray, options: NormalOptions) -> NormalOptions:
    """``options`` with edges "auto" replaced by "wrap" when the (H, W) height map tiles and by
    "clamp" when it does not (the seam test of ``surfmaps.maps.seams.tiles``); other edges unchanged.

    Why: wrapping a map that does not tile differentiates across the jump from its last column
    to its first, which tilts every border texel (26.9° against 12.1° inside on a measured map).
    """
    if options.edges != "auto":
        return options
    return dataclasses.replace(options, edges=edges_for_seams(*seams.seam_ratio(height)))


def edges_for_seams(horizontal: float, vertical: float) -> str:
    """The edges "auto" resolves to for a map with these seam ratios (``seams.seam_ratio``):
    "wrap" when the map tiles (``seams.ratios_tile``), else "clamp"."""
    return "wrap" if seams.ratios_tile(horizontal, vertical) else "clamp"


def scale_from_depth(depth: float, texture_size: float) -> float:
    """Relief depth in UV units from a depth and the texture's width, both in world units."""
    if not (np.isfinite(depth) and np.isfinite(texture_size)) or texture_size <= 0 or depth < 0:
        raise UsageError(
            f"depth must be >= 0 and texture size > 0 (got depth={depth}, size={texture_size})"
        )
    return float(depth) / float(texture_size)


def _kernels(filter_name: str) -> tuple[np.ndarray, np.ndarray]:
    """(derivative, smoothing) 1-D kernels, normalised: derivative gives slope 1 on a unit ramp."""
    if filter_name == "central":
        return np.array([-0.5, 0.0, 0.5], np.float32), np.array([1.0], np.float32)
    if filter_name == "sobel3":
        return np.array([-0.5, 0.0, 0.5], np.float32), np.array([1, 2, 1], np.float32) / 4
    if filter_name == "scharr":
        return np.array([-0.5, 0.0, 0.5], np.float32), np.array([3, 10, 3], np.float32) / 16
    # Sobel 5x5 (cv2.Sobel ksize=5): [-1,-2,0,2,1] gives 8 on a unit ramp; [1,4,6,4,1] sums to 16.
    return (np.array([-1, -2, 0, 2, 1], np.float32) / 8,
            np.array([1, 4, 6, 4, 1], np.float32) / 16)


def gradients(height: np.ndarray, filter_name: str = "central", edges: str = "wrap"):
    """Per-texel slopes (dh/dcolumn, dh/drow) of an (H, W) float32 height map.

    Exact on a linear ramp for every filter (away from clamp edges). ``wrap`` treats the map as
    periodic (cv2.Sobel refuses BORDER_WRAP, so the map is padded with wrap, filtered, cropped).
    Returns two (H, W) float32 arrays.
    """
    height = as_height(height)
    edges = resolve_edges(height, NormalOptions(filter=filter_name, edges=edges)).edges
    return _band_slopes(height, 0, height.shape[0], filter_name, edges)


def _band_slopes(height: np.ndarray, first_row: int, end_row: int, filter_name: str, edges: str):
    """Slopes of rows first_row..end_row-1, reading the rows around them (wrapped or clamped)."""
    if edges not in EDGES:
        raise UsageError(f"edges {edges!r} must be resolved to one of {', '.join(EDGES)} first")
    derivative, smoothing = _kernels(filter_name)
    radius = max(len(derivative), len(smoothing)) // 2
    rows = np.arange(first_row - radius, end_row + radius)
    rows = rows % height.shape[0] if edges == "wrap" else np.clip(rows, 0, height.shape[0] - 1)
    band = height[rows]
    border = cv2.BORDER_WRAP if edges == "wrap" else cv2.BORDER_REPLICATE
    padded = cv2.copyMakeBorder(band, 0, 0, radius, radius, border)
    # cv2.sepFilter2D correlates: out[x] = sum_i k[i] src[x + i - r], so [-1/2, 0, 1/2] is the
    # forward-minus-backward difference as written. The padding is cropped off again.
    crop = (slice(radius, radius + end_row - first_row), slice(radius, radius + height.shape[1]))
    dh_dcol = cv2.sepFilter2D(padded, cv2.CV_32F, derivative, smoothing)[crop]
    dh_drow = cv2.sepFilter2D(padded, cv2.CV_32F, smoothing, derivative)[crop]
    return dh_dcol, dh_drow


#: Rows per band: small enough that a band's float32 temporaries stay in cache, large enough
#: that Python's per-band overhead is negligible.
_BAND_TEXELS = 1 << 18

#: The largest float32. scale x map size must stay below it: it is the per-texel slope factor.
FLOAT32_MAX = float(np.finfo(np.float32).max)
#: The float32 formula is exact enough and cannot overflow while every |scale * size * slope|
#: stays below this: x^2 + y^2 + 1 <= 2e36 + 1, far below FLOAT32_MAX (3.4e38). Above it (a map
#: with heights of 1e30, a texel of 3e38, scale 1e30) the bands are computed in float64, where
#: (3.4e38 * 3.4e38)^2 = 1.4e154 is still finite, so no normal ever overflows to NaN or zero.
_FLOAT32_SLOPE_LIMIT = 1e18
#: Heights beyond this in magnitude also take the float64 path: cv2's float32 filter sums
#: overflow near the float32 limit (a 1-row map of 1.7e38 gave NaN slopes with sobel3).
_FLOAT32_HEIGHT_LIMIT = 1e30
#: So does a slope factor scale x size beyond this: float32 slopes below 1.2e-38 are subnormal
#: or lost, which is harmless only while the factor cannot make them matter (x < 1e-20).
_FLOAT32_FACTOR_LIMIT = 1e18


def prepare_height(height: np.ndarray, options: NormalOptions) -> tuple[np.ndarray, tuple[float, float], bool]:
    """Check a height map against ``options`` before computing its normals.

    Returns (height as contiguous (H, W) float32, (lowest, highest) height, wide) where wide
    says the normal formula must run in float64 (see ``band_normals``). Raises UsageError for a
    bad shape or NaN/Inf heights (as ``as_height``), InputError when scale x max(H, W) is not a
    finite float32 (the slope factor itself would overflow: no normal map can be computed).
    The slope bound used: every filter's derivative kernel has positive weights summing to at
    most 1/2 and its smoothing kernel sums to 1, so |dh/dtexel| <= highest - lowest.
    """
    height, low, high = _height_and_range(height)
    return height, (low, high), needs_float64(low, high, options.scale, *height.shape)


def needs_float64(low: float, high: float, scale: float, rows: int, cols: int) -> bool:
    """Whether the normals of a rows x cols map with heights in [low, high] at ``scale`` must be
    computed in float64 (``band_normals``' wide); InputError when scale x max(rows, cols) is not
    a finite float32 (no normal map can be computed). A pipeline that knows only bounds of the
    heights (an integer file holds [0, 1]) may pass the bounds: True for the bounds covers the
    true range too."""
    factor = float(scale) * max(rows, cols)
    if factor > FLOAT32_MAX:
        raise InputError(
            f"scale {scale:g} is too large for a {cols}x{rows} map: scale x size = "
            f"{factor:.3g} overflows float32 (the largest usable scale here is "
            f"{FLOAT32_MAX / max(rows, cols):.3g})")
    return ((high - low) * factor > _FLOAT32_SLOPE_LIMIT
            or max(abs(low), abs(high)) > _FLOAT32_HEIGHT_LIMIT
            or factor > _FLOAT32_FACTOR_LIMIT)


def filter_radius(filter_name: str) -> int:
    """Rows (and columns) on each side of a texel that its slope filter reads: 1, or 2 for
    sobel5. A band's normals need the rows this far above and below it."""
    derivative, smoothing = _kernels(filter_name)
    return max(len(derivative), len(smoothing)) // 2


def band_normals(height: np.ndarray, first_row: int, end_row: int, options: NormalOptions,
                 *, wide: bool = False):
    """Unit normal components (nx, ny, nz), each (rows, W) float32, of rows first..end-1.

    The one place the normal formula is evaluated: n = (-s W dh/dcol, s H dh/drow, 1) / |...|.
    wide: evaluate it in float64 (``prepare_height`` says when the float32 squares could
    overflow); the result is float32 unit vectors either way, z >= 0 (z underflows to 0 only
    where the slope passes 1e38, and the vector is then (x, y, 0) of unit length).
    """
    rows, cols = height.shape
    if wide:
        return _wide_band_normals(height, first_row, end_row, options)
    dh_dcol, dh_drow = _band_slopes(height, first_row, end_row, options.filter, options.edges)
    x = np.multiply(dh_dcol, np.float32(-options.scale * cols))
    y = np.multiply(dh_drow, np.float32(options.scale * rows))
    inverse = x * x
    inverse += y * y
    inverse += np.float32(1.0)
    np.sqrt(inverse, out=inverse)
    np.divide(np.float32(1.0), inverse, out=inverse)
    x *= inverse
    y *= inverse
    if options.convention == "directx":
        np.negative(y, out=y)
    return x, y, inverse


def _wide_band_normals(height: np.ndarray, first_row: int, end_row: int, options: NormalOptions):
    """band_normals' formula in float64, slopes included (``_wide_band_slopes``): no sum can
    overflow, no slope is lost to float32 underflow, and |x| <= 3.4e38 * 3.4e38 keeps
    x^2 + y^2 finite."""
    rows, cols = height.shape
    dh_dcol, dh_drow = _wide_band_slopes(height, first_row, end_row, options.filter,
                                         options.edges)
    x = dh_dcol * (-float(options.scale) * cols)
    y = dh_drow * (float(options.scale) * rows)
    length = np.sqrt(x * x + y * y + 1.0)
    x /= length
    y /= length
    if options.convention == "directx":
        np.negative(y, out=y)
    return (x.astype(np.float32), y.astype(np.float32),
            np.divide(1.0, length, out=length).astype(np.float32))


def _wide_band_slopes(height: np.ndarray, first_row: int, end_row: int, filter_name: str,
                      edges: str):
    """``_band_slopes`` in float64 with numpy: the same separable correlation
    out[x] = sum_i k[i] src[x + i - r], the same wrapped or clamped rows and columns."""
    derivative, smoothing = (k.astype(np.float64) for k in _kernels(filter_name))
    radius = max(len(derivative), len(smoothing)) // 2
    total_rows, cols = height.shape
    rows = np.arange(first_row - radius, end_row + radius)
    rows = rows % total_rows if edges == "wrap" else np.clip(rows, 0, total_rows - 1)
    band = np.pad(height[rows].astype(np.float64), ((0, 0), (radius, radius)),
                  mode="wrap" if edges == "wrap" else "edge")
    count = end_row - first_row

    def along_columns(data, kernel):
        start = radius - len(kernel) // 2
        out = np.zeros((data.shape[0], cols))
        for i, weight in enumerate(kernel):
            if weight:
                out += weight * data[:, start + i:start + i + cols]
        return out

    def along_rows(data, kernel):
        start = radius - len(kernel) // 2
        out = np.zeros((count, cols))
        for i, weight in enumerate(kernel):
            if weight:
                out += weight * data[start + i:start + i + count]
        return out

    return (along_rows(along_columns(band, derivative), smoothing),
            along_rows(along_columns(band, smoothing), derivative))


def cache_band_rows(cols: int) -> int:
    """Rows of a band of a map ``cols`` wide whose float32 temporaries stay in cache
    (_BAND_TEXELS texels, at least one row)."""
    return max(1, _BAND_TEXELS // max(cols, 1))


def for_each_band(height: np.ndarray, work, *, threads: int | None = None) -> None:
    """Call work(first_row, end_row) over row bands of height, on all cores (cv2 and numpy
    release the GIL)."""
    rows, cols = height.shape
    step = cache_band_rows(cols)
    starts = range(0, rows, step)
    threads = threads or os.cpu_count() or 1
    if threads == 1 or len(starts) == 1:
        for start in starts:
            work(start, min(rows, start + step))
        return
    with ThreadPoolExecutor(max_workers=threads) as pool:
        for _ in pool.map(lambda start: work(start, min(rows, start + step)), starts):
            pass


def from_height(height: np.ndarray, options: NormalOptions = NormalOptions()) -> np.ndarray:
    """Tangent-space unit normals of a height map.

    height: (H, W) float32 (other float/int dtypes are converted), values in [0, 1] by convention
    (any finite value works, up to +/-3.4e38). Returns (H, W, 3) float32 unit vectors, z >= 0,
    in the convention of ``options``. A constant map gives exactly (0, 0, 1); never NaN, never a
    zero vector. InputError when scale x size overflows float32 (see ``prepare_height``). Runs
    in row bands on all cores.
    """
    height, _, wide = prepare_height(height, options)
    options = resolve_edges(height, options)
    normal = np.empty(height.shape + (3,), np.float32)

    def work(first_row, end_row):
        nx, ny, nz = band_normals(height, first_row, end_row, options, wide=wide)
        band = normal[first_row:end_row]
        band[:, :, 0] = nx
        band[:, :, 1] = ny
        band[:, :, 2] = nz

    for_each_band(height, work)
    return normal


def as_height(height: np.ndarray) -> np.ndarray:
    """``height`` as a contiguous (H, W) float32 array; UsageError for another shape, an empty
    map or NaN/Inf values."""
    return _height_and_range(height)[0]


def _height_and_range(height: np.ndarray) -> tuple[np.ndarray, float, float]:
    """as_height, and the lowest and highest value (min and max are NaN when any value is NaN
    and +/-Inf when one is, so the two reductions are also the finiteness check)."""
    height = np.asarray(height)
    if height.ndim == 3 and height.shape[2] == 1:
        height = height[:, :, 0]
    if height.ndim != 2:
        raise UsageError(f"height must be a (H, W) array, got shape {height.shape}")
    if 0 in height.shape:
        raise UsageError("height is empty (zero rows or columns)")
    height = np.ascontiguousarray(height, dtype=np.float32)
    low, high = float(height.min()), float(height.max())
    if not (np.isfinite(low) and np.isfinite(high)):
        raise UsageError("height holds NaN or Inf values")
    return height, low, high


def normalize(vectors: np.ndarray, *, out: np.ndarray | None = None) -> np.ndarray:
    """Unit vectors along the last axis of (..., 3) float32; zero vectors become (0, 0, 1).

    Never NaN: vectors with a NaN component also become (0, 0, 1); vectors whose squared length
    overflows float32 (components beyond 1.8e19, or infinite) are scaled by their largest
    component first, in float64, an infinite component counting as +/-1 and the finite ones
    beside it as 0.
    """
    vectors = np.asarray(vectors, dtype=np.float32)
    if out is None:
        out = np.empty_like(vectors)
    with np.errstate(over="ignore", invalid="ignore"):
        length_sq = np.einsum("...i,...i->...", vectors, vectors)
    degenerate = ~(length_sq > 1e-30)  # also NaN
    overflow = np.isposinf(length_sq)
    inverse = np.empty_like(length_sq)
    np.sqrt(length_sq, out=inverse, where=~degenerate)
    np.divide(1.0, inverse, out=inverse, where=~degenerate)
    inverse[degenerate] = 0.0
    with np.errstate(invalid="ignore"):  # inf * 0 where overflowed: replaced just below
        np.multiply(vectors, inverse[..., None], out=out)
    if degenerate.any():
        out[degenerate] = (0.0, 0.0, 1.0)
    if overflow.any():
        wide = vectors[overflow].astype(np.float64)
        infinite = np.isinf(wide)
        rows = infinite.any(axis=-1)
        wide[rows] = np.where(infinite[rows], np.sign(wide[rows]), 0.0)
        wide /= np.abs(wide).max(axis=-1, keepdims=True)
        wide /= np.linalg.norm(wide, axis=-1, keepdims=True)
        out[overflow] = wide.astype(np.float32)
    return out


def flip_green(normal: np.ndarray) -> np.ndarray:
    """Switch between OpenGL and DirectX conventions: negate Y (green), nothing else."""
    flipped = np.array(normal, dtype=np.float32, copy=True)
    flipped[..., 1] *= -1.0
    return flipped


def encode(normal: np.ndarray, bits: int = 8) -> np.ndarray:
    """Unit normals (..., 3) float32 -> unsigned codes round((n * 0.5 + 0.5) * (2^bits - 1)).

    A flat normal (0, 0, 1) encodes as (128, 128, 255) in 8 bits.
    """
    normal = np.asarray(normal, dtype=np.float32)
    if bits == 8:
        # One pass: saturate(round(|n * 127.5 + 127.5|)); n >= -1 keeps the argument >= 0.
        flat = normal.reshape(normal.shape[0], -1) if normal.ndim > 1 else normal[:, None]
        codes = cv2.convertScaleAbs(np.clip(flat, -1.0, 1.0), alpha=127.5, beta=127.5)
        return codes.reshape(normal.shape)
    return quantize(normal * np.float32(0.5) + np.float32(0.5), bits)


def decode(codes: np.ndarray, bits: int | None = None, *, renormalize: bool = True) -> np.ndarray:
    """Unsigned codes (..., 3) -> normals float32: normalize(code / (2^bits - 1) * 2 - 1).

    bits defaults to the dtype's width (8 for uint8, 16 for uint16). Float input in [0, 1] (as
    read_image returns) is taken as already divided. renormalize=False skips the normalisation
    (encode then gives back the same codes exactly).
    """
    codes = np.asarray(codes)
    if codes.dtype.kind == "u":
        top = (1 << (bits or codes.dtype.itemsize * 8)) - 1
        unit = codes.astype(np.float32) / np.float32(top)
    else:
        unit = codes.astype(np.float32)
    signed = unit[..., :3] * np.float32(2.0) - np.float32(1.0)
    return normalize(signed) if renormalize else signed


def banding_warning(image_bits: int, is_float: bool, filter_name: str) -> str | None:
    """A warning for 8-bit height sources, whose 1/255 steps show as bands in the normals."""
    if is_float or image_bits > 8:
        return None
    if filter_name in ("central", "sobel3", "scharr"):
        return ("8-bit height map: its 1/255 steps will show as bands in the normal map; "
                "a 16-bit source, or the sobel5 filter to smooth them, is better")
    return None
