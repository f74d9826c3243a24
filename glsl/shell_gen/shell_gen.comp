#version 460
// Curly-hair shell textures (paper §3.1): random coily strands grown in a tileable volume,
// sliced into slabs, one per shell. Each texel of each shell gets the opacity of the strands
// that cross its slab there, and their direction (tangent map). One dispatch makes all.
//
// Coils follow Curly-Cue's observations: phases are blended (never positions), strands lock
// phase into clumps, the region near the scalp is looser ("spongy"), some strands skip half
// a period (frizz), and some reverse their curl (switchbacks).
#include "../common/shared.glsl"
#include "../common/hash.glsl"
#include "../common/coils.glsl"

layout(local_size_x = SHELLGEN_LOCAL, local_size_y = SHELLGEN_LOCAL) in;
layout(binding = BIND_SHELLGEN_OPACITY, rgba8) writeonly uniform image2DArray opacity_map;
layout(binding = BIND_SHELLGEN_TANGENT, rgba8) writeonly uniform image2DArray tangent_map;

layout(push_constant) uniform Params { CoilParams p; };

vec2 wrap(vec2 d) { return d - p.tile * round(d / p.tile); }

// The strands one workgroup tests, a batch at a time: every texel of a group lies in the same
// slab, so each strand's coil across it (SHELLGEN_STEPS segments) and axis there are worked
// out once per group, not once per texel.
const uint GROUP = SHELLGEN_LOCAL * SHELLGEN_LOCAL;
const uint POINTS = SHELLGEN_STEPS + 1;
shared vec3 batch_points[GROUP * POINTS];  // each strand's coil across the slab
shared float batch_end[GROUP];
shared vec2 batch_axis[GROUP];   // the coil's axis at the slab's bottom
shared vec2 batch_rise[GROUP];   // and how it moves up to the slab's top
shared float batch_reach[GROUP];

void main() {
    uvec3 id = gl_GlobalInvocationID;
    // No early return: every invocation takes part in the batches' barriers.
    bool in_range = id.x < SHELL_TEXELS && id.y < SHELL_TEXELS && id.z < p.shells;
    vec2 texel = (vec2(id.xy) + 0.5) / float(SHELL_TEXELS) * p.tile;
    float slab = p.height / float(p.shells);
    float z0 = float(id.z) * slab;
    float half_width = 0.5 * p.thickness;
    float aa = 0.5 * p.tile / float(SHELL_TEXELS);
    float best = 0.0;
    vec3 best_t = vec3(0.0, 0.0, 1.0);
    for (uint first = 0u; first < p.strands; first += GROUP) {
        uint mine = first + gl_LocalInvocationIndex;
        if (mine < p.strands) {
            Strand s = coil_strand(p, mine);
            batch_end[gl_LocalInvocationIndex] = s.end;
            for (uint k = 0u; k < POINTS; ++k) {
                float z = z0 + slab * float(k) / float(SHELLGEN_STEPS);
                batch_points[gl_LocalInvocationIndex * POINTS + k] = coil(p, s, z);
            }
            vec2 bottom = coil_axis(p, s, z0);
            batch_axis[gl_LocalInvocationIndex] = bottom;
            batch_rise[gl_LocalInvocationIndex] = coil_axis(p, s, z0 + slab) - bottom;
            // How far the coil can reach from the axis's chord across the slab: its radius,
            // the strand's half width, a texel, and how far the slowly wandering axis can
            // bow away from its chord (an eighth of the slab squared times its curvature).
            float bend = 1.5 * s.wander / pow(WANDER_PITCHES * p.pitch, 2.0);
            batch_reach[gl_LocalInvocationIndex] =
                z0 >= s.end ? -1.0 : s.radius + half_width + aa + 0.125 * slab * slab * bend + 1e-3;
        }
        barrier();
        uint count = min(GROUP, p.strands - first);
        for (uint i = 0u; in_range && i < count; ++i) {
            // Skip strands that have ended, or whose coil cannot reach this texel: by its
            // distance to the axis's chord across the slab (the chord is far shorter than
            // the tile, so wrapping its start is enough).
            vec2 d = wrap(texel - batch_axis[i]);
            vec2 rise = batch_rise[i];
            float along = clamp(dot(d, rise) / max(dot(rise, rise), 1e-12), 0.0, 1.0);
            if (length(d - rise * along) > batch_reach[i]) continue;
            vec3 a = batch_points[i * POINTS];
            for (uint k = 1u; k < POINTS; ++k) {
                float z = z0 + slab * float(k) / float(SHELLGEN_STEPS);
                if (z > batch_end[i] + slab / float(SHELLGEN_STEPS)) break;
                vec3 b = batch_points[i * POINTS + k];
                // Distance from the texel to segment ab, projected on the slab (toroidally).
                vec2 ab = b.xy - a.xy;
                vec2 ap = wrap(texel - a.xy);
                float t = clamp(dot(ap, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
                float d = length(ap - ab * t);
                float o = 1.0 - smoothstep(half_width - aa, half_width + aa, d);
                if (o > best) {
                    best = o;
                    best_t = normalize(b - a);
                }
                a = b;
            }
        }
        barrier();
    }
    if (!in_range) return;
    imageStore(opacity_map, ivec3(id), vec4(best));
    imageStore(tangent_map, ivec3(id), vec4(best_t * 0.5 + 0.5, best));
}
