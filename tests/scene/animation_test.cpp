// Animation sampling against analytic values (STEP, LINEAR with slerp, CUBICSPLINE Hermite), posing
// a hierarchy as spatials, the skinned models of ../shared/assets/gltf imported with their skins
// and animations, and malformed animation and skin data refused with a message.
#include <gtest/gtest.h>

#include <cmath>

#include "assets.h"
#include "posed_models.h"
#include "versor/error.h"
#include "versor/scene/animation.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/scene.h"

namespace versor {
namespace {

AnimationChannel channel(AnimationPath path, Interpolation interpolation, std::vector<float> times,
                         std::vector<vec4> values) {
  AnimationChannel c;
  c.node = 0;
  c.path = path;
  c.interpolation = interpolation;
  c.times = std::move(times);
  c.values = std::move(values);
  return c;
}

TEST(AnimationSample, StepHoldsEachKeyUntilTheNext) {
  const auto c = channel(AnimationPath::translation, Interpolation::step, {0, 1, 2},
                         {vec4(1, 0, 0, 0), vec4(2, 0, 0, 0), vec4(3, 0, 0, 0)});
  EXPECT_EQ(sample(c, -1.0f).x, 1.0f);
  EXPECT_EQ(sample(c, 0.5f).x, 1.0f);
  EXPECT_EQ(sample(c, 1.0f).x, 2.0f);
  EXPECT_EQ(sample(c, 1.99f).x, 2.0f);
  EXPECT_EQ(sample(c, 7.0f).x, 3.0f);
}

TEST(AnimationSample, LinearTranslationLerps) {
  const auto c = channel(AnimationPath::translation, Interpolation::linear, {1, 3},
                         {vec4(0, 0, 0, 0), vec4(4, -8, 2, 0)});
  const vec4 v = sample(c, 1.5f);  // a quarter of the way
  EXPECT_NEAR(v.x, 1.0f, 1e-6f);
  EXPECT_NEAR(v.y, -2.0f, 1e-6f);
  EXPECT_NEAR(v.z, 0.5f, 1e-6f);
}

TEST(AnimationSample, LinearRotationIsSlerpAtConstantAngularSpeed) {
  // Identity to 120 degrees about z: a quarter of the time is 30 degrees under slerp (nlerp
  // would give about 25.3).
  const quat end = glm::angleAxis(glm::radians(120.0f), vec3(0, 0, 1));
  const auto c = channel(AnimationPath::rotation, Interpolation::linear, {0, 1},
                         {to_vec4(quat(1, 0, 0, 0)), to_vec4(end)});
  const quat q = from_vec4(sample(c, 0.25f));
  EXPECT_NEAR(glm::degrees(glm::angle(q)), 30.0f, 1e-3f);
  EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
  // Keys in opposite hemispheres still take the shorter arc.
  const auto flipped = channel(AnimationPath::rotation, Interpolation::linear, {0, 1},
                               {to_vec4(quat(1, 0, 0, 0)), -to_vec4(end)});
  EXPECT_NEAR(rotation_angle_between(from_vec4(sample(flipped, 0.25f)), q), 0.0f, 1e-5f);
}

TEST(AnimationSample, CubicSplineIsGltfsHermiteSpline) {
  // Keys at t = 1 and t = 3 (dt = 2), values 0 and 1, out-tangent of the first 0.5 per second,
  // in-tangent of the second -0.25 per second (glTF order per key: in, value, out).
  const auto c = channel(AnimationPath::translation, Interpolation::cubic_spline, {1, 3},
                         {vec4(9), vec4(0), vec4(0.5f), vec4(-0.25f), vec4(1), vec4(9)});
  for (float u : {0.0f, 0.25f, 0.5f, 0.9f, 1.0f}) {
    const float u2 = u * u, u3 = u2 * u, dt = 2.0f;
    const float expected = (2 * u3 - 3 * u2 + 1) * 0.0f + dt * (u3 - 2 * u2 + u) * 0.5f +
                           (-2 * u3 + 3 * u2) * 1.0f + dt * (u3 - u2) * -0.25f;
    EXPECT_NEAR(sample(c, 1.0f + dt * u).x, expected, 1e-6f) << u;
  }
}

Scene two_node_scene() {
  Scene scene;
  scene.name = "hierarchy";
  Node parent;
  parent.name = "parent";
  parent.rest.translation = vec3(1, 0, 0);
  parent.local = Spatial{quat(1, 0, 0, 0), vec3(1, 0, 0), 2.0f};
  parent.rest.scale = vec3(2.0f);
  Node child;
  child.name = "child";
  child.parent = 0;
  child.rest.translation = vec3(0, 1, 0);
  child.local = Spatial{quat(1, 0, 0, 0), vec3(0, 1, 0), 1.0f};
  scene.nodes = {parent, child};
  Animation spin;
  spin.name = "spin";
  spin.channels.push_back(channel(
      AnimationPath::rotation, Interpolation::linear, {0, 2},
      {to_vec4(quat(1, 0, 0, 0)), to_vec4(glm::angleAxis(glm::radians(120.0f), vec3(0, 0, 1)))}));
  spin.end = 2.0f;
  scene.animations.push_back(spin);
  return scene;
}

TEST(PoseScene, CombinesTheHierarchyAsSpatials) {
  Scene scene = two_node_scene();
  pose_scene(scene, 0, 1.0f);  // parent turned 60 degrees about z
  const Spatial& child = scene.nodes[1].world;
  // The child's offset (0, 1, 0), scaled by 2 and turned 60 degrees, from the parent at (1, 0, 0).
  EXPECT_NEAR(child.position.x, 1.0f - 2.0f * std::sin(glm::radians(60.0f)), 1e-5f);
  EXPECT_NEAR(child.position.y, 2.0f * std::cos(glm::radians(60.0f)), 1e-5f);
  EXPECT_NEAR(child.scale, 2.0f, 1e-6f);
  EXPECT_NEAR(glm::degrees(glm::angle(child.rotation)), 60.0f, 1e-3f);
}

TEST(PoseScene, MovesUnskinnedInstancesLightsAndCamerasWithTheirNodes) {
  Scene scene = two_node_scene();
  scene.instances.push_back(Instance{"on the child", 0, 0, Spatial{}, 1});
  PunctualLight light;
  light.node = 1;
  scene.lights.push_back(light);
  SceneCamera camera;
  camera.node = 1;
  scene.cameras.push_back(camera);
  pose_scene(scene, 0, 1.0f);
  const Spatial& child = scene.nodes[1].world;
  EXPECT_EQ(scene.instances[0].node_to_world.position, child.position);
  EXPECT_EQ(scene.instances[0].node_to_world.rotation, child.rotation);
  EXPECT_EQ(scene.lights[0].position, child.position);
  EXPECT_NEAR(glm::length(scene.lights[0].direction - child.apply_direction(vec3(0, 0, -1))), 0.0f,
              1e-6f);
  EXPECT_EQ(scene.cameras[0].camera.camera_to_world.position, child.position);
}

TEST(PoseScene, LoopsOverTheDurationOrClamps) {
  Scene looped = two_node_scene(), clamped = two_node_scene();
  pose_scene(looped, 0, 2.5f, true);    // = 0.5 s
  pose_scene(clamped, 0, 2.5f, false);  // = 2 s, the last key
  EXPECT_NEAR(glm::degrees(glm::angle(looped.nodes[0].world.rotation)), 30.0f, 1e-3f);
  EXPECT_NEAR(glm::degrees(glm::angle(clamped.nodes[0].world.rotation)), 120.0f, 1e-3f);
  EXPECT_THROW(pose_scene(looped, 1, 0.0f), Error);
}

TEST(AnimationValidation, MalformedChannelsAreRefusedWithAMessage) {
  Animation a;
  a.name = "bad";
  a.channels.push_back(channel(AnimationPath::translation, Interpolation::linear, {0, 2, 1},
                               {vec4(0), vec4(1), vec4(2)}));
  try {
    validate_animation(a, 1, "test");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("key times decrease"), std::string::npos) << e.what();
  }
  a.channels[0].times = {0, 1, 2};
  a.channels[0].interpolation = Interpolation::cubic_spline;  // needs 9 values
  EXPECT_THROW(validate_animation(a, 1, "test"), Error);
  a.channels[0].interpolation = Interpolation::linear;
  a.channels[0].node = 3;
  EXPECT_THROW(validate_animation(a, 1, "test"), Error);
}

TEST(SkinValidation, AJointIndexBeyondTheSkinIsRefused) {
  Scene scene = two_node_scene();
  Mesh mesh;
  mesh.name = "strip";
  mesh.positions = {vec3(0), vec3(1, 0, 0), vec3(0, 1, 0)};
  mesh.tangent_frames.assign(3, TangentFrame{});
  mesh.uv_sets[0].assign(3, vec2(0));
  mesh.indices = {0, 1, 2};
  mesh.influences[0].joints = {u16vec4(0), u16vec4(1, 0, 0, 0), u16vec4(5, 0, 0, 0)};
  mesh.influences[0].weights.assign(3, vec4(1, 0, 0, 0));
  scene.meshes.push_back(mesh);
  scene.materials.push_back(Material{});
  Instance instance{"strip", 0, 0, Spatial{}, 0};
  instance.skin = 0;
  scene.instances.push_back(instance);
  scene.skins.push_back(Skin{"two joints", {0, 1}, {Spatial{}, Spatial{}}});
  try {
    validate(scene);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2 names joint 5"), std::string::npos) << e.what();
  }
}

TEST(SkinnedAssets, ImportWithSkinsAndAnimationsThatPose) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  const size_t skinned_models = test::for_each_imported(
      models, test::has_skins, [](const std::filesystem::path& file, Scene& scene) {
        EXPECT_FALSE(scene.animations.empty()) << file;
        test::for_each_pose(scene, {0.0f, 0.37f, 1.0f, 2.5f}, [&](size_t, float) {
          for (const Skin& skin : scene.skins) {
            for (const Spatial& bone : bone_spatials(scene, skin)) {
              ASSERT_TRUE(std::isfinite(bone.position.x) && bone.scale > 0.0f) << file;
              ASSERT_NEAR(glm::length(bone.rotation), 1.0f, 1e-3f) << file;
            }
          }
        });
        if (::testing::Test::HasFatalFailure()) return;
        std::printf("%-24s %zu skin(s), %zu joints, %zu animation(s), first %.2f s\n",
                    file.filename().string().c_str(), scene.skins.size(),
                    scene.skins[0].joints.size(), scene.animations.size(),
                    double(scene.animations[0].duration()));
      });
  EXPECT_GE(skinned_models, 5u);  // CesiumMan, Fox, RiggedFigure, RiggedSimple, SimpleSkin
}

}  // namespace
}  // namespace versor
