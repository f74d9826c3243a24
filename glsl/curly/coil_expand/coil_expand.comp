#version 460
// Curly hair as explicit coiled strands, for comparison with the shells (the paper's
// argument for shells, made measurable). Each strand is one of coils.glsl's coils, rooted
// at a random point of the hair-bearing scalp and grown along its normal.
#include "../../common/shared.glsl"
#include "../../common/scalp.glsl"
#include "../../common/coils.glsl"

layout(local_size_x = EXPAND_LOCAL_SIZE) in;
layout(binding = BIND_COIL_SCALP) uniform samplerBuffer scalp;
layout(std430, binding = BIND_COIL_STRANDS) writeonly buffer Strands { vec4 strands[]; };

layout(push_constant) uniform Params {
    CoilParams p;
    uint strand_count;
};

void main() {
    uint s = gl_GlobalInvocationID.x;
    if (s >= strand_count) return;
    uint rng = rng_new(p.seed ^ 0x5bd1e995u, s);
    // A root inside the hairline, uniformly by scalp coordinates.
    vec2 uv = vec2(0.5);
    bool found = false;
    for (int k = 0; k < 16 && !found; ++k) {
        uv = vec2(rng_uniform(rng), rng_uniform(rng));
        ScalpTexel t;
        SCALP_LOOKUP(scalp, uv, t);
        found = rng_uniform(rng) < t.position_mask.w;
    }
    ScalpTexel t;
    SCALP_LOOKUP(scalp, uv, t);
    vec3 root = t.position_mask.xyz;
    vec3 n = normalize(t.normal.xyz);
    vec3 tu = normalize(abs(n.y) < 0.95 ? cross(vec3(0.0, 1.0, 0.0), n) : cross(vec3(1.0, 0.0, 0.0), n));
    vec3 tv = cross(n, tu);
    Strand c = coil_strand(p, s % p.strands);
    vec2 start = coil(p, c, 0.0).xy;
    for (int j = 0; j < STRAND_POINTS; ++j) {
        float z = c.end * float(j) / float(STRAND_POINTS - 1);
        vec3 q = coil(p, c, z);
        vec2 d = (q.xy - start) * 0.001;
        vec3 pos = root + tu * d.x + tv * d.y + n * (z * 0.001);
        strands[s * uint(STRAND_POINTS) + uint(j)] = vec4(pos, found ? 1.0 : -1.0);
    }
}
