"""Report writers of the study: report.json, report.md and Pareto plots (PNG).

report.json (schema ``surfmaps.study.report/2``, runner.SCHEMA; in /2 the GLSL rows'
fetch_equal_rate and uv_diff_texels compare the GPU with the reference traced from the GPU's
own inputs, where /1 compared it with the closed-form rays (now ``closed_form``); glsl_gates,
height_bits and the shadow rows' fetches_mean are new)::

    schema, surfmaps_version, created_utc, backend, renderer, elapsed_s,
    options   {size, rays [rows, cols], fields, samples, elevations, azimuths, scales,
               methods [{method, label, params}], light [elev, azim], shadow_steps, ...}
    truth     [{field, scale, elevation_deg, azimuth_deg, valid_rays, rays, cells_mean,
                cells_max, ms, shadow_ms, tunnelable_rate, lit_rate}]
    rows      [{field, scale, elevation_deg, azimuth_deg, method, label, params, cpu_ms,
                rays, valid_rays, invalid_truth, nonfinite,
                uv_error_texels {mean, p50, p95, p99, max}, depth_error {...},
                wrong_hit_rate, tunnelling_rate,
                silhouette {kept, false_keep, false_discard, discarded},
                fetches {mean, max, group_max_mean},
                nonconverged_rate (maxmip only: rays whose walk ran out of its budget),
                shadow {nonfinite, hard_mean_abs_error, hard_max_abs_error, flipped_rate,
                        soft_mean_abs_error, fetches_mean (shadow fetches per pixel)}
                        (not for "normal"; maxmip: its disc light traced through the
                        pyramid)}]
    glsl      [{field, scale, elevation_deg, azimuth_deg, label, method, height_bits, pixels,
                frame_ms,
                gl_nonfinite, gl_nonconverged_rate (maxmip's study-mode flag), gl {view metrics}, cpu {view metrics}, fetch_equal_rate,
                uv_diff_texels {...} (GPU against the reference traced from the GPU's own
                float32 inputs), reference_sensitivity {fetch_equal_rate, uv_diff_texels},
                closed_form {fetch_equal_rate, uv_diff_texels, input_uv_diff_texels,
                input_view_diff}}]   (empty unless the run used --glsl)
    glsl_gates [{field, scale, height_bits, label, pixels, fetch_equal_rate, uv_diff_texels, meets_gate,
                rows, rows_within, rows_ill_conditioned, rows_within_sensitivity}]
                (surfmaps.study.glsl.pooled_gate: every view's pixels together)
    stiff     [{name, expected, passed, observed {...}}]
    filters   [{filter, period_texels, size, scale, angle_deg {mean, p50, p95, p99, max},
                mp_per_s}]   (normal-map filters against the analytic sinusoid)

Units: texels of the height map, height units (1 = the relief's depth), fractions for rates.
The Markdown tables take, per elevation, the worst azimuth (largest p95) and the mean of the
fetch counts over azimuths. Plots are drawn with OpenCV (no plotting dependency) and written
with surfmaps.files.images.write_image.
"""

from __future__ import annotations

import json
import math
import os
from collections import defaultdict

import numpy as np

from surfmaps.files import atomic, images, outputs
from surfmaps.select.measure import worst_over_azimuths
from surfmaps.study.runner import SCHEMA

#: Elevations shown as columns of the Markdown error tables (those present in the run).
TABLE_ELEVATIONS = (90.0, 45.0, 20.0, 10.0, 5.0, 2.0, 1.0)
#: Plot colours per method (RGB).
COLOURS = {"normal": (120, 120, 120), "parallax": (230, 159, 0), "offset_limited": (86, 180, 233),
           "iterative": (0, 158, 115), "steep": (204, 121, 167), "pom": (213, 94, 0),
           "relief": (0, 114, 178)}
EXTRA_COLOURS = ((240, 228, 66), (0, 0, 0), (150, 75, 0), (128, 0, 128))


