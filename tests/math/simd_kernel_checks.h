// The Float4 kernels (spatial_kernels.h) against GLM's scalar quaternion and matrix code, written
// once and compiled twice: with the machine's SIMD (simd_kernels_test.cpp) and with the portable
// four-float form (simd_kernels_portable_test.cpp), so that both are checked on every machine.
// The including file defines VERSOR_KERNEL_SUITE.
#pragma once

#include <gtest/gtest.h>

#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "versor/math/spatial_kernels.h"

namespace {

using namespace versor::simd;

glm::vec4 lanes(Float4 v) {
  glm::vec4 out;
  store(&out.x, v);
  return out;
}
Float4 from(const glm::quat& q) {
  return set(q.x, q.y, q.z, q.w);
}
Float4 from(const glm::vec3& v, float w = 0.0f) {
  return set(v.x, v.y, v.z, w);
}
glm::quat random_quat(std::mt19937& random) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  return glm::normalize(glm::quat(n(random), n(random), n(random), n(random)));
}
glm::vec3 random_vec(std::mt19937& random) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  return glm::vec3(n(random), n(random), n(random));
}
void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance) {
  EXPECT_LT(glm::length(actual - expected), tolerance)
      << actual.x << " " << actual.y << " " << actual.z << " against " << expected.x << " "
      << expected.y << " " << expected.z;
}

TEST(VERSOR_KERNEL_SUITE, LaneOperations) {
  const Float4 a = set(1.0f, -2.0f, 3.0f, -4.0f);
  EXPECT_EQ(lanes(shuffle<3, 0, 2, 1>(a)), glm::vec4(-4, 1, 3, -2));
  EXPECT_EQ(lanes(splat_lane<2>(a)), glm::vec4(3));
  EXPECT_EQ(lanes(negate_lanes<1, 0, 0, 1>(a)), glm::vec4(-1, -2, 3, 4));
  EXPECT_EQ(lanes(with_w(a, splat(9.0f))), glm::vec4(1, -2, 3, 9));
  EXPECT_EQ(lanes(xyz_only(a)), glm::vec4(1, -2, 3, 0));
  EXPECT_EQ(lanes(horizontal_sum(a)), glm::vec4(-2));
  EXPECT_EQ(lanes(copy_sign_of(splat(2.0f), a)), glm::vec4(2, -2, 2, -2));
  EXPECT_EQ(lane0(a), 1.0f);
  // load3 and store3 touch exactly three floats.
  float memory[5] = {5, 6, 7, 8, 9};
  EXPECT_EQ(lanes(load3(memory + 1)), glm::vec4(6, 7, 8, 0));
  store3(memory + 1, a);
  EXPECT_EQ(memory[0], 5.0f);
  EXPECT_EQ(memory[4], 9.0f);
  EXPECT_EQ(glm::vec3(memory[1], memory[2], memory[3]), glm::vec3(1, -2, 3));
  for (float x : {1e-6f, 0.25f, 1.0f, 3.0f, 1e6f}) {
    EXPECT_NEAR(lane0(reciprocal_sqrt(splat(x))) * std::sqrt(x), 1.0f, 5e-7f) << x;
  }
}

TEST(VERSOR_KERNEL_SUITE, QuaternionAndRotationMatchGlm) {
  std::mt19937 random(11);
  for (int i = 0; i < 200; ++i) {
    const glm::quat a = random_quat(random), b = random_quat(random);
    const glm::vec4 product = lanes(quat_product(from(a), from(b)));
    const glm::quat expected = a * b;
    EXPECT_LT(glm::length(product - glm::vec4(expected.x, expected.y, expected.z, expected.w)),
              1e-6f);
    const glm::vec3 v = random_vec(random);
    expect_near(glm::vec3(lanes(rotate_direct(from(a), from(v)))), a * v, 2e-6f * glm::length(v));
    const glm::mat3 m = glm::mat3_cast(a);
    const Columns c = rotation_columns(from(a));
    expect_near(glm::vec3(lanes(c.x)), m[0], 1e-6f);
    expect_near(glm::vec3(lanes(c.y)), m[1], 1e-6f);
    expect_near(glm::vec3(lanes(c.z)), m[2], 1e-6f);
    expect_near(glm::vec3(lanes(apply_columns(c, &v.x, from(glm::vec3(1, 2, 3))))),
                m * v + glm::vec3(1, 2, 3), 2e-6f * (glm::length(v) + 4.0f));
    const glm::quat conj = glm::conjugate(a);
    EXPECT_EQ(lanes(conjugate(from(a))), glm::vec4(conj.x, conj.y, conj.z, conj.w));
  }
}

TEST(VERSOR_KERNEL_SUITE, SpatialCombinationsMatchGlm) {
  std::mt19937 random(12);
  for (int i = 0; i < 200; ++i) {
    const glm::quat qa = random_quat(random), qb = random_quat(random);
    const glm::vec3 pa = random_vec(random), pb = random_vec(random);
    const float sa = 0.5f + float(i % 7) * 0.25f, sb = 2.0f - float(i % 5) * 0.3f;
    const SpatialRegisters outer{from(qa), from(pa, sa)}, inner{from(qb), from(pb, sb)};
    const glm::quat q = qa * qb;
    const glm::vec3 p = qa * (pb * sa) + pa;
    for (const SpatialRegisters& r :
         {combine_expanded(outer, inner), combine_direct(outer, inner)}) {
      EXPECT_LT(glm::length(lanes(r.rotation) - glm::vec4(q.x, q.y, q.z, q.w)), 1e-6f);
      expect_near(glm::vec3(lanes(r.position_scale)), p, 1e-5f * (glm::length(p) + 1.0f));
      EXPECT_FLOAT_EQ(lanes(r.position_scale).w, sa * sb);
    }
  }
}

TEST(VERSOR_KERNEL_SUITE, DualQuaternionTranslationMatchesGlm) {
  std::mt19937 random(13);
  for (int i = 0; i < 200; ++i) {
    const glm::quat r = random_quat(random);
    const glm::vec3 t = random_vec(random);
    const glm::quat dual = 0.5f * (glm::quat(0.0f, t.x, t.y, t.z) * r);
    expect_near(glm::vec3(lanes(dual_quat_translation(from(r), from(dual)))), t,
                2e-6f * (glm::length(t) + 1.0f));
    EXPECT_EQ(lanes(dual_quat_translation(from(r), from(dual))).w, 0.0f);
  }
}

}  // namespace
