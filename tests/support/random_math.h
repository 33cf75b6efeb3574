// Seeded random inputs for the math tests: every run sees the same values.
#pragma once

#include <random>

#include "versor/math/quaternion.h"
#include "versor/math/spatial.h"

namespace versor::test {

class RandomMath {
 public:
  explicit RandomMath(uint32_t seed) : engine_(seed) {}

  float uniform(float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(engine_);
  }

  vec3 vector(float extent) {
    return vec3(uniform(-extent, extent), uniform(-extent, extent), uniform(-extent, extent));
  }

  vec3 unit_vector() {
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (;;) {
      const vec3 v(normal(engine_), normal(engine_), normal(engine_));
      if (glm::length(v) > 1e-3f) return glm::normalize(v);
    }
  }

  // Uniform on the unit 3-sphere (a normalized 4D Gaussian).
  quat rotation() {
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (;;) {
      const quat q(normal(engine_), normal(engine_), normal(engine_), normal(engine_));
      if (glm::length(q) > 1e-3f) return glm::normalize(q);
    }
  }

  Spatial spatial() { return Spatial{rotation(), vector(10.0f), uniform(0.25f, 4.0f)}; }

  float sign() { return uniform(0.0f, 1.0f) < 0.5f ? -1.0f : 1.0f; }

  std::mt19937& engine() { return engine_; }

 private:
  std::mt19937 engine_;
};

}  // namespace versor::test