def write(report: dict, directory: str | os.PathLike, *, plots: bool = True) -> list[str]:
    """Write report.json, report.md and (plots) pareto_<field>_s<scale>.png into
    ``directory`` (created if missing; nothing is written elsewhere), all or none
    (``outputs.StagedFolder``: an interrupted or failed write leaves what was there before).
    Returns the paths."""
    with outputs.StagedFolder(directory) as staged:
        paths = []
        json_path = staged.path("report.json")
        with atomic.atomic_path(json_path) as temp:
            with open(temp, "w", encoding="utf-8") as handle:
                json.dump(report, handle, separators=(",", ":"), allow_nan=False,
                          default=_jsonable)
        paths.append(json_path)
        plot_names = []
        if plots:
            for (field, scale), rows in sorted(_group(report["rows"], "field", "scale").items()):
                name = f"pareto_{_slug(field)}_s{scale:g}.png"
                images.write_image(staged.path(name), pareto_image(rows, field, scale), bits=8)
                paths.append(staged.path(name))
                plot_names.append(name)
        md_path = staged.path("report.md")
        text = markdown(report, plot_names)
        with atomic.atomic_path(md_path) as temp:
            with open(temp, "w", encoding="utf-8") as handle:
                handle.write(text)
        paths.insert(1, md_path)
        finals = [staged.final(path) for path in paths]
        staged.commit()
    return finals


def _jsonable(value):
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, tuple):
        return list(value)
    raise TypeError(f"not JSON-serialisable: {type(value).__name__}")


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in text)


def _group(rows, *keys):
    out = defaultdict(list)
    for row in rows:
        out[tuple(row[k] for k in keys)].append(row)
    return out


def _fmt(value: float) -> str:
    if value == 0:
        return "0"
    if abs(value) >= 100:
        return f"{value:.0f}"
    if abs(value) >= 0.01:
        return f"{value:.3g}"
    return f"{value:.1e}"


def _pct(value: float) -> str:
    return f"{100 * value:.1f}"


