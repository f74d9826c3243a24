// Accumulating a fragment's opacity into the opacity slices (additive blending): the
// fragment adds to every slice whose far boundary lies beyond its depth. This pass holds
// slices [frame.osm.w, frame.osm.w + 4·OSM_TARGETS_PER_PASS).
#ifndef AFROHAIR_OSM_WRITE_GLSL
#define AFROHAIR_OSM_WRITE_GLSL
#include "frame.glsl"

layout(location = 0) out vec4 osm_out0;
layout(location = 1) out vec4 osm_out1;
layout(location = 2) out vec4 osm_out2;
layout(location = 3) out vec4 osm_out3;

void osm_write(float opacity) {
    float first = frame.osm.w;
    // Slice k (boundary (k+1)/K) gets this fragment when depth·K < k + 1.
    float s = gl_FragCoord.z * frame.osm.x;
    vec4 base = vec4(0.0, 1.0, 2.0, 3.0);
    osm_out0 = opacity * step(s, first + base + 1.0);
    osm_out1 = opacity * step(s, first + base + 5.0);
    osm_out2 = opacity * step(s, first + base + 9.0);
    osm_out3 = opacity * step(s, first + base + 13.0);
}

#endif
