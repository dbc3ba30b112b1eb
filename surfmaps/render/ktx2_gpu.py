"""What each GPU format makes of a KTX2 file, level by level (``surfmaps info FILE.ktx2``).

Each level is transcoded by opengl-basisu (``surfmaps.files.ktx2.transcode``) to every target
in TARGETS and decoded by the OpenGL driver (``surfmaps.render.gpu_blocks.decode``); the
result is compared with the RGBA8 transcode, the best the UASTC data holds. As a normal:
``n = normalize(2c − 1)`` from RGB, or for a two-channel target (BC5, EAC RG11) ``x, y`` from
R, G and ``z = sqrt(max(0, 1 − x² − y²))`` as a shader reading such a map must; the angle
between the two unit normals per texel, degrees (p50, p95, max). As codes: the mean and max
|Δ| of the stored channels (R, G for two-channel targets, else R, G, B), for maps that are not
normal maps (roughness) where an angle means nothing.
"""

from __future__ import annotations

import numpy as np

from surfmaps.files import ktx2, limits
from surfmaps.render import gpu_blocks
from surfmaps.render.context import get_context, renderer_name

TARGETS = ("bc7", "bc5", "astc_4x4", "etc2", "eac_rg11")
"""The block targets decoded (RGBA8 is the reference; its own error is ``unit_length_error``
in ``ktx2.describe``). "etc2" is RGBA8 ETC2 EAC; "eac_rg11" is ETC2 EAC RG11 (two channels),
which opengl-basisu's public ``Target`` does not list (``ktx2.TRANSCODE_TARGETS``)."""

LABELS = {"bc7": "BC7", "bc5": "BC5", "astc_4x4": "ASTC 4x4", "etc2": "ETC2 RGBA",
          "eac_rg11": "EAC RG11"}


def as_normals(rgba: np.ndarray, two_channel: bool) -> np.ndarray:
    """Unit normals (h, w, 3) float64 from (h, w, ≥3) uint8 codes: ``2c/255 − 1`` per channel;
    two_channel: x, y from R, G and z = sqrt(max(0, 1 − x² − y²)). A zero vector (only codes
    that are not a normal map give one) becomes (0, 0, 1) rather than NaN."""
    vec = rgba[..., :3].astype(np.float64) * (2.0 / 255.0) - 1.0
    if two_channel:
        vec[..., 2] = np.sqrt(np.clip(1.0 - vec[..., 0] ** 2 - vec[..., 1] ** 2, 0.0, 1.0))
    length = np.linalg.norm(vec, axis=-1, keepdims=True)
    flat = np.zeros_like(vec)
    flat[..., 2] = 1.0
    return np.where(length > 1e-12, vec / np.maximum(length, 1e-12), flat)


def compare(decoded: np.ndarray, reference: np.ndarray, two_channel: bool) -> dict:
    """Angle (degrees: p50, p95, max) between the normals of ``decoded`` and ``reference``
    ((h, w, 4) uint8 each, ``as_normals``), and the mean / max |Δcode| of the stored channels."""
    a, b = as_normals(decoded, two_channel), as_normals(reference, False)
    angle = np.degrees(np.arccos(np.clip(np.sum(a * b, axis=-1), -1.0, 1.0)))
    stored = 2 if two_channel else 3
    delta = np.abs(decoded[..., :stored].astype(np.int32) - reference[..., :stored])
    return {"p50_deg": float(np.percentile(angle, 50)), "p95_deg": float(np.percentile(angle, 95)),
            "max_deg": float(angle.max()), "code_mean": float(delta.mean()),
            "code_max": int(delta.max())}


def gpu_view(path, description: dict, *,
             max_pixels: int | None = limits.DEFAULT_MAX_PIXELS) -> dict:
    """Per level and per target of TARGETS, ``compare`` of the driver's decode with the RGBA8
    transcode, for the KTX2 file at ``path`` that ``ktx2.describe`` gave ``description``.

    Returns {"decoder": GL_RENDERER, "targets": {name: None or why the driver lacks it},
    "levels": [{target: compare(...) or None}, ...]}. Raises RenderUnavailableError when there
    is no OpenGL context; EncoderUnavailableError without opengl-basisu.
    """
    ctx = get_context()
    data = ktx2.read_file(path)
    missing = {name: None if gpu_blocks.supported(name, ctx) else
               f"the driver lacks {' / '.join(gpu_blocks.FORMATS[name].extensions)}"
               for name in TARGETS}
    levels = []
    for level in description["levels"]:
        i, width, height = level["level"], level["width"], level["height"]
        reference = ktx2.transcode(data, i, "rgba8", name=path, max_pixels=max_pixels)
        row = {}
        for name in TARGETS:
            if missing[name]:
                row[name] = None
                continue
            blocks = ktx2.transcode(data, i, name, name=path, max_pixels=max_pixels)
            decoded = gpu_blocks.decode(blocks, width, height, name)
            row[name] = compare(decoded, reference, gpu_blocks.FORMATS[name].channels == "rg")
        levels.append(row)
    return {"decoder": renderer_name(ctx), "targets": missing, "levels": levels}
