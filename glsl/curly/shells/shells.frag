#version 460
// A shell: this layer's slice of the coil volume, shaded with the tangent map.
#include "shell_common.glsl"
#include "../../common/hairline_mask.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 tangent_u;
layout(location = 3) in vec2 st;
layout(location = 5) flat in float layer;
layout(location = 6) in float cover;
layout(location = 8) in vec2 scalp_uv;
layout(location = 7) in vec4 shadows;
layout(location = 9) in vec3 surface_normal;
layout(location = 0) out vec4 out_color;
void main() {
    vec3 n = normalize(normal);
    vec2 dx = dFdx(st), dy = dFdy(st);
    limit_anisotropy(dx, dy, 2.0);
    float facing = dot(normalize(surface_normal), normalize(frame.eye.xyz - world_pos));
    // Within one draw, blending follows the mesh, not depth: the far side of a tall shell,
    // seen from inside past the skull, would be laid over the near side. So the shells seen
    // from inside are drawn apart, first (draw.inside; INSIDE_SHELLS in
    // src/model/curly.rs), and each draw keeps to its own side. (Patches turned away at
    // every vertex are not drawn at all: ShellPatches.) Leave before the lookups: their
    // gradients were taken above.
    if (draw.inside != 0u) facing = -facing;
    if (facing < 0.0 || cover <= 0.0) discard;
    float mask = hairline_mask(scalp_uv) * cover;
    if (mask <= 0.0) discard;
    vec4 volume = coil_volume_grad(st, layer, dx, dy);
    float o = volume.w * clamp(mask, 0.0, 1.0);
    // Seen obliquely, a shell's slab is crossed over a longer path: more opaque; and a
    // drawn shell stands for shells_per_drawn() of them.
    float path = min(1.0 / max(facing, 1e-3), 4.0) * shells_per_drawn();
    o = 1.0 - pow(1.0 - min(o, 0.999), path);
    if (draw.fins != 0u) {
        // Seen edge-on, stacked shells show as slices: hand the silhouette to the fins.
        o *= smoothstep(0.0, 2.0 * FIN_FACING, facing);
    }
    if (o < 1.0 / 255.0) discard;
    vec3 t = world_tangent(volume.xyz, normalize(tangent_u), n);
    out_color = shade_hair(world_pos, t, o, (layer + 1.0) / float(draw.shells), SHADOWS_PER_VERTEX ? shadows : light_shadows(world_pos));
}
