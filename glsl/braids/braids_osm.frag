#version 460
// Braid and twist wisps into the opacity shadow map: solid.
#include "../common/osm_write.glsl"
layout(location = 5) in float fray;
void main() { osm_write(1.0 - 0.8 * fray, 1.0 - 0.8 * fray); }
