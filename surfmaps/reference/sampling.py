"""Texture sampling as OpenGL does it (GL_LINEAR, GL_REPEAT or GL_CLAMP_TO_EDGE, no mipmaps),
in float64.

Texel centres sit at ((i + ½)/W, (j + ½)/H) in (u, v) with v up (conventions.md): image row r
of H holds v = 1 − (r + ½)/H, column c holds u = (c + ½)/W. A sample at (u, v) is the bilinear
blend of the four texels around x = u·W − ½, y_gl = v·H − ½ (OpenGL 4.5 core spec, 8.14.2),
indices wrapped modulo the size (repeat) or clamped to [0, size − 1] (clamp to edge).

``gpu_coordinates=True`` forms x = u·W − ½ the way a GPU does, from the uv rounded to float32
and in float32 arithmetic (the bilinear blend itself stays float64). A float32 texel
coordinate has a resolution of about 1e-5 texel at x ≈ 128, which on a map with a unit
height jump per texel moves a sample by 1e-5 in height: enough to flip a "sample ≥ ray
height" comparison that a float64 coordinate decides the other way. The study compares the
GPU with the reference traced from the GPU's own inputs this way (surfmaps.study.glsl).
"""

from __future__ import annotations

import numpy as np


class SurfaceSampler:
    """Bilinear, repeating sampler of an (H, W, C) texture (row 0 = top) that counts fetches.

    ``sample(uv, counter, index)`` returns (n, C) float64 texels for (n, 2) uvs and adds 1 to
    ``counter[index]`` (the pixels that fetched), the same bookkeeping as the shader's study
    mode.
    """

    def __init__(self, texture: np.ndarray, *, repeat: bool = True,
                 gpu_coordinates: bool = False):
        self.repeat = bool(repeat)
        self.gpu_coordinates = bool(gpu_coordinates)
        texture = np.asarray(texture, dtype=np.float64)
        if texture.ndim == 2:
            texture = texture[..., None]
        if texture.ndim != 3:
            raise ValueError(f"texture must be (H, W, C), got shape {texture.shape}")
        # OpenGL's first row is v = 0, the image's last row.
        self.texels = np.ascontiguousarray(texture[::-1])
        self.height, self.width, self.channels = self.texels.shape

    def sample(self, uv: np.ndarray, counter: np.ndarray | None = None,
               index: np.ndarray | None = None) -> np.ndarray:
        uv = np.asarray(uv, dtype=np.float64)
        if self.gpu_coordinates:
            uv32 = uv.astype(np.float32)
            half = np.float32(0.5)
            x = (uv32[:, 0] * np.float32(self.width) - half).astype(np.float64)
            y = (uv32[:, 1] * np.float32(self.height) - half).astype(np.float64)
        else:
            x = uv[:, 0] * self.width - 0.5
            y = uv[:, 1] * self.height - 0.5
        x0 = np.floor(x)
        y0 = np.floor(y)
        fx = (x - x0)[:, None]
        fy = (y - y0)[:, None]
        if self.repeat:
            i0 = np.mod(x0, self.width).astype(np.int64)
            j0 = np.mod(y0, self.height).astype(np.int64)
            i1 = (i0 + 1) % self.width
            j1 = (j0 + 1) % self.height
        else:
            # far-away uvs (grazing parallax) stay finite integers before the clamp
            x0 = np.clip(x0, -1, self.width)
            y0 = np.clip(y0, -1, self.height)
            i0 = np.clip(x0, 0, self.width - 1).astype(np.int64)
            j0 = np.clip(y0, 0, self.height - 1).astype(np.int64)
            i1 = np.clip(x0 + 1, 0, self.width - 1).astype(np.int64)
            j1 = np.clip(y0 + 1, 0, self.height - 1).astype(np.int64)
        t = self.texels
        bottom = t[j0, i0] * (1 - fx) + t[j0, i1] * fx
        top = t[j1, i0] * (1 - fx) + t[j1, i1] * fx
        if counter is not None:
            if index is None:
                counter += 1
            else:
                counter[index] += 1
        return bottom * (1 - fy) + top * fy


def bilinear(texture: np.ndarray, uv: np.ndarray, *, repeat: bool = True) -> np.ndarray:
    """Sample ``texture`` (H, W[, C]), row 0 = top, at ``uv`` (..., 2) v-up, GL_LINEAR +
    GL_REPEAT (or GL_CLAMP_TO_EDGE with repeat=False). Returns (..., C) float64."""
    uv = np.asarray(uv, dtype=np.float64)
    sampler = SurfaceSampler(texture, repeat=repeat)
    out = sampler.sample(uv.reshape(-1, 2))
    return out.reshape(uv.shape[:-1] + (sampler.channels,))
