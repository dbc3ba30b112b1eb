"""Whole-asset validation: each traceable part of an asset, as placed and seen in the asset's
own picture, against the CPU reference traced from the GPU's own ray inputs.

For every part (mesh node × primitive) whose method the reference traces
(``surfmaps.reference.methods.METHOD_FUNCTIONS``: the normal-mapped methods) the part alone is
drawn in study mode (``render.preview.render_parts(study=True)``) from the asset's camera at
each view: per covered pixel the final uv, ray depth and fetch count, plus the entry uv and
tangent-space view each fragment had (float32, its real tangent frame under its node's
matrix). ``surfmaps.reference.quad.trace_rays`` traces the same rays on the same texels with
float32 texel coordinates (``gpu_coordinates``), so the comparison is of the two traversals on
the model's real geometry, not on the preview quad. The parts are drawn without self-shadowing
(the shadow rays' fetches need the tangent-space light, which the study outputs do not hold),
and colour is not compared here (the CPU shading reference is the quad's);
``surfmaps.validate`` checks both per material.

Pass: no NaN/Inf, fetch counts equal on ``Tolerances.fetch_agreement`` of the covered pixels,
uv p99 ≤ ``Tolerances.uv_p99_texels`` (surfmaps.validate gives the reasons), and every
fragment the GPU kept kept by the reference's silhouette test (within the coverage
tolerance). A part too small to cover a pixel at a view has nothing to compare there. Parts
whose method the reference cannot trace are left to the per-material validation.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace

import numpy as np

from surfmaps.errors import ValidationFailedError
from surfmaps.gltf import attributes
from surfmaps.gltf import document as gltf_document
from surfmaps.mesh import silhouette
from surfmaps.reference.methods import METHOD_FUNCTIONS
from surfmaps.reference.quad import trace_rays
from surfmaps.render import asset_preview, preview
from surfmaps.render.context import get_context, renderer_name
from surfmaps.validate import Tolerances

#: Views of the whole-asset check: the preview's default and a low, turned one.
DEFAULT_VIEWS = (asset_preview.DEFAULT_VIEW, (8.0, -50.0))


@dataclass
class PartReport:
    """One part at one view: pixels compared, fetch agreement, uv p99/max (texels), NaN/Inf
    count, pixels the reference's silhouette test drops that the GPU kept, pass/fail."""

    part: int
    mesh: str
    material: str
    method: str
    view: tuple[float, float]
    pixels: int
    fetch_agreement: float
    uv_p99_texels: float
    uv_max_texels: float
    nonfinite: int
    kept_mismatch: float
    passed: bool
    failures: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        return asdict(self)


def check_attributes(path, *, policy=None) -> None:
    """Raise ValidationFailedError (one line: the first problem and how many more) when an
    attribute a primitive's material reads has what the Khronos glTF validator calls an error
    (``surfmaps.gltf.attributes.problems``: a missing TEXCOORD_n, a wrong accessor format, a
    non-unit NORMAL or TANGENT, a TANGENT.w that is not ±1). policy: as ``gltf_document.load``."""
    found = attributes.problems(gltf_document.load(path, policy))
    if found:
        more = f" (and {len(found) - 1} more attribute problems)" if len(found) > 1 else ""
        raise ValidationFailedError(f"{found[0]}{more}", path=path)


def traceable(part: asset_preview.AssetPart) -> bool:
    """Whether the CPU reference traces this part's method (it has a surface map)."""
    return part.material.method in METHOD_FUNCTIONS and part.surface_map is not None


