#include "versor/math/spatial.h"

#include <gtest/gtest.h>

#include "random_math.h"

namespace versor {
namespace {

vec3 transform_point(const glm::mat4& m, const vec3& p) {
  return vec3(m * vec4(p, 1.0f));
}

// The matrix built independently by GLM from the same rotation, translation and scale.
glm::mat4 reference_matrix(const Spatial& s) {
  return glm::translate(glm::mat4(1.0f), s.position) * glm::mat4_cast(s.rotation) *
         glm::scale(glm::mat4(1.0f), vec3(s.scale));
}

TEST(Spatial, ApplyPointMatchesMatrix) {
  test::RandomMath random(10);
  for (int i = 0; i < 1000; ++i) {
    const Spatial s = random.spatial();
    const vec3 p = random.vector(10.0f);
    EXPECT_LT(glm::length(s.apply_point(p) - transform_point(reference_matrix(s), p)), 1e-4f);
    EXPECT_LT(glm::length(s.apply_vector(p) - vec3(reference_matrix(s) * vec4(p, 0.0f))), 1e-4f);
  }
}

TEST(Spatial, CombineMatchesMatrixProduct) {
  test::RandomMath random(11);
  for (int i = 0; i < 1000; ++i) {
    const Spatial outer = random.spatial();
    const Spatial inner = random.spatial();
    const Spatial combined = combine(outer, inner);
    const glm::mat4 product = reference_matrix(outer) * reference_matrix(inner);
    const vec3 p = random.vector(10.0f);
    const vec3 expected = transform_point(product, p);
    EXPECT_LT(glm::length(combined.apply_point(p) - expected),
              1e-4f * (1.0f + glm::length(expected)));
    EXPECT_NEAR(combined.scale, outer.scale * inner.scale, 1e-5f);
    EXPECT_NEAR(glm::length(combined.rotation), 1.0f, 1e-6f);
  }
}

TEST(Spatial, CombineIsAssociative) {
  test::RandomMath random(12);
  for (int i = 0; i < 200; ++i) {
    const Spatial a = random.spatial(), b = random.spatial(), c = random.spatial();
    const vec3 p = random.vector(5.0f);
    const vec3 left = combine(combine(a, b), c).apply_point(p);
    const vec3 right = combine(a, combine(b, c)).apply_point(p);
    EXPECT_LT(glm::length(left - right), 1e-3f * (1.0f + glm::length(left)));
  }
}

TEST(Spatial, InverseUndoesApplyAndMatchesMatrixInverse) {
  test::RandomMath random(13);
  for (int i = 0; i < 1000; ++i) {
    const Spatial s = random.spatial();
    const Spatial inv = inverse(s);
    const vec3 p = random.vector(10.0f);
    EXPECT_LT(glm::length(inv.apply_point(s.apply_point(p)) - p), 1e-4f);
    EXPECT_LT(glm::length(s.apply_inverse_point(s.apply_point(p)) - p), 1e-4f);
    EXPECT_LT(
        glm::length(inv.apply_point(p) - transform_point(glm::inverse(reference_matrix(s)), p)),
        1e-4f);
    const Spatial identity = combine(s, inv);
    EXPECT_LT(glm::length(identity.position), 1e-4f);
    EXPECT_NEAR(identity.scale, 1.0f, 1e-5f);
    EXPECT_LT(rotation_angle_between(identity.rotation, quat(1, 0, 0, 0)), 1e-3f);
  }
}

TEST(Spatial, ToMat4AgreesWithApplyPoint) {
  test::RandomMath random(14);
  const Spatial s = random.spatial();
  const vec3 p = random.vector(3.0f);
  EXPECT_LT(glm::length(transform_point(to_mat4(s), p) - s.apply_point(p)), 1e-4f);
}

TEST(Spatial, InterpolateHitsEndpointsAndMidpoint) {
  const Spatial a{glm::angleAxis(0.0f, vec3(0, 1, 0)), vec3(0, 0, 0), 1.0f};
  const Spatial b{glm::angleAxis(1.0f, vec3(0, 1, 0)), vec3(2, 4, 6), 3.0f};
  const Spatial mid = interpolate(a, b, 0.5f);
  EXPECT_LT(rotation_angle_between(mid.rotation, glm::angleAxis(0.5f, vec3(0, 1, 0))), 1e-5f);
  EXPECT_LT(glm::length(mid.position - vec3(1, 2, 3)), 1e-6f);
  EXPECT_FLOAT_EQ(mid.scale, 2.0f);
  EXPECT_LT(rotation_angle_between(interpolate(a, b, 1.0f).rotation, b.rotation), 1e-5f);
}

}  // namespace
}  // namespace versor
