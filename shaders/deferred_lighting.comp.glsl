#version 460
#extension GL_GOOGLE_include_directive : require

// Deferred lighting, quaternion variant: the position comes from the depth and the camera spatial,
// the normal and the tangent from the 32-bit orientation target (the frame's +z and +x axes in
// world space; the tangent is the anisotropy direction where the material has one), and the
// clearcoat normal through the same frame.

#define VERSOR_DEFERRED_ORIENTATION_SAMPLER usampler2D  // pack_frame_32
#include "deferred_shading.glsl"
#include "gbuffer_packing.glsl"
#include "quat.glsl"


void main() {
  ivec2 pixel;
  float depth;
  if (!begin_pixel(pixel, depth)) return;
  vec3 world = trans_for(camera_space_from_depth(pixel, depth), view.camera.camera_to_world);
  float handedness;
  vec4 world_to_tangent = unpack_frame_32(texelFetch(orientation_target, pixel, 0).r, handedness);
  vec3 n = qrot_inv(world_to_tangent, vec3(0.0, 0.0, 1.0));
  vec3 t = qrot_inv(world_to_tangent, vec3(1.0, 0.0, 0.0));
  GBufferLayers layers = gbuffer_layers(pixel);
  shade_with_tile_lights(pixel, n, t, world, layers, qrot_inv(world_to_tangent, layers.clearcoat_normal));
}
