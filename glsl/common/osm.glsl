// Opacity shadow maps (Kim & Neumann 2001) for the key light (light 0): K slices
// perpendicular to the light between the hair's near and far bounds; slice k holds the
// opacity of all hair in front of its far boundary (k+1)/K. Four slices per RGBA texel.
#ifndef AFROHAIR_OSM_GLSL
#define AFROHAIR_OSM_GLSL
#include "frame.glsl"

layout(binding = BIND_OSM) uniform sampler2DArray osm_map;

float osm_slice(vec2 uv, int k) {
    if (k < 0) return 0.0;
    k = min(k, int(frame.osm.x) - 1);
    return texture(osm_map, vec3(uv, float(k / OSM_PER_TARGET)))[k % OSM_PER_TARGET];
}

// Transmittance of the key light to world position p: exp(−σ·opacity), with the opacity
// interpolated between the slices around p's depth.
float osm_transmittance(vec3 p) {
    if (frame.osm.z < 0.5) return 1.0;
    vec4 c = frame.light_view_proj * vec4(p, 1.0);
    vec2 uv = c.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
    float s = clamp(c.z, 0.0, 1.0) * frame.osm.x - 1.0;
    int k = int(floor(s));
    float opacity = mix(osm_slice(uv, k), osm_slice(uv, k + 1), fract(s));
    return exp(-frame.osm.y * opacity);
}

// Light i's share after hair shadows: only the key light has a map.
float light_shadow(int i, vec3 p) { return i == 0 ? osm_transmittance(p) : 1.0; }

#endif
