// Hair shadows of the key light (light 0), in one of four modes (SHADOW_MODE, fixed per pipeline):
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

layout(binding = BIND_OSM) uniform sampler2DArray osm_map;
layout(binding = BIND_SHADOW_DEPTH) uniform sampler2D shadow_depth;

float osm_slice(vec2 uv, int k) {
    if (k < 0) return 0.0;
    k = min(k, int(frame.osm.x) - 1);
    return texture(osm_map, vec3(uv, float(k / OSM_PER_TARGET)))[k % OSM_PER_TARGET];
}

// Accumulated opacity at slice coordinate s (slice k ends at s = k + 1), interpolated
// between the slices around it.
float osm_opacity(vec2 uv, float s) {
    s -= 1.0;
    int k = int(floor(s));
    return mix(osm_slice(uv, k), osm_slice(uv, k + 1), fract(s));
}

// Slice coordinate of light depth z at map position uv: linear over the hair's bounds for
// OSM, from the texel's nearest hair for deep opacity maps.
float osm_slice_coord(vec2 uv, float z) {
    if (SHADOW_MODE == SHADOW_DEEP) {
        float z0 = textureLod(shadow_depth, uv, 0.0).r;
        return max(z - z0, 0.0) / frame.shadow.y;
    }
    return z * frame.osm.x;
}

// Fraction of the PCF kernel around uv that the depth map leaves lit at depth z.
float shadow_map_lit(vec2 uv, float z) {
    vec2 texel = 1.0 / vec2(textureSize(shadow_depth, 0));
    float lit = 0.0;
    for (int y = -SHADOW_PCF_RADIUS; y <= SHADOW_PCF_RADIUS; ++y) {
        for (int x = -SHADOW_PCF_RADIUS; x <= SHADOW_PCF_RADIUS; ++x) {
            float d = textureLod(shadow_depth, uv + vec2(x, y) * texel, 0.0).r;
            lit += z - frame.shadow.z <= d ? 1.0 : 0.0;
        }
    }
    float side = float(2 * SHADOW_PCF_RADIUS + 1);
    return lit / (side * side);
}

// Transmittance of the key light to world position p.
float osm_transmittance(vec3 p) {
    if (SHADOW_MODE == SHADOW_NONE) return 1.0;
    vec4 c = frame.light_view_proj * vec4(p, 1.0);
    vec2 uv = c.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
    float z = clamp(c.z, 0.0, 1.0);
    if (SHADOW_MODE == SHADOW_MAP) return shadow_map_lit(uv, z);
    return exp(-frame.osm.y * osm_opacity(uv, osm_slice_coord(uv, z)));
}

// Light i's share after hair shadows: only the key light has a map.
float light_shadow(int i, vec3 p) { return i == 0 ? osm_transmittance(p) : 1.0; }

#endif
