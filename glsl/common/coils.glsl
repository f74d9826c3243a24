// Random coily strands in a tileable volume: the one definition that both the shell
// textures (shell_gen.comp) and explicit coiled strands (coil_expand.comp) grow from.
// Mirrors ShellGenParams in src/model/curly.rs.
#ifndef AFROHAIR_COILS_GLSL
#define AFROHAIR_COILS_GLSL
#include "hash.glsl"
#include "shared.glsl"

struct CoilParams {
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
    uint pad0, pad1;     // to 64 bytes, as in Rust, so blocks that embed it agree
};

const float TAU = 6.2831853;

struct Strand {
    vec2 root;
    vec2 lean;
    float radius, pitch, phase, hand;
    float skip_at, switch_at;
    float end;  // mm: strands end unevenly, so the outer shells thin out
    float wander;        // mm: how far the coil's axis strays sideways (kinks, not springs)
    vec2 wander_phase;
};

// Heights (mm per radian) over which a coil's axis wanders, in coil pitches.
const float WANDER_PITCHES = 2.5;

// The farthest a coil's axis strays sideways (mm), for coils of `radius` in hair `height`
// tall (mm) with variation `randomness`.
float coil_wander_max(float radius, float height, float randomness) {
    return (1.2 * radius + 0.03 * height) * randomness;
}

Strand coil_strand(CoilParams p, uint i) {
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
    s.end = p.height * (1.0 - COIL_TIP_SPREAD * rng_uniform(r));
    // Drawn last, so the strands' other draws stay as they were.
    // Tall hair strays further: over a 12 cm afro a coil drifts by millimetres.
    s.wander = coil_wander_max(p.coil_radius, p.height, p.randomness) * rng_uniform(r);
    s.wander_phase = TAU * vec2(rng_uniform(r), rng_uniform(r));
    return s;
}

// Where strand s's coil axis is at height z: its root, its lean, and a slow sideways wander
// that bends the coil as natural hair kinks, so tall styles do not read as straight
// radial fibres.
vec2 coil_axis(CoilParams p, Strand s, float z) {
    float w = z / (WANDER_PITCHES * p.pitch);
    vec2 wave = vec2(sin(w + s.wander_phase.x), sin(0.71 * w + s.wander_phase.y));
    return s.root + s.lean * z + s.wander * (wave - sin(s.wander_phase));
}

// Position (tile mm) of strand s at height z above the scalp.
vec3 coil(CoilParams p, Strand s, float z) {
    float turns = s.hand * (z < s.switch_at ? z : 2.0 * s.switch_at - z) / s.pitch;
    float theta = s.phase + TAU * turns + (z > s.skip_at ? 3.1415927 : 0.0);
    // Spongy root region: the coil opens up over the first `spongy` mm.
    float open = p.spongy > 0.0 ? smoothstep(0.0, p.spongy, z) : 1.0;
    float r = s.radius * (0.25 + 0.75 * open);
    return vec3(coil_axis(p, s, z) + r * vec2(cos(theta), sin(theta)), z);
}

#endif
