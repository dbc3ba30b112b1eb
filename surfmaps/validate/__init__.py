"""Validate a material's GLSL preview against the independent CPU reference.

For each view (default: straight down, 45° oblique, 10° grazing; ``render.camera.STANDARD_VIEWS``)
the material is rendered on the flat preview quad twice by the GPU (colour, and study mode:
final uv, ray depth, fetch count per pixel) and once by ``surfmaps.reference`` (float64 numpy,
closed-form rays). The report holds per-pixel error statistics, the NaN/Inf count, coverage
(silhouettes discard the same pixels), fetch-count agreement, frame time, GL_RENDERER and the
driver log of a failed compile; ``passed`` says whether every view is within ``Tolerances``.

Tolerances (defaults, and why):
  colour p99 ≤ 5e-3 (linear RGB, ≈ 1.3 codes of an 8-bit PNG: invisible). Measured on llvmpipe
      with float textures: ≤ 5e-6; the margin covers GPUs that filter with 8-bit fixed-point
      bilinear weights (NVIDIA, AMD), which move sampled heights by up to 1/512 of a texel step
      and so flip a few linear-search decisions (p99 ignores those few pixels).
  colour max: not bounded (a flipped linear-search step changes one pixel by a whole step).
  uv p99 ≤ 0.01 texel of the surface map. llvmpipe: ≤ 1e-4 (float32 interpolation only);
      tests hold llvmpipe to the study's 1e-3 texel with R32F heights.
  fetch counts equal on ≥ 99 % of covered pixels (llvmpipe: 100 %; the study asks ≥ 99.9 %).
  coverage mismatch ≤ 0.5 % of the pixels covered by either (edge pixels on the quad border
      and on the silhouette line, where the GPU and reference uv straddle a bound by 1e-7).
  non-finite values: 0, always (docs/conventions.md).
  rays not converged ≤ 0.1 % of the covered pixels, on the GPU (study-mode flag) and in the
      reference, for methods that claim the exact first hit (maxmip): a walk that ran out of
      its iteration budget answers a safe but too-shallow depth
      (docs/maxmip.md, "What is guaranteed"); measured 0 on the study's fields and on issue
      14's (checkerboard, terraces, spikes, fBm) down to 0.5°.
"""

from __future__ import annotations

import os
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from surfmaps.errors import ShaderCompileError, UsageError, ValidationFailedError
from surfmaps.files import images
from surfmaps.material import surface
from surfmaps.material.records import METHODS, Material, PointLight
from surfmaps.material.surface import (
    as_float_map,
    surface_map_for_material,
)
from surfmaps.mesh import primitives, silhouette
from surfmaps.reference import quad
from surfmaps.render import camera as camera_module
from surfmaps.render import preview
from surfmaps.render.context import get_context, renderer_name

#: The light validation uses when none is given: oblique, from the left and below (-x, -y),
#: so relief shading and self-shadowing show in every view.
DEFAULT_LIGHTS = (PointLight(position=(-1.5, -1.0, 2.0)),)
DEFAULT_SIZE = (128, 128)


@dataclass(frozen=True)
class Tolerances:
    """Pass/fail limits of one view (see the module doc for the reasons).

    color_p99: 99th percentile of max-over-RGB |GPU − reference|, linear units.
    uv_p99_texels: 99th percentile of |uv_GPU − uv_ref| (max over u, v) in texels.
    fetch_agreement: least fraction of covered pixels whose fetch counts are equal.
    coverage_mismatch: most fraction of pixels covered by one side only.
    """

    color_p99: float = 5e-3
    uv_p99_texels: float = 1e-2
    fetch_agreement: float = 0.99
    coverage_mismatch: float = 5e-3
    #: most fraction of covered pixels whose exact walk (maxmip) did not converge
    nonconverged_max: float = 1e-3


@dataclass
class ViewReport:
    """Numbers of one view. Errors are over pixels both sides cover."""

    elevation_deg: float
    azimuth_deg: float
    pixels: int
    coverage_gpu: float
    coverage_reference: float
    coverage_mismatch: float
    nonfinite: int
    color_mean: float
    color_p50: float
    color_p99: float
    color_max: float
    uv_p99_texels: float
    uv_max_texels: float
    fetch_agreement: float
    fetches_min: float
    fetches_mean: float
    fetches_max: float
    frame_ms: float
    passed: bool
    failures: list[str] = field(default_factory=list)
    #: share of covered pixels not converged (maxmip; 0 for methods without the claim)
    nonconverged_gpu: float = 0.0
    nonconverged_reference: float = 0.0


