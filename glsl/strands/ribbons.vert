#version 460
// Strands as camera-facing ribbons (the paper's line primitives), pulled from the expanded
// strand buffer: six vertices per segment. A ribbon is at least one pixel wide; thinner
// strands keep their true coverage, which the fragment shader turns into MSAA samples.
#include "strand_common.glsl"

void main() {
    int strand = gl_VertexIndex / (SEGMENTS * 6);
    int local = gl_VertexIndex % (SEGMENTS * 6);
    ivec2 corner = CORNERS[local % 6];
    int base = strand * STRAND_POINTS;
    int j = local / 6 + corner.x;
    if (points[base].w < 0.0) { emit_nothing(); return; }
    vec4 p = points[base + j];
    vec3 t = strand_tangent(base, j);
    vec3 to_eye = frame.eye.xyz - p.xyz;
    float dist = length(to_eye);
    vec3 side = cross(t, to_eye / dist);
    side = length(side) > 1e-5 ? normalize(side) : vec3(1.0, 0.0, 0.0);
    float width = strand_width * p.w;
    float ribbon = max(width, dist * frame.eye.w);
    coverage = width / ribbon;
    world_pos = p.xyz + side * (ribbon * (float(corner.y) - 0.5));
    tangent = t;
    normal = normalize(to_eye);
    along = float(j) / float(SEGMENTS);
    strand_id = uint(strand);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
