// The braid extrusion's body: each invocation follows one wisp and writes a ring of
// BRAID_RING vertices at every sample, and, where the including stage defines
// SMALL_RINGS (extrude.comp; not extrude_tubes.comp), rings of BRAID_RING_SMALL and
// BRAID_RING_TINY vertices into the second and third vertex buffers too: one walk along
// the spine for all three meshes, writing those of them that SETS names.
#include "../../common/shared.glsl"

layout(local_size_x = BRAID_LOCAL_SIZE) in;

struct Record { uint first_point; uint point_count; uint first_sample; uint sample_count; vec4 hint; };
struct Vertex { vec4 position_along; vec4 normal_ring; vec4 tangent_wisp; };

layout(std430, binding = BIND_BRAID_SPINES) readonly buffer Spines { vec4 spine[]; };
layout(std430, binding = BIND_BRAID_RECORDS) readonly buffer Records { Record records[]; };
layout(std430, binding = BIND_BRAID_VERTICES) writeonly buffer Vertices { Vertex vertices[]; };
layout(std430, binding = BIND_BRAID_INDICES) writeonly buffer Indices { uint indices[]; };
#ifdef SMALL_RINGS
layout(std430, binding = BIND_BRAID_VERTICES_SMALL) writeonly buffer SmallVertices { Vertex small_vertices[]; };
layout(std430, binding = BIND_BRAID_VERTICES_TINY) writeonly buffer TinyVertices { Vertex tiny_vertices[]; };
#endif

layout(push_constant) uniform Params {
    float r;             // control-curve radius, m
    float k;             // tightness: z = k θ, m per radian
    float f;             // flattening of eq. (3)
    float wisp_radius;   // m
    float taper_start;   // fraction of the length where a tapered end begins
    uint end_style;
    uint wisps;
    uint curve;          // CURVE_TWIST or CURVE_BRAID
    uint braid_count;
    float loose_spread;  // how far a loose end fans out
    uint pad0, pad1;
} p;

// The meshes this pipeline writes (BRAID_SET_* bits; extrude_tubes.comp: its one).
layout(constant_id = SPEC_BRAID_SETS) const uint SETS = BRAID_SET_FULL;

const float TAU = 6.2831853;

// How far out a ring of n vertices lies, in wisp radii: a regular polygon of N sides seen
// from any side is on average N·sin(π/N)/π of its circumscribed circle's width, so the
// six-sided rings lie (8·sin(π/8))/(6·sin(π/6)) ≈ 1.021 out and the four-sided ones
// (8·sin(π/8))/(4·sin(π/4)) ≈ 1.082, as wide on average over their turns as the
// eight-sided rings at the radius (drawn close up, and exported).
float ring_widen(uint n) {
    float mean_width = float(n) * sin(0.5 * TAU / float(n));
    return float(BRAID_RING) * sin(0.5 * TAU / float(BRAID_RING)) / mean_width;
}

// Writes sample s's ring of N vertices into VERTS, the wisp's first ring being ring
// `wisp_sample` of all.
#define RING_WRITER(NAME, VERTS, N)                                                        \
void NAME(uint wisp_sample, uint s, vec3 centre, vec3 u, vec3 v, float radius, float z,   \
          vec3 wt, float wisp) {                                                          \
    uint first = (wisp_sample + s) * N;                                                   \
    radius *= ring_widen(N);                                                              \
    for (uint j = 0u; j < N; ++j) {                                                       \
        float a = TAU * float(j) / float(N);                                              \
        vec3 rn = cos(a) * u + sin(a) * v;                                                \
        VERTS[first + j] =                                                                \
            Vertex(vec4(centre + rn * radius, z), vec4(rn, float(j) / float(N)), vec4(wt, wisp)); \
    }                                                                                     \
}

RING_WRITER(write_ring, vertices, uint(BRAID_RING))
#ifdef SMALL_RINGS
RING_WRITER(write_small_ring, small_vertices, uint(BRAID_RING_SMALL))
RING_WRITER(write_tiny_ring, tiny_vertices, uint(BRAID_RING_TINY))
#endif

// The quads from sample s's ring of BRAID_RING vertices to the next, counter-clockwise seen
// from outside (the camera pass culls the far side of each wisp); the last ring closes
// nothing. (The smaller rings' quads never change: braid_extrude.rs builds them once.)
void write_quads(uint wisp_sample, uint s, uint samples) {
    const uint N = uint(BRAID_RING);
    uint first = (wisp_sample + s) * N;
    for (uint j = 0u; j < N; ++j) {
        uint q = (first + j) * 6u;
        if (s + 1u < samples) {
            uint a0 = first + j;
            uint a1 = first + (j + 1u) % N;
            uint b0 = a0 + N, b1 = a1 + N;
            indices[q] = a0; indices[q + 1u] = a1; indices[q + 2u] = b0;
            indices[q + 3u] = a1; indices[q + 4u] = b1; indices[q + 5u] = b0;
        } else {
            for (uint e = 0u; e < 6u; ++e) indices[q + e] = wisp_sample * N;
        }
    }
}

// The spine segment a walk along a wisp is on: its index, the arc length at its start, its
// end points and length. Kept across samples, so that each spine point is loaded once per
// walk (llvmpipe loads a storage buffer lane by lane).
struct Segment { uint index; float start; vec4 a; vec4 c; float len; };

Segment first_segment(Record b) {
    vec4 a = spine[b.first_point], c = spine[b.first_point + 1u];
    return Segment(0u, 0.0, a, c, distance(a.xyz, c.xyz));
}

