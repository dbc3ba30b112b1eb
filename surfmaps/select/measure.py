"""The measuring core that the study (surfmaps.study) and ``method = "auto"``
(surfmaps.select.budget) share: method configurations, orthographic views, the entry grid, and
``measure_view`` — one view of one height field, the exact ground truth against every
configuration's CPU tracer (surfmaps.reference.methods) — and ``worst_over_azimuths``, the
merge both read their rows through.

A view is orthographic: every ray of a configuration shares the tangent-space view vector
V = (sin a·cos e, −cos a·cos e, sin e) of elevation e and azimuth a (the convention of
surfmaps.render.camera.camera_for_view: azimuth 0 looks from the −v side toward +v), and the
rays enter the polygon at stratified-jittered uvs (surfmaps.select.rays.stratified: one
uniform point per cell of a rows × cols grid over the unit square, from the options' seed; a
regular grid aliases with maps of the same period, issue 14 item 4), stored row-major like an
image so that the 8×4 pixel-group divergence proxy means what it does on a GPU.
"""

from __future__ import annotations

import math
import time
from collections import defaultdict
from dataclasses import dataclass, field, replace

import numpy as np

from surfmaps.material import parameters
from surfmaps.material.records import PYRAMID_METHODS, Material
from surfmaps.material.surface import surface_map_from_height
from surfmaps.reference import methods as reference
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import ground_truth as gt
from surfmaps.select import metrics, rays

ELEVATIONS_DEG = (90.0, 60.0, 45.0, 30.0, 20.0, 10.0, 5.0, 3.0, 2.0, 1.0)
AZIMUTHS_DEG = (0.0, 45.0)


@dataclass(frozen=True)
class MethodConfig:
    """One method with fixed parameters: ``label`` names it in tables ("pom-32"), ``params``
    are Material field overrides (steps as min_steps = max_steps for a fixed count), plus
    ``bias_scale``: bias = bias_scale · scale (−1 puts the one-shot methods' reference plane at
    the polygon = the top of the relief, where the marching methods and the truth have it;
    the thesis' default −½ puts the relief's mid-plane there)."""

    method: str
    label: str
    params: tuple = ()

    def material(self, scale: float, *, size: int | None = None,
                 elevation_deg: float | None = None) -> Material:
        """The Material this configuration runs with at relief depth ``scale``; a
        ``texels_per_step`` parameter (the Λ rule, see ``budget_steps``) needs the map
        ``size`` and the view's ``elevation_deg``."""
        params = dict(self.params)
        if "bias_scale" in params:
            params["bias"] = float(params.pop("bias_scale")) * float(scale)
        if "texels_per_step" in params:
            if size is None or elevation_deg is None:
                raise ValueError(f"{self.label}: the Λ step rule needs size and elevation")
            steps = budget_steps(scale, size, elevation_deg, params.pop("texels_per_step"))
            params["min_steps"] = params["max_steps"] = steps
        return Material(name=self.label, method=self.method, scale=float(scale), **params)

    def as_dict(self) -> dict:
        return {"method": self.method, "label": self.label, "params": dict(self.params)}


def crossing_texels(scale: float, size: int, elevation_deg: float) -> float:
    """Λ = scale · N · cot(elevation): texels the view ray's footprint crosses sideways while
    it falls through the whole relief (= |PV.xy|·N, PV the parallax vector of docs/methods.md)."""
    e = math.radians(elevation_deg)
    if e <= 0:
        return math.inf
    return float(scale) * float(size) * math.cos(e) / math.sin(e)


def budget_steps(scale: float, size: int, elevation_deg: float, texels_per_step: float = 1.0,
                 *, low: int = 4, high: int = parameters.MAX_STEPS_BOUND) -> int:
    """Step count of the Λ rule: ceil(Λ / texels_per_step) clamped to [low, high], so each
    linear-search step advances at most ``texels_per_step`` texels (issue 7, item 5a; the
    thesis mixes min/max steps by N·V instead, which ignores scale and N)."""
    lam = crossing_texels(scale, size, elevation_deg)
    if not math.isfinite(lam):
        return int(high)
    return int(min(max(math.ceil(lam / float(texels_per_step)), low), high))


