"""The stiff and extreme cases (issue 7, item 4) as a named suite.

Each case states the robust behaviour it expects, runs the CPU reference of every parallax
method (and the ground truth) on a small map, and reports what it observed. The same cases are
tests (tests/test_study_stiff.py) and a table of the study report. ``run_suite`` takes about
a second.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from surfmaps.material.records import Material
from surfmaps.material.surface import surface_map_from_height
from surfmaps.reference import methods as reference
from surfmaps.reference import parallax
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import ground_truth as gt
from surfmaps.select import metrics
from surfmaps.study import fields

SIZE = 32
RAYS = 8  # RAYS × RAYS entry points
#: Every method of the CPU reference (new ones, e.g. maxmip, join the suite automatically).
SUITE_METHODS = tuple(reference.METHOD_FUNCTIONS)


@dataclass(frozen=True)
class StiffCase:
    """name; expected: the robust behaviour, in words; check() → observed dict with a bool
    "passed"."""

    name: str
    expected: str
    check: Callable[[], dict]


def _view(elevation_deg, azimuth_deg=0.0):
    e, a = math.radians(elevation_deg), math.radians(azimuth_deg)
    return np.array([math.sin(a) * math.cos(e), -math.cos(a) * math.cos(e), math.sin(e)])


def _entries():
    k = (np.arange(RAYS) + 0.5 + 0.1234) / RAYS
    uu, vv = np.meshgrid(k, k)
    return np.stack([uu.ravel(), vv.ravel()], axis=1)


def _material(method, scale=0.05, **params):
    return Material(name=f"stiff-{method}", method=method, scale=scale, **params)


def _sampler(height, scale=0.05):
    return SurfaceSampler(surface_map_from_height(height, max(scale, 1e-6)))


def _run_all(height, view, scale=0.05, methods=SUITE_METHODS, **params):
    """Every method on the suite's rays; returns {method: ParallaxResult}."""
    uv = _entries()
    views = np.broadcast_to(np.asarray(view, dtype=np.float64), (len(uv), 3)).copy()
    sampler = _sampler(height, scale)
    return uv, {m: reference.METHOD_FUNCTIONS[m](uv, views, sampler,
                                                 _material(m, scale, **params))
                for m in methods}


def _nonfinite(results) -> int:
    return int(sum((~np.isfinite(r.uv)).sum() + (~np.isfinite(r.depth)).sum()
                   + (~np.isfinite(r.surface)).sum() for r in results.values()))


def _finite_case(view, scale=0.05, field="smooth", **params):
    def check():
        height = fields.make(field, SIZE)
        _uv, results = _run_all(height, view, scale, **params)
        truth = gt.first_hit(height, _entries(), view, scale, max_cells=4096)
        truth_bad = int((~np.isfinite(truth.uv)).sum() + (~np.isfinite(truth.depth)).sum())
        bad = _nonfinite(results)
        return {"passed": bad == 0 and truth_bad == 0, "nonfinite": bad,
                "truth_nonfinite": truth_bad, "truth_valid_rate": float(truth.valid.mean())}
    return check


def _vz_case(vz):
    view = np.array([math.sqrt(max(0.0, 1 - vz * vz)), 0.0, vz])

    def check():
        observed = _finite_case(view)()
        # V.z ≤ 0 never enters from above: the truth must say "no valid hit", not invent one.
        if vz <= 0:
            observed["passed"] &= observed["truth_valid_rate"] == 0.0
        return observed
    return check


def _straight_down():
    height = fields.make("white", SIZE)
    view = np.array([0.0, 0.0, 1.0])
    uv, results = _run_all(height, view, 0.1)
    truth = gt.first_hit(height, uv, view, 0.1)
    error = max(float(metrics.texel_distance(r.uv, truth.uv, height.shape).max())
                for r in results.values())
    return {"passed": error == 0.0 and _nonfinite(results) == 0, "max_uv_error_texels": error}


