// glTF 2.0's metallic-roughness BRDF (its Appendix B) evaluated on the CPU, written from the
// specification, not from the shaders: the oracle for the PBR pictures. The image-based term is
// given for a uniform environment, where it has a closed form but for the split-sum scale and bias,
// which are integrated here over the hemisphere on a grid (the GPU importance-samples them).
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace versor::test {

inline constexpr float kPi = std::numbers::pi_v<float>;

struct GltfSurface {
  glm::vec3 base_color;
  float metallic;
  float roughness;  // perceptual; alpha = roughness^2
};

inline float ggx_d(float n_dot_h, float alpha) {
  const float a2 = alpha * alpha;
  const float d = n_dot_h * n_dot_h * (a2 - 1.0f) + 1.0f;
  return a2 / (kPi * d * d);
}

// Smith height-correlated G divided by 4 (n.l) (n.v): Appendix B's V.
inline float smith_v(float n_dot_l, float n_dot_v, float alpha) {
  const float a2 = alpha * alpha;
  const float gv = n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0f - a2) + a2);
  const float gl = n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0f - a2) + a2);
  return gv + gl > 0.0f ? 0.5f / (gv + gl) : 0.0f;
}

// Light reflected towards v from a punctual light of `radiance` along l (unit vectors).
inline glm::vec3 gltf_direct(const GltfSurface& s, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                             glm::vec3 radiance) {
  const float n_dot_l = glm::dot(n, l);
  if (n_dot_l <= 0.0f) return glm::vec3(0.0f);
  const float n_dot_v = std::max(glm::dot(n, v), 1e-4f);
  const glm::vec3 h = glm::normalize(l + v);
  const float alpha = s.roughness * s.roughness;
  const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), s.base_color, s.metallic);
  const glm::vec3 f =
      f0 + (1.0f - f0) * std::pow(std::clamp(1.0f - glm::dot(v, h), 0.0f, 1.0f), 5.0f);
  const glm::vec3 c_diff = glm::mix(s.base_color, glm::vec3(0.0f), s.metallic);
  const glm::vec3 diffuse = (1.0f - f) * c_diff / kPi;
  const glm::vec3 specular =
      f * ggx_d(std::max(glm::dot(n, h), 0.0f), alpha) * smith_v(n_dot_l, n_dot_v, alpha);
  return (diffuse + specular) * radiance * n_dot_l;
}

// KHR_materials_anisotropy's specular lobe, as its specification writes it: roughness along the
// unit tangent t raised to alpha_t = mix(alpha, 1, anisotropy^2), alpha across it (b = n x t);
// alpha is kept above 1e-3 as the renderer keeps it.
inline glm::vec3 gltf_direct_anisotropic(const GltfSurface& s, float anisotropy, glm::vec3 n,
                                         glm::vec3 t, glm::vec3 l, glm::vec3 v,
                                         glm::vec3 radiance) {
  const float n_dot_l = glm::dot(n, l);
  if (n_dot_l <= 0.0f) return glm::vec3(0.0f);
  const float n_dot_v = std::max(glm::dot(n, v), 1e-4f);
  const glm::vec3 b = glm::cross(n, t);
  const glm::vec3 h = glm::normalize(l + v);
  const float ab = std::max(s.roughness * s.roughness, 1e-3f);
  const float at = ab + (1.0f - ab) * anisotropy * anisotropy;
  // D: the anisotropic GGX distribution.
  const float a2 = at * ab;
  const glm::vec3 f(ab * glm::dot(t, h), at * glm::dot(b, h), a2 * std::max(glm::dot(n, h), 0.0f));
  const float w2 = a2 / glm::dot(f, f);
  const float d = a2 * w2 * w2 / kPi;
  // V: the anisotropic height-correlated visibility.
  const float gv =
      n_dot_l * glm::length(glm::vec3(at * glm::dot(t, v), ab * glm::dot(b, v), n_dot_v));
  const float gl =
      n_dot_v * glm::length(glm::vec3(at * glm::dot(t, l), ab * glm::dot(b, l), n_dot_l));
  const float vis = std::clamp(0.5f / (gv + gl), 0.0f, 1.0f);
  const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), s.base_color, s.metallic);
  const glm::vec3 fresnel =
      f0 + (1.0f - f0) * std::pow(std::clamp(1.0f - glm::dot(v, h), 0.0f, 1.0f), 5.0f);
  const glm::vec3 c_diff = glm::mix(s.base_color, glm::vec3(0.0f), s.metallic);
  return ((1.0f - fresnel) * c_diff / kPi + fresnel * d * vis) * radiance * n_dot_l;
}

// The split-sum scale A and bias B: the integrals over the hemisphere of D V (n.l) with the
// Fresnel weights (1 - Fc) and Fc, Fc = (1 - v.h)^5, for n.v and roughness; a midpoint grid in
// (theta, phi) around the normal.
inline glm::vec2 split_sum(float n_dot_v, float roughness, int theta_steps = 768,
                           int phi_steps = 384) {
  const float alpha = roughness * roughness;
  const glm::vec3 v(std::sqrt(1.0f - n_dot_v * n_dot_v), 0.0f, n_dot_v);
  double a = 0.0, b = 0.0;
  const double d_theta = 0.5 * kPi / theta_steps, d_phi = 2.0 * kPi / phi_steps;
  for (int i = 0; i < theta_steps; ++i) {
    const double theta = (i + 0.5) * d_theta;
    const float st = float(std::sin(theta)), ct = float(std::cos(theta));
    for (int j = 0; j < phi_steps; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const glm::vec3 l(st * float(std::cos(phi)), st * float(std::sin(phi)), ct);
      const glm::vec3 h = glm::normalize(l + v);
      const float fc = std::pow(std::clamp(1.0f - glm::dot(v, h), 0.0f, 1.0f), 5.0f);
      const double w = double(ggx_d(h.z, alpha) * smith_v(ct, n_dot_v, alpha) * ct) *
                       std::sin(theta) * d_theta * d_phi;
      a += (1.0 - fc) * w;
      b += fc * w;
    }
  }
  return glm::vec2(float(a), float(b));
}

// Light an environment of uniform `radiance` reflects towards v: irradiance pi * radiance on the
// diffuse lobe, the radiance itself on the specular one (split sum), times the occlusion.
inline glm::vec3 gltf_uniform_environment(const GltfSurface& s, glm::vec3 n, glm::vec3 v,
                                          glm::vec3 radiance, float occlusion = 1.0f) {
  const float n_dot_v = std::clamp(glm::dot(n, v), 1e-4f, 1.0f);
  const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), s.base_color, s.metallic);
  const glm::vec3 c_diff = glm::mix(s.base_color, glm::vec3(0.0f), s.metallic);
  const glm::vec2 ab = split_sum(n_dot_v, s.roughness);
  return occlusion * (c_diff * radiance + radiance * (f0 * ab.x + ab.y));
}

}  // namespace versor::test
