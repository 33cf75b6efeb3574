#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/varyings.h"

// The background pass, vertex stage: two triangles covering the target exactly (no clipping) at
// the far plane (depth 0, reverse-Z), so that the depth test (EQUAL) keeps only the pixels no
// surface covered.

VERSOR_BACKGROUND_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  const vec2 corners[6] = vec2[6](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0),
                                  vec2(-1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));
  vec2 ndc = corners[gl_VertexIndex];
  out_ndc = ndc;
  gl_Position = vec4(ndc, 0.0, 1.0);
}
