"""CPU (numpy, float64) Phong / Blinn-Phong shading with point lights (thesis 2.1, 3.1.1).

    I = M_a · Σ_i L_a,i  +  Σ_i att_i · shadow_i · (M_d · L_d,i · max(0, N·L_i) + specular_i)
    Phong:       specular = M_s · L_s · max(0, V·R)^M_e,  R = 2(L·N)N − L
    Blinn-Phong: specular = M_s · L_s · max(0, N·H)^M_e,  H = (L + V)/|L + V|
    att = 1 / max(k_c + k_l·d + k_q·d², MIN_ATTENUATION)

Ambient is added once, unattenuated and unshadowed: M_a times the sum of the lights' ambient
colours (docs/methods.md 2.1 leaves the choice open: the thesis' shader adds it per light, its
formula once; with one light both agree). A light contributes diffuse and specular only where
the perturbed normal faces it (N·L > 0) AND the interpolated normal does (the back-facing guard
of thesis 3.1.2: N_interp·L > 0).

References: Phong 1975, "Illumination for computer generated pictures"; Blinn 1977, "Models of
light reflection for computer synthesized pictures".
"""

from __future__ import annotations

import numpy as np

#: Smallest attenuation denominator (coefficients all 0 stay finite).
MIN_ATTENUATION = 1e-4


def _unit(v: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    ok = (length > 1e-20) & (length < 1e20)
    return np.where(ok, v / np.where(ok, length, 1.0), fallback)


def shade(position, normal, interpolated_normal, view, material, lights, *, specular="blinn_phong",
          base_color=None, shadow=None) -> np.ndarray:
    """Shade n points.

    position (n, 3) world; normal (n, 3) unit shading normal; interpolated_normal (n, 3) unit
    mesh normal; view (n, 3) unit toward the eye; material: Material (colours, shininess);
    lights: PointLight list; specular: "phong" or "blinn_phong"; base_color (n, 3) linear RGB
    (an sRGB base colour map already decoded, docs/colour.md) or None multiplies M_a and M_d; shadow: callable(light_index, L (n, 3), lit_mask) -> (n,) factor,
    or None. Returns (n, 3) float64 linear RGB (not clamped).
    """
    position = np.asarray(position, dtype=np.float64)
    n = len(position)
    base = np.ones((n, 3)) if base_color is None else np.asarray(base_color, dtype=np.float64)
    ambient_light = np.sum([np.asarray(light.ambient, dtype=np.float64) for light in lights],
                           axis=0)
    color = np.asarray(material.ambient) * base * ambient_light
    shininess = max(float(material.shininess), 1e-3)
    for i, light in enumerate(lights):
        to_light = np.asarray(light.position, dtype=np.float64) - position
        distance = np.linalg.norm(to_light, axis=1)
        L = _unit(to_light, interpolated_normal)
        n_dot_l = np.sum(normal * L, axis=1)
        lit = (np.sum(interpolated_normal * L, axis=1) > 0) & (n_dot_l > 0)
        k = (light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation)
        attenuation = 1.0 / np.maximum(k[0] + k[1] * distance + k[2] * distance ** 2,
                                       MIN_ATTENUATION)
        diffuse = np.asarray(material.diffuse) * base * np.asarray(light.diffuse) \
            * n_dot_l[:, None]
        if specular == "phong":
            R = 2.0 * n_dot_l[:, None] * normal - L
            cos = np.maximum(np.sum(view * R, axis=1), 0.0)
        else:
            H = _unit(L + view, normal)
            cos = np.maximum(np.sum(normal * H, axis=1), 0.0)
        spec = np.asarray(material.specular) * np.asarray(light.specular) \
            * (cos ** shininess)[:, None]
        factor = np.ones(n) if shadow is None else shadow(i, L, lit)
        contribution = (attenuation * factor)[:, None] * (diffuse + spec)
        color = color + np.where(lit[:, None], contribution, 0.0)
    return color
