#version 330 core
// surfmaps fragment shader (GLSL 3.30 core). Defines are inserted after #version by
// surfmaps.render.shaders.specialise; names and defines come from surfmaps.plan.needs:
//   LIGHT_COUNT n, SPECULAR_PHONG | SPECULAR_BLINN, USE_NORMAL_MAP, USE_HEIGHT,
//   METHOD_PARALLAX | METHOD_OFFSET_LIMITED | METHOD_ITERATIVE | METHOD_STEEP | METHOD_POM |
//   METHOD_RELIEF | METHOD_MAXMIP, MAX_STEPS_BOUND, MAXMIP_ITERATIONS, SOFT_SHADOWS,
//   MAXMIP_SHADOWS (maxmip: the light rays traced through the pyramid, a disc light),
//   SILHOUETTES, USE_BASE_COLOR_MAP, REFINEMENT_TOLERANCE (relief: stop bisecting by texels);
//   USE_EMISSIVE [USE_EMISSIVE_MAP] (renderer option, glTF models' emissive light);
//   STUDY_MODE (renderer option): write (final uv, ray depth, fetch count) instead of colour,
//   and the ray's inputs as the fragment computed them (entry uv, tangent-space view) to
//   attachments 1 and 2, so the CPU reference can trace from the very same float32 inputs.
//
// Methods (docs/methods.md; thesis section numbers):
//   2.1  Phong (Phong 1973) / Blinn-Phong (Blinn 1977), point lights with attenuation
//   2.2  normal mapping, TBN = (T, B = w*cross(N, T), N); back-facing guard (3.1.2)
//   2.3  parallax (Kaneko et al. 2001), offset limiting (Welsh 2004)
//   2.5  iterative parallax with slope information (Premecz 2006)
//   2.4  steep parallax (McGuire & McGuire 2005), parallax occlusion mapping with segment
//        refinement and soft shadows (Tatarchuk 2006; thesis 3.1.4), relief mapping with a
//        binary search (Policarpo et al. 2005)
//   3.2  silhouette discard against the mesh's UV bounds
//   -    maximum-mipmap relief tracing (Tevs, Ihrke & Seidel 2008; Drobot 2009): exact first
//        hit with the bilinear height field over a max pyramid (docs/maxmip.md)
// Every uniform is declared only under the defines of the methods that read it, so the program
// holds exactly the uniforms the Plan lists. Robust forms (docs/conventions.md): V.z and L.z clamped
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

// SURFMAPS_MARCHING (set by the plan from the method table): the method marches with a step count.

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
#ifdef USE_EMISSIVE
// glTF emissiveFactor (linear RGB) times emissiveTexture (an sRGB texture, decoded per texel
// like the base colour), added unlit.
uniform vec3 u_emissive;
#ifdef USE_EMISSIVE_MAP
uniform sampler2D u_emissive_map;
#endif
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
#ifdef REFINEMENT_TOLERANCE
// Bisect until the bracket's sideways extent is within this many texels (u_refinement_steps
// stays the upper bound).
uniform float u_refinement_tolerance;
#endif
#endif
#ifdef METHOD_MAXMIP
// Max pyramid atlas (surfmaps.pyramid.atlas, layout /2), read with texelFetch only: level 0 (at
// the origin, the height map's size) texel (i, j) = the corner heights (h00, h10, h01, h11) of
// the bilinear cell [i, i+1] x [j, j+1] in texel-centre coordinates; level k >= 1 (in a column
// at x = W) texel (i, j) = the bounds of its 2 x 2 children (2i + dx, 2j + dy) at level k - 1
// in x = (0, 0), y = (1, 0), z = (0, 1), w = (1, 1). The max of a texel is its cell's bound.
// One plain 2-D image, so a baked PNG works as written (a PNG holds no mip chain).
uniform sampler2D u_height_pyramid;
#ifndef MAXMIP_ITERATIONS
#define MAXMIP_ITERATIONS 131072
#endif
// Levels the texel cache remembers: the current one and the MAXMIP_CACHE_LEVELS - 1 above it
// (surfmaps.reference.maxmip.CACHE_LEVELS).
#define MAXMIP_CACHE_LEVELS 4
// The walk starts this many levels below the level matching the ray's sideways run.
#define MAXMIP_START_DROP 3.0
// Roots this far before the cell's segment [0, 1] are accepted (float rounding at its entry),
// none after its end: the next cell's own patch decides those (surfmaps.reference.maxmip.
// ROOT_SLACK).
#define MAXMIP_ROOT_SLACK 1e-6
// Within this many texels of a cell corner both edges are crossed at once (exit order below
// float resolution), but only where the ray stays MAXMIP_CORNER_MARGIN above the corner's
// height over the skipped sliver, so that nothing there can be hit; the walk resumes at the
// diagonal cell's true entry (surfmaps.reference.maxmip.CORNER_TEXELS, CORNER_MARGIN).
#define MAXMIP_CORNER_TEXELS 1e-3
#define MAXMIP_CORNER_MARGIN (4.0 * MAXMIP_CORNER_TEXELS)
// A shadow ray's start is on the surface where the height read there and its patch differ by at
// most this (surfmaps.reference.maxmip.START_SLACK).
#define MAXMIP_START_SLACK 1e-4
#endif
#if defined(SOFT_SHADOWS) || defined(MAXMIP_SHADOWS)
uniform int u_shadow_steps;
#endif
#ifdef MAXMIP_SHADOWS
// Half-angle of maxmip's disc light in degrees (material shadow_radius_deg).
uniform float u_shadow_radius;
#endif
#ifdef SILHOUETTES
// (u_min, u_max, v_min, v_max) of the whole mesh (thesis 3.2).
uniform vec4 u_uv_bounds;
#endif

