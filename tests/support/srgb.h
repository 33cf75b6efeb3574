// The sRGB encoding of a linear value, as the 8-bit sRGB targets store it (0 to 255, not
// rounded): what the tests with analytic colours compare pixels against.
#pragma once

#include <algorithm>
#include <cmath>

namespace versor::test {

inline float srgb_255(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return 255.0f * (c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f);
}

}  // namespace versor::test
