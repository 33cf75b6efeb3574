// What the fragment stages of surface_frame.vert.glsl (forward_many.frag.glsl, gbuffer.frag.glsl)
// receive, at the VERSOR_VARYING_FRAME_* locations: the interpolated frame itself.
#ifndef VERSOR_FRAME_FRAGMENT_INPUTS_GLSL
#define VERSOR_FRAME_FRAGMENT_INPUTS_GLSL

#include "shared/varyings.h"

layout(location = VERSOR_VARYING_FRAME_UV) in vec4 in_uv;
layout(location = VERSOR_VARYING_FRAME_WORLD_TO_TANGENT) in vec4 in_world_to_tangent;
layout(location = VERSOR_VARYING_FRAME_HANDEDNESS) in float in_handedness;
layout(location = VERSOR_VARYING_FRAME_WORLD) in vec3 in_world;
layout(location = VERSOR_VARYING_FRAME_COLOR) in vec4 in_color;  // COLOR_0
layout(location = VERSOR_VARYING_FRAME_UV23) in vec4 in_uv23;    // TEXCOORD_2, TEXCOORD_3

#endif
