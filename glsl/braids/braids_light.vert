#version 460
// Braid and twist wisps into the light's maps as ribbons facing the light, where the maps
// would draw them with four sides (a few map cells across, braid_pass.rs): two vertices a
// ring and one quad a segment. The four-sided wisp costs the rasterizer eight triangles a
// segment, half of them culled; a ribbon as wide as it is on average over its turns casts
// the same shadow with two. (The opacity slices of shadow mode `osm` get the same ribbons
// from glsl/braids/splat/splat.comp; this draws them into the depth map and the slices of
// the other modes.)
//
// Vertex 2r + s of the ribbon is fetched from the four-sided wisps' vertex buffer at half
// a ring's stride: corner 2s of ring r, and with it the next corner's position.
#include "../common/frame.glsl"
#include "ribbon.glsl"

layout(location = 0) in vec4 in_position_along;  // corner 2s: xyz, w = arc length
layout(location = 1) in vec4 in_normal_ring;     // its direction from the centre
layout(location = 2) in vec4 in_tangent_wisp;    // xyz, w = wisp index + fray
layout(location = 3) in vec4 in_next_corner;     // corner 2s + 1: xyz

layout(location = 5) out float fray;

void main() {
    float side = (gl_VertexIndex & 1) == 0 ? -1.0 : 1.0;
    mat4 vp = frame.view_proj;
    vec3 p = ribbon_edge(in_position_along.xyz, in_normal_ring.xyz, in_tangent_wisp.xyz,
                         in_next_corner.xyz, side, light_depth_axis(vp));
    fray = fract(in_tangent_wisp.w);
    gl_Position = vp * vec4(p, 1.0);
}
