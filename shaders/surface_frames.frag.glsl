#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/varyings.h"

// Oriented instances on a baked surface: each stick in its axis colour, unlit.

layout(location = VERSOR_VARYING_SURFACE_FRAMES_COLOR) in vec3 in_color;
layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(in_color, 1.0); }
