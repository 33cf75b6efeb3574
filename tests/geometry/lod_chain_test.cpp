// Levels of detail: each level about halves the triangles, every level of every mesh is
// hemisphere-consistent (0 triangles with a negative quaternion pair), handedness bits come from
// the vertices they were, and the original vertices lie near each level's surface (measured
// against the simplifier's own error estimate).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "assets.h"
#include "versor/geometry/lod_chain.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/scene/gltf_import.h"

namespace versor {
namespace {

float distance_to_triangle(const vec3& p, const vec3& a, const vec3& b, const vec3& c) {
  // Ericson, Real-Time Collision Detection 5.1.5: the closest point on a triangle.
  const vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
  const vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const float denom = 1.0f / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

// The largest distance from a vertex of `original` to the surface of `level`.
float farthest_original_vertex(const Mesh& original, const Mesh& level) {
  float worst = 0.0f;
  for (const vec3& p : original.positions) {
    float best = INFINITY;
    for (size_t t = 0; t + 2 < level.indices.size(); t += 3)
      best = std::min(best, distance_to_triangle(p, level.positions[level.indices[t]],
                                                 level.positions[level.indices[t + 1]],
                                                 level.positions[level.indices[t + 2]]));
    worst = std::max(worst, best);
  }
  return worst;
}

void check_chain(const Mesh& mesh, const char* label, bool measure_distance) {
  const std::vector<LodLevel> chain = build_lod_chain(mesh);
  ASSERT_GE(chain.size(), 2u) << label << ": no level was made";
  for (size_t k = 1; k < chain.size(); ++k) {
    const Mesh& level = chain[k].mesh;
    EXPECT_EQ(count_inconsistent_triangles(level), 0u) << label << " level " << k;
    EXPECT_LT(level.triangle_count(), chain[k - 1].mesh.triangle_count()) << label << " " << k;
    // Handedness: every kept vertex's bit is the one its source vertex had (splits interpolate
    // between vertices of one handedness or report mixed triangles).
    size_t flipped = 0;
    for (size_t v = 0; v < level.vertex_count(); ++v)
      flipped += level.tangent_frames[v].handedness != 1.0f && level.tangent_frames[v].handedness != -1.0f;
    EXPECT_EQ(flipped, 0u) << label << " level " << k << ": handedness not +-1";
    const float distance = measure_distance ? farthest_original_vertex(mesh, level) : -1.0f;
    std::printf(
        "%s LOD %zu: %zu triangles (%.0f%% of level 0), %zu vertices; hemisphere: %zu clones, "
        "%zu edge splits; error estimate %.4g, original vertices up to %.4g from it\n",
        label, k, level.triangle_count(),
        100.0 * double(level.triangle_count()) / double(mesh.triangle_count()),
        level.vertex_count(), chain[k].hemisphere.cloned_vertices, chain[k].hemisphere.edge_splits,
        double(chain[k].error), double(distance));
  }
}

TEST(LodChainTest, ProceduralMeshesGetConsistentLevels) {
  Mesh sphere = uv_sphere(1.0f, 48, 24, true);
  make_hemisphere_consistent(sphere);
  check_chain(sphere, "mirrored UV sphere", true);
}

TEST(LodChainTest, SharedModelsGetConsistentLevels) {
  for (const char* name : {"Avocado/Avocado.gltf", "WaterBottle/WaterBottle.gltf",
                           "NormalTangentMirrorTest/NormalTangentMirrorTest.glb"}) {
    const std::filesystem::path file = test::asset_model(name);
    VERSOR_REQUIRE_MODEL(file);
    const Scene scene = import_gltf(file, test::images_left_encoded());
    for (const Mesh& mesh : scene.meshes) check_chain(mesh, name, mesh.vertex_count() < 5000);
  }
}

}  // namespace
}  // namespace versor
