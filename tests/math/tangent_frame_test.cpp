#include "versor/math/tangent_frame.h"

#include <gtest/gtest.h>

#include "random_math.h"
#include "versor/error.h"

namespace versor {
namespace {

// A random orthonormal basis with B = h * (N x T), so that det(T, B, N) = h.
TangentBasis random_basis(test::RandomMath& random, float h) {
  const vec3 n = random.unit_vector();
  for (;;) {
    // Reject nearly parallel draws: their cross product would carry float error into the input.
    const vec3 c = glm::cross(n, random.unit_vector());
    if (glm::length(c) < 0.1f) continue;
    const vec3 t = glm::normalize(c);
    return TangentBasis{t, h * glm::cross(n, t), n};
  }
}

void expect_near(const vec3& actual, const vec3& expected, float tolerance) {
  EXPECT_LT(glm::length(actual - expected), tolerance)
      << "actual (" << actual.x << ", " << actual.y << ", " << actual.z << ")";
}

TEST(TangentFrame, HandednessIsTheDeterminant) {
  // Equation 2.1 on the two handed versions of the standard basis.
  EXPECT_EQ(tangent_frame_from_basis(vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)).handedness, 1.0f);
  EXPECT_EQ(tangent_frame_from_basis(vec3(1, 0, 0), vec3(0, -1, 0), vec3(0, 0, 1)).handedness,
            -1.0f);
  EXPECT_EQ(tangent_frame_from_basis(vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)).handedness,
            -1.0f);
}

TEST(TangentFrame, RoundTripsRandomBasesOfBothHandednesses) {
  test::RandomMath random(30);
  int left_handed = 0;
  for (int i = 0; i < 10000; ++i) {
    const float h = random.sign();
    const TangentBasis basis = random_basis(random, h);
    const TangentFrame frame =
        tangent_frame_from_basis(basis.tangent, basis.bitangent, basis.normal);
    ASSERT_EQ(frame.handedness, h);
    EXPECT_NEAR(glm::length(frame.rotation), 1.0f, 1e-6f);
    const TangentBasis back = basis_from_tangent_frame(frame);
    expect_near(back.tangent, basis.tangent, 2e-6f);
    expect_near(back.bitangent, basis.bitangent, 2e-6f);
    expect_near(back.normal, basis.normal, 2e-6f);
    left_handed += h < 0.0f;
  }
  EXPECT_GT(left_handed, 4000);  // both handednesses were really exercised
}

TEST(TangentFrame, ToTangentIsDotProductsWithTheBasis) {
  // Step 6 of Algorithm 2.1, checked against the definition M v = (T.v, B.v, N.v).
  test::RandomMath random(31);
  for (int i = 0; i < 2000; ++i) {
    const TangentBasis basis = random_basis(random, random.sign());
    const TangentFrame frame =
        tangent_frame_from_basis(basis.tangent, basis.bitangent, basis.normal);
    const vec3 v = random.vector(4.0f);
    const vec3 expected(glm::dot(basis.tangent, v), glm::dot(basis.bitangent, v),
                        glm::dot(basis.normal, v));
    expect_near(frame.to_tangent(v), expected, 1e-5f);
    expect_near(frame.from_tangent(frame.to_tangent(v)), v, 1e-5f);
  }
}

TEST(TangentFrame, MatchesTheChaptersExporterCode) {
  // Section 2.3's Blender snippet: bitangent = N x T * h; tangent = bitangent x N; the quaternion
  // of the matrix with rows (tangent, bitangent, normal). Our Q must rotate like that matrix.
  test::RandomMath random(32);
  for (int i = 0; i < 1000; ++i) {
    const float h = random.sign();
    const vec3 n = random.unit_vector();
    const vec3 raw_tangent = random.unit_vector();
    const vec3 bitangent = glm::cross(n, glm::normalize(raw_tangent)) * h;
    if (glm::length(bitangent) < 0.1f) continue;  // tangent nearly parallel to the normal
    const vec3 b = glm::normalize(bitangent);
    const vec3 t = glm::cross(b, n);
    const glm::mat3 rows_tbn = glm::transpose(glm::mat3(t, b, n));
    const TangentFrame frame = tangent_frame_from_normal_tangent(n, raw_tangent, h);
    const vec3 v = random.vector(2.0f);
    expect_near(rotate(frame.rotation, v), rows_tbn * v, 1e-5f);
  }
}

