"""The CPU reference on hand-computed cases: sampling, each parallax method, shading, the
closed-form quad view, and stability on extreme inputs (no GPU needed)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from surfmaps.material import parameters
from surfmaps.material.records import MAXMIP_ITERATIONS, Camera, Material, PointLight
from surfmaps.reference import methods
from surfmaps.reference import parallax as ref
from surfmaps.reference.quad import quad_view, render_reference
from surfmaps.reference.sampling import SurfaceSampler, bilinear
from surfmaps.reference.shading import shade


def _surface(height, normal=(0.0, 0.0, 1.0)):
    height = np.asarray(height, dtype=np.float64)
    rgb = np.broadcast_to(np.asarray(normal) * 0.5 + 0.5, height.shape + (3,))
    return np.concatenate([rgb, height[..., None]], axis=2)


def _view(elevation_deg, azimuth_deg=0.0):
    e, a = math.radians(elevation_deg), math.radians(azimuth_deg)
    return np.array([[math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)]])


# --- sampling ---------------------------------------------------------------------------------

def test_texel_centres_return_texels_with_v_up_and_row_0_on_top():
    image = np.arange(12, dtype=np.float64).reshape(3, 4)  # row 0 = top
    for r in range(3):
        for c in range(4):
            uv = [(c + 0.5) / 4, 1 - (r + 0.5) / 3]
            assert bilinear(image, np.array(uv))[0] == pytest.approx(image[r, c], abs=1e-12)


def test_bilinear_blends_halfway_and_wraps():
    image = np.array([[0.0, 1.0]])
    assert bilinear(image, np.array([0.5, 0.5]))[0] == pytest.approx(0.5)
    # u = 0 lies halfway between the last and the first texel (GL_REPEAT).
    assert bilinear(image, np.array([0.0, 0.5]))[0] == pytest.approx(0.5)
    assert bilinear(image, np.array([1.25, 0.5]))[0] == pytest.approx(0.0)
    assert bilinear(image, np.array([-0.75, 7.5]))[0] == pytest.approx(0.0)
    assert bilinear(image, np.array([1.75, -3.5]))[0] == pytest.approx(1.0)


def test_sampler_counts_fetches_per_pixel():
    sampler = SurfaceSampler(np.zeros((2, 2, 4)))
    counter = np.zeros(3, dtype=np.int64)
    sampler.sample(np.zeros((2, 2)), counter, np.array([0, 2]))
    sampler.sample(np.zeros((3, 2)), counter)
    assert counter.tolist() == [2, 1, 2]


# --- parallax methods -------------------------------------------------------------------------

@pytest.fixture
def constant_half():
    return SurfaceSampler(_surface(np.full((8, 8), 0.5)))


def test_kaneko_offset_is_v_over_vz_times_h_prime(constant_half):
    m = Material(name="m", method="parallax", scale=0.1, bias=-0.02)
    view = _view(30.0)
    result = ref.parallax(np.array([[0.5, 0.5]]), view, constant_half, m)
    h_prime = 0.5 * 0.1 - 0.02
    expected = 0.5 + view[0, 0] / view[0, 2] * h_prime
    assert result.uv[0, 0] == pytest.approx(expected)
    assert result.uv[0, 1] == pytest.approx(0.5)
    assert result.fetches[0] == 2


def test_offset_limiting_never_exceeds_h_prime(constant_half):
    m = Material(name="m", method="offset_limited", scale=0.1)
    for elevation in (90, 45, 10, 1, 0.01):
        result = ref.offset_limited(np.array([[0.5, 0.5]]), _view(elevation, 20), constant_half, m)
        assert np.linalg.norm(result.uv[0] - 0.5) <= abs(0.5 * 0.1 - 0.05) + 1e-15


def test_iterative_on_a_flat_field_moves_by_n_times_h_prime(constant_half):
    m = Material(name="m", method="iterative", scale=0.1, bias=0.0, iterations=3)
    view = _view(45.0)
    result = ref.iterative(np.array([[0.5, 0.5]]), view, constant_half, m)
    assert result.uv[0, 0] == pytest.approx(0.5 + 3 * 0.05 * view[0, 0])
    assert result.fetches[0] == 4  # 3 iterations + the final normal


def test_step_count_mix_has_more_steps_at_grazing_views():
    steps = ref.step_count(np.array([1.0, 0.0, -0.5, 2.0, 0.5]), 8, 32)
    assert steps.tolist() == [8, 32, 32, 8, 20]
    assert ref.step_count(np.array([0.0]), 0, 10_000)[0] == parameters.MAX_STEPS_BOUND
    assert ref.step_count(np.array([1.0]), -5, -5)[0] == 1


@pytest.mark.parametrize("height", [0.0, 0.25, 0.5, 1.0])
def test_pom_on_constant_height_lands_exactly_on_it(height):
    """A linear field is what the segment refinement models: POM is exact there."""
    sampler = SurfaceSampler(_surface(np.full((4, 4), height)))
    m = Material(name="m", method="pom", scale=0.2, min_steps=4, max_steps=16)
    view = _view(30.0, 45.0)
    result = ref.pom(np.array([[0.3, 0.6]]), view, sampler, m)
    pv = view[0, :2] / view[0, 2] * 0.2
    assert np.allclose(result.uv[0], [0.3, 0.6] - pv * (1 - height), atol=1e-12)
    assert result.depth[0] == pytest.approx(1 - height)


def test_steep_stops_at_the_first_sample_under_the_surface():
    sampler = SurfaceSampler(_surface(np.full((4, 4), 0.3)))
    m = Material(name="m", method="steep", scale=0.1, min_steps=10, max_steps=10)
    result = ref.steep(np.array([[0.5, 0.5]]), _view(90.0), sampler, m)
    # ray heights 1, 0.9, ..., 0.3 -> the 8th sample (k = 7) is the first at or under 0.3
    assert result.depth[0] == pytest.approx(0.7)
    assert result.fetches[0] == 8


def test_relief_bisection_halves_the_bracket_each_step():
    sampler = SurfaceSampler(_surface(np.full((4, 4), 0.33)))
    for steps in (0, 1, 5, 10):
        m = Material(name="m", method="relief", scale=0.1, min_steps=10, max_steps=10,
                     refinement_steps=steps)
        result = ref.relief(np.array([[0.5, 0.5]]), _view(60.0), sampler, m)
        assert abs(result.depth[0] - 0.67) <= 0.1 / 2 ** (steps + 1) + 1e-12
        assert result.fetches[0] == 8 + steps + 1


def test_pom_refinement_guard_when_both_heights_touch_the_ray():
    # height 1 everywhere: the first sample already touches the ray: no refinement, uv kept.
    sampler = SurfaceSampler(_surface(np.ones((4, 4))))
    m = Material(name="m", method="pom", scale=0.3)
    result = ref.pom(np.array([[0.5, 0.5]]), _view(5.0), sampler, m)
    assert np.allclose(result.uv, 0.5) and result.depth[0] == 0.0


def test_soft_shadow_of_a_wall_between_point_and_light():
    # a 1-texel-wide wall of height 1 at u in [0.5, 0.625) on a floor of height 0
    height = np.zeros((1, 8))
    height[0, 4] = 1.0
    sampler = SurfaceSampler(_surface(height))
    m = Material(name="m", method="pom", scale=0.2, shadow_steps=16)
    light_toward_wall = _view(45.0, 0.0)
    light_away = _view(45.0, 180.0)
    uv = np.array([[0.45, 0.5]])
    # the light ray passes the wall's crest (u = 0.5625, h = 1) at ray height
    # (0.5625 - 0.45) / 0.2 = 0.5625, so the exact factor is 0.5625; 16 samples see the crest
    # within one sample spacing (1/16 of the ray's rise)
    factor = ref.soft_shadow(uv, np.array([0.0]), light_toward_wall, sampler, m)[0]
    assert 0.5625 <= factor <= 0.5625 + 1 / 16
    # outside the wall's bilinear footprint (u < 0.4375), a light on the far side sees the sky
    assert ref.soft_shadow(np.array([[0.4, 0.5]]), np.array([0.0]), light_away, sampler,
                           m)[0] == 1.0
    assert ref.soft_shadow(uv, np.array([1.0]), light_toward_wall, sampler, m)[0] == 1.0


# --- shading ----------------------------------------------------------------------------------

def test_blinn_and_phong_against_hand_computed_values():
    m = Material(name="m", method="phong", ambient=(0.1, 0.1, 0.1), diffuse=(0.5, 0.5, 0.5),
                 specular=(1.0, 1.0, 1.0), shininess=2.0)
    light = PointLight(position=(1.0, 0.0, 1.0), ambient=(0.2, 0.2, 0.2),
                       constant_attenuation=1.0, linear_attenuation=0.5)
    p = np.zeros((1, 3))
    n = np.array([[0.0, 0.0, 1.0]])
    v = np.array([[0.0, 0.0, 1.0]])
    d = math.sqrt(2.0)
    att = 1 / (1 + 0.5 * d)
    ndl = 1 / math.sqrt(2)
    # Phong: R = reflect(-L, N) = (-1, 0, 1)/sqrt2; V.R = 1/sqrt2
    phong = shade(p, n, n, v, m, [light], specular="phong")[0, 0]
    assert phong == pytest.approx(0.1 * 0.2 + att * (0.5 * ndl + (1 / math.sqrt(2)) ** 2))
    # Blinn: H = normalize(L + V); N.H = cos(22.5°)
    blinn = shade(p, n, n, v, m, [light], specular="blinn_phong")[0, 0]
    assert blinn == pytest.approx(0.1 * 0.2 + att * (0.5 * ndl + math.cos(math.pi / 8) ** 2))


def test_ambient_is_added_once_unattenuated_and_back_facing_guard():
    m = Material(name="m", method="normal", ambient=(1.0, 1.0, 1.0))
    below = PointLight(position=(5.0, 0.0, -0.1), ambient=(0.1, 0.1, 0.1),
                       quadratic_attenuation=100.0)
    other = PointLight(position=(0.0, 0.0, -3.0), ambient=(0.2, 0.2, 0.2))
    tilted = np.array([[0.8, 0.0, 0.6]])  # faces the light under the plane
    flat = np.array([[0.0, 0.0, 1.0]])
    color = shade(np.zeros((1, 3)), tilted, flat, flat, m, [below, other])
    assert color[0].tolist() == pytest.approx([0.3, 0.3, 0.3])


def test_zero_attenuation_coefficients_stay_finite():
    m = Material(name="m", method="phong")
    light = PointLight(position=(0, 0, 1), constant_attenuation=0.0)
    n = np.array([[0.0, 0.0, 1.0]])
    assert np.isfinite(shade(np.zeros((1, 3)), n, n, n, m, [light])).all()


# --- the quad view ----------------------------------------------------------------------------

def test_quad_view_straight_down_maps_columns_to_u_and_rows_to_v():
    camera = Camera(position=(0.0, 0.0, 1.0), fov_deg=90.0)
    hit = quad_view(camera, (4, 4))
    assert hit.covered.all()
    uv = hit.uv.reshape(4, 4, 2)
    assert np.allclose(uv[0, :, 0], [0.125, 0.375, 0.625, 0.875])
    assert np.allclose(uv[:, 0, 1], [0.875, 0.625, 0.375, 0.125])  # row 0 = top = v high
    # view vectors are unit and point from the hit back to the eye
    eye_direction = np.array([0.0, 0.0, 1.0]) - hit.position
    eye_direction /= np.linalg.norm(eye_direction, axis=1, keepdims=True)
    assert np.allclose(hit.view, eye_direction)


# --- stability --------------------------------------------------------------------------------

@pytest.mark.parametrize("method", list(methods.METHOD_FUNCTIONS))
def test_every_method_is_finite_on_extreme_views_scales_steps_and_constant_maps(method):
    vz_values = [1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 0.0, -1e-3]
    views = np.array([[math.sqrt(max(0.0, 1 - vz * vz)), 0.0, vz] for vz in vz_values])
    uv = np.tile([0.5, 0.5], (len(views), 1))
    rng = np.random.default_rng(1)
    fields = [np.zeros((8, 8)), np.full((8, 8), 0.5), np.ones((8, 8)), rng.random((8, 8))]
    for field in fields:
        sampler = SurfaceSampler(_surface(field))
        for scale in (0.0, 1.0, 10.0):
            for steps in (1, 256):
                m = Material(name="m", method=method, scale=scale, min_steps=steps,
                             max_steps=steps, iterations=steps, refinement_steps=8,
                             shadow_steps=steps)
                result = methods.METHOD_FUNCTIONS[method](uv, views, sampler, m)
                assert np.isfinite(result.uv).all() and np.isfinite(result.depth).all()
                # maxmip's loop has its own compile-time bound (materials.MAXMIP_ITERATIONS)
                bound = MAXMIP_ITERATIONS + 1 if method == "maxmip" else 2 * parameters.MAX_STEPS_BOUND
                assert (result.fetches <= bound + 2).all()
                shadow = ref.soft_shadow(result.uv, result.surface[:, 3], views, sampler, m)
                assert np.isfinite(shadow).all() and (shadow >= 0).all() and (shadow <= 1).all()


def test_reference_picture_is_finite_for_lights_at_and_below_the_plane():
    height = np.random.default_rng(2).random((16, 16))
    m = Material(name="m", method="pom", scale=0.1, shadows=True, silhouettes=True)
    for elevation in (1.0, 0.0, -1.0):
        e = math.radians(elevation)
        light = PointLight(position=(3 * math.cos(e), 0.0, 3 * math.sin(e)))
        out = render_reference(m, [light], Camera(position=(0.3, -1.0, 2.0)),
                               surface_map=_surface(height), size=(16, 16))
        assert np.isfinite(out.image).all()


def test_clamp_to_edge_repeats_the_border_texels():
    image = np.array([[0.0, 1.0]])
    assert bilinear(image, np.array([0.0, 0.5]), repeat=False)[0] == pytest.approx(0.0)
    assert bilinear(image, np.array([1.0, 0.5]), repeat=False)[0] == pytest.approx(1.0)
    assert bilinear(image, np.array([-1e9, 3.0]), repeat=False)[0] == pytest.approx(0.0)
    assert bilinear(image, np.array([0.5, 0.5]), repeat=False)[0] == pytest.approx(0.5)