def _scale_zero():
    height = fields.make("smooth", SIZE)
    view = _view(10.0, 45.0)
    uv, results = _run_all(height, view, 0.0)
    truth = gt.first_hit(height, uv, view, 0.0)
    error = max(float(metrics.texel_distance(r.uv, truth.uv, height.shape).max())
                for r in results.values())
    return {"passed": error == 0.0 and _nonfinite(results) == 0, "max_uv_error_texels": error}


def _light_case(lz):
    def check():
        height = fields.make("smooth", SIZE)
        uv = _entries()
        light = np.tile([math.sqrt(max(0.0, 1 - lz * lz)), 0.0, lz], (len(uv), 1))
        sampler = _sampler(height)
        h0 = sampler.sample(uv)[:, 3]
        factor = parallax.soft_shadow(uv, h0, light, sampler,
                                       replace(_material("pom"), shadows=True))
        hard = gt.hard_shadow(height, uv, h0, light[0], 0.05)
        ok = bool(np.isfinite(factor).all() and (factor >= 0).all() and (factor <= 1).all())
        return {"passed": ok and bool((hard == 0).all()), "factor_min": float(factor.min()),
                "factor_max": float(factor.max()), "truth_lit_rate": float(hard.mean())}
    return check


def _steps_one():
    height = fields.make("smooth", SIZE)
    _uv, results = _run_all(height, _view(10.0), methods=("steep", "pom", "relief"),
                            min_steps=1, max_steps=1, refinement_steps=1)
    most = max(int(r.fetches.max()) for r in results.values())
    # 1 step: the entry fetch, one step, (relief: one bisection,) the final texel.
    return {"passed": _nonfinite(results) == 0 and most <= 4, "max_fetches": most}


def _steps_256():
    height = fields.make("smooth", SIZE)
    view = _view(10.0)
    uv, results = _run_all(height, view, methods=("pom",), min_steps=256, max_steps=256)
    truth = gt.first_hit(height, uv, view, 0.05)
    error = metrics.texel_distance(results["pom"].uv, truth.uv, height.shape)
    most = int(results["pom"].fetches.max())
    return {"passed": float(error.max()) < 0.01 and most <= 258,
            "max_uv_error_texels": float(error.max()), "max_fetches": most}


def _constant_maps():
    worst = 0.0
    for value in (0.0, 0.5, 1.0):
        height = fields.constant(SIZE, value)
        for elevation in (10.0, 1.0):
            view = _view(elevation, 45.0)
            uv, results = _run_all(height, view, methods=("pom",))
            truth = gt.first_hit(height, uv, view, 0.05)
            error = metrics.texel_distance(results["pom"].uv, truth.uv, height.shape)
            worst = max(worst, float(error.max()))
    # POM's segment intersection is exact on a flat field (both sampled heights equal).
    return {"passed": worst < 1e-9, "pom_max_uv_error_texels": worst}


def _nonfinite_texels():
    height = fields.make("smooth", SIZE).astype(np.float64)
    height[1, 2] = np.inf
    try:
        gt.first_hit(height, _entries(), _view(30.0), 0.05)
    except ValueError as error:
        return {"passed": True, "error": str(error)}
    return {"passed": False, "error": None}


def _degenerate_tbn():
    # A zero tangent and bitangent map every view to (0, 0, V·N): not unit, maybe 0.
    height = fields.make("smooth", SIZE)
    bad = 0
    for view in ((0.0, 0.0, 0.0), (0.0, 0.0, 0.3)):
        _uv, results = _run_all(height, np.array(view))
        bad += _nonfinite(results)
    return {"passed": bad == 0, "nonfinite": bad}


def _parallel_to_slope():
    # Ramp falling 1/(W − 1) per texel toward −u; choose the view whose ray falls at exactly
    # that rate (|DX| = W − 1 texels per unit depth), then tilt by ±1e-9.
    height = fields.ramp16(SIZE)
    scale = 0.05
    cot = (SIZE - 1) / (SIZE * scale)
    bad = 0
    off_surface = 0.0
    for tilt in (-1e-9, 0.0, 1e-9):
        elevation = math.degrees(math.atan(1.0 / cot)) + tilt
        view = _view(elevation, 90.0)  # eye on the +u side: the ray moves toward −u
        uv, results = _run_all(height, view, scale)
        bad += _nonfinite(results)
        truth = gt.first_hit(height, uv, view, scale)
        bad += int((~truth.valid).sum())
        off_surface = max(off_surface, float(np.abs(gt.sample(height, truth.uv)
                                                    - truth.height).max()))
    return {"passed": bad == 0 and off_surface < 1e-9, "nonfinite_or_invalid": bad,
            "truth_off_surface": off_surface}


