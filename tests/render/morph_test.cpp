// Morph targets: the GPU morph pass against its CPU twin (versor::morph) on every shared morph
// model at two animation times, from the compact and the float vertex format; the quaternion
// pipeline (frames derived again by Algorithm 2.1)
// against the reference pipeline (normalized NORMAL + deltas), deferred against forward and compact
// against float vertices, on the pictures; the picture changes when the weights are put back to
// rest; and the measurement of what morphing does to the base mesh's hemisphere property (the sign
// choice the pass makes).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "agreement.h"
#include "assets.h"
#include "coverage.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "path_pictures.h"
#include "readback.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/morphing.h"
#include "versor/gpu/commands.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/render/passes/morph_pass.h"
#include "versor/scene/animation.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"
#include "worst.h"

namespace versor::render {
namespace {

using MorphTest = test::GpuTest;

constexpr const char* kMorphModels[] = {
    "AnimatedMorphCube/AnimatedMorphCube.gltf", "MorphPrimitivesTest/MorphPrimitivesTest.gltf",
    "MorphStressTest/MorphStressTest.gltf", "SimpleMorph/SimpleMorph.gltf"};

float angle_deg(const vec3& a, const vec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

// The poses the tests look at: rest, and two times of the first animation (or, without one,
// every target at full weight).
std::vector<std::string> pose(Scene& scene, int which) {
  if (which == 0) return {"rest"};
  if (!scene.animations.empty()) {
    const Animation& a = scene.animations[0];
    const float t = a.start + a.duration() * (which == 1 ? 0.3f : 0.7f);
    pose_scene(scene, 0, t - a.start);
    return {"t=" + std::to_string(t)};
  }
  for (Node& node : scene.nodes) std::fill(node.weights.begin(), node.weights.end(), 1.0f);
  return {"full weights"};
}

// The morph pass's outputs at rest and two animation times against versor::morph.
void check_morph_twin(gpu::Context& context, const MorphPass& pass, Scene& scene,
                      GpuScene& gpu_scene, VertexFormat format) {
  const char* model = scene.name.c_str();
  const bool compact = format == VertexFormat::compact;
  // The morphed reference streams wait for the reference pipeline, as the mesh's own do.
  for (const GpuMorphedInstance& m : gpu_scene.morphed())
    EXPECT_EQ(m.normals.handle(), VkBuffer(VK_NULL_HANDLE)) << model;
  (void)gpu_scene.prepare(context, scene, TangentPath::tbn);  // nothing in flight
  std::vector<Mesh> base;
  for (const Mesh& mesh : scene.meshes)
    base.push_back(compact ? decode_compact_vertices(mesh, compact_vertices(mesh)) : mesh);

  float worst_position = 0.0f, worst_frame = 0.0f, worst_normal = 0.0f;
  size_t sign_mismatches = 0, vertices = 0;
  for (int which : {0, 1, 2}) {
    pose(scene, which);
    gpu_scene.update_frame(scene, {64, 64});
    gpu::submit_and_wait(context, "morphing",
                         [&](VkCommandBuffer cmd) { pass.record(cmd, gpu_scene); });
    for (size_t i = 0; i < gpu_scene.draws().size(); ++i) {
      const int32_t m = gpu_scene.draws()[i].morphed;
      if (m < 0) continue;
      const GpuMorphedInstance& gm = gpu_scene.morphed()[size_t(m)];
      const Mesh& mesh = base[gm.mesh];
      const Instance& instance = scene.instances[i];
      const Morphed cpu = morph(mesh, scene.nodes[size_t(instance.node)].weights);
      const size_t n = mesh.vertex_count();
      const Bounds b = bounds(mesh);
      const float size = std::max(glm::length(b.max - b.min), 1e-6f);
      const auto positions = test::read_vec4s(context, gm.positions, n);
      const auto frames = test::read_vec4s(context, gm.tangent_frames, n);
      const auto normals = test::read_vec4s(context, gm.normals, n);
      for (size_t v = 0; v < n; ++v) {
        worst_position = test::worst_of(
            worst_position, {glm::length(vec3(positions[v]) - cpu.positions[v]) / size});
        const TangentFrame gpu_frame{from_vec4(frames[v]), positions[v].w};
        worst_frame =
            test::worst_of(worst_frame, {angle_deg(gpu_frame.normal(), cpu.tangent_frames[v].normal()),
                                         angle_deg(gpu_frame.tangent(), cpu.tangent_frames[v].tangent())});
        worst_normal = test::worst_of(worst_normal, {angle_deg(vec3(normals[v]), cpu.normals[v])});
        sign_mismatches += glm::dot(gpu_frame.rotation, cpu.tangent_frames[v].rotation) < 0.0f;
      }
      vertices += n;
    }
  }
  std::printf(
      "%-28s %-7s %zu vertices: GPU vs CPU position %.2e of the size, frame %.4f deg, "
      "reference normal %.4f deg, %zu quaternion signs differ\n",
      model, to_string(format), vertices, double(worst_position), double(worst_frame),
      double(worst_normal), sign_mismatches);
  EXPECT_GT(vertices, 0u);
  EXPECT_LT(worst_position, 2e-5f) << model;
  EXPECT_LT(worst_frame, 0.01f) << model;
  EXPECT_LT(worst_normal, 0.01f) << model;
  EXPECT_EQ(sign_mismatches, 0u) << model;
}

// In both vertex formats: the compact one morphs the base vertices the compact stream decodes to
// (so the twin starts from those), the float one the mesh's own.
TEST_F(MorphTest, GpuMorphingMatchesTheCpuTwin) {
  MorphPass pass(context());
  for (const char* model : kMorphModels) {
    for (const VertexFormat format : {VertexFormat::compact, VertexFormat::float32}) {
      VERSOR_REQUIRE_MODEL(test::asset_model(model));
      Scene scene = test::load_framed(test::asset_model(model));
      GpuScene gpu_scene(context(), scene, nullptr, GpuSceneOptions{format});
      ASSERT_FALSE(gpu_scene.morphed().empty()) << model << ": nothing is morphed";
      check_morph_twin(context(), pass, scene, gpu_scene, format);
    }
  }
}

TEST_F(MorphTest, MorphedPicturesAgreeAcrossPipelinesAndDifferFromRest) {
  for (const char* model : kMorphModels) {
    VERSOR_REQUIRE_MODEL(test::asset_model(model));
    Scene scene = test::load_framed(test::asset_model(model));
    OffscreenRenderer renderer(context(), {320, 240});
    GpuScene gpu(context(), scene);  // the compact vertex format, the default
    GpuScene float32(context(), scene, nullptr, GpuSceneOptions{VertexFormat::float32});
    const auto rest = renderer.render(gpu, scene, nullptr, TangentPath::quat);
    for (int which : {1, 2}) {
      const std::string when = pose(scene, which)[0];
      const test::PathPictures drawn = test::draw_paths(renderer, gpu, scene);
      const gpu::RgbaImage& quat = drawn.quat;
      const auto from_float = renderer.render(float32, scene, nullptr, TangentPath::quat);
      const auto moved = image_metric::compare(rest, quat, test::kAgreement);
      const auto formats = image_metric::compare(from_float, quat, test::kAgreement);
      std::printf(
          "%-44s %-12s quat vs tbn %s\n%57s deferred vs forward %s\n%57s compact vs float %s\n"
          "%57s vs rest %s\n",
          model, when.c_str(), drawn.tangents.summary(test::kAgreement).c_str(), "",
          drawn.lighting.summary(test::kAgreement).c_str(), "",
          formats.summary(test::kAgreement).c_str(), "", moved.summary(test::kAgreement).c_str());
      EXPECT_GT(test::covered_fraction(quat), test::kMinimumCoverage) << model;
      EXPECT_TRUE(drawn.tangents.passed) << model << " " << when;
      EXPECT_TRUE(drawn.lighting.passed) << model << " " << when;
      EXPECT_TRUE(formats.passed) << model << " " << when << ": compact against float vertices";
      EXPECT_FALSE(moved.passed) << model << " " << when << ": the morph is not drawn";
    }
  }
}

// What morphing does to the hemisphere property: with every target at full weight, alone and all
// together, how many triangles get a negative quaternion pair when the morphed frames take the
// sign nearer their base frame's (what the pass does) and when they take w >= 0 (Algorithm 2.1
// without regard for the mesh). The base mesh (rest) has none: the hemisphere preprocessing saw
// to that.
TEST(MorphSigns, FollowingTheBaseFrameKeepsTrianglesInOneHemisphere) {
  for (const char* model : kMorphModels) {
    VERSOR_REQUIRE_MODEL(test::asset_model(model));
    const Scene scene = import_gltf(test::asset_model(model));
    size_t triangles = 0, base_negative = 0, follow = 0, positive = 0, follow_worst = 0;
    for (const Mesh& mesh : scene.meshes) {
      if (!mesh.morphed()) continue;
      triangles += mesh.triangle_count();
      base_negative += triangles_with_negative_pairs(mesh, mesh.tangent_frames);
      for (size_t k = 0; k <= mesh.targets.size(); ++k) {
        std::vector<float> weights(mesh.targets.size(), 0.0f);
        if (k < mesh.targets.size())
          weights[k] = 1.0f;
        else
          std::fill(weights.begin(), weights.end(), 1.0f);
        const size_t f = triangles_with_negative_pairs(
            mesh, morph(mesh, weights, MorphSign::follow_base).tangent_frames);
        const size_t p =
            triangles_with_negative_pairs(mesh, morph(mesh, weights, MorphSign::w_positive).tangent_frames);
        follow += f;
        positive += p;
        follow_worst = std::max(follow_worst, f);
      }
    }
    std::printf(
        "%-44s %zu morphed triangles: at rest %zu with a negative pair; at full weights "
        "(each target, then all) following the base sign %zu (worst pose %zu), w >= 0 %zu\n",
        model, triangles, base_negative, follow, follow_worst, positive);
    EXPECT_GT(triangles, 0u) << model;
    EXPECT_EQ(base_negative, 0u) << model;
    EXPECT_LE(follow, positive) << model;
  }
}

}  // namespace
}  // namespace versor::render
