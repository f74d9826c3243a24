#version 460
// Strands as camera-facing ribbons (the paper's line primitives), pulled from the expanded
// strand buffer: an instance per strand, two vertices per point. A ribbon is at least one
// pixel wide; thinner strands keep their true coverage, which the fragment shader turns
// into MSAA samples.
#include "strand_common.glsl"

void main() { ribbon_vertex_indexed(); }
