#version 330 core
// surfmaps fragment shader (GLSL 3.30 core). Defines are inserted after #version by
// surfmaps.render.shaders.specialise; names and defines come from surfmaps.plan.needs:
//   LIGHT_COUNT n, SPECULAR_PHONG | SPECULAR_BLINN, USE_NORMAL_MAP, USE_HEIGHT,
//   METHOD_PARALLAX | METHOD_OFFSET_LIMITED | METHOD_ITERATIVE | METHOD_STEEP | METHOD_POM |
//   METHOD_RELIEF, MAX_STEPS_BOUND, SOFT_SHADOWS, SILHOUETTES, USE_BASE_COLOR_MAP;
//   STUDY_MODE (renderer option): write (final uv, ray depth, fetch count) instead of colour.
//
// Methods (methods.md; thesis section numbers):
//   2.1  Phong (Phong 1973) / Blinn-Phong (Blinn 1977), point lights with attenuation
//   2.2  normal mapping, TBN = (T, B = w*cross(N, T), N); back-facing guard (3.1.2)
//   2.3  parallax (Kaneko et al. 2001), offset limiting (Welsh 2004)
//   2.5  iterative parallax with slope information (Premecz 2006)
//   2.4  steep parallax (McGuire & McGuire 2005), parallax occlusion mapping with segment
//        refinement and soft shadows (Tatarchuk 2006; thesis 3.1.4), relief mapping with a
//        binary search (Policarpo et al. 2005)
//   3.2  silhouette discard against the mesh's UV bounds
// Every uniform is declared only under the defines of the methods that read it, so the program
// holds exactly the uniforms the Plan lists. Robust forms (conventions.md): V.z and L.z clamped
// away from 0 before dividing, N.V clamped before the step mix, step counts clamped in float and
// looped to compile-time bounds, guarded refinement divisions, textureGrad with derivatives taken
// before any loop, fallbacks for zero-length vectors and degenerate tangent frames.

#ifndef LIGHT_COUNT
#define LIGHT_COUNT 1
#endif
#ifndef MAX_STEPS_BOUND
#define MAX_STEPS_BOUND 256
#endif
// Smallest V.z (and L.z) a parallax offset divides by: 1e-3 = 0.057 degrees of elevation.
#define SURFMAPS_MIN_VZ 1e-3
// Iteration and binary-refinement counts share the compile-time bound of the step counts.
#define SURFMAPS_MAX_ITERATIONS MAX_STEPS_BOUND
#define SURFMAPS_MAX_REFINEMENT MAX_STEPS_BOUND
// Smallest attenuation denominator kc + kl*d + kq*d^2 (all-zero coefficients stay finite).
#define SURFMAPS_MIN_ATTENUATION 1e-4

#if defined(METHOD_STEEP) || defined(METHOD_POM) || defined(METHOD_RELIEF)
#define SURFMAPS_MARCHING
#endif

in vec3 v_world_position;
in vec3 v_normal;
in vec2 v_uv;

uniform vec3 u_camera_position;
uniform vec3 u_ambient;
uniform vec3 u_diffuse;
uniform vec3 u_specular;
uniform float u_shininess;
uniform vec3 u_light_position[LIGHT_COUNT];
uniform vec3 u_light_ambient[LIGHT_COUNT];
uniform vec3 u_light_diffuse[LIGHT_COUNT];
uniform vec3 u_light_specular[LIGHT_COUNT];
// (constant, linear, quadratic) attenuation coefficients per light.
uniform vec3 u_light_attenuation[LIGHT_COUNT];

