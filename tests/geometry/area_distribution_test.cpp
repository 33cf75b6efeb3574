// The area distribution's picks against its weights, exactly: with weights 1, 0, 3, NaN, -2 and
// 4, the 2^32 possible random numbers split 1 : 3 : 4 among the three texels with an area, at
// the boundaries the cumulative table states, and the others are never picked.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shared/random.h"
#include "versor/geometry/area_distribution.h"

namespace versor {
namespace {

TEST(AreaDistribution, PicksInProportionToAreaAndNeverAnUncoveredTexel) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float areas[] = {1.0f, 0.0f, 3.0f, nan, -2.0f, 4.0f};
  const AreaDistribution d = area_distribution(areas);
  ASSERT_EQ(d.texels, (std::vector<uint32_t>{0, 2, 5}));
  EXPECT_DOUBLE_EQ(d.total_area, 8.0);
  ASSERT_EQ(d.cumulative, (std::vector<uint32_t>{1u << 29, 1u << 31, 0xFFFFFFFFu}));
  EXPECT_EQ(pick_texel(d, 0u), 0u);
  EXPECT_EQ(pick_texel(d, (1u << 29) - 1u), 0u);
  EXPECT_EQ(pick_texel(d, 1u << 29), 1u);
  EXPECT_EQ(pick_texel(d, (1u << 31) - 1u), 1u);
  EXPECT_EQ(pick_texel(d, 1u << 31), 2u);
  EXPECT_EQ(pick_texel(d, 0xFFFFFFFFu), 2u);
}

TEST(AreaDistribution, NoAreaMeansNothingToPick) {
  const float areas[] = {0.0f, -1.0f};
  EXPECT_TRUE(area_distribution(areas).texels.empty());
}

// The shared random numbers: reproducible, spread over [0, 1) with the right mean, and different
// for different seeds and items.
TEST(SharedRandom, DrawsAreReproducibleAndSpread) {
  using shader::random_bits;
  using shader::random_unit;
  EXPECT_EQ(random_bits(7, 3, 0), random_bits(7, 3, 0));
  EXPECT_NE(random_bits(7, 3, 0), random_bits(8, 3, 0));
  EXPECT_NE(random_bits(7, 3, 0), random_bits(7, 4, 0));
  EXPECT_NE(random_bits(7, 3, 0), random_bits(7, 3, 1));
  double sum = 0.0;
  uint32_t low = 0;
  constexpr uint32_t n = 1000000;
  for (uint32_t i = 0; i < n; ++i) {
    const float u = random_unit(random_bits(1, i, 0));
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    sum += u;
    low += u < 0.1f;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.002);
  EXPECT_NEAR(double(low) / n, 0.1, 0.002);
}

}  // namespace
}  // namespace versor
