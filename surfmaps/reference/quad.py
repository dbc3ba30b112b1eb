"""The CPU reference picture of the flat preview quad, in closed form (float64).

The quad lies in z = 0 with x, y in [−s, s], uv = ((x/s + 1)/2, (y/s + 1)/2), normal +z and
tangent +x (w = +1), so tangent space is world space. Each pixel's ray leaves the eye through
the pixel centre (OpenGL rasterises at centres) and meets the plane at a known point: its uv,
position and view vector need no rasteriser. The parallax method (surfmaps.reference.parallax)
shifts the uv, the shading (surfmaps.reference.shading) lights the result.

The camera is rebuilt here from its fields (position, target, up, vertical fov) rather than
from the renderer's matrices, so the two implementations check each other.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from surfmaps.errors import InputError
from surfmaps.material.records import PARALLAX_METHODS, Camera, Material, PointLight
from surfmaps.material.surface import base_color_linear
from surfmaps.reference import methods
from surfmaps.reference._common import decode_normal
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.reference.shading import shade

#: Background of colour images (alpha 0) and of study images (fetches −1), as the renderer's.
BACKGROUND = (0.0, 0.0, 0.0, 0.0)
STUDY_BACKGROUND = (0.0, 0.0, 0.0, -1.0)


@dataclass
class QuadView:
    """Per-pixel closed-form hit of the flat quad: covered (H, W) bool; uv (n, 2), position
    (n, 3), view (n, 3) unit toward the eye, for the n covered pixels in row-major order."""

    covered: np.ndarray
    uv: np.ndarray
    position: np.ndarray
    view: np.ndarray


@dataclass
class ReferenceResult:
    """image (H, W, 4) float32 like RenderResult.image (colour + coverage alpha, or study
    (u', v', depth, fetches)); covered (H, W) bool; uv/depth/fetches per covered pixel."""

    image: np.ndarray
    covered: np.ndarray
    uv: np.ndarray
    depth: np.ndarray
    fetches: np.ndarray
    #: (n,) bool per kept pixel: the exact first hit (maxmip); None for the other methods.
    converged: np.ndarray | None = None


def pixel_rays(camera: Camera, size) -> tuple[np.ndarray, np.ndarray]:
    """(eye (3,), directions (H, W, 3) unit) through the pixel centres, row 0 = top."""
    width, height = int(size[0]), int(size[1])
    eye = np.asarray(camera.position, dtype=np.float64)
    forward = np.asarray(camera.target, dtype=np.float64) - eye
    forward /= np.linalg.norm(forward)
    up = np.asarray(camera.up, dtype=np.float64)
    up = up - forward * np.dot(up, forward)
    if np.linalg.norm(up) < 1e-12:
        up = np.cross(np.cross(forward, [1.0, 0.0, 0.0] if abs(forward[0]) < 0.9
                               else [0.0, 1.0, 0.0]), forward)
    up /= np.linalg.norm(up)
    right = np.cross(forward, up)
    half = math.tan(math.radians(camera.fov_deg) / 2)
    x = ((np.arange(width) + 0.5) / width * 2 - 1) * half * width / height
    y = (1 - (np.arange(height) + 0.5) / height * 2) * half
    directions = (forward[None, None, :] + x[None, :, None] * right[None, None, :]
                  + y[:, None, None] * up[None, None, :])
    directions /= np.linalg.norm(directions, axis=2, keepdims=True)
    return eye, directions


def quad_view(camera: Camera, size, half_size: float = 1.0) -> QuadView:
    """Intersect every pixel ray with the quad (see module doc)."""
    eye, directions = pixel_rays(camera, size)
    dz = directions[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(np.abs(dz) > 1e-15, -eye[2] / dz, -1.0)
    points = eye + t[..., None] * directions
    covered = (t > 0) & (np.abs(points[..., 0]) <= half_size) & (np.abs(points[..., 1]) <= half_size)
    position = points[covered]
    uv = (position[:, :2] / half_size + 1.0) / 2.0
    view = eye - position
    view /= np.linalg.norm(view, axis=1, keepdims=True)
    return QuadView(covered=covered, uv=uv, position=position, view=view)


@dataclass
class TracedRays:
    """The parallax step of the reference for n rays: uv (n, 2) shifted uv, depth (n,),
    fetches (n,) int (a discarded ray's final fetch not counted), keep (n,) bool (False: the
    silhouette test discards it), surface (n, 4) texel at uv, sampler the SurfaceSampler."""

    uv: np.ndarray
    depth: np.ndarray
    fetches: np.ndarray
    keep: np.ndarray
    surface: np.ndarray
    sampler: SurfaceSampler
    #: (n,) bool: the exact first hit (ParallaxResult.converged); None for methods that make
    #: no exactness claim.
    converged: np.ndarray | None = None


def trace_rays(material: Material, uv, view, surface_map: np.ndarray, *,
               bounds=None, gpu_coordinates: bool = False,
               unorm8_filter: bool = False) -> TracedRays:
    """The material's parallax method (surfmaps.reference.parallax) for rays entering at uv
    (n, 2) with tangent-space unit view vectors (n, 3) toward the eye, then the silhouette test
    (bounds (u_min, u_max, v_min, v_max), default (0, 1, 0, 1)) when the material asks for it.

    The study feeds it the closed-form rays of ``quad_view`` or the GPU's own float32 inputs
    (``RenderResult.study_entry_uv`` / ``study_view``), sampling with float32 texel
    coordinates (``gpu_coordinates``) and, for an 8-bit texture, llvmpipe's fixed-point filter
    (``unorm8_filter``; surfmaps.reference.sampling). Raises ValueError without a map,
    InputError for NaN/Inf in uv or view, NonFiniteError for NaN/Inf texels."""
    method = material.method
    if surface_map is None:
        raise ValueError(f"{material.name}: method {method} needs a surface map")
    uv = np.asarray(uv, dtype=np.float64)
    view = np.asarray(view, dtype=np.float64)
    require_finite(uv, "entry uv", material.name)
    require_finite(view, "view vectors", material.name)
    repeat = getattr(material, "edges", "wrap") != "clamp"
    sampler = SurfaceSampler(surface_map, repeat=repeat, gpu_coordinates=gpu_coordinates,
                             unorm8_filter=unorm8_filter)
    result = methods.METHOD_FUNCTIONS[method](uv, view, sampler, material)
    shifted, fetches = result.uv, result.fetches.copy()
    keep = np.ones(len(uv), dtype=bool)
    if material.silhouettes and method in PARALLAX_METHODS:
        b = (0.0, 1.0, 0.0, 1.0) if bounds is None else bounds
        keep = ((shifted[:, 0] >= b[0]) & (shifted[:, 0] <= b[1]) & (shifted[:, 1] >= b[2])
                & (shifted[:, 1] <= b[3]))
        # A discarded fragment never fetches its final texel.
        fetches = np.where(keep, fetches, fetches - 1)
    return TracedRays(uv=shifted, depth=result.depth, fetches=fetches, keep=keep,
                      surface=result.surface, sampler=sampler, converged=result.converged)


def require_finite(values: np.ndarray, what: str, name: str) -> None:
    """Raise InputError naming ``what`` when ``values`` holds NaN or Inf (a NaN direction has
    no defined ray: it would index the pyramid or the texture with garbage)."""
    bad = ~np.isfinite(np.asarray(values, dtype=np.float64))
    if bad.any():
        rows = int(bad.reshape(len(bad), -1).any(axis=1).sum()) if bad.ndim else 1
        raise InputError(f"{name}: {what} hold NaN or Inf ({rows} of {max(len(bad), 1)} "
                         f"rows); refused")


def render_reference(material: Material, lights=None, camera: Camera | None = None, *,
                     surface_map: np.ndarray | None = None, size=(256, 256),
                     study: bool = False, lighting: str | None = None, bounds=None,
                     base_color_map: np.ndarray | None = None,
                     half_size: float = 1.0) -> ReferenceResult:
    """The picture ``surfmaps.render.preview.render(flat_quad(), ...)`` should produce.

    Same arguments as the renderer (surface_map (H, W, 3|4) in [0, 1], row 0 = top, OpenGL
    convention; base_color_map sRGB-encoded texels, decoded here). lighting: "phong" /
    "blinn_phong" (default as plan.needs: phong for the
    phong method, else Blinn-Phong). bounds: silhouette (u_min, u_max, v_min, v_max), default
    (0, 1, 0, 1). Returns a ReferenceResult (float64 maths, float32 image).
    """
    lights = list(lights) if lights else [PointLight()]
    for light in lights:
        require_finite(np.asarray(light.position, dtype=np.float64).reshape(1, -1),
                       "light position", material.name)
    if camera is None:
        camera = Camera(position=(0.0, 0.0, 2.5))
    width, height = int(size[0]), int(size[1])
    hit = quad_view(camera, (width, height), half_size)
    n = len(hit.uv)
    normal_z = np.tile([0.0, 0.0, 1.0], (n, 1))
    method = material.method
    lighting = lighting or ("phong" if method == "phong" else "blinn_phong")
    converged = None
    if method in methods.METHOD_FUNCTIONS:
        traced = trace_rays(material, hit.uv, hit.view, surface_map, bounds=bounds)
        uv, depth, fetches, keep = traced.uv, traced.depth, traced.fetches, traced.keep
        converged = traced.converged
        sampler, surface = traced.sampler, traced.surface
        normal = decode_normal(surface)
    else:
        keep = np.ones(n, dtype=bool)
        sampler = None
        uv, depth, fetches = hit.uv, np.zeros(n), np.zeros(n, dtype=np.int64)
        normal = normal_z
        surface = None

    shadow = None
    if material.shadows and method in PARALLAX_METHODS:
        def shadow(_index, L, lit):
            factor = np.ones(n)
            todo = np.nonzero(lit & keep)[0]
            # maxmip: its disc light traced through the pyramid; the others: the thesis'
            factor[todo] = methods.shadow_function(method)(uv[todo], surface[todo, 3], L[todo],
                                                           sampler, material, fetches, todo)
            return factor

    base = None
    if base_color_map is not None and material.base_color_map:
        # sRGB-decoded per texel, then filtered: what the preview's GL_SRGB8_ALPHA8 texture
        # does (docs/colour.md)
        base = SurfaceSampler(base_color_linear(base_color_map),
                              repeat=getattr(material, "edges", "wrap") != "clamp").sample(uv)
    color = shade(hit.position, normal, normal_z, hit.view, material, lights,
                  specular=lighting, base_color=base, shadow=shadow)

    covered = hit.covered.copy()
    rows, cols = np.nonzero(hit.covered)
    covered[rows[~keep], cols[~keep]] = False
    image = np.empty((height, width, 4), dtype=np.float32)
    image[:] = STUDY_BACKGROUND if study else BACKGROUND
    r, c = rows[keep], cols[keep]
    if study:
        image[r, c, 0:2] = uv[keep]
        image[r, c, 2] = depth[keep]
        image[r, c, 3] = fetches[keep]
    else:
        image[r, c, :3] = color[keep]
        image[r, c, 3] = 1.0
    return ReferenceResult(image=image, covered=covered, uv=uv[keep], depth=depth[keep],
                           fetches=fetches[keep],
                           converged=None if converged is None else converged[keep])
