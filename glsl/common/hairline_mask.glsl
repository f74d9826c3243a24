// The hairline mask of a scalp grid (shells, and the braids' scalp cap), looked up per
// fragment: bilinear between the fine grid's vertices, so the hairline stays where it is
// whichever grid the mesh is drawn over (GridLevel in src/model/curly.rs), where a coarse
// cell's own corners would move and blur it.
#ifndef AFROHAIR_HAIRLINE_MASK_GLSL
#define AFROHAIR_HAIRLINE_MASK_GLSL
#include "shared.glsl"

// The hairline mask at every vertex of the fine grid (x of each texel).
layout(binding = BIND_SHELL_MASK) uniform samplerBuffer hairline_masks;

// The mask at scalp coordinates `uv`.
float hairline_mask(vec2 uv) {
    vec2 x = clamp(uv, 0.0, 1.0) * float(SHELL_GRID);
    ivec2 c = min(ivec2(floor(x)), ivec2(SHELL_GRID - 1));
    vec2 f = x - vec2(c);
    int row = SHELL_GRID + 1, k = c.y * row + c.x;
    float a = texelFetch(hairline_masks, k).x, b = texelFetch(hairline_masks, k + 1).x;
    float d = texelFetch(hairline_masks, k + row).x, e = texelFetch(hairline_masks, k + row + 1).x;
    return mix(mix(a, b, f.x), mix(d, e, f.x), f.y);
}
#endif
