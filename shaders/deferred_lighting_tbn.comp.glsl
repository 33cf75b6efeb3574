#version 460
#extension GL_GOOGLE_include_directive : require

// Deferred lighting, reference variant: the position from the depth through the inverse
// view-projection matrix, the normal and the tangent from the 10:10:10 normal and tangent targets
// (the tangent is the anisotropy direction where the material has one). No quaternion code.

#define VERSOR_SHADOW_MATRICES
#define VERSOR_DEFERRED_ORIENTATION_SAMPLER sampler2D  // the TBN normal
#include "deferred_shading.glsl"


void main() {
  ivec2 pixel;
  float depth;
  if (!begin_pixel(pixel, depth)) return;
  vec4 world = view.inverse_view_projection * vec4(pixel_ndc(pixel), depth, 1.0);
  vec3 n = normalize(texelFetch(orientation_target, pixel, 0).xyz * 2.0 - 1.0);
  vec3 t = normalize(texelFetch(tangent_target, pixel, 0).xyz * 2.0 - 1.0);
  // The clearcoat normal through the stored frame (t, n x t, n), t made perpendicular again after
  // the targets' rounding.
  vec3 t_perpendicular = normalize(t - n * dot(n, t));
  GBufferLayers layers = gbuffer_layers(pixel);
  vec3 c = layers.clearcoat_normal;
  vec3 nc = normalize(c.x * t_perpendicular + c.y * cross(n, t_perpendicular) + c.z * n);
  shade_with_tile_lights(pixel, n, t, world.xyz / world.w, layers, nc);
}
