#include "versor/math/compact_frame.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "random_math.h"

namespace versor {
namespace {

struct WorstError {
  double normal = 0.0, tangent = 0.0;
  void add(const FrameAngleError& e) {
    normal = std::max(normal, e.normal_degrees);
    tangent = std::max(tangent, e.tangent_degrees);
  }
};

// The compact stream's accuracy goal: 0.15 degrees on the normal and on the tangent. Plain
// rounding of 10-bit smallest-three components cannot reach it (published: 0.205 degrees on the
// normal); trying the neighbouring codes can (published: 0.148).
TEST(CompactFrame, MillionRandomFramesStayWithinTheAccuracyGoal) {
  test::RandomMath random(150);
  WorstError searched, rounded;
  for (int i = 0; i < 1000000; ++i) {
    const quat q = random.rotation();
    searched.add(frame_angle_error(q, decode_compact_frame(encode_compact_frame(q))));
    rounded.add(frame_angle_error(q, decode_compact_frame(encode_compact_frame_rounded(q))));
  }
  std::printf(
      "compact frame, 1,000,000 random frames: max normal %.4f, tangent %.4f degrees with the "
      "search; %.4f, %.4f rounded\n",
      searched.normal, searched.tangent, rounded.normal, rounded.tangent);
  EXPECT_LE(searched.normal, 0.15);
  EXPECT_LE(searched.tangent, 0.15);
  // Rounding alone is measurably worse: the search is what meets the goal.
  EXPECT_GT(std::max(rounded.normal, rounded.tangent), 0.17);
}

TEST(CompactFrame, KeepsTheQuaternionSignThatHemispherePreprocessingChose) {
  test::RandomMath random(151);
  for (int i = 0; i < 100000; ++i) {
    const quat q = random.rotation();
    for (const quat signed_q : {q, -q}) {
      const CompactFrame code = encode_compact_frame(signed_q);
      const quat back = decode_compact_frame(code);
      ASSERT_GT(glm::dot(back, signed_q), 0.999f) << "sign lost for quaternion " << i;
      // Both signs share the 32 bits; only the sign bit tells them apart.
      ASSERT_EQ(code.bits, encode_compact_frame(-signed_q).bits);
      ASSERT_NE(code.negated, encode_compact_frame(-signed_q).negated);
    }
  }
}

TEST(CompactFrame, DecodesToUnitQuaternions) {
  test::RandomMath random(152);
  for (int i = 0; i < 100000; ++i) {
    const quat back = decode_compact_frame(encode_compact_frame(random.rotation()));
    ASSERT_NEAR(glm::length(back), 1.0f, 2e-6f);
  }
}

TEST(CompactFrame, AxisAlignedFramesSurviveWithTheirSign) {
  for (const quat q :
       {quat(1, 0, 0, 0), quat(0, 1, 0, 0), quat(0, 0, 1, 0), quat(0, 0, 0, 1), quat(-1, 0, 0, 0),
        quat(0, 0, 0, -1), glm::normalize(quat(1, 1, 0, 0)), glm::normalize(quat(-1, 1, 1, 1))}) {
    const quat back = decode_compact_frame(encode_compact_frame(q));
    const FrameAngleError e = frame_angle_error(q, back);
    EXPECT_LT(std::max(e.normal_degrees, e.tangent_degrees), 0.15);
    EXPECT_GT(glm::dot(back, q), 0.9999f);
  }
}

TEST(CompactFrame, LayoutPutsTheDroppedIndexInTheTopTwoBits) {
  // w is the largest component of the identity: index 3, the three kept components at code 511.5
  // rounded (x = y = z = 0 sits between codes 511 and 512).
  const CompactFrame identity = encode_compact_frame_rounded(quat(1, 0, 0, 0));
  EXPECT_EQ(identity.bits >> 30, 3u);
  EXPECT_FALSE(identity.negated);
  EXPECT_EQ(encode_compact_frame_rounded(quat(0, 0, -1, 0)).bits >> 30, 1u);  // y dropped
  EXPECT_TRUE(encode_compact_frame_rounded(quat(0, 0, -1, 0)).negated);
}

}  // namespace
}  // namespace versor
