#include "versor/geometry/mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "refusal.h"
#include "versor/error.h"
#include "versor/geometry/procedural_mesh.h"

namespace versor {
namespace {

std::string validation_error(const Mesh& mesh) {
  return test::error_message([&] { validate(mesh); }, "valid");
}

TEST(Mesh, ValidateNamesTheMeshAndTheProblem) {
  const Mesh good = ground_plane(1.0f, 1.0f);
  EXPECT_EQ(validation_error(good), "valid");

  Mesh bad_index = good;
  bad_index.indices[4] = 99;
  EXPECT_EQ(validation_error(bad_index),
            "mesh 'ground': index 4 is 99, out of range for 4 vertices");

  Mesh nan_position = good;
  nan_position.positions[2].y = NAN;
  EXPECT_EQ(validation_error(nan_position),
            "mesh 'ground': vertex 2 has a position that is not finite");

  Mesh short_uvs = good;
  short_uvs.uv_sets[0].pop_back();
  EXPECT_NE(validation_error(short_uvs).find("attribute counts differ"), std::string::npos);

  Mesh partial = good;
  partial.indices.pop_back();
  EXPECT_NE(validation_error(partial).find("not a multiple of 3"), std::string::npos);

  Mesh bad_frame = good;
  bad_frame.tangent_frames[1].rotation = quat(0, 0, 0, 0);
  EXPECT_NE(validation_error(bad_frame).find("frame quaternion of length 0"), std::string::npos);

  Mesh bad_handedness = good;
  bad_handedness.tangent_frames[3].handedness = 0.5f;
  EXPECT_NE(validation_error(bad_handedness).find("handedness 0.5"), std::string::npos);
}

TEST(Mesh, BoundsAndAppend) {
  Mesh mesh = ground_plane(2.0f, 1.0f);
  const Mesh other = ground_plane(4.0f, 1.0f);
  append(mesh, other);
  EXPECT_EQ(mesh.vertex_count(), 8u);
  EXPECT_EQ(mesh.indices.back(), other.indices.back() + 4);
  validate(mesh);
  const Bounds b = bounds(mesh);
  EXPECT_EQ(b.min, vec3(-2.0f, 0.0f, -2.0f));
  EXPECT_EQ(b.max, vec3(2.0f, 0.0f, 2.0f));
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

TEST(Mesh, MirroredFramesAreTheReflectedBases) {
  const Mesh sphere = uv_sphere(1.0f, 16, 8, true);
  const Mesh mirrored = mirrored_x(sphere);
  const vec3 f(-1.0f, 1.0f, 1.0f);
  for (size_t v = 0; v < sphere.vertex_count(); ++v) {
    const TangentFrame& a = sphere.tangent_frames[v];
    const TangentFrame& b = mirrored.tangent_frames[v];
    EXPECT_EQ(b.handedness, -a.handedness);
    EXPECT_LT(glm::length(b.normal() - f * a.normal()), 1e-5f);
    EXPECT_LT(glm::length(b.tangent() - f * a.tangent()), 1e-5f);
    EXPECT_LT(glm::length(b.bitangent() - f * a.bitangent()), 1e-5f);
  }
  // Winding follows the reflected normals.
  for (size_t t = 0; t < mirrored.triangle_count(); ++t) {
    const uint32_t* i = &mirrored.indices[3 * t];
    const vec3 face = glm::cross(mirrored.positions[i[1]] - mirrored.positions[i[0]],
                                 mirrored.positions[i[2]] - mirrored.positions[i[0]]);
    EXPECT_GT(glm::dot(face, mirrored.tangent_frames[i[0]].normal()), 0.0f) << "triangle " << t;
  }
}

}  // namespace
}  // namespace versor
