// Hair shadows of the first SHADOWED_LIGHTS lights, each with its own maps (light i's
// opacity layers follow light i − 1's, its depth map is layer i), in one of four modes
// (SHADOW_MODE, fixed per pipeline):
// - opacity shadow maps (Kim & Neumann 2001): K slices perpendicular to the light between
//   the hair's near and far bounds; slice k holds the opacity of all hair in front of its
//   far boundary (k+1)/K, four slices per RGBA texel;
// - deep opacity maps (Yuksel & Keyser 2008): the same slices, but starting at each texel's
//   own nearest-hair depth from the depth map, each frame.shadow.y thick;
// - a classic depth shadow map (the paper's §4), filtered with PCF;
// - none.
#ifndef AFROHAIR_OSM_GLSL
#define AFROHAIR_OSM_GLSL
#include "frame.glsl"

// The mode is fixed per pipeline: llvmpipe runs both sides of every branch under a lane
// mask, so a uniform `if` would pay for all four lookups.
layout(constant_id = SPEC_SHADOW_MODE) const int SHADOW_MODE = SHADOW_OSM;
layout(constant_id = SPEC_LIGHT_PASS) const int LIGHT_PASS = LIGHT_PASS_NONE;

layout(binding = BIND_OSM) uniform sampler2DArray osm_map;
layout(binding = BIND_SHADOW_DEPTH) uniform sampler2DArray shadow_depth;

float osm_slice(int light, vec2 uv, int k) {
    if (k < 0) return 0.0;
    k = min(k, int(frame.osm.x) - 1);
    float layer = float(light * int(frame.osm.z) + k / OSM_PER_TARGET);
    return texture(osm_map, vec3(uv, layer))[k % OSM_PER_TARGET];
}

// Accumulated opacity at slice coordinate s (slice k ends at s = k + 1), interpolated
// between the slices around it.
float osm_opacity(int light, vec2 uv, float s) {
    s -= 1.0;
    int k = int(floor(s));
    return mix(osm_slice(light, uv, k), osm_slice(light, uv, k + 1), fract(s));
}

// Slice coordinate of light depth z at map position uv: linear over the hair's bounds for
// OSM, from the texel's nearest hair for deep opacity maps.
float osm_slice_coord(int light, vec2 uv, float z) {
    if (SHADOW_MODE == SHADOW_DEEP) {
        float z0 = textureLod(shadow_depth, vec3(uv, float(light)), 0.0).r;
        return max(z - z0, 0.0) / frame.shadow.y;
    }
    return z * frame.osm.x;
}

// Fraction of the PCF kernel around uv that light `light`'s depth map leaves lit at depth z.
float shadow_map_lit(int light, vec2 uv, float z) {
    vec2 texel = 1.0 / vec2(textureSize(shadow_depth, 0).xy);
    float lit = 0.0;
    for (int y = -SHADOW_PCF_RADIUS; y <= SHADOW_PCF_RADIUS; ++y) {
        for (int x = -SHADOW_PCF_RADIUS; x <= SHADOW_PCF_RADIUS; ++x) {
            float d = textureLod(shadow_depth, vec3(uv + vec2(x, y) * texel, float(light)), 0.0).r;
            lit += z - frame.shadow.z <= d ? 1.0 : 0.0;
        }
    }
    float side = float(2 * SHADOW_PCF_RADIUS + 1);
    return lit / (side * side);
}

// Transmittance of light `light` to world position p.
float osm_transmittance(int light, vec3 p) {
    // No light looks up its own maps while they are drawn.
    if (SHADOW_MODE == SHADOW_NONE || LIGHT_PASS != LIGHT_PASS_NONE) return 1.0;
    vec4 c = frame_light_view_proj(light) * vec4(p, 1.0);
    vec2 uv = c.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
    float z = clamp(c.z, 0.0, 1.0);
    if (SHADOW_MODE == SHADOW_MAP) return shadow_map_lit(light, uv, z);
    return exp(-frame.osm.y * osm_opacity(light, uv, osm_slice_coord(light, uv, z)));
}

// Light i's share after hair shadows; lights past SHADOWED_LIGHTS have no maps.
float light_shadow(int i, vec3 p) {
    return i < SHADOWED_LIGHTS ? osm_transmittance(i, p) : 1.0;
}

// Every light's share at p (component i: light i), for lookups made per vertex.
vec4 light_shadows(vec3 p) {
    vec4 t = vec4(1.0);
    if (LIGHT_PASS != LIGHT_PASS_NONE) return t;
    for (int i = 0; i < min(SHADOWED_LIGHTS, MAX_LIGHTS); ++i) t[i] = osm_transmittance(i, p);
    return t;
}

// Whether the soft modes are looked up per vertex on smooth surfaces: opacity maps vary
// over several millimetres, a classic shadow map's hard edge would not survive it.
const bool SHADOWS_PER_VERTEX = SHADOW_MODE == SHADOW_OSM || SHADOW_MODE == SHADOW_DEEP;

#endif