layout(location = 0) out vec4 o_color;
#ifdef STUDY_MODE
layout(location = 1) out vec4 o_study_entry;  // (v_uv, g_converged, 1)
layout(location = 2) out vec4 o_study_view;   // (tangent-space view toward the eye, 1)
#endif

// Tangent-space view vector the parallax methods used (straight down without a normal map).
vec3 g_view_t = vec3(0.0, 0.0, 1.0);
// Texture fetches of u_surface_map made by this fragment (STUDY_MODE writes it out).
float g_fetches = 0.0;
// maxmip: 1.0 where the view walk finished (the exact first hit), 0.0 where it ran out of its
// iteration budget (a safe, too-shallow depth); -1.0 for methods that claim no exactness.
// STUDY_MODE writes it to o_study_entry.z.
float g_converged = -1.0;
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

#ifdef METHOD_MAXMIP
// Cell geometry per axis (surfmaps.reference.maxmip._Axis): level k has ceil(N / 2^k) cells per
// period, cell i spanning [i 2^k, min((i+1) 2^k, N)] (the last one shorter for sizes that are
// not powers of two); a ray's cell is the unwrapped index I = p c + i (period p). Level sizes
// are computed, not read with textureSize(lod): llvmpipe (Mesa, LLVM 15) returns wrong
// per-level sizes, and the atlas has a single level anyway.
vec2 maxmip_counts(vec2 map_size, float level) {
    return ceil(map_size * exp2(-level));
}

// Period p and in-period index i of unwrapped indices I.
void maxmip_split(vec2 index, vec2 counts, out vec2 period, out vec2 i) {
    period = floor(index / counts);
    i = index - period * counts;
}

// Atlas texel of in-period texel i of pyramid level k (surfmaps.pyramid.atlas_offset: x = W,
// y = ceil(H - H 2^(1-k)) + k - 1 for k >= 1).
ivec2 maxmip_atlas(vec2 i, float level, vec2 map_size) {
    if (level < 0.5) {
        return ivec2(i);
    }
    float y = ceil(map_size.y - map_size.y * exp2(1.0 - level)) + level - 1.0;
    return ivec2(i + vec2(map_size.x, y));
}

// Index of the cell a ray moving with sign(d) is in at coordinate q (in cells): on a boundary,
// the one it moves into.
float maxmip_cell(float q, float d) {
    return d < 0.0 ? ceil(q) - 1.0 : floor(q);
}

// Unwrapped index (one axis, size n, c cells of nominal width w) of the cell holding x.
float maxmip_start(float x, float n, float c, float w, float d) {
    float period = floor(x / n);
    float i = clamp(maxmip_cell((x - period * n) / w, d), -1.0, c - 1.0);
    return i < 0.0 ? (period - 1.0) * c + c - 1.0 : period * c + i;
}

