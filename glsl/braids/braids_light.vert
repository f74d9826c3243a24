#version 460
// Braid and twist wisps into the light's maps as ribbons facing the light, where the maps
// would draw them with four sides (a few map cells across, braid_pass.rs): two vertices a
// ring and one quad a segment. The four-sided wisp costs the rasterizer eight triangles a
// segment, half of them culled; a ribbon as wide as it is on average over its turns casts
// the same shadow with two.
//
// Vertex 2r + s of the ribbon is fetched from the four-sided wisps' vertex buffer at half
// a ring's stride: corner 2s of ring r, and with it the next corner's position, which is
// all a square ring needs to find its centre and size.
#include "../common/frame.glsl"

layout(location = 0) in vec4 in_position_along;  // corner 2s: xyz, w = arc length
layout(location = 1) in vec4 in_normal_ring;     // its direction from the centre
layout(location = 2) in vec4 in_tangent_wisp;    // xyz, w = wisp index + fray
layout(location = 3) in vec4 in_next_corner;     // corner 2s + 1: xyz

layout(location = 5) out float fray;

// A square's mean width over its turns is its perimeter over π: 4√2 R/π for a
// circumradius R, or this fraction of 2R.
const float SQUARE_MEAN_WIDTH = 0.9003163;

void main() {
    // Neighbouring corners of a square of circumradius R lie √2 R apart.
    float radius = distance(in_position_along.xyz, in_next_corner.xyz) * 0.70710678;
    vec3 centre = in_position_along.xyz - in_normal_ring.xyz * radius;
    float side = (gl_VertexIndex & 1) == 0 ? -1.0 : 1.0;
    // The light's maps are orthographic: depth grows along their view_proj's third row.
    mat4 vp = frame.view_proj;
    vec3 along_light = vec3(vp[0][2], vp[1][2], vp[2][2]);
    vec3 across = cross(in_tangent_wisp.xyz, along_light);
    // A wisp seen end-on has no width across: any direction will do.
    across = dot(across, across) > 1e-12 ? normalize(across) : in_normal_ring.xyz;
    fray = fract(in_tangent_wisp.w);
    gl_Position = vp * vec4(centre + side * SQUARE_MEAN_WIDTH * radius * across, 1.0);
}
