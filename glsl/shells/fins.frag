#version 460
// A fin samples the shell maps as a volume: its height picks the layer. It shows only
// near the silhouette, where the shells fade out.
#include "shell_common.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 tangent_u;
layout(location = 3) in vec2 st;
layout(location = 4) in float mask;
layout(location = 5) in float height_frac;
layout(location = 6) in vec3 fin_normal;
layout(location = 7) in vec4 shadows;
layout(location = 8) in float depth;
layout(location = 9) in vec3 surface_normal;
layout(location = 10) flat in float skirt;
layout(location = 0) out vec4 out_color;

void main() {
    vec2 dx = dFdx(st), dy = dFdy(st);
    vec3 n = normalize(normal);
    vec3 v = normalize(frame.eye.xyz - world_pos);
    float facing = abs(dot(normalize(surface_normal), v));
    // Only near the silhouette, and only fins seen broadside: one seen edge-on would
    // draw as a hard line across the rim.
    float broadside = smoothstep(0.25, 0.6, abs(dot(normalize(fin_normal), v)));
    float show = (1.0 - smoothstep(0.0, FIN_FACING, facing)) * broadside * clamp(mask, 0.0, 1.0);
    // Only the outer part of a tall style's fin: deeper, the shells hide the volume.
    show *= 1.0 - smoothstep(0.5 * FIN_DEPTH_M, FIN_DEPTH_M, depth);
    // The skirt is the volume's side at the hairline: whole, whenever seen broadside.
    // Its plane turns along the hairline, so it fades in over a wider range than a fin.
    if (skirt > 0.5) {
        show = smoothstep(0.05, 0.4, abs(dot(normalize(fin_normal), v))) * clamp(mask, 0.0, 1.0);
    }
    // Most fin fragments are away from the silhouette: leave before the five lookups.
    if (show < 1.0 / 255.0) discard;
    float at = clamp(height_frac * float(draw.shells) - 0.5, 0.0, float(draw.shells) - 1.0);
    float layer = floor(at + 0.5);
    // A fin stands for the slab of volume between grid lines: gather a few columns of it.
    // The skirt is seen broadside over its whole height: there the layers blend, so the
    // coils run on from slab to slab instead of showing as bands.
    float base = skirt > 0.5 ? floor(at) : layer;
    float w = skirt > 0.5 ? fract(at) : 0.0;
    float next = min(base + 1.0, float(draw.shells) - 1.0);
    float clear = 1.0;
    vec4 volume = coil_volume_grad(st, layer, dx, dy);
    for (int k = 0; k < 4; ++k) {
        vec2 off = vec2(float(k) - 1.5, 1.5 - float(k)) * 0.08;
        float c = coil_opacity_grad(st + off, base, dx, dy);
        if (w > 0.0) c = mix(c, coil_opacity_grad(st + off, next, dx, dy), w);
        clear *= 1.0 - c;
    }
    float o = (1.0 - clear) * show;
    if (o < 1.0 / 255.0) discard;
    vec3 t = world_tangent(volume.xyz, normalize(tangent_u), n);
    out_color = shade_hair(world_pos, t, o, height_frac, SHADOWS_PER_VERTEX ? shadows : light_shadows(world_pos));
}
