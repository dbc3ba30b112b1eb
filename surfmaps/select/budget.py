"""Choosing the cheapest method that meets an error budget, from the study's measured rows.

This is the selection rule of ``method = "auto"`` (issue 7, item 5c): given a report's rows
for one height field and scale, an ``error_budget`` in texels and the grazing elevation the
budget is stated at, keep the configurations whose worst-azimuth p95 UV error is within the
budget at that elevation and at every measured elevation above it, and pick the one with the
fewest fetches per pixel at that elevation (the 8×4 group maximum by default: what a GPU pays).

The budget promises every view at and above the elevation, so ``method = "auto"`` measures
VIEWS per elevation: the axis and diagonal views 0° and 45° (where relief aligned with the
texel grid is at its worst: a checkerboard seen along its rows), each an orthographic view,
and one view of every azimuth, whose rays each have their own azimuth, independent and
uniform over the circle (surfmaps.select.rays.azimuths), at the same stratified entry points.
A configuration passes where each view's p95 (or its bound) is within the budget; the
every-azimuth view's is then a bound on the p95 over uniformly random entry points and
azimuths (its rays are independent, each uniform over its entry stratum and the circle, so
the order-statistic argument of surfmaps.select.rays holds). Costs are averaged over the
three views; in the every-azimuth view neighbouring rays look different ways, so its 8×4
group maxima can be higher than those of a GPU's pixel groups, which share a view (not
measured per method). Until issue 21 only 0° and 45°
were measured: relief that runs along one axis (terraces, cliffs facing one way) was then
up to 16× over budget at 90°.

``resolve_material`` (what the baker calls) screens every configuration on the point p95 of
32² stratified-jittered rays per view (surfmaps.select.rays), then accepts a configuration
only where the 95 % upper confidence bound on its p95 (the distribution-free order-statistic
bound, surfmaps.select.rays.quantile_upper_bound) is within the budget on a fresh set of 64²
rays per view, drawn from a seed derived from the first (both seeds are recorded).
The baker's side (a Material field, plan.needs, the bake report) belongs to the materials and
plan modules; this function is what they would call.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from surfmaps.errors import MaterialError
from surfmaps.material import inputs
from surfmaps.material.records import AUTO, AUTO_BITS, PYRAMID_METHODS
from surfmaps.material.surface import material_height, resolve_material_bits
from surfmaps.reference.sampling import SurfaceSampler
from surfmaps.select import measure
from surfmaps.select import rays as rays_module
from surfmaps.select.measure import worst_over_azimuths

#: The views ``method = "auto"`` measures at each elevation, as (azimuth, span) in degrees:
#: span 0 is one orthographic view at that azimuth, span 360 every azimuth (each ray its own,
#: uniform over the circle; module doc).
VIEWS = ((0.0, 0.0), (45.0, 0.0), (0.0, 360.0))


@dataclass
class Choice:
    """label/method/params of the chosen configuration (None when nothing meets the budget),
    its error (texels: the ``statistic`` it was chosen on, worst over the views) and cost
    (fetches) at the stated elevation; left_out: [{label, error, cost, reason}] for every
    other configuration, cheapest first (error None where too few valid rays gave no bound);
    statistic: the key of uv_error_texels compared with the budget; seeds: {pass: seed} of
    the rays measured, rays: {pass: rays per view}; p95_texels: the point p95 of the pass
    that chose (worst over the views)."""

    label: str | None
    method: str | None
    params: dict
    error_texels: float
    fetches: float
    left_out: list = field(default_factory=list)
    statistic: str = "p95"
    seeds: dict = field(default_factory=dict)
    rays: dict = field(default_factory=dict)
    p95_texels: float | None = None

    def as_dict(self) -> dict:
        return {"label": self.label, "method": self.method, "params": self.params,
                "error_texels": self.error_texels, "fetches": self.fetches,
                "left_out": self.left_out, "statistic": self.statistic, "seeds": self.seeds,
                "rays": self.rays, "p95_texels": self.p95_texels}


def cheapest(rows, *, field_name: str, scale: float, budget_texels: float,
             elevation_deg: float, statistic: str = "p95",
             cost: str = "group_max_mean", methods=None) -> Choice:
    """The cheapest configuration of ``rows`` (report rows) meeting the budget (module doc).

    field_name, scale: which field's rows; statistic: key of uv_error_texels; cost: key of
    fetches; methods: restrict to these method names. A missing or None statistic (too few
    valid rays for a bound) never meets the budget. Raises ValueError when the rows have
    no data at ``elevation_deg`` for that field and scale."""
    rows = [r for r in rows if r["field"] == field_name and r["scale"] == scale
            and (methods is None or r["method"] in methods)]
    merged = worst_over_azimuths(rows)
    # the statistic's worst over the azimuths (or sectors) of each (label, elevation): not the
    # statistic of the row with the worst p95, which need not be the worst upper bound
    worst_of: dict = {}
    for r in rows:
        key = (r["label"], r["elevation_deg"])
        worst_of[key] = max(worst_of.get(key, float("-inf")), _statistic(r, statistic))
    labels = sorted({k[2] for k in merged})
    if not any(k[3] == elevation_deg for k in merged):
        raise ValueError(f"no study rows for {field_name} at scale {scale:g} and "
                         f"{elevation_deg:g}°")
    candidates = []
    for label in labels:
        at = merged.get((field_name, scale, label, elevation_deg))
        if at is None:
            continue
        above = [r for k, r in merged.items() if k[2] == label and k[3] >= elevation_deg]
        worst = max(worst_of[(label, k[3])] for k in merged
                    if k[2] == label and k[3] >= elevation_deg)
        p95 = max(r["uv_error_texels"]["p95"] for r in above)
        spend = at["fetches"].get(cost, at["fetches"]["mean"])
        candidates.append((spend, worst, label, at, p95))
    candidates.sort(key=lambda c: (c[0], c[1]))
    chosen = next((c for c in candidates if c[1] <= budget_texels), None)
    left_out = []
    for spend, worst, label, _row, _p95 in candidates:
        if chosen is not None and label == chosen[2]:
            continue
        if worst == float("inf"):
            reason = f"too few valid rays for a {statistic}"
        elif worst > budget_texels:
            reason = f"{statistic} {worst:.3g} texels > budget {budget_texels:g}"
        else:
            reason = "costs more"
        left_out.append({"label": label, "error": worst if worst != float("inf") else None,
                         "cost": spend, "reason": reason})
    if chosen is None:
        return Choice(None, None, {}, float("nan"), float("nan"), left_out, statistic)
    spend, worst, label, row, p95 = chosen
    return Choice(label, row["method"], dict(row["params"]), worst, spend, left_out, statistic,
                  p95_texels=p95)


def _statistic(row, statistic: str) -> float:
    """row's uv_error_texels[statistic], +inf where it is missing or None (no bound)."""
    value = row["uv_error_texels"].get(statistic)
    return float("inf") if value is None else float(value)


