// What a pixel no surface covers shows (GpuView.shading.w): the environment's radiance along the
// pixel's ray, or the flat background colour. The includer declares `view` (GpuView).
#ifndef VERSOR_BACKGROUND_GLSL
#define VERSOR_BACKGROUND_GLSL

#include "environment_light.glsl"
#include "quat.glsl"
#include "shared/view.h"

// The world-space direction through normalized device coordinates ndc (Vulkan: y down): the
// camera looks down -z; the projection's two scale numbers undo the perspective. An orthographic
// camera's rays are all parallel to its -z axis.
vec3 camera_ray(vec2 ndc) {
  vec4 projection = view.camera.projection;
  vec3 camera_space = orthographic(projection) ? vec3(0.0, 0.0, -1.0)
                                               : vec3(ndc.x / projection.x, -ndc.y / projection.y, -1.0);
  return normalize(qrot(view.camera.camera_to_world.rotation, camera_space));
}

vec3 background_color(vec3 ray) {
  return view.shading.w != 0u ? environment_radiance(ray, 0.0) : view.background.rgb;
}

#endif
