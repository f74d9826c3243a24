#version 460
// Strands lit with the selected model: the paper's combined model by default, per vertex
// but for the highlights (strand_common.glsl). Sub-pixel strands cover a random
// subset of the MSAA samples in proportion to their coverage (stochastic transparency):
// unlike alpha-to-coverage, whose fixed patterns make overlapping strands hit the same
// samples, this lets many thin strands add up to an opaque head of hair in any order.
#include "../common/frame.glsl"
#include "../common/hash.glsl"
#include "../common/osm.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 tangent;
layout(location = 2) in float coverage;
layout(location = 3) in float along;
layout(location = 4) flat in uint strand_id;
layout(location = 5) in vec3 normal;
layout(location = 7) in vec4 weights;
layout(location = 8) in vec3 lit;
layout(location = 9) in vec4 half_cos;
layout(location = 0) out vec4 out_color;

void main() {
    // Which MSAA samples this fragment covers, first: a thin strand leaves most fragments
    // with none, and those need no shading.
    int samples = max(int(frame.options.x), 1);
    uint h = pcg(strand_id * 9781u ^ pcg(uint(gl_FragCoord.x) | (uint(gl_FragCoord.y) << 16u)));
    int keep = min(int(min(coverage, 1.0) * float(samples) + float(h >> 8u) / 16777216.0), samples);
    if (keep == 0) discard;
    HairMaterial m = frame_material();
    vec3 color;
    if (ILLUMINATION == ILLUM_HAIR) {
        // All but the highlights' lobes came per vertex (strand_common.glsl).
        color = lit;
        for (int i = 0; i < min(LIGHTS, MAX_LIGHTS); ++i)
            color += hair_highlight(m, max(1.0 - half_cos[i] * half_cos[i], 0.0)) * weights[i]
                     * frame.spec_color.rgb * frame_light_color(i).rgb;
    } else if (ILLUMINATION == ILLUM_UNLIT) {
        color = frame.hair_color.rgb;
    } else {
        vec3 t = normalize(tangent);
        vec3 v = normalize(frame.eye.xyz - world_pos);
        color = m.ka * frame.ambient.rgb * frame.hair_color.rgb;
        for (int i = 0; i < min(LIGHTS, MAX_LIGHTS); ++i) {
            vec3 l = light_vector(i, world_pos);
            vec2 ds = ILLUMINATION == ILLUM_KAJIYA_KAY ? kajiya_kay(m, t, l, v) : lambert_phong(m, normal, l, v);
            color += ((ds.x * frame.hair_color.rgb + ds.y * frame.spec_color.rgb) * weights[i]
                      + hair_multiple(m, frame.hair_color.w, weights[i]) * frame.hair_color.rgb)
                     * frame_light_color(i).rgb;
        }
    }
    uint full = (1u << uint(samples)) - 1u;
    uint bits = (1u << uint(keep)) - 1u;
    uint rot = pcg(h) % uint(samples);
    gl_SampleMask[0] = int(((bits << rot) | (bits >> (uint(samples) - rot))) & full);
    out_color = vec4(color, 1.0);
}
