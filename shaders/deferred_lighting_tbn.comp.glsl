#version 460
#extension GL_GOOGLE_include_directive : require

// Deferred lighting, reference variant: the position from the depth through the inverse
// view-projection matrix, the normal and the tangent from the 10:10:10 normal and tangent targets
// (the tangent is the anisotropy direction where the material has one). No quaternion code.

#define VERSOR_SHADOW_MATRICES
#include "deferred_shading.glsl"

layout(set = 0, binding = VERSOR_DEFERRED_BINDING_ORIENTATION) uniform sampler2D normal_target;
layout(set = 0, binding = VERSOR_DEFERRED_BINDING_TBN_TANGENT) uniform sampler2D tangent_target;

void main() {
  ivec2 pixel;
  float depth;
  if (!begin_pixel(pixel, depth)) return;
  vec4 world = view.inverse_view_projection * vec4(pixel_ndc(pixel), depth, 1.0);
  vec3 n = normalize(texelFetch(normal_target, pixel, 0).xyz * 2.0 - 1.0);
  vec3 t = normalize(texelFetch(tangent_target, pixel, 0).xyz * 2.0 - 1.0);
  shade_with_tile_lights(pixel, n, t, world.xyz / world.w);
}
