#version 460
// Strands lit with the selected model: the paper's combined model by default. Sub-pixel strands cover a random
// subset of the MSAA samples in proportion to their coverage (stochastic transparency):
// unlike alpha-to-coverage, whose fixed patterns make overlapping strands hit the same
// samples, this lets many thin strands add up to an opaque head of hair in any order.
#include "../common/frame.glsl"
#include "../common/illumination.glsl"
#include "../common/hash.glsl"
#include "../common/osm.glsl"

layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 tangent;
layout(location = 2) in float coverage;
layout(location = 3) in float along;
layout(location = 4) flat in uint strand_id;
layout(location = 5) in vec3 normal;
layout(location = 7) in vec4 shadows;
layout(location = 0) out vec4 out_color;

void main() {
    // Which MSAA samples this fragment covers, first: a thin strand leaves most fragments
    // with none, and those need no shading.
    int samples = max(int(frame.options.x), 1);
    uint h = pcg(strand_id * 9781u ^ pcg(uint(gl_FragCoord.x) | (uint(gl_FragCoord.y) << 16u)));
    int keep = min(int(min(coverage, 1.0) * float(samples) + float(h >> 8u) / 16777216.0), samples);
    if (keep == 0) discard;
    HairMaterial m = HairMaterial(frame.material0.x, frame.material0.y, frame.material0.z,
                                  frame.material0.w, frame.material1.x, frame.material1.y,
                                  frame.material1.z);
    int mode = int(frame.material1.w);
    vec3 t = normalize(tangent);
    vec3 v = normalize(frame.eye.xyz - world_pos);
    vec3 color = m.ka * frame.ambient.rgb * frame.hair_color.rgb;
    int lights = int(frame.ambient.w);
    for (int i = 0; i < lights; ++i) {
        vec3 l = light_vector(i, world_pos);
        vec2 ds = mode == ILLUM_KAJIYA_KAY      ? kajiya_kay(m, t, l, v)
                : mode == ILLUM_LAMBERT_PHONG ? lambert_phong(m, normal, l, v)
                                              : hair_direct(m, t, l, v);
        // Hair shadows come per vertex (strand_common.glsl): a ribbon is about a texel wide.
        float s = shadows[min(i, 3)];
        color += ((ds.x * frame.hair_color.rgb + ds.y * frame.spec_color.rgb) * s
                  + hair_multiple(m, frame.hair_color.w, s) * frame.hair_color.rgb) * frame.light_color[i].rgb;
    }
    if (mode == ILLUM_UNLIT) color = frame.hair_color.rgb;
    uint full = (1u << uint(samples)) - 1u;
    uint bits = (1u << uint(keep)) - 1u;
    uint rot = pcg(h) % uint(samples);
    gl_SampleMask[0] = int(((bits << rot) | (bits >> (uint(samples) - rot))) & full);
    out_color = vec4(color, 1.0);
}
