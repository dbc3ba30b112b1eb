"""The study grid: methods × parameters × height fields × views × scales, against the exact
ground truth, on the CPU reference (surfmaps.reference.parallax).

A view is orthographic: every ray of a configuration shares the tangent-space view vector
V = (sin a·cos e, −cos a·cos e, sin e) of elevation e and azimuth a (the convention of
surfmaps.render.camera.camera_for_view: azimuth 0 looks from the −v side toward +v), and the
rays enter the polygon on a regular rows × cols grid of uvs over the unit square (shifted off
the texel lattice so that no ray runs along a cell edge), stored row-major like an image so
that the 8×4 pixel-group divergence proxy means what it does on a GPU.

Per (field, scale, view) the ground truth is computed once and every method configuration is
measured against it; ``run`` returns the report dictionary (see surfmaps.study.report for
its schema) and never writes files.
"""

from __future__ import annotations

import math
import time
from concurrent.futures import Executor
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from surfmaps.materials import PYRAMID_METHODS, Material
from surfmaps.reference import parallax as reference
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.study import fields as fields_module
from surfmaps.study import ground_truth as gt
from surfmaps.study import metrics

#: Version of the report layout; bump on any change a reader must know about.
SCHEMA = "surfmaps.study.report/2"
ELEVATIONS_DEG = (90.0, 60.0, 45.0, 30.0, 20.0, 10.0, 5.0, 3.0, 2.0, 1.0)
AZIMUTHS_DEG = (0.0, 45.0)
SCALES = (0.01, 0.05, 0.1, 0.2)
#: Fields whose truth is another field: the 8-bit copy is judged against the float surface it
#: encodes, so its rows show the 8-bit error floor (conventions.md).
TRUTH_OF = {"smooth8": "smooth"}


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
    it falls through the whole relief (= |PV.xy|·N, PV the parallax vector of methods.md)."""
    e = math.radians(elevation_deg)
    if e <= 0:
        return math.inf
    return float(scale) * float(size) * math.cos(e) / math.sin(e)


def budget_steps(scale: float, size: int, elevation_deg: float, texels_per_step: float = 1.0,
                 *, low: int = 4, high: int = reference.MAX_STEPS_BOUND) -> int:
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
class StudyOptions:
    """What ``run`` measures. size: map size N (N × N texels); rays: (rows, cols) entry grid;
    light: (elevation, azimuth) degrees of the shadow light; shadow_steps: n_s of the thesis'
    soft shadow measured for every parallax method; soft_radius_deg / soft_samples: the disc
    light of the soft-shadow truth; max_cells: ground-truth walk bound."""

    size: int = 256
    rays: tuple[int, int] = (64, 64)
    fields: tuple[str, ...] = fields_module.SYNTHETIC_FIELDS
    samples: tuple[str, ...] = ()
    elevations: tuple[float, ...] = ELEVATIONS_DEG
    azimuths: tuple[float, ...] = AZIMUTHS_DEG
    scales: tuple[float, ...] = SCALES
    methods: tuple[MethodConfig, ...] = field(default_factory=method_grid)
    light: tuple[float, float] = (30.0, 135.0)
    shadow_steps: int = 8
    soft_radius_deg: float = 5.0
    soft_samples: int = 8
    max_cells: int = gt.MAX_CELLS
    #: GLSL study mode (surfmaps.study.glsl) on these fields at glsl_scale, every view.
    glsl: bool = False
    glsl_fields: tuple[str, ...] = ("smooth", "walls")
    glsl_scale: float = 0.05
    #: Height texel formats of the GLSL part: 32 (RGBA32F, every configuration: the gates),
    #: then 16 and 8 (normalised integer textures, as baked PNGs are sampled) for the
    #: configurations named in glsl_low_bit_labels.
    glsl_bits: tuple[int, ...] = (32, 16, 8)
    glsl_low_bit_labels: tuple[str, ...] = ("pom-32", "relief-32-r5", "maxmip")
    glsl_size: tuple[int, int] = (128, 128)
    glsl_frames: int = 5
    #: Map size of the normal-filter study (surfmaps.study.filters); 0 skips it.
    filter_size: int = 512

    def as_dict(self) -> dict:
        out = asdict(self)
        out["methods"] = [m.as_dict() for m in self.methods]
        return out


def full_options() -> StudyOptions:
    """The issue's grid at 256², every synthetic field and sample material."""
    return StudyOptions(samples=tuple(fields_module.sample_names()))


def quick_options() -> StudyOptions:
    """A small grid (well under a minute on two cores): 256² maps, 32² rays, 5 fields + 1
    sample material, elevations 45/10/5/2/1°, azimuths 0/45°, scale 0.05."""
    samples = tuple(fields_module.sample_names()[:1])
    return StudyOptions(size=256, rays=(32, 32),
                        fields=("smooth", "walls", "grooves", "const_half", "smooth8"),
                        samples=samples, elevations=(45.0, 10.0, 5.0, 2.0, 1.0),
                        azimuths=(0.0, 45.0), scales=(0.05,), methods=method_grid(quick=True),
                        soft_samples=8)


