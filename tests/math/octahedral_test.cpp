#include "versor/math/octahedral.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "random_math.h"

namespace versor {
namespace {

double angle_degrees(const vec3& a, const vec3& b) {
  const glm::dvec3 x(a), y(b);
  return glm::degrees(std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)));
}

// 16 bits per coordinate put the worst direction below a hundredth of a degree off: far inside
// anything the reference pipeline's pictures could show.
TEST(Octahedral, MillionRandomDirectionsStayWithinAHundredthOfADegree) {
  test::RandomMath random(160);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    const vec3 v = random.unit_vector();
    worst = std::max(worst, angle_degrees(v, decode_octahedral(encode_octahedral(v))));
  }
  std::printf("octahedral snorm16, 1,000,000 random directions: max %.5f degrees\n", worst);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(worst, 0.0);  // 32 bits cannot hold every float direction
}

// The axes, the octants' corners and the folded half (z < 0) all come back where they were.
TEST(Octahedral, AxesAndFoldedHalfDecodeToTheirDirections) {
  for (const vec3 v :
       {vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1),
        glm::normalize(vec3(1, 1, 1)), glm::normalize(vec3(-1, 1, -1)),
        glm::normalize(vec3(1, -1, -1)), glm::normalize(vec3(-1, -1, -1))}) {
    EXPECT_LT(angle_degrees(v, decode_octahedral(encode_octahedral(v))), 0.01)
        << v.x << " " << v.y << " " << v.z;
  }
  EXPECT_EQ(decode_octahedral(encode_octahedral(vec3(0, 0, -1))), vec3(0, 0, -1));
  EXPECT_EQ(decode_octahedral(encode_octahedral(vec3(0, 0, 1))), vec3(0, 0, 1));
}

TEST(Octahedral, LengthDoesNotMatter) {
  test::RandomMath random(161);
  for (int i = 0; i < 10000; ++i) {
    const vec3 v = random.unit_vector();
    ASSERT_EQ(encode_octahedral(v * 3.0f), encode_octahedral(v * 1.5f));
    ASSERT_LT(angle_degrees(v, decode_octahedral(encode_octahedral(v * 0.25f))), 0.01);
  }
}

// A file read back and written again must not drift: a decoded direction encodes to a code of
// the same direction (on the square's edges two codes stand for one direction).
TEST(Octahedral, DecodedDirectionsEncodeBackToThemselves) {
  test::RandomMath random(162);
  for (int i = 0; i < 200000; ++i) {
    const vec3 once = decode_octahedral(encode_octahedral(random.unit_vector()));
    ASSERT_EQ(decode_octahedral(encode_octahedral(once)), once) << i;
  }
}

}  // namespace
}  // namespace versor
