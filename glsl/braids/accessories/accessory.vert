#version 460
// Beads, cuffs and bands: small meshes round the braids (src/model/accessories.rs).
#include "../../common/frame.glsl"

layout(location = 0) in vec4 in_position_material;  // xyz, w = ACCESSORY_* material
layout(location = 1) in vec4 in_normal_reach;        // xyz, w = how far it reaches from its centre
layout(location = 2) in vec4 in_color;               // linear RGB
layout(location = 3) in vec4 in_centre;              // xyz: the accessory's centre

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 normal;
layout(location = 2) out vec3 color;
layout(location = 3) flat out uint material;
layout(location = 4) flat out vec4 centre_reach;

void main() {
    world_pos = in_position_material.xyz;
    normal = in_normal_reach.xyz;
    color = in_color.rgb;
    material = uint(in_position_material.w + 0.5);
    centre_reach = vec4(in_centre.xyz, in_normal_reach.w);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
