// Levels of detail chosen on the GPU (cull.comp.glsl): a copy is drawn at the coarsest level whose
// error, projected from the distance of its bounding sphere's nearest point, covers at most
// ViewOptions::lod_error_pixels. Just inside and just outside each switching distance (worked out
// here on the CPU from the level's error and the projection) the culling pass picks the level
// the CPU expects, and at the switch the coarser level's picture agrees with the finest level's
// within the agreement thresholds.
#include <gtest/gtest.h>

#include <cstring>

#include "agreement.h"
#include "assets.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "versor/geometry/bounding_sphere.h"
#include "versor/gpu/commands.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/levels_of_detail.h"

namespace versor::render {
namespace {

using LevelsOfDetailTest = test::GpuTest;

constexpr VkExtent2D kSize{320, 240};

// Per batch, the copies the camera drew in the last frame (both occlusion phases).
std::vector<uint32_t> drawn_per_batch(gpu::Context& context, const GpuScene& scene) {
  std::vector<uint32_t> counts = scene.batches().read_counts(context, DrawBatches::kCameraView);
  const std::vector<uint32_t> late =
      scene.batches().read_counts(context, DrawBatches::kCameraLateView);
  for (size_t b = 0; b < counts.size(); ++b) counts[b] += late[b];
  return counts;
}

// The fraction of the pixels the model covers (in either picture) that differ by more than the
// agreement's channel tolerance.
double differing_share_of_model(const gpu::RgbaImage& a, const gpu::RgbaImage& b,
                                const gpu::RgbaImage& background) {
  size_t covered = 0, differing = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4) {
    if (std::memcmp(&a.pixels[i], &background.pixels[i], 4) == 0 &&
        std::memcmp(&b.pixels[i], &background.pixels[i], 4) == 0)
      continue;
    ++covered;
    for (size_t c = 0; c < 3; ++c)
      if (std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])) >
          int(test::kAgreement.channel_tolerance)) {
        ++differing;
        break;
      }
  }
  return covered ? double(differing) / double(covered) : 0.0;
}

TEST_F(LevelsOfDetailTest, EachSwitchPicksTheExpectedLevelAndLooksLikeTheFinest) {
  const auto file = test::asset_model("Avocado/Avocado.gltf");
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = import_gltf(file);
  ASSERT_GT(add_levels_of_detail(scene).levels, 0u);
  ASSERT_EQ(scene.instances.size(), 1u);
  const Instance& avocado = scene.instances[0];
  const std::vector<MeshLevel>& levels = scene.levels_of_detail[avocado.mesh];
  const Sphere sphere = moved(avocado.node_to_world, bounding_sphere(scene.meshes[avocado.mesh]));
  const float scale = avocado.node_to_world.scale;
  scene.camera.orthographic = false;
  scene.camera.near_plane = 0.01f * sphere.radius;
  const vec4 p = scene.camera.projection_parameters(float(kSize.width) / float(kSize.height));
  const float pixels_per_unit = p.y * 0.5f * float(kSize.height);  // at distance 1

  GpuScene gpu_scene(context(), scene);
  OffscreenRenderer renderer(context(), kSize);
  ViewOptions lod, finest;
  finest.lod_error_pixels = 0.0f;
  const uint32_t base = [&] {
    for (uint32_t b = 0; b < gpu_scene.batches().batches().size(); ++b)
      if (gpu_scene.batches().batches()[b].mesh == avocado.mesh) return b;
    return 0u;
  }();
  const auto view_from = [&](float distance) {
    scene.camera.camera_to_world =
        look_at(sphere.centre + vec3(0.0f, 0.0f, distance), sphere.centre);
  };
  // Looking away: the background alone, to tell the model's pixels.
  scene.camera.camera_to_world =
      look_at(sphere.centre + vec3(0, 0, 1), sphere.centre + vec3(0, 0, 2));
  const gpu::RgbaImage background =
      renderer.render(gpu_scene, scene, nullptr, TangentPath::quat, LightingPath::forward, {}, lod);
  for (size_t k = 0; k < levels.size(); ++k) {
    // Level k + 1 takes over where its error covers lod_error_pixels (1) at the sphere's near
    // point: distance - radius = error * scale * pixels_per_unit / 1.
    const float switching =
        sphere.radius + levels[k].error * scale * pixels_per_unit / lod.lod_error_pixels;
    for (const float side : {0.98f, 1.02f}) {
      view_from(switching * side);
      const auto picture = renderer.render(gpu_scene, scene, nullptr, TangentPath::quat,
                                           LightingPath::forward, {}, lod);
      const std::vector<uint32_t> drawn = drawn_per_batch(context(), gpu_scene);
      const uint32_t expected = base + uint32_t(side < 1.0f ? k : k + 1);
      for (uint32_t b = base; b <= base + levels.size(); ++b)
        EXPECT_EQ(drawn[b], b == expected ? 1u : 0u)
            << "level " << b - base << " at " << side << " x the switch to level " << k + 1;
      if (side < 1.0f) continue;
      const auto reference = renderer.render(gpu_scene, scene, nullptr, TangentPath::quat,
                                             LightingPath::forward, {}, finest);
      EXPECT_EQ(drawn_per_batch(context(), gpu_scene)[base], 1u) << "the finest level";
      const auto c = image_metric::compare(reference, picture, test::kAgreement);
      const double model_share = differing_share_of_model(reference, picture, background);
      std::printf(
          "switch to level %zu at %.3f (error %.5f): against the finest level %s; %.2f%% "
          "of the model's pixels over %u/255\n",
          k + 1, double(switching), double(levels[k].error), c.summary(test::kAgreement).c_str(),
          100.0 * model_share, test::kAgreement.channel_tolerance);
      EXPECT_TRUE(c.passed) << "level " << k + 1 << ": " << c.summary(test::kAgreement);
      EXPECT_GT(c.failing_pixels, 0u) << "level " << k + 1 << " looks exactly like the finest";
    }
  }
}

}  // namespace
}  // namespace versor::render