@dataclass
class ValidationReport:
    """Validation of one material: per-view reports, pass/fail, renderer, timings."""

    material: str
    method: str
    renderer: str
    defines: dict
    views: list[ViewReport]
    passed: bool
    tolerances: Tolerances
    size: tuple[int, int]
    elapsed_s: float
    compile_log: str = ""
    failures: list[str] = field(default_factory=list)
    images: dict = field(default_factory=dict, repr=False)

    def as_dict(self) -> dict:
        return {"material": self.material, "method": self.method, "renderer": self.renderer,
                "defines": self.defines, "passed": self.passed, "size": list(self.size),
                "elapsed_s": self.elapsed_s, "compile_log": self.compile_log,
                "failures": self.failures, "tolerances": asdict(self.tolerances),
                "views": [asdict(view) for view in self.views]}

    def summary(self) -> str:
        """A few human lines: one per view and a verdict."""
        lines = [f"{self.material} ({self.method}) on {self.renderer}: "
                 f"{'PASS' if self.passed else 'FAIL'} in {self.elapsed_s:.2f} s"]
        for v in self.views:
            lines.append(
                f"  view {v.elevation_deg:g}°/{v.azimuth_deg:g}°: colour p99 {v.color_p99:.2e} "
                f"max {v.color_max:.2e}, uv p99 {v.uv_p99_texels:.2e} texel, fetches equal "
                f"{100 * v.fetch_agreement:.2f} % (mean {v.fetches_mean:.1f}, max "
                f"{v.fetches_max:.0f}), coverage {100 * v.coverage_gpu:.1f} % "
                f"(mismatch {100 * v.coverage_mismatch:.2f} %), NaN/Inf {v.nonfinite}, "
                f"{v.frame_ms:.1f} ms" + ("" if v.passed else f"  FAIL: {'; '.join(v.failures)}"))
        lines.extend(f"  FAIL: {failure}" for failure in self.failures)
        return "\n".join(lines)


def _percentile(values: np.ndarray, q: float) -> float:
    return float(np.percentile(values, q)) if values.size else 0.0


def compare_view(gpu_color, gpu_study, reference_color, reference_study, texture_size,
                 tolerances: Tolerances = Tolerances()) -> dict:
    """Error statistics of one view from (H, W, 4) GPU and reference images (colour with
    coverage alpha, study with fetches = −1 outside). texture_size: (width, height) of the
    surface map in texels (uv errors are reported in texels). Returns ViewReport fields."""
    covered_gpu = gpu_color[..., 3] > 0.5
    covered_ref = reference_color[..., 3] > 0.5
    both = covered_gpu & covered_ref
    either = covered_gpu | covered_ref
    nonfinite = int((~np.isfinite(gpu_color)).sum() + (~np.isfinite(gpu_study)).sum())
    color = np.abs(np.nan_to_num(gpu_color[..., :3], nan=1e9)
                   - reference_color[..., :3]).max(axis=2)[both]
    scale = np.array(texture_size, dtype=np.float64)
    uv = (np.abs(np.nan_to_num(gpu_study[..., :2], nan=1e9) - reference_study[..., :2])
          * scale).max(axis=2)[both]
    fetch_gpu = gpu_study[..., 3][both]
    fetch_equal = fetch_gpu == reference_study[..., 3][both]
    stats = {
        "pixels": int(both.sum()),
        "coverage_gpu": float(covered_gpu.mean()),
        "coverage_reference": float(covered_ref.mean()),
        "coverage_mismatch": float((covered_gpu != covered_ref).sum() / max(1, either.sum())),
        "nonfinite": nonfinite,
        "color_mean": float(color.mean()) if color.size else 0.0,
        "color_p50": _percentile(color, 50), "color_p99": _percentile(color, 99),
        "color_max": float(color.max()) if color.size else 0.0,
        "uv_p99_texels": _percentile(uv, 99), "uv_max_texels": float(uv.max()) if uv.size else 0.0,
        "fetch_agreement": float(fetch_equal.mean()) if fetch_equal.size else 1.0,
        "fetches_min": float(fetch_gpu.min()) if fetch_gpu.size else 0.0,
        "fetches_mean": float(fetch_gpu.mean()) if fetch_gpu.size else 0.0,
        "fetches_max": float(fetch_gpu.max()) if fetch_gpu.size else 0.0,
    }
    failures = []
    if nonfinite:
        failures.append(f"{nonfinite} NaN/Inf values in the GPU output")
    if stats["color_p99"] > tolerances.color_p99:
        failures.append(f"colour p99 {stats['color_p99']:.3g} > {tolerances.color_p99:g}")
    if stats["uv_p99_texels"] > tolerances.uv_p99_texels:
        failures.append(f"uv p99 {stats['uv_p99_texels']:.3g} texel > "
                        f"{tolerances.uv_p99_texels:g}")
    if stats["fetch_agreement"] < tolerances.fetch_agreement:
        failures.append(f"fetch counts equal on {100 * stats['fetch_agreement']:.2f} % < "
                        f"{100 * tolerances.fetch_agreement:g} %")
    if stats["coverage_mismatch"] > tolerances.coverage_mismatch:
        failures.append(f"coverage differs on {100 * stats['coverage_mismatch']:.2f} % of pixels")
    # A NaN statistic compares False with every tolerance: it must fail, never pass silently
    # (a NaN in the reference, or fetch counts that are not numbers).
    undefined = [key for key, value in stats.items()
                 if isinstance(value, float) and not np.isfinite(value)]
    if undefined:
        failures.append(f"non-finite statistics: {', '.join(undefined)}")
    stats["failures"] = failures
    stats["passed"] = not failures
    return stats


