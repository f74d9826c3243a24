#version 460
// Shell generation's splatted texels (shell_gen.comp) into the opacity and tangent maps.
#include "../../common/shared.glsl"
#include "../../common/coils.glsl"

layout(local_size_x = SHELLGEN_LOCAL, local_size_y = SHELLGEN_LOCAL) in;
layout(binding = BIND_SHELLGEN_OPACITY, rgba8) writeonly uniform image2DArray opacity_map;
layout(binding = BIND_SHELLGEN_TANGENT, rgba8) writeonly uniform image2DArray tangent_map;
layout(binding = BIND_SHELLGEN_TEXELS, std430) readonly buffer Texels { uint texels[]; };

layout(push_constant) uniform Params { CoilParams p; };

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= SHELL_TEXELS || id.y >= SHELL_TEXELS || id.z >= p.shells) return;
    vec4 t = unpackUnorm4x8(texels[(id.z * SHELL_TEXELS + id.y) * SHELL_TEXELS + id.x]);
    imageStore(tangent_map, ivec3(id), t);
    imageStore(opacity_map, ivec3(id), vec4(t.a));
}