def choose_for_height(height, scale: float, *, budget_texels: float, elevation_deg: float,
                      configs=None, rays: int = 32, views=VIEWS, elevations=None,
                      cost: str = "group_max_mean", seed: int = 0,
                      statistic: str = "p95") -> Choice:
    """Measure ``configs`` (default: measure.method_grid()) on this height map at the stated
    elevation and every study elevation above it, then pick with ``cheapest``.

    height (H, W) in [0, 1] (the material's own map; tiling for maxmip, any size),
    scale its relief depth, rays² stratified-jittered entry points per view from ``seed``
    (the same for every view); views: (azimuth, span) pairs (VIEWS: the axis and diagonal
    views and every azimuth, module doc); statistic: "p95" (point estimate) or "p95_upper"
    (its 95 % upper confidence bound), worst over the views. About 2–5 s at 256² on one core.
    This is what a baker would call for ``method = "auto"`` with ``error_budget`` (texels) at
    ``elevation_deg``; the returned Choice lists what it left out and why."""
    height = np.asarray(height, dtype=np.float32)
    configs = tuple(configs or measure.method_grid())
    if elevations is None:
        elevations = [e for e in measure.ELEVATIONS_DEG if e >= elevation_deg]
        if elevation_deg not in elevations:
            elevations.append(float(elevation_deg))
    options = measure.MeasureOptions(rays=(rays, rays), methods=configs, soft_samples=1,
                                     seed=int(seed))
    sampler = SurfaceSampler(measure.surface_map(height, scale))
    rows = []
    for elevation in elevations:
        for azimuth, span in views:
            _truth, part = measure.measure_view(height, height, sampler, scale, elevation,
                                               azimuth, options, span)
            rows += [{"field": "material", "scale": scale, "elevation_deg": elevation,
                      "azimuth_deg": azimuth, "azimuth_span_deg": span, **row}
                     for row in part]
    choice = cheapest(rows, field_name="material", scale=scale, budget_texels=budget_texels,
                      elevation_deg=elevation_deg, cost=cost, statistic=statistic)
    choice.seeds, choice.rays = {"choose": int(seed)}, {"choose": int(rays) ** 2}
    return choice


