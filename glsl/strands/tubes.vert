#version 460
// Strands as real cylinders of TUBE_SIDES sides, for Lambert/Phong shading (Fig. 6a).
// A tube is at least two pixels across so its shading can be seen; thinner strands keep
// their true coverage as in the ribbons.
#include "strand_common.glsl"

const int PER_SEGMENT = TUBE_SIDES * 6;

void main() {
    // One instance per strand drawn: gl_VertexIndex stays under a strand's 1,116 vertices
    // (an index over every strand's overflowed an int from 1.92 million strands).
    int step = int(point_step);
    int strand = gl_InstanceIndex * int(strand_stride);
    int local = gl_VertexIndex;
    int q = local % PER_SEGMENT;
    ivec2 corner = CORNERS[q % 6];
    int base = strand * STRAND_POINTS;
    int j = min((local / PER_SEGMENT + corner.x) * step, STRAND_POINTS - 1);
    if (points[base].w < 0.0) { emit_nothing(); return; }
    vec4 p = points[base + j];
    vec3 t = strand_tangent(base, j);
    // A frame around the strand; a fixed helper axis keeps it continuous along the strand.
    vec3 u = normalize(cross(t, abs(t.y) < 0.95 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 w = cross(t, u);
    float angle = 6.2831853 * float(q / 6 + corner.y) / float(TUBE_SIDES);
    normal = cos(angle) * u + sin(angle) * w;
    float dist = length(frame.eye.xyz - p.xyz);
    float width = strand_width * float(strand_stride) * p.w;
    float diameter = max(width, 2.0 * dist * frame.eye.w);
    coverage = width / diameter;
    world_pos = p.xyz + normal * (0.5 * diameter);
    tangent = t;
    along = float(j) / float(SEGMENTS);
    strand_id = uint(strand);
    strand_lighting(world_pos, t);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
