// The image-based light at a shaded point (split sum): diffuse irradiance from the spherical
// harmonics, specular from the prefiltered chain at the roughness's level, scaled and biased by
// the BRDF table. Reads the environment's inputs (VERSOR_ENVIRONMENT_LIGHT_BINDINGS,
// shared/environment.h), the same in the draw and the deferred layouts, which the includer declares
// with its pass's binding list. tests/support/gltf_brdf.h is its CPU twin for a uniform environment.
#ifndef VERSOR_ENVIRONMENT_LIGHT_GLSL
#define VERSOR_ENVIRONMENT_LIGHT_GLSL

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
// (n, or an anisotropic lobe's bent normal).
vec3 environment_light(vec3 base_color, float metallic, float roughness, float occlusion, vec3 n, vec3 v,
                       vec3 reflect_about) {
  float n_dot_v = clamp(dot(n, v), 1e-4, 1.0);
  vec3 f0 = mix(vec3(0.04), base_color, metallic);
  vec3 diffuse = mix(base_color, vec3(0.0), metallic) * environment_irradiance(n) / kPi;
  vec2 ab = texture(brdf_table, vec2(n_dot_v, roughness)).rg;
  vec3 specular = environment_radiance(reflect(-v, reflect_about), roughness) * (f0 * ab.x + ab.y);
  return occlusion * (diffuse + specular);
}

#endif
