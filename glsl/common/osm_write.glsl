// What the hair's light passes write. Drawing the light's depth map (LIGHT_PASS_DEPTH),
// a fragment only counts if it is at least SHADOW_DEPTH_ALPHA opaque. Accumulating the
// opacity slices (additive blending), it adds to every slice whose far boundary lies
// beyond its depth; this pass holds slices [frame.osm.w, frame.osm.w + 4·OSM_TARGETS_PER_PASS).
#ifndef AFROHAIR_OSM_WRITE_GLSL
#define AFROHAIR_OSM_WRITE_GLSL
#include "osm.glsl"

layout(location = 0) out vec4 osm_out0;
layout(location = 1) out vec4 osm_out1;
layout(location = 2) out vec4 osm_out2;
layout(location = 3) out vec4 osm_out3;

// `opacity` goes into the slices; `solid` decides whether the fragment writes depth (a
// strand is thinner than a texel but blocks a classic shadow map's ray as a line would).
void osm_write(float opacity, float solid) {
    if (LIGHT_PASS == LIGHT_PASS_DEPTH) {
        if (solid < SHADOW_DEPTH_ALPHA) discard;
        return;
    }
    float first = frame.osm.w;
    // Slice k (boundary k + 1) gets this fragment when its slice coordinate s < k + 1.
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(osm_map, 0).xy);
    float s = osm_slice_coord(int(frame.options.y), uv, gl_FragCoord.z);
    vec4 base = vec4(0.0, 1.0, 2.0, 3.0);
    osm_out0 = opacity * step(s, first + base + 1.0);
    osm_out1 = opacity * step(s, first + base + 5.0);
    osm_out2 = opacity * step(s, first + base + 9.0);
    osm_out3 = opacity * step(s, first + base + 13.0);
}

#endif