#: Material fields a study configuration sets (MethodConfig.material); resolve_material copies
#: exactly these from the measured configuration, so the baked material is the one measured.
_MEASURED_FIELDS = ("bias", "iterations", "min_steps", "max_steps", "refinement_steps",
                    "refinement_tolerance_texels")


def auto_ladder() -> tuple:
    """Configurations ``method = "auto"`` measures besides the study grid: the step counts
    between the grid's (POM 12, 20, 24, 28; relief 16/24 with 2 bisections) and the thesis'
    N·V mix with a higher floor (POM 12–32, 16–32). The grid's counts double from one to the
    next; a budget that 16 steps miss and 32 meet is often met by 24 or 28, or by the mix
    that spends its 32 only at grazing views."""
    return (tuple(measure.fixed_steps("pom", m) for m in (12, 20, 24, 28))
            + tuple(measure.fixed_steps("relief", m, refinement_steps=2) for m in (16, 24))
            + tuple(measure.MethodConfig("pom", f"pom-mix-{low}-32",
                                        (("max_steps", 32), ("min_steps", low)))
                    for low in (12, 16)))


def auto_configs(material, size: int, configs=None) -> tuple:
    """The configurations ``method = "auto"`` measures for ``material`` on a size² map.

    configs (default measure.method_grid() + auto_ladder()) with every Λ-rule configuration
    replaced by the
    fixed step count it has at the material's budget elevation (a Material holds step counts,
    not the Λ rule), duplicates dropped; maxmip only with edges = "wrap" (it tiles); "normal"
    left out when the material asks for shadows or silhouettes (it shifts no UV)."""
    out, seen = [], set()
    for config in tuple(configs or measure.method_grid() + auto_ladder()):
        params = dict(config.params)
        if "texels_per_step" in params:
            steps = measure.budget_steps(material.scale, size, material.budget_elevation_deg,
                                        params.pop("texels_per_step"))
            config = measure.fixed_steps(config.method, steps, **params)
        if config.method in PYRAMID_METHODS and material.edges != "wrap":
            continue
        if config.method == "normal" and (material.shadows or material.silhouettes):
            continue
        key = (config.method, tuple(sorted(config.params)))
        if key not in seen:
            seen.add(key)
            out.append(config)
    return tuple(out)