def lambda_steps(method: str, texels_per_step: float, **extra) -> MethodConfig:
    """A marching method whose step count follows the Λ rule (``budget_steps``)."""
    return MethodConfig(method, f"{method}-Λ{texels_per_step:g}",
                        tuple(sorted(dict(texels_per_step=texels_per_step, **extra).items())))


def fixed_steps(method: str, steps: int, **extra) -> MethodConfig:
    """A marching method with a fixed step count (min_steps = max_steps = steps); the label
    adds -r<refinement_steps> and -tol<refinement_tolerance_texels> when given
    ("relief-32-r8-tol0.1": at most 8 bisections, stop at 0.1 texel)."""
    suffix = f"-r{extra['refinement_steps']}" if "refinement_steps" in extra else ""
    if extra.get("refinement_tolerance_texels") is not None:
        suffix += f"-tol{extra['refinement_tolerance_texels']:g}"
    return MethodConfig(method, f"{method}-{steps}{suffix}",
                        tuple(sorted(dict(min_steps=steps, max_steps=steps, **extra).items())))


def method_grid(quick: bool = False) -> tuple[MethodConfig, ...]:
    """The methods and parameters of the study (quick: a small subset)."""
    if quick:
        return (MethodConfig("normal", "normal"), MethodConfig("parallax", "parallax"),
                MethodConfig("parallax", "parallax-top", (("bias_scale", -1.0),)),
                MethodConfig("offset_limited", "offset_limited"),
                MethodConfig("iterative", "iterative-4", (("iterations", 4),)),
                fixed_steps("steep", 32), fixed_steps("pom", 8), fixed_steps("pom", 32),
                fixed_steps("pom", 128), lambda_steps("pom", 1.0),
                fixed_steps("relief", 32, refinement_steps=5)) + _other_methods(
                    ("normal", "parallax", "offset_limited", "iterative", "steep", "pom",
                     "relief"))
    grid = [MethodConfig("normal", "normal"), MethodConfig("parallax", "parallax"),
            MethodConfig("parallax", "parallax-top", (("bias_scale", -1.0),)),
            MethodConfig("offset_limited", "offset_limited"),
            MethodConfig("offset_limited", "offset_limited-top", (("bias_scale", -1.0),))]
    grid += [MethodConfig("iterative", f"iterative-{k}", (("iterations", k),))
             for k in (1, 2, 4, 8)]
    grid += [fixed_steps("steep", m) for m in (8, 32, 128)]
    grid += [fixed_steps("pom", m) for m in (8, 16, 32, 64, 128, 256)]
    grid.append(MethodConfig("pom", "pom-mix-8-32", (("max_steps", 32), ("min_steps", 8))))
    grid += [lambda_steps("pom", k) for k in (4.0, 2.0, 1.0, 0.5)]
    grid += [fixed_steps("relief", m, refinement_steps=r) for m in (8, 32) for r in (2, 5, 8)]
    # Issue 7 item 5b: stop bisecting once the bracket is within a tolerance in texels (at
    # most 8 bisections), next to the fixed counts above.
    grid += [fixed_steps("relief", 32, refinement_steps=8, refinement_tolerance_texels=tol)
             for tol in (0.1, 0.5)]
    return tuple(grid) + _other_methods(grid)


def _other_methods(grid) -> tuple[MethodConfig, ...]:
    """Methods of the CPU reference the grid does not name yet (e.g. a new tracer), with
    their Material defaults, so that every method of METHOD_FUNCTIONS is measured."""
    named = {c if isinstance(c, str) else c.method for c in grid}
    return tuple(MethodConfig(name, name) for name in reference.METHOD_FUNCTIONS
                 if name not in named)

