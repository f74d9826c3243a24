#version 460
// Evaluates illumination.glsl on a batch of (T, L, V, material) cases, so tests can hold it
// to the CPU reference in src/shading.rs. t.w carries a hair shadow and p1.w the
// multiple-scattering share; each case writes (diffuse, specular, f_dir, direct) and then
// (multiple scattering, diffuse, specular, 0), the last two as the strands split them.
#include "../common/illumination.glsl"

layout(local_size_x = 64) in;

struct Case { vec4 t; vec4 l; vec4 v; vec4 p0; vec4 p1; };
layout(std430, binding = 0) readonly buffer Cases { Case cases[]; };
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform Params { uint count; } params;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.count) return;
    Case c = cases[i];
    HairMaterial m = HairMaterial(c.p0.x, c.p0.y, c.p0.z, c.p0.w, c.p1.x, c.p1.y, c.p1.z);
    vec2 ds = hair_direct(m, c.t.xyz, c.l.xyz, c.v.xyz);
    float f = hair_f_dir(m, normalize(c.t.xyz), normalize(c.l.xyz), normalize(c.v.xyz));
    results[2u * i] = vec4(ds.x, ds.y, f, ds.x + ds.y);
    // The strands' split (strand_common.glsl): the smooth part per vertex, the lobe from T·H.
    vec3 t = normalize(c.t.xyz), l = normalize(c.l.xyz), v = normalize(c.v.xyz);
    vec2 smooth_part = hair_direct_smooth(m, t, l, v);
    float th = hair_half_cos(t, l, v);
    float split_specular = smooth_part.y * hair_highlight(m, max(1.0 - th * th, 0.0));
    results[2u * i + 1u] = vec4(hair_multiple(m, c.p1.w, c.t.w), smooth_part.x, split_specular, 0.0);
}