// Spine position, tangent and width at arc length z (linear between spine points). z only
// grows along a wisp, so the walk resumes from segment `g`: linear in the spine overall.
// (A fresh scan per sample would also trip llvmpipe's per-loop iteration limiter on long
// braids.)
void spine_at(Record b, float z, inout Segment g, out vec3 pos, out vec3 tan, out float width) {
    while (g.index + 2u < b.point_count && g.start + g.len < z) {
        g.start += g.len;
        g.index += 1u;
        g.a = g.c;
        g.c = spine[b.first_point + g.index + 1u];
        g.len = distance(g.a.xyz, g.c.xyz);
    }
    float t = g.len > 0.0 ? clamp((z - g.start) / g.len, 0.0, 1.0) : 0.0;
    pos = mix(g.a.xyz, g.c.xyz, t);
    tan = g.len > 0.0 ? (g.c.xyz - g.a.xyz) / g.len : vec3(0.0, -1.0, 0.0);
    width = mix(g.a.w, g.c.w, t);
}

// Offset of wisp centre in the (N, B) frame at curve angle θ: eq. (2) or (3), and its
// derivative with respect to θ.
vec2 curve_at(float theta, float scale, out vec2 d) {
    float rr = p.r * scale;
    if (p.curve == CURVE_BRAID) {
        d = vec2(-rr * sin(theta), 2.0 * rr / p.f * cos(2.0 * theta));
        return vec2(rr * cos(theta), rr / p.f * sin(2.0 * theta));
    }
    d = vec2(-rr * sin(theta), rr * cos(theta));
    return vec2(rr * cos(theta), rr * sin(theta));
}

float end_profile(float t) {
    if (p.end_style == END_SEALED) return t < 0.985 ? 1.0 : sqrt(max(0.0, 1.0 - pow((t - 0.985) / 0.015, 2.0)));
    if (p.end_style == END_LOOSE) return 1.0 - 0.65 * smoothstep(0.85, 1.0, t);
    return 1.0 - 0.85 * smoothstep(p.taper_start, 1.0, t);
}

void main() {
    uint id = gl_GlobalInvocationID.x;
    if (id >= p.braid_count * p.wisps) return;
    uint braid = id / p.wisps, w = id % p.wisps;
    Record b = records[braid];
    float total = 0.0;
    for (uint i = 0u; i + 1u < b.point_count; ++i)
        total += distance(spine[b.first_point + i].xyz, spine[b.first_point + i + 1u].xyz);
    float phase = TAU * float(w) / float(p.wisps);
    // The wisp's first ring, counted over all wisps' rings.
    uint wisp_sample = b.first_sample * p.wisps + w * b.sample_count;
    vec3 prev_pos, prev_tan, n;
    Segment seg = first_segment(b);
    for (uint s = 0u; s < b.sample_count; ++s) {
        float z = total * float(s) / float(b.sample_count - 1u);
        vec3 pos, tan;
        float width;
        spine_at(b, z, seg, pos, tan, width);
        if (s == 0u) {
            // The first normal points along the hint (the scalp normal for cornrows).
            n = b.hint.xyz - tan * dot(b.hint.xyz, tan);
            n = length(n) > 1e-5 ? normalize(n) : normalize(cross(tan, vec3(1.0, 0.0, 0.0)));
        } else {
            // Double reflection: the frame turns as little as the spine lets it.
            vec3 v1 = pos - prev_pos;
            float c1 = dot(v1, v1);
            if (c1 > 1e-14) {
                vec3 n_l = n - (2.0 / c1) * dot(v1, n) * v1;
                vec3 t_l = prev_tan - (2.0 / c1) * dot(v1, prev_tan) * v1;
                vec3 v2 = tan - t_l;
                float c2 = dot(v2, v2);
                n = c2 > 1e-14 ? n_l - (2.0 / c2) * dot(v2, n_l) * v2 : n_l;
            }
            n = normalize(n - tan * dot(n, tan));
        }
        vec3 bn = cross(tan, n);
        prev_pos = pos; prev_tan = tan;
        float t = z / max(total, 1e-6);
        float spread = p.end_style == END_LOOSE ? 1.0 + p.loose_spread * smoothstep(0.85, 1.0, t) : 1.0;
        float theta = z / p.k + phase;
        vec2 d;
        vec2 off = curve_at(theta, width * spread, d);
        vec3 centre = pos + n * off.x + bn * off.y;
        // dC/dz = T + (dOffset/dθ)/k in the frame (its slow turning neglected).
        vec3 wt = normalize(tan + (n * d.x + bn * d.y) / p.k);
        vec3 u = normalize(n - wt * dot(n, wt));
        vec3 v = cross(wt, u);
        float radius = p.wisp_radius * width * end_profile(t);
        // How far a loose end has frayed (0..0.99), carried in the wisp index's fraction.
        float fray = p.end_style == END_LOOSE ? 0.99 * smoothstep(0.85, 1.0, t) : 0.0;
#ifdef SMALL_RINGS
        if ((SETS & BRAID_SET_FULL) != 0u) {
            write_ring(wisp_sample, s, centre, u, v, radius, z, wt, float(w) + fray);
            write_quads(wisp_sample, s, b.sample_count);
        }
        if ((SETS & BRAID_SET_SMALL) != 0u)
            write_small_ring(wisp_sample, s, centre, u, v, radius, z, wt, float(w) + fray);
        if ((SETS & BRAID_SET_TINY) != 0u)
            write_tiny_ring(wisp_sample, s, centre, u, v, radius, z, wt, float(w) + fray);
#else
        write_ring(wisp_sample, s, centre, u, v, radius, z, wt, float(w) + fray);
        write_quads(wisp_sample, s, b.sample_count);
#endif
    }
}
