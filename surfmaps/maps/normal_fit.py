"""Which settings reproduce a supplied normal map from its height (or depth) map.

Texture sets often ship a height or depth map together with a normal map baked by another tool.
To make surfmaps' normals (and its parallax, which uses the same ``scale``) match that normal
map, :func:`fit_normal_settings` searches the settings a user can choose:

- ``invert``: the source is a depth map (white = deep), so height = 1 - source;
- ``convention``: the supplied map's green channel is OpenGL (+Y up) or DirectX (-Y);
- ``scale``: the relief depth in UV units (docs/conventions.md, "Height, depth and scale");
- ``filter``: the gradient filter, when asked to search filters too.

The model is the one surfmaps computes (``normals.band_normals``): with slopes
``gu = W * dh/dcolumn`` and ``gv = -H * dh/drow`` (v up), the normal is
``normalize(-s * σ * gu, -s * σ * c * gv, 1)``, ``σ = -1`` for an inverted source and
``c = -1`` for a DirectX map. Each of the four (σ, c) combinations starts from the least-squares
slope fit ``s0 = Σ(σ p gu + σ c q gv) / Σ(gu² + gv²)`` (p, q: the slopes -x/z, -y/z the supplied
normals imply) and is refined by a golden-section search over log(s) that minimises the mean
angle between the two normal maps, which is what a user sees. The combination with the smallest
mean angle wins; the others are returned for comparison.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from surfmaps.errors import InputError, UsageError
from surfmaps.files import images
from surfmaps.maps.normals import (
    CONVENTIONS,
    EDGES,
    FILTERS,
    decode,
    gradients,
    normalize,
)

#: At most this many texels (a regular subsample) enter each error evaluation: the statistics
#: of a quarter-million angles are stable to far better than the 0.1° the report prints.
FIT_TEXELS = 1 << 18

#: Supplied normals flatter than this (z below it) imply slopes too steep to trust in the
#: least-squares start; they still count in the angular error.
_MIN_Z_FOR_SLOPES = 0.2

#: Golden-section iterations over log(scale): the bracket [s0/64, s0*64] shrinks by 0.618 per
#: step, so 40 steps leave a relative width of 8e-9 — far below any visible difference.
_SEARCH_STEPS = 40
_BRACKET = 64.0


@dataclass(frozen=True)
class Candidate:
    """One (invert, convention, filter) combination at its best scale, with its angular error."""

    invert: bool
    convention: str
    filter: str
    scale: float
    mean_deg: float
    p95_deg: float

    def as_dict(self) -> dict:
        return {"invert": self.invert, "convention": self.convention, "filter": self.filter,
                "scale": self.scale, "mean_deg": self.mean_deg, "p95_deg": self.p95_deg}


@dataclass(frozen=True)
class NormalFit:
    """The settings that best reproduce a supplied normal map, and how well they do.

    scale: relief depth in UV units; invert: the source is a depth map; convention: the supplied
    map's green convention; filter: gradient filter used; mean/p50/p95/max_deg: angle between
    surfmaps' normals with these settings and the supplied ones (degrees); candidates: every
    combination tried, best first.
    """

    scale: float
    invert: bool
    convention: str
    filter: str
    mean_deg: float
    p50_deg: float
    p95_deg: float
    max_deg: float
    texels: int
    candidates: tuple[Candidate, ...] = field(default_factory=tuple)

    def as_dict(self) -> dict:
        return {"scale": self.scale, "invert": self.invert, "convention": self.convention,
                "filter": self.filter, "mean_deg": self.mean_deg, "p50_deg": self.p50_deg,
                "p95_deg": self.p95_deg, "max_deg": self.max_deg, "texels": self.texels,
                "candidates": [c.as_dict() for c in self.candidates]}


def fit_normal_settings(height: np.ndarray, supplied_normal: np.ndarray, *,
                        filters: tuple[str, ...] = ("central",), edges: str = "wrap") -> NormalFit:
    """Fit scale, invert and green convention so surfmaps' normals of ``height`` match
    ``supplied_normal``.

    height: (H, W) float array, the source as read (a height or a depth map, values in [0, 1]).
    supplied_normal: (h, w, 3) float array of decoded normals (components in [-1, 1], any
    length; resized to (H, W) when the sizes differ). filters: gradient filters to try (each of
    ``normals.FILTERS``); edges: "wrap" or "clamp". Returns a :class:`NormalFit`. A constant
    height map (no slope to fit) gives scale 0 and the angle of the supplied map to flat.
    """
    for name in filters:
        if name not in FILTERS:
            raise UsageError(f"filter must be one of {', '.join(FILTERS)}, not {name!r}")
    if edges not in EDGES:
        raise UsageError(f"edges must be one of {', '.join(EDGES)}, not {edges!r}")
    target = _target_normals(supplied_normal, np.asarray(height).shape[:2])
    sample = _subsample_index(target.shape[:2])
    target = target[sample]

    candidates = []
    for filter_name in filters:
        gu, gv = _uv_slopes(height, filter_name, edges)
        gu, gv = gu[sample], gv[sample]
        for invert in (False, True):
            for convention in CONVENTIONS:
                candidates.append(_fit_combination(gu, gv, target, invert, convention,
                                                   filter_name))
    candidates.sort(key=lambda c: (c.mean_deg, c.p95_deg))
    best = candidates[0]
    gu, gv = _uv_slopes(height, best.filter, edges)
    angles = _angles_deg(gu[sample], gv[sample], target,
                         _signed_scales(best.scale, best.invert, best.convention))
    return NormalFit(scale=best.scale, invert=best.invert, convention=best.convention,
                     filter=best.filter, mean_deg=float(angles.mean()),
                     p50_deg=float(np.percentile(angles, 50)),
                     p95_deg=float(np.percentile(angles, 95)), max_deg=float(angles.max()),
                     texels=int(angles.size), candidates=tuple(candidates))


def fit_normal_map_files(height_path, normal_path, *, filters: tuple[str, ...] = ("central",),
                         edges: str = "wrap") -> NormalFit:
    """:func:`fit_normal_settings` on two files: a height (or depth) map and the normal map
    shipped with it (8/16-bit codes or float ``n * 0.5 + 0.5``, as surfmaps writes them)."""
    height, _ = images.read_height(height_path)
    return fit_normal_settings(height, read_normal_map(normal_path), filters=filters,
                               edges=edges)


def read_normal_map(path) -> np.ndarray:
    """Decoded (H, W, 3) float32 normals of a normal-map file (8/16-bit codes, or float
    ``n * 0.5 + 0.5``); InputError naming the file when it has fewer than 3 channels."""
    supplied = images.read_image(path)
    if supplied.channels < 3:
        raise InputError(f"a normal map needs 3 channels, this one has {supplied.channels}",
                         path=path)
    return decode(supplied.pixels[..., :3])


def _target_normals(supplied: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Unit (H, W, 3) float32 normals from the supplied map, resized to the height's shape."""
    supplied = np.asarray(supplied, dtype=np.float32)
    if supplied.ndim != 3 or supplied.shape[2] < 3:
        raise UsageError(f"normal map must be (H, W, 3), got shape {supplied.shape}")
    supplied = np.ascontiguousarray(supplied[:, :, :3])
    if not np.isfinite(supplied).all():
        raise UsageError("normal map holds NaN or Inf values")
    if supplied.shape[:2] != tuple(shape):
        supplied = cv2.resize(supplied, (shape[1], shape[0]), interpolation=cv2.INTER_AREA)
    return normalize(supplied)


