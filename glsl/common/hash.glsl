// The PCG hash behind all per-strand variation; twin of src/model/random.rs.
#ifndef AFROHAIR_HASH_GLSL
#define AFROHAIR_HASH_GLSL

uint pcg(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

uint rng_new(uint seed, uint index) { return pcg(seed ^ pcg(index)); }

float rng_uniform(inout uint state) {
    state = pcg(state);
    return float(state >> 8u) / 16777216.0;
}

#endif