#ifdef USE_NORMAL_MAP
in vec4 v_tangent;
#ifdef USE_BINORMAL_ATTRIBUTE
in vec3 v_binormal;
#endif
// RGB: normal encoded n*0.5+0.5 (OpenGL convention, +Y = +v); A: height in [0, 1] (USE_HEIGHT).
uniform sampler2D u_surface_map;
#endif
#ifdef USE_BASE_COLOR_MAP
uniform sampler2D u_base_color_map;
#endif
#if defined(USE_HEIGHT) || defined(SOFT_SHADOWS)
uniform float u_scale;
#endif
#if defined(METHOD_PARALLAX) || defined(METHOD_OFFSET_LIMITED) || defined(METHOD_ITERATIVE)
uniform float u_bias;
#endif
#ifdef METHOD_ITERATIVE
uniform int u_iterations;
#endif
#ifdef SURFMAPS_MARCHING
uniform int u_min_steps;
uniform int u_max_steps;
#endif
#ifdef METHOD_RELIEF
uniform int u_refinement_steps;
#endif
#ifdef SOFT_SHADOWS
uniform int u_shadow_steps;
#endif
#ifdef SILHOUETTES
// (u_min, u_max, v_min, v_max) of the whole mesh (thesis 3.2).
uniform vec4 u_uv_bounds;
#endif

out vec4 o_color;

// Texture fetches of u_surface_map made by this fragment (STUDY_MODE writes it out).
float g_fetches = 0.0;
vec2 g_duv_dx;
vec2 g_duv_dy;

vec3 safe_normalize(vec3 v, vec3 fallback) {
    float l = length(v);
    return (l > 1e-20 && l < 1e20) ? v / l : fallback;
}

#ifdef USE_NORMAL_MAP
vec4 fetch_surface(vec2 uv) {
    g_fetches += 1.0;
    return textureGrad(u_surface_map, uv, g_duv_dx, g_duv_dy);
}

vec3 decode_normal(vec4 texel) {
    return safe_normalize(texel.rgb * 2.0 - 1.0, vec3(0.0, 0.0, 1.0));
}
#endif

#ifdef SOFT_SHADOWS
// Soft self-shadowing (thesis 3.1.4, after Tatarchuk 2006): march from the surface point
// (uv, h0) toward the light up to the polygon (h = 1) and keep the deepest occlusion
// max(H - ray); the light's contribution is scaled by 1 - max_d. The horizontal run of that
// segment is L.xy / L.z * scale * (1 - h0) (the thesis uses the full L.xy / L.z * scale for every
// h0); samples at the midpoints of n_s equal sub-segments.
float soft_shadow(vec2 uv, float h0, vec3 light_t) {
    float n_s = clamp(float(u_shadow_steps), 0.0, float(MAX_STEPS_BOUND));
    if (n_s < 1.0 || h0 >= 1.0) {
        return 1.0;
    }
    vec2 run = light_t.xy / max(light_t.z, SURFMAPS_MIN_VZ) * (u_scale * (1.0 - h0));
    float max_d = 0.0;
    for (int i = 0; i < MAX_STEPS_BOUND; ++i) {
        float fi = float(i);
        if (fi >= n_s) {
            break;
        }
        float f = (fi + 0.5) / n_s;
        float ray = h0 + (1.0 - h0) * f;
        float h = fetch_surface(uv + run * f).a;
        max_d = max(h - ray, max_d);
    }
    return clamp(1.0 - max_d, 0.0, 1.0);
}
#endif