// Child index (one axis) of the cell (period, i) holding the ray at depth s, at the level below
// (c_child cells of nominal width w_child): the far one of two once the ray's crossing of the
// midline between them lies at or before s + tie (a descent often starts exactly on a child
// edge; surfmaps.reference.maxmip._Axis.child).
float maxmip_child(float period, float i, float n, float c_child, float w_child, float origin,
                   float d, float s, float tie) {
    float first = period * c_child + 2.0 * i;
    if (2.0 * i + 1.0 >= c_child) {
        return first;
    }
    float mid = period * n + (2.0 * i + 1.0) * w_child;
    bool reached = d != 0.0 ? (mid - origin) / d <= s + tie : origin >= mid;
    bool far = d < 0.0 ? !reached : reached;
    return far ? first + 1.0 : first;
}

// Entry root in [0, 1] of alpha t^2 + beta t + gamma (f goes from < 0 to >= 0), or -1.0:
// the stable form of surfmaps.select.ground_truth.cell_root, linear when alpha is negligible.
float maxmip_entry_root(float alpha, float beta, float gamma) {
    if (abs(alpha) <= 1e-7 * (abs(beta) + abs(gamma))) {
        return beta > 0.0 ? -gamma / beta : -1.0;
    }
    float disc = beta * beta - 4.0 * alpha * gamma;
    if (disc < 0.0) {
        return -1.0;
    }
    float root = sqrt(disc);
    float q = -0.5 * (beta + (beta >= 0.0 ? root : -root));
    float ta = q / alpha;
    float tb = q != 0.0 ? gamma / q : ta;
    return alpha > 0.0 ? max(ta, tb) : min(ta, tb);
}

// The texel cache of surfmaps.reference.maxmip: entry c holds the last texel read at level
// level + c (in-period index, (-1, -1) = none, and its value); it slides with the walk. A
// cell's bound is a channel of its parent's texel (entry 1) while that is the cached one
// (moving among siblings, or just descended from a cell whose texel was read: no fetch), else
// the max of its own texel (entry 0). Indexed by constants only, so it stays in registers (a
// dynamically indexed array costs a gather per lane on llvmpipe).
struct MaxmipCache {
    vec2 key[MAXMIP_CACHE_LEVELS];
    vec4 value[MAXMIP_CACHE_LEVELS];
};

MaxmipCache maxmip_empty_cache() {
    MaxmipCache cache;
    for (int c = 0; c < MAXMIP_CACHE_LEVELS; ++c) {
        cache.key[c] = vec2(-1.0);
        cache.value[c] = vec4(0.0);
    }
    return cache;
}

// Descending: entry c -> c + 1; the child level's entry is unknown.
void maxmip_cache_down(inout MaxmipCache cache) {
    for (int c = MAXMIP_CACHE_LEVELS - 1; c > 0; --c) {
        cache.key[c] = cache.key[c - 1];
        cache.value[c] = cache.value[c - 1];
    }
    cache.key[0] = vec2(-1.0);
}

// Ascending: entry c + 1 -> c; the new top entry is unknown.
void maxmip_cache_up(inout MaxmipCache cache) {
    for (int c = 0; c < MAXMIP_CACHE_LEVELS - 1; ++c) {
        cache.key[c] = cache.key[c + 1];
        cache.value[c] = cache.value[c + 1];
    }
    cache.key[MAXMIP_CACHE_LEVELS - 1] = vec2(-1.0);
}

// Geometry of the walk's cell: counts and nominal width of its level, its period and
// in-period index i, and the ray parameters bx, by of its exits (from the origin, never
// accumulated; 2.0 = never).
void maxmip_cell(vec2 origin, vec2 dir, vec2 index, float level, vec2 map_size,
                 out vec2 counts, out vec2 period, out vec2 i, out float bx, out float by) {
    counts = maxmip_counts(map_size, level);
    float nominal = exp2(level);
    maxmip_split(index, counts, period, i);
    vec2 low = period * map_size + i * nominal;
    vec2 high = period * map_size + min((i + 1.0) * nominal, map_size);
    bx = dir.x > 0.0 ? (high.x - origin.x) / dir.x
       : (dir.x < 0.0 ? (low.x - origin.x) / dir.x : 2.0);
    by = dir.y > 0.0 ? (high.y - origin.y) / dir.y
       : (dir.y < 0.0 ? (low.y - origin.y) / dir.y : 2.0);
}

