// The compact vertex stream on every vertex of every shared model (as the importer prepares them:
// hemisphere-consistent frames): the accuracy goal, the kept quaternion sign and the bytes.
#include <gtest/gtest.h>

#include <cstdio>

#include "assets.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/hemisphere.h"
#include "versor/scene/gltf_import.h"

namespace versor {
namespace {

TEST(CompactVerticesOnSharedModels, EveryVertexWithinTheGoalAndNoTriangleLosesItsHemisphere) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  CompactEncodingError worst;
  size_t vertices = 0, meshes = 0, compact_bytes = 0;
  for (const auto& file : models) {
    const Scene scene = import_gltf(file);
    for (const Mesh& mesh : scene.meshes) {
      if (mesh.triangle_count() == 0) continue;
      const CompactVertices compact = compact_vertices(mesh);
      const CompactEncodingError e = measure_compact_error(mesh, compact);
      const std::string where = file.filename().string() + " mesh '" + mesh.name + "'";
      EXPECT_LE(e.max_normal_degrees, 0.15) << where;
      EXPECT_LE(e.max_tangent_degrees, 0.15) << where;
      EXPECT_EQ(e.positions_beyond_half_step, 0u) << where;
      EXPECT_EQ(e.uvs_beyond_half_step, 0u) << where;
      EXPECT_EQ(e.handedness_changes, 0u) << where;
      EXPECT_EQ(e.quaternion_sign_changes, 0u) << where;
      EXPECT_EQ(count_inconsistent_triangles(decode_compact_vertices(mesh, compact)),
                count_inconsistent_triangles(mesh))
          << where;
      EXPECT_EQ(count_inconsistent_triangles(mesh), 0u) << where;
      worst.max_normal_degrees = std::max(worst.max_normal_degrees, e.max_normal_degrees);
      worst.max_tangent_degrees = std::max(worst.max_tangent_degrees, e.max_tangent_degrees);
      worst.max_position_steps = std::max(worst.max_position_steps, e.max_position_steps);
      worst.max_uv_steps = std::max(worst.max_uv_steps, e.max_uv_steps);
      worst.max_weight = std::max(worst.max_weight, e.max_weight);
      vertices += mesh.vertex_count();
      compact_bytes += compact.bytes_per_vertex() * mesh.vertex_count();
      ++meshes;
    }
  }
  std::printf(
      "%zu meshes, %zu vertices of %zu shared models: max normal %.4f, tangent %.4f degrees, "
      "position %.3f steps, uv %.3f steps, weight %.5f; %.2f compact bytes per vertex on average\n",
      meshes, vertices, models.size(), worst.max_normal_degrees, worst.max_tangent_degrees,
      worst.max_position_steps, worst.max_uv_steps, worst.max_weight,
      double(compact_bytes) / double(vertices));
  EXPECT_GT(vertices, 100000u);
}

}  // namespace
}  // namespace versor
