#version 460
// Braid and twist wisps, from the vertices the extrusion pass wrote.
#include "../common/frame.glsl"
#include "../common/osm.glsl"

layout(location = 0) in vec4 in_position_along;  // xyz, w = arc length along the braid (m)
layout(location = 1) in vec4 in_normal_ring;     // xyz, w = position around the ring, 0..1
layout(location = 2) in vec4 in_tangent_wisp;    // xyz, w = wisp index + fray of a loose end

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 normal;
layout(location = 2) out vec3 tangent;
layout(location = 3) out vec2 coord;  // around, along
layout(location = 4) flat out float wisp;
layout(location = 5) out float fray;
// Hair shadows per vertex in the soft modes: rings are a millimetre or two apart.
layout(location = 6) out vec4 shadows;

void main() {
    world_pos = in_position_along.xyz;
    normal = in_normal_ring.xyz;
    tangent = in_tangent_wisp.xyz;
    coord = vec2(in_normal_ring.w, in_position_along.w);
    wisp = floor(in_tangent_wisp.w);
    fray = fract(in_tangent_wisp.w);
    shadows = SHADOWS_PER_VERTEX ? light_shadows(world_pos) : vec4(1.0);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