// The bound of the cell at in-period texel from its parent's cached texel; false when that is
// not the cached one (the bound then comes from the cell's own texel).
bool maxmip_parent_bound(MaxmipCache cache, vec2 texel, float level, float top,
                         out float bound) {
    bound = 0.0;
    if (level < top) {
        vec2 parent = floor(texel * 0.5);
        if (all(equal(cache.key[1], parent))) {
            vec2 slot = texel - 2.0 * parent;
            vec2 row = slot.y < 0.5 ? cache.value[1].xy : cache.value[1].zw;
            bound = slot.x < 0.5 ? row.x : row.y;
            return true;
        }
    }
    return false;
}

// The cell's own texel (level 0: its corners), read when needed unless it is the cached one:
// at most one fetch per iteration.
vec4 maxmip_own_texel(inout MaxmipCache cache, vec2 texel, float level, vec2 map_size,
                      bool needed) {
    if (needed && any(notEqual(cache.key[0], texel))) {
        cache.value[0] = texelFetch(u_height_pyramid, maxmip_atlas(texel, level, map_size), 0);
        cache.key[0] = texel;
        g_fetches += 1.0;
    }
    return cache.value[0];
}

// alpha t^2 + beta t + gamma = the bilinear patch h = a + b fx + c fy + d fx fy of a level-0
// cell (corners in value) minus the ray height along the segment [a0, b0], re-parametrised by
// t in [0, 1] (ground_truth.py's quadratic): the ray is at height_in at a0 and changes by
// height_change to b0.
vec3 maxmip_patch(vec4 value, vec2 origin, vec2 dir, vec2 index, float a0, float b0,
                  float height_in, float height_change) {
    vec2 p_in = clamp(origin + dir * a0 - index, 0.0, 1.0);
    vec2 p_end = clamp(origin + dir * b0 - index, 0.0, 1.0);
    float b = value.y - value.x;
    float c = value.z - value.x;
    float d = value.x - value.y - value.z + value.w;
    vec2 e = p_end - p_in;
    float alpha = d * e.x * e.y;
    float beta = b * e.x + c * e.y + d * (p_in.x * e.y + p_in.y * e.x) - height_change;
    float gamma = value.x + b * p_in.x + c * p_in.y + d * p_in.x * p_in.y - height_in;
    return vec3(alpha, beta, gamma);
}

// Where a walk starts: the top level, the start level (its cells about an eighth of the ray's
// sideways run over the parameter span [0, span]; surfmaps.reference.maxmip.start_level), the
// corner rule's tolerance in ray parameter, and the cell the ray moves into at the origin.
void maxmip_begin(vec2 origin, vec2 dir, float span, vec2 map_size, out float top,
                  out float level, out float corner, out vec2 index) {
    // ceil(log2(max size)): exact for sizes up to 2^16 (log2 of a non-power of two is at least
    // 2e-5 away from an integer there)
    top = max(ceil(log2(max(map_size.x, map_size.y)) - 1e-5), 0.0);
    float run = max(abs(dir.x), abs(dir.y));
    level = clamp(ceil(log2(run * span + 1.0)) - MAXMIP_START_DROP, 0.0, top);
    corner = MAXMIP_CORNER_TEXELS / max(run, 1e-30);
    vec2 counts = maxmip_counts(map_size, level);
    float nominal = exp2(level);
    index = vec2(maxmip_start(origin.x, map_size.x, counts.x, nominal, dir.x),
                 maxmip_start(origin.y, map_size.y, counts.y, nominal, dir.y));
}

