// How much of a picture a scene covers: the share of pixels that differ from the clear colour.
// Two agreeing pictures prove nothing when both are blank; agreement tests require coverage too.
#pragma once

#include <cmath>
#include <cstdlib>

#include "versor/gpu/image_file.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::test {

inline double covered_fraction(const gpu::RgbaImage& image) {
  const auto srgb = [](float linear) {
    const float s =
        linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
    return int(std::lround(s * 255.0f));
  };
  const int clear[3] = {srgb(render::kBackground.r), srgb(render::kBackground.g),
                        srgb(render::kBackground.b)};
  size_t covered = 0;
  for (size_t p = 0; p + 3 < image.pixels.size(); p += 4) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(int(image.pixels[p + size_t(c)]) - clear[c]) > 5) {
        ++covered;
        break;
      }
    }
  }
  return image.pixels.empty() ? 0.0 : double(covered) / double(image.pixels.size() / 4);
}

// Framed models fill far more than this; a blank or nearly blank picture does not.
inline constexpr double kMinimumCoverage = 0.02;

}  // namespace versor::test
