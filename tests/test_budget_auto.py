"""``method = "auto"`` with ``error_budget``: TOML errors, the choice on every sample material
(meets its budget in the study's own measurement, costs fewer fetches than POM-32), and a
bake that resolves it before planning and reports what it chose (issue 7, item 5c)."""

from __future__ import annotations

import json
import textwrap
from dataclasses import replace

import numpy as np
import pytest

from surfmaps.bake.scene import bake_scene
from surfmaps.errors import MaterialError, UsageError
from surfmaps.files import resources
from surfmaps.material import plan, surface
from surfmaps.material.inputs import load_bake_input
from surfmaps.material.records import AUTO, METHODS, Material, load_material, load_scene
from surfmaps.select import budget, measure
from surfmaps.study import runner

from conftest import SAMPLES, error_of, write

MATERIALS = SAMPLES / "scenes" / "materials"
SAMPLE_NAMES = ("bricks", "cobblestones", "wood_planks", "rock", "bump_chart")
#: The check's setting: a 1-texel p95 budget holding at 20° and above. POM-32 (what a user
#: would otherwise pick) meets it on every sample material, so "cheaper" is a fair comparison.
BUDGET, ELEVATION = 1.0, 20.0
CHECK_RAYS = 64    # the study's full-run grid (rays² per view)



# ------------------------------------------------------------------------------------------
# TOML

def test_auto_loads_with_a_budget(folder):
    path = write(folder, "m.toml", """
        method = "auto"
        height_map = "h.png"
        error_budget = 0.5
        budget_elevation_deg = 15
    """)
    m = load_material(path)
    assert (m.method, m.error_budget, m.budget_elevation_deg) == ("auto", 0.5, 15.0)
    assert AUTO not in METHODS  # never a method plan/shaders/writers know
    default = load_material(write(folder, "d.toml", 'method = "auto"\nheight_map = "h.png"\n'
                                                    'error_budget = 2\n'))
    assert default.budget_elevation_deg == 10.0


@pytest.mark.parametrize("text, expected", [
    ('method = "auto"\nheight_map = "h.png"\n',
     'method: method = "auto" needs error_budget'),
    ('method = "auto"\nheight_map = "h.png"\nerror_budget = 0\n',
     "error_budget: must be a number in (0, 10000], not 0"),
    ('method = "auto"\nheight_map = "h.png"\nerror_budget = -1\n',
     "error_budget: must be a number in (0, 10000], not -1"),
    ('method = "auto"\nheight_map = "h.png"\nerror_budget = "1"\n',
     "error_budget: must be a number in (0, 10000], not '1'"),
    ('method = "auto"\nheight_map = "h.png"\nerror_budget = 1\nbudget_elevation_deg = 0\n',
     "budget_elevation_deg: must be a number in [1, 90], not 0"),
    ('method = "auto"\nheight_map = "h.png"\nerror_budget = 1\nbudget_elevation_deg = 91\n',
     "budget_elevation_deg: must be a number in [1, 90], not 91"),
    # 1e-300 was taken: Λ = scale·N·cot(e) of 10^300 texels, a measurement that never ended
    ('method = "auto"\nheight_map = "h.png"\nerror_budget = 1\nbudget_elevation_deg = 1e-300\n',
     "budget_elevation_deg: must be a number in [1, 90], not 1e-300"),
    ('method = "auto"\nheight_map = "h.png"\nerror_budget = 1e300\n',
     "error_budget: must be a number in (0, 10000], not 1e+300"),
    ('method = "auto"\nerror_budget = 1\n', "height_map: is missing: method auto"),
    ('method = "pom"\nheight_map = "h.png"\nerror_budget = 1\n',
     'error_budget: goes with method = "auto"'),
    ('method = "pom"\nheight_map = "h.png"\nbudget_elevation_deg = 5\n',
     'budget_elevation_deg: goes with method = "auto"'),
    ('method = "auto"\nheight_map = "h.png"\nerror_budjet = 1\n',
     "error_budjet: unknown key; did you mean 'error_budget'?"),
])
def test_auto_errors_name_file_and_key(folder, text, expected):
    path = write(folder, "m.toml", text)
    message = error_of(load_material, path)
    assert message.startswith(f"{path}: "), message
    assert expected in message, message


