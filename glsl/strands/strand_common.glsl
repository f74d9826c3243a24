// What the ribbon and tube vertex shaders share: the strand buffer and the vertex outputs.
#ifndef AFROHAIR_STRAND_COMMON_GLSL
#define AFROHAIR_STRAND_COMMON_GLSL
#include "../common/frame.glsl"
#include "../common/osm.glsl"

layout(std430, binding = BIND_STRANDS) readonly buffer Strands { vec4 points[]; };
// Strand width in metres, per draw: straightened and coiled strands differ. A draw of
// fewer strands (the viewer's coarser frames) takes one in `strand_stride`, each widened
// by the stride so that the hair covers what it did.
// A plain draw (tubes, layered ribbons) joins every `point_step`-th point (and the last),
// where the segments look short; indexed ribbons skip points by their index buffer instead.
layout(push_constant) uniform StrandDraw { float strand_width; uint strand_stride; uint point_step; };

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 tangent;
layout(location = 2) out float coverage;
layout(location = 3) out float along;
layout(location = 4) flat out uint strand_id;
layout(location = 5) out vec3 normal;
// Per light, what its highlight is weighed by here: f_dir times its hair-shadow
// transmittance for the combined model, the transmittance alone for the others. A ribbon is
// about one opacity-map texel wide, so looking the maps up per vertex loses nothing.
layout(location = 7) out vec4 weights;
// With the combined model, a camera's strands are lit per vertex but for each highlight's
// narrow lobe: `lit` is all the rest, `half_cos` each light's T·H, interpolated for the
// fragment shader's highlight. lavapipe shades a ribbon a pixel wide in blocks of pixels
// it barely covers, so this takes a third off the camera's strands pass (aa4feb2, 2026-12-23).
layout(location = 8) out vec3 lit;
layout(location = 9) out vec4 half_cos;

const int SEGMENTS = STRAND_POINTS - 1;
// Two triangles per quad: (end of segment, side) per corner.
const ivec2 CORNERS[6] = ivec2[](ivec2(0, 0), ivec2(0, 1), ivec2(1, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));

// Central-difference tangent at point j of the strand starting at base.
vec3 strand_tangent(int base, int j) {
    return normalize(points[base + min(j + 1, STRAND_POINTS - 1)].xyz - points[base + max(j - 1, 0)].xyz);
}

// Sets `weights`, `lit` and `half_cos` for a camera's vertex at p on a strand of unit
// tangent t.
void strand_lighting(vec3 p, vec3 t) {
    weights = light_shadows(p);
    lit = vec3(0.0);
    half_cos = vec4(1.0);
    if (LIGHT_PASS != LIGHT_PASS_NONE || ILLUMINATION != ILLUM_HAIR) return;
    HairMaterial m = frame_material();
    vec3 v = normalize(frame.eye.xyz - p);
    lit = m.ka * frame.ambient.rgb * frame.hair_color.rgb;
    for (int i = 0; i < min(LIGHTS, MAX_LIGHTS); ++i) {
        vec3 l = light_vector(i, p);
        vec2 part = hair_direct_smooth(m, t, l, v);
        float s = weights[i];
        lit += (part.x * s + hair_multiple(m, frame.hair_color.w, s)) * frame.hair_color.rgb
               * frame_light_color(i).rgb;
        weights[i] = part.y * s;
        half_cos[i] = hair_half_cos(t, l, v);
    }
}

// Emits a vertex that is culled (for deleted strands).
void emit_nothing() { gl_Position = vec4(0.0, 0.0, -2.0, 1.0); }

// Vertex `side` (0 or 1) at point j of a camera-facing ribbon along strand `strand`.
void ribbon_point(int strand, int j, int side_of) {
    int base = strand * STRAND_POINTS;
    if (points[base].w < 0.0) { emit_nothing(); return; }
    vec4 p = points[base + j];
    vec3 t = strand_tangent(base, j);
    vec3 to_eye = frame.eye.xyz - p.xyz;
    float dist = length(to_eye);
    vec3 side = cross(t, to_eye / dist);
    side = length(side) > 1e-5 ? normalize(side) : vec3(1.0, 0.0, 0.0);
    float width = strand_width * float(strand_stride) * p.w;
    float ribbon = max(width, dist * frame.eye.w);
    coverage = width / ribbon;
    world_pos = p.xyz + side * (ribbon * (float(side_of) - 0.5));
    tangent = t;
    normal = normalize(to_eye);
    along = float(j) / float(SEGMENTS);
    strand_id = uint(strand);
    strand_lighting(world_pos, t);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}

// A ribbon vertex of an indexed, instanced draw: one instance per strand drawn, two
// vertices per point (RIBBON_INDICES in strand_pass.rs joins them), so each point is
// shaded once per side rather than once per triangle corner.
void ribbon_vertex_indexed() {
    ribbon_point(gl_InstanceIndex * int(strand_stride), gl_VertexIndex / 2, gl_VertexIndex % 2);
}

// A ribbon vertex of a plain draw of drawn strand `drawn_strand`: six per segment drawn
// (one per `point_step` points), the segment from gl_VertexIndex. Each strand is its own
// instance, so gl_VertexIndex stays under a strand's vertices whatever the strand count.
void ribbon_vertex(int drawn_strand) {
    int step = int(point_step);
    int strand = drawn_strand * int(strand_stride);
    int local = gl_VertexIndex;
    ivec2 corner = CORNERS[local % 6];
    ribbon_point(strand, min((local / 6 + corner.x) * step, STRAND_POINTS - 1), corner.y);
}

#endif
