#version 460
// Braids and twists (paper §3.3) as generalized cylinders, extruded on the GPU. Each
// invocation follows one wisp of one braid along its spine: a rotation-minimizing frame
// (double reflection, Wang et al. 2008) carries the control curve of eq. (2) or (3), and a
// ring of BRAID_RING vertices, and ones of BRAID_RING_SMALL and BRAID_RING_TINY into the
// second and third vertex buffers, is written around the wisp at every sample (the body is
// extrude.glsl).
#include "../../common/shared.glsl"
#define SMALL_RINGS
#include "extrude.glsl"
