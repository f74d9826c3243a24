#version 460
// The scalp cap (Fig. 5c): the scalp grid raised a little above the skin.
#include "../../common/frame.glsl"

layout(location = 0) in vec4 in_position_mask;
layout(location = 1) in vec4 in_normal_height;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec4 in_surface;  // ShellVertex::surface (unused)
layout(location = 4) in vec4 in_st_uv;    // tile coords (unused), scalp (u, v)

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 normal;
layout(location = 2) out vec3 tangent_u;
layout(location = 3) out vec2 uv;

void main() {
    normal = in_normal_height.xyz;
    world_pos = in_position_mask.xyz + normal * 0.0008;
    tangent_u = in_tangent.xyz;
    uv = in_st_uv.zw;
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
