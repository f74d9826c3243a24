#version 460
// Strands into one layer of layered opacity maps (see ribbons_layered.vert).
#include "../common/osm.glsl"
layout(location = 2) in float coverage;
layout(location = 6) flat in int osm_layer;
layout(location = 0) out vec4 osm_out;
void main() {
    // Layer l holds slices 4l .. 4l + 3; slice k gets this fragment when its slice
    // coordinate s < k + 1, as in osm_write.glsl.
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(osm_map, 0).xy);
    float s = osm_slice_coord(int(frame.options.y), uv, gl_FragCoord.z);
    float first = frame.osm.w + float(osm_layer * OSM_PER_TARGET);
    osm_out = 0.6 * min(coverage, 1.0) * step(vec4(s), first + vec4(1.0, 2.0, 3.0, 4.0));
}
