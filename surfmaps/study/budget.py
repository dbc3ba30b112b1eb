"""Choosing the cheapest method that meets an error budget, from the study's measured rows.

This is the selection rule of ``method = "auto"`` (issue 7, item 5c): given a report's rows
for one height field and scale, an ``error_budget`` in texels and the grazing elevation the
budget is stated at, keep the configurations whose worst-azimuth p95 UV error is within the
budget at that elevation and at every measured elevation above it, and pick the one with the
fewest fetches per pixel at that elevation (the 8×4 group maximum by default: what a GPU pays).
The baker's side (a Material field, plan.needs, the bake report) belongs to the materials and
plan modules; this function is what they would call.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from surfmaps.study.report import worst_over_azimuths


@dataclass
class Choice:
    """label/method/params of the chosen configuration (None when nothing meets the budget),
    its error (texels) and cost (fetches) at the stated elevation; left_out: [{label, error,
    cost, reason}] for every other configuration, cheapest first."""

    label: str | None
    method: str | None
    params: dict
    error_texels: float
    fetches: float
    left_out: list = field(default_factory=list)

    def as_dict(self) -> dict:
        return {"label": self.label, "method": self.method, "params": self.params,
                "error_texels": self.error_texels, "fetches": self.fetches,
                "left_out": self.left_out}


def cheapest(rows, *, field_name: str, scale: float, budget_texels: float,
             elevation_deg: float, statistic: str = "p95",
             cost: str = "group_max_mean", methods=None) -> Choice:
    """The cheapest configuration of ``rows`` (report rows) meeting the budget (module doc).

    field_name, scale: which field's rows; statistic: key of uv_error_texels; cost: key of
    fetches; methods: restrict to these method names. Raises ValueError when the rows have
    no data at ``elevation_deg`` for that field and scale."""
    merged = worst_over_azimuths([r for r in rows if r["field"] == field_name
                                  and r["scale"] == scale
                                  and (methods is None or r["method"] in methods)])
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
        worst = max(r["uv_error_texels"][statistic] for r in above)
        spend = at["fetches"].get(cost, at["fetches"]["mean"])
        candidates.append((spend, worst, label, at))
    candidates.sort(key=lambda c: (c[0], c[1]))
    chosen = next((c for c in candidates if c[1] <= budget_texels), None)
    left_out = []
    for spend, worst, label, _row in candidates:
        if chosen is not None and label == chosen[2]:
            continue
        reason = (f"{statistic} {worst:.3g} texels > budget {budget_texels:g}"
                  if worst > budget_texels else "costs more")
        left_out.append({"label": label, "error": worst, "cost": spend, "reason": reason})
    if chosen is None:
        return Choice(None, None, {}, float("nan"), float("nan"), left_out)
    spend, worst, label, row = chosen
    return Choice(label, row["method"], dict(row["params"]), worst, spend, left_out)


def choose_for_height(height, scale: float, *, budget_texels: float, elevation_deg: float,
                      configs=None, rays: int = 32, azimuths=(0.0, 45.0),
                      elevations=None, cost: str = "group_max_mean") -> Choice:
    """Measure ``configs`` (default: runner.method_grid()) on this height map at the stated
    elevation and every study elevation above it, then pick with ``cheapest``.

    height (H, W) in [0, 1] (the material's own map; tiling for maxmip, any size),
    scale its relief depth, rays² entry points per view. About 1–3 s at 256² on one core.
    This is what a baker would call for ``method = "auto"`` with ``error_budget`` (texels) at
    ``elevation_deg``; the returned Choice lists what it left out and why."""
    from dataclasses import replace

    import numpy as np

    from surfmaps.reference.sampling import SurfaceSampler
    from surfmaps.study import runner

    height = np.asarray(height, dtype=np.float32)
    configs = tuple(configs or runner.method_grid())
    if elevations is None:
        elevations = [e for e in runner.ELEVATIONS_DEG if e >= elevation_deg]
        if elevation_deg not in elevations:
            elevations.append(float(elevation_deg))
    options = replace(runner.StudyOptions(), size=height.shape[1], rays=(rays, rays),
                      methods=configs, soft_samples=1)
    sampler = SurfaceSampler(runner.surface_map(height, scale))
    rows = []
    for elevation in elevations:
        for azimuth in azimuths:
            _truth, part = runner.measure_view(height, height, sampler, scale, elevation,
                                               azimuth, options)
            rows += [{"field": "material", "scale": scale, "elevation_deg": elevation,
                      "azimuth_deg": azimuth, **row} for row in part]
    return cheapest(rows, field_name="material", scale=scale, budget_texels=budget_texels,
                    elevation_deg=elevation_deg, cost=cost)