def test_scene_errors_carry_the_key_path(folder):
    write(folder, "base.toml", 'method = "pom"\nheight_map = "h.png"\n')
    path = write(folder, "scene.toml", """
        [materials.wall]
        file = "base.toml"
        method = "auto"
        [[meshes]]
        source = "quad"
        material = "wall"
    """)
    assert "scene.toml: materials.wall.method: method = \"auto\" needs error_budget" in \
        error_of(load_scene, path)
    # a file's auto material overridden by a concrete method loses its budget
    write(folder, "auto.toml", 'method = "auto"\nheight_map = "h.png"\nerror_budget = 1\n')
    path = write(folder, "scene2.toml", """
        [materials.wall]
        file = "auto.toml"
        method = "relief"
        [[meshes]]
        source = "quad"
        material = "wall"
    """)
    wall = load_scene(path).materials["wall"]
    assert (wall.method, wall.error_budget) == ("relief", None)


def test_plan_refuses_an_unresolved_auto_material():
    with pytest.raises(UsageError, match="resolved"):
        plan.needs(Material(name="x", method="auto", height_map="h.png", error_budget=1.0))


# ------------------------------------------------------------------------------------------
# The choice on the sample materials

def sample_auto(name: str) -> Material:
    return replace(load_material(MATERIALS / f"{name}.toml"), method="auto",
                   error_budget=BUDGET, budget_elevation_deg=ELEVATION)


def study_numbers(height, scale, configs, rays=CHECK_RAYS) -> dict:
    """label -> (worst-azimuth p95 at ELEVATION and every study elevation above, mean
    fetches, mean of 8×4 group maxima at ELEVATION): the study's own measurement (its runner
    and full-run grid of 64² rays per view, azimuths 0° and 45°), one truth for all configs."""
    from surfmaps.reference.sampling import SurfaceSampler
    from surfmaps.select.measure import worst_over_azimuths

    options = replace(runner.StudyOptions(), size=height.shape[1], rays=(rays, rays),
                      methods=tuple(configs), soft_samples=1)
    sampler = SurfaceSampler(measure.surface_map(height, scale))
    elevations = [e for e in measure.ELEVATIONS_DEG if e >= ELEVATION]
    rows = []
    for elevation in elevations:
        for azimuth in (0.0, 45.0):
            _truth, part = measure.measure_view(height, height, sampler, scale, elevation,
                                               azimuth, options)
            rows += [{"field": "m", "scale": scale, "elevation_deg": elevation, **r}
                     for r in part]
    merged = worst_over_azimuths(rows)
    out = {}
    for config in configs:
        worst = max(merged[("m", scale, config.label, e)]["uv_error_texels"]["p95"]
                    for e in elevations)
        fetches = merged[("m", scale, config.label, ELEVATION)]["fetches"]
        out[config.label] = (worst, fetches["mean"], fetches["group_max_mean"])
    return out


def as_config(material: Material) -> measure.MethodConfig:
    params = {k: getattr(material, k) for k in budget._MEASURED_FIELDS}
    return measure.MethodConfig(material.method, "resolved", tuple(sorted(params.items())))


@pytest.mark.parametrize("name", SAMPLE_NAMES)
@pytest.mark.slow
def test_auto_meets_its_budget_and_costs_less_than_pom32(name):
    material = sample_auto(name)
    height = surface.material_height(material)
    concrete, choice = budget.resolve_material(material, height=height)  # the baker's call
    assert concrete.method in METHODS and concrete.method == choice.method
    assert choice.error_texels <= BUDGET and choice.left_out
    assert all(item["reason"] for item in choice.left_out)
    plan.needs(concrete)  # plannable as it is
    numbers = study_numbers(height, material.scale,
                            [as_config(concrete), measure.fixed_steps("pom", 32)])
    error, mean, group = numbers["resolved"]
    pom_error, pom_mean, pom_group = numbers["pom-32"]
    print(f"{name}: {choice.label} p95 {error:.3g}, fetches mean {mean:.2f} / group max "
          f"{group:.2f} (pom-32: p95 {pom_error:.3g}, {pom_mean:.2f} / {pom_group:.2f})")
    assert error <= BUDGET and pom_error <= BUDGET  # both meet it: a fair comparison
    assert group < pom_group  # the cost the choice minimises (what a GPU pays, 8×4 groups)
    assert mean < pom_mean    # and the per-pixel mean the thesis' tables count


