"""The sRGB transfer function of IEC 61966-2-1 (the piecewise curve, not gamma 2.2).

glTF 2.0 stores ``baseColorTexture`` sRGB-encoded (glTF 2.0 spec, 3.9.2: "the transfer function
is sRGB"); every viewer decodes it to linear before lighting, and so do our preview (an
``GL_SRGB8_ALPHA8`` texture, decoded per texel before filtering) and the CPU reference (decode
the texels, then filter). Surface maps (normal, height, max pyramid) are linear data and never
pass through here (docs/colour.md)::

    linear  = encoded / 12.92                        encoded <= 0.04045
            = ((encoded + 0.055) / 1.055) ** 2.4     otherwise
    encoded = 12.92 · linear                         linear <= 0.0031308
            = 1.055 · linear ** (1 / 2.4) − 0.055     otherwise
"""

from __future__ import annotations

import numpy as np

#: GL internal format of an 8-bit sRGB colour texture (GL_SRGB8_ALPHA8, OpenGL 3.0 core).
GL_SRGB8_ALPHA8 = 0x8C43
#: Where the decode's linear segment ends (encoded value) and the encode's (linear value).
ENCODED_KNEE = 0.04045
LINEAR_KNEE = 0.0031308


def _finite_unit(values) -> np.ndarray:
    """float64 copy clipped to [0, 1], NaN -> 0 (a texel outside the encoding's range)."""
    values = np.nan_to_num(np.asarray(values, dtype=np.float64), nan=0.0, posinf=1.0,
                           neginf=0.0)
    return np.clip(values, 0.0, 1.0)


def to_linear(encoded) -> np.ndarray:
    """sRGB-encoded values in [0, 1] (any shape) -> linear float64 of the same shape
    (IEC 61966-2-1 decode). Values outside [0, 1] are clipped first and NaN reads as 0, so the
    result is always finite and in [0, 1]."""
    x = _finite_unit(encoded)
    return np.where(x <= ENCODED_KNEE, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)


def from_linear(linear) -> np.ndarray:
    """Linear values in [0, 1] (any shape) -> sRGB-encoded float64 (IEC 61966-2-1 encode, the
    inverse of ``to_linear``); clipped to [0, 1] first, NaN reads as 0."""
    x = _finite_unit(linear)
    return np.where(x <= LINEAR_KNEE, 12.92 * x, 1.055 * x ** (1.0 / 2.4) - 0.055)