void main() {
    g_duv_dx = dFdx(v_uv);
    g_duv_dy = dFdy(v_uv);
    vec3 position = v_world_position;
    vec3 to_eye = u_camera_position - position;
    // Interpolated mesh normal; a zero one falls back to the facet normal facing the eye.
    vec3 facet = safe_normalize(cross(dFdx(position), dFdy(position)), vec3(0.0, 0.0, 1.0));
    facet = dot(facet, to_eye) < 0.0 ? -facet : facet;
    vec3 n_interp = safe_normalize(v_normal, facet);
    vec3 view = safe_normalize(to_eye, n_interp);

    vec2 uv = v_uv;
    vec3 normal = n_interp;
    float depth = 0.0;

#ifdef USE_NORMAL_MAP
    // Tangent frame: T made perpendicular to N (Gram-Schmidt), B = w * cross(N, T).
    vec3 tangent = v_tangent.xyz - n_interp * dot(n_interp, v_tangent.xyz);
    float tangent_length = length(tangent);
    bool tbn_ok = tangent_length > 1e-6 && tangent_length < 1e20;
    tangent = tbn_ok ? tangent / tangent_length : vec3(1.0, 0.0, 0.0);
    float handedness = v_tangent.w < 0.0 ? -1.0 : 1.0;
#ifdef USE_BINORMAL_ATTRIBUTE
    // A per-vertex binormal (OSG assets that store one), made perpendicular to N and T.
    vec3 binormal = v_binormal - n_interp * dot(n_interp, v_binormal)
                    - tangent * dot(tangent, v_binormal);
    binormal = safe_normalize(binormal, handedness * cross(n_interp, tangent));
#else
    vec3 binormal = handedness * cross(n_interp, tangent);
#endif
    mat3 tbn = mat3(tangent, binormal, n_interp);
    // Tangent-space view vector (toward the eye); a degenerate frame looks straight down,
    // which makes every parallax offset zero.
    vec3 view_t = tbn_ok ? view * tbn : vec3(0.0, 0.0, 1.0);
    vec4 surface = vec4(0.5, 0.5, 1.0, 1.0);
    bool have_surface = false;

#if defined(METHOD_PARALLAX)
    // Kaneko 2001: uv' = uv + V.xy / V.z * (h * scale + bias).
    float h_parallax = fetch_surface(uv).a * u_scale + u_bias;
    uv += view_t.xy / max(view_t.z, SURFMAPS_MIN_VZ) * h_parallax;
#elif defined(METHOD_OFFSET_LIMITED)
    // Welsh 2004: uv' = uv + V.xy * (h * scale + bias); the offset never exceeds h'.
    float h_limited = fetch_surface(uv).a * u_scale + u_bias;
    uv += view_t.xy * h_limited;
#elif defined(METHOD_ITERATIVE)
    // Premecz 2006: uv += (h * scale + bias) * V.xy * n_z, one packed fetch per iteration.
    float iterations = clamp(float(u_iterations), 0.0, float(SURFMAPS_MAX_ITERATIONS));
    for (int i = 0; i < SURFMAPS_MAX_ITERATIONS; ++i) {
        if (float(i) >= iterations) {
            break;
        }
        vec4 texel = fetch_surface(uv);
        uv += (texel.a * u_scale + u_bias) * view_t.xy * decode_normal(texel).z;
    }
#elif defined(SURFMAPS_MARCHING)
    // Linear search (thesis 3.1.4): the ray enters at the polygon (height 1) at v_uv and falls
    // to height 0 over m equal steps; at ray height r it is at uv - PV.xy * (1 - r) with
    // PV.xy = V.xy / V.z * scale. More steps at grazing views: m = mix(max, min, N.V).
    vec2 pv = view_t.xy / max(view_t.z, SURFMAPS_MIN_VZ) * u_scale;
    float n_dot_v = clamp(view_t.z, 0.0, 1.0);
    float m = clamp(floor(mix(float(u_max_steps), float(u_min_steps), n_dot_v) + 0.5), 1.0,
                    float(MAX_STEPS_BOUND));
    vec4 current = fetch_surface(v_uv);
    vec4 previous = current;
    float k = 0.0;
    if (current.a < 1.0) {
        for (int i = 1; i <= MAX_STEPS_BOUND; ++i) {
            float fi = float(i);
            if (fi > m) {
                break;
            }
            previous = current;
            current = fetch_surface(v_uv - pv * (fi / m));
            k = fi;
            if (current.a >= (m - fi) / m) {
                break;
            }
        }
    }
    // Ray height of the first sample at or below the surface (exactly 0 after the last step).
    float ray_h = (m - k) / m;
#if defined(METHOD_STEEP)
    // McGuire 2005: stop at the first sample under the surface.
    float t_hit = ray_h;
    surface = current;
    have_surface = true;
#elif defined(METHOD_POM)
    // Tatarchuk 2006: intersect the last ray segment with the segment between the two heights.
    float t_hit = ray_h;
    if (k > 0.0) {
        float d1 = current.a - ray_h;                 // >= 0: current sample is under the surface
        float d2 = (ray_h + 1.0 / m) - previous.a;    // > 0: previous sample was above it
        float denominator = d1 + d2;
        float s = denominator > 1e-12 ? clamp(d1 / denominator, 0.0, 1.0) : 0.0;
        t_hit = ray_h + s / m;
    }
#else
    // Policarpo 2005: binary search between the last two ray samples; the result is the
    // midpoint of the final bracket.
    float t_hit = ray_h;
    if (k > 0.0) {
        float below = ray_h;
        float above = ray_h + 1.0 / m;
        float refinements = clamp(float(u_refinement_steps), 0.0,
                                  float(SURFMAPS_MAX_REFINEMENT));
        for (int i = 0; i < SURFMAPS_MAX_REFINEMENT; ++i) {
            if (float(i) >= refinements) {
                break;
            }
            float middle = 0.5 * (below + above);
            if (fetch_surface(v_uv - pv * (1.0 - middle)).a >= middle) {
                below = middle;
            } else {
                above = middle;
            }
        }
        t_hit = 0.5 * (below + above);
    }
#endif
    uv = v_uv - pv * (1.0 - t_hit);
    depth = 1.0 - t_hit;
#endif  // methods

#ifdef SILHOUETTES
    // Thesis 3.2: a shifted uv outside the mesh's UV bounds sees past the silhouette.
    if (uv.x < u_uv_bounds.x || uv.x > u_uv_bounds.y || uv.y < u_uv_bounds.z ||
        uv.y > u_uv_bounds.w) {
        discard;
    }
#endif
    if (!have_surface) {
        surface = fetch_surface(uv);
    }
#if defined(USE_HEIGHT) && !defined(SURFMAPS_MARCHING)
    depth = 1.0 - surface.a;
#endif
    normal = tbn_ok ? safe_normalize(tbn * decode_normal(surface), n_interp) : n_interp;
#endif  // USE_NORMAL_MAP

    vec3 base_color = vec3(1.0);
#ifdef USE_BASE_COLOR_MAP
    base_color = textureGrad(u_base_color_map, uv, g_duv_dx, g_duv_dy).rgb;
#endif
    float shininess = max(u_shininess, 1e-3);
    // Ambient once (methods.md 2.1): M_a * sum of the lights' ambient colours, unattenuated
    // and unshadowed (the thesis' shader adds it per light; the sum is the same number).
    vec3 ambient_light = vec3(0.0);
    vec3 lit = vec3(0.0);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        ambient_light += u_light_ambient[i];
        vec3 to_light = u_light_position[i] - position;
        float distance = length(to_light);
        vec3 light = safe_normalize(to_light, n_interp);
        // Back-facing guard (thesis 3.1.2): the polygon faces away from this light.
        if (dot(light, n_interp) <= 0.0) {
            continue;
        }
        float n_dot_l = dot(normal, light);
        if (n_dot_l <= 0.0) {
            continue;
        }
        vec3 k_att = u_light_attenuation[i];
        float attenuation = 1.0 / max(k_att.x + k_att.y * distance + k_att.z * distance * distance,
                                      SURFMAPS_MIN_ATTENUATION);
        vec3 diffuse = u_diffuse * base_color * u_light_diffuse[i] * n_dot_l;
#ifdef SPECULAR_PHONG
        float specular_cos = max(dot(view, reflect(-light, normal)), 0.0);
#else
        float specular_cos = max(dot(normal, safe_normalize(light + view, normal)), 0.0);
#endif
        vec3 specular = u_specular * u_light_specular[i] * pow(specular_cos, shininess);
        float shadow = 1.0;
#if defined(SOFT_SHADOWS) && defined(USE_NORMAL_MAP)
        if (tbn_ok) {
            shadow = soft_shadow(uv, surface.a, light * tbn);
        }
#endif
        lit += attenuation * shadow * (diffuse + specular);
    }
    vec3 color = u_ambient * base_color * ambient_light + lit;
#ifdef STUDY_MODE
    o_color = vec4(uv, depth, g_fetches);
#else
    o_color = vec4(color, 1.0);
#endif
}
