#include "versor/math/perspective.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace versor {
namespace {

vec3 ndc(const vec4& clip) {
  return vec3(clip) / clip.w;
}

TEST(Perspective, ReverseZMapsNearToOneAndFarTowardZero) {
  const Perspective p{glm::radians(60.0f), 16.0f / 9.0f, 0.1f};
  EXPECT_NEAR(ndc(p.project(vec3(0, 0, -0.1f))).z, 1.0f, 1e-6f);
  EXPECT_NEAR(ndc(p.project(vec3(0, 0, -1000.0f))).z, 1e-4f, 1e-7f);
  EXPECT_GT(ndc(p.project(vec3(0, 0, -1.0f))).z, ndc(p.project(vec3(0, 0, -2.0f))).z);
}

TEST(Perspective, EdgesOfTheFieldOfViewLandOnTheClipBorders) {
  const float fov = glm::radians(50.0f), aspect = 1.5f;
  const Perspective p{fov, aspect, 0.05f};
  const float z = -3.0f, half_h = 3.0f * std::tan(fov / 2);
  // Vulkan clip space: +y up in camera space is -y in NDC (top of the image).
  EXPECT_NEAR(ndc(p.project(vec3(0, half_h, z))).y, -1.0f, 1e-5f);
  EXPECT_NEAR(ndc(p.project(vec3(half_h * aspect, 0, z))).x, 1.0f, 1e-5f);
}

TEST(Perspective, MatchesAGlmReverseZInfiniteMatrixWithYFlipped) {
  // Independent oracle: GLM's [0, 1]-depth perspective with a far plane far enough to act as
  // infinite, reversed and y-flipped.
  const float fov = glm::radians(70.0f), aspect = 0.75f, near = 0.2f;
  const Perspective p{fov, aspect, near};
  glm::mat4 m = glm::perspectiveRH_ZO(fov, aspect, near, 1e7f);
  // Reverse-Z: depth' = 1 - depth, i.e. z_clip' = w_clip - z_clip.
  glm::mat4 reverse(1.0f);
  reverse[2][2] = -1.0f;
  reverse[3][2] = 1.0f;  // column 3, row 2: z' = -z + w
  glm::mat4 flip_y(1.0f);
  flip_y[1][1] = -1.0f;
  m = flip_y * reverse * m;
  for (const vec3 v :
       {vec3(0.3f, -0.2f, -1.0f), vec3(-2.0f, 1.0f, -5.0f), vec3(0.0f, 0.0f, -0.5f)}) {
    const vec3 expected = ndc(m * vec4(v, 1.0f));
    const vec3 actual = ndc(p.project(v));
    EXPECT_LT(glm::length(expected - actual), 1e-5f);
  }
}

}  // namespace
}  // namespace versor
