#version 460
// Curly-hair shell textures (paper §3.1): random coily strands grown in a tileable volume,
// sliced into slabs, one per shell. Each texel of each shell gets the opacity of the strands
// that cross its slab there, and their direction (tangent map). One dispatch makes all.
//
// Coils follow Curly-Cue's observations: phases are blended (never positions), strands lock
// phase into clumps, the region near the scalp is looser ("spongy"), some strands skip half
// a period (frizz), and some reverse their curl (switchbacks).
#include "../common/shared.glsl"
#include "../common/hash.glsl"

layout(local_size_x = SHELLGEN_LOCAL, local_size_y = SHELLGEN_LOCAL) in;
layout(binding = BIND_SHELLGEN_OPACITY, rgba8) writeonly uniform image2DArray opacity_map;
layout(binding = BIND_SHELLGEN_TANGENT, rgba8) writeonly uniform image2DArray tangent_map;

layout(push_constant) uniform Params {
    float tile;          // tile side, mm
    float height;        // hair height, mm
    float coil_radius;   // mm
    float pitch;         // mm per turn
    float thickness;     // strand diameter, mm
    float randomness;    // 0..1 variation of radius, pitch and lean
    float spongy;        // mm of looser coil near the scalp
    float clumping;      // 0..1 phase locking to the clump
    float skip;          // probability of a half-period skip
    float switchback;    // probability of a curl reversal
    uint strands;        // strands in the tile
    uint clumps;         // clumps in the tile
    uint shells;
    uint seed;
} p;

const float TAU = 6.2831853;

struct Strand {
    vec2 root;
    vec2 lean;
    float radius, pitch, phase, hand;
    float skip_at, switch_at;
};

Strand strand(uint i) {
    uint r = rng_new(p.seed, i);
    Strand s;
    // Strands gather round clump centres; a clump's strands share its phase (phase
    // locking), so together they read as one thicker coil, as natural coils do.
    uint clump = i % p.clumps;
    uint c = rng_new(p.seed ^ 0x9e3779b9u, clump);
    vec2 centre = vec2(rng_uniform(c), rng_uniform(c)) * p.tile;
    float a0 = TAU * rng_uniform(r);
    float spread = p.coil_radius * (0.25 + 1.5 * (1.0 - p.clumping)) * sqrt(rng_uniform(r));
    s.root = centre + spread * vec2(cos(a0), sin(a0));
    float clump_phase = TAU * rng_uniform(c);
    float own_phase = TAU * rng_uniform(r);
    // Blend phases on the circle, never positions.
    vec2 blended = mix(vec2(cos(own_phase), sin(own_phase)), vec2(cos(clump_phase), sin(clump_phase)), p.clumping);
    s.phase = atan(blended.y, blended.x);
    s.radius = p.coil_radius * (1.0 + p.randomness * (rng_uniform(r) - 0.5));
    s.pitch = p.pitch * (1.0 + p.randomness * (rng_uniform(r) - 0.5));
    float a = TAU * rng_uniform(r);
    s.lean = vec2(cos(a), sin(a)) * (0.35 * p.randomness * rng_uniform(r));
    s.hand = rng_uniform(c) < 0.5 ? 1.0 : -1.0;
    s.skip_at = rng_uniform(r) < p.skip ? rng_uniform(r) * p.height : 1e9;
    s.switch_at = rng_uniform(r) < p.switchback ? rng_uniform(r) * p.height : 1e9;
    return s;
}

// Position (tile mm) of strand s at height z above the scalp.
vec3 coil(Strand s, float z) {
    float turns = s.hand * (z < s.switch_at ? z : 2.0 * s.switch_at - z) / s.pitch;
    float theta = s.phase + TAU * turns + (z > s.skip_at ? 3.1415927 : 0.0);
    // Spongy root region: the coil opens up over the first `spongy` mm.
    float open = p.spongy > 0.0 ? smoothstep(0.0, p.spongy, z) : 1.0;
    float r = s.radius * (0.25 + 0.75 * open);
    return vec3(s.root + s.lean * z + r * vec2(cos(theta), sin(theta)), z);
}

vec2 wrap(vec2 d) { return d - p.tile * round(d / p.tile); }

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= SHELL_TEXELS || id.y >= SHELL_TEXELS || id.z >= p.shells) return;
    vec2 texel = (vec2(id.xy) + 0.5) / float(SHELL_TEXELS) * p.tile;
    float slab = p.height / float(p.shells);
    float z0 = float(id.z) * slab;
    float half_width = 0.5 * p.thickness;
    float aa = 0.5 * p.tile / float(SHELL_TEXELS);
    float best = 0.0;
    vec3 best_t = vec3(0.0, 0.0, 1.0);
    for (uint i = 0u; i < p.strands; ++i) {
        Strand s = strand(i);
        // Skip strands whose coil cannot reach this texel within the slab.
        float reach = s.radius + half_width + length(s.lean) * slab + aa;
        if (length(wrap(texel - s.root - s.lean * z0)) > reach) continue;
        vec3 a = coil(s, z0);
        for (int k = 1; k <= SHELLGEN_STEPS; ++k) {
            vec3 b = coil(s, z0 + slab * float(k) / float(SHELLGEN_STEPS));
            // Distance from the texel to segment ab, projected on the slab (toroidally).
            vec2 ab = b.xy - a.xy;
            vec2 ap = wrap(texel - a.xy);
            float t = clamp(dot(ap, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
            float d = length(ap - ab * t);
            float o = 1.0 - smoothstep(half_width - aa, half_width + aa, d);
            if (o > best) {
                best = o;
                best_t = normalize(b - a);
            }
            a = b;
        }
    }
    imageStore(opacity_map, ivec3(id), vec4(best));
    imageStore(tangent_map, ivec3(id), vec4(best_t * 0.5 + 0.5, best));
}
