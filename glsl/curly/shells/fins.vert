#version 460
// Fins (Lengyel 2001): quads standing on the scalp grid's edges, up to the hair height,
// that show the coil volume side-on where the shells would be seen edge-on.
#include "shell_common.glsl"

layout(location = 0) in vec4 in_position_mask;
layout(location = 1) in vec4 in_normal_height;
layout(location = 2) in vec4 in_tangent;  // w: 0 at the root, 1 at the top; + 2 on fins along v, + 4 on the skirt
layout(location = 3) in vec4 in_surface;  // ShellVertex::surface
layout(location = 4) in vec4 in_st;

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 normal;
layout(location = 2) out vec3 tangent_u;
layout(location = 3) out vec2 st;
layout(location = 4) out float mask;
layout(location = 5) out float height_frac;
layout(location = 6) out vec3 fin_normal;
layout(location = 7) out vec4 shadows;
layout(location = 8) out float hair;  // the hair's height here, m
layout(location = 9) out vec3 surface_normal;
layout(location = 10) flat out float skirt;
layout(location = 11) out float along;  // mm along the fin's line
layout(location = 12) flat out uint line;  // which line: the fins' clumps differ by it

void main() {
    normal = in_normal_height.xyz;
    // The hairline's skirt (see hairline_skirt in src/model/curly.rs) carries its plane's
    // normal as its tangent, as fins along v do.
    skirt = in_tangent.w > 3.5 ? 1.0 : 0.0;
    bool along_v = in_tangent.w > 1.5;
    height_frac = mod(in_tangent.w, 2.0);
    // The fin's plane holds the scalp normal and its edge: along u, or along v.
    vec3 tv = cross(normal, in_tangent.xyz);
    fin_normal = along_v ? in_tangent.xyz : tv;
    surface_normal = shell_surface_normal(in_surface, height_frac);
    world_pos = in_position_mask.xyz + normal * (in_normal_height.w * height_frac);
    hair = in_normal_height.w;
    tangent_u = in_tangent.xyz;
    st = in_st.xy;
    // Fins along u run at one v, and along v at one u; arc length along them is the tile
    // coordinate. The skirt carries its contour's arc length (mm) in u's place.
    along = skirt > 0.5 ? in_st.z : (along_v ? in_st.y : in_st.x) * draw.tile;
    line = skirt > 0.5 ? 0xffffffffu : uint(round((along_v ? in_st.z : in_st.w) * 65536.0)) * 2u + (along_v ? 1u : 0u);
    mask = in_position_mask.w * short_hair_cover(in_normal_height.w);
    // Hair shadows per vertex in the soft modes (the grid is about 2 mm; see osm.glsl).
    shadows = SHADOWS_PER_VERTEX ? light_shadows(world_pos) : vec4(1.0);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
