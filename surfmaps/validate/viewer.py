"""The three.js plugin's traced uv against the CPU reference, in headless Chromium.

``validate_three(path)`` loads a glTF asset in the page (surfmaps.render.three_viewer) with the
SURFMAPS_parallax plugin and, at each view of the whole-asset check
(``asset_validate.DEFAULT_VIEWS``, framed by ``asset_preview.asset_camera``), reads the
plugin's debug outputs: per pixel the traced uv, ray depth and fetch count, the entry uv and
the tangent-space view the fragment computed, and which patched material drew it. For every
patched material ``asset_validate.compare_study`` traces the same rays with
``reference.quad.trace_rays`` on the texels WebGL holds for its surface map (read back with
texelFetch: a browser decodes a 16-bit PNG to 8 bits, so these are what the plugin samples)
and applies the gates of the GLSL check (``validate.Tolerances``: fetch counts, uv p99,
silhouette agreement, no NaN/Inf). Self-shadowing is off in the debug outputs, as in the GLSL
whole-asset check. Any console warning or error of the page fails the validation.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from surfmaps.gltf import document as gltf_document
from surfmaps.mesh import silhouette
from surfmaps.render import asset_preview, three_viewer
from surfmaps.validate import Tolerances
from surfmaps.validate import asset as asset_validate


@dataclass
class ThreeValidation:
    """reports: an ``asset_validate.PartReport`` per patched material and view; console: the
    page's warnings and errors; renderer: WebGL's renderer string; three: three.js' REVISION;
    texel_codes: per material, the largest difference between the asset's surface texels and
    WebGL's, in 8-bit codes (a browser decodes a 16-bit PNG to 8 bits)."""

    reports: list
    console: list = field(default_factory=list)
    renderer: str = ""
    three: str = ""
    texel_codes: dict = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return not self.console and all(r.passed for r in self.reports)

    def as_dict(self) -> dict:
        return {"passed": self.passed, "renderer": self.renderer, "three": self.three,
                "console": self.console, "texel_codes": self.texel_codes,
                "reports": [r.as_dict() for r in self.reports]}


@dataclass
class _Study:
    """The RenderResult fields compare_study reads."""

    image: np.ndarray
    study_entry_uv: np.ndarray
    study_view: np.ndarray


def _part_for(asset: asset_preview.Asset, doc, record: three_viewer.ThreeRecord):
    """The asset part drawn with ``record``'s glTF material (read as load_gltf_asset reads
    it) and, with silhouettes, its uv bounds; None when there is none."""
    material = asset_preview.gltf_material(doc, record.material, {}, [])[0]
    for part in asset.parts:
        if part.material != material:
            continue
        if record.bounds is None or not part.material.silhouettes:
            return part
        u0, u1, v0, v1 = silhouette.uv_bounds(part.mesh).as_vec4()
        if np.allclose([u0, u1, 1 - v1, 1 - v0], record.bounds, atol=1e-6):
            return part
    return None


def _unmatched(record: three_viewer.ThreeRecord, view) -> asset_validate.PartReport:
    """A failing report for a material the plugin patched that no part of the asset has."""
    return asset_validate.PartReport(
        part=record.part, mesh="", material=record.name or f"materials[{record.material}]",
        method=record.method, view=tuple(view), pixels=0, fetch_agreement=0.0,
        uv_p99_texels=0.0, uv_max_texels=0.0, nonfinite=0, kept_mismatch=0.0, passed=False,
        failures=["the plugin patched a material (with these uv bounds) that no part of the "
                  "asset has"])


def validate_three(path: str, *, views=asset_validate.DEFAULT_VIEWS, size=(128, 128),
                   tolerances: Tolerances = Tolerances(), policy=None,
                   timeout: float = 300.0) -> ThreeValidation:
    """The check of the module doc for the glTF asset at ``path`` (policy: which files it may
    refer to, surfmaps.files.resources). Raises RenderUnavailableError (exit code 3) without
    Chromium or when the page fails."""
    asset = asset_preview.load_gltf_asset(path, policy=policy)
    doc = gltf_document.load(path, policy)
    studies, records, page = three_viewer.study_three(path, asset, views, size=size,
                                                      timeout=timeout)
    reports = []
    texel_codes = {}
    for record in records:
        part = _part_for(asset, doc, record)
        if part is None or part.surface_map is None:
            reports.extend(_unmatched(record, study.view) for study in studies)
            continue
        surface = record.surface
        if part.surface_map.shape == surface.shape:
            texel_codes[record.name] = float(np.abs(part.surface_map - surface).max() * 255)
        part = replace(part, material=replace(part.material, shadows=False),
                       surface_map=surface)
        for study in studies:
            mine = np.abs(study.entry[..., 3] + record.part) < 0.5
            image = np.where(mine[..., None], study.trace, np.float32(-1.0))
            gl = _Study(image=image, study_entry_uv=study.entry[..., :2],
                        study_view=study.view_t[..., :3])
            reports.append(asset_validate.compare_study(record.part, part, study.view, gl,
                                                        tolerances))
    console = [f"{entry.get('level')}: {entry.get('text')}" for entry in page.logs]
    return ThreeValidation(reports=reports, console=console,
                           renderer=page.summary.get("renderer", ""),
                           three=str(page.summary.get("three", "")), texel_codes=texel_codes)
