"""The study on the GLSL shaders' study mode, side by side with the CPU reference.

The flat preview quad is drawn from ``camera_for_view(elevation, azimuth)`` by
``surfmaps.render.preview.render(..., study=True)`` into an RGBA32F target holding
(u', v', ray depth, fetches) per pixel, with the surface map uploaded as RGBA32F (R32F-exact
heights). The same pixels' rays in closed form (``surfmaps.reference.quad.quad_view``) give the
exact ground truth and the CPU reference's answer (``render_reference(study=True)``), so one
row says how far the GPU is from the truth, how far from the reference and what a frame costs
(median of ``frames`` colour frames after a warm-up).

GPU against the reference is measured twice:

- **same inputs** (the gate: fetch counts equal on ≥ 99.9 % of pixels, UV difference p99
  ≤ 1e-3 texel): the reference traces from the entry uv and tangent-space view each fragment
  actually had (the study mode's extra attachments, float32), sampling with float32 texel
  coordinates as the GPU forms them, so the comparison is of the two traversals alone;
- **closed form**: the reference traces the pixel's exact ray (``quad_view``, float64). The
  difference adds the rasteriser's float32 interpolation of uv and view, which grazing views
  amplify by 1/V.z (a 1e-7 relative error of V.z moves the end of a 700-texel run by 7e-5
  texel, and the walls' unit jump per texel turns that into whole fetches). The row keeps
  these numbers and the input differences themselves, so the two causes stay apart.

Only pixels both rasterisations cover are compared (edge pixels may differ by a sample).
Requires an OpenGL 3.3 context (RenderUnavailableError otherwise).
"""

from __future__ import annotations

import numpy as np

from surfmaps.mesh import primitives
from surfmaps.reference.quad import quad_view, render_reference, trace_rays
from surfmaps.render import camera as camera_module
from surfmaps.render import preview
from surfmaps.render.context import get_context, renderer_name
from surfmaps.select import ground_truth as gt
from surfmaps.select import metrics
from surfmaps.select.measure import surface_map


def pixel_agreement(uv_a, fetches_a, uv_b, fetches_b, shape) -> tuple[np.ndarray, np.ndarray]:
    """Per ray of two answers (uv (n, 2), fetches (n,)) on a map of ``shape`` (H, W): fetch
    counts equal (n,) bool and the texel distance between the final uvs (n,)."""
    return (np.asarray(fetches_a) == np.asarray(fetches_b),
            metrics.texel_distance(uv_a, uv_b, shape))


def agreement(equal: np.ndarray, diff: np.ndarray) -> dict:
    """fetch_equal_rate (share of rays with equal fetch counts) and uv_diff_texels
    (metrics.summary of the uv distances) of ``pixel_agreement``'s arrays."""
    return {"fetch_equal_rate": float(equal.mean()) if len(equal) else 1.0,
            "uv_diff_texels": metrics.summary(diff)}


def nudge_float32(values: np.ndarray, seed: int) -> np.ndarray:
    """``values`` (float32-representable) moved by one float32 ulp up or down at random per
    component (fixed seed): an input perturbation of the size float32 rounding makes."""
    v = np.asarray(values, dtype=np.float32)
    up = np.random.default_rng(seed).random(v.shape) < 0.5
    moved = np.where(up, np.nextafter(v, np.float32(np.inf)),
                     np.nextafter(v, np.float32(-np.inf)))
    return moved.astype(np.float64)


