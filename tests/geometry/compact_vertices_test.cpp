#include "versor/geometry/compact_vertices.h"

#include <gtest/gtest.h>

#include <numeric>

#include "versor/geometry/hemisphere.h"
#include "versor/geometry/procedural_mesh.h"

namespace versor {
namespace {

// A sphere whose -z half has mirrored UVs, made safe to interpolate by Algorithm 2.2, its UVs
// stretched beyond [0, 1] (tiling textures do that).
Mesh prepared_sphere() {
  Mesh mesh = uv_sphere(1.5f, 48, 24, true);
  make_hemisphere_consistent(mesh);
  for (vec2& uv : mesh.uv_sets[0]) uv = uv * 3.0f - vec2(2.0f, 0.5f);
  return mesh;
}

TEST(CompactVertices, OneUvSetIsSixteenBytesAndEveryAttributeStaysWithinItsBound) {
  const Mesh mesh = prepared_sphere();
  ASSERT_EQ(count_inconsistent_triangles(mesh), 0u);
  const CompactVertices compact = compact_vertices(mesh);
  EXPECT_EQ(compact.bytes_per_vertex(), 16u);
  EXPECT_TRUE(compact.extra_uvs.empty());
  const CompactEncodingError e = measure_compact_error(mesh, compact);
  std::printf(
      "sphere: normal %.4f, tangent %.4f degrees; position %.3f steps (%.2e), uv %.3f steps "
      "(%.2e)\n",
      e.max_normal_degrees, e.max_tangent_degrees, e.max_position_steps, e.max_position,
      e.max_uv_steps, e.max_uv);
  EXPECT_LE(e.max_normal_degrees, 0.15);
  EXPECT_LE(e.max_tangent_degrees, 0.15);
  // Half a step, plus the float rounding of origin + code * step.
  EXPECT_LE(e.max_position_steps, 0.5 + 1e-2);
  EXPECT_LE(e.max_uv_steps, 0.5 + 1e-2);
  EXPECT_EQ(e.positions_beyond_half_step, 0u);
  EXPECT_EQ(e.uvs_beyond_half_step, 0u);
  EXPECT_EQ(e.handedness_changes, 0u);
  EXPECT_EQ(e.quaternion_sign_changes, 0u);
  // The UVs outside [0, 1] came back: the range is the set's own.
  const Mesh decoded = decode_compact_vertices(mesh, compact);
  EXPECT_LT(std::abs(decoded.uv_sets[0].front().x - mesh.uv_sets[0].front().x), 1e-4f);
  EXPECT_LT(*std::min_element(&decoded.uv_sets[0][0].x,
                              &decoded.uv_sets[0][0].x + 2 * decoded.uv_sets[0].size()),
            -1.9f);
}

TEST(CompactVertices, DecodedFramesStayHemisphereConsistentAndWouldNotWithoutTheSignBit) {
  const Mesh mesh = prepared_sphere();
  CompactVertices compact = compact_vertices(mesh);
  EXPECT_EQ(count_inconsistent_triangles(decode_compact_vertices(mesh, compact)), 0u);
  // What a plain smallest-three encoder does: the dropped component made positive, sign lost.
  for (CompactVertex& v : compact.vertices) v.flags &= uint16_t(~VERSOR_COMPACT_FLAG_NEGATED);
  const size_t broken = count_inconsistent_triangles(decode_compact_vertices(mesh, compact));
  std::printf("without the sign bit: %zu of %zu triangles with a negative quaternion pair\n",
              broken, mesh.triangle_count());
  EXPECT_GT(broken, 0u);  // 90 of 2,256 when measured
}

TEST(CompactVertices, FurtherUvSetsAreFourBytesEach) {
  Mesh mesh = prepared_sphere();
  mesh.uv_sets[1] = mesh.uv_sets[0];
  for (vec2& uv : mesh.uv_sets[1]) uv = vec2(uv.y, -uv.x * 10.0f);
  mesh.uv_sets[2] = mesh.uv_sets[0];
  const CompactVertices compact = compact_vertices(mesh);
  EXPECT_EQ(compact.bytes_per_vertex(), 24u);
  ASSERT_EQ(compact.extra_uvs.size(), 2u);
  const CompactEncodingError e = measure_compact_error(mesh, compact);
  EXPECT_LE(e.max_uv_steps, 0.5 + 1e-2);
  const Mesh decoded = decode_compact_vertices(mesh, compact);
  EXPECT_NEAR(decoded.uv_sets[1][7].y, mesh.uv_sets[1][7].y, 1e-3f);
  EXPECT_TRUE(decoded.uv_sets[3].empty());
}

TEST(CompactVertices, SkinWeightsSumToExactlyOneAndJointsWidenOnlyWhenNeeded) {
  Mesh tube = skinned_tube(2.0f, 0.25f, 24, 12, 6);
  make_hemisphere_consistent(tube);
  // Weights that do not sum to 1 as given (glTF allows small drift) and awkward thirds.
  for (vec4& w : tube.influences[0].weights)
    w = w.x > 0.5f ? vec4(1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f, 0.0f) : w * 1.01f;
  CompactVertices compact = compact_vertices(tube);
  EXPECT_FALSE(compact.influences[0].wide_joints);
  EXPECT_EQ(compact.bytes_per_vertex(), 16u + 4u + 4u);
  for (size_t v = 0; v < tube.vertex_count(); ++v) {
    const uint8_t* w = &compact.influences[0].weights[v * 4];
    ASSERT_EQ(int(w[0]) + w[1] + w[2] + w[3], 255) << "vertex " << v;
  }
  const CompactEncodingError e = measure_compact_error(tube, compact);
  std::printf("skinned tube: weight error %.5f (half a step: %.5f)\n", e.max_weight, 0.5 / 255.0);
  // Largest-remainder rounding moves a weight by less than one step.
  EXPECT_LT(e.max_weight, 1.0 / 255.0);
  const Mesh decoded = decode_compact_vertices(tube, compact);
  EXPECT_EQ(decoded.influences[0].joints, tube.influences[0].joints);

  tube.influences[0].joints[3].y = 300;  // a skin with more than 256 joints
  compact = compact_vertices(tube);
  EXPECT_TRUE(compact.influences[0].wide_joints);
  EXPECT_EQ(compact.bytes_per_vertex(), 16u + 8u + 4u);
  EXPECT_EQ(decode_compact_vertices(tube, compact).influences[0].joints[3].y, 300);
}

TEST(CompactVertices, FlatAxesAndSingleUvsDecodeExactly) {
  Mesh plane = ground_plane(4.0f, 1.0f);                     // y is flat
  for (vec2& uv : plane.uv_sets[0]) uv = vec2(0.25f, uv.y);  // u is constant
  const CompactVertices compact = compact_vertices(plane);
  const Mesh decoded = decode_compact_vertices(plane, compact);
  for (size_t v = 0; v < plane.vertex_count(); ++v) {
    EXPECT_EQ(decoded.positions[v].y, plane.positions[v].y);
    EXPECT_EQ(decoded.uv_sets[0][v].x, 0.25f);
  }
}

}  // namespace
}  // namespace versor