// Iterations a walk of the ray origin + dir * t, t in [0, span], can need (surfmaps.reference.
// maxmip.iteration_budget): each iteration visits a distinct (level, cell) the segment meets,
// at most c_k (run / N + 1) + 1 per axis and level; capped at MAXMIP_ITERATIONS.
float maxmip_budget(vec2 dir, float span, vec2 map_size, float top) {
    vec2 cells = vec2(0.0);
    for (int k = 0; k <= 24; ++k) {
        if (float(k) > top) {
            break;
        }
        cells += maxmip_counts(map_size, float(k));
    }
    vec2 run = abs(dir) * span;
    float bound = ceil(dot(cells, run / map_size + 2.0) + 2.0 * (top + 2.0));
    return min(bound, float(MAXMIP_ITERATIONS));
}

// Descend to the child cell holding the ray at parameter s.
void maxmip_descend(inout vec2 index, inout float level, inout MaxmipCache cache, vec2 period,
                    vec2 i, vec2 map_size, vec2 origin, vec2 dir, float s, float corner) {
    maxmip_cache_down(cache);
    level -= 1.0;
    vec2 child_counts = maxmip_counts(map_size, level);
    float child = exp2(level);
    index = vec2(maxmip_child(period.x, i.x, map_size.x, child_counts.x, child, origin.x,
                              dir.x, s, corner),
                 maxmip_child(period.y, i.y, map_size.y, child_counts.y, child, origin.y,
                              dir.y, s, corner));
}

// The height the corner rule compares with: at level 0 where the cell's corners were read
// (exact), the corner the ray leaves through; else the cell's bound.
float maxmip_corner_height(vec4 value, vec2 dir, bool exact, float bound) {
    if (!exact) {
        return bound;
    }
    vec2 row = dir.y > 0.0 ? value.zw : value.xy;
    return dir.x > 0.0 ? row.y : row.x;
}

// Leave the cell at s_exit into the neighbour, one level up when that left the parent cell too
// (Tevs et al.). Both neighbours at once (the corner rule) where the exits are within corner
// and the ray's lowest point over the sliver (falling: 1 - later exit; rising: h_start +
// s_exit) is MAXMIP_CORNER_MARGIN above corner_height; else the exits in their exact order.
// Returns the parameter to resume at: the later exit after a diagonal step, else s_exit.
float maxmip_leave(inout vec2 index, inout float level, inout MaxmipCache cache, vec2 counts,
                   vec2 period, vec2 i, float bx, float by, float s_exit, vec2 dir,
                   float corner, float top, vec2 map_size, bool falling, float h_start,
                   float corner_height) {
    float later = max(bx, by);
    float lowest = falling ? 1.0 - later : h_start + s_exit;
    float tie = (later <= s_exit + corner && lowest >= corner_height + MAXMIP_CORNER_MARGIN)
                ? corner : 0.0;
    bool step_x = bx <= s_exit + tie;
    bool step_y = by <= s_exit + tie;
    float resume = (step_x && step_y) ? max(falling ? min(later, 1.0) : later, s_exit) : s_exit;
    vec2 next = index + vec2(step_x ? sign(dir.x) : 0.0, step_y ? sign(dir.y) : 0.0);
    if (level < top) {
        vec2 up_counts = maxmip_counts(map_size, level + 1.0);
        vec2 next_period, next_i;
        maxmip_split(next, counts, next_period, next_i);
        vec2 parent_old = period * up_counts + floor(i * 0.5);
        vec2 parent_new = next_period * up_counts + floor(next_i * 0.5);
        if (any(notEqual(parent_old, parent_new))) {
            maxmip_cache_up(cache);
            index = parent_new;
            level += 1.0;
            return resume;
        }
    }
    index = next;
    return resume;
}