def view_vector(elevation_deg: float, azimuth_deg: float = 0.0) -> np.ndarray:
    """Unit tangent-space vector toward the eye (module doc), (3,) float64."""
    e, a = math.radians(elevation_deg), math.radians(azimuth_deg)
    return np.array([math.sin(a) * math.cos(e), -math.cos(a) * math.cos(e), math.sin(e)])


def entry_grid(rows: int, cols: int) -> np.ndarray:
    """(rows·cols, 2) entry uvs, row-major, row 0 = top (v near 1), cell-centred and shifted
    by (0.1234, 0.0567) of a grid cell so that rays avoid the texel lattice."""
    u = (np.arange(cols) + 0.5 + 0.1234) / cols
    v = 1.0 - (np.arange(rows) + 0.5 + 0.0567) / rows
    uu, vv = np.meshgrid(u, v)
    return np.stack([uu.ravel(), vv.ravel()], axis=1)


def surface_map(height: np.ndarray, scale: float) -> np.ndarray:
    """RGBA surface map of ``height`` (normals baked with ``scale``, A = height), float32."""
    from surfmaps.render.preview import surface_map_from_height

    return surface_map_from_height(height, scale)


def measure_view(height: np.ndarray, truth_height: np.ndarray, sampler: SurfaceSampler,
                 scale: float, elevation: float, azimuth: float,
                 options: StudyOptions) -> tuple[dict, list[dict]]:
    """Ground truth and every method of ``options.methods`` for one view of one field.

    height: what the methods sample (through ``sampler``); truth_height: the surface they
    should find (usually the same array). Returns (truth summary, method rows)."""
    rows, cols = options.rays
    uv = entry_grid(rows, cols)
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


def _field_scale_task(args) -> dict:
    name, scale, options = args
    height = fields_module.make(name, options.size)
    truth_name = TRUTH_OF.get(name)
    truth_height = fields_module.make(truth_name, options.size) if truth_name else height
    sampler = SurfaceSampler(surface_map(height, scale))
    truths, rows = [], []
    for elevation in options.elevations:
        for azimuth in options.azimuths:
            key = {"field": name, "scale": scale, "elevation_deg": elevation,
                   "azimuth_deg": azimuth}
            truth_row, method_rows = measure_view(height, truth_height, sampler, scale,
                                                  elevation, azimuth, options)
            truths.append({**key, **truth_row})
            rows += [{**key, **row} for row in method_rows]
    return {"truth": truths, "rows": rows}


def tasks(options: StudyOptions) -> list[tuple]:
    """The independent units of work: one per (field, scale)."""
    names = list(options.fields) + list(options.samples)
    return [(name, float(scale), options) for name in names for scale in options.scales]


def run(options: StudyOptions | None = None, *, executor: Executor | None = None,
        progress=None) -> dict:
    """Run the study; returns the report dictionary (schema SCHEMA, see surfmaps.study.report).

    executor: any concurrent.futures.Executor to spread the (field, scale) tasks over (None:
    in this process). progress: callable(done, total, task name) after each task."""
    from surfmaps import __version__
    from surfmaps.study import stiff

    options = options or StudyOptions()
    work = tasks(options)
    start = time.perf_counter()
    results = (executor.map(_field_scale_task, work) if executor is not None
               else map(_field_scale_task, work))
    truth, rows = [], []
    for done, (item, result) in enumerate(zip(work, results), 1):
        truth += result["truth"]
        rows += result["rows"]
        if progress is not None:
            progress(done, len(work), f"{item[0]} scale {item[1]}")
    suite = stiff.run_suite()
    from surfmaps.study import filters

    filter_rows = filters.measure(size=options.filter_size) if options.filter_size else []
    renderer, glsl_rows, glsl_pooled = None, [], []
    if options.glsl:
        from surfmaps.study import glsl

        views = [(e, a) for e in options.elevations for a in options.azimuths]
        scale = float(options.glsl_scale)
        for name in options.glsl_fields:
            for bits in options.glsl_bits:
                configs = (options.methods if bits == 32 else
                           tuple(c for c in options.methods
                                 if c.label in options.glsl_low_bit_labels))
                if not configs:
                    continue
                pooled = {}
                renderer, part = glsl.measure(fields_module.make(name, options.size), scale,
                                              configs, views, size=options.glsl_size,
                                              frames=options.glsl_frames, pooled=pooled,
                                              height_bits=bits)
                glsl_rows += [{"field": name, "scale": scale, **row} for row in part]
                glsl_pooled += [{"field": name, "scale": scale, "height_bits": bits,
                                 "label": label, **gate} for label, gate in pooled.items()]
            if progress is not None:
                progress(len(work), len(work), f"glsl {name}")
    return {
        "schema": SCHEMA, "surfmaps_version": __version__,
        "created_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "backend": "cpu-reference" + ("+glsl" if options.glsl else ""), "renderer": renderer,
        "options": options.as_dict(), "elapsed_s": time.perf_counter() - start,
        "truth": truth, "rows": rows, "glsl": glsl_rows, "glsl_gates": glsl_pooled,
        "stiff": suite,
        "filters": filter_rows,
    }