def markdown(report: dict, plot_names=()) -> str:
    """The Markdown report: run summary, per (field, scale) an error/cost table like the
    thesis' tables 1–2 with error columns, shadows, silhouettes, the stiff suite, truth cost."""
    options = report["options"]
    rows = report["rows"]
    merged = worst_over_azimuths(rows)
    labels = list(dict.fromkeys(m["label"] for m in options["methods"]))
    elevations = [e for e in TABLE_ELEVATIONS if e in options["elevations"]] or \
        list(options["elevations"])
    reference_elevation = 10.0 if 10.0 in options["elevations"] else options["elevations"][0]
    grazing = min(options["elevations"])
    lines = [
        "# surfmaps study: error against cost",
        "",
        f"- schema `{report['schema']}`, surfmaps {report['surfmaps_version']}, "
        f"{report['created_utc']}, backend {report['backend']}"
        + (f", GL_RENDERER {report['renderer']}" if report.get("renderer") else ""),
        f"- maps {options['size']}², {options['rays'][0]}×{options['rays'][1]} rays per view "
        f"(orthographic, entry grid over the unit square), elevations "
        f"{', '.join(f'{e:g}' for e in options['elevations'])}°, azimuths "
        f"{', '.join(f'{a:g}' for a in options['azimuths'])}°, scales "
        f"{', '.join(f'{s:g}' for s in options['scales'])}",
        f"- ground truth: exact first hit of the GL_LINEAR/GL_REPEAT bilinear height field "
        f"(surfmaps.select.ground_truth); {len(rows)} method rows in {report['elapsed_s']:.0f} s",
        "- UV error in texels (torus distance), the worst azimuth per elevation; fetches per "
        "pixel: mean over azimuths at the stated elevation, max, and the mean of 8×4-pixel "
        "group maxima (divergence proxy); wrong hit = UV error > 1 texel; tunnelling = a wrong "
        "hit past the ray's first exit from the solid.",
        "",
    ]
    nonfinite = sum(r["nonfinite"] for r in rows)
    lines += [f"**Non-finite values over all rows: {nonfinite}.**", ""]

    for (field, scale) in sorted({(r["field"], r["scale"]) for r in rows}):
        lines += [f"## {field}, scale {scale:g}", ""]
        head = (["method", f"fetches @{reference_elevation:g}°", "max", "8×4 max"]
                + [f"p95 @{e:g}°" for e in elevations]
                + [f"p99 @{grazing:g}°", f"wrong % @{reference_elevation:g}°",
                   f"wrong % @{grazing:g}°", f"tunnel % @{reference_elevation:g}°",
                   f"tunnel % @{grazing:g}°", "cpu ms"])
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for label in labels:
            ref = merged.get((field, scale, label, reference_elevation))
            low = merged.get((field, scale, label, grazing))
            if ref is None or low is None:
                continue
            cells = [label, _fmt(ref["fetches"]["mean"]), _fmt(ref["fetches"]["max"]),
                     _fmt(ref["fetches"].get("group_max_mean", ref["fetches"]["max"]))]
            for e in elevations:
                row = merged.get((field, scale, label, e))
                cells.append(_fmt(row["uv_error_texels"]["p95"]) if row else "")
            cells += [_fmt(low["uv_error_texels"]["p99"]), _pct(ref["wrong_hit_rate"]),
                      _pct(low["wrong_hit_rate"]), _pct(ref["tunnelling_rate"]),
                      _pct(low["tunnelling_rate"]), f"{ref['cpu_ms']:.1f}"]
            lines.append("| " + " | ".join(cells) + " |")
        plot = f"pareto_{_slug(field)}_s{scale:g}.png"
        if plot in plot_names:
            lines += ["", f"![p95 UV error against mean fetches, {field}, scale {scale:g}]"
                          f"({plot})"]
        lines.append("")

    lines += _convergence_table(rows)
    lines += _glsl_gate_table(report.get("glsl_gates", []))
    lines += _glsl_table(report.get("glsl", []), report.get("renderer"))
    lines += _shadow_table(rows, labels) + _silhouette_table(merged, labels, reference_elevation,
                                                             grazing)
    lines += _filter_table(report.get("filters", []))
    lines += ["## Stiff and extreme cases", "", "| case | expected | result | observed |",
              "|---|---|---|---|"]
    for case in report.get("stiff", []):
        observed = ", ".join(f"{k} {_fmt(v) if isinstance(v, float) else v}"
                             for k, v in case["observed"].items())
        lines.append(f"| {case['name']} | {case['expected']} | "
                     f"{'pass' if case['passed'] else '**FAIL**'} | {observed} |")
    lines += ["", "## Cost of the ground truth", "",
              "| elevation | cells walked (mean) | max | ms per view (mean) |", "|---|---|---|---|"]
    for e, group in sorted(_group(report["truth"], "elevation_deg").items(), reverse=True):
        lines.append(f"| {e[0]:g}° | {np.mean([g['cells_mean'] for g in group]):.1f} | "
                     f"{max(g['cells_max'] for g in group)} | "
                     f"{np.mean([g['ms'] for g in group]):.1f} |")
    lines.append("")
    return "\n".join(lines)


def _convergence_table(rows):
    """Rows of methods that claim the exact hit (maxmip): per field and scale the largest
    share of rays not converged over the views, and at which view (docs/maxmip.md)."""
    claimed = [r for r in rows if "nonconverged_rate" in r]
    if not claimed:
        return []
    lines = ["## Exactness: rays not converged", "",
             "Methods that claim the exact first hit flag each ray whose walk ran out of its "
             "iteration budget (too shallow, never through the surface); the worst view per "
             "field and scale.", "", "| field | scale | method | not converged (worst view) | "
             "view |", "|---|---|---|---|---|"]
    for key, group in sorted(_group(claimed, "field", "scale", "label").items()):
        worst = max(group, key=lambda r: r["nonconverged_rate"])
        lines.append(f"| {key[0]} | {key[1]:g} | {key[2]} | "
                     f"{100 * worst['nonconverged_rate']:.3g} % | "
                     f"{worst['elevation_deg']:g}°/{worst['azimuth_deg']:g}° |")
    return lines + [""]