def test_clamped_or_shadowed_materials_leave_out_what_cannot_serve_them():
    base = sample_auto("rock")
    labels = [c.label for c in budget.auto_configs(replace(base, edges="clamp"), 512)]
    assert "maxmip" not in labels and "normal" in labels
    labels = [c.label for c in budget.auto_configs(replace(base, shadows=True), 512)]
    assert "normal" not in labels and "maxmip" in labels
    assert not any("Λ" in label for label in labels)  # Λ configs become fixed step counts


def test_an_unmeetable_budget_is_an_error_naming_the_material():
    material = replace(sample_auto("bricks"), edges="clamp", error_budget=1e-9,
                       budget_elevation_deg=5.0)
    height = surface.material_height(material)[::4, ::4]
    with pytest.raises(MaterialError, match="bricks: error_budget: no method meets 1e-09"):
        budget.resolve_material(material, rays=8, height=height)


def test_a_concrete_material_passes_through():
    material = load_material(MATERIALS / "bricks.toml")
    assert budget.resolve_material(material) == (material, None)


# ------------------------------------------------------------------------------------------
# The bake

@pytest.mark.slow
def test_bake_resolves_auto_before_planning_and_reports_it(tmp_path):
    scene_path = tmp_path / "scene.toml"
    scene_path.write_text(textwrap.dedent(f"""
        [materials.wood]
        file = "{(MATERIALS / 'wood_planks.toml').as_posix()}"
        method = "auto"
        error_budget = {BUDGET}
        budget_elevation_deg = {ELEVATION}
        [materials.chart]
        file = "{(MATERIALS / 'bump_chart.toml').as_posix()}"
        [[meshes]]
        source = "quad"
        material = "wood"
        [[meshes]]
        source = "cube"
        material = "chart"
    """))
    # the material files are the repo's, outside the scene's folder: trusted input
    scene = load_bake_input(str(scene_path),
                            policy=resources.policy_for(scene_path, allow_outside=True))
    result = bake_scene(scene, tmp_path / "out", ("glb", "osgt"), validate=False)
    assert scene.materials["wood"].method == "auto"  # the input is not changed
    auto = result.auto["wood"]
    assert auto["method"] in METHODS and auto["error_texels"] <= BUDGET
    assert auto["elevation_deg"] == ELEVATION and auto["error_budget_texels"] == BUDGET
    # seconds recorded, not bounded: a timing bound fails on a loaded machine (house rule)
    assert auto["fetches"] > 0 and auto["left_out"] and 0 < auto["seconds"] < float("inf")
    assert "chart" not in result.auto
    for scene_plan in result.plans.values():
        assert scene_plan.plans["wood"].method == auto["method"]
    data = json.loads(json.dumps(result.as_dict(), default=str))
    assert data["auto"]["wood"]["chosen"] == auto["chosen"]
    with open(tmp_path / "out" / "scene.osgt", encoding="utf-8") as handle:
        assert f"METHOD_{auto['method'].upper()}" in handle.read()


