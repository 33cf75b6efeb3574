// The inputs every mesh draw has (shared/draw.h): the view, the materials and their textures,
// the light list, the environment, the shadows (VERSOR_DRAW_BINDINGS, each in the stages that
// read it) and the draw's constants. Included by the vertex and fragment stages of both tangent
// paths.
#ifndef VERSOR_DRAW_INPUTS_GLSL
#define VERSOR_DRAW_INPUTS_GLSL

#include "bindings.glsl"
#include "shared/draw.h"

VERSOR_DRAW_BINDINGS(VERSOR_DECLARE_BINDING)
VERSOR_MATERIAL_TEXTURE_BINDINGS(VERSOR_DECLARE_MATERIAL_BINDING)
layout(push_constant) uniform DrawBlock { GpuDrawConstants draw; };

#endif
