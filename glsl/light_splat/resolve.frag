#version 460
// The splatted slices (splat.comp) added to a light pass's opacity slices: each texel's
// opacity sits in the first slice its hair reaches, so slice k takes the sum of slices
// 0..k, as osm_write adds a fragment to every slice beyond it.
#include "../common/shared.glsl"
#if OSM_TARGETS_PER_PASS != 4
#error "the sums below fill four targets"
#endif

layout(binding = BIND_SPLAT_TEXELS) uniform usamplerBuffer splatted;
layout(push_constant) uniform Params { uint resolution; } params;

layout(location = 0) out vec4 osm_out0;
layout(location = 1) out vec4 osm_out1;
layout(location = 2) out vec4 osm_out2;
layout(location = 3) out vec4 osm_out3;

void main() {
    ivec2 t = ivec2(gl_FragCoord.xy);
    int r = int(params.resolution);
    int texel = t.y * r + t.x, plane = r * r;
    uvec4 s0 = texelFetch(splatted, texel);
    uvec4 s1 = texelFetch(splatted, plane + texel);
    uvec4 s2 = texelFetch(splatted, 2 * plane + texel);
    uvec4 s3 = texelFetch(splatted, 3 * plane + texel);
    // Running sums, in integers: exact, then rounded once into the maps.
    uvec4 c0 = uvec4(s0.x, s0.x + s0.y, s0.x + s0.y + s0.z, s0.x + s0.y + s0.z + s0.w);
    uvec4 c1 = c0.w + uvec4(s1.x, s1.x + s1.y, s1.x + s1.y + s1.z, s1.x + s1.y + s1.z + s1.w);
    uvec4 c2 = c1.w + uvec4(s2.x, s2.x + s2.y, s2.x + s2.y + s2.z, s2.x + s2.y + s2.z + s2.w);
    uvec4 c3 = c2.w + uvec4(s3.x, s3.x + s3.y, s3.x + s3.y + s3.z, s3.x + s3.y + s3.z + s3.w);
    osm_out0 = vec4(c0) / SPLAT_SCALE;
    osm_out1 = vec4(c1) / SPLAT_SCALE;
    osm_out2 = vec4(c2) / SPLAT_SCALE;
    osm_out3 = vec4(c3) / SPLAT_SCALE;
}
