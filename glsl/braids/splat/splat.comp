#version 460
// Braid ribbons splatted into the light's opacity slices (shadow mode `osm`): the same
// ribbons facing the light that braids_light.vert hands the rasterizer, covered texel by
// texel here. llvmpipe sets up each of box braids' 270,000 ribbon triangles on one thread
// (about 300 ns each: 85 ms of light maps, whatever the fragment shader); this walks a run
// of segments per invocation on every core, each ring's edges computed once.
//
// A texel whose centre a ribbon's triangle covers (as the rasterizer samples it) gets the
// wisp's opacity at the triangle's depth there. osm_write adds that opacity to every slice
// whose far boundary lies beyond it; here it goes into that first slice alone, in fixed
// point (SPLAT_SCALE) by atomic adds, and resolve.frag sums the slices in front to give
// the same maps. Integer sums in any order are the same: the maps are deterministic.
#include "../../common/frame.glsl"
#include "../ribbon.glsl"

layout(local_size_x = SPLAT_LOCAL_SIZE) in;

// The four-sided wisps' vertices: three texels each (position + arc length, normal + ring
// position, tangent + wisp index and fray).
layout(binding = BIND_SPLAT_VERTICES) uniform samplerBuffer vertices;
// The ribbons' index buffer: six indices a segment, the first its ring a's first ribbon
// vertex, the third ring b's.
layout(std430, binding = BIND_SPLAT_SEGMENTS) readonly buffer Segments { uint segments[]; };
// Runs of consecutive segments along one wisp: first segment, count (at most SPLAT_RUN).
layout(std430, binding = BIND_SPLAT_RUNS) readonly buffer Runs { uvec2 runs[]; };
// Per target of the pass, per texel row by row, four slices: fixed-point opacity.
layout(std430, binding = BIND_SPLAT_OPACITY) buffer Opacity { uint opacity[]; };

layout(push_constant) uniform Params {
    uint run_count;
    uint resolution;  // map texels a side
} params;

// Ribbon vertex v's map position (texels, texel centres at half-integers), light depth and
// fray: as braids_light.vert, for the viewport over the whole map.
vec4 ribbon_vertex(uint v, mat4 vp, vec3 axis) {
    int t = 6 * int(v);
    vec4 corner = texelFetch(vertices, t);
    vec4 normal = texelFetch(vertices, t + 1);
    vec4 tangent = texelFetch(vertices, t + 2);
    vec3 next = texelFetch(vertices, t + 3).xyz;
    float side = (v & 1u) == 0u ? -1.0 : 1.0;
    vec4 clip = vp * vec4(ribbon_edge(corner.xyz, normal.xyz, tangent.xyz, next, side, axis), 1.0);
    return vec4((clip.xy * 0.5 + 0.5) * float(params.resolution), clip.z, fract(tangent.w));
}

// Twice the signed area of (a, b, q).
float edge(vec2 a, vec2 b, vec2 q) { return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x); }

// Adds triangle (a, b, c) to the texels whose centres it covers.
void splat_triangle(vec4 a, vec4 b, vec4 c, float slices, float first) {
    float area = edge(a.xy, b.xy, c.xy);
    if (abs(area) < 1e-12) return;
    float inv = 1.0 / area;
    vec2 lo = min(min(a.xy, b.xy), c.xy), hi = max(max(a.xy, b.xy), c.xy);
    int last = int(params.resolution) - 1;
    ivec2 from = max(ivec2(ceil(lo - 0.5)), ivec2(0));
    ivec2 to = min(ivec2(floor(hi - 0.5)), ivec2(last));
    uint plane = params.resolution * params.resolution;
    for (int y = from.y; y <= to.y; ++y) {
        for (int x = from.x; x <= to.x; ++x) {
            vec2 q = vec2(x, y) + 0.5;
            float wa = edge(b.xy, c.xy, q) * inv, wb = edge(c.xy, a.xy, q) * inv;
            float wc = 1.0 - wa - wb;
            if (min(wa, min(wb, wc)) <= 0.0) continue;
            float z = wa * a.z + wb * b.z + wc * c.z;
            // The rasterizer clips what lies beyond the light's near and far planes.
            if (z < 0.0 || z > 1.0) continue;
            // osm_write's slice k takes what lies at slice coordinate s ≤ first + k + 1.
            float s = z * slices - first;
            int k = s <= 1.0 ? 0 : int(ceil(s - 1.0));
            if (k >= 4 * OSM_TARGETS_PER_PASS) continue;
            uint texel = uint(y) * params.resolution + uint(x);
            uint i = (uint(k / 4) * plane + texel) * 4u + uint(k % 4);
            float fray = wa * a.w + wb * b.w + wc * c.w;
            atomicAdd(opacity[i], uint(wisp_light_opacity(fray) * SPLAT_SCALE + 0.5));
        }
    }
}

void main() {
    uint r = gl_GlobalInvocationID.x;
    if (r >= params.run_count) return;
    mat4 vp = frame.view_proj;
    vec3 axis = light_depth_axis(vp);
    float slices = frame.osm.x, first = frame.osm.w;
    uvec2 run = runs[r];
    uint a = segments[6u * run.x];
    vec4 a0 = ribbon_vertex(a, vp, axis), a1 = ribbon_vertex(a + 1u, vp, axis);
    for (uint s = run.x; s < run.x + run.y; ++s) {
        uint b = segments[6u * s + 2u];
        vec4 b0 = ribbon_vertex(b, vp, axis), b1 = ribbon_vertex(b + 1u, vp, axis);
        // The index buffer's two triangles: (a, a + 1, b) and (a + 1, b + 1, b).
        splat_triangle(a0, a1, b0, slices, first);
        splat_triangle(a1, b1, b0, slices, first);
        a0 = b0;
        a1 = b1;
    }
}