def _bias_above():
    return _finite_case(_view(20.0), methods=("parallax", "offset_limited", "iterative"),
                        bias=0.05)()


def _grazing_everywhere():
    bad = 0
    for name in fields.SYNTHETIC_FIELDS:
        _uv, results = _run_all(fields.make(name, SIZE), _view(1.0, 45.0), 0.1)
        bad += _nonfinite(results)
    return {"passed": bad == 0, "nonfinite": bad}


def _finite_case_with(view, **kw):
    return lambda: _finite_case(view, **kw)()


CASES = (
    StiffCase("view_vz_tiny", "V.z = 1e-7: every method finite (V.z clamped to MIN_VZ); the "
              "truth is finite (valid, or flagged invalid past max_cells)", _vz_case(1e-7)),
    StiffCase("view_vz_zero", "V.z = 0: every method finite; the truth flags every ray "
              "invalid (a ray in the polygon's plane never enters the relief)", _vz_case(0.0)),
    StiffCase("view_vz_negative", "V.z < 0 (view from below): finite, truth invalid",
              _vz_case(-0.3)),
    StiffCase("straight_down", "V = (0, 0, 1): every method returns the entry uv, exactly "
              "the truth (UV error 0)", _straight_down),
    StiffCase("light_at_plane", "L.z = 0: soft shadow finite in [0, 1]; exact visibility 0",
              _light_case(0.0)),
    StiffCase("light_below_plane", "L.z < 0: soft shadow finite in [0, 1]; exact visibility 0",
              _light_case(-0.2)),
    StiffCase("scale_zero", "scale 0: every method returns the entry uv (flat polygon), "
              "exactly the truth", _scale_zero),
    StiffCase("scale_huge", "scale 10 at 30°: every method and the truth finite",
              _finite_case_with(_view(30.0, 45.0), scale=10.0)),
    StiffCase("bias_above_polygon", "bias = +scale (surface above the polygon) for the "
              "one-shot methods: finite", _bias_above),
    StiffCase("steps_1", "min = max = 1 step: finite, at most 4 fetches", _steps_one),
    StiffCase("steps_256", "POM with 256 steps at 10°: within 0.01 texel of the truth, "
              "at most 258 fetches", _steps_256),
    StiffCase("constant_maps", "h ≡ 0, ½, 1 at 10° and 1°: POM exact (< 1e-9 texel)",
              _constant_maps),
    StiffCase("nonfinite_texels", "NaN/Inf texels are rejected (ValueError), as io.read_image "
              "rejects them at import", _nonfinite_texels),
    StiffCase("degenerate_tbn", "tangent-space view (0, 0, 0) or (0, 0, 0.3) from a zero "
              "T and B: finite", _degenerate_tbn),
    StiffCase("ray_parallel_to_slope", "a view ray parallel to a ramp (±1e-9°): truth valid "
              "and on the surface, methods finite", _parallel_to_slope),
    StiffCase("grazing_1deg_all_fields", "1° at 45° azimuth, scale 0.1, every synthetic "
              "field: 0 non-finite values", _grazing_everywhere),
)


def run_suite(names=None) -> list[dict]:
    """Run the named cases (default all); returns [{name, expected, passed, observed}]."""
    out = []
    for case in CASES:
        if names is not None and case.name not in names:
            continue
        try:
            observed = case.check()
        except Exception as error:  # a crash is a failed case, reported, not raised
            observed = {"passed": False, "exception": f"{type(error).__name__}: {error}"}
        out.append({"name": case.name, "expected": case.expected,
                    "passed": bool(observed.pop("passed")), "observed": observed})
    return out
