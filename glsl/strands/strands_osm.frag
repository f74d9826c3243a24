#version 460
// Strands into the opacity shadow map: each covers its share of a texel.
#include "../common/osm_write.glsl"
layout(location = 2) in float coverage;
void main() { osm_write(0.6 * min(coverage, 1.0), 1.0); }
