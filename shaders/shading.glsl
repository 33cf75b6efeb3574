// The shading model a view uses (GpuView.shading.x): the chapter's Phong model or glTF's
// metallic-roughness, for one light and for the ambient term. Every lit pass calls these, so the
// forward and deferred pictures differ only in where the numbers come from.
#ifndef VERSOR_SHADING_GLSL
#define VERSOR_SHADING_GLSL

#include "anisotropy.glsl"
#include "brdf.glsl"
#include "environment_light.glsl"
#include "lighting.glsl"
#include "shared/view.h"

// What shading needs to know of the surface at a point.
struct ShadingInputs {
  vec3 base_color;
  float metallic;
  float roughness;
  float occlusion;
  float specular;   // Phong specular strength
  float shininess;  // Phong exponent
  float anisotropy;  // KHR_materials_anisotropy strength, 0: isotropic
  vec3 anisotropy_tangent;  // unit, perpendicular to the normal, in the space the lights are in
};

vec3 shade_light(uint model, ShadingInputs s, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  if (model == VERSOR_SHADING_PBR && s.anisotropy > 0.0)
    return metallic_roughness_anisotropic(s.base_color, s.metallic, s.roughness, s.anisotropy, n,
                                          s.anisotropy_tangent, l, v, radiance);
  if (model == VERSOR_SHADING_PBR) return metallic_roughness(s.base_color, s.metallic, s.roughness, n, l, v, radiance);
  return phong(s.base_color, s.specular, s.shininess, n, l, v, radiance);
}

// Light from everywhere, for unit world-space n, v and anisotropy tangent t: with the
// metallic-roughness model and an environment (view.shading.y), the image-based light; otherwise
// the flat ambient colour times the base colour. Both attenuated by the occlusion texture.
vec3 shade_ambient(GpuView view, ShadingInputs s, vec3 n_world, vec3 v_world, vec3 t_world) {
  if (view.shading.x == VERSOR_SHADING_PBR && view.shading.y != 0u) {
    vec3 reflect_about =
        s.anisotropy > 0.0 ? anisotropic_reflection_normal(n_world, v_world, t_world, s.anisotropy, s.roughness) : n_world;
    return environment_light(s.base_color, s.metallic, s.roughness, s.occlusion, n_world, v_world, reflect_about);
  }
  return s.base_color * view.ambient.rgb * s.occlusion;
}

#endif
