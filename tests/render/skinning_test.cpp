// Compute skinning against the CPU reference (engine/geometry/skinning.cpp) on every skinned model
// of ../shared/assets/gltf and assimp's simple_skin.gltf, at several times of each animation: the
// dual-quaternion pass (positions, frames, handedness) and the linear-blend pass (positions,
// normals, tangents). Run with synchronization validation on, like every GPU test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "assets.h"
#include "gpu_test.h"
#include "posed_models.h"
#include "readback.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/skinning.h"
#include "versor/gpu/commands.h"
#include "versor/math/tangent_frame.h"
#include "versor/render/passes/skinning_pass.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"
#include "worst.h"

namespace versor::render {
namespace {

using SkinningTest = test::GpuTest;

float angle_deg(const vec3& a, const vec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

struct Worst {
  float position = 0.0f;  // relative to the model's size
  float frame_deg = 0.0f;
  float normal_deg = 0.0f;
  size_t vertices = 0;
};

// Positions agree within 2e-5 of the model's size (float32 on both sides, different operation
// order), directions within 0.01 degrees.
constexpr float kPositionTolerance = 2e-5f;
constexpr float kAngleTolerance = 0.01f;

Worst check_scene(gpu::Context& context, Scene& scene, const std::string& name) {
  Worst worst;
  GpuScene gpu_scene(context, scene, nullptr, GpuSceneOptions{VertexFormat::compact, true});
  SkinningPass pass(context);
  for (size_t a = 0; a < std::max<size_t>(scene.animations.size(), 1); ++a) {
    for (float t : {0.0f, 0.3f, 0.75f, 1.6f}) {
      if (!scene.animations.empty()) pose_scene(scene, a, t);
      gpu_scene.update_frame(scene, {64, 64});
      gpu::submit_and_wait(context, "skinning " + name, [&](VkCommandBuffer cmd) {
        pass.record(cmd, gpu_scene, TangentPath::quat);
        pass.record(cmd, gpu_scene, TangentPath::tbn);
      });
      for (const GpuSkinnedInstance& s : gpu_scene.skinned()) {
        const Mesh& mesh = scene.meshes[s.mesh];
        const size_t n = mesh.vertex_count();
        const std::vector<Spatial> bones = bone_spatials(scene, scene.skins[s.skin]);
        std::vector<glm::mat4> matrices;
        for (const Spatial& b : bones) matrices.push_back(to_mat4(b));
        // The dual-quaternion pass reads the compact stream (unless the instance is morphed):
        // its CPU twin skins what the compact stream decodes to.
        const Mesh decoded =
            s.morphed >= 0 ? mesh : decode_compact_vertices(mesh, compact_vertices(mesh));
        const DualQuatSkinned dq = skin_dual_quaternion(decoded, bones);
        const LinearSkinned lbs = skin_linear(mesh, matrices);
        Bounds box{dq.positions[0], dq.positions[0]};
        for (const vec3& p : dq.positions) box = {glm::min(box.min, p), glm::max(box.max, p)};
        const float size = std::max(glm::length(box.max - box.min), 1e-6f);
        const auto positions = test::read_vec4s(context, s.positions, n);
        const auto frames = test::read_vec4s(context, s.tangent_frames, n);
        const auto lbs_positions = test::read_vec4s(context, s.lbs_positions, n);
        const auto lbs_normals = test::read_vec4s(context, s.lbs_normals, n);
        const auto lbs_tangents = test::read_vec4s(context, s.lbs_tangents, n);
        for (size_t v = 0; v < n; ++v) {
          worst.position = test::worst_of(
              worst.position, {glm::length(vec3(positions[v]) - dq.positions[v]) / size,
                               glm::length(vec3(lbs_positions[v]) - lbs.positions[v]) / size});
          EXPECT_EQ(positions[v].w, mesh.tangent_frames[v].handedness) << name << " vertex " << v;
          const TangentFrame gpu_frame{from_vec4(frames[v]), positions[v].w};
          worst.frame_deg = test::worst_of(
              worst.frame_deg, {angle_deg(gpu_frame.normal(), dq.tangent_frames[v].normal()),
                                angle_deg(gpu_frame.tangent(), dq.tangent_frames[v].tangent())});
          worst.normal_deg = test::worst_of(
              worst.normal_deg, {angle_deg(vec3(lbs_normals[v]), lbs.normals[v]),
                                 angle_deg(vec3(lbs_tangents[v]), vec3(lbs.tangents[v]))});
          EXPECT_EQ(lbs_tangents[v].w, lbs.tangents[v].w) << name << " vertex " << v;
        }
        worst.vertices += n;
      }
    }
  }
  return worst;
}

void expect_agreement(gpu::Context& context, Scene scene, const std::string& name) {
  ASSERT_FALSE(scene.skins.empty()) << name;
  const Worst w = check_scene(context, scene, name);
  ASSERT_GT(w.vertices, 0u) << name << ": nothing was skinned on the GPU";
  std::printf(
      "%-20s %zu skinned vertices checked: position %.2e of the size, frame %.2e deg, "
      "LBS normal/tangent %.2e deg\n",
      name.c_str(), w.vertices, double(w.position), double(w.frame_deg), double(w.normal_deg));
  EXPECT_LT(w.position, kPositionTolerance) << name;
  EXPECT_LT(w.frame_deg, kAngleTolerance) << name;
  EXPECT_LT(w.normal_deg, kAngleTolerance) << name;
}

TEST_F(SkinningTest, GpuMatchesCpuOnEverySkinnedSharedModel) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  const size_t skinned = test::for_each_imported(
      models, test::has_skins, [&](const std::filesystem::path& file, Scene& scene) {
        expect_agreement(context(), std::move(scene), file.filename().string());
      });
  EXPECT_GE(skinned, 5u);
}

TEST_F(SkinningTest, GpuMatchesCpuOnAssimpsSimpleSkin) {
  const std::filesystem::path file = "/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf";
  ASSERT_TRUE(std::filesystem::exists(file))
      << "no " << file << " (assimp-testmodels; tools/setup.sh installs it)";
  expect_agreement(context(), import_gltf(file, test::images_left_encoded()), "simple_skin.gltf");
}

// JOINTS_1/WEIGHTS_1: the tube with each vertex's first influence kept in set 0 and the others
// moved to set 1, so the second set carries most of the skinning. The passes must read it (the CPU
// twin without the second set skins differently) and agree with the CPU twin that has it.
TEST_F(SkinningTest, SecondInfluenceSetIsReadAndMatchesCpu) {
  Scene scene = make_skinned_tube_scene(31, 16, 8);
  Mesh& mesh = scene.meshes[0];
  mesh.influences[1].joints = mesh.influences[0].joints;
  mesh.influences[1].weights.resize(mesh.influences[0].weights.size());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const vec4 w = mesh.influences[0].weights[v];
    mesh.influences[0].weights[v] = vec4(w.x, 0.0f, 0.0f, 0.0f);
    mesh.influences[1].weights[v] = vec4(0.0f, w.y, w.z, w.w);
  }
  pose_scene(scene, 0, 1.5f);
  const std::vector<Spatial> bones = bone_spatials(scene, scene.skins[0]);
  Mesh first_set_only = mesh;
  first_set_only.influences[1] = {};
  const DualQuatSkinned with = skin_dual_quaternion(mesh, bones);
  const DualQuatSkinned without = skin_dual_quaternion(first_set_only, bones);
  float moved = 0.0f;
  for (size_t v = 0; v < mesh.vertex_count(); ++v)
    moved = std::max(moved, glm::length(with.positions[v] - without.positions[v]));
  EXPECT_GT(moved, 0.01f) << "the second set should change the skinning of the twisted tube";
  expect_agreement(context(), std::move(scene), "tube, two influence sets");
}

// The candy-wrapper test: a tube along x bound to two bones, the far bone twisted about the tube's
// axis. Linear blending averages the two rotations' matrices, which shrinks the tube where the
// weights are even (at 180 degrees to a point); dual quaternions blend the rotations themselves and
// keep the cross-section. Measured on the GPU passes' output: the mean distance from the axis of
// the ring halfway along.
Scene twisted_tube(float twist_degrees) {
  constexpr int rings = 41, sides = 24;
  constexpr float length = 2.0f, radius = 0.25f;
  Mesh tube;
  tube.name = "tube";
  for (int r = 0; r < rings; ++r) {
    const float x = length * float(r) / float(rings - 1);
    // Bone 1's weight rises smoothly from 0 to 1 over the middle half of the tube.
    const float u = glm::clamp((x - 0.5f) / 1.0f, 0.0f, 1.0f);
    const float w1 = u * u * (3.0f - 2.0f * u);
    for (int k = 0; k < sides; ++k) {
      const float a = 6.2831853f * float(k) / float(sides);
      const vec3 normal(0.0f, std::cos(a), std::sin(a));
      tube.positions.push_back(vec3(x, 0.0f, 0.0f) + radius * normal);
      tube.tangent_frames.push_back(tangent_frame_from_normal(normal));
      tube.uv_sets[0].push_back(vec2(x / length, float(k) / float(sides)));
      tube.influences[0].joints.push_back(u16vec4(0, 1, 0, 0));
      tube.influences[0].weights.push_back(vec4(1.0f - w1, w1, 0.0f, 0.0f));
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int k = 0; k < sides; ++k) {
      const uint32_t a = uint32_t(r * sides + k), b = uint32_t(r * sides + (k + 1) % sides);
      const uint32_t c = a + sides, d = b + sides;
      tube.indices.insert(tube.indices.end(), {a, c, b, b, c, d});
    }
  }
  Scene scene;
  scene.name = "twisted tube";
  scene.meshes.push_back(tube);
  scene.materials.push_back(Material{});
  Node root, tip;
  root.name = "root";
  tip.name = "tip";
  tip.parent = 0;
  tip.local = Spatial{glm::angleAxis(glm::radians(twist_degrees), vec3(1, 0, 0)), vec3(0), 1.0f};
  scene.nodes = {root, tip};
  update_world(scene);
  scene.skins.push_back(Skin{"tube skin", {0, 1}, {Spatial{}, Spatial{}}});
  Instance instance{"tube", 0, 0, Spatial{}, 0};
  instance.skin = 0;
  scene.instances.push_back(instance);
  return scene;
}

TEST_F(SkinningTest, DualQuaternionsKeepTheVolumeWhereLinearBlendingCollapses) {
  std::printf("twist | mid-tube radius, dual quaternion | linear blend | (rest radius 0.25)\n");
  for (float twist : {0.0f, 90.0f, 150.0f, 179.0f}) {
    const Scene scene = twisted_tube(twist);
    GpuScene gpu_scene(context(), scene, nullptr, GpuSceneOptions{VertexFormat::compact, true});
    SkinningPass pass(context());
    gpu::submit_and_wait(context(), "skinning the tube", [&](VkCommandBuffer cmd) {
      pass.record(cmd, gpu_scene, TangentPath::quat);
      pass.record(cmd, gpu_scene, TangentPath::tbn);
    });
    const GpuSkinnedInstance& s = gpu_scene.skinned()[0];
    const size_t n = scene.meshes[0].vertex_count();
    const auto dq = test::read_vec4s(context(), s.positions, n);
    const auto lbs = test::read_vec4s(context(), s.lbs_positions, n);
    const auto mid_ring_radius = [&](const std::vector<vec4>& p) {
      float sum = 0.0f;
      for (size_t k = 0; k < 24; ++k) {
        const vec4 q = p[20 * 24 + k];  // ring 20 of 41: x = 1, both weights 0.5
        sum += std::sqrt(q.y * q.y + q.z * q.z);
      }
      return sum / 24.0f;
    };
    const float r_dq = mid_ring_radius(dq), r_lbs = mid_ring_radius(lbs);
    std::printf("%5.0f | %.4f | %.4f\n", double(twist), double(r_dq), double(r_lbs));
    EXPECT_NEAR(r_dq, 0.25f, 1e-4f) << twist;  // dual quaternions: the radius kept
    // Linear blending: the halfway average of two rotations by +-t/2 shrinks the radius by
    // cos(t/2).
    EXPECT_NEAR(r_lbs, 0.25f * std::cos(glm::radians(twist) / 2.0f), 1e-3f) << twist;
    if (twist >= 150.0f) {
      EXPECT_LT(r_lbs, 0.3f * r_dq) << twist;
    }
  }
}

}  // namespace
}  // namespace versor::render
