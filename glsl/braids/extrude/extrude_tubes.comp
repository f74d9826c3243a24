#version 460
// The braid extrusion (extrude.glsl) with eight-sided rings only: the tubes that stand for
// whole braids at the coarsest level of detail, which have no six-sided mesh.
#include "../../common/shared.glsl"
#include "extrude.glsl"