def validate_asset(asset: asset_preview.Asset, *, views=DEFAULT_VIEWS, size=(128, 128),
                   tolerances: Tolerances = Tolerances(), ctx=None,
                   progress=None) -> list[PartReport]:
    """A PartReport per traceable part and view (see the module doc); views are (elevation,
    azimuth) degrees framing the whole asset (``asset_preview.asset_camera``). progress:
    called as ``progress(report, done, total)`` after each part view (a model's check takes
    a while). Raises RenderUnavailableError without an OpenGL context."""
    ctx = ctx or get_context()
    lights = asset.lights or asset_preview.default_lights()
    reports = []
    total = len(views) * sum(traceable(part) for part in asset.parts)
    for view in views:
        camera = asset_preview.asset_camera(asset, tuple(view), size)
        for index, part in enumerate(asset.parts):
            if not traceable(part):
                continue
            # the ray alone: shadow rays toward the lights (their fetches) need the light in
            # tangent space, which the study outputs do not hold; the quad check covers them
            material = replace(part.material, shadows=False)
            gl = preview.render_parts(
                [(part.mesh, material, part.model, part.surface_map, part.base_color_map)],
                camera, lights, size=size, mipmaps=False, study=True, ctx=ctx)
            reports.append(compare_study(index, replace(part, material=material), tuple(view), gl,
                                    tolerances))
            if progress is not None:
                progress(reports[-1], len(reports), total)
    return reports


def compare_study(index, part, view, gl, tolerances: Tolerances) -> PartReport:
    """``part`` (drawn alone or not: only its covered pixels count) at ``view`` against the
    reference traced from ``gl``'s own ray inputs: ``gl.image`` (H, W, 4) study output (u',
    v', depth, fetches; fetches < −0.5 = not this part), ``gl.study_entry_uv`` (H, W, 2),
    ``gl.study_view`` (H, W, 3). Also the three.js plugin's check (surfmaps.validate.viewer)."""
    covered = gl.image[..., 3] > -0.5
    nonfinite = int((~np.isfinite(gl.image[covered])).sum()
                    + (~np.isfinite(gl.study_entry_uv[covered])).sum()
                    + (~np.isfinite(gl.study_view[covered])).sum())
    surface = part.surface_map
    bounds = tuple(silhouette.uv_bounds(part.mesh).as_vec4()) if part.material.silhouettes \
        else None
    entry = np.nan_to_num(gl.study_entry_uv[covered].astype(np.float64))
    view_vectors = np.nan_to_num(gl.study_view[covered].astype(np.float64))
    traced = trace_rays(part.material, entry, view_vectors, surface, bounds=bounds,
                        gpu_coordinates=True)
    texels = np.array([surface.shape[1], surface.shape[0]], dtype=np.float64)
    gpu = np.nan_to_num(gl.image[covered].astype(np.float64), nan=1e9)
    kept = traced.keep
    uv = (np.abs(gpu[kept, :2] - traced.uv[kept]) * texels).max(axis=1) if kept.any() \
        else np.zeros(0)
    equal = gpu[kept, 3] == traced.fetches[kept]
    stats = dict(pixels=int(covered.sum()),
                 fetch_agreement=float(equal.mean()) if equal.size else 1.0,
                 uv_p99_texels=float(np.percentile(uv, 99)) if uv.size else 0.0,
                 uv_max_texels=float(uv.max()) if uv.size else 0.0,
                 kept_mismatch=float((~kept).mean()) if kept.size else 0.0)
    failures = []
    if nonfinite:
        failures.append(f"{nonfinite} NaN/Inf values in the GPU output")
    if stats["fetch_agreement"] < tolerances.fetch_agreement:
        failures.append(f"fetch counts equal on {100 * stats['fetch_agreement']:.2f} % < "
                        f"{100 * tolerances.fetch_agreement:g} %")
    if stats["uv_p99_texels"] > tolerances.uv_p99_texels:
        failures.append(f"uv p99 {stats['uv_p99_texels']:.3g} texel > "
                        f"{tolerances.uv_p99_texels:g}")
    if stats["kept_mismatch"] > tolerances.coverage_mismatch:
        failures.append(f"the reference's silhouette test drops "
                        f"{100 * stats['kept_mismatch']:.2f} % of the GPU's pixels")
    return PartReport(part=index, mesh=part.mesh.name, material=part.material.name,
                      method=part.material.method, view=view, nonfinite=nonfinite,
                      passed=not failures, failures=failures, **stats)


def renderer(ctx=None) -> str:
    """GL_RENDERER of the context the check runs on."""
    return renderer_name(ctx or get_context())
