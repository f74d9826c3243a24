#version 460
// The store floor: each invocation writes one vec4 and computes nothing, so its time is
// what any compute pass pays to write that many bytes on this device.
#include "../common/shared.glsl"

layout(local_size_x = EXPAND_LOCAL_SIZE) in;
layout(std430, binding = BIND_FLOOR_STORE) writeonly buffer Out { vec4 words[]; };

void main() {
    // Two-dimensional: 64 MiB of vec4 is more workgroups than one dimension may hold.
    uint i = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x
           + gl_GlobalInvocationID.x;
    words[i] = vec4(float(i), 1.0, 0.0, 1.0);
}