def measure(height: np.ndarray, scale: float, configs, views, *, size=(128, 128),
            frames: int = 5, ctx=None, pooled: dict | None = None,
            height_bits: int = 32) -> tuple[str, list[dict]]:
    """GLSL study-mode rows for ``configs`` (surfmaps.select.measure.MethodConfig) × ``views`` ((elevation,
    azimuth) degrees) on ``height`` (H, W) at relief depth ``scale``; image ``size`` (w, h).

    Returns (GL_RENDERER, rows); each row: elevation_deg, azimuth_deg, label, method,
    pixels, frame_ms, gl (view_metrics of the GPU result against the truth), cpu (the same
    for the reference), fetch_equal_rate and uv_diff_texels (GPU against the reference traced
    from the GPU's own inputs: the gate), closed_form (the same two against the closed-form
    reference, plus input_uv_diff_texels and input_view_diff: the GPU's float32 inputs
    against the exact ones), reference_sensitivity (the same two for the reference against
    itself with its inputs nudged by one float32 ulp: how ill-conditioned the method is
    there), gl_nonfinite (NaN/Inf anywhere in the GPU's study image). A configuration the
    renderer cannot draw (any exception, e.g. a method without a shader yet) gives a row with
    "error" instead of the measurements.

    pooled: a dict to fill with ``pooled_gate`` per configuration label, over the pixels of
    every view (the issue's gate counts pixels; a 1° view covers only a few hundred).

    height_bits: 32 uploads the surface map as RGBA32F (R32F-exact heights: the gates' case);
    16 or 8 rounds it to codes/(2^bits − 1) and uploads a normalised integer texture, as a
    baked PNG is sampled; the reference and the truth then use the same rounded map (and on
    llvmpipe at 8 bits the same-input reference filters as llvmpipe does: its 8.8 fixed-point
    path, ``SurfaceSampler(unorm8_filter=True)``; the closed-form reference stays float).
    """
    ctx = ctx or get_context()
    surface = surface_map(height, scale)
    surface_bits = None
    if height_bits != 32:
        if height_bits not in (8, 16):
            raise ValueError(f"height_bits must be 32, 16 or 8, not {height_bits!r}")
        top = float(2 ** height_bits - 1)
        surface = np.rint(np.clip(surface, 0.0, 1.0) * top) / top
        height = surface[..., 3]
        surface_bits = height_bits
    # llvmpipe filters 8-bit textures in 8.8 fixed point: the same-input reference models it
    unorm8 = height_bits == 8 and "llvmpipe" in renderer_name(ctx).lower()
    mesh = primitives.flat_quad()
    rows = []
    pixels = {}  # label -> [(fetches equal (n,), uv diff (n,))] over the views
    for elevation, azimuth in views:
        camera = camera_module.camera_for_view(elevation, azimuth)
        rays = quad_view(camera, size)
        truth_all = gt.first_hit(height, rays.uv, rays.view, scale)
        for config in configs:
            material = config.material(scale, size=height.shape[1],
                                       elevation_deg=elevation)
            try:
                gl = preview.render(mesh, material, camera=camera, surface_map=surface,
                                    size=size, study=True, frames=1, ctx=ctx,
                                    surface_bits=surface_bits)
                timed = preview.render(mesh, material, camera=camera, surface_map=surface,
                                       size=size, frames=frames, ctx=ctx,
                                       surface_bits=surface_bits)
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
            gpu_uv = gl.study_entry_uv[both].astype(np.float64)
            gpu_view = gl.study_view[both].astype(np.float64)
            same = trace_rays(material, gpu_uv, gpu_view, surface, gpu_coordinates=True,
                              unorm8_filter=unorm8)
            nudged = trace_rays(material, nudge_float32(gpu_uv, 1), nudge_float32(gpu_view, 2),
                                surface, gpu_coordinates=True, unorm8_filter=unorm8)
            sensitivity = agreement(*pixel_agreement(same.uv, same.fetches, nudged.uv,
                                                     nudged.fetches, height.shape))
            # Both sides discard by the same silhouette test; compare where both kept the ray.
            kept = same.keep
            equal, diff = pixel_agreement(g[kept, :2], g[kept, 3], same.uv[kept],
                                          same.fetches[kept], height.shape)
            row = {"elevation_deg": elevation, "azimuth_deg": azimuth, "label": config.label,
                   "method": config.method, "height_bits": height_bits,
                   "pixels": int(both.sum()),
                   "frame_ms": timed.frame_ms,
                   "gl_nonfinite": int((~np.isfinite(gl.image)).sum()),
                   # maxmip's study-mode flag (−1: a method without an exactness claim)
                   "gl_nonconverged_rate": (float((gl.study_converged[both] == 0.0).mean())
                                            if gl.study_converged is not None and both.any()
                                            else 0.0),
                   "gl": metrics.view_metrics(entry, g[:, :2], g[:, 2], truth, height.shape,
                                              fetches=g[:, 3]),
                   "cpu": metrics.view_metrics(entry, c[:, :2], c[:, 2], truth, height.shape,
                                               fetches=c[:, 3]),
                   **agreement(equal, diff),
                   "reference_sensitivity": sensitivity,
                   "closed_form": {
                       **agreement(*pixel_agreement(g[:, :2], g[:, 3], c[:, :2], c[:, 3],
                                                    height.shape)),
                       "input_uv_diff_texels": metrics.summary(
                           metrics.texel_distance(gpu_uv, entry, height.shape)),
                       "input_view_diff": metrics.summary(
                           np.linalg.norm(gpu_view - rays.view[index], axis=1))}}
            rows.append(row)
            pixels.setdefault(config.label, []).append((equal, diff))
    if pooled is not None:
        for label, parts in pixels.items():
            mine = [r for r in rows if r["label"] == label and "error" not in r]
            pooled[label] = pooled_gate(parts, mine)
    return renderer_name(ctx), rows