def convergence(gpu_flag, gpu_covered, reference_flag, tolerances: Tolerances,
                failures: list) -> dict:
    """Non-converged shares of one view (methods that claim the exact hit: maxmip): gpu_flag
    (H, W) the study mode's flag (1 converged, 0 not, −1 no claim) over gpu_covered (H, W)
    bool; reference_flag (n,) bool per kept reference pixel or None. Appends a failure line
    to ``failures`` for a share above tolerances.nonconverged_max. Returns the ViewReport
    fields nonconverged_gpu, nonconverged_reference."""
    out = {"nonconverged_gpu": 0.0, "nonconverged_reference": 0.0}
    if gpu_flag is not None:
        claimed = gpu_covered & (gpu_flag >= 0.0)
        if claimed.any():
            out["nonconverged_gpu"] = float((gpu_flag[claimed] == 0.0).mean())
    if reference_flag is not None and len(reference_flag):
        out["nonconverged_reference"] = float((~np.asarray(reference_flag)).mean())
    for side in ("gpu", "reference"):
        share = out[f"nonconverged_{side}"]
        if share > tolerances.nonconverged_max:
            failures.append(f"{100 * share:.2f} % of the {side.replace('gpu', 'GPU')}'s rays "
                            f"did not converge (> {100 * tolerances.nonconverged_max:g} %)")
    return out