@pytest.mark.slow
def test_bake_cli_logs_the_choice(tmp_path):
    import subprocess
    import sys

    material = tmp_path / "wood.toml"
    material.write_text(textwrap.dedent(f"""
        method = "auto"
        height_map = "{(SAMPLES / 'wood_planks_height.png').as_posix()}"
        scale = 0.02
        error_budget = {BUDGET}
        budget_elevation_deg = {ELEVATION}
    """))
    run = subprocess.run([sys.executable, "-m", "surfmaps.cli.main", "bake", str(material),
                          "--mesh", "quad", "-o", str(tmp_path / "out"), "--no-validate", "-v",
                          "--allow-outside-root"],  # the height map is the repo's sample
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert "auto wood: " in run.stderr and f"≤ budget {BUDGET:g} at ≥ {ELEVATION:g}°" in \
        run.stderr, run.stderr
    assert "left out" in run.stderr


def test_preview_and_validate_inputs_resolve_auto_too(tmp_path):
    from surfmaps.select.budget import load_input

    material = tmp_path / "wood.toml"
    material.write_text(f'method = "auto"\nheight_map = "'
                        f'{(SAMPLES / "wood_planks_height.png").as_posix()}"\nscale = 0.02\n'
                        f'error_budget = {BUDGET}\nbudget_elevation_deg = {ELEVATION}\n')
    trusted = resources.policy_for(material, allow_outside=True)  # the repo's sample map
    (loaded,) = load_input(material, policy=trusted).materials
    assert loaded.method in METHODS


# ------------------------------------------------------------------------------------------
# Every azimuth (issue 21 item 19)

def sawtooth_terraces(size: int = 64, teeth: int = 16):
    """Relief along u only: h = frac(teeth·u), cliffs all facing one way; constant along v, so
    not symmetric under a 90° turn (a view along v sees no relief change, one along u every
    cliff)."""
    u = (np.arange(size) + 0.5) / size
    return np.tile(((u * teeth) % 1.0).astype(np.float32), (size, 1))


def fresh_uniform_p95(height, material, elevation, count, seed):
    """p95 UV error (texels) of ``material``'s CPU tracer on ``count`` fresh rays with uniform
    entry points and uniform azimuths over the circle, against the brute-force oracle
    (tests/bilinear_oracle.py, which shares no code with the ground truth auto measures with)."""
    from surfmaps.reference import methods as reference
    from surfmaps.reference.sampling import SurfaceSampler
    from surfmaps.select import measure

    from bilinear_oracle import first_hit_depth

    rows, cols = height.shape
    rng = np.random.default_rng(seed)
    uv = rng.random((count, 2))
    azimuth = np.radians(rng.random(count) * 360.0)
    e = np.radians(elevation)
    view = np.stack([np.sin(azimuth) * np.cos(e), -np.cos(azimuth) * np.cos(e),
                     np.full(count, np.sin(e))], -1)
    run = -view[:, :2] / view[:, 2:] * material.scale  # uv moved over the whole depth
    depth = first_hit_depth(np.ascontiguousarray(height[::-1], dtype=np.float64),
                            uv[:, 0] * cols - 0.5, uv[:, 1] * rows - 0.5,
                            run[:, 0] * cols, run[:, 1] * rows)
    truth = uv + run * depth[:, None]
    result = reference.METHOD_FUNCTIONS[material.method](
        uv, view, SurfaceSampler(measure.surface_map(height, material.scale)), material)
    delta = (np.asarray(result.uv) - truth) * (cols, rows)
    delta = (delta + (cols / 2, rows / 2)) % (cols, rows) - (cols / 2, rows / 2)  # it tiles
    return float(np.percentile(np.hypot(delta[:, 0], delta[:, 1]), 95))


@pytest.mark.slow
def test_auto_meets_its_budget_at_every_azimuth_on_relief_along_one_axis():
    """Until issue 21 auto measured the azimuths 0° and 45° only: on these terraces it chose
    pom-12 (p95 0.375 texel there) whose p95 over uniformly random azimuths is 2.8 texels at
    20°. Now every azimuth is measured (a view whose rays each have their own uniform
    azimuth, besides 0° and 45°), and the choice meets the budget on fresh rays with uniform
    azimuths at every elevation at and above 20°."""
    height = sawtooth_terraces()
    material = Material(name="terraces", method="auto", height_map="terraces.png", scale=0.05,
                        error_budget=BUDGET, budget_elevation_deg=ELEVATION)
    concrete, choice = budget.resolve_material(material, height=height)
    assert choice.error_texels <= BUDGET
    for elevation in (e for e in measure.ELEVATIONS_DEG if e >= ELEVATION):
        # 800 fresh rays: the p95's own sampling error is a few % of the rays' spread
        assert fresh_uniform_p95(height, concrete, elevation, 800, 7) <= BUDGET, elevation