@dataclass
class MeasureOptions:
    """What ``measure_view`` measures (the study's StudyOptions extends it with its grid).
    rays: (rows, cols) entry grid; methods:
    the configurations; light: (elevation, azimuth) degrees of the shadow light; shadow_steps:
    n_s of the thesis' soft shadow; soft_radius_deg / soft_samples: the disc light of the
    soft-shadow truth; max_cells: ground-truth walk bound; seed: of the stratified-jittered
    entry points (surfmaps.select.rays.stratified), the same for every view."""

    rays: tuple[int, int] = (64, 64)
    methods: tuple[MethodConfig, ...] = field(default_factory=method_grid)
    light: tuple[float, float] = (30.0, 135.0)
    shadow_steps: int = 8
    soft_radius_deg: float = 5.0
    soft_samples: int = 8
    max_cells: int = gt.MAX_CELLS
    seed: int = 0


def view_vector(elevation_deg: float, azimuth_deg: float = 0.0) -> np.ndarray:
    """Unit tangent-space vector toward the eye (module doc), (3,) float64."""
    e, a = math.radians(elevation_deg), math.radians(azimuth_deg)
    return np.array([math.sin(a) * math.cos(e), -math.cos(a) * math.cos(e), math.sin(e)])


def entry_grid(rows: int, cols: int) -> np.ndarray:
    """(rows·cols, 2) entry uvs, row-major, row 0 = top (v near 1), cell-centred and shifted
    by (0.1234, 0.0567) of a grid cell so that rays avoid the texel lattice. A regular grid:
    for tests that need fixed, evenly spaced rays; error statistics are measured on
    ``entry_points`` (it aliases with maps of the grid's period)."""
    u = (np.arange(cols) + 0.5 + 0.1234) / cols
    v = 1.0 - (np.arange(rows) + 0.5 + 0.0567) / rows
    uu, vv = np.meshgrid(u, v)
    return np.stack([uu.ravel(), vv.ravel()], axis=1)


def entry_points(rows: int, cols: int, seed: int) -> np.ndarray:
    """The entry uvs every error measurement uses: surfmaps.select.rays.stratified (rows·cols,
    2) float64, row-major from the top, one jittered point per grid cell, from ``seed``."""
    return rays.stratified(rows, cols, seed)


def surface_map(height: np.ndarray, scale: float) -> np.ndarray:
    """RGBA surface map of ``height`` (normals baked with ``scale``, A = height), float32."""
    return surface_map_from_height(height, scale)


def view_vectors(elevation_deg: float, azimuths_deg) -> np.ndarray:
    """``view_vector`` of one elevation and each of (n,) azimuths: (n, 3) float64."""
    e = math.radians(elevation_deg)
    a = np.radians(np.asarray(azimuths_deg, dtype=np.float64))
    return np.stack([np.sin(a) * math.cos(e), -np.cos(a) * math.cos(e),
                     np.full(a.shape, math.sin(e))], axis=-1)