def _subsample_index(shape: tuple[int, int]) -> tuple[slice, slice]:
    """A regular row/column stride that keeps at most about FIT_TEXELS texels."""
    stride = max(1, int(np.ceil(np.sqrt(shape[0] * shape[1] / FIT_TEXELS))))
    return slice(None, None, stride), slice(None, None, stride)


def _uv_slopes(height: np.ndarray, filter_name: str, edges: str):
    """(dh/du, dh/dv) in UV units, float64, v up (rows go down)."""
    dh_dcol, dh_drow = gradients(height, filter_name, edges)
    rows, cols = dh_dcol.shape
    return dh_dcol.astype(np.float64) * cols, dh_drow.astype(np.float64) * -rows


def _signed_scales(scale: float, invert: bool, convention: str) -> tuple[float, float]:
    """The factors (a, b) of the model normal normalize(-a gu, -b gv, 1)."""
    sigma = -1.0 if invert else 1.0
    green = -1.0 if convention == "directx" else 1.0
    return scale * sigma, scale * sigma * green


def _angles_deg(gu: np.ndarray, gv: np.ndarray, target: np.ndarray,
                factors: tuple[float, float]) -> np.ndarray:
    """Angles (degrees, float64, flat) between normalize(-a gu, -b gv, 1) and target."""
    a, b = factors
    x, y = -a * gu, -b * gv
    dot = x * target[..., 0] + y * target[..., 1] + target[..., 2]
    cosine = dot / np.sqrt(x * x + y * y + 1.0)
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))).ravel()


