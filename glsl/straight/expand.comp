#version 460
#extension GL_EXT_control_flow_attributes : require
// Strand expansion (paper §3.2): each invocation grows one strand from the control hairs.
// src/model/strands.rs (ExpandInputs::expand) is the CPU twin of this shader.
#include "../common/shared.glsl"
#include "../common/hash.glsl"
#include "../common/scalp.glsl"

layout(local_size_x = EXPAND_LOCAL_SIZE) in;

struct Control { vec4 root_uv; vec4 info; int neighbours[CONTROL_NEIGHBOURS]; };
struct Edit { uint strand; uint point; uint pad0; uint pad1; vec4 offset; };

layout(std430, binding = BIND_EXPAND_CONTROLS) readonly buffer Controls { Control controls[]; };
// A texel buffer, not a storage buffer: llvmpipe fetches texels for all lanes at once but
// reads storage buffers lane by lane, and these are most of the pass's reads.
layout(binding = BIND_EXPAND_POINTS) uniform samplerBuffer control_points;
layout(binding = BIND_EXPAND_SCALP) uniform samplerBuffer scalp;
layout(std430, binding = BIND_EXPAND_DELETED) readonly buffer Deleted { uint deleted[]; };
layout(std430, binding = BIND_EXPAND_EDITS) readonly buffer Edits { Edit edits[]; };
layout(std430, binding = BIND_EXPAND_STRANDS) writeonly buffer Strands { vec4 strands[]; };

layout(push_constant) uniform Params {
    uint strand_count;
    uint copies;
    uint control_count;
    uint seed;
    float blend_radius;
    float length_jitter;
    float frizz;
    float taper_start;
    uint edit_count;
} params;

vec3 curve[CONTROL_POINTS];

vec3 curve_at(int i) { return curve[clamp(i, 0, CONTROL_POINTS - 1)]; }

vec3 catmull_rom(float t) {
    float x = t * float(CONTROL_POINTS - 1);
    int i = min(int(floor(x)), CONTROL_POINTS - 2);
    float f = x - float(i);
    vec3 p0 = curve_at(i - 1), p1 = curve_at(i), p2 = curve_at(i + 1), p3 = curve_at(i + 2);
    return 0.5 * (2.0 * p1 + (p2 - p0) * f + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * (f * f)
                  + (3.0 * p1 - p0 - 3.0 * p2 + p3) * (f * f * f));
}

void main() {
    uint s = gl_GlobalInvocationID.x;
    if (s >= params.strand_count) return;
    uint c = min(s / max(params.copies, 1u), params.control_count - 1u);
    Control ctrl = controls[c];
    uint rng = rng_new(params.seed, s);

    vec2 base = ctrl.root_uv.xy;
    vec2 extent = ctrl.root_uv.zw;
    vec2 uv = base;
    for (int k = 0; k < 4; ++k) {
        float angle = 6.2831855 * rng_uniform(rng);
        float radius = sqrt(rng_uniform(rng));
        vec2 cand = clamp(base + vec2(cos(angle), sin(angle)) * radius * extent, vec2(0.0), vec2(1.0));
        ScalpTexel t;
        SCALP_LOOKUP(scalp, cand, t);
        if (t.position_mask.w > 0.5) { uv = cand; break; }
    }
    ScalpTexel at_root;
    SCALP_LOOKUP(scalp, uv, at_root);
    vec3 root = at_root.position_mask.xyz;

    vec3 shape[CONTROL_POINTS];
    for (int j = 0; j < CONTROL_POINTS; ++j) shape[j] = vec3(0.0);
    float wsum = 0.0, len = 0.0;
    for (int n = 0; n <= CONTROL_NEIGHBOURS; ++n) {
        int idx = n == 0 ? int(c) : ctrl.neighbours[n - 1];
        if (idx < 0) continue;
        vec3 r0 = texelFetch(control_points, idx * CONTROL_POINTS).xyz;
        float q = min(distance(root, r0) / params.blend_radius, 1.0);
        float w = (1.0 - q * q) * (1.0 - q * q);
        if (n == 0) w += 1e-3;
        if (w <= 0.0) continue;
        for (int j = 0; j < CONTROL_POINTS; ++j)
            shape[j] += (texelFetch(control_points, idx * CONTROL_POINTS + j).xyz - r0) * w;
        len += controls[idx].info.x * w;
        wsum += w;
    }
    float fx = rng_uniform(rng) - 0.5, fy = rng_uniform(rng) - 0.5, fz = rng_uniform(rng) - 0.5;
    vec3 frizz = vec3(fx, fy, fz) * (2.0 * params.frizz);
    len = len / wsum * (1.0 + params.length_jitter * (2.0 * rng_uniform(rng) - 1.0));
    for (int j = 0; j < CONTROL_POINTS; ++j) {
        float t = float(j) / float(CONTROL_POINTS - 1);
        curve[j] = root + shape[j] / wsum + frizz * (t * t);
    }
    for (uint e = 0u; e < params.edit_count; ++e) {
        if (edits[e].strand != s) continue;
        for (int j = 1; j < CONTROL_POINTS; ++j) {
            float d = abs(float(j) - float(edits[e].point));
            float w = max(1.0 - d / 2.0, 0.0);
            curve[j] += edits[e].offset.xyz * (w * w);
        }
    }

    bool is_deleted = (deleted[s / 32u] & (1u << (s % 32u))) != 0u;
    float seg = len / float(STRAND_POINTS - 1);
    vec3 prev_sample = catmull_rom(0.0);
    vec3 pos = root;
    vec3 dir = vec3(0.0, -1.0, 0.0);
    // Unrolled, every point's spline segment is a constant, so the control curve stays in
    // registers rather than being indexed per lane.
    [[unroll]] for (int j = 0; j < STRAND_POINTS; ++j) {
        float t = float(j) / float(STRAND_POINTS - 1);
        if (j > 0) {
            vec3 cur = catmull_rom(t);
            vec3 d = cur - prev_sample;
            if (length(d) > 1e-9) dir = normalize(d);
            pos += dir * seg;
            prev_sample = cur;
        }
        float taper = 1.0 - 0.85 * smoothstep(params.taper_start, 1.0, t);
        strands[s * uint(STRAND_POINTS) + uint(j)] = vec4(pos, is_deleted ? -1.0 : taper);
    }
}
