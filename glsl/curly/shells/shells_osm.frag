#version 460
// Shells into the opacity shadow map, as opaque as their opacity maps say.
#include "shell_common.glsl"
#include "../../common/osm_write.glsl"
layout(location = 3) in vec2 st;
layout(location = 4) in float mask;
layout(location = 5) flat in float layer;
void main() {
    float o = coil_opacity_grad(st, layer, dFdx(st), dFdy(st)) * clamp(mask, 0.0, 1.0);
    // As opaque as the shells this one stands for.
    o = 1.0 - pow(1.0 - min(o, 0.999), shells_per_drawn());
    osm_write(o, o);
}