#: The issue's gates: fetch counts equal on at least this share of pixels, and the UV
#: difference's 99th percentile at most this many texels.
FETCH_EQUAL_GATE = 0.999
UV_P99_GATE = 1e-3


def row_meets_gate(row: dict) -> bool:
    """One view's row within both gates (GPU against the reference on the same inputs)."""
    return (row["fetch_equal_rate"] >= FETCH_EQUAL_GATE
            and row["uv_diff_texels"]["p99"] <= UV_P99_GATE)


def ill_conditioned(row: dict) -> bool:
    """The reference itself moves past the UV gate when its inputs move by one float32 ulp
    (iterative parallax on thin walls, POM's secant at grazing views on walls): no float32
    renderer can be expected within the gate there, only within that sensitivity."""
    return row["reference_sensitivity"]["uv_diff_texels"]["p99"] > UV_P99_GATE


def pooled_gate(parts, rows) -> dict:
    """Gate of one configuration over all its views: parts [(fetches equal (n,) bool, UV
    difference (n,) texels)] per view, rows the views' rows. Returns pixels,
    fetch_equal_rate, uv_diff_texels (summary), meets_gate (pooled), rows, rows_within
    (views meeting the gate on their own), rows_ill_conditioned (views outside it where the
    reference's own one-ulp sensitivity is larger than the gate) and
    rows_within_sensitivity (of those, views whose GPU difference is within it)."""
    equal = np.concatenate([p[0] for p in parts]) if parts else np.zeros(0, dtype=bool)
    diff = np.concatenate([p[1] for p in parts]) if parts else np.zeros(0)
    pooled = agreement(equal, diff)
    rate, summary = pooled["fetch_equal_rate"], pooled["uv_diff_texels"]
    outside = [r for r in rows if not row_meets_gate(r)]
    ill = [r for r in outside if ill_conditioned(r)]
    return {"pixels": int(len(equal)), "fetch_equal_rate": rate, "uv_diff_texels": summary,
            "meets_gate": rate >= FETCH_EQUAL_GATE and summary["p99"] <= UV_P99_GATE,
            "rows": len(rows), "rows_within": len(rows) - len(outside),
            "rows_ill_conditioned": len(ill),
            "rows_within_sensitivity": sum(
                r["uv_diff_texels"]["p99"]
                <= max(UV_P99_GATE, r["reference_sensitivity"]["uv_diff_texels"]["p99"])
                for r in ill)}
