// glTF's punctual-light falloff and the chapter's Phong model. Vectors are in whatever space the
// caller works in, as long as they share it.
#ifndef VERSOR_LIGHTING_GLSL
#define VERSOR_LIGHTING_GLSL

#include "shared/view.h"

// From a world-space point towards the eye: GpuView.eye is a point (w = 1) for a perspective
// camera, the direction back along the view (w = 0) for an orthographic one.
vec3 toward_eye(GpuView view, vec3 world) { return view.eye.xyz - view.eye.w * world; }

// glTF KHR_lights_punctual: inverse-square falloff, windowed to zero at the range; spot cones
// blend smoothly between the outer and inner angles. `world` is the shaded point.
float light_attenuation(GpuLight light, vec3 world) {
  int type = int(light.position_type.w);
  if (type == VERSOR_LIGHT_DIRECTIONAL) return 1.0;
  vec3 d = light.position_type.xyz - world;
  float distance2 = max(dot(d, d), 1e-8);
  float attenuation = 1.0 / distance2;
  float range = light.direction_range.w;
  if (range > 0.0) {
    float ratio = sqrt(distance2) / range;
    attenuation *= clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
  }
  if (type == VERSOR_LIGHT_SPOT) {
    float cos_angle = dot(normalize(-d), light.direction_range.xyz);
    attenuation *= smoothstep(light.cone.y, light.cone.x, cos_angle);
  }
  return attenuation;
}

// The world-space vector from `world` towards the light (unnormalized).
vec3 to_light(GpuLight light, vec3 world) {
  return int(light.position_type.w) == VERSOR_LIGHT_DIRECTIONAL ? -light.direction_range.xyz
                                                                : light.position_type.xyz - world;
}

// Diffuse plus Phong specular for unit vectors n (surface), l (to the light), v (to the eye).
vec3 phong(vec3 base, float specular_strength, float shininess, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  float diffuse = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float specular = diffuse > 0.0 ? pow(max(dot(r, v), 0.0), shininess) : 0.0;
  return (base * diffuse + specular_strength * specular) * radiance;
}

#endif
