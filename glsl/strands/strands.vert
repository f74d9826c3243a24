#version 460
// Strands as camera-facing ribbons, pulled from the expanded strand buffer: six vertices per
// segment. A ribbon is at least one pixel wide; thinner strands keep their true coverage,
// which the fragment shader turns into a random subset of MSAA samples.
#include "../common/frame.glsl"

layout(std430, binding = BIND_STRANDS) readonly buffer Strands { vec4 points[]; };

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 tangent;
layout(location = 2) out float coverage;
layout(location = 3) out float along;
layout(location = 4) flat out uint strand_id;

const int SEGMENTS = STRAND_POINTS - 1;
const ivec2 CORNERS[6] = ivec2[](ivec2(0, -1), ivec2(0, 1), ivec2(1, -1), ivec2(1, -1), ivec2(0, 1), ivec2(1, 1));

void main() {
    int strand = gl_VertexIndex / (SEGMENTS * 6);
    int local = gl_VertexIndex % (SEGMENTS * 6);
    int seg = local / 6;
    ivec2 corner = CORNERS[local % 6];
    int base = strand * STRAND_POINTS;
    int j = seg + corner.x;
    vec4 p = points[base + j];
    if (points[base].w < 0.0) {  // deleted strand
        gl_Position = vec4(0.0, 0.0, -2.0, 1.0);
        return;
    }
    vec3 t = points[base + min(j + 1, STRAND_POINTS - 1)].xyz - points[base + max(j - 1, 0)].xyz;
    t = normalize(t);
    vec3 to_eye = frame.eye.xyz - p.xyz;
    float dist = length(to_eye);
    vec3 side = cross(t, to_eye / dist);
    side = length(side) > 1e-5 ? normalize(side) : vec3(1.0, 0.0, 0.0);
    float width = frame.hair_color.w * p.w;
    float pixel = dist * frame.eye.w;
    float ribbon = max(width, pixel);
    coverage = width / ribbon;
    world_pos = p.xyz + side * (0.5 * ribbon * float(corner.y));
    tangent = t;
    along = float(j) / float(SEGMENTS);
    strand_id = uint(strand);
    gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
