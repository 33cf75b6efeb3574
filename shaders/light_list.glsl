// One light's share of the light at a point, and the sum over the light list, in world space and
// in the view's shading model: what the passes that shade the light list share (the forward
// passes' many-lights and reference variants, and the deferred lighting, which sums a tile's
// lights). The includer declares `view` and `lights`, and includes shadows.glsl first where it
// looks shadows up through matrices (VERSOR_SHADOW_MATRICES).
#ifndef VERSOR_LIGHT_LIST_GLSL
#define VERSOR_LIGHT_LIST_GLSL

#include "shading.glsl"
#include "shadows.glsl"

// One light's share of the light at `world`, for unit world-space n and v; `shadowed` a constant
// at each call, so that the loops over the lights without shadow views have no lookups.
vec3 light_share(GpuLight light, bool shadowed, ShadingInputs s, uint model, vec3 n, vec3 v,
                 vec3 world, float view_distance) {
  // Light lists are conservative: skip lights whose range ends before this point.
  vec3 d = light.position_type.xyz - world;
  float range = light.direction_range.w;
  if (range > 0.0 && dot(d, d) >= range * range) return vec3(0.0);
  vec3 l = normalize(to_light(light, world));
  float shadow = shadowed ? light_shadow(light, world, n, view_distance) : 1.0;
  return shade_light(model, s, n, l, v, light.color.rgb * light_attenuation(light, world) * shadow);
}

// `color` plus the light of every light in the list (view.counts.y of them) at `world`, for unit
// world-space n and v: the lights with shadow views first (shadowed_light_end), then the others
// without lookups.
vec3 add_light_list(vec3 color, ShadingInputs s, vec3 n, vec3 v, vec3 world) {
  uint model = view.shading.x;
  float view_distance = shadow_view_distance(view, world);
  uint shadowed = min(shadowed_light_end(), view.counts.y);
  for (uint i = 0u; i < shadowed; ++i)
    color += light_share(lights[i], true, s, model, n, v, world, view_distance);
  for (uint i = shadowed; i < view.counts.y; ++i)
    color += light_share(lights[i], false, s, model, n, v, world, view_distance);
  return color;
}

#endif