// Depth s in [0, 1] of the first hit of the ray (origin + dir * s, height 1 - s), texel-centre
// coordinates, with the bilinear field bounded by u_height_pyramid (surfmaps.reference.maxmip
// is the same walk in numpy): step cell by cell at the current level; the cell's bound (from
// the cached parent texel, else its own texel); ray above it where it leaves the cell -> next
// cell (one level up when the parent cell changes); below -> advance to the bound's height and
// descend; at level 0 intersect the bilinear patch exactly. Out of its budget (maxmip_budget)
// the depth reached so far is returned (the ray is still above the surface there) and
// g_converged says 0.0; every other return is the exact hit (g_converged 1.0).
float maxmip_trace(vec2 origin, vec2 dir) {
    vec2 map_size = vec2(textureSize(u_surface_map, 0));
    float top, level, corner;
    vec2 index;
    maxmip_begin(origin, dir, 1.0, map_size, top, level, corner, index);
    float budget = maxmip_budget(dir, 1.0, map_size, top);
    vec2 counts;
    float s = 0.0;
    g_converged = 1.0;
    MaxmipCache cache = maxmip_empty_cache();
    for (int iteration = 0; iteration < MAXMIP_ITERATIONS; ++iteration) {
        if (float(iteration) >= budget) {
            break;
        }
        vec2 period, i;
        float bx, by;
        maxmip_cell(origin, dir, index, level, map_size, counts, period, i, bx, by);
        float s_exit = max(min(min(bx, by), 1.0), s);
        vec2 texel = clamp(i, vec2(0.0), counts - 1.0);
        float bound;
        bool from_parent = maxmip_parent_bound(cache, texel, level, top, bound);
        bool need_own = !from_parent || (level < 0.5 && (1.0 - s_exit) < bound);
        vec4 value = maxmip_own_texel(cache, texel, level, map_size, need_own);
        if (!from_parent) {
            bound = max(max(value.x, value.y), max(value.z, value.w));
        }
        bool below = (1.0 - s_exit) < bound;
        float s_bound = max(s, 1.0 - bound);
        if (below && level < 0.5) {
            // falling: height 1 - s_bound at the segment's start, changing by s_bound - s_exit
            vec3 q = maxmip_patch(value, origin, dir, index, s_bound, s_exit, 1.0 - s_bound,
                                  s_bound - s_exit);
            if (q.z >= 0.0) {
                return s_bound;
            }
            float t = maxmip_entry_root(q.x, q.y, q.z);
            if (t >= -MAXMIP_ROOT_SLACK && t <= 1.0) {
                return s_bound + clamp(t, 0.0, 1.0) * (s_exit - s_bound);
            }
        } else if (below) {
            // Descend to the child cell the ray is in at the bound's height.
            s = s_bound;
            maxmip_descend(index, level, cache, period, i, map_size, origin, dir, s, 0.0);
            continue;
        }
        // Every period has the same top-level bound: above it, leap to the depth where the ray
        // reaches it, however many periods away.
        if (!below && level >= top && 1.0 - bound > s_exit) {
            s = 1.0 - bound;
            if (s >= 1.0) {
                return 1.0;
            }
            float nominal = exp2(level);
            vec2 p_leap = origin + dir * s;
            index = vec2(maxmip_start(p_leap.x, map_size.x, counts.x, nominal, dir.x),
                         maxmip_start(p_leap.y, map_size.y, counts.y, nominal, dir.y));
            continue;
        }
        if (s_exit >= 1.0) {
            return 1.0;
        }
        s = maxmip_leave(index, level, cache, counts, period, i, bx, by, s_exit, dir, corner,
                         top, map_size, true, 1.0,
                         maxmip_corner_height(value, dir, below && level < 0.5, bound));
    }
    g_converged = 0.0;
    return s;
}

