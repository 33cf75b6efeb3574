#version 460
#extension GL_GOOGLE_include_directive : require

#include "bindings.glsl"
#include "shared/material.h"
#include "shared/points_lines.h"
#include "shared/varyings.h"
#include "tone_mapping.glsl"

// Points and lines: their colour as it is (linear), tone mapped as the lit surfaces are (the sRGB
// target encodes it).

VERSOR_POINTS_BINDINGS(VERSOR_DECLARE_BINDING)
VERSOR_POINTS_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(tone_map(in_color.rgb, view.exposure.x, view.tone_mapping.x), 1.0); }
