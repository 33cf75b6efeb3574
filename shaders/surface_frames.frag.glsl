#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/varyings.h"

// Oriented instances on a baked surface: each stick in its axis colour, unlit.

VERSOR_SURFACE_FRAMES_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(in_color, 1.0); }
