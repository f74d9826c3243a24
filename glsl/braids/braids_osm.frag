#version 460
// Braid and twist wisps into the opacity shadow map: solid.
#include "../common/osm_write.glsl"
void main() { osm_write(1.0); }
