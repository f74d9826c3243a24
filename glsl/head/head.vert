#version 460
// The head, neck and shoulders mesh.
#include "../common/frame.glsl"

layout(location = 0) in vec4 in_position_mask;  // xyz, w = hairline mask
layout(location = 1) in vec4 in_normal;

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 world_normal;
layout(location = 2) out float hair_mask;

void main() {
    world_pos = in_position_mask.xyz;
    world_normal = in_normal.xyz;
    hair_mask = in_position_mask.w;
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
