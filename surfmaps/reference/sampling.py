"""Texture sampling as OpenGL does it (GL_LINEAR, GL_REPEAT or GL_CLAMP_TO_EDGE, no mipmaps),
in float64.

Texel centres sit at ((i + ½)/W, (j + ½)/H) in (u, v) with v up (docs/conventions.md): image row r
of H holds v = 1 − (r + ½)/H, column c holds u = (c + ½)/W. A sample at (u, v) is the bilinear
blend of the four texels around x = u·W − ½, y_gl = v·H − ½ (OpenGL 4.5 core spec, 8.14.2),
indices wrapped modulo the size (repeat) or clamped to [0, size − 1] (clamp to edge).

``gpu_coordinates=True`` forms x = u·W − ½ the way a GPU does, from the uv rounded to float32
and in float32 arithmetic (the bilinear blend itself stays float64). A float32 texel
coordinate has a resolution of about 1e-5 texel at x ≈ 128, which on a map with a unit
height jump per texel moves a sample by 1e-5 in height: enough to flip a "sample ≥ ray
height" comparison that a float64 coordinate decides the other way. The study compares the
GPU with the reference traced from the GPU's own inputs this way (surfmaps.study.glsl).

``unorm8_filter=True`` filters an 8-bit normalised texture (texels = codes/255) the way
llvmpipe (Mesa, LLVM 15) does: 8.8 fixed point, weights round(f·256)/256 and each of the three
lerps rounded to an 8-bit code (round half up). Measured: with it the reference's fetch counts
equal llvmpipe's on 100 % of pixels for POM and relief on the study's smooth and wall fields
with RGBA8 heights (97.3 % with float filtering). A GPU that filters 8-bit textures otherwise
needs its own model.
"""

from __future__ import annotations

import numpy as np

from surfmaps.errors import NonFiniteError


class SurfaceSampler:
    """Bilinear, repeating sampler of an (H, W, C) texture (row 0 = top) that counts fetches.

    ``sample(uv, counter, index, channel=None)`` returns (n, C) float64 texels for (n, 2) uvs
    (or (n,) values of one ``channel``: the marching methods read only the height) and adds 1
    to ``counter[index]`` (the pixels that fetched), the same bookkeeping as the shader's
    study mode. The texels are stored once with a one-texel border (wrapped for repeat,
    replicated for clamp), so the four texels of a sample are four flat-index gathers.
    """

    def __init__(self, texture: np.ndarray, *, repeat: bool = True,
                 gpu_coordinates: bool = False, unorm8_filter: bool = False):
        self.repeat = bool(repeat)
        self.gpu_coordinates = bool(gpu_coordinates)
        self.unorm8_filter = bool(unorm8_filter)
        texture = np.asarray(texture, dtype=np.float64)
        if texture.ndim == 2:
            texture = texture[..., None]
        if texture.ndim != 3:
            raise ValueError(f"texture must be (H, W, C), got shape {texture.shape}")
        bad = ~np.isfinite(texture)
        if bad.any():
            # every method samples through here: a NaN texel would leave as a NaN answer
            row, col = (int(k) for k in np.argwhere(bad)[0][:2])
            raise NonFiniteError(f"surface map has {int(bad.any(axis=2).sum())} NaN or Inf "
                                 f"texels (first at row {row}, column {col}); rejected, as "
                                 f"at import")
        # OpenGL's first row is v = 0, the image's last row.
        self.texels = np.ascontiguousarray(texture[::-1])
        self.height, self.width, self.channels = self.texels.shape
        bordered = np.pad(self.texels, ((1, 1), (1, 1), (0, 0)),
                          mode="wrap" if self.repeat else "edge")
        self._stride = self.width + 2
        self._flat = np.ascontiguousarray(bordered.reshape(-1, self.channels))
        if self.unorm8_filter:
            # 8-bit codes, exactly as uploaded
            self._flat = np.rint(np.clip(self._flat, 0.0, 1.0) * 255.0)
        self._planes = [np.ascontiguousarray(self._flat[:, c]) for c in range(self.channels)]

    def _coordinates(self, uv: np.ndarray):
        """x = u·W − ½, y = v·H − ½ (float64, or as a GPU forms them: gpu_coordinates)."""
        if self.gpu_coordinates:
            uv32 = uv.astype(np.float32)
            half = np.float32(0.5)
            return ((uv32[:, 0] * np.float32(self.width) - half).astype(np.float64),
                    (uv32[:, 1] * np.float32(self.height) - half).astype(np.float64))
        return uv[:, 0] * self.width - 0.5, uv[:, 1] * self.height - 0.5

    def sample(self, uv: np.ndarray, counter: np.ndarray | None = None,
               index: np.ndarray | None = None, channel: int | None = None) -> np.ndarray:
        uv = np.asarray(uv, dtype=np.float64)
        x, y = self._coordinates(uv)
        x0 = np.floor(x)
        y0 = np.floor(y)
        fx = x - x0
        fy = y - y0
        if self.repeat:
            column = np.mod(x0, self.width)
            row = np.mod(y0, self.height)
        else:
            # far-away uvs (grazing parallax) stay finite integers before the clamp; the
            # border replicates the edge texels, so -1 and W - 1 blend the edge with itself
            column = np.clip(x0, -1, self.width - 1)
            row = np.clip(y0, -1, self.height - 1)
        first = ((row + 1.0) * self._stride + (column + 1.0)).astype(np.int64)
        if counter is not None:
            if index is None:
                counter += 1
            else:
                counter[index] += 1
        if channel is not None:
            plane = self._planes[channel]
            t00, t10 = plane.take(first), plane.take(first + 1)
            t01 = plane.take(first + self._stride)
            t11 = plane.take(first + self._stride + 1)
        else:
            fx, fy = fx[:, None], fy[:, None]
            t = self._flat
            t00, t10 = t.take(first, axis=0), t.take(first + 1, axis=0)
            t01 = t.take(first + self._stride, axis=0)
            t11 = t.take(first + self._stride + 1, axis=0)
        if self.unorm8_filter:
            wx, wy = np.rint(fx * 256.0), np.rint(fy * 256.0)

            def lerp(a, b, w):
                return np.floor((a * (256.0 - w) + b * w) / 256.0 + 0.5)

            return lerp(lerp(t00, t10, wx), lerp(t01, t11, wx), wy) / 255.0
        bottom = t00 * (1 - fx) + t10 * fx
        top = t01 * (1 - fx) + t11 * fx
        return bottom * (1 - fy) + top * fy


def bilinear(texture: np.ndarray, uv: np.ndarray, *, repeat: bool = True) -> np.ndarray:
    """Sample ``texture`` (H, W[, C]), row 0 = top, at ``uv`` (..., 2) v-up, GL_LINEAR +
    GL_REPEAT (or GL_CLAMP_TO_EDGE with repeat=False). Returns (..., C) float64."""
    uv = np.asarray(uv, dtype=np.float64)
    sampler = SurfaceSampler(texture, repeat=repeat)
    out = sampler.sample(uv.reshape(-1, 2))
    return out.reshape(uv.shape[:-1] + (sampler.channels,))
