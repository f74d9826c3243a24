#version 460
// Braid and twist wisps into the light's maps: solid. Each wisp covers its shadow once, by
// its near side (braid_pass.rs culls the far one) or, where it is a few map cells across,
// by a ribbon facing the light (braids_light.vert), so into the opacity slices it carries
// the opacity of both walls: a wisp is a few millimetres thick, its slices centimetres.
#include "../common/osm_write.glsl"
#include "ribbon.glsl"
layout(location = 5) in float fray;
void main() { osm_write(wisp_light_opacity(fray), 1.0 - 0.8 * fray); }
