"""Maximum-height mip pyramid of a height map, conservative for GL_LINEAR + GL_REPEAT sampling.

The renderer samples the height bilinearly with texel centres at ((i + ½)/W, (j + ½)/H)
(conventions.md). In texel-centre coordinates x = u·W − ½, y = v·H − ½ (v up) the sampled
field is, on the *cell* [i, i+1] × [j, j+1], the bilinear patch of the four texels at its
corners (i, j), (i+1, j), (i, j+1), (i+1, j+1), indices modulo the size (wrap). A bilinear
patch takes its maximum at a corner, so the maximum over a cell is the maximum of its four
corner texels, exactly.

Levels (all in GL order: row 0 is v = 0, the image's bottom row; column i, row j):

- ``corners`` (H, W, 4): cell (j, i)'s corner heights (h00, h10, h01, h11) =
  (t[j, i], t[j, i+1], t[j+1, i], t[j+1, i+1]) with wrap. One fetch of this gives the whole
  bilinear patch of a cell (GLSL 3.30 has no textureGather).
- ``levels[0]`` (H, W): the cell's bound, max of its corners = max of the bilinear field over
  the cell.
- ``levels[k]`` (max(1, H >> k), max(1, W >> k)): max of the 2×2 level k−1 bounds below (one
  axis stops halving at 1). Level k's cell (j, i) spans x ∈ [i·W/w_k, (i+1)·W/w_k] (and the
  same in y): the footprint of 2^k × 2^k cells, i.e. the (2^k + 1)² texels the bilinear field
  over it interpolates, across the wrap seam where it crosses it. Its value is the max of that
  footprint, so no bilinear sample inside the cell exceeds it.

Sizes must be powers of two (each level's cells tile the period exactly, as GL mip levels do).
The maximum is exact in any dtype, so a pyramid built from integer codes (``build`` on uint16)
bounds the quantised texture exactly; ``to_codes`` quantises a float pyramid *up* (ceil), so
it stays conservative.

References
----------
Tevs, Ihrke & Seidel 2008, "Maximum mipmaps for fast, accurate, and scalable dynamic height
field rendering", I3D. Drobot 2009, "Quadtree displacement mapping with height blending",
GPU Pro.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from surfmaps.errors import UsageError


def _power_of_two(n: int) -> bool:
    return n >= 1 and (n & (n - 1)) == 0


@dataclass
class MaxPyramid:
    """corners (H, W, 4) and levels[k] (h_k, w_k), GL order, dtype of the input (module doc).

    width, height: the level-0 size (texels of the height map)."""

    corners: np.ndarray
    levels: list

    @property
    def width(self) -> int:
        return int(self.corners.shape[1])

    @property
    def height(self) -> int:
        return int(self.corners.shape[0])

    @property
    def top(self) -> int:
        """Index of the coarsest level (1 × 1)."""
        return len(self.levels) - 1

    def level_shape(self, level: int) -> tuple[int, int]:
        """(rows, cols) of ``level``."""
        return tuple(int(n) for n in self.levels[level].shape)

    def cell_size(self, level: int) -> tuple[float, float]:
        """(x, y) extent of one cell of ``level`` in texel-centre units."""
        rows, cols = self.level_shape(level)
        return self.width / cols, self.height / rows

    def footprint_uv(self, level: int, row: int, col: int) -> tuple[float, float, float, float]:
        """(u0, u1, v0, v1) of the cell (row, col) of ``level`` (v up; may pass 1 where the
        footprint crosses the wrap seam): x ∈ [col·cw, (col+1)·cw] → u = (x + ½)/W."""
        cw, ch = self.cell_size(level)
        return ((col * cw + 0.5) / self.width, ((col + 1) * cw + 0.5) / self.width,
                (row * ch + 0.5) / self.height, ((row + 1) * ch + 0.5) / self.height)


def level_count(width: int, height: int) -> int:
    """Levels of a full chain down to 1 × 1 (as GL's mip chain): floor(log2(max)) + 1."""
    return int(max(width, height)).bit_length()


def build(height: np.ndarray, *, gl_order: bool = False) -> MaxPyramid:
    """The max pyramid of ``height``.

    height (H, W) heights (float in [0, 1], or integer codes), row 0 = top as files store them
    (``gl_order=True``: row 0 = v = 0 already, e.g. ``SurfaceSampler.texels[..., 3]``);
    H and W powers of two. Returns a MaxPyramid of the same dtype (float64 stays float64).
    Raises UsageError on other shapes, non-power-of-two sizes or NaN/Inf texels.
    """
    height = np.asarray(height)
    if height.ndim != 2 or 0 in height.shape:
        raise UsageError(f"height must be (H, W), got shape {height.shape}")
    rows, cols = height.shape
    if not (_power_of_two(rows) and _power_of_two(cols)):
        raise UsageError(f"the max pyramid needs power-of-two sizes, got {cols}×{rows}")
    if height.dtype.kind == "f" and not np.isfinite(height).all():
        raise UsageError("height has NaN or Inf texels")
    t = np.ascontiguousarray(height if gl_order else height[::-1])
    right = np.roll(t, -1, axis=1)
    corners = np.stack([t, right, np.roll(t, -1, axis=0), np.roll(right, -1, axis=0)], axis=2)
    levels = [corners.max(axis=2)]
    while levels[-1].shape != (1, 1):
        level = levels[-1]
        if level.shape[1] > 1:
            level = np.maximum(level[:, 0::2], level[:, 1::2])
        if level.shape[0] > 1:
            level = np.maximum(level[0::2, :], level[1::2, :])
        levels.append(np.ascontiguousarray(level))
    return MaxPyramid(corners=np.ascontiguousarray(corners), levels=levels)


def to_codes(pyramid: MaxPyramid, bits: int = 16) -> MaxPyramid:
    """A float pyramid (values in [0, 1]) as unsigned ``bits``-bit codes, rounded UP
    (ceil(v·(2^bits − 1))) so every level stays an upper bound of the float field it came from.
    For an asset whose height texture is itself quantised, build from its codes instead
    (``build`` on the uint16 heights: the maximum needs no rounding)."""
    if bits not in (8, 16):
        raise UsageError(f"bits must be 8 or 16, not {bits}")
    top = (1 << bits) - 1
    dtype = np.uint8 if bits == 8 else np.uint16

    def up(values):
        return np.clip(np.ceil(np.asarray(values, dtype=np.float64) * top), 0, top).astype(dtype)

    return MaxPyramid(corners=up(pyramid.corners), levels=[up(level) for level in pyramid.levels])


def as_float(pyramid: MaxPyramid, bits: int | None = None) -> MaxPyramid:
    """float32 copy; integer codes are divided by 2^bits − 1 (``bits`` default: the dtype's)."""
    def convert(values):
        values = np.asarray(values)
        if values.dtype.kind == "u":
            top = float((1 << (bits or values.dtype.itemsize * 8)) - 1)
            return (values.astype(np.float64) / top).astype(np.float32)
        return values.astype(np.float32)

    return MaxPyramid(corners=convert(pyramid.corners),
                      levels=[convert(level) for level in pyramid.levels])


def atlas_offset(level: int, width: int, height: int) -> tuple[int, int]:
    """(x, y) of ``level``'s texel (0, 0) in the atlas (GL order): level 0 at (0, 0), level
    k ≥ 1 in a column right of it, x = W, y = Σ_{m=1}^{k−1} max(1, H >> m) (the shader computes
    the same in closed form)."""
    if level == 0:
        return 0, 0
    return int(width), int(sum(max(1, height >> m) for m in range(1, level)))


def atlas_shape(width: int, height: int) -> tuple[int, int]:
    """(rows, cols) of the atlas of a W × H map."""
    levels = level_count(width, height)
    if levels == 1:
        return int(height), int(width)
    column = sum(max(1, height >> m) for m in range(1, levels))
    return int(max(height, column)), int(width + max(1, width >> 1))


def atlas(pyramid: MaxPyramid) -> np.ndarray:
    """The whole pyramid in one RGBA image (GL order: row 0 = v = 0; flip it for a file), the
    texture ``u_height_pyramid`` that the shader reads with texelFetch at level 0 (a PNG holds
    no mip chain, so a baked glTF/OSG asset carries the atlas and works as written):
    ``texture_levels`` placed at ``atlas_offset``; unused texels are 0. Returns
    (rows, cols, 4) of the pyramid's dtype."""
    width, height = pyramid.width, pyramid.height
    out = np.zeros(atlas_shape(width, height) + (4,), dtype=pyramid.corners.dtype)
    for k, level in enumerate(texture_levels(pyramid)):
        x, y = atlas_offset(k, width, height)
        out[y:y + level.shape[0], x:x + level.shape[1]] = level
    return out


def texture_levels(pyramid: MaxPyramid) -> list[np.ndarray]:
    """The mip chain as the shader reads it (``u_height_pyramid``, GL order, RGBA per level):
    level 0 = the corners (h00, h10, h01, h11) of each cell, level k ≥ 1 = the bound repeated
    in all four channels. Returns a list of (h_k, w_k, 4) arrays."""
    out = [pyramid.corners]
    for level in pyramid.levels[1:]:
        out.append(np.repeat(level[..., None], 4, axis=2))
    return out