TEST(TangentFrame, OrthogonalizesKeepingTheNormalExact) {
  const vec3 n = glm::normalize(vec3(0.2f, 0.3f, 1.0f));
  const TangentFrame frame = tangent_frame_from_normal_tangent(n, vec3(1, 0.4f, 0.2f), -1.0f);
  expect_near(frame.normal(), n, 1e-6f);
  EXPECT_NEAR(glm::dot(frame.tangent(), n), 0.0f, 1e-6f);
  EXPECT_EQ(frame.handedness, -1.0f);
  expect_near(frame.bitangent(), -glm::cross(n, frame.tangent()), 1e-6f);
}

TEST(TangentFrame, FromNormalAloneIsOrthonormalAndContinuous) {
  test::RandomMath random(33);
  for (int i = 0; i < 2000; ++i) {
    const vec3 n = random.unit_vector();
    const TangentFrame frame = tangent_frame_from_normal(n);
    expect_near(frame.normal(), n, 1e-5f);
    EXPECT_NEAR(glm::dot(frame.tangent(), n), 0.0f, 1e-5f);
    EXPECT_EQ(frame.handedness, 1.0f);
  }
  // The poles, where naive constructions divide by zero.
  expect_near(tangent_frame_from_normal(vec3(0, 0, 1)).normal(), vec3(0, 0, 1), 1e-6f);
  expect_near(tangent_frame_from_normal(vec3(0, 0, -1)).normal(), vec3(0, 0, -1), 1e-6f);
}

TEST(TangentFrame, FromNormalAloneChangesLittleBetweenNearbyNormals) {
  test::RandomMath random(34);
  for (int i = 0; i < 2000; ++i) {
    const vec3 n = random.unit_vector();
    if (n.z < -0.99f) continue;  // the singular point -z
    const vec3 m = glm::normalize(n + 1e-3f * random.unit_vector());
    const float angle = rotation_angle_between(tangent_frame_from_normal(n).rotation,
                                               tangent_frame_from_normal(m).rotation);
    EXPECT_LT(angle, 0.02f) << "normal (" << n.x << ", " << n.y << ", " << n.z << ")";
  }
}

TEST(TangentFrame, DegenerateInputThrowsWithTheProblemNamed) {
  const auto message_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  const vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  EXPECT_NE(message_of([&] {
              tangent_frame_from_basis(x, y, vec3(0.0f));
            }).find("normal has zero length"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              tangent_frame_from_basis(vec3(NAN, 0, 0), y, z);
            }).find("tangent is not finite"),
            std::string::npos);
  EXPECT_NE(message_of([&] { tangent_frame_from_basis(z, y, z); }).find("parallel"),
            std::string::npos);
  EXPECT_NE(message_of([&] { tangent_frame_from_basis(x, x, z); }).find("handedness undefined"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              tangent_frame_from_basis(x, vec3(0.0f), z);
            }).find("bitangent has zero length"),
            std::string::npos);
  EXPECT_THROW(tangent_frame_from_normal_tangent(z, x, 0.0f), Error);
  EXPECT_THROW(tangent_frame_from_normal_tangent(z, x, NAN), Error);
  EXPECT_THROW(tangent_frame_from_normal(vec3(0.0f)), Error);
  EXPECT_THROW(tangent_frame_from_normal(vec3(INFINITY, 0, 0)), Error);
}

// The analytic oracle: the turned frame's normal is the given tangent-space normal taken to object
// space by the original frame; the handedness stays; the frame stays orthonormal.
TEST(TangentFrameWithNormal, TurnsTheNormalOntoTheNormalMapNormal) {
  test::RandomMath random(11);
  float worst = 0.0f;
  for (int i = 0; i < 20000; ++i) {
    const TangentFrame frame{random.rotation(), i % 2 ? 1.0f : -1.0f};
    vec3 n = random.unit_vector();
    if (i % 3 != 0) n.z = std::abs(n.z);  // mostly above the surface, as normal maps are
    const TangentFrame turned = with_normal(frame, n);
    EXPECT_EQ(turned.handedness, frame.handedness);
    const vec3 expected = frame.from_tangent(n);
    worst = std::max(worst, glm::length(turned.normal() - expected));
    EXPECT_NEAR(glm::length(turned.rotation), 1.0f, 1e-5f);
  }
  EXPECT_LT(worst, 2e-6f);
}

TEST(TangentFrameWithNormal, AFlatTexelLeavesTheFrameAlone) {
  const TangentFrame frame{glm::normalize(quat(0.8f, 0.1f, -0.5f, 0.3f)), -1.0f};
  const TangentFrame turned = with_normal(frame, vec3(0, 0, 1));
  EXPECT_LT(rotation_angle_between(turned.rotation, frame.rotation), 1e-6f);
}

}  // namespace
}  // namespace versor
