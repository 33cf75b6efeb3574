#include "versor/geometry/hemisphere.h"
#include "hemisphere_oracle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "random_math.h"
#include "versor/geometry/mesh_topology.h"
#include "versor/geometry/procedural_mesh.h"

namespace versor {
namespace {

// A (n + 1) x (n + 1) vertex grid in the x-y plane with a frame per vertex from `frame_at`.
template <class FrameAt>
Mesh grid(uint32_t n, FrameAt frame_at) {
  Mesh mesh;
  mesh.name = "grid";
  for (uint32_t j = 0; j <= n; ++j) {
    for (uint32_t i = 0; i <= n; ++i) {
      const vec2 st(float(i) / float(n), float(j) / float(n));
      mesh.positions.push_back(vec3(st, 0.0f));
      mesh.uv_sets[0].push_back(st);
      mesh.tangent_frames.push_back(frame_at(st));
    }
  }
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

void expect_consistent_and_crack_free(const Mesh& before, const Mesh& after,
                                      const HemisphereStats& stats) {
  validate(after);
  EXPECT_EQ(test::triangles_with_negative_corner_pairs(after), 0u);
  EXPECT_TRUE(same_boundary(before, after));
  EXPECT_LE(stats.added_faces(), 2 * stats.odd_triangles);
}

TEST(Hemisphere, RandomFramesBecomeConsistentWithoutCracks) {
  test::RandomMath random(40);
  Mesh mesh = grid(24, [&](vec2) { return TangentFrame{random.rotation(), 1.0f}; });
  const Mesh before = mesh;
  const HemisphereStats stats = make_hemisphere_consistent(mesh);
  EXPECT_GT(stats.odd_triangles, 100u);  // random frames: about a quarter of the triangles
  expect_consistent_and_crack_free(before, mesh, stats);
  size_t by_n = 0;
  for (size_t n : stats.triangles_by_negative_pairs) by_n += n;
  EXPECT_EQ(by_n, stats.faces_before);
}

TEST(Hemisphere, NewVerticesAreEdgeMidpointsWithInterpolatedUvs) {
  test::RandomMath random(41);
  Mesh mesh = grid(8, [&](vec2) { return TangentFrame{random.rotation(), 1.0f}; });
  const size_t original = mesh.vertex_count();
  make_hemisphere_consistent(mesh);
  ASSERT_GT(mesh.vertex_count(), original);
  for (size_t v = original; v < mesh.vertex_count(); ++v) {
    // The grid maps position to UV one to one, so a vertex interpolated correctly keeps uv == xy.
    EXPECT_LT(glm::length(vec2(mesh.positions[v]) - mesh.uv_sets[0][v]), 1e-6f) << "vertex " << v;
  }
}

TEST(Hemisphere, VortexNeedsASplitAndGetsOne) {
  // A fan around a centre where the tangent turns once around the normal: the frame field has a
  // singularity, so the triangle where the quaternion sign wraps is odd whatever the signs.
  Mesh mesh;
  mesh.name = "vortex";
  const int ring = 12;
  mesh.positions.push_back(vec3(0.0f));
  mesh.uv_sets[0].push_back(vec2(0.0f));
  mesh.tangent_frames.push_back(TangentFrame{quat(1, 0, 0, 0), 1.0f});
  for (int k = 0; k < ring; ++k) {
    const float a = 2.0f * glm::pi<float>() * float(k) / ring;
    mesh.positions.push_back(vec3(std::cos(a), std::sin(a), 0.0f));
    mesh.uv_sets[0].push_back(vec2(std::cos(a), std::sin(a)));
    mesh.tangent_frames.push_back(TangentFrame{glm::angleAxis(a, vec3(0, 0, 1)), 1.0f});
  }
  for (uint32_t k = 0; k < ring; ++k)
    mesh.indices.insert(mesh.indices.end(), {0u, 1 + k, 1 + (k + 1) % ring});
  const Mesh before = mesh;
  const HemisphereStats stats = make_hemisphere_consistent(mesh);
  EXPECT_EQ(stats.odd_triangles % 2, 1u);
  EXPECT_GE(stats.edge_splits, 1u);
  expect_consistent_and_crack_free(before, mesh, stats);
}

TEST(Hemisphere, SignChoiceLeavesASmoothFieldAlone) {
  // A smooth field whose stored signs are random: the sign choice must undo the randomness
  // (no clones, no splits); the plain w >= 0 rule cannot where w changes sign.
  test::RandomMath random(42);
  const auto smooth = [&](vec2 st) {
    const quat q = glm::angleAxis(3.0f * st.x, glm::normalize(vec3(1, 2, 0.5f))) *
                   glm::angleAxis(2.5f * st.y, vec3(0, 0, 1));
    return TangentFrame{q * random.sign(), 1.0f};
  };
  Mesh with_choice = grid(16, smooth);
  Mesh without_choice = with_choice;
  const HemisphereStats chosen = make_hemisphere_consistent(with_choice);
  const HemisphereStats plain = make_hemisphere_consistent(without_choice, {.choose_signs = false});
  EXPECT_EQ(chosen.odd_triangles, 0u);
  EXPECT_EQ(chosen.triangles_by_negative_pairs[0], chosen.faces_before);
  EXPECT_EQ(chosen.vertices_after, chosen.vertices_before);
  EXPECT_GT(plain.triangles_by_negative_pairs[2], 0u);
  EXPECT_GT(plain.vertices_after, plain.vertices_before);
  EXPECT_EQ(test::triangles_with_negative_corner_pairs(without_choice), 0u);
}

TEST(Hemisphere, SplitsReachAcrossUvSeams) {
  // Two triangles that share an edge only by position (a UV seam): the odd one is split, and the
  // other must be split at the same point or a T-junction would open.
  Mesh mesh;
  mesh.name = "seam";
  const vec3 p[4] = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(1, 1, 0)};
  // Frames turn about the normal; quaternion 4D angles 0, 105 and 210 degrees. The pair (1, 2),
  // the seam edge, has the smallest |dot|, so the sign choice leaves the odd parity there.
  const auto turn = [](float degrees_4d) {
    return glm::angleAxis(glm::radians(2.0f * degrees_4d), vec3(0, 0, 1));
  };
  const vec3 positions[6] = {p[0], p[1], p[2], p[1], p[3], p[2]};
  const quat frames[6] = {turn(0), turn(105), turn(210), turn(105), turn(105), turn(210)};
  for (int v = 0; v < 6; ++v) {
    mesh.positions.push_back(positions[v]);
    mesh.uv_sets[0].push_back(vec2(positions[v]) + vec2(v >= 3 ? 5.0f : 0.0f, 0.0f));
    mesh.tangent_frames.push_back(TangentFrame{frames[v], 1.0f});
  }
  mesh.indices = {0, 1, 2, 3, 4, 5};
  const Mesh before = mesh;
  const HemisphereStats stats = make_hemisphere_consistent(mesh);
  EXPECT_EQ(stats.odd_triangles, 1u);
  EXPECT_EQ(stats.edge_splits, 1u);
  EXPECT_EQ(mesh.triangle_count(), 4u);  // both sides of the seam were split
  expect_consistent_and_crack_free(before, mesh, stats);
}

TEST(Hemisphere, MidpointMergesSkinInfluencesFromBothEnds) {
  Mesh mesh = grid(1, [](vec2) { return TangentFrame{}; });
  mesh.influences[0].joints = {u16vec4(1, 2, 0, 0), u16vec4(2, 3, 4, 5), u16vec4(0), u16vec4(0)};
  mesh.influences[0].weights = {vec4(0.5f, 0.5f, 0, 0), vec4(0.4f, 0.3f, 0.2f, 0.1f),
                                vec4(1, 0, 0, 0), vec4(1, 0, 0, 0)};
  const uint32_t m = append_midpoint(mesh, 0, 1);
  // Merged: joint 2 -> 0.25 + 0.2, joint 1 -> 0.25, joint 3 -> 0.15, joint 4 -> 0.1, joint 5 ->
  // 0.05; the four largest kept and renormalized by their sum 0.95.
  EXPECT_EQ(mesh.influences[0].joints[m], u16vec4(2, 1, 3, 4));
  const vec4 expected = vec4(0.45f, 0.25f, 0.15f, 0.10f) / 0.95f;
  EXPECT_LT(glm::length(mesh.influences[0].weights[m] - expected), 1e-6f);
  EXPECT_NEAR(mesh.influences[0].weights[m].x + mesh.influences[0].weights[m].y +
                  mesh.influences[0].weights[m].z + mesh.influences[0].weights[m].w,
              1.0f, 1e-6f);
  EXPECT_EQ(mesh.positions[m], vec3(0.5f, 0.0f, 0.0f));
}

TEST(Hemisphere, ProceduralSphereNeedsNothing) {
  Mesh sphere = uv_sphere(1.0f, 32, 16, true);
  const Mesh before = sphere;
  const HemisphereStats stats = make_hemisphere_consistent(sphere);
  expect_consistent_and_crack_free(before, sphere, stats);
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

TEST(Hemisphere, NeighbourWithItsOwnNegativePairIsFixedWhenSplitToo) {
  // Found in review: splitting an odd triangle's edge also splits the neighbour, and when the
  // neighbour's own negative pair is elsewhere one of its children can end up with two.
  Mesh mesh;
  mesh.name = "review case";
  mesh.positions = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(1, -1, 0)};
  mesh.uv_sets[0] = std::vector<vec2>(4, vec2(0.0f));
  mesh.tangent_frames = {
      TangentFrame{glm::normalize(quat(.9171f, .1484f, .0322f, .3686f)), 1.0f},
      TangentFrame{glm::normalize(quat(.0944f, -.2728f, -.9546f, -.0731f)), 1.0f},
      TangentFrame{glm::normalize(quat(.0909f, -.2503f, .9179f, -.2941f)), 1.0f},
      TangentFrame{glm::normalize(quat(.4271f, -.8885f, -.1226f, -.1146f)), 1.0f}};
  mesh.indices = {0, 1, 2, 1, 0, 3};
  for (bool choose : {false, true}) {
    Mesh m = mesh;
    const HemisphereStats stats = make_hemisphere_consistent(m, {.choose_signs = choose});
    EXPECT_EQ(test::triangles_with_negative_corner_pairs(m), 0u);
    EXPECT_TRUE(same_boundary(mesh, m));
    EXPECT_LE(stats.added_faces(), 2 * stats.odd_triangles);
  }
}

TEST(Hemisphere, RandomDoubleSidedSheetsAlwaysFinish) {
  // Many small random-frame sheets, each triangle also present wound the other way: the case the
  // review found failing 18 times in 300 before the fix above.
  test::RandomMath random(43);
  for (int trial = 0; trial < 300; ++trial) {
    Mesh mesh = grid(6, [&](vec2) { return TangentFrame{random.rotation(), 1.0f}; });
    const size_t n = mesh.indices.size();
    for (size_t t = 0; t < n; t += 3) {
      mesh.indices.insert(mesh.indices.end(),
                          {mesh.indices[t], mesh.indices[t + 2], mesh.indices[t + 1]});
    }
    const Mesh before = mesh;
    ASSERT_NO_THROW(make_hemisphere_consistent(mesh)) << "trial " << trial;
    EXPECT_EQ(test::triangles_with_negative_corner_pairs(mesh), 0u) << "trial " << trial;
    EXPECT_TRUE(same_boundary(before, mesh)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace versor
