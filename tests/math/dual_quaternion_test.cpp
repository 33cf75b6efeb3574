#include "versor/math/dual_quaternion.h"

#include <gtest/gtest.h>

#include <array>

#include "random_math.h"

namespace versor {
namespace {

TEST(DualQuat, RoundTripsThroughSpatial) {
  test::RandomMath random(20);
  for (int i = 0; i < 1000; ++i) {
    const Spatial s = random.spatial();
    const DualQuat dq = dual_quat_from_spatial(s);
    const Spatial back = spatial_from_dual_quat(dq, s.scale);
    EXPECT_LT(glm::length(back.position - s.position), 1e-4f);
    EXPECT_LT(rotation_angle_between(back.rotation, s.rotation), 1e-4f);
    EXPECT_EQ(back.scale, s.scale);
  }
}

TEST(DualQuat, ApplyMatchesSpatialWithScaleAppliedFirst) {
  test::RandomMath random(21);
  for (int i = 0; i < 1000; ++i) {
    const Spatial s = random.spatial();
    const vec3 p = random.vector(10.0f);
    const vec3 expected = s.apply_point(p);
    EXPECT_LT(glm::length(apply(dual_quat_from_spatial(s), p * s.scale) - expected),
              1e-4f * (1.0f + glm::length(expected)));
  }
}

TEST(DualQuat, BlendOfOneTransformIsThatTransform) {
  test::RandomMath random(22);
  const Spatial s = random.spatial();
  const std::array transforms{dual_quat_from_spatial(s)};
  const std::array weights{1.0f};
  const vec3 p = random.vector(2.0f);
  EXPECT_LT(glm::length(apply(blend(transforms, weights), p) - apply(transforms[0], p)), 1e-4f);
}

TEST(DualQuat, BlendIsIndependentOfQuaternionSign) {
  // The antipodality fix: -q is the same rotation, and blending with it must not change anything.
  test::RandomMath random(23);
  for (int i = 0; i < 200; ++i) {
    const DualQuat a = dual_quat_from_spatial(random.spatial());
    const DualQuat b = dual_quat_from_spatial(random.spatial());
    const DualQuat b_negated{-b.real, -b.dual};
    const std::array weights{0.3f, 0.7f};
    const std::array plain{a, b};
    const std::array flipped{a, b_negated};
    const vec3 p = random.vector(3.0f);
    const vec3 expected = apply(blend(plain, weights), p);
    EXPECT_LT(glm::length(apply(blend(flipped, weights), p) - expected),
              1e-4f * (1.0f + glm::length(expected)));
  }
}

TEST(DualQuat, BlendOfTwoRotationsAboutOneAxisIsTheMiddleRotation) {
  // Two rotations about the same axis through a pivot: the blend is the half-way rotation about
  // that axis, and a point on the axis stays put (no collapse toward the pivot).
  const vec3 pivot(1, 2, 3);
  const auto about_pivot = [&](float angle) {
    const quat r = glm::angleAxis(angle, vec3(0, 0, 1));
    return dual_quat_from_spatial(Spatial{r, pivot - rotate(r, pivot), 1.0f});
  };
  const std::array transforms{about_pivot(0.0f), about_pivot(2.0f)};
  const std::array weights{0.5f, 0.5f};
  const DualQuat mid = blend(transforms, weights);
  const vec3 p = pivot + vec3(1, 0, 0);
  const DualQuat expected = about_pivot(1.0f);
  EXPECT_LT(glm::length(apply(mid, p) - apply(expected, p)), 1e-5f);
  EXPECT_NEAR(glm::length(apply(mid, p) - pivot), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace versor