def _fit_combination(gu, gv, target, invert: bool, convention: str, filter_name: str) -> Candidate:
    """Best scale for one (invert, convention) combination: a least-squares start on the slopes,
    refined by golden section on the mean angle."""
    unit_a, unit_b = _signed_scales(1.0, invert, convention)
    trusted = target[..., 2] > _MIN_Z_FOR_SLOPES
    p = -target[..., 0][trusted] / target[..., 2][trusted]
    q = -target[..., 1][trusted] / target[..., 2][trusted]
    gu_t, gv_t = gu[trusted], gv[trusted]
    energy = float(np.sum(gu_t * gu_t + gv_t * gv_t))
    if energy <= 0.0 or not np.isfinite(energy):
        # No slope anywhere (or no trustworthy texel): scale 0 is the only meaningful answer.
        return _candidate(gu, gv, target, invert, convention, filter_name, 0.0)
    start = float(np.sum(unit_a * p * gu_t + unit_b * q * gv_t)) / energy
    if not start > 0.0:
        # The supplied slopes point against this combination's: any positive scale tilts the
        # normals away from the supplied ones, so its best is the flat map.
        return _candidate(gu, gv, target, invert, convention, filter_name, 0.0)

    def mean_angle(log_scale: float) -> float:
        factors = (np.exp(log_scale) * unit_a, np.exp(log_scale) * unit_b)
        return float(_angles_deg(gu, gv, target, factors).mean())

    low, high = np.log(start / _BRACKET), np.log(start * _BRACKET)
    golden = (np.sqrt(5.0) - 1.0) / 2.0
    x1, x2 = high - golden * (high - low), low + golden * (high - low)
    f1, f2 = mean_angle(x1), mean_angle(x2)
    for _ in range(_SEARCH_STEPS):
        if f1 <= f2:
            high, x2, f2 = x2, x1, f1
            x1 = high - golden * (high - low)
            f1 = mean_angle(x1)
        else:
            low, x1, f1 = x1, x2, f2
            x2 = low + golden * (high - low)
            f2 = mean_angle(x2)
    scale = float(np.exp(0.5 * (low + high)))
    flat = _candidate(gu, gv, target, invert, convention, filter_name, 0.0)
    fitted = _candidate(gu, gv, target, invert, convention, filter_name, scale)
    return fitted if fitted.mean_deg <= flat.mean_deg else flat


def _candidate(gu, gv, target, invert, convention, filter_name, scale) -> Candidate:
    angles = _angles_deg(gu, gv, target, _signed_scales(scale, invert, convention))
    return Candidate(invert=invert, convention=convention, filter=filter_name, scale=scale,
                     mean_deg=float(angles.mean()), p95_deg=float(np.percentile(angles, 95)))


#: The curl ratio must be this far from 1 (either way) for a verdict: below it the map's relief
#: is too separable (h(u, v) = f(u) + g(v) has zero curl either way) or too noisy to tell.
GREEN_VERDICT_RATIO = 2.0


@dataclass(frozen=True)
class GreenCheck:
    """Which green convention a normal map's own slopes support.

    A height field's slopes (p, q) = (dh/du, dh/dv) have zero curl: dp/dv - dq/du = 0. Read
    with the wrong green sign, q becomes -q and the curl becomes 2 d²h/dudv. ``ratio`` is
    Σ(curl read as OpenGL)² / Σ(curl read as DirectX)²: well below 1 for an OpenGL map, well
    above 1 for a DirectX map. ``convention`` is "opengl", "directx", or None when the ratio
    is within GREEN_VERDICT_RATIO of 1 (the map cannot tell).
    """

    ratio: float
    convention: str | None

    def as_dict(self) -> dict:
        return {"curl_ratio": self.ratio, "convention": self.convention}


def check_green_convention(normal: np.ndarray) -> GreenCheck:
    """Tell from a decoded normal map (H, W, 3 float, OpenGL reading: +Y = toward the top row)
    whether its green channel is OpenGL or DirectX, by the curl of the slopes it implies.

    Slopes are p = -x/z, q = -y/z (texels with z <= 0.2 are left out: their slopes are not
    trustworthy), differentiated with wrapped central differences. A flat or separable map gives
    a ratio near 1 and no verdict. Never NaN: an empty sum counts as 0, and 0/0 as ratio 1.
    """
    unit = _target_normals(normal, np.asarray(normal).shape[:2])
    trusted = unit[..., 2] > _MIN_Z_FOR_SLOPES
    z = np.where(trusted, unit[..., 2], 1.0).astype(np.float64)
    p = np.where(trusted, -unit[..., 0] / z, 0.0)
    q = np.where(trusted, -unit[..., 1] / z, 0.0)
    # v points up and rows go down: d/dv = -d/drow (per texel; the texel size cancels in ratio).
    dp_dv = -(np.roll(p, -1, axis=0) - np.roll(p, 1, axis=0)) / 2.0
    dq_du = (np.roll(q, -1, axis=1) - np.roll(q, 1, axis=1)) / 2.0
    usable = trusted & np.roll(trusted, 1, 0) & np.roll(trusted, -1, 0) \
        & np.roll(trusted, 1, 1) & np.roll(trusted, -1, 1)
    as_opengl = float(np.sum((dp_dv - dq_du)[usable] ** 2))
    as_directx = float(np.sum((dp_dv + dq_du)[usable] ** 2))
    if as_opengl == as_directx:
        ratio = 1.0
    elif as_directx == 0.0:
        ratio = float(np.finfo(np.float64).max)
    else:
        ratio = as_opengl / as_directx
    if ratio * GREEN_VERDICT_RATIO <= 1.0:
        return GreenCheck(ratio, "opengl")
    if ratio >= GREEN_VERDICT_RATIO:
        return GreenCheck(ratio, "directx")
    return GreenCheck(ratio, None)


def check_green_convention_file(path) -> GreenCheck:
    """:func:`check_green_convention` of a normal-map file."""
    return check_green_convention(read_normal_map(path))
