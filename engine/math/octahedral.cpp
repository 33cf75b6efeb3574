#include "versor/math/octahedral.h"

#include <algorithm>
#include <cmath>

namespace versor {

namespace {

constexpr float kScale = 32767.0f;

float sign_not_zero(float x) {
  return x < 0.0f ? -1.0f : 1.0f;
}

// The point of the square that direction v folds to.
vec2 fold(const vec3& v) {
  const vec2 p = vec2(v.x, v.y) / (std::abs(v.x) + std::abs(v.y) + std::abs(v.z));
  if (v.z >= 0.0f) return p;
  return vec2((1.0f - std::abs(p.y)) * sign_not_zero(p.x),
              (1.0f - std::abs(p.x)) * sign_not_zero(p.y));
}

uint32_t pack(int u, int v) {
  return uint32_t(uint16_t(int16_t(u))) | uint32_t(uint16_t(int16_t(v))) << 16;
}

}  // namespace

vec3 decode_octahedral(uint32_t code) {
  const float x = float(int16_t(uint16_t(code & 0xffffu))) / kScale;
  const float y = float(int16_t(uint16_t(code >> 16))) / kScale;
  vec3 v(x, y, 1.0f - std::abs(x) - std::abs(y));
  if (v.z < 0.0f) {
    v.x = (1.0f - std::abs(y)) * sign_not_zero(x);
    v.y = (1.0f - std::abs(x)) * sign_not_zero(y);
  }
  return glm::normalize(v);
}

uint32_t encode_octahedral(const vec3& v) {
  const vec2 p = glm::clamp(fold(v), vec2(-1.0f), vec2(1.0f)) * kScale;
  // The nearest code first: a decoded direction comes back to it exactly.
  const uint32_t nearest = pack(int(std::lround(p.x)), int(std::lround(p.y)));
  if (decode_octahedral(nearest) == v) return nearest;
  // Compared in double: in float, 1 - dot cannot tell apart directions this close.
  const glm::dvec3 unit = glm::normalize(glm::dvec3(v));
  const auto closeness = [&](uint32_t code) {
    return glm::dot(glm::dvec3(decode_octahedral(code)), unit);
  };
  uint32_t best = nearest;
  double best_dot = closeness(nearest);
  for (const float u : {std::floor(p.x), std::ceil(p.x)}) {
    for (const float w : {std::floor(p.y), std::ceil(p.y)}) {
      const uint32_t code = pack(int(u), int(w));
      const double d = closeness(code);
      if (d > best_dot) {
        best_dot = d;
        best = code;
      }
    }
  }
  return best;
}

}  // namespace versor