#ifdef MAXMIP_SHADOWS
// Visibility (1.0 / 0.0) of the rising light ray (origin + dir * t at height h0 + t, t >= 0 the
// height risen; texel-centre coordinates) from a point on the surface, traced over the same
// pyramid (surfmaps.reference.maxmip.shadow_traverse is the same walk in numpy). A rising ray
// is lowest where it enters a cell: skip the cell when h0 + t_entry >= its bound (next cell,
// ascending as maxmip_trace does), else descend to the child holding the ray at t_entry; at
// level 0 intersect the bilinear patch on [t_entry, t_exit] for an entry. The start lies on the
// surface: in the first cell an f >= 0 at the start is no hit by itself, the start root is
// typed by the slope (a light under the local tangent plane is blocked at once); at later cell
// entries f >= 0 is a hit. Visible once skipped at the top level (the global bound) or at
// height 1. At MAXMIP_ITERATIONS: blocked (as ground_truth.hard_shadow's unfinished walks).
float maxmip_shadow_trace(vec2 origin, float h0, vec2 dir) {
    if (h0 >= 1.0) {
        return 1.0;
    }
    vec2 map_size = vec2(textureSize(u_surface_map, 0));
    float t_end = max(1.0 - h0, 0.0);
    float top, level, corner;
    vec2 index;
    maxmip_begin(origin, dir, t_end, map_size, top, level, corner, index);
    float budget = maxmip_budget(dir, t_end, map_size, top);
    vec2 counts;
    float t = 0.0;
    bool first = true;
    MaxmipCache cache = maxmip_empty_cache();
    for (int iteration = 0; iteration < MAXMIP_ITERATIONS; ++iteration) {
        if (float(iteration) >= budget) {
            break;
        }
        vec2 period, i;
        float bx, by;
        maxmip_cell(origin, dir, index, level, map_size, counts, period, i, bx, by);
        float t_exit = max(min(min(bx, by), t_end), t);
        vec2 texel = clamp(i, vec2(0.0), counts - 1.0);
        float bound;
        bool from_parent = maxmip_parent_bound(cache, texel, level, top, bound);
        bool need_own = !from_parent || (level < 0.5 && h0 + t < bound);
        vec4 value = maxmip_own_texel(cache, texel, level, map_size, need_own);
        if (!from_parent) {
            bound = max(max(value.x, value.y), max(value.z, value.w));
        }
        // rising: the ray's lowest point in the cell is its entry
        bool below = h0 + t < bound;
        if (below && level < 0.5) {
            // rising: height h0 + t at the segment's start, changing by t_exit - t
            vec3 q = maxmip_patch(value, origin, dir, index, t, t_exit, h0 + t, t_exit - t);
            if (!first && q.z >= 0.0) {
                return 0.0;
            }
            // the start root typed by the slope f'(0) = beta (surfmaps.reference.maxmip.
            // START_SLACK): on the surface and going into the solid, blocked at once
            if (first && q.y > 0.0 && abs(q.z) <= MAXMIP_START_SLACK) {
                return 0.0;
            }
            float root = maxmip_entry_root(q.x, q.y, q.z);
            if (root >= -MAXMIP_ROOT_SLACK && root <= 1.0) {
                return 0.0;
            }
        } else if (below) {
            maxmip_descend(index, level, cache, period, i, map_size, origin, dir, t, 0.0);
            continue;
        }
        // Skipped at the top level (above the global bound, rising) or at height 1: visible.
        if ((!below && level >= top) || t_exit >= t_end) {
            return 1.0;
        }
        t = maxmip_leave(index, level, cache, counts, period, i, bx, by, t_exit, dir, corner,
                         top, map_size, false, h0,
                         maxmip_corner_height(value, dir, below && level < 0.5, bound));
        first = false;
    }
    return 0.0;
}

