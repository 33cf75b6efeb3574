#include "versor/math/tone_mapping.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace versor {

const char* to_string(ToneMapping curve) {
  switch (curve) {
    case ToneMapping::linear:
      return "linear";
    case ToneMapping::neutral:
      return "neutral";
    case ToneMapping::aces:
      return "aces";
  }
  return "linear";
}

std::optional<ToneMapping> tone_mapping_from_name(std::string_view name) {
  for (ToneMapping curve : kToneMappings)
    if (name == to_string(curve)) return curve;
  return std::nullopt;
}

glm::vec3 pbr_neutral(glm::vec3 color) {
  constexpr float kStartCompression = 0.8f - 0.04f;
  constexpr float kDesaturation = 0.15f;
  const float x = std::min({color.r, color.g, color.b});
  const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
  color -= offset;
  const float peak = std::max({color.r, color.g, color.b});
  if (peak < kStartCompression) return color;
  constexpr float d = 1.0f - kStartCompression;
  const float new_peak = 1.0f - d * d / (peak + d - kStartCompression);
  color *= new_peak / peak;
  const float g = 1.0f - 1.0f / (kDesaturation * (peak - new_peak) + 1.0f);
  return glm::mix(color, glm::vec3(new_peak), g);
}

glm::vec3 aces_fitted(glm::vec3 color) {
  const glm::vec3 mapped =
      color * (2.51f * color + 0.03f) / (color * (2.43f * color + 0.59f) + 0.14f);
  return glm::clamp(mapped, 0.0f, 1.0f);
}

glm::vec3 tone_map(glm::vec3 color, float exposure_ev, ToneMapping curve) {
  color *= std::exp2(exposure_ev);
  switch (curve) {
    case ToneMapping::neutral:
      return pbr_neutral(color);
    case ToneMapping::aces:
      return aces_fitted(color);
    case ToneMapping::linear:
      break;
  }
  return glm::clamp(color, 0.0f, 1.0f);
}

glm::vec3 inverse_pbr_neutral(glm::vec3 c) {
  constexpr float start_compression = 0.8f - 0.04f, desaturation = 0.15f;
  constexpr float d = 1.0f - start_compression;
  glm::vec3 color = c;
  float new_peak = std::max(c.r, std::max(c.g, c.b));
  if (new_peak >= start_compression) {
    // The peak before compression, then the desaturation undone, then the compression.
    new_peak = std::min(new_peak, 1.0f - 1e-4f);
    const float peak = d * d / (1.0f - new_peak) - d + start_compression;
    const float g = 1.0f - 1.0f / (desaturation * (peak - new_peak) + 1.0f);
    color = (c - g * new_peak) / (1.0f - g) * (peak / new_peak);
  }
  // The offset: 0.04 where the darkest channel was at least 0.08 (and so is at least 0.04 now),
  // else x - 6.25 x^2 of that channel's x, which left it at 6.25 x^2.
  const float m = std::min(color.r, std::min(color.g, color.b));
  const float x = std::sqrt(std::max(m, 0.0f)) / 2.5f;
  return color + (m >= 0.04f ? 0.04f : x - std::max(m, 0.0f));
}

glm::vec3 inverse_aces_fitted(glm::vec3 mapped) {
  glm::vec3 x;
  for (int i = 0; i < 3; ++i) {
    // c (2.43 x^2 + 0.59 x + 0.14) = 2.51 x^2 + 0.03 x, solved for its root x >= 0.
    const float c = std::clamp(mapped[i], 0.0f, 1.0f);
    const float a = 2.43f * c - 2.51f, b = 0.59f * c - 0.03f, k = 0.14f * c;
    x[i] = (-b - std::sqrt(b * b - 4.0f * a * k)) / (2.0f * a);
  }
  return x;
}

glm::vec3 inverse_tone_map(glm::vec3 mapped, float exposure_ev, ToneMapping curve) {
  glm::vec3 color = glm::clamp(mapped, 0.0f, 1.0f);
  switch (curve) {
    case ToneMapping::neutral:
      color = inverse_pbr_neutral(color);
      break;
    case ToneMapping::aces:
      color = inverse_aces_fitted(color);
      break;
    case ToneMapping::linear:
      break;
  }
  return color / std::exp2(exposure_ev);
}

}  // namespace versor
