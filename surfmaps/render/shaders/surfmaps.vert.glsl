#version 330 core
// surfmaps vertex shader (GLSL 3.30 core). Defines are inserted after #version by
// surfmaps.render.shaders.specialise; the names come from surfmaps.plan.needs.
//
// Passes the world position, the mesh normal and (with USE_NORMAL_MAP) the tangent with its
// handedness w to the fragment shader, which builds TBN = (T, B, N) with B = w * cross(N, T)
// (docs/conventions.md; the thesis interpolates the TBN matrix rather than 8 tangent-space light
// vectors, docs/methods.md 2.1). View and light vectors are formed per fragment from the world
// position, so they are exact for any light count.

in vec3 a_position;
in vec3 a_normal;
in vec2 a_uv;
#ifdef USE_NORMAL_MAP
in vec4 a_tangent;
out vec4 v_tangent;
#ifdef USE_BINORMAL_ATTRIBUTE
in vec3 a_binormal;
out vec3 v_binormal;
#endif
#endif

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;

out vec3 v_world_position;
out vec3 v_normal;
out vec2 v_uv;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world_position = world.xyz;
    v_normal = u_normal_matrix * a_normal;
    v_uv = a_uv;
#ifdef USE_NORMAL_MAP
    // Tangents are directions on the surface: they transform with the model matrix.
    v_tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w);
#ifdef USE_BINORMAL_ATTRIBUTE
    v_binormal = mat3(u_model) * a_binormal;
#endif
#endif
    gl_Position = u_projection * (u_view * world);
}
