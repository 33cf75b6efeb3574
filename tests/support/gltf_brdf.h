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

// Calls f(l, h, n.l, solid angle) for the cells of a midpoint grid in (theta, phi) over the
// hemisphere around the normal +z, seen from v at n_dot_v (in the xz plane): the grid both
// integrals below take.
template <class Cell>
void for_each_hemisphere_cell(float n_dot_v, int theta_steps, int phi_steps, Cell&& f) {
  const glm::vec3 v(std::sqrt(1.0f - n_dot_v * n_dot_v), 0.0f, n_dot_v);
  const double d_theta = 0.5 * kPi / theta_steps, d_phi = 2.0 * kPi / phi_steps;
  for (int i = 0; i < theta_steps; ++i) {
    const double theta = (i + 0.5) * d_theta;
    const float st = float(std::sin(theta)), ct = float(std::cos(theta));
    for (int j = 0; j < phi_steps; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const glm::vec3 l(st * float(std::cos(phi)), st * float(std::sin(phi)), ct);
      f(l, glm::normalize(l + v), ct, std::sin(theta) * d_theta * d_phi);
    }
  }
}

// The split-sum scale A and bias B: the integrals over the hemisphere of D V (n.l) with the
// Fresnel weights (1 - Fc) and Fc, Fc = (1 - v.h)^5, for n.v and roughness; a midpoint grid in
// (theta, phi) around the normal.
inline glm::vec2 split_sum(float n_dot_v, float roughness, int theta_steps = 768,
                           int phi_steps = 384) {
  // A mirror's lobe is narrower than the grid: its limit, the Fresnel weights at v.h = n.v
  // (the GPU's table is sampled at its first row's centre, roughness 1/64, there).
  if (roughness < 0.02f) {
    const float fc = std::pow(1.0f - std::clamp(n_dot_v, 0.0f, 1.0f), 5.0f);
    return glm::vec2(1.0f - fc, fc);
  }
  const float alpha = roughness * roughness;
  const glm::vec3 v(std::sqrt(1.0f - n_dot_v * n_dot_v), 0.0f, n_dot_v);
  double a = 0.0, b = 0.0;
  for_each_hemisphere_cell(n_dot_v, theta_steps, phi_steps,
                           [&](glm::vec3, glm::vec3 h, float n_dot_l, double solid_angle) {
                             const float fc =
                                 std::pow(std::clamp(1.0f - glm::dot(v, h), 0.0f, 1.0f), 5.0f);
                             const double w =
                                 double(ggx_d(h.z, alpha) * smith_v(n_dot_l, n_dot_v, alpha) * n_dot_l) *
                                 solid_angle;
                             a += (1.0 - fc) * w;
                             b += fc * w;
                           });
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

// The layers of KHR_materials_ior and _specular, _clearcoat and _sheen, with the specifications'
// defaults (none of them present).
struct GltfLayers {
  float ior = 1.5f;
  float specular = 1.0f;           // specularFactor
  glm::vec3 specular_color{1.0f};  // specularColorFactor
  float clearcoat = 0.0f;
  float clearcoat_roughness = 0.0f;
  glm::vec3 sheen_color{0.0f};
  float sheen_roughness = 0.0f;
  float iridescence = 0.0f;             // KHR_materials_iridescence's factor
  float iridescence_ior = 1.3f;
  float iridescence_thickness = 400.0f;  // nanometres
};

// KHR_materials_iridescence's film reflectance (Belcour and Barla 2017, the specification's
// reference evaluation): two interfaces, the optical path difference's phase, the first two
// interference orders against the CIE sensitivities in Fourier space, to linear sRGB.
inline glm::vec3 thin_film_reflectance(float film_ior, float cos_theta, float thickness,
                                       glm::vec3 base_f0) {
  const auto f0_of = [](float t, float i) { return ((t - i) / (t + i)) * ((t - i) / (t + i)); };
  const auto schlick = [](float f0, float c) {
    return f0 + (1.0f - f0) * std::pow(std::clamp(1.0f - c, 0.0f, 1.0f), 5.0f);
  };
  const float t = std::clamp(thickness / 0.03f, 0.0f, 1.0f);
  const float ior = 1.0f + (film_ior - 1.0f) * t * t * (3.0f - 2.0f * t);
  const float cos2_sq = 1.0f - (1.0f - cos_theta * cos_theta) / (ior * ior);
  if (cos2_sq < 0.0f) return glm::vec3(1.0f);
  const float cos2 = std::sqrt(cos2_sq);
  const float r12 = schlick(f0_of(ior, 1.0f), cos_theta);
  const float t121 = 1.0f - r12;
  const float phi21 = ior < 1.0f ? 0.0f : kPi;
  const float opd = 2.0f * ior * thickness * cos2;
  glm::vec3 out;
  for (int c = 0; c < 3; ++c) {  // the m = 0 term
    const float s = std::sqrt(std::clamp(base_f0[c], 0.0f, 0.9999f));
    const float r23 = schlick(f0_of((1.0f + s) / (1.0f - s), ior), cos2);
    const float r123 = std::clamp(r12 * r23, 1e-5f, 0.9999f);
    out[c] = r12 + t121 * t121 * r23 / (1.0f - r123);
  }
  // The interference orders, per channel of the XYZ sensitivities (computed for all three and
  // taken to sRGB together, as the colour space conversion mixes them).
  glm::vec3 terms[2];
  for (int m = 1; m <= 2; ++m) {
    const float phase = 2.0f * kPi * float(m) * opd * 1.0e-9f;
    glm::vec3 xyz;
    const float val[3] = {5.4856e-13f, 4.4201e-13f, 5.2481e-13f};
    const float pos[3] = {1.6810e+06f, 1.7953e+06f, 2.2084e+06f};
    const float var[3] = {4.3278e+09f, 9.3046e+09f, 6.6121e+09f};
    glm::vec3 shift;
    for (int c = 0; c < 3; ++c) {
      const float s = std::sqrt(std::clamp(base_f0[c], 0.0f, 0.9999f));
      shift[c] = float(m) * (phi21 + ((1.0f + s) / (1.0f - s) < ior ? kPi : 0.0f));
    }
    for (int c = 0; c < 3; ++c)
      xyz[c] = val[c] * std::sqrt(2.0f * kPi * var[c]) * std::cos(pos[c] * phase + shift[c]) *
               std::exp(-phase * phase * var[c]);
    xyz.x += 9.7470e-14f * std::sqrt(2.0f * kPi * 4.5282e+09f) * std::cos(2.2399e+06f * phase + shift.x) *
             std::exp(-4.5282e+09f * phase * phase);
    xyz /= 1.0685e-7f;
    terms[m - 1] = glm::vec3(3.2404542f * xyz.x - 1.5371385f * xyz.y - 0.4985314f * xyz.z,
                             -0.9692660f * xyz.x + 1.8760108f * xyz.y + 0.0415560f * xyz.z,
                             0.0556434f * xyz.x - 0.2040259f * xyz.y + 1.0572252f * xyz.z);
  }
  for (int c = 0; c < 3; ++c) {
    const float s = std::sqrt(std::clamp(base_f0[c], 0.0f, 0.9999f));
    const float base_ior = (1.0f + s) / (1.0f - s);
    const float r23 = schlick(f0_of(base_ior, ior), cos2);
    const float r123 = std::clamp(r12 * r23, 1e-5f, 0.9999f);
    const float rs = t121 * t121 * r23 / (1.0f - r123);
    float cm = rs - t121;
    for (int m = 1; m <= 2; ++m) {
      cm *= std::sqrt(r123);
      out[c] += cm * 2.0f * terms[m - 1][c];
    }
  }
  return glm::max(out, glm::vec3(0.0f));
}

inline float max3(glm::vec3 c) { return std::max(c.x, std::max(c.y, c.z)); }

// KHR_materials_sheen: the Charlie distribution and the visibility with the specification's
// fitted Lambda.
inline float charlie_d(float n_dot_h, float roughness) {
  const float alpha = std::max(roughness * roughness, 1e-6f);
  const float sin2 = std::max(1.0f - n_dot_h * n_dot_h, 0.0f);
  return (2.0f + 1.0f / alpha) * std::pow(sin2, 0.5f / alpha) / (2.0f * kPi);
}

inline float sheen_lambda(float cos_theta, float alpha) {
  const auto fit = [alpha](float x) {
    const float t = (1.0f - alpha) * (1.0f - alpha);
    const auto lerp = [t](float a, float b) { return a + (b - a) * t; };
    return lerp(21.5473f, 25.3245f) / (1.0f + lerp(3.82987f, 3.32435f) * std::pow(x, lerp(0.19823f, 0.16801f))) +
           lerp(-1.97760f, -1.27393f) * x + lerp(-4.32054f, -4.85967f);
  };
  return std::abs(cos_theta) < 0.5f ? std::exp(fit(cos_theta))
                                    : std::exp(2.0f * fit(0.5f) - fit(1.0f - cos_theta));
}

inline float sheen_v(float n_dot_l, float n_dot_v, float roughness) {
  const float alpha = std::max(roughness * roughness, 1e-6f);
  return std::clamp(1.0f / ((1.0f + sheen_lambda(n_dot_v, alpha) + sheen_lambda(n_dot_l, alpha)) *
                            (4.0f * n_dot_v * n_dot_l)),
                    0.0f, 1.0f);
}

// The sheen lobe's directional albedo E(cos, roughness): its D V (n.l) integrated over the
// hemisphere (a midpoint grid in theta and phi).
inline float sheen_albedo(float n_dot_v, float roughness, int theta_steps = 384, int phi_steps = 192) {
  n_dot_v = std::clamp(n_dot_v, 1e-4f, 1.0f);
  double e = 0.0;
  for_each_hemisphere_cell(n_dot_v, theta_steps, phi_steps,
                           [&](glm::vec3, glm::vec3 h, float n_dot_l, double solid_angle) {
                             e += double(charlie_d(h.z, roughness) *
                                         sheen_v(n_dot_l, n_dot_v, roughness) * n_dot_l) *
                                  solid_angle;
                           });
  return float(e);
}

// The dielectric's F0: ((ior - 1) / (ior + 1))^2 times the specular colour, at most 1.
inline glm::vec3 dielectric_f0(const GltfLayers& layers) {
  const float r = (layers.ior - 1.0f) / (layers.ior + 1.0f);
  return glm::min(glm::vec3(r * r) * layers.specular_color, glm::vec3(1.0f));
}

// The clearcoat's Fresnel towards v about its normal nc (F0 0.04).
inline float coat_fresnel(glm::vec3 nc, glm::vec3 v) {
  return 0.04f + 0.96f * std::pow(std::clamp(1.0f - glm::dot(nc, v), 0.0f, 1.0f), 5.0f);
}

// The layered material's light from a punctual light: the base (metallic-roughness with the
// dielectric's F0 and specular weight), under the sheen (the base scaled by
// 1 - max(sheen colour) E at the eye and the light, whichever is less), under the clearcoat
// (everything below scaled by 1 - clearcoat Fc(nc.v), plus the coat's own GGX lobe with its
// Fresnel at v.h). nc: the clearcoat's unit normal.
inline glm::vec3 gltf_direct_layered(const GltfSurface& s, const GltfLayers& layers, glm::vec3 n,
                                     glm::vec3 nc, glm::vec3 l, glm::vec3 v, glm::vec3 radiance) {
  glm::vec3 light(0.0f);
  const float n_dot_l = glm::dot(n, l);
  const float n_dot_v = std::max(glm::dot(n, v), 1e-4f);
  if (n_dot_l > 0.0f) {
    const glm::vec3 h = glm::normalize(l + v);
    const float alpha = s.roughness * s.roughness;
    const float w = layers.specular;
    const glm::vec3 f0 = glm::mix(w * dielectric_f0(layers), s.base_color, s.metallic);
    const glm::vec3 f90 = glm::vec3(w + (1.0f - w) * s.metallic);
    const glm::vec3 f =
        f0 + (f90 - f0) * std::pow(std::clamp(1.0f - glm::dot(v, h), 0.0f, 1.0f), 5.0f);
    const glm::vec3 c_diff = glm::mix(s.base_color, glm::vec3(0.0f), s.metallic);
    // KHR_materials_iridescence: the specular Fresnel mixed towards the film's reflectance at the
    // eye, the diffuse lobe's towards its strongest channel.
    glm::vec3 f_specular = f, f_diffuse = f;
    if (layers.iridescence > 0.0f) {
      const glm::vec3 film = thin_film_reflectance(layers.iridescence_ior, n_dot_v,
                                                   layers.iridescence_thickness, f0);
      f_specular = glm::mix(f, film, layers.iridescence);
      f_diffuse = glm::mix(f, glm::vec3(max3(film)), layers.iridescence);
    }
    light = ((1.0f - f_diffuse) * c_diff / kPi +
             f_specular * ggx_d(std::max(glm::dot(n, h), 0.0f), alpha) * smith_v(n_dot_l, n_dot_v, alpha)) *
            n_dot_l;
    if (max3(layers.sheen_color) > 0.0f) {
      const float strongest = max3(layers.sheen_color);
      const float scaling =
          std::min(1.0f - strongest * sheen_albedo(n_dot_v, layers.sheen_roughness),
                   1.0f - strongest * sheen_albedo(n_dot_l, layers.sheen_roughness));
      light = light * scaling + layers.sheen_color *
                                    charlie_d(std::max(glm::dot(n, h), 0.0f), layers.sheen_roughness) *
                                    sheen_v(n_dot_l, n_dot_v, layers.sheen_roughness) * n_dot_l;
    }
  }
  if (layers.clearcoat > 0.0f) {
    light *= 1.0f - layers.clearcoat * coat_fresnel(nc, v);
    const float c_dot_l = glm::dot(nc, l);
    if (c_dot_l > 0.0f) {
      const glm::vec3 h = glm::normalize(l + v);
      const float alpha =
          std::max(layers.clearcoat_roughness * layers.clearcoat_roughness, 2e-3f);
      const float f =
          0.04f + 0.96f * std::pow(std::clamp(1.0f - glm::dot(v, h), 0.0f, 1.0f), 5.0f);
      light += glm::vec3(layers.clearcoat * f * ggx_d(std::max(glm::dot(nc, h), 0.0f), alpha) *
                         smith_v(c_dot_l, std::max(glm::dot(nc, v), 1e-4f), alpha) * c_dot_l);
    }
  }
  return light * radiance;
}

// The same layers lit by an environment of uniform `radiance`: the base as
// gltf_uniform_environment has it (with the dielectric's F0 and weight), the sheen's albedo
// E(n.v) taken from it and given back in the sheen colour, the coat's split sum about nc.
inline glm::vec3 gltf_uniform_environment_layered(const GltfSurface& s, const GltfLayers& layers,
                                                  glm::vec3 n, glm::vec3 nc, glm::vec3 v,
                                                  glm::vec3 radiance) {
  const float n_dot_v = std::clamp(glm::dot(n, v), 1e-4f, 1.0f);
  const float w = layers.specular;
  const glm::vec3 f0 = glm::mix(w * dielectric_f0(layers), s.base_color, s.metallic);
  const glm::vec3 f90 = glm::vec3(w + (1.0f - w) * s.metallic);
  const glm::vec3 c_diff = glm::mix(s.base_color, glm::vec3(0.0f), s.metallic);
  const glm::vec2 ab = split_sum(n_dot_v, s.roughness);
  const glm::vec3 f0_lit =
      layers.iridescence > 0.0f
          ? glm::mix(f0, thin_film_reflectance(layers.iridescence_ior, n_dot_v, layers.iridescence_thickness, f0),
                     layers.iridescence)
          : f0;
  glm::vec3 light = c_diff * radiance + radiance * (f0_lit * ab.x + f90 * ab.y);
  if (max3(layers.sheen_color) > 0.0f) {
    const float e = sheen_albedo(n_dot_v, layers.sheen_roughness);
    light = light * (1.0f - max3(layers.sheen_color) * e) + layers.sheen_color * radiance * e;
  }
  if (layers.clearcoat > 0.0f) {
    const glm::vec2 c = split_sum(std::clamp(glm::dot(nc, v), 1e-4f, 1.0f), layers.clearcoat_roughness);
    light = light * (1.0f - layers.clearcoat * coat_fresnel(nc, v)) +
            layers.clearcoat * radiance * (0.04f * c.x + c.y);
  }
  return light;
}

}  // namespace versor::test
