#version 460
// Braid and twist wisps into the light's maps: solid. Only each wisp's near side is drawn
// (braid_pass.rs culls the far one), so into the opacity slices it carries the opacity of
// both: a wisp is a few millimetres thick, its slices centimetres.
#include "../common/osm_write.glsl"
layout(location = 5) in float fray;
void main() { osm_write(2.0 * (1.0 - 0.8 * fray), 1.0 - 0.8 * fray); }
