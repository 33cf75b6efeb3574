// glTF 2.0's metallic-roughness BRDF, as its Appendix B specifies it: a Lambertian diffuse lobe
// and a GGX specular lobe with the Smith height-correlated visibility term, mixed by Schlick's
// Fresnel; metals have no diffuse and take their F0 from the base colour, dielectrics F0 = 0.04.
// With KHR_materials_anisotropy the GGX lobe and its visibility take two roughnesses, along the
// anisotropy tangent and across it. tests/support/gltf_brdf.h is its CPU twin.
#ifndef VERSOR_BRDF_GLSL
#define VERSOR_BRDF_GLSL

const float kPi = 3.14159265358979;

// Trowbridge-Reitz (GGX) normal distribution; alpha = roughness^2.
float ggx_distribution(float n_dot_h, float alpha) {
  float a2 = alpha * alpha;
  float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}

// Smith's height-correlated masking-shadowing, divided by 4 (n.l) (n.v) (the "V" of Appendix B).
float smith_visibility(float n_dot_l, float n_dot_v, float alpha) {
  float a2 = alpha * alpha;
  float ggx_v = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
  float ggx_l = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
  float sum = ggx_v + ggx_l;
  return sum > 0.0 ? 0.5 / sum : 0.0;
}

vec3 schlick_fresnel(vec3 f0, float v_dot_h) { return f0 + (1.0 - f0) * pow(clamp(1.0 - v_dot_h, 0.0, 1.0), 5.0); }

// The light a punctual light of `radiance` reflects towards v, for unit n, l, v:
// (f_diffuse + f_specular) * radiance * n.l.
vec3 metallic_roughness(vec3 base_color, float metallic, float roughness, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return vec3(0.0);
  float n_dot_v = max(dot(n, v), 1e-4);
  vec3 h = normalize(l + v);
  float alpha = roughness * roughness;
  vec3 f0 = mix(vec3(0.04), base_color, metallic);
  vec3 f = schlick_fresnel(f0, max(dot(v, h), 0.0));
  vec3 diffuse = (1.0 - f) * mix(base_color, vec3(0.0), metallic) / kPi;
  vec3 specular = f * ggx_distribution(max(dot(n, h), 0.0), alpha) * smith_visibility(n_dot_l, n_dot_v, alpha);
  return (diffuse + specular) * radiance * n_dot_l;
}

// KHR_materials_anisotropy's distribution: alpha_t along the tangent, alpha_b across it.
float ggx_distribution_anisotropic(float n_dot_h, float t_dot_h, float b_dot_h, float alpha_t, float alpha_b) {
  float a2 = alpha_t * alpha_b;
  vec3 f = vec3(alpha_b * t_dot_h, alpha_t * b_dot_h, a2 * n_dot_h);
  float w2 = a2 / dot(f, f);
  return a2 * w2 * w2 / kPi;
}

float smith_visibility_anisotropic(float n_dot_l, float n_dot_v, float t_dot_v, float b_dot_v, float t_dot_l,
                                   float b_dot_l, float alpha_t, float alpha_b) {
  float ggx_v = n_dot_l * length(vec3(alpha_t * t_dot_v, alpha_b * b_dot_v, n_dot_v));
  float ggx_l = n_dot_v * length(vec3(alpha_t * t_dot_l, alpha_b * b_dot_l, n_dot_l));
  return clamp(0.5 / (ggx_v + ggx_l), 0.0, 1.0);
}

// The same light with the lobe stretched along the unit tangent t (perpendicular to n) by
// `anisotropy` in [0, 1]: alpha_t = mix(alpha, 1, anisotropy^2), alpha_b = alpha. Alpha is kept
// above 1e-3 so that a perfectly smooth lobe stays finite.
vec3 metallic_roughness_anisotropic(vec3 base_color, float metallic, float roughness, float anisotropy, vec3 n,
                                    vec3 t, vec3 l, vec3 v, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return vec3(0.0);
  float n_dot_v = max(dot(n, v), 1e-4);
  vec3 b = cross(n, t);
  vec3 h = normalize(l + v);
  float alpha_b = max(roughness * roughness, 1e-3);
  float alpha_t = mix(alpha_b, 1.0, anisotropy * anisotropy);
  vec3 f0 = mix(vec3(0.04), base_color, metallic);
  vec3 f = schlick_fresnel(f0, max(dot(v, h), 0.0));
  vec3 diffuse = (1.0 - f) * mix(base_color, vec3(0.0), metallic) / kPi;
  float d = ggx_distribution_anisotropic(max(dot(n, h), 0.0), dot(t, h), dot(b, h), alpha_t, alpha_b);
  float vis = smith_visibility_anisotropic(n_dot_l, n_dot_v, dot(t, v), dot(b, v), dot(t, l), dot(b, l), alpha_t,
                                           alpha_b);
  return (diffuse + f * d * vis) * radiance * n_dot_l;
}

#endif