def resolve_material(material, *, rays: int = 32, confirm_rays: int | None = 64,
                     views=VIEWS, configs=None, height=None, batch: int = 4, seed: int = 0):
    """(concrete Material, Choice) for a ``method = "auto"`` material.

    Measures ``auto_configs`` on the material's own height map (``material_height``; or
    ``height`` when given) at ``budget_elevation_deg`` and every study elevation above it
    with rays² entry points per view (``choose_for_height``; ``views`` as there, in both
    passes) and returns a copy of the
    material with the chosen method and the chosen configuration's parameters (bias, steps,
    iterations, refinement steps and texel tolerance as measured), ``error_budget`` kept for
    the record.

    The rays are stratified-jittered (surfmaps.select.rays) from ``seed``. The rays² pass
    screens on the point p95; confirm_rays: the candidates whose p95 is within budget there
    are re-measured, cheapest first and ``batch`` at a time, on confirm_rays² fresh rays
    (seed ``rays.derived_seed(seed, 1)``), where a candidate is accepted only if the 95 %
    upper confidence bound on its p95 (``rays.quantile_upper_bound``, worst over the views)
    is within the budget; the first batch with one accepted gives the choice (its error, the
    bound, and fetches are the confirm pass's). Each candidate the confirm pass tests whose
    true p95 exceeds the budget at some view is accepted with probability ≤ 5 %. None skips
    the confirmation (the choice is then the screen's point p95 alone). About 2–10 s at 512²
    (32² + 64² per view) on one core. A material whose method is not "auto" comes back
    unchanged with Choice None. Raises MaterialError when no configuration meets the budget."""
    if material.method != AUTO:
        return material, None
    if material.error_budget is None or not material.error_budget > 0:
        raise MaterialError(f"{material.name}: error_budget: method = \"auto\" needs a budget "
                            f"> 0 (texels)", path=material.path)
    if material.height_map is None and height is None:
        raise MaterialError(f"{material.name}: height_map: is missing: method auto reads a "
                            f"height map", path=material.path)
    if height is None:
        height = material_height(material)
    chosen_from = auto_configs(material, height.shape[1], configs)
    choice = choose_for_height(height, material.scale, budget_texels=material.error_budget,
                               elevation_deg=material.budget_elevation_deg,
                               configs=chosen_from, rays=rays, views=views, seed=seed)
    if choice.method is not None and confirm_rays:
        choice = _confirm(height, material, choice, chosen_from, confirm_rays, views, batch,
                          rays_module.derived_seed(seed, 1), screen=(seed, rays))
    if choice.method is None:
        best = min((c for c in choice.left_out if c["error"] is not None),
                   key=lambda c: c["error"], default=None)
        hint = (f" (most accurate: {best['label']}, p95 {best['error']:.3g} texels)"
                if best else "")
        raise MaterialError(f"{material.name}: error_budget: no method meets "
                            f"{material.error_budget:g} texels at "
                            f"{material.budget_elevation_deg:g}°{hint}", path=material.path)
    config = next(c for c in chosen_from if c.label == choice.label)
    measured = config.material(material.scale)
    concrete = replace(material, method=choice.method,
                       **{k: getattr(measured, k) for k in _MEASURED_FIELDS})
    return concrete, choice


def auto_report(material, choice, seconds: float | None = None) -> dict:
    """The bake report's record of one auto choice (JSON-ready): budget, elevation, what was
    chosen (label, method, params), its error (``statistic``: the 95 % upper bound on the p95
    after a confirmation pass) and point p95, fetches (8×4 group maximum, mean over pixels)
    at that elevation, the seeds and rays per view of each pass (stratified-jittered,
    surfmaps.select.rays), and every configuration left out with its reason."""
    statistic = {"p95": "p95 UV error",
                 "p95_upper": "95% upper confidence bound on the p95 UV error (order "
                              "statistic, binomial)"}.get(choice.statistic, choice.statistic)
    return {"material": material.name, "error_budget_texels": material.error_budget,
            "elevation_deg": material.budget_elevation_deg, "chosen": choice.label,
            "method": choice.method, "params": choice.params,
            "error_texels": choice.error_texels, "p95_texels": choice.p95_texels,
            "fetches": choice.fetches,
            "statistic": f"{statistic}, worst of the views 0°, 45° and every azimuth, at "
                         f"and above the elevation",
            "cost": "fetches per pixel, mean of 8x4 group maxima",
            "rays": "stratified-jittered entry points", "seeds": choice.seeds,
            "rays_per_view": choice.rays, "seconds": seconds, "left_out": choice.left_out}


