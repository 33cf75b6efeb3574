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

}  // namespace versor
