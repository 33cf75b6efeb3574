// Posed bounds against the CPU's own posing: at several times of every animation of every shared
// model, each vertex as the CPU skins (dual quaternions) or morphs it lies inside its instance's
// posed_bounds, and the box stays near the vertices' own (a box of the whole scene would pass the
// first check). Also a tube bent far from its bind pose, whose bind-pose box would miss it.
#include <gtest/gtest.h>

#include <cstdio>

#include "assets.h"
#include "posed_models.h"
#include "versor/geometry/morphing.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/geometry/skinning.h"
#include "versor/scene/animation.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/posed_bounds.h"

namespace versor {
namespace {

struct Check {
  size_t outside = 0, vertices = 0;
  float worst_growth = 0.0f;  // box diagonal over the posed vertices' own box diagonal
};

void check_instance(const Scene& scene, const Instance& instance, Check& check) {
  const Mesh& mesh = scene.meshes[instance.mesh];
  const Bounds box = posed_bounds(pose_bounds_basis(mesh), scene, instance);
  Mesh posed = mesh;
  if (mesh.morphed()) {
    Morphed m = morph(mesh, morph_weights(scene, instance));
    posed.positions = m.positions;
    posed.tangent_frames = m.tangent_frames;
  }
  std::vector<vec3> world;
  if (instance.skin >= 0) {
    world = skin_dual_quaternion(posed, bone_spatials(scene, scene.skins[size_t(instance.skin)]))
                .positions;
  } else {
    for (size_t c = 0; c < instance.copy_count(); ++c)
      for (const vec3& p : posed.positions)
        world.push_back(instance.copy_to_world(c).apply_point(p));
  }
  if (world.empty()) return;
  Bounds tight{world[0], world[0]};
  for (const vec3& p : world) {
    tight = {glm::min(tight.min, p), glm::max(tight.max, p)};
    // A relative epsilon for float rounding of the corners' transforms.
    const vec3 slack = 1e-4f * (glm::abs(box.min) + glm::abs(box.max) + 1.0f);
    if (glm::any(glm::lessThan(p, box.min - slack)) ||
        glm::any(glm::greaterThan(p, box.max + slack)))
      ++check.outside;
  }
  check.vertices += world.size();
  const float tight_size = glm::length(tight.max - tight.min);
  if (tight_size > 0.0f)
    check.worst_growth = std::max(check.worst_growth, glm::length(box.max - box.min) / tight_size);
}

TEST(PosedBounds, HoldEveryPosedVertexOfEverySharedModel) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  const size_t animated = test::for_each_imported(
      models, test::has_animations, [](const std::filesystem::path& file, Scene& scene) {
        Check check;
        test::for_each_pose(scene, {0.0f, 0.37f, 0.9f, 1.7f, 3.1f}, [&](size_t, float) {
          for (const Instance& instance : scene.instances) check_instance(scene, instance, check);
        });
        std::printf("%-32s %8zu posed vertices, %zu outside, box up to %.2fx the vertices' own\n",
                    file.filename().string().c_str(), check.vertices, check.outside,
                    double(check.worst_growth));
        EXPECT_EQ(check.outside, 0u) << file;
        EXPECT_LT(check.worst_growth, 3.0f) << file;
      });
  EXPECT_GE(animated, 5u);
}

// A tube on two joints, the far half bent 120 degrees: its far end is nowhere near where the bind
// pose put it.
TEST(PosedBounds, FollowABendFarFromTheBindPose) {
  Scene scene;
  scene.name = "bent tube";
  scene.meshes = {skinned_tube(2.0f, 0.1f, 21, 8, 2)};
  scene.materials = {Material{}};
  Node root, tip;
  root.name = "root";
  tip.name = "tip";
  tip.parent = 0;
  root.local = Spatial{quat(1, 0, 0, 0), vec3(0.5f, 0, 0), 1.0f};
  tip.local = Spatial{glm::angleAxis(glm::radians(120.0f), vec3(0, 0, 1)), vec3(1.0f, 0, 0), 1.0f};
  scene.nodes = {root, tip};
  update_world(scene);
  scene.skins.push_back(Skin{"tube skin",
                             {0, 1},
                             {Spatial{quat(1, 0, 0, 0), vec3(-0.5f, 0, 0), 1.0f},
                              Spatial{quat(1, 0, 0, 0), vec3(-1.5f, 0, 0), 1.0f}}});
  Instance instance{"tube", 0, 0, Spatial{}, -1};
  instance.skin = 0;
  scene.instances.push_back(instance);
  Check check;
  check_instance(scene, instance, check);
  EXPECT_EQ(check.outside, 0u);
  EXPECT_LT(check.worst_growth, 3.0f);
  // The bent end reaches well above y = 0.1, where the bind-pose box ends.
  const Bounds box = posed_bounds(pose_bounds_basis(scene.meshes[0]), scene, instance);
  EXPECT_GT(box.max.y, 0.5f);
}

}  // namespace
}  // namespace versor
