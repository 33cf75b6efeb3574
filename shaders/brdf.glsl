// glTF 2.0's metallic-roughness BRDF, as its Appendix B specifies it: a Lambertian diffuse lobe
// and a GGX specular lobe with the Smith height-correlated visibility term, mixed by Schlick's
// Fresnel; metals have no diffuse and take their F0 from the base colour, dielectrics F0 = 0.04.
// tests/support/gltf_brdf.h is its CPU twin.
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

#endif
