// The quaternion pipeline against the reference pipeline (NORMAL/TANGENT + matrices) on the same
// scene: the pictures must agree within a stated threshold. And the negative control: with the
// handedness bit ignored, the mirror test model must fail that threshold.
#include <gtest/gtest.h>

#include <cstdio>

#include "agreement.h"
#include "assets.h"
#include "coverage.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "path_pictures.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using FrameAgreementTest = test::GpuTest;

image_metric::Comparison compare_frames(gpu::Context& context, const Scene& quat_scene,
                                        const Scene& tbn_scene) {
  OffscreenRenderer renderer(context, {320, 240});
  GpuScene quat_gpu(context, quat_scene);
  // The reference pipeline reads only float streams: no compact stream to encode.
  GpuScene tbn_gpu(context, tbn_scene, nullptr, GpuSceneOptions{VertexFormat::float32, true});
  const gpu::RgbaImage quat = renderer.render(quat_gpu, quat_scene, nullptr, TangentPath::quat);
  const gpu::RgbaImage tbn = renderer.render(tbn_gpu, tbn_scene, nullptr, TangentPath::tbn);
  EXPECT_GT(test::covered_fraction(quat), test::kMinimumCoverage) << quat_scene.name << ": blank";
  EXPECT_GT(test::covered_fraction(tbn), test::kMinimumCoverage) << tbn_scene.name << ": blank";
  return image_metric::compare(tbn, quat, test::kAgreement);
}

TEST_F(FrameAgreementTest, DefaultSceneAgrees) {
  const Scene scene = make_default_scene();
  const auto c = compare_frames(context(), scene, scene);
  std::printf("default scene quat vs tbn: %s\n", c.summary(test::kAgreement).c_str());
  EXPECT_TRUE(c.passed) << c.summary(test::kAgreement);
}

TEST_F(FrameAgreementTest, EverySharedModelAgrees) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  for (const auto& file : models) {
    const Scene scene = test::load_framed(file, test::images_left_encoded());
    const auto c = compare_frames(context(), scene, scene);
    std::printf("%-28s quat vs tbn: %s\n", file.filename().string().c_str(),
                c.summary(test::kAgreement).c_str());
    EXPECT_TRUE(c.passed) << file << ": " << c.summary(test::kAgreement);
  }
}

// Skinned and animated: the quaternion pipeline (dual-quaternion skinning) against the reference
// (linear blend skinning with matrices) at several times of every animation, and the deferred
// pipeline against the forward one. Dual quaternions and linear blending give different shapes
// where a vertex blends joints that turn far apart (CesiumMan's and SimpleSkin's bends: the
// candy-wrapper effect, measured in skinning_test.cpp), so quat vs tbn is checked on the models
// whose skins keep blended joints close (Fox, RiggedFigure, RiggedSimple); deferred vs forward on
// every skinned model.
TEST_F(FrameAgreementTest, AnimatedSkinnedModelsAgree) {
  for (const char* model :
       {"Fox/Fox.glb", "RiggedFigure/RiggedFigure.glb", "RiggedSimple/RiggedSimple.glb",
        "CesiumMan/CesiumMan.glb", "SimpleSkin/SimpleSkin.gltf"}) {
    const auto file = test::asset_model(model);
    VERSOR_REQUIRE_MODEL(file);
    Scene scene = test::load_framed(file, test::images_left_encoded());
    const bool blends_close = std::string(model).find("CesiumMan") == std::string::npos &&
                              std::string(model).find("SimpleSkin") == std::string::npos;
    for (size_t a = 0; a < scene.animations.size(); ++a) {
      for (float t : {0.4f, 1.1f}) {
        pose_scene(scene, a, t);
        use_default_view(scene);
        OffscreenRenderer renderer(context(), {320, 240});
        GpuScene gpu(context(), scene);
        const test::PathPictures drawn = test::draw_paths(renderer, gpu, scene);
        std::printf("%-14s animation %zu at %.1f s: quat vs tbn %s\n%42s deferred vs forward %s\n",
                    file.stem().string().c_str(), a, double(t),
                    drawn.tangents.summary(test::kAgreement).c_str(), "",
                    drawn.lighting.summary(test::kAgreement).c_str());
        if (blends_close) {
          EXPECT_TRUE(drawn.tangents.passed) << model << " " << a << " " << t;
        }
        EXPECT_TRUE(drawn.lighting.passed) << model << " " << a << " " << t;
      }
    }
  }
}

TEST_F(FrameAgreementTest, IgnoringHandednessFailsOnTheMirrorTest) {
  const auto file = test::asset_model("NormalTangentMirrorTest/NormalTangentMirrorTest.glb");
  VERSOR_REQUIRE_MODEL(file);
  for (ShadingModel shading : {ShadingModel::phong, ShadingModel::pbr}) {
    Scene scene = test::load_framed(file, test::images_left_encoded());
    scene.shading = shading;
    Scene flipped = scene;
    for (Mesh& mesh : flipped.meshes) {
      for (TangentFrame& frame : mesh.tangent_frames) frame.handedness = 1.0f;  // the bit ignored
    }
    const auto good = compare_frames(context(), scene, scene);
    const auto bad = compare_frames(context(), flipped, scene);
    std::printf("%s: mirror test with the handedness bit: %s\nwithout it: %s\n",
                to_string(shading).c_str(), good.summary(test::kAgreement).c_str(),
                bad.summary(test::kAgreement).c_str());
    EXPECT_TRUE(good.passed) << to_string(shading);
    EXPECT_FALSE(bad.passed) << to_string(shading);
    // The chapter's claim, in its own shading model: far beyond the threshold. (The
    // metallic-roughness picture is darker where the normals go wrong, so it fails by less.)
    if (shading == ShadingModel::phong) {
      EXPECT_GT(bad.failing_fraction, 10 * test::kAgreement.max_failing_fraction);
    }
  }
}

}  // namespace
}  // namespace versor::render
