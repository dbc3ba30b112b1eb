"""What every CPU tracer of surfmaps.reference shares: the result record, the robust constants
of docs/shaders.md, the count clamp and the final surface fetch.

Its own module so that the tracers (``parallax``: the thesis' methods, ``maxmip``: the
max-pyramid tracer) never import each other; ``surfmaps.reference.methods`` registers them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from surfmaps.material.parameters import MAX_STEPS_BOUND

#: Smallest V.z (and L.z) divided by: 1e-3, about 0.057° of elevation.
MIN_VZ = 1e-3
#: Channel of the surface map holding the height (RGB = encoded normal).
HEIGHT = 3


@dataclass
class ParallaxResult:
    """uv (n, 2) shifted texture coordinate; depth (n,) in height units below the polygon;
    surface (n, 4) texel sampled at uv; fetches (n,) int texture fetches made; converged (n,)
    bool for a method that claims the exact first hit (maxmip): True where it is that hit
    (docs/maxmip.md, "What is guaranteed"), False where the walk stopped short; None for the
    methods that make no such claim (every marching and one-shot method)."""

    uv: np.ndarray
    depth: np.ndarray
    surface: np.ndarray
    fetches: np.ndarray
    converged: np.ndarray | None = None


def decode_normal(texel: np.ndarray) -> np.ndarray:
    """n = normalize(rgb · 2 − 1) for (n, ≥3) texels; (0, 0, 1) where the length is ~0."""
    n = texel[:, :3] * 2.0 - 1.0
    length = np.linalg.norm(n, axis=1, keepdims=True)
    ok = length > 1e-20
    return np.where(ok, n / np.where(ok, length, 1.0), np.array([0.0, 0.0, 1.0]))


def clamp_count(value, low: float = 0.0) -> float:
    """A step or iteration count clamped to [low, MAX_STEPS_BOUND], as a float."""
    return float(np.clip(float(value), low, MAX_STEPS_BOUND))


def finish(uv, depth, fetches, sampler, surface=None) -> ParallaxResult:
    """The result at the shifted ``uv``: the surface texel there is fetched (one more fetch)
    unless the tracer already holds it in ``surface``."""
    if surface is None:
        surface = sampler.sample(uv)
        fetches = fetches + 1
    return ParallaxResult(uv=uv, depth=depth, surface=surface, fetches=fetches)
