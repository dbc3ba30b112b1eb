"""Every mip level of every texture as three.js puts it on the GPU, read back from headless
Chromium (the page's "textures" job, viewers/three/src/app.js).

The page loads each asset with GLTFLoader and KTX2Loader (a glTF's textures, KHR_texture_basisu
included: the KTX2 source where the extension is supported, else the PNG/JPEG fallback) or with
KTX2Loader alone (a bare ``.ktx2`` file). For each texture it reports what three.js made (a
CompressedTexture or not, its format: the transcode target KTX2Loader chose for this WebGL
context, its colour space, every level's size), then draws each level into an RGBA8 target of
that level's size with ``textureLod(tex, uv, level)`` at texel centres and NEAREST filtering,
and reads it back: what the GPU holds at that level, as 8-bit codes.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from surfmaps.errors import MissingInputError, RenderUnavailableError, UsageError
from surfmaps.render import browser

#: The MIME type three.js' GLTFLoader records for a texture it read from a KTX2 image.
KTX2_MIME = "image/ktx2"


@dataclass
class ThreeTexture:
    """One texture of an asset as three.js loaded it.

    asset: the file; index: its glTF texture index (0 for a bare .ktx2); loaded: False when
    three.js made no texture (then nothing else is filled in); compressed: a CompressedTexture;
    format, type: three.js' constant names (``KTX2Loader.EngineFormat`` / ``EngineType``:
    "RGBA_BPTC_Format", "RGBAFormat", ...); color_space: three.js' ("srgb-linear", "srgb", or
    "" for none); mime_type: the image it came from ("image/ktx2", "image/png", ...); levels:
    one (h, w, 4) uint8 array per mip level, the level as the GPU samples it, row 0 = the
    texture's first stored row (the image's top: three.js flips neither glTF images nor KTX2).
    """

    asset: str
    index: int
    loaded: bool
    compressed: bool = False
    format: str = ""
    type: str = ""
    color_space: str = ""
    mime_type: str | None = None
    name: str = ""
    levels: list = field(default_factory=list)

    @property
    def from_ktx2(self) -> bool:
        """Whether three.js used the KTX2 image (not a PNG/JPEG fallback)."""
        return self.mime_type == KTX2_MIME

    @property
    def sizes(self) -> list[tuple[int, int]]:
        """(width, height) of each level."""
        return [(level.shape[1], level.shape[0]) for level in self.levels]


def textures_job(paths) -> dict:
    """The page's job.json for the "textures" mode over ``paths`` (one folder: the server
    serves the first path's folder)."""
    return {"mode": "textures", "size": [16, 16],
            "assets": ["asset/" + os.path.basename(os.fspath(p)) for p in paths]}


def three_textures(paths, *, timeout: float = browser.DEFAULT_TIMEOUT):
    """([[ThreeTexture] per path], PageResult): every texture of each glTF/.glb or bare .ktx2
    in ``paths`` through three.js in one headless Chromium run. The paths must share a folder
    (UsageError otherwise; MissingInputError for a missing one). The PageResult's summary holds
    ``ktx2_support`` (KTX2Loader's detected targets) and ``compressed_extensions`` (the WebGL
    context's); its logs the page's console warnings and errors. RenderUnavailableError (exit
    code 3) without Chromium, or when the page fails (its error in the message)."""
    paths = [os.path.abspath(os.fspath(p)) for p in paths]
    if not paths:
        raise UsageError("no assets to load")
    for path in paths:
        if not os.path.isfile(path):
            raise MissingInputError("no such file", path=path)
    if len({os.path.dirname(p) for p in paths}) != 1:
        raise UsageError("the assets of one three.js run must share a folder: "
                         + ", ".join(paths))
    result = browser.run_headless(paths[0], textures_job(paths), timeout=timeout)
    if not result.summary.get("ok"):
        raise RenderUnavailableError(f"{paths[0]}: the three.js viewer failed: "
                                     f"{result.summary.get('error', 'no result')}")
    out = []
    for a, (path, asset) in enumerate(zip(paths, result.summary["assets"])):
        records = []
        for r in asset["textures"]:
            if not r["loaded"]:
                records.append(ThreeTexture(path, r["index"], False))
                continue
            levels = [np.frombuffer(result.data[f"a{a}_t{r['index']}_l{i}"], dtype=np.uint8)
                      .reshape(h, w, 4).copy() for i, (w, h) in enumerate(r["levels"])]
            records.append(ThreeTexture(path, r["index"], True, r["compressed"], r["format"],
                                        r["type"], r["colorSpace"] or "", r["mimeType"],
                                        r["name"] or "", levels))
        out.append(records)
    return out, result


def three_texture_levels(path, *, timeout: float = browser.DEFAULT_TIMEOUT
                         ) -> list[ThreeTexture]:
    """[ThreeTexture] of one glTF/.glb (every entry of its ``textures``, in order) or bare
    .ktx2 file (one), each level as the GPU holds it (``three_textures``)."""
    return three_textures([path], timeout=timeout)[0][0]
