"""The study on the GLSL shaders' study mode, side by side with the CPU reference.

The flat preview quad is drawn from ``camera_for_view(elevation, azimuth)`` by
``surfmaps.render.preview.render(..., study=True)`` into an RGBA32F target holding
(u', v', ray depth, fetches) per pixel, with the surface map uploaded as RGBA32F (R32F-exact
heights). The same pixels' rays in closed form (``surfmaps.reference.quad.quad_view``) give the
exact ground truth and the CPU reference's answer (``render_reference(study=True)``), so one
row says how far the GPU is from the truth, how far from the reference (fetch counts equal on
what share of pixels, UV difference p99 in texels: the issue's gates are ≥ 99.9 % and
≤ 1e-3 texel) and what a frame costs (median of ``frames`` colour frames after a warm-up).

Only pixels both rasterisations cover are compared (edge pixels may differ by a sample).
Requires an OpenGL 3.3 context (RenderUnavailableError otherwise).
"""

from __future__ import annotations

import numpy as np

from surfmaps.study import ground_truth as gt
from surfmaps.study import metrics


def measure(height: np.ndarray, scale: float, configs, views, *, size=(128, 128),
            frames: int = 5, ctx=None) -> tuple[str, list[dict]]:
    """GLSL study-mode rows for ``configs`` (runner.MethodConfig) × ``views`` ((elevation,
    azimuth) degrees) on ``height`` (H, W) at relief depth ``scale``; image ``size`` (w, h).

    Returns (GL_RENDERER, rows); each row: elevation_deg, azimuth_deg, label, method,
    pixels, frame_ms, gl (view_metrics of the GPU result against the truth), cpu (the same
    for the reference), fetch_equal_rate, uv_diff_texels (summary of |GPU − CPU|),
    gl_nonfinite (NaN/Inf anywhere in the GPU's study image). A configuration the renderer
    cannot draw (any exception, e.g. a method without a shader yet) gives a row with "error"
    instead of the measurements.
    """
    from surfmaps.reference.quad import quad_view, render_reference
    from surfmaps.render import camera as camera_module
    from surfmaps.render import preview
    from surfmaps.render.context import get_context, renderer_name
    from surfmaps.study.runner import surface_map

    ctx = ctx or get_context()
    surface = surface_map(height, scale)
    mesh = preview.flat_quad()
    rows = []
    for elevation, azimuth in views:
        camera = camera_module.camera_for_view(elevation, azimuth)
        rays = quad_view(camera, size)
        truth_all = gt.first_hit(height, rays.uv, rays.view, scale)
        for config in configs:
            material = config.material(scale, size=height.shape[1],
                                       elevation_deg=elevation)
            try:
                gl = preview.render(mesh, material, camera=camera, surface_map=surface,
                                    size=size, study=True, frames=1, ctx=ctx)
                timed = preview.render(mesh, material, camera=camera, surface_map=surface,
                                       size=size, frames=frames, ctx=ctx)
            except Exception as error:  # noqa: BLE001 - report, never lose the CPU rows
                # A method the shaders do not have yet (SurfmapsError), or a renderer being
                # changed under the study: the row says so and the run goes on.
                rows.append({"elevation_deg": elevation, "azimuth_deg": azimuth,
                             "label": config.label, "method": config.method,
                             "error": f"{type(error).__name__}: {error}"})
                continue
            cpu = render_reference(material, camera=camera, surface_map=surface, size=size,
                                   study=True)
            both = gl.coverage & cpu.covered & rays.covered
            # Position of each covered pixel in the closed-form (row-major) ray list.
            order = np.full(rays.covered.shape, -1, dtype=np.int64)
            order[rays.covered] = np.arange(int(rays.covered.sum()))
            index = order[both]
            truth = gt.ViewHit(uv=truth_all.uv[index], depth=truth_all.depth[index],
                               height=truth_all.height[index],
                               exit_depth=truth_all.exit_depth[index],
                               valid=truth_all.valid[index], cells=truth_all.cells[index],
                               step_uv=truth_all.step_uv[index])
            entry = rays.uv[index]
            g = gl.image[both].astype(np.float64)
            c = cpu.image[both].astype(np.float64)
            row = {"elevation_deg": elevation, "azimuth_deg": azimuth, "label": config.label,
                   "method": config.method, "pixels": int(both.sum()),
                   "frame_ms": timed.frame_ms,
                   "gl_nonfinite": int((~np.isfinite(gl.image)).sum()),
                   "gl": metrics.view_metrics(entry, g[:, :2], g[:, 2], truth, height.shape,
                                              fetches=g[:, 3]),
                   "cpu": metrics.view_metrics(entry, c[:, :2], c[:, 2], truth, height.shape,
                                               fetches=c[:, 3]),
                   "fetch_equal_rate": float((g[:, 3] == c[:, 3]).mean()) if len(g) else 1.0,
                   "uv_diff_texels": metrics.summary(
                       metrics.texel_distance(g[:, :2], c[:, :2], height.shape))}
            rows.append(row)
    return renderer_name(ctx), rows
