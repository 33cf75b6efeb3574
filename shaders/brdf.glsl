// glTF 2.0's metallic-roughness BRDF, as its Appendix B specifies it: a Lambertian diffuse lobe
// and a GGX specular lobe with the Smith height-correlated visibility term, mixed by Schlick's
// Fresnel; metals have no diffuse and take their F0 from the base colour, dielectrics F0 = 0.04
// (KHR_materials_ior and _specular: `dielectric_f0`, and a weight on their specular lobe, which
// the diffuse lobe makes up). With KHR_materials_anisotropy the GGX lobe and its visibility take
// two roughnesses, along the anisotropy tangent and across it. The sheen and clearcoat layers'
// lobes are here too (layers.glsl puts the layers together). tests/support/gltf_brdf.h is its
// CPU twin.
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

vec3 schlick_fresnel(vec3 f0, vec3 f90, float v_dot_h) {
  return f0 + (f90 - f0) * pow(clamp(1.0 - v_dot_h, 0.0, 1.0), 5.0);
}

// The base layer's reflectance at normal and grazing incidence: a dielectric's F0 and 1, both
// scaled by KHR_materials_specular's weight, mixed towards a metal's base colour and 1 (at weight
// 1 and F0 0.04: the core specification's F0 = mix(0.04, base colour, metallic)).
void base_reflectance(vec3 base_color, float metallic, vec3 dielectric_f0, float specular_weight, out vec3 f0,
                      out vec3 f90) {
  f0 = mix(specular_weight * dielectric_f0, base_color, metallic);
  f90 = vec3(mix(specular_weight, 1.0, metallic));
}

// The light a punctual light of `radiance` reflects towards v, for unit n, l, v:
// (f_diffuse + f_specular) * radiance * n.l.
// `iridescence`: KHR_materials_iridescence's film reflectance (rgb) and factor (a; 0: none),
// which the specular Fresnel mixes towards (the diffuse lobe keeps what the film's strongest
// channel does not reflect).
vec3 iridescent_fresnel(vec3 f, vec4 iridescence) { return mix(f, iridescence.rgb, iridescence.a); }
vec3 iridescent_diffuse_fresnel(vec3 f, vec4 iridescence) {
  return mix(f, vec3(max(iridescence.r, max(iridescence.g, iridescence.b))), iridescence.a);
}

