#include "image_metric.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace versor::image_metric {

namespace {

uint32_t pixel_difference(const uint8_t* a, const uint8_t* b) {
  uint32_t d = 0;
  for (int c = 0; c < 4; ++c)
    d = std::max<uint32_t>(d, static_cast<uint32_t>(std::abs(int(a[c]) - int(b[c]))));
  return d;
}

}  // namespace

std::string Comparison::summary(const Tolerance& tolerance) const {
  char text[256];
  if (!same_size) {
    std::snprintf(text, sizeof(text), "FAIL the images differ in size");
    return text;
  }
  std::snprintf(
      text, sizeof(text),
      "%s max %u/255, mean %.3f/255, %llu of %llu pixels (%.3f%%) over %u/255 (limit %.3f%%)",
      passed ? "PASS" : "FAIL", max_difference, mean_difference,
      static_cast<unsigned long long>(failing_pixels),
      static_cast<unsigned long long>(uint64_t(width) * height), failing_fraction * 100.0,
      tolerance.channel_tolerance, tolerance.max_failing_fraction * 100.0);
  return text;
}

Comparison compare(const gpu::RgbaImage& expected, const gpu::RgbaImage& actual,
                   const Tolerance& tolerance) {
  Comparison result;
  result.width = actual.width;
  result.height = actual.height;
  result.same_size = expected.width == actual.width && expected.height == actual.height;
  if (!result.same_size || actual.width == 0 || actual.height == 0) return result;
  uint64_t total = 0;
  for (uint32_t y = 0; y < actual.height; ++y) {
    for (uint32_t x = 0; x < actual.width; ++x) {
      const uint8_t* e = expected.pixel(x, y);
      const uint8_t* a = actual.pixel(x, y);
      const uint32_t d = pixel_difference(e, a);
      for (int c = 0; c < 4; ++c) total += static_cast<uint64_t>(std::abs(int(e[c]) - int(a[c])));
      result.max_difference = std::max(result.max_difference, d);
      if (d > tolerance.channel_tolerance) ++result.failing_pixels;
    }
  }
  const double pixels = double(actual.width) * actual.height;
  result.mean_difference = double(total) / (pixels * 4.0);
  result.failing_fraction = double(result.failing_pixels) / pixels;
  result.passed = result.failing_fraction <= tolerance.max_failing_fraction;
  return result;
}

gpu::RgbaImage difference_image(const gpu::RgbaImage& expected, const gpu::RgbaImage& actual,
                                const Tolerance& tolerance) {
  gpu::RgbaImage out;
  out.width = actual.width;
  out.height = actual.height;
  out.pixels.assign(size_t(out.width) * out.height * 4, 255);
  const bool same_size = expected.width == actual.width && expected.height == actual.height;
  for (uint32_t y = 0; y < out.height; ++y) {
    for (uint32_t x = 0; x < out.width; ++x) {
      uint8_t* o = out.pixel(x, y);
      if (!same_size) {
        o[0] = 255, o[1] = 0, o[2] = 0;
        continue;
      }
      const uint8_t* e = expected.pixel(x, y);
      const uint32_t d = pixel_difference(e, actual.pixel(x, y));
      const auto dim = [](uint8_t v) { return static_cast<uint8_t>(v / 4); };
      const auto bright = [](uint32_t v) {
        return static_cast<uint8_t>(std::min<uint32_t>(255, 128 + v * 4));
      };
      if (d == 0) {
        o[0] = dim(e[0]), o[1] = dim(e[1]), o[2] = dim(e[2]);
      } else if (d <= tolerance.channel_tolerance) {
        o[0] = 200, o[1] = 200, o[2] = 0;
      } else {
        o[0] = bright(d), o[1] = 0, o[2] = 0;
      }
    }
  }
  return out;
}

}  // namespace versor::image_metric
