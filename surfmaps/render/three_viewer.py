"""A glTF asset through the three.js plugin in headless Chromium: the picture and the study
outputs, framed and lit as the GLSL preview frames and lights it.

The page (viewers/three/src/app.js, bundled as surfmaps/render/three/viewer.js) loads the
asset with GLTFLoader and the SURFMAPS_parallax plugin, under a root node whose matrix takes
glTF's y-up frame into surfmaps' z-up preview world exactly as ``asset_preview.load_gltf_asset``
placed the parts, so ``asset_preview.asset_camera`` and its lights apply unchanged.
``preview_three`` returns the colour picture and the frame time; ``study_three`` the plugin's
debug outputs per view (traced uv, depth, fetches; entry uv and part; tangent-space view) and
the surface texels WebGL holds for each patched material.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from surfmaps.errors import RenderUnavailableError, UsageError
from surfmaps.mesh import meshes
from surfmaps.render import asset_preview, browser


@dataclass
class ThreeStudy:
    """One view of the plugin's debug outputs, each (H, W, 4) float32 with row 0 = top:
    trace (u', v' (v up), depth, fetches), entry (u, v (v up), converged, −part id; ≥ 0 =
    background or a material without the extension), view (tangent-space view, 1), map (the
    base colour map's uv as the trace moved it, v down as three.js samples it; 0 without)."""

    view: tuple[float, float]
    trace: np.ndarray
    entry: np.ndarray
    view_t: np.ndarray
    map_uv: np.ndarray


@dataclass
class ThreeRecord:
    """A material the plugin patched: part id, glTF material index and name, method, the
    primitive's uvBounds (glTF convention) or None, and its surface texels as WebGL holds them
    ((H, W, 4) float32 in [0, 1], row 0 = the image's top, as surfmaps' surface maps)."""

    part: int
    material: int
    name: str
    method: str
    bounds: list | None
    surface: np.ndarray


def world_matrix(path: str, asset: asset_preview.Asset) -> np.ndarray:
    """(4, 4): glTF's scene frame -> the preview world of ``asset`` (its parts' common fit and
    turn: part model = world @ node matrix)."""
    placed = meshes.load_placed(path, require_uvs=False)
    if not placed or not asset.parts:
        raise UsageError(f"{path}: nothing to draw")
    return asset.parts[0].model @ np.linalg.inv(placed[0].matrix)


def job(path: str, asset: asset_preview.Asset, mode: str, *, size=(512, 512), views=(None,),
        lights=None, frames: int = 5, plugin: bool = True) -> dict:
    """The page's job.json (viewers/three/src/app.js) for ``asset`` loaded from ``path``:
    one camera per view (``asset_preview.asset_camera``), the lights (default: the asset's,
    else ``asset_preview.default_lights``); plugin False loads it with GLTFLoader alone."""
    lights = lights or asset.lights or asset_preview.default_lights()
    cameras = []
    for view in views:
        camera = asset_preview.asset_camera(asset, view, size)
        cameras.append({"position": list(camera.position), "target": list(camera.target),
                        "up": list(camera.up), "fov_deg": camera.fov_deg})
    return {"mode": mode, "size": [int(size[0]), int(size[1])],
            "world": world_matrix(path, asset).ravel().tolist(), "cameras": cameras,
            "lights": [{"position": list(light.position), "diffuse": list(light.diffuse),
                        "ambient": list(light.ambient)} for light in lights],
            "frames": int(frames), "plugin": bool(plugin)}


def _checked(path: str, result: browser.PageResult) -> browser.PageResult:
    if not result.summary.get("ok"):
        raise RenderUnavailableError(f"{path}: the three.js viewer failed: "
                                     f"{result.summary.get('error', 'no result')}")
    return result


def _floats(data: bytes, width: int, height: int) -> np.ndarray:
    """A WebGL float read-back (rows bottom first) as (H, W, 4) float32, row 0 = top."""
    return np.frombuffer(data, dtype=np.float32).reshape(height, width, 4)[::-1].copy()


def preview_three(path: str, *, view=None, lights=None, size=(512, 512), frames: int = 5,
                  policy=None, plugin: bool = True, timeout: float = browser.DEFAULT_TIMEOUT):
    """(image (H, W, 4) float32 in [0, 1]: RGB as displayed (sRGB codes / 255), alpha 1 where
    the asset covers the pixel, else 0; PageResult) of
    the asset at ``view`` (None: ``asset_camera``'s default). policy: which files the asset
    may refer to (surfmaps.files.resources; checked as the asset is read here); plugin False:
    GLTFLoader alone, for comparison."""
    asset = asset_preview.load_gltf_asset(path, policy=policy)
    result = _checked(path, browser.run_headless(
        path, job(path, asset, "preview", size=size, views=(view,), lights=lights,
                  frames=frames, plugin=plugin), timeout=timeout))
    width, height = int(size[0]), int(size[1])
    codes = np.frombuffer(result.data["colour"], dtype=np.uint8).reshape(height, width, 4)
    return codes[::-1].astype(np.float32) / 255.0, result


def study_three(path: str, asset: asset_preview.Asset, views, *, size=(128, 128),
                timeout: float = browser.DEFAULT_TIMEOUT):
    """([ThreeStudy per view], [ThreeRecord], PageResult): the plugin's debug outputs of the
    whole asset at each (elevation, azimuth) view, its surface maps sampled at level 0."""
    result = _checked(path, browser.run_headless(
        path, job(path, asset, "validate", size=size, views=views), timeout=timeout))
    width, height = int(size[0]), int(size[1])
    studies = [ThreeStudy(view=tuple(view),
                          trace=_floats(result.data[f"view{i}_pass1"], width, height),
                          entry=_floats(result.data[f"view{i}_pass2"], width, height),
                          view_t=_floats(result.data[f"view{i}_pass3"], width, height),
                          map_uv=_floats(result.data[f"view{i}_pass4"], width, height))
               for i, view in enumerate(views)]
    records = [ThreeRecord(part=r["part"], material=r["material"], name=r["name"],
                           method=r["method"], bounds=r["bounds"],
                           surface=_floats(result.data[f"surface{r['part']}"], r["width"],
                                           r["height"])[::-1].copy())
               for r in result.summary["records"]]
    return studies, records, result
