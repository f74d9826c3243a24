#version 460
// Concentric shells (Lengyel): the scalp grid, offset along the normal once per instance.
#include "shell_common.glsl"

layout(location = 0) in vec4 in_position_mask;
layout(location = 1) in vec4 in_normal_height;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec4 in_surface;  // ShellVertex::surface
layout(location = 4) in vec4 in_st;

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 normal;
layout(location = 2) out vec3 tangent_u;
layout(location = 3) out vec2 st;
layout(location = 4) out float mask;
layout(location = 5) flat out float layer;
layout(location = 6) out float cover;
layout(location = 8) out vec2 scalp_uv;
layout(location = 7) out vec4 shadows;
layout(location = 9) out vec3 surface_normal;

void main() {
    // Instance i of the `drawn` stands for the shells up to the i+1-th of every
    // shells/drawn, and takes the outermost of them (the last is always the top).
    // Seen from inside (draw.inside), the outermost comes first: back to front.
    int i = draw.inside != 0u ? int(draw.drawn) - 1 - gl_InstanceIndex : gl_InstanceIndex;
    int top = int(round(float(i + 1) * shells_per_drawn())) - 1;
    layer = float(clamp(top, 0, int(draw.shells) - 1));
    float frac = (layer + 1.0) / float(draw.shells);
    normal = in_normal_height.xyz;
    surface_normal = shell_surface_normal(in_surface, frac);
    world_pos = in_position_mask.xyz + normal * (in_normal_height.w * frac);
    tangent_u = in_tangent.xyz;
    st = in_st.xy;
    cover = short_hair_cover(in_normal_height.w);
    mask = in_position_mask.w * cover;
    scalp_uv = in_st.zw;
    // Hair shadows per vertex in the soft modes (the grid is about 2 mm; see osm.glsl).
    shadows = SHADOWS_PER_VERTEX ? light_shadows(world_pos) : vec4(1.0);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
