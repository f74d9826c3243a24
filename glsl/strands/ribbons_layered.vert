#version 460
// Ribbons into layered opacity maps: instance i draws strand i / layers into array layer
// i % layers (gl_Layer from the vertex stage), which holds four slices. The alternative
// to four render targets per pass that `afrohair bench --osm-accumulate layered`
// measures (first at d6f611b, 2026-12-13).
#extension GL_ARB_shader_viewport_layer_array : require
#include "strand_common.glsl"

layout(location = 6) flat out int osm_layer;

void main() {
    int layers = int(frame.osm.z);
    ribbon_vertex(gl_InstanceIndex / layers);
    gl_Layer = gl_InstanceIndex % layers;
    osm_layer = gl_InstanceIndex % layers;
}
