// The tolerant image metric of Versor's golden-image tests (tests/golden/README.md).
//
// Two images of the same size are compared pixel by pixel. A pixel's difference is the largest
// absolute difference over its R, G, B and A bytes. A pixel fails when its difference exceeds
// `channel_tolerance`; the comparison passes when at most `max_failing_fraction` of the pixels
// fail. The defaults (5/255, 0.1%) are those Filament's renderdiff uses on Mesa's software
// drivers: they absorb rounding differences between CPUs and LLVM versions but not a moved edge,
// a wrong normal or a flipped handedness.
#pragma once

#include <cstdint>
#include <string>

#include "versor/gpu/image_file.h"

namespace versor::image_metric {

struct Tolerance {
  uint32_t channel_tolerance = 5;  // 0..255
  double max_failing_fraction = 0.001;
};

struct Comparison {
  bool same_size = false;
  uint32_t width = 0, height = 0;
  uint32_t max_difference = 0;   // 0..255
  double mean_difference = 0.0;  // mean over all channels, 0..255
  uint64_t failing_pixels = 0;
  double failing_fraction = 0.0;
  bool passed = false;

  // One line: "PASS max 3/255, mean 0.012/255, 0 of 76800 pixels (0.000%) over 5/255 (limit
  // 0.100%)".
  std::string summary(const Tolerance& tolerance) const;
};

Comparison compare(const gpu::RgbaImage& expected, const gpu::RgbaImage& actual,
                   const Tolerance& tolerance);

// A picture of the differences: the expected image dimmed to a quarter, pixels that differ within
// tolerance in yellow and failing pixels in red, brighter for larger differences. For images of
// different sizes, the size of `actual`, all red.
gpu::RgbaImage difference_image(const gpu::RgbaImage& expected, const gpu::RgbaImage& actual,
                                const Tolerance& tolerance);

}  // namespace versor::image_metric
