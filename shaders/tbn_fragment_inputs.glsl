// What the reference pipeline's fragment stages (forward_tbn.frag.glsl, gbuffer_tbn.frag.glsl)
// receive from forward_tbn.vert.glsl, at the VERSOR_VARYING_TBN_* locations.
#ifndef VERSOR_TBN_FRAGMENT_INPUTS_GLSL
#define VERSOR_TBN_FRAGMENT_INPUTS_GLSL

#include "shared/varyings.h"

layout(location = VERSOR_VARYING_TBN_UV) in vec4 in_uv;
layout(location = VERSOR_VARYING_TBN_WORLD) in vec3 in_world;
layout(location = VERSOR_VARYING_TBN_NORMAL) in vec3 in_normal;
layout(location = VERSOR_VARYING_TBN_TANGENT) in vec4 in_tangent;
layout(location = VERSOR_VARYING_TBN_COLOR) in vec4 in_color;  // COLOR_0
layout(location = VERSOR_VARYING_TBN_UV23) in vec4 in_uv23;   // TEXCOORD_2, TEXCOORD_3

#endif
