// What the ribbon and tube vertex shaders share: the strand buffer and the vertex outputs.
#ifndef AFROHAIR_STRAND_COMMON_GLSL
#define AFROHAIR_STRAND_COMMON_GLSL
#include "../common/frame.glsl"

layout(std430, binding = BIND_STRANDS) readonly buffer Strands { vec4 points[]; };
// Strand width in metres, per draw: straightened and coiled strands differ.
layout(push_constant) uniform StrandDraw { float strand_width; };

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 tangent;
layout(location = 2) out float coverage;
layout(location = 3) out float along;
layout(location = 4) flat out uint strand_id;
layout(location = 5) out vec3 normal;

const int SEGMENTS = STRAND_POINTS - 1;
// Two triangles per quad: (end of segment, side) per corner.
const ivec2 CORNERS[6] = ivec2[](ivec2(0, 0), ivec2(0, 1), ivec2(1, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));

// Central-difference tangent at point j of the strand starting at base.
vec3 strand_tangent(int base, int j) {
    return normalize(points[base + min(j + 1, STRAND_POINTS - 1)].xyz - points[base + max(j - 1, 0)].xyz);
}

// Emits a vertex that is culled (for deleted strands).
void emit_nothing() { gl_Position = vec4(0.0, 0.0, -2.0, 1.0); }

#endif
