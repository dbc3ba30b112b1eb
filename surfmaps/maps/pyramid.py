"""Maximum-height mip pyramid of a height map, conservative for GL_LINEAR + GL_REPEAT sampling.

The renderer samples the height bilinearly with texel centres at ((i + ½)/W, (j + ½)/H)
(docs/conventions.md). In texel-centre coordinates x = u·W − ½, y = v·H − ½ (v up) the sampled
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
- ``levels[k]`` (⌈H / 2^k⌉, ⌈W / 2^k⌉): max of the (up to) 2×2 level k−1 bounds below
  (its children).
  Level k's cell (j, i) spans x ∈ [i·2^k, min((i+1)·2^k, W)] (and the same in y): the
  footprint of up to 2^k × 2^k cells, i.e. the texels the bilinear field over it interpolates,
  across the wrap seam where it crosses it. Its value is the max of that footprint, so no
  bilinear sample inside the cell exceeds it.

Any size works: where a size is not a power of two the last cell of a level is shorter (the
cells of every level tile one period exactly; an odd count's last cell has one child).
The texture the shader reads (``texture_levels``, ``atlas``) stores in each texel what lies
below its cell: level 0 its four corner heights, level k ≥ 1 the bounds of its 2 × 2 children.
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

    def cell_span(self, level: int, row: int, col: int) -> tuple[int, int, int, int]:
        """(x0, x1, y0, y1) of the cell (row, col) of ``level`` in texel-centre units:
        [col·2^k, min((col+1)·2^k, W)] × [row·2^k, min((row+1)·2^k, H)]."""
        w = 1 << level
        return (col * w, min((col + 1) * w, self.width), row * w, min((row + 1) * w,
                                                                       self.height))

    def footprint_uv(self, level: int, row: int, col: int) -> tuple[float, float, float, float]:
        """(u0, u1, v0, v1) of the cell (row, col) of ``level`` (v up; may pass 1 where the
        footprint crosses the wrap seam): x ∈ [x0, x1] → u = (x + ½)/W."""
        x0, x1, y0, y1 = self.cell_span(level, row, col)
        return ((x0 + 0.5) / self.width, (x1 + 0.5) / self.width,
                (y0 + 0.5) / self.height, (y1 + 0.5) / self.height)


def level_count(width: int, height: int) -> int:
    """Levels of the chain down to 1 × 1: ⌈log2(max(W, H))⌉ + 1 (GL's count for powers of
    two)."""
    return (int(max(width, height)) - 1).bit_length() + 1


def build(height: np.ndarray, *, gl_order: bool = False) -> MaxPyramid:
    """The max pyramid of ``height``.

    height (H, W) heights (float in [0, 1], or integer codes), row 0 = top as files store them
    (``gl_order=True``: row 0 = v = 0 already, e.g. ``SurfaceSampler.texels[..., 3]``); any
    size. Returns a MaxPyramid of the same dtype (float64 stays float64).
    Raises UsageError on other shapes or NaN/Inf texels.
    """
    height = np.asarray(height)
    if height.ndim != 2 or 0 in height.shape:
        raise UsageError(f"height must be (H, W), got shape {height.shape}")
    if height.dtype.kind == "f" and not np.isfinite(height).all():
        raise UsageError("height has NaN or Inf texels")
    t = np.ascontiguousarray(height if gl_order else height[::-1])
    right = np.roll(t, -1, axis=1)
    corners = np.stack([t, right, np.roll(t, -1, axis=0), np.roll(right, -1, axis=0)], axis=2)
    levels = [corners.max(axis=2)]
    while levels[-1].shape != (1, 1):
        level = levels[-1]
        if level.shape[1] > 1:
            if level.shape[1] % 2:  # the last cell of an odd count has one child
                level = np.concatenate([level, level[:, -1:]], axis=1)
            level = np.maximum(level[:, 0::2], level[:, 1::2])
        if level.shape[0] > 1:
            if level.shape[0] % 2:
                level = np.concatenate([level, level[-1:, :]], axis=0)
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


#: The atlas layout's name, as the glTF extension records it (``maxPyramid.layout``). /2: level
#: k ≥ 1 texels hold their 2 × 2 children's bounds (/1 held the cell's own bound ×4).
ATLAS_LAYOUT = "surfmaps.maps.pyramid.atlas/2"

#: Channel of a level-k texel (k ≥ 1) that holds the bound of its child at offset (dx, dy):
#: ``CHILD_CHANNEL[dy][dx]`` = dx + 2·dy (``texture_levels``; the shader's maxmip_trace).
CHILD_CHANNEL = ((0, 1), (2, 3))


def atlas_offset(level: int, width: int, height: int) -> tuple[int, int]:
    """(x, y) of ``level``'s texel (0, 0) in the atlas (GL order): level 0 at (0, 0), level
    k ≥ 1 in a column right of it at x = W, y = ⌈H − H·2^(1−k)⌉ + (k − 1), a closed form the
    shader evaluates in float exactly (level k has ⌈H/2^k⌉ ≤ H/2^k + 1 rows, so the levels
    never overlap; for powers of two the column leaves k − 1 spare rows)."""
    if level == 0:
        return 0, 0
    y = -((-height * ((1 << (level - 1)) - 1)) // (1 << (level - 1)))  # ceil(H − H/2^(k−1))
    return int(width), int(y + level - 1)


def atlas_shape(width: int, height: int) -> tuple[int, int]:
    """(rows, cols) of the atlas of a W × H map."""
    levels = level_count(width, height)
    if levels == 1:
        return int(height), int(width)
    _x, y_top = atlas_offset(levels - 1, width, height)
    return int(max(height, y_top + 1)), int(width + (width + 1) // 2)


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
    """The pyramid as the shader reads it (``u_height_pyramid``, GL order, RGBA per level):
    every texel holds what lies *below* its cell, so the max of its channels is the cell's
    bound and one fetch of it gives the bounds of all its children.

    - level 0, texel (j, i): the cell's corner heights (h00, h10, h01, h11) (its bilinear
      patch);
    - level k ≥ 1, texel (j, i): the bounds (``levels[k − 1]``) of its (up to) 2 × 2 children
      (2i + dx, 2j + dy), channel ``CHILD_CHANNEL[dy][dx]``: x = (0, 0), y = (1, 0),
      z = (0, 1), w = (1, 1). A child past the end of an odd count (or of an axis that stopped
      halving at 1) repeats its sibling at dx = 0 (dy = 0), so max of the channels =
      ``levels[k][j, i]`` exactly.

    Returns a list of (h_k, w_k, 4) arrays of the pyramid's dtype."""
    out = [pyramid.corners]
    for k in range(1, len(pyramid.levels)):
        child = np.asarray(pyramid.levels[k - 1])
        rows, cols = pyramid.levels[k].shape
        padded = np.pad(child, ((0, 2 * rows - child.shape[0]), (0, 2 * cols - child.shape[1])),
                        mode="edge")
        out.append(np.stack([padded[dy::2, dx::2] for dy in (0, 1) for dx in (0, 1)], axis=2))
    return out