def _filter_table(rows):
    if not rows:
        return []
    periods = sorted({r["period_texels"] for r in rows}, reverse=True)
    names = list(dict.fromkeys(r["filter"] for r in rows))
    first = rows[0]
    lines = ["## Normal-map filters against the analytic normal", "",
             f"h = ½ + ½·sin(2πx/P)·sin(2πy/P) on {first['size']}², scale {first['scale']:g}; "
             "angle to the exact normal in degrees (mean / p95) per period P, throughput of "
             "normals.from_height (best of 3).", "",
             "| filter | " + " | ".join(f"P = {p:g}" for p in periods) + " | MP/s |",
             "|---|" + "---|" * (len(periods) + 1)]
    for name in names:
        mine = {r["period_texels"]: r for r in rows if r["filter"] == name}
        cells = [f"{mine[p]['angle_deg']['mean']:.3g} / {mine[p]['angle_deg']['p95']:.3g}"
                 for p in periods]
        rate = np.median([r["mp_per_s"] for r in mine.values()])
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {rate:.0f} |")
    return lines + [""]


def _glsl_gate_table(gates):
    if not gates:
        return []
    lines = ["## GLSL against the CPU reference: the gates", "",
             "Per field and method, every view's pixels together; the reference traces from "
             "the GPU's own float32 inputs. Gates: fetch counts equal on ≥ 99.9 % of pixels, "
             "UV p99 difference ≤ 1e-3 texel. Views outside the gate on their own are "
             "ill-conditioned when one float32 ulp on the reference's inputs moves its own "
             "answer past the gate.", "",
             "The gates are the issue's for R32F heights (32 bits); 16 and 8 bits show the "
             "same comparison with the integer textures a baked PNG gives.", "",
             "| field | bits | method | pixels | fetches equal % | UV diff p99 | gate | "
             "views within | ill-conditioned views (GPU within their sensitivity) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for g in gates:
        lines.append(f"| {g['field']} | {g.get('height_bits', 32)} | {g['label']} | "
                     f"{g['pixels']} | "
                     f"{100 * g['fetch_equal_rate']:.3f} | {_fmt(g['uv_diff_texels']['p99'])} | "
                     f"{'met' if g['meets_gate'] else 'MISSED'} | "
                     f"{g['rows_within']} of {g['rows']} | "
                     f"{g['rows_ill_conditioned']} ({g['rows_within_sensitivity']}) |")
    return lines + [""]


def _glsl_table(rows, renderer):
    if not rows:
        return []
    lines = [f"## GLSL study mode against the CPU reference ({renderer})", "",
             "Perspective views of the flat quad (camera_for_view), RGBA32F surface map. "
             "Gates: fetch counts equal on ≥ 99.9 % of pixels, UV p99 difference ≤ 1e-3 texel.",
             "", "| field | elevation | azimuth | method | pixels | ms/frame | fetches equal % | "
             "UV diff p99 (texels) | GPU p95 error | CPU p95 error | GPU non-finite |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "error" in r:
            lines.append(f"| {r['field']} | {r.get('height_bits', 32)} | "
                         f"{r['elevation_deg']:g}° | {r['azimuth_deg']:g}° | "
                         f"{r['label']} | not rendered: {r['error']} |||||||||")
            continue
        lines.append(f"| {r['field']} | {r.get('height_bits', 32)} | "
                     f"{r['elevation_deg']:g}° | {r['azimuth_deg']:g}° | "
                     f"{r['label']} | {r['pixels']} | {r['frame_ms']:.2f} | "
                     f"{100 * r['fetch_equal_rate']:.2f} | {_fmt(r['uv_diff_texels']['p99'])} | "
                     f"{_fmt(r['reference_sensitivity']['uv_diff_texels']['p99'])} | "
                     f"{100 * r['closed_form']['fetch_equal_rate']:.2f} / "
                     f"{_fmt(r['closed_form']['uv_diff_texels']['p99'])} | "
                     f"{_fmt(r['gl']['uv_error_texels']['p95'])} | "
                     f"{_fmt(r['cpu']['uv_error_texels']['p95'])} | {r['gl_nonfinite']} |")
    return lines + [""]


def _shadow_fetches(shadows) -> str:
    """Mean shadow fetches per pixel of a group ('' for reports written before they were
    recorded)."""
    values = [x["fetches_mean"] for x in shadows if "fetches_mean" in x]
    return f"{np.mean(values):.1f}" if values else ""


def _shadow_table(rows, labels):
    with_shadow = [r for r in rows if "shadow" in r]
    if not with_shadow:
        return []
    lines = ["## Soft shadows against exact visibility", "",
             "Thesis soft shadow (n_s samples) at the method's uv' — for maxmip its disc "
             "light traced through the max pyramid (the truth's radius and directions) — "
             "against the exact hard visibility and the disc-light fraction at the exact hit; "
             "mean over every view and field of each scale; shadow fetches per pixel.", "",
             "| method | scale | mean abs error (hard) | flipped lit/shadow % | "
             "mean abs error (disc) | shadow fetches |", "|---|---|---|---|---|---|"]
    for (label, scale), group in sorted(_group(with_shadow, "label", "scale").items(),
                                        key=lambda kv: (labels.index(kv[0][0])
                                                        if kv[0][0] in labels else 99,
                                                        kv[0][1])):
        s = [g["shadow"] for g in group]
        lines.append(f"| {label} | {scale:g} | "
                     f"{np.mean([x['hard_mean_abs_error'] for x in s]):.3f} | "
                     f"{100 * np.mean([x['flipped_rate'] for x in s]):.1f} | "
                     f"{np.mean([x.get('soft_mean_abs_error', 0.0) for x in s]):.3f} | "
                     f"{_shadow_fetches(s)} |")
    return lines + [""]


def _silhouette_table(merged, labels, reference_elevation, grazing):
    lines = ["## Silhouettes (thesis 3.2) against the exact answer", "",
             "Rates over all fields and scales of fragments the bounds test keeps although the "
             "exact hit leaves [0, 1]² (false keep) and discards although it stays inside "
             "(false discard).", "",
             f"| method | false keep % @{reference_elevation:g}° | false discard % "
             f"@{reference_elevation:g}° | false keep % @{grazing:g}° | false discard % "
             f"@{grazing:g}° |", "|---|---|---|---|---|"]
    for label in labels:
        cells = [label]
        for e in (reference_elevation, grazing):
            group = [r for k, r in merged.items() if k[2] == label and k[3] == e]
            if not group:
                cells += ["", ""]
                continue
            cells.append(_pct(np.mean([g["silhouette"]["false_keep"] for g in group])))
            cells.append(_pct(np.mean([g["silhouette"]["false_discard"] for g in group])))
        lines.append("| " + " | ".join(cells) + " |")
    return lines + [""]


def pareto_image(rows, field: str, scale: float, *, panel=(360, 260)) -> np.ndarray:
    """(H, W, 3) uint8 RGB: one panel per elevation, p95 UV error (texels, log10, floored at
    1e-3) against mean fetches per pixel (log2), worst azimuth per configuration; per method
    a filled dot and a line through its Pareto front (no cheaper configuration of the method
    is as accurate), hollow dots for its dominated configurations."""
    import cv2

    merged = worst_over_azimuths(rows)
    elevations = sorted({k[3] for k in merged}, reverse=True)
    methods = list(dict.fromkeys(r["method"] for r in rows))
    colours = dict(COLOURS)
    for i, m in enumerate(m for m in methods if m not in colours):
        colours[m] = EXTRA_COLOURS[i % len(EXTRA_COLOURS)]
    cols = min(5, len(elevations))
    grid_rows = math.ceil(len(elevations) / cols)
    pw, ph = panel
    legend_h = 28
    title_h = 30
    image = np.full((title_h + grid_rows * ph + legend_h, cols * pw, 3), 255, np.uint8)
    font = cv2.FONT_HERSHEY_SIMPLEX
    cv2.putText(image, f"{field}, scale {scale:g}: p95 UV error (texels) vs mean fetches/pixel",
                (8, 20), font, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    fetch = [r["fetches"]["mean"] for r in merged.values()]
    x_lo, x_hi = math.log2(max(min(fetch), 0.5)), math.log2(max(max(fetch), 1.0)) + 0.1
    y_lo, y_hi = -3.0, max(1.0, math.ceil(math.log10(max(
        max(r["uv_error_texels"]["p95"] for r in merged.values()), 1e-3))))
    left, right, top, bottom = 44, 10, 22, 28
    for index, elevation in enumerate(elevations):
        ox = (index % cols) * pw
        oy = title_h + (index // cols) * ph
        x0, x1, y0, y1 = ox + left, ox + pw - right, oy + top, oy + ph - bottom

        def px(fetches):
            f = (math.log2(max(fetches, 0.5)) - x_lo) / max(x_hi - x_lo, 1e-9)
            return int(round(x0 + f * (x1 - x0)))

        def py(error):
            f = (math.log10(max(error, 1e-3)) - y_lo) / (y_hi - y_lo)
            return int(round(y1 - f * (y1 - y0)))

        cv2.rectangle(image, (x0, y0), (x1, y1), (0, 0, 0), 1)
        for decade in range(int(y_lo), int(y_hi) + 1):
            y = py(10.0 ** decade)
            cv2.line(image, (x0, y), (x1, y), (225, 225, 225), 1)
            cv2.putText(image, f"1e{decade}", (ox + 4, y + 4), font, 0.33, (0, 0, 0), 1,
                        cv2.LINE_AA)
        y_one = py(1.0)
        cv2.line(image, (x0, y_one), (x1, y_one), (200, 120, 120), 1)
        for power in range(int(math.floor(x_lo)), int(math.ceil(x_hi)) + 1):
            if 2 ** power < 0.5:
                continue
            x = px(2 ** power)
            if x0 <= x <= x1:
                cv2.line(image, (x, y1), (x, y1 + 3), (0, 0, 0), 1)
                cv2.putText(image, f"{2 ** power:g}", (x - 6, y1 + 14), font, 0.33, (0, 0, 0), 1,
                            cv2.LINE_AA)
        cv2.putText(image, f"{elevation:g} deg", (x0 + 4, y0 + 14), font, 0.42, (0, 0, 0), 1,
                    cv2.LINE_AA)
        for method in methods:
            points = sorted((r["fetches"]["mean"], r["uv_error_texels"]["p95"])
                            for k, r in merged.items() if k[3] == elevation
                            and r["method"] == method)
            front, best = [], math.inf
            for f, e in points:
                if e < best:
                    front.append((px(f), py(e)))
                    best = e
            colour = colours[method]
            for a, b in zip(front, front[1:]):
                cv2.line(image, a, b, colour, 2, cv2.LINE_AA)
            for f, e in points:
                cv2.circle(image, (px(f), py(e)), 3, colour, 1, cv2.LINE_AA)
            for p in front:
                cv2.circle(image, p, 3, colour, -1, cv2.LINE_AA)
    x = 8
    y = image.shape[0] - 9
    for method in methods:
        cv2.rectangle(image, (x, y - 9), (x + 12, y + 1), colours[method], -1)
        cv2.putText(image, method, (x + 16, y), font, 0.42, (0, 0, 0), 1, cv2.LINE_AA)
        x += 24 + 9 * len(method)
    return image


def load(path: str | os.PathLike) -> dict:
    """Read a report.json; raises ValueError when its schema is not this version's."""
    with open(path, encoding="utf-8") as handle:
        report = json.load(handle)
    if report.get("schema") != SCHEMA:
        raise ValueError(f"{os.fspath(path)}: schema {report.get('schema')!r}, expected {SCHEMA}")
    return report
