// The quaternion pipeline against the reference pipeline (NORMAL/TANGENT + matrices) on the same
// scene: the pictures must agree within a stated threshold. And the negative control: with the
// handedness bit ignored, the mirror test model must fail that threshold.
#include <gtest/gtest.h>

#include <cstdio>

#include "assets.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "versor/render/offscreen_renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using FrameAgreementTest = test::GpuTest;

// Per-vertex tangent-space light and view vectors (quaternion path) and per-fragment world-space
// ones (reference) round differently at highlights and silhouettes: at most 0.25% of the pixels
// may differ by more than 5/255 (the golden metric's channel tolerance). Measured worst over the
// shared models at 320x240: 0.099% (WaterBottle).
constexpr image_metric::Tolerance kAgreement{5, 0.0025};

Scene load(const std::filesystem::path& file) {
  ImportOptions options;
  options.decode_images = false;
  Scene scene = import_gltf(file, options);
  use_default_view(scene);
  return scene;
}

image_metric::Comparison compare_frames(gpu::Context& context, const Scene& quat_scene,
                                        const Scene& tbn_scene) {
  OffscreenRenderer renderer(context, {320, 240});
  GpuScene quat_gpu(context, quat_scene);
  GpuScene tbn_gpu(context, tbn_scene);
  const gpu::RgbaImage quat = renderer.render(quat_gpu, quat_scene, nullptr, FrameKind::quat);
  const gpu::RgbaImage tbn = renderer.render(tbn_gpu, tbn_scene, nullptr, FrameKind::tbn);
  return image_metric::compare(tbn, quat, kAgreement);
}

TEST_F(FrameAgreementTest, DefaultSceneAgrees) {
  const Scene scene = make_default_scene();
  const auto c = compare_frames(context(), scene, scene);
  std::printf("default scene quat vs tbn: %s\n", c.summary(kAgreement).c_str());
  EXPECT_TRUE(c.passed) << c.summary(kAgreement);
}

TEST_F(FrameAgreementTest, EverySharedModelAgrees) {
  const auto models = test::asset_models();
  if (models.empty()) GTEST_SKIP() << "no models under " << test::assets_dir();
  for (const auto& file : models) {
    const Scene scene = load(file);
    const auto c = compare_frames(context(), scene, scene);
    std::printf("%-28s quat vs tbn: %s\n", file.filename().string().c_str(),
                c.summary(kAgreement).c_str());
    EXPECT_TRUE(c.passed) << file << ": " << c.summary(kAgreement);
  }
}

TEST_F(FrameAgreementTest, IgnoringHandednessFailsOnTheMirrorTest) {
  const auto file = test::assets_dir() / "NormalTangentMirrorTest" / "NormalTangentMirrorTest.glb";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const Scene scene = load(file);
  Scene flipped = scene;
  for (Mesh& mesh : flipped.meshes) {
    for (TangentFrame& frame : mesh.frames) frame.handedness = 1.0f;  // the bit ignored
  }
  const auto good = compare_frames(context(), scene, scene);
  const auto bad = compare_frames(context(), flipped, scene);
  std::printf("mirror test with the handedness bit: %s\nwithout it: %s\n",
              good.summary(kAgreement).c_str(), bad.summary(kAgreement).c_str());
  EXPECT_TRUE(good.passed);
  EXPECT_FALSE(bad.passed);
  EXPECT_GT(bad.failing_fraction, 10 * kAgreement.max_failing_fraction);
}

}  // namespace
}  // namespace versor::render
