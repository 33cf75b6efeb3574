#include "versor/math/quaternion_packing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "random_math.h"

namespace versor {
namespace {

float angle_degrees(const vec3& a, const vec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

TEST(QuaternionPacking, RoundTripErrorOfRandomFramesIsMeasuredAndSmall) {
  test::RandomMath random(60);
  float worst_normal = 0.0f, worst_tangent = 0.0f, worst_rotation = 0.0f;
  for (int i = 0; i < 200000; ++i) {
    const TangentFrame frame{random.rotation(), random.sign()};
    const TangentFrame back = unpack_frame_32(pack_frame_32(frame));
    ASSERT_EQ(back.handedness, frame.handedness);
    worst_normal = std::max(worst_normal, angle_degrees(back.normal(), frame.normal()));
    worst_tangent = std::max(worst_tangent, angle_degrees(back.tangent(), frame.tangent()));
    worst_rotation = std::max(worst_rotation,
                              glm::degrees(rotation_angle_between(back.rotation, frame.rotation)));
  }
  std::printf(
      "32-bit frame (smallest three 10:10:9 + index + handedness): max normal %.3f, tangent %.3f, "
      "rotation %.3f degrees\n",
      double(worst_normal), double(worst_tangent), double(worst_rotation));
  // Half a quantization step of the 9-bit component is sqrt(2) / 1022 in quaternion units; the
  // rebuilt largest component can double the error, and the rotation angle is twice the 4D
  // angle: up to about 0.32 degrees, which is what 200,000 random frames reach (0.319).
  EXPECT_LT(worst_rotation, 0.35f);
  EXPECT_LT(worst_normal, 0.35f);
  EXPECT_GT(worst_normal, 0.01f);  // it is a lossy encoding
}

TEST(QuaternionPacking, SignOfTheQuaternionDoesNotMatter) {
  test::RandomMath random(61);
  for (int i = 0; i < 1000; ++i) {
    const quat q = random.rotation();
    EXPECT_EQ(pack_frame_32(TangentFrame{q, 1.0f}), pack_frame_32(TangentFrame{-q, 1.0f}));
  }
}

TEST(QuaternionPacking, ExactFramesSurvive) {
  for (const quat q : {quat(1, 0, 0, 0), quat(0, 1, 0, 0), quat(0, 0, 0, 1),
                       glm::angleAxis(1.0f, vec3(0, 1, 0))}) {
    const TangentFrame back = unpack_frame_32(pack_frame_32(TangentFrame{q, -1.0f}));
    EXPECT_LT(rotation_angle_between(back.rotation, q), 0.006f);
    EXPECT_EQ(back.handedness, -1.0f);
  }
}

}  // namespace
}  // namespace versor