vec3 metallic_roughness(vec3 base_color, float metallic, float roughness, vec3 dielectric_f0, float specular_weight,
                        vec4 iridescence, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return vec3(0.0);
  float n_dot_v = max(dot(n, v), 1e-4);
  vec3 h = normalize(l + v);
  float alpha = roughness * roughness;
  vec3 f0, f90;
  base_reflectance(base_color, metallic, dielectric_f0, specular_weight, f0, f90);
  vec3 f = schlick_fresnel(f0, f90, max(dot(v, h), 0.0));
  vec3 diffuse = (1.0 - iridescent_diffuse_fresnel(f, iridescence)) * mix(base_color, vec3(0.0), metallic) / kPi;
  vec3 specular = iridescent_fresnel(f, iridescence) * ggx_distribution(max(dot(n, h), 0.0), alpha) *
                  smith_visibility(n_dot_l, n_dot_v, alpha);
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
vec3 metallic_roughness_anisotropic(vec3 base_color, float metallic, float roughness, vec3 dielectric_f0,
                                    float specular_weight, vec4 iridescence, float anisotropy, vec3 n, vec3 t, vec3 l,
                                    vec3 v, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return vec3(0.0);
  float n_dot_v = max(dot(n, v), 1e-4);
  vec3 b = cross(n, t);
  vec3 h = normalize(l + v);
  float alpha_b = max(roughness * roughness, 1e-3);
  float alpha_t = mix(alpha_b, 1.0, anisotropy * anisotropy);
  vec3 f0, f90;
  base_reflectance(base_color, metallic, dielectric_f0, specular_weight, f0, f90);
  vec3 f = schlick_fresnel(f0, f90, max(dot(v, h), 0.0));
  vec3 diffuse = (1.0 - iridescent_diffuse_fresnel(f, iridescence)) * mix(base_color, vec3(0.0), metallic) / kPi;
  f = iridescent_fresnel(f, iridescence);
  float d = ggx_distribution_anisotropic(max(dot(n, h), 0.0), dot(t, h), dot(b, h), alpha_t, alpha_b);
  float vis = smith_visibility_anisotropic(n_dot_l, n_dot_v, dot(t, v), dot(b, v), dot(t, l), dot(b, l), alpha_t,
                                           alpha_b);
  return (diffuse + f * d * vis) * radiance * n_dot_l;
}

// KHR_materials_sheen's "Charlie" distribution (Estevez and Kulla 2017), alpha = roughness^2
// kept above 1e-6.
float charlie_distribution(float n_dot_h, float roughness) {
  float alpha = max(roughness * roughness, 1e-6);
  float inv_alpha = 1.0 / alpha;
  float sin2h = max(1.0 - n_dot_h * n_dot_h, 0.0);
  return (2.0 + inv_alpha) * pow(sin2h, inv_alpha * 0.5) / (2.0 * kPi);
}

// The sheen's visibility with the specification's fitted Lambda (its "Charlie" masking term).
float sheen_lambda_fit(float x, float alpha) {
  float t = (1.0 - alpha) * (1.0 - alpha);
  float a = mix(21.5473, 25.3245, t), b = mix(3.82987, 3.32435, t), c = mix(0.19823, 0.16801, t);
  float d = mix(-1.97760, -1.27393, t), e = mix(-4.32054, -4.85967, t);
  return a / (1.0 + b * pow(x, c)) + d * x + e;
}

float sheen_lambda(float cos_theta, float alpha) {
  return abs(cos_theta) < 0.5 ? exp(sheen_lambda_fit(cos_theta, alpha))
                              : exp(2.0 * sheen_lambda_fit(0.5, alpha) - sheen_lambda_fit(1.0 - cos_theta, alpha));
}

float sheen_visibility(float n_dot_l, float n_dot_v, float roughness) {
  float alpha = max(roughness * roughness, 1e-6);
  return clamp(1.0 / ((1.0 + sheen_lambda(n_dot_v, alpha) + sheen_lambda(n_dot_l, alpha)) * 4.0 * n_dot_v * n_dot_l),
               0.0, 1.0);
}

// The sheen lobe without its colour, times n.l: D V (n.l), for unit n, l, v.
float sheen_lobe(float roughness, vec3 n, vec3 l, vec3 v) {
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return 0.0;
  float n_dot_v = max(dot(n, v), 1e-4);
  return charlie_distribution(max(dot(n, normalize(l + v)), 0.0), roughness) *
         sheen_visibility(n_dot_l, n_dot_v, roughness) * n_dot_l;
}

// The clearcoat's specular lobe with its Fresnel (F0 0.04, IOR 1.5), times n.l, about the coat's
// own unit normal; alpha is kept above 2e-3.
float clearcoat_lobe(float roughness, vec3 n, vec3 l, vec3 v) {
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return 0.0;
  float n_dot_v = max(dot(n, v), 1e-4);
  vec3 h = normalize(l + v);
  float alpha = max(roughness * roughness, 2e-3);  // a perfectly smooth coat's spike kept finite
  float f = schlick_fresnel(vec3(0.04), vec3(1.0), max(dot(v, h), 0.0)).x;
  return f * ggx_distribution(max(dot(n, h), 0.0), alpha) * smith_visibility(n_dot_l, n_dot_v, alpha) * n_dot_l;
}

// Blur of the transmitted picture: the roughness, weakened as the ior nears 1 (no bending).
float transmission_roughness(float roughness, float ior) { return roughness * clamp(ior * 2.0 - 2.0, 0.0, 1.0); }

// A punctual light of `radiance` shining through the surface from behind (l towards the light,
// the volume's ray already taken off): the GGX lobe about the light mirrored to the eye's side.
vec3 transmission_lobe(vec3 base_color, float roughness, vec3 f0, vec3 f90, float ior, vec3 n, vec3 l, vec3 v,
                       vec3 radiance) {
  if (dot(n, l) >= 0.0) return vec3(0.0);  // a light in front reaches the eye by reflection only
  float alpha = max(transmission_roughness(roughness * roughness, ior), 1e-3);
  vec3 l_mirror = normalize(l + 2.0 * n * dot(-l, n));
  vec3 h = normalize(l_mirror + v);
  float d = ggx_distribution(clamp(dot(n, h), 0.0, 1.0), alpha);
  vec3 f = schlick_fresnel(f0, f90, clamp(dot(v, h), 0.0, 1.0));
  float vis = smith_visibility(clamp(dot(n, l_mirror), 0.0, 1.0), clamp(dot(n, v), 1e-4, 1.0), alpha);
  return (1.0 - f) * base_color * d * vis * radiance;
}

#endif