def measure_view(height: np.ndarray, truth_height: np.ndarray, sampler: SurfaceSampler,
                 scale: float, elevation: float, azimuth: float,
                 options, azimuth_span: float = 0.0) -> tuple[dict, list[dict]]:
    """Ground truth and every method of ``options.methods`` for one view of one field.

    options: a MeasureOptions, or anything with its fields (surfmaps.study.runner's
    StudyOptions).
    height: what the methods sample (through ``sampler``); truth_height: the surface they
    should find (usually the same array). The rays enter at ``entry_points(*options.rays,
    options.seed)``. azimuth_span (degrees): 0 is one orthographic view at ``azimuth`` (the
    study's); > 0 a view *sector*: each ray its own azimuth, uniform in azimuth ± span/2
    (``rays.azimuths``, from the same seed), so the statistics are those of every view of the
    sector (``method = "auto"``). Returns (truth summary, method rows)."""
    rows, cols = options.rays
    seed = getattr(options, "seed", 0)  # options without one: seed 0
    uv = entry_points(rows, cols, seed)
    if azimuth_span:
        view = view_vectors(elevation, rays.azimuths(len(uv), azimuth, azimuth_span, seed))
        view_one = view
    else:
        view_one = view_vector(elevation, azimuth)
        view = np.tile(view_one, (len(uv), 1))
    start = time.perf_counter()
    truth = gt.first_hit(truth_height, uv, view_one, scale, max_cells=options.max_cells)
    truth_ms = (time.perf_counter() - start) * 1e3
    light = view_vector(*options.light)
    texels = gt.gl_texels(truth_height)
    start = time.perf_counter()
    hard = gt.hard_shadow(None, truth.uv, truth.height, light, scale, texels=texels,
                          max_cells=options.max_cells)
    soft = gt.soft_shadow(truth_height, truth.uv, truth.height, light, scale,
                          radius_deg=options.soft_radius_deg, samples=options.soft_samples,
                          max_cells=options.max_cells)
    shadow_ms = (time.perf_counter() - start) * 1e3
    truth_row = {"valid_rays": int(truth.valid.sum()), "rays": int(len(uv)),
                 "cells_mean": float(truth.cells.mean()), "cells_max": int(truth.cells.max()),
                 "ms": truth_ms, "shadow_ms": shadow_ms,
                 "tunnelable_rate": float(np.isfinite(truth.exit_depth).mean()),
                 "lit_rate": float(hard.mean())}
    out = []
    for config in options.methods:
        material = config.material(scale, size=height.shape[1], elevation_deg=elevation)
        function = reference.METHOD_FUNCTIONS[config.method]
        start = time.perf_counter()
        result = function(uv, view, sampler, material)
        cpu_ms = (time.perf_counter() - start) * 1e3
        row = {"method": config.method, "label": config.label, "params": dict(config.params),
               "cpu_ms": cpu_ms}
        row.update(metrics.view_metrics(uv, result.uv, result.depth, truth, height.shape,
                                        fetches=result.fetches, image_shape=(rows, cols)))
        if result.converged is not None:
            # a method claiming the exact hit (maxmip): the share of rays it could not finish
            row["nonconverged_rate"] = float((~result.converged).mean())
        if config.method != "normal":
            if config.method in PYRAMID_METHODS:
                # maxmip traces the disc light of the soft truth (same radius and directions)
                # through its pyramid, from its own hit
                shadow_material = replace(material, shadows=True,
                                          shadow_steps=options.soft_samples,
                                          shadow_radius_deg=options.soft_radius_deg)
            else:
                shadow_material = replace(material, shadows=True,
                                          shadow_steps=options.shadow_steps)
            shadow_fetches = np.zeros(len(uv), dtype=np.int64)
            factor = reference.shadow_function(config.method)(
                result.uv, result.surface[:, 3], np.tile(light, (len(uv), 1)), sampler,
                shadow_material, shadow_fetches)
            row["shadow"] = metrics.shadow_metrics(factor, hard, soft)
            row["shadow"]["fetches_mean"] = float(shadow_fetches.mean())
        out.append(row)
    return truth_row, out


def _group(rows, *keys):
    out = defaultdict(list)
    for row in rows:
        out[tuple(row[k] for k in keys)].append(row)
    return out


def worst_over_azimuths(rows) -> dict:
    """{(field, scale, label, elevation): merged row} taking, over azimuths, the row with the
    largest p95 UV error, with its costs over every azimuth: fetches.mean and
    fetches.group_max_mean the means over azimuths, fetches.max the largest (so two
    configurations' costs are compared over the same views whichever azimuth is worst)."""
    merged = {}
    for key, group in _group(rows, "field", "scale", "label", "elevation_deg").items():
        worst = max(group, key=lambda r: r["uv_error_texels"]["p95"])
        row = dict(worst)
        if "fetches" in worst:
            row["fetches"] = dict(worst["fetches"])
            for cost in ("mean", "group_max_mean"):
                if cost in worst["fetches"]:
                    row["fetches"][cost] = float(np.mean([r["fetches"][cost] for r in group]))
            if "max" in worst["fetches"]:
                row["fetches"]["max"] = max(r["fetches"]["max"] for r in group)
        merged[key] = row
    return merged
