// The shading model a view uses (GpuView.shading.x): the chapter's Phong model or glTF's
// metallic-roughness with its layers, for one light and for the ambient term. Every lit pass
// calls these, so the forward and deferred pictures differ only in where the numbers come from.
//
// KHR_materials_iridescence's film colours the base's specular Fresnel (iridescence.glsl). The
// layers stack as KHR_materials_sheen and _clearcoat specify: the sheen lies on the base and
// takes the albedo it reflects from it (the base scaled by 1 - max(sheen colour) E, E the sheen's
// directional albedo towards the eye and the light); the clearcoat lies on both, which it passes
// what its Fresnel at the eye does not reflect (1 - clearcoat Fc(nc.v)), and adds its own lobe.
#ifndef VERSOR_SHADING_GLSL
#define VERSOR_SHADING_GLSL

#include "anisotropy.glsl"
#include "brdf.glsl"
#include "environment_light.glsl"
#include "iridescence.glsl"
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
  vec3 dielectric_f0;       // KHR_materials_ior and _specular
  float specular_weight;
  vec3 clearcoat_normal;  // unit, in the space the lights are in
  float clearcoat;        // 0: no coat
  vec3 sheen_color;       // black: no sheen
  float clearcoat_roughness;
  float sheen_roughness;
  float transmission;  // KHR_materials_transmission, 0: opaque (only the blend pass draws others)
  float thickness;     // KHR_materials_volume, world units, 0: a thin wall
  vec3 attenuation_color;
  float attenuation_distance;  // 0: no absorption
  float ior;
  float dispersion;
  float iridescence;  // KHR_materials_iridescence's factor, 0: none
  float iridescence_thickness;  // nanometres
  float iridescence_ior;
};

// The film's reflectance towards v (rgb) and its factor (a), for brdf.glsl's lobes; zero without
// a film.
vec4 iridescence_at(ShadingInputs s, float n_dot_v) {
  if (s.iridescence <= 0.0) return vec4(0.0);
  vec3 f0, f90;
  base_reflectance(s.base_color, s.metallic, s.dielectric_f0, s.specular_weight, f0, f90);
  return vec4(iridescence_fresnel(s.iridescence_ior, clamp(n_dot_v, 0.0, 1.0), s.iridescence_thickness, f0),
              s.iridescence);
}

bool has_sheen(ShadingInputs s) { return max(s.sheen_color.r, max(s.sheen_color.g, s.sheen_color.b)) > 0.0; }

// What the sheen leaves of the base's light for cosines n.v and n.l.
float sheen_scaling(ShadingInputs s, float n_dot_v, float n_dot_l) {
  float strongest = max(s.sheen_color.r, max(s.sheen_color.g, s.sheen_color.b));
  return min(1.0 - strongest * sheen_albedo(n_dot_v, s.sheen_roughness),
             1.0 - strongest * sheen_albedo(n_dot_l, s.sheen_roughness));
}

// What the clearcoat passes of the light under it, towards v.
float coat_transmission(ShadingInputs s, vec3 v) {
  if (s.clearcoat <= 0.0) return 1.0;
  float fc = schlick_fresnel(vec3(0.04), vec3(1.0), clamp(dot(s.clearcoat_normal, v), 0.0, 1.0)).x;
  return 1.0 - s.clearcoat * fc;
}

// The base's diffuse lobe alone (what transmission takes the place of).
vec3 diffuse_lobe(ShadingInputs s, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return vec3(0.0);
  vec3 f0, f90;
  base_reflectance(s.base_color, s.metallic, s.dielectric_f0, s.specular_weight, f0, f90);
  vec3 f = iridescent_diffuse_fresnel(schlick_fresnel(f0, f90, max(dot(v, normalize(l + v)), 0.0)),
                                      iridescence_at(s, dot(n, v)));
  return (1.0 - f) * mix(s.base_color, vec3(0.0), s.metallic) / kPi * radiance * n_dot_l;
}

// The metallic-roughness layers' light from one punctual light of `radiance`.
vec3 layered_light(ShadingInputs s, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  vec4 film = iridescence_at(s, dot(n, v));
  vec3 light = s.anisotropy > 0.0
                   ? metallic_roughness_anisotropic(s.base_color, s.metallic, s.roughness, s.dielectric_f0,
                                                    s.specular_weight, film, s.anisotropy, n, s.anisotropy_tangent, l,
                                                    v, radiance)
                   : metallic_roughness(s.base_color, s.metallic, s.roughness, s.dielectric_f0, s.specular_weight, film,
                                        n, l, v, radiance);
  if (s.transmission > 0.0) {
    // KHR_materials_transmission: the share of the dielectric's diffuse lobe that passes through
    // instead, lit from behind along the mirrored light direction.
    vec3 f0, f90;
    base_reflectance(s.base_color, s.metallic, s.dielectric_f0, s.specular_weight, f0, f90);
    light += s.transmission * ((1.0 - s.metallic) * transmission_lobe(s.base_color, s.roughness, f0, f90, s.ior, n, l,
                                                                      v, radiance) -
                               diffuse_lobe(s, n, l, v, radiance));
  }
  if (has_sheen(s))
    light = light * sheen_scaling(s, max(dot(n, v), 0.0), max(dot(n, l), 0.0)) +
            s.sheen_color * sheen_lobe(s.sheen_roughness, n, l, v) * radiance;
  if (s.clearcoat > 0.0)
    light = light * coat_transmission(s, v) +
            s.clearcoat * clearcoat_lobe(s.clearcoat_roughness, s.clearcoat_normal, l, v) * radiance;
  return light;
}

vec3 shade_light(uint model, ShadingInputs s, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  if (model == VERSOR_SHADING_PBR) return layered_light(s, n, l, v, radiance);
  return phong(s.base_color, s.specular, s.shininess, n, l, v, radiance);
}

// Light from everywhere, for unit world-space n, v and anisotropy tangent t (s's clearcoat normal
// in world space too): with the metallic-roughness model and an environment (view.shading.y), the
// image-based light through the layers; otherwise the flat ambient colour times the base colour.
// Both attenuated by the occlusion texture.
vec3 shade_ambient(GpuView view, ShadingInputs s, vec3 n_world, vec3 v_world, vec3 t_world) {
  if (view.shading.x == VERSOR_SHADING_PBR && view.shading.y != 0u) {
    vec3 reflect_about =
        s.anisotropy > 0.0 ? anisotropic_reflection_normal(n_world, v_world, t_world, s.anisotropy, s.roughness) : n_world;
    vec3 light = environment_light(s.base_color, s.metallic, s.roughness, s.dielectric_f0, s.specular_weight,
                                   iridescence_at(s, dot(n_world, v_world)), s.occlusion, n_world, v_world,
                                   reflect_about);
    if (has_sheen(s)) {
      float strongest = max(s.sheen_color.r, max(s.sheen_color.g, s.sheen_color.b));
      light = light * (1.0 - strongest * sheen_albedo(dot(n_world, v_world), s.sheen_roughness)) +
              s.occlusion * environment_sheen(s.sheen_color, s.sheen_roughness, n_world, v_world);
    }
    if (s.clearcoat > 0.0)
      light = light * coat_transmission(s, v_world) +
              s.occlusion * s.clearcoat * environment_clearcoat(s.clearcoat_roughness, s.clearcoat_normal, v_world);
    return light;
  }
  return s.base_color * view.ambient.rgb * s.occlusion;
}

#endif
