#version 460
#extension GL_GOOGLE_include_directive : require

// The background pass, fragment stage: the environment seen along the pixel's ray (the camera
// spatial turns the camera-space ray into the world), or the flat background colour.

#include "bindings.glsl"
#include "shared/draw.h"
#include "shared/varyings.h"

VERSOR_BACKGROUND_BINDINGS(VERSOR_DECLARE_BINDING)

#include "background.glsl"
#include "tone_mapping.glsl"

VERSOR_BACKGROUND_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() {
  out_color = vec4(tone_map(background_color(camera_ray(in_ndc)), view.exposure.x, view.tone_mapping.x), 1.0);
}
