#version 460
// Curly-hair shell textures (paper §3.1): random coily strands grown in a tileable volume,
// sliced into slabs, one per shell. Each texel of each shell gets the opacity of the strands
// that cross its slab there, and their direction (tangent map).
//
// Coils follow Curly-Cue's observations: phases are blended (never positions), strands lock
// phase into clumps, the region near the scalp is looser ("spongy"), some strands skip half
// a period (frizz), and some reverse their curl (switchbacks).
//
// One invocation per strand and slab splats the coil's SHELLGEN_STEPS segments across the
// slab into the texels they cover; each texel keeps the most opaque crossing. A strand
// covers a few hundred texels of a slab's 16,384, so this does far less work than every
// texel testing every strand. The word is the tangent map's RGBA8 texel with the opacity in
// the top byte, so atomicMax keeps the most opaque whatever the order: the maps do not
// depend on how the GPU schedules the invocations. shell_store.comp writes the maps.
#include "../../common/shared.glsl"
#include "../../common/coils.glsl"

layout(local_size_x = SHELLGEN_STRANDS_LOCAL) in;
layout(binding = BIND_SHELLGEN_TEXELS, std430) buffer Texels { uint texels[]; };

layout(push_constant) uniform Params { CoilParams p; };

// Splats segment ab (tile mm) of shell `shell`, a strand `half_width` mm in radius with
// `aa` mm of antialiasing, into the texels within reach (the tile wraps).
void splat(vec3 a, vec3 b, uint shell, float half_width, float aa) {
    const int n = SHELL_TEXELS;
    float texel = p.tile / float(n);
    float reach = half_width + aa;
    ivec2 lo = ivec2(floor((min(a.xy, b.xy) - reach) / texel - 0.5));
    ivec2 hi = ivec2(ceil((max(a.xy, b.xy) + reach) / texel - 0.5));
    vec3 t = normalize(b - a) * 0.5 + 0.5;
    uint rgb = packUnorm4x8(vec4(t, 0.0));
    vec2 ab = b.xy - a.xy;
    float ab2 = max(dot(ab, ab), 1e-12);
    for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) {
            vec2 ap = (vec2(x, y) + 0.5) * texel - a.xy;
            float d = length(ap - ab * clamp(dot(ap, ab) / ab2, 0.0, 1.0));
            float o = 1.0 - smoothstep(half_width - aa, half_width + aa, d);
            uint alpha = uint(round(o * 255.0));
            if (alpha == 0u) continue;
            ivec2 at = ((ivec2(x, y) % n) + n) % n;
            atomicMax(texels[(shell * uint(n) + uint(at.y)) * uint(n) + uint(at.x)],
                      (alpha << 24) | rgb);
        }
    }
}

void main() {
    uint strand = gl_GlobalInvocationID.x, shell = gl_GlobalInvocationID.y;
    if (strand >= p.strands || shell >= p.shells) return;
    Strand s = coil_strand(p, strand);
    float slab = p.height / float(p.shells);
    float z0 = float(shell) * slab;
    if (z0 >= s.end) return;
    float step = slab / float(SHELLGEN_STEPS);
    float half_width = 0.5 * p.thickness;
    float aa = 0.5 * p.tile / float(SHELL_TEXELS);
    vec3 a = coil(p, s, z0);
    for (uint k = 1u; k <= SHELLGEN_STEPS; ++k) {
        float z = z0 + step * float(k);
        // The strand's last segment reaches a step past its end.
        if (z > s.end + step) break;
        vec3 b = coil(p, s, z);
        splat(a, b, shell, half_width, aa);
        a = b;
    }
}