def _confirm(height, material, coarse: Choice, configs, rays: int, views, batch: int,
             seed: int, screen: tuple) -> Choice:
    """Re-measure the coarse pass's within-budget candidates (cheapest first, ``batch`` at a
    time) on rays² fresh rays from ``seed`` and return the first batch's choice whose p95
    upper bound meets the budget; the others are left out with the confirm pass's reason.
    Choice(None) when none does. views: (azimuth, span) pairs, as the screen measured;
    screen: (seed, rays per side) of the coarse pass."""
    seeds = {"screen": int(screen[0]), "confirm": int(seed)}
    counts = {"screen": int(screen[1]) ** 2, "confirm": int(rays) ** 2}
    by_label = {c.label: c for c in configs}
    passing = [coarse.label] + [item["label"] for item in coarse.left_out
                                if item["reason"] == "costs more"]
    dropped = []
    for start in range(0, len(passing), batch):
        labels = passing[start:start + batch]
        fine = choose_for_height(height, material.scale, budget_texels=material.error_budget,
                                 elevation_deg=material.budget_elevation_deg,
                                 configs=[by_label[label] for label in labels], rays=rays,
                                 views=views, seed=seed, statistic="p95_upper")
        fine.seeds, fine.rays = seeds, counts
        if fine.method is not None:
            rest = [item for item in coarse.left_out if item["label"] not in labels]
            fine.left_out = dropped + [dict(item, reason=f"{item['reason']} (on {rays}² rays)")
                                       for item in fine.left_out] + rest
            fine.left_out.sort(key=lambda item: item["cost"])
            return fine
        dropped += [dict(item, reason=f"{item['reason']} on {rays}² fresh rays (its p95 met "
                                      f"it on the screening rays)") for item in fine.left_out]
    left_out = dropped + [item for item in coarse.left_out if item["label"] not in passing]
    return Choice(None, None, {}, float("nan"), float("nan"), left_out, "p95_upper", seeds,
                  counts)


def resolve_input(loaded: inputs.PreviewInput) -> inputs.PreviewInput:
    """``loaded`` (surfmaps.material.inputs.load_input) with every ``method = "auto"`` material resolved
    to its concrete one (``resolve_material``, as the baker does), in its list and in its
    scene. Returns ``loaded`` itself when no material is "auto"."""
    loaded = _resolve_each(loaded, lambda m: m.bits == AUTO_BITS, resolve_material_bits)
    return _resolve_each(loaded, lambda m: m.method == AUTO, resolve_material)


def _resolve_each(loaded: inputs.PreviewInput, pending, resolve) -> inputs.PreviewInput:
    """``loaded`` with every material (in its list and in its scene) replaced by
    ``resolve(material)[0]`` when any ``pending(material)``; ``loaded`` itself otherwise."""
    if not any(pending(m) for m in loaded.materials):
        return loaded
    found = [resolve(m)[0] for m in loaded.materials]
    scene = loaded.scene
    if scene is not None:
        scene.materials = {**scene.materials, **{m.name: m for m in found}}
    return replace(loaded, materials=found, scene=scene)


def load_input(path, *, method: str | None = None, scale: float | None = None,
               invert: bool | None = None, policy=None) -> inputs.PreviewInput:
    """``surfmaps.material.inputs.load_input`` with ``method = "auto"`` and ``bits = "auto"`` materials
    resolved (``resolve_input``): what ``surfmaps preview`` and ``validate`` render. policy:
    the surfmaps.files.resources.ResourcePolicy of the input's references (default: from ``path``)."""
    return resolve_input(inputs.load_input(path, method=method, scale=scale, invert=invert,
                                           policy=policy))
