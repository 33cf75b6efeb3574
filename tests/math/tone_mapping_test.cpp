// The tone curves against values worked out by hand from their definitions (Khronos PBR Neutral,
// Narkowicz's ACES fit) and the properties a display curve must have.
#include "versor/math/tone_mapping.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

namespace versor {
namespace {

void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "channel " << c;
}

TEST(ToneMapping, NeutralKeepsBaseColoursLessItsOffsetBelowTheCompression) {
  // The darkest channel is at least 0.08: every channel less 0.04, nothing compressed (peak 0.46).
  expect_near(pbr_neutral(glm::vec3(0.5f, 0.3f, 0.2f)), glm::vec3(0.46f, 0.26f, 0.16f));
  // Darkest 0.05: the offset is 0.05 - 6.25 * 0.05^2 = 0.034375.
  expect_near(pbr_neutral(glm::vec3(0.05f, 0.5f, 0.5f)),
              glm::vec3(0.015625f, 0.465625f, 0.465625f));
  expect_near(pbr_neutral(glm::vec3(0.0f)), glm::vec3(0.0f));
}

TEST(ToneMapping, NeutralCompressesThePeakAndDesaturatesTowardWhite) {
  // Grey 1: peak 0.96 after the offset; new peak 1 - 0.24^2 / (0.96 + 0.24 - 0.76) = 0.869091;
  // a grey stays grey.
  expect_near(pbr_neutral(glm::vec3(1.0f)), glm::vec3(1.0f - 0.0576f / 0.44f));
  // Red 4 with some green: the peak goes below 1, the other channels rise toward it.
  const glm::vec3 bright = pbr_neutral(glm::vec3(4.0f, 1.0f, 0.1f));
  EXPECT_LT(bright.r, 1.0f);
  EXPECT_GT(bright.r, 0.95f);
  EXPECT_GT(bright.b / bright.r, 0.06f / 3.96f) << "desaturated toward white";
  // Monotonic in brightness, bounded by 1.
  float last = 0.0f;
  for (float x = 0.0f; x < 100.0f; x = x * 1.25f + 0.01f) {
    const float y = pbr_neutral(glm::vec3(x)).r;
    EXPECT_GE(y, last) << x;
    EXPECT_LT(y, 1.0f) << x;
    last = y;
  }
}

TEST(ToneMapping, AcesFitMatchesItsRationalCurve) {
  expect_near(aces_fitted(glm::vec3(0.0f)), glm::vec3(0.0f));
  // x = 1: (2.51 + 0.03) / (2.43 + 0.59 + 0.14) = 2.54 / 3.16.
  expect_near(aces_fitted(glm::vec3(1.0f)), glm::vec3(2.54f / 3.16f));
  // x = 0.18 (mid grey): 0.18 * 0.4818 / (0.18 * 1.0274 + 0.14).
  expect_near(aces_fitted(glm::vec3(0.18f)),
              glm::vec3(0.18f * 0.4818f / (0.18f * 1.0274f + 0.14f)));
  expect_near(aces_fitted(glm::vec3(1000.0f)), glm::vec3(1.0f));
}

TEST(ToneMapping, ExposureScalesBeforeTheCurveAndLinearClamps) {
  expect_near(tone_map(glm::vec3(0.2f, 0.4f, 0.8f), 1.0f, ToneMapping::linear),
              glm::vec3(0.4f, 0.8f, 1.0f));
  expect_near(tone_map(glm::vec3(0.2f, 0.4f, 0.8f), -1.0f, ToneMapping::linear),
              glm::vec3(0.1f, 0.2f, 0.4f));
  expect_near(tone_map(glm::vec3(0.5f), 1.0f, ToneMapping::neutral), pbr_neutral(glm::vec3(1.0f)));
  expect_near(tone_map(glm::vec3(0.5f), 2.0f, ToneMapping::aces), aces_fitted(glm::vec3(2.0f)));
}

// The inverses undo the curves: colours spread over the range each curve maps below its clip
// (dark, mid, saturated, bright enough to be compressed and desaturated) come back within 1e-4
// relative, at three exposures.
TEST(ToneMapping, InversesUndoTheCurves) {
  const glm::vec3 colors[] = {{0.01f, 0.02f, 0.005f}, {0.07f, 0.3f, 0.5f}, {0.9f, 0.2f, 0.05f},
                              {1.5f, 1.2f, 0.4f},     {3.0f, 2.9f, 2.7f},  {0.5f, 0.5f, 0.5f}};
  for (ToneMapping curve : {ToneMapping::neutral, ToneMapping::aces, ToneMapping::linear}) {
    for (float ev : {-1.0f, 0.0f, 1.5f}) {
      for (glm::vec3 c : colors) {
        const glm::vec3 mapped = tone_map(c, ev, curve);
        if (glm::any(glm::greaterThanEqual(mapped, glm::vec3(1.0f))))
          continue;  // clipped (linear above 1, ACES above about 7.2): nothing to undo
        const glm::vec3 back = inverse_tone_map(mapped, ev, curve);
        for (int i = 0; i < 3; ++i)
          EXPECT_NEAR(back[i], c[i], 1e-4f * std::max(1.0f, c[i]) + 2e-5f)
              << to_string(curve) << " ev " << ev << " channel " << i << " of " << c.x << ","
              << c.y << "," << c.z;
      }
    }
  }
}

TEST(ToneMapping, NamesRoundTrip) {
  for (ToneMapping curve : kToneMappings)
    EXPECT_EQ(tone_mapping_from_name(to_string(curve)), curve);
  EXPECT_FALSE(tone_mapping_from_name("filmic"));
}

}  // namespace
}  // namespace versor
