#include "image_metric.h"

#include <gtest/gtest.h>

namespace versor::image_metric {
namespace {

gpu::RgbaImage flat(uint32_t w, uint32_t h, uint8_t value) {
  gpu::RgbaImage image;
  image.width = w;
  image.height = h;
  image.pixels.assign(size_t(w) * h * 4, value);
  return image;
}

// compare(a, b) under the default tolerance, expected to pass or not (`passes`) with a largest
// channel difference of `max_difference`; the comparison, for what else a test checks of it.
Comparison expect_compared(const gpu::RgbaImage& a, const gpu::RgbaImage& b, bool passes,
                           uint32_t max_difference) {
  const Comparison c = compare(a, b, Tolerance{});
  EXPECT_EQ(c.passed, passes);
  EXPECT_EQ(c.max_difference, max_difference);
  return c;
}

TEST(ImageMetric, IdenticalImagesPass) {
  const auto a = flat(100, 100, 128);
  const Comparison c = expect_compared(a, a, true, 0u);
  EXPECT_EQ(c.failing_pixels, 0u);
}

TEST(ImageMetric, SmallDifferencesEverywhereStayWithinTolerance) {
  const auto a = flat(100, 100, 128);
  const auto b = flat(100, 100, 133);  // 5/255 on every channel
  const Comparison c = expect_compared(a, b, true, 5u);
  EXPECT_DOUBLE_EQ(c.mean_difference, 5.0);
}

TEST(ImageMetric, FailsOnceMoreThanTheAllowedShareOfPixelsIsOff) {
  const auto a = flat(100, 100, 128);  // 10,000 pixels: 0.1% is 10
  auto b = a;
  for (uint32_t x = 0; x < 10; ++x) b.pixel(x, 0)[1] = 200;
  EXPECT_TRUE(compare(a, b, Tolerance{}).passed);
  b.pixel(10, 0)[2] = 0;  // the eleventh
  const Comparison c = expect_compared(a, b, false, 128u);
  EXPECT_EQ(c.failing_pixels, 11u);
}

TEST(ImageMetric, DifferentSizesFailAndTheDiffImageShowsIt) {
  const auto a = flat(10, 10, 0);
  const auto b = flat(12, 10, 0);
  EXPECT_FALSE(compare(a, b, Tolerance{}).passed);
  EXPECT_FALSE(compare(a, b, Tolerance{}).same_size);
  const auto d = difference_image(a, b, Tolerance{});
  EXPECT_EQ(d.width, 12u);
  EXPECT_EQ(d.pixel(0, 0)[0], 255);
}

TEST(ImageMetric, DiffImageMarksFailingPixelsRed) {
  const auto a = flat(4, 4, 100);
  auto b = a;
  b.pixel(1, 2)[0] = 180;
  b.pixel(3, 3)[0] = 103;
  const auto d = difference_image(a, b, Tolerance{});
  EXPECT_GT(d.pixel(1, 2)[0], 200);
  EXPECT_EQ(d.pixel(1, 2)[1], 0);
  EXPECT_EQ(d.pixel(3, 3)[0], 200);  // within tolerance: yellow
  EXPECT_EQ(d.pixel(3, 3)[1], 200);
  EXPECT_EQ(d.pixel(0, 0)[0], 25);  // equal: dimmed
}

}  // namespace
}  // namespace versor::image_metric
