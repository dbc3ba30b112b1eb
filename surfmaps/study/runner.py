"""The study grid: methods × parameters × height fields × views × scales, against the exact
ground truth, on the CPU reference (surfmaps.reference.methods).

Views, the entry grid, the method configurations and the measurement of one view
(``measure_view``) are the measuring core that ``method = "auto"`` shares:
surfmaps.select.measure (its names are importable from here too).

Per (field, scale, view) the ground truth is computed once and every method configuration is
measured against it; ``run`` returns the report dictionary (see surfmaps.study.report for
its schema) and never writes files.
"""

from __future__ import annotations

import time
from concurrent.futures import Executor
from dataclasses import asdict, dataclass

from surfmaps import __version__
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select.measure import (
    AZIMUTHS_DEG,
    ELEVATIONS_DEG,
    MeasureOptions,
    measure_view,
    method_grid,
    surface_map,
)
from surfmaps.study import fields as fields_module
from surfmaps.study import filters, glsl, stiff

#: Version of the report layout; bump on any change a reader must know about.
SCHEMA = "surfmaps.study.report/2"
SCALES = (0.01, 0.05, 0.1, 0.2)
#: Fields whose truth is another field: the 8-bit copy is judged against the float surface it
#: encodes, so its rows show the 8-bit error floor (docs/conventions.md).
TRUTH_OF = {"smooth8": "smooth"}


@dataclass
class StudyOptions(MeasureOptions):
    """What ``run`` measures: what every view measures (the fields of
    surfmaps.select.measure.MeasureOptions: rays, methods, light, shadow steps, the soft-shadow
    truth's disc light, the walk bound, the seed of the entry points, recorded in the report's
    options) and the grid of the study. size: map size N (N × N texels); fields, samples,
    elevations, azimuths, scales: the grid."""

    size: int = 256
    fields: tuple[str, ...] = fields_module.SYNTHETIC_FIELDS
    samples: tuple[str, ...] = ()
    elevations: tuple[float, ...] = ELEVATIONS_DEG
    azimuths: tuple[float, ...] = AZIMUTHS_DEG
    scales: tuple[float, ...] = SCALES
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
    filter_rows = filters.measure(size=options.filter_size) if options.filter_size else []
    renderer, glsl_rows, glsl_pooled = None, [], []
    if options.glsl:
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
