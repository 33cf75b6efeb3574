#include "versor/math/spatial.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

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

TEST(Spatial, DirectionsAndInversePointsMatchMatrix) {
  test::RandomMath random(14);
  for (int i = 0; i < 1000; ++i) {
    const Spatial s = random.spatial();
    const vec3 d = random.vector(3.0f);
    EXPECT_LT(glm::length(s.apply_direction(d) - glm::mat3_cast(s.rotation) * d), 1e-5f);
    const glm::mat4 inverse_matrix = glm::inverse(reference_matrix(s));
    EXPECT_LT(glm::length(s.apply_inverse_point(d) - transform_point(inverse_matrix, d)),
              1e-4f * (1.0f + glm::length(d)));
    EXPECT_LT(
        glm::length(s.apply_inverse_direction(d) - glm::transpose(glm::mat3_cast(s.rotation)) * d),
        1e-5f);
  }
}

TEST(Spatial, BatchFormsMatchSingleOperations) {
  test::RandomMath random(15);
  std::vector<Spatial> outer, inner;
  std::vector<vec3> points;
  for (int i = 0; i < 257; ++i) {  // not a multiple of any vector width
    outer.push_back(random.spatial());
    inner.push_back(random.spatial());
    points.push_back(random.vector(10.0f));
  }
  const Spatial s = random.spatial();
  std::vector<vec3> moved(points.size());
  apply_points(s, points, moved);
  for (size_t i = 0; i < points.size(); ++i) {
    const vec3 expected = transform_point(reference_matrix(s), points[i]);
    EXPECT_LT(glm::length(moved[i] - expected), 1e-4f * (1.0f + glm::length(expected)));
  }
  std::vector<vec3> in_place = points;
  apply_points(s, in_place, in_place);
  EXPECT_EQ(in_place, moved);

  std::vector<Spatial> combined(outer.size());
  combine_each(outer, inner, combined);
  for (size_t i = 0; i < outer.size(); ++i) {
    const Spatial single = combine(outer[i], inner[i]);
    EXPECT_LT(glm::length(
                  vec4(combined[i].rotation.x, combined[i].rotation.y, combined[i].rotation.z,
                       combined[i].rotation.w) -
                  vec4(single.rotation.x, single.rotation.y, single.rotation.z, single.rotation.w)),
              1e-6f);
    EXPECT_LT(glm::length(combined[i].position - single.position),
              1e-5f * (1.0f + glm::length(single.position)));
    EXPECT_EQ(combined[i].scale, single.scale);
  }
  combine_each(outer, inner, inner);  // in place
  for (size_t i = 0; i < outer.size(); ++i) EXPECT_EQ(inner[i].position, combined[i].position);
}

// combine() takes the exact product (no renormalization): a chain as deep as any hierarchy stays
// unit to float precision, a very long accumulation drifts slowly and renormalized() repairs it.
TEST(Spatial, LongChainsStayNearUnitAndRenormalize) {
  test::RandomMath random(16);
  Spatial deep;
  for (int i = 0; i < 64; ++i)
    deep = combine(Spatial{random.spatial().rotation, vec3(0), 1.0f}, deep);
  EXPECT_NEAR(glm::length(deep.rotation), 1.0f, 1e-5f);
  Spatial accumulated;
  for (int i = 0; i < 100000; ++i)
    accumulated = combine(Spatial{random.spatial().rotation, vec3(0), 1.0f}, accumulated);
  const float drift = std::abs(glm::length(accumulated.rotation) - 1.0f);
  EXPECT_LT(drift, 1e-4f);
  EXPECT_NEAR(glm::length(renormalized(accumulated).rotation), 1.0f, 1e-6f);
  std::printf("unit-length drift: 64 combinations %.2g, 100000 combinations %.2g\n",
              double(std::abs(glm::length(deep.rotation) - 1.0f)), double(drift));
}

}  // namespace
}  // namespace versor
