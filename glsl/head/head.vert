#version 460
// The head, neck and shoulders mesh.
#include "../common/frame.glsl"
#include "../common/osm.glsl"

layout(location = 0) in vec4 in_position_mask;  // xyz, w = hairline mask
layout(location = 1) in vec4 in_normal;  // xyz, w = surface (0 skin, −1 lips, 2 + cos θ on an eye)

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 world_normal;
layout(location = 2) out float hair_mask;
// Hair shadows per vertex in the soft modes (the mesh is a 3.2 mm grid; see osm.glsl).
layout(location = 3) out vec4 shadows;
layout(location = 4) out float surface;

void main() {
    world_pos = in_position_mask.xyz;
    world_normal = in_normal.xyz;
    hair_mask = in_position_mask.w;
    surface = in_normal.w;
    shadows = SHADOWS_PER_VERTEX ? light_shadows(world_pos) : vec4(1.0);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
