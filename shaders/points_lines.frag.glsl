#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/varyings.h"

// Points and lines: their colour as it is (linear; the sRGB target encodes it).

VERSOR_POINTS_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(in_color.rgb, 1.0); }