def validate_material(material: Material, surface_map: np.ndarray | None = None, *,
                      lights=None, views=None, size=DEFAULT_SIZE,
                      tolerances: Tolerances = Tolerances(), keep_images: bool = False,
                      base_color_map: np.ndarray | None = None,
                      picture_size=None) -> ValidationReport:
    """Render ``material`` on the flat quad at ``views`` and compare with the CPU reference.

    surface_map: (H, W, 3|4) float in [0, 1] or integer codes (what the bake wrote), row 0 =
    top; default: built from the material's files (``surface_map_for_material``).
    lights: PointLight list (default DEFAULT_LIGHTS). views: (elevation_deg, azimuth_deg)
    pairs (default render.camera.STANDARD_VIEWS, including 10° elevation). size: (W, H) pixels.
    keep_images: keep the GPU/reference images in ``report.images`` (for preview PNGs), and
    under "picture" the GPU view rendered again at ``picture_size`` (default ``size``): the
    bake's previews are pictures to look at (render.preview.PICTURE_SIZE), larger than the
    views it compares.
    Returns a ValidationReport (it never raises on a failed comparison: see ``check``).
    Raises RenderUnavailableError when no OpenGL context can be made.
    """
    if material.method not in METHODS:
        raise UsageError(f"{material.name}: unknown method {material.method!r}")
    started = time.perf_counter()
    lights = list(lights) if lights else list(DEFAULT_LIGHTS)
    views = list(views) if views else list(camera_module.STANDARD_VIEWS)
    if surface_map is None:
        surface_map = surface_map_for_material(material)
    if surface_map is not None:
        surface_map = as_float_map(surface_map)
    if material.base_color_map:
        base_color_map = (surface.base_color_for_material(material) if base_color_map is None
                          else surface.as_rgb(base_color_map))
    else:
        base_color_map = None
    texture_size = (1, 1) if surface_map is None else (surface_map.shape[1], surface_map.shape[0])
    ctx = get_context()
    renderer = renderer_name(ctx)
    mesh = primitives.flat_quad()
    report = ValidationReport(material=material.name, method=material.method, renderer=renderer,
                              defines={}, views=[], passed=False, tolerances=tolerances,
                              size=(int(size[0]), int(size[1])), elapsed_s=0.0)
    for elevation, azimuth in views:
        camera = camera_module.camera_for_view(elevation, azimuth)
        options = dict(surface_map=surface_map, size=size, base_color_map=base_color_map)
        try:
            color = preview.render(mesh, material, lights, camera, **options)
            study = preview.render(mesh, material, lights, camera, study=True, **options)
        except ShaderCompileError as error:
            report.compile_log = error.log
            report.failures.append(f"shader compile failed: {error.path}")
            break
        report.defines = color.defines
        ref_options = dict(surface_map=surface_map, size=size, base_color_map=base_color_map,
                           bounds=silhouette.uv_bounds(mesh).as_vec4())
        # through the package attribute: a test swaps in a skewed reference there
        cpu = quad.render_reference(material, lights, camera, **ref_options)
        cpu_study = quad.render_reference(material, lights, camera, study=True,
                                               **ref_options)
        stats = compare_view(color.image, study.image, cpu.image, cpu_study.image,
                             texture_size, tolerances)
        stats.update(convergence(study.study_converged, study.coverage,
                                 cpu_study.converged, tolerances, stats["failures"]))
        stats["passed"] = not stats["failures"]
        report.views.append(ViewReport(elevation_deg=float(elevation), azimuth_deg=float(azimuth),
                                       frame_ms=color.frame_ms, **stats))
        if keep_images:
            picture = color.image
            if picture_size is not None and tuple(picture_size) != tuple(size):
                picture = preview.render(mesh, material, lights, camera,
                                         **dict(options, size=picture_size)).image
            report.images[(elevation, azimuth)] = {"gpu": color.image, "reference":
                                                   cpu.image, "study": study.image,
                                                   "picture": picture}
    report.passed = not report.failures and all(view.passed for view in report.views)
    report.elapsed_s = time.perf_counter() - started
    return report


def check(report: ValidationReport) -> ValidationReport:
    """Raise ValidationFailedError (exit code 4) when ``report`` failed; else return it."""
    if not report.passed:
        reasons = list(report.failures)
        for view in report.views:
            reasons.extend(f"view {view.elevation_deg:g}°/{view.azimuth_deg:g}°: {failure}"
                           for failure in view.failures)
        raise ValidationFailedError(f"{report.material}: preview disagrees with the reference: "
                                    + "; ".join(reasons))
    return report


def write_previews(report: ValidationReport, folder, stem: str | None = None) -> list[str]:
    """Write the GPU picture (``picture``: at validate_material's ``picture_size``) of every
    view of a ``validate_material(..., keep_images=True)`` report as
    ``{stem}_preview_{elevation}_{azimuth}.png`` (8-bit, sRGB-encoded for display and marked
    so; the comparisons ran on the linear values) into ``folder``; returns the paths written
    (none when the report kept no images)."""
    stem = stem or report.material
    paths = []
    for (elevation, azimuth), pictures in report.images.items():
        path = os.path.join(os.fspath(folder),
                            f"{stem}_preview_{elevation:g}_{azimuth:g}.png")
        images.write_image(path, preview.to_display(pictures["picture"]), bits=8, srgb=True)
        paths.append(path)
    return paths
