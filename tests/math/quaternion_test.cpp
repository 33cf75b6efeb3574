#include "versor/math/quaternion.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "random_math.h"
#include "versor/error.h"

namespace versor {
namespace {

constexpr float kDegrees = 180.0f / glm::pi<float>();

TEST(QuaternionConvention, GlmConstructorIsWxyzAndStorageIsXyzw) {
  const quat q(1.0f, 2.0f, 3.0f, 4.0f);  // w, x, y, z
  EXPECT_EQ(q.w, 1.0f);
  EXPECT_EQ(q.x, 2.0f);
  EXPECT_EQ(q.y, 3.0f);
  EXPECT_EQ(q.z, 4.0f);
  // Storage order: x, y, z, w, the order of a GLSL vec4 with the scalar in .w.
  const float* raw = &q[0];
  EXPECT_EQ(raw[0], 2.0f);
  EXPECT_EQ(raw[1], 3.0f);
  EXPECT_EQ(raw[2], 4.0f);
  EXPECT_EQ(raw[3], 1.0f);
  EXPECT_EQ(to_vec4(q), vec4(2.0f, 3.0f, 4.0f, 1.0f));
  EXPECT_EQ(from_vec4(vec4(2.0f, 3.0f, 4.0f, 1.0f)), q);
}

TEST(QuaternionConvention, RotationIsRightHanded) {
  // A quarter turn about +z takes +x to +y.
  const quat q = glm::angleAxis(glm::half_pi<float>(), vec3(0, 0, 1));
  const vec3 r = rotate(q, vec3(1, 0, 0));
  EXPECT_NEAR(r.x, 0.0f, 1e-6f);
  EXPECT_NEAR(r.y, 1.0f, 1e-6f);
  EXPECT_NEAR(r.z, 0.0f, 1e-6f);
}

TEST(Quaternion, RotateMatchesGlmMatrix) {
  test::RandomMath random(1);
  for (int i = 0; i < 1000; ++i) {
    const quat q = random.rotation();
    const vec3 v = random.vector(5.0f);
    const vec3 expected = glm::mat3_cast(q) * v;
    const vec3 actual = rotate(q, v);
    EXPECT_LT(glm::length(actual - expected), 1e-5f) << "sample " << i;
  }
}

TEST(Quaternion, SlerpMatchesGlmAndHasConstantVelocity) {
  test::RandomMath random(2);
  for (int i = 0; i < 200; ++i) {
    const quat a = random.rotation();
    const quat b = random.rotation();
    const float total = angle_4d(a, glm::dot(a, b) < 0 ? -b : b);
    for (float t : {0.0f, 0.25f, 0.5f, 0.9f, 1.0f}) {
      const quat s = slerp(a, b, t);
      EXPECT_NEAR(glm::length(s), 1.0f, 1e-5f);
      EXPECT_LT(rotation_angle_between(s, glm::slerp(a, b, t)), 1e-3f);
      EXPECT_NEAR(angle_4d(a, s), t * total, 2e-4f);
    }
  }
}

TEST(Quaternion, NlerpAndSlerpTakeTheShorterArc) {
  const quat a = glm::angleAxis(0.1f, vec3(0, 0, 1));
  const quat b = -glm::angleAxis(0.3f, vec3(0, 0, 1));  // same orientation as +angleAxis(0.3)
  const quat expected = glm::angleAxis(0.2f, vec3(0, 0, 1));
  EXPECT_LT(rotation_angle_between(nlerp(a, b, 0.5f), expected), 1e-5f);
  EXPECT_LT(rotation_angle_between(slerp(a, b, 0.5f), expected), 1e-5f);
}

// Chapter section 2.4.3: "the error is just four degrees for a 90-degree angle" between the
// quaternions as 4D vectors. Measure the largest 4D angle between nlerp and slerp over t.
TEST(Quaternion, NlerpErrorAgainstSlerpAtNinetyDegreesIn4D) {
  const quat a(1.0f, 0.0f, 0.0f, 0.0f);
  const quat b(0.0f, 1.0f, 0.0f, 0.0f);  // 90 degrees from a in 4D, a half turn about x
  ASSERT_NEAR(angle_4d(a, b) * kDegrees, 90.0f, 1e-4f);
  float max_error = 0.0f;
  for (int i = 0; i <= 10000; ++i) {
    const float t = static_cast<float>(i) / 10000.0f;
    max_error = std::max(max_error, angle_4d(nlerp(a, b, t), slerp(a, b, t)));
  }
  const float max_error_degrees = max_error * kDegrees;
  RecordProperty("nlerp_max_error_4d_degrees", std::to_string(max_error_degrees));
  std::printf("nlerp vs slerp, 90 degrees apart in 4D: max error %.4f degrees (4D angle)\n",
              max_error_degrees);
  // Independent oracle: for orthogonal a, b, nlerp(t) sits at 4D angle atan(t / (1 - t)) from a
  // and slerp(t) at t * 90 degrees. The difference peaks where d/dt atan(t / (1 - t)) = pi / 2,
  // i.e. t = (1 - sqrt(4 / pi - 1)) / 2 (and symmetrically), giving about 4.07 degrees.
  const double t_peak = (1.0 - std::sqrt(4.0 / M_PI - 1.0)) / 2.0;
  const double analytic = (t_peak * 90.0) - std::atan(t_peak / (1.0 - t_peak)) * 180.0 / M_PI;
  EXPECT_NEAR(max_error_degrees, analytic, 0.01);
  EXPECT_NEAR(max_error_degrees, 4.0f, 0.1f);  // the chapter's "four degrees"
}

TEST(Quaternion, ShortestArcTakesFromToTo) {
  test::RandomMath random(3);
  for (int i = 0; i < 1000; ++i) {
    const vec3 from = random.unit_vector();
    const vec3 to = random.unit_vector();
    const quat q = shortest_arc(from, to);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-5f);
    EXPECT_LT(glm::length(rotate(q, from) - to), 1e-4f);
    // Smallest rotation: its angle equals the angle between the vectors.
    const float expected = std::acos(glm::clamp(glm::dot(from, to), -1.0f, 1.0f));
    EXPECT_NEAR(rotation_angle_between(q, quat(1, 0, 0, 0)), expected, 1e-3f);
  }
}

TEST(Quaternion, ShortestArcHandlesOppositeAndEqualVectors) {
  for (const vec3 v :
       {vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, -1), glm::normalize(vec3(1, 2, 3))}) {
    EXPECT_LT(glm::length(rotate(shortest_arc(v, -v), v) + v), 1e-5f);
    EXPECT_LT(glm::length(rotate(shortest_arc(v, v), v) - v), 1e-6f);
  }
}

TEST(Quaternion, ShortestArcRejectsDegenerateInput) {
  EXPECT_THROW(shortest_arc(vec3(0.0f), vec3(1, 0, 0)), Error);
  EXPECT_THROW(shortest_arc(vec3(1, 0, 0), vec3(NAN, 0, 0)), Error);
  EXPECT_THROW(shortest_arc(vec3(INFINITY, 0, 0), vec3(1, 0, 0)), Error);
}

}  // namespace
}  // namespace versor
