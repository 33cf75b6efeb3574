#include "versor/geometry/procedural_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace versor {
namespace {

TEST(ProceduralMesh, SphereFramesAreOutwardAndFollowTheUvs) {
  const Mesh sphere = uv_sphere(2.0f, 32, 16, /*mirrored_uv=*/false);
  validate(sphere);
  for (size_t v = 0; v < sphere.vertex_count(); ++v) {
    const vec3 p = sphere.positions[v];
    EXPECT_NEAR(glm::length(p), 2.0f, 1e-5f);
    EXPECT_LT(glm::length(sphere.tangent_frames[v].normal() - p / 2.0f), 1e-4f);
    EXPECT_EQ(sphere.tangent_frames[v].handedness, 1.0f);
  }
}

TEST(ProceduralMesh, MirroredSphereIsLeftHandedExactlyOnItsMinusZHalf) {
  const Mesh sphere = uv_sphere(1.0f, 32, 16, /*mirrored_uv=*/true);
  validate(sphere);
  size_t left = 0;
  for (size_t v = 0; v < sphere.vertex_count(); ++v) {
    const float h = sphere.tangent_frames[v].handedness;
    const float z = sphere.positions[v].z;
    if (std::abs(z) > 1e-4f) {
      EXPECT_EQ(h, z > 0 ? 1.0f : -1.0f) << "vertex " << v;
    }
    left += h < 0;
  }
  EXPECT_EQ(left, sphere.vertex_count() / 2);
}

TEST(ProceduralMesh, TangentPointsWhereUGrowsAndBitangentWhereVGrows) {
  // Independent check of the frames against the mesh itself: from a vertex to its neighbour in the
  // next column u changes, in the next row v does; T and B must point the way the UVs grow.
  const uint32_t segments = 64, rings = 32;
  const Mesh sphere = uv_sphere(1.0f, segments, rings, /*mirrored_uv=*/true);
  const uint32_t row = segments / 2 + 1;  // vertices per row of one half
  const uint32_t half = row * (rings + 1);
  for (uint32_t v : {10 * row + 5, 20 * row + 30, half + 10 * row + 5, half + 20 * row + 30}) {
    const vec3 du_step = sphere.positions[v + 1] - sphere.positions[v];
    const float du = sphere.uv_sets[0][v + 1].x - sphere.uv_sets[0][v].x;
    const vec3 dv_step = sphere.positions[v + row] - sphere.positions[v];
    const float dv = sphere.uv_sets[0][v + row].y - sphere.uv_sets[0][v].y;
    EXPECT_GT(glm::dot(sphere.tangent_frames[v].tangent(), du_step) * du, 0.0f) << "vertex " << v;
    EXPECT_GT(glm::dot(sphere.tangent_frames[v].bitangent(), dv_step) * dv, 0.0f) << "vertex " << v;
  }
}

TEST(ProceduralMesh, TrianglesWindCounterClockwiseAroundTheNormal) {
  for (const Mesh& mesh :
       {uv_sphere(1.0f, 24, 12, true), torus(1.0f, 0.3f, 24, 12), ground_plane(2.0f, 1.0f)}) {
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1],
                     c = mesh.indices[3 * t + 2];
      const vec3 face =
          glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
      EXPECT_GT(glm::dot(face, mesh.tangent_frames[a].normal()), 0.0f) << mesh.name << " triangle " << t;
    }
  }
}

TEST(ProceduralMesh, TorusNormalsPointAwayFromTheTubeCentre) {
  const Mesh ring = torus(1.0f, 0.25f, 32, 16);
  validate(ring);
  for (size_t v = 0; v < ring.vertex_count(); ++v) {
    const vec3 p = ring.positions[v];
    const vec3 centre = glm::normalize(vec3(p.x, 0, p.z)) * 1.0f;
    EXPECT_LT(glm::length(ring.tangent_frames[v].normal() - (p - centre) / 0.25f), 1e-3f);
  }
}

}  // namespace
}  // namespace versor
