// The image-based light at a shaded point (split sum): diffuse irradiance from the spherical
// harmonics, specular from the prefiltered chain at the roughness's level, scaled and biased by
// the BRDF table. Reads the environment's inputs (VERSOR_ENVIRONMENT_LIGHT_BINDINGS,
// shared/environment.h), the same in the draw and the deferred layouts, which the includer declares
// with its pass's binding list. tests/support/gltf_brdf.h is its CPU twin for a uniform environment.
#ifndef VERSOR_ENVIRONMENT_LIGHT_GLSL
#define VERSOR_ENVIRONMENT_LIGHT_GLSL

#include "brdf.glsl"
#include "environment.glsl"
#include "shared/environment.h"

vec3 environment_irradiance(vec3 n) {
  float y[9];
  sh_basis(n, y);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; ++i) e += irradiance.coefficients[i].rgb * y[i];
  return max(e, vec3(0.0));
}

// Radiance arriving along -d (looking towards d), prefiltered for `roughness`.
vec3 environment_radiance(vec3 d, float roughness) {
  float lod = roughness * float(VERSOR_ENVIRONMENT_SPECULAR_LEVELS - 1);
  return textureLod(environment_specular, equirect_uv(d), lod).rgb;
}

// The light the environment reflects towards v from a metallic-roughness surface with normal n
// (unit, world space), occlusion applied; the specular light is reflected about `reflect_about`
// (n, or an anisotropic lobe's bent normal). `dielectric_f0` and `specular_weight`:
// KHR_materials_ior and _specular (0.04 and 1 without them); `iridescence` as brdf.glsl takes it.
vec3 environment_light(vec3 base_color, float metallic, float roughness, vec3 dielectric_f0, float specular_weight,
                       vec4 iridescence, float occlusion, vec3 n, vec3 v, vec3 reflect_about) {
  float n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
  vec3 f0, f90;
  base_reflectance(base_color, metallic, dielectric_f0, specular_weight, f0, f90);
  vec3 diffuse = mix(base_color, vec3(0.0), metallic) * environment_irradiance(n) / kPi;
  vec2 ab = texture(brdf_table, vec2(n_dot_v, roughness)).rg;
  // KHR_materials_iridescence: the film's reflectance in place of F0 (the Sample Viewer's form).
  f0 = mix(f0, iridescence.rgb, iridescence.a);
  vec3 specular = environment_radiance(reflect(-v, reflect_about), roughness) * (f0 * ab.x + f90 * ab.y);
  return occlusion * (diffuse + specular);
}

// KHR_materials_sheen's directional albedo E (the sheen lobe integrated over the hemisphere, white
// sheen colour) for a cosine and a roughness: the BRDF table's third channel.
float sheen_albedo(float cos_theta, float roughness) {
  return texture(brdf_table, vec2(clamp(cos_theta, 0.0, 1.0), roughness)).b;
}

// The environment's light on the sheen lobe: the radiance prefiltered at the sheen's roughness
// (the GGX chain standing in for a Charlie-filtered one), times the lobe's albedo.
vec3 environment_sheen(vec3 sheen_color, float sheen_roughness, vec3 n, vec3 v) {
  return sheen_color * environment_radiance(reflect(-v, n), sheen_roughness) * sheen_albedo(dot(n, v), sheen_roughness);
}

// The environment's light on the clearcoat lobe (F0 0.04) about the coat's normal nc.
vec3 environment_clearcoat(float roughness, vec3 nc, vec3 v) {
  vec2 ab = texture(brdf_table, vec2(clamp(dot(nc, v), 1e-4, 1.0), roughness)).rg;
  return environment_radiance(reflect(-v, nc), roughness) * (0.04 * ab.x + ab.y);
}

#endif
