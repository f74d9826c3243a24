#version 460
// Fins (Lengyel 2001): quads standing on the scalp grid's edges, up to the hair height,
// that show the coil volume side-on where the shells would be seen edge-on.
#include "shell_common.glsl"

layout(location = 0) in vec4 in_position_mask;
layout(location = 1) in vec4 in_normal_height;
layout(location = 2) in vec4 in_tangent;  // w: 0 at the root, 1 at the top
layout(location = 3) in vec4 in_st;

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 normal;
layout(location = 2) out vec3 tangent_u;
layout(location = 3) out vec2 st;
layout(location = 4) out float mask;
layout(location = 5) out float height_frac;

void main() {
    normal = in_normal_height.xyz;
    height_frac = in_tangent.w;
    world_pos = in_position_mask.xyz + normal * (in_normal_height.w * height_frac);
    tangent_u = in_tangent.xyz;
    st = in_st.xy;
    mask = in_position_mask.w;
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