// maxmip's shadow of a disc light: the fraction of u_shadow_steps directions over the cone of
// half-angle u_shadow_radius degrees around L that maxmip_shadow_trace finds unblocked, on the
// equal-solid-angle spiral of surfmaps.select.ground_truth.disc_directions (same basis: e1 =
// normalize(L x helper), helper x unless |L.x| >= 0.9, e2 = L x e1). Directions at or under the
// polygon's plane are blocked; the ray's run is L.xy / max(L.z, 1e-3) * scale per height.
float maxmip_soft_shadow(vec2 uv, float h0, vec3 light_t) {
    float n_s = clamp(float(u_shadow_steps), 0.0, float(MAX_STEPS_BOUND));
    if (n_s < 1.0) {
        return 1.0;
    }
    vec3 l = safe_normalize(light_t, vec3(0.0, 0.0, 1.0));
    vec3 helper = abs(l.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 e1 = safe_normalize(cross(l, helper), vec3(0.0, 0.0, 1.0));
    vec3 e2 = cross(l, e1);
    // 1 - cos(rho) = 2 sin^2(rho / 2) and sin^2(theta) = (1 - cos theta)(1 + cos theta): no
    // cancellation in float32 (1 - cos of a 5-degree cone loses 4 digits)
    float half_sin = sin(0.5 * radians(clamp(u_shadow_radius, 0.0, 90.0)));
    float cap = 2.0 * half_sin * half_sin;
    vec2 map_size = vec2(textureSize(u_surface_map, 0));
    vec2 origin = uv * map_size - 0.5;
    float golden = 3.14159265358979 * (3.0 - sqrt(5.0));
    float lit = 0.0;
    for (int k = 0; k < MAX_STEPS_BOUND; ++k) {
        float fk = float(k);
        if (fk >= n_s) {
            break;
        }
        float one_minus_cos = (fk + 0.5) / n_s * cap;
        float cos_theta = 1.0 - one_minus_cos;
        float sin_theta = sqrt(max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
        float phi = fk * golden;
        vec3 dir = cos_theta * l + sin_theta * (cos(phi) * e1 + sin(phi) * e2);
        if (dir.z > 0.0) {
            vec2 step = dir.xy / max(dir.z, SURFMAPS_MIN_VZ) * u_scale;
            lit += maxmip_shadow_trace(origin, h0, step * map_size);
        }
    }
    return lit / n_s;
}
#endif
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
    g_view_t = view_t;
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
#ifdef REFINEMENT_TOLERANCE
        // Sideways extent of the bracket in texels, the larger axis of its footprint:
        // max(|PV.x| W, |PV.y| H) / m (0 straight down). Each bisection halves it, so the count
        // is clamp(ceil(log2(extent / tolerance)), 0, refinements), evaluated by halving and
        // comparing (exact in float: no log2 of 0, no NaN; surfmaps.reference.parallax.
        // refinement_count).
        vec2 map_texels = vec2(textureSize(u_surface_map, 0));
        float extent = max(abs(pv.x) * map_texels.x, abs(pv.y) * map_texels.y) / m;
#endif
        for (int i = 0; i < SURFMAPS_MAX_REFINEMENT; ++i) {
            if (float(i) >= refinements) {
                break;
            }
#ifdef REFINEMENT_TOLERANCE
            if (extent <= u_refinement_tolerance) {
                break;
            }
            extent *= 0.5;
#endif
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
#elif defined(METHOD_MAXMIP)
    // Tevs et al. 2008: the exact first hit of the view ray (uv - PV.xy * s at height 1 - s,
    // PV.xy = V.xy / V.z * scale) with the bilinear field, traced over the max pyramid.
    vec2 pv = view_t.xy / max(view_t.z, SURFMAPS_MIN_VZ) * u_scale;
    vec2 map_size = vec2(textureSize(u_surface_map, 0));
    float s_hit = maxmip_trace(v_uv * map_size - 0.5, -pv * map_size);
    uv = v_uv - pv * s_hit;
    depth = s_hit;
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
#if defined(USE_HEIGHT) && !defined(SURFMAPS_MARCHING) && !defined(METHOD_MAXMIP)
    depth = 1.0 - surface.a;
#endif
    normal = tbn_ok ? safe_normalize(tbn * decode_normal(surface), n_interp) : n_interp;
#endif  // USE_NORMAL_MAP

    vec3 base_color = vec3(1.0);
#ifdef USE_BASE_COLOR_MAP
    base_color = textureGrad(u_base_color_map, uv, g_duv_dx, g_duv_dy).rgb;
#endif
    float shininess = max(u_shininess, 1e-3);
    // Ambient once (docs/methods.md 2.1): M_a * sum of the lights' ambient colours, unattenuated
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
#if defined(MAXMIP_SHADOWS) && defined(USE_NORMAL_MAP) && defined(METHOD_MAXMIP)
        if (tbn_ok) {
            shadow = maxmip_soft_shadow(uv, surface.a, light * tbn);
        }
#endif
        lit += attenuation * shadow * (diffuse + specular);
    }
    vec3 color = u_ambient * base_color * ambient_light + lit;
#ifdef USE_EMISSIVE
    vec3 emissive = u_emissive;
#ifdef USE_EMISSIVE_MAP
    emissive *= textureGrad(u_emissive_map, uv, g_duv_dx, g_duv_dy).rgb;
#endif
    color += emissive;
#endif
#ifdef STUDY_MODE
    o_color = vec4(uv, depth, g_fetches);
    o_study_entry = vec4(v_uv, g_converged, 1.0);
    o_study_view = vec4(g_view_t, 1.0);
#else
    o_color = vec4(color, 1.0);
#endif
}
