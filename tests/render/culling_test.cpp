// Culling on the GPU against drawing everything, and against the CPU's frustum test: along camera
// paths inside a grid of copies (turning all the way round, so that copies cross every side plane
// of the view, and moving past copies close to the near plane) the culled picture is the
// unculled one pixel for pixel, forward and deferred, perspective and orthographic; the number of
// copies the GPU keeps is the CPU's count (sphere_in_view); the picture changes when culling keeps
// nothing (so the indirect draws are what is drawn).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>

#include "gpu_test.h"
#include "versor/gpu/commands.h"
#include "versor/render/offscreen_renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/grid_scene.h"
#include "versor/scene/view_culling.h"

namespace versor::render {
namespace {

using CullingTest = test::GpuTest;

constexpr VkExtent2D kSize{256, 160};

// The copies the culling pass kept for the camera in the last frame (its counts, summed).
uint32_t kept_by_gpu(gpu::Context& context, const GpuScene& scene) {
  const DrawBatches& b = scene.batches();
  const uint32_t n = uint32_t(b.batches().size());
  gpu::Buffer readback(context, VkDeviceSize(n) * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       gpu::MemoryUsage::readback, "culling counts read back");
  gpu::submit_and_wait(context, "reading the culling counts", [&](VkCommandBuffer cmd) {
    const VkBufferCopy region{VkDeviceSize(b.first_count(DrawBatches::kCameraView)) * 4, 0,
                              VkDeviceSize(n) * 4};
    vkCmdCopyBuffer(cmd, b.counts().handle(), readback.handle(), 1, &region);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  std::vector<uint32_t> counts(n);
  std::memcpy(counts.data(), readback.mapped(), counts.size() * 4);
  return std::accumulate(counts.begin(), counts.end(), 0u);
}

bool same_pixels(const gpu::RgbaImage& a, const gpu::RgbaImage& b, size_t* differing) {
  *differing = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4)
    *differing += std::memcmp(&a.pixels[i], &b.pixels[i], 4) != 0;
  return *differing == 0;
}

TEST_F(CullingTest, TheCulledPictureIsTheUnculledOneAlongCameraPaths) {
  ASSERT_TRUE(context().indirect_draws()) << "the device cannot draw indirectly with a count";
  Scene grid = make_grid_scene(make_default_scene(), 6);
  GpuScene gpu_scene(context(), grid);
  OffscreenRenderer renderer(context(), kSize);
  ViewOptions culled, unculled;
  unculled.culling = false;
  size_t frames = 0, worst = 0;
  uint32_t fewest = UINT32_MAX, most = 0;
  // Forward at every position, deferred at every other one.
  size_t positions = 0;
  const auto check = [&](const char* where) {
    const bool deferred_too = positions++ % 2 == 0;
    for (const LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
      if (path == LightingPath::deferred && !deferred_too) continue;
      const auto a = renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, culled);
      const uint32_t kept = kept_by_gpu(context(), gpu_scene);
      const size_t expected = count_in_view(grid, float(kSize.width) / float(kSize.height));
      EXPECT_EQ(kept, expected) << where;
      fewest = std::min(fewest, kept);
      most = std::max(most, kept);
      const auto b =
          renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, unculled);
      size_t differing = 0;
      EXPECT_TRUE(same_pixels(a, b, &differing)) << where << ": " << differing << " pixels";
      worst = std::max(worst, differing);
      ++frames;
    }
  };
  // Turning round inside the grid: copies cross the left and right planes.
  for (int k = 0; k < 8; ++k) {
    view_grid_from_inside(grid, float(k) * 0.785398f);
    check("inside, turning");
  }
  // Walking along a row, close past copies (they cross the near plane) and looking down (top
  // and bottom planes).
  const Bounds box = world_bounds(grid);
  for (int k = 0; k < 4; ++k) {
    const float x = box.min.x + (box.max.x - box.min.x) * (0.2f + 0.2f * float(k));
    const vec3 eye(x, 0.6f, 0.0f);
    grid.camera.camera_to_world = look_at(eye, eye + vec3(0.3f, -0.6f - 0.3f * float(k), -1.0f));
    check("walking");
  }
  // An orthographic camera from above, half the grid in view.
  grid.camera.orthographic = true;
  grid.camera.half_height = 0.25f * (box.max.z - box.min.z);
  grid.camera.near_plane = 0.1f;
  grid.camera.far_plane = 40.0f;
  grid.camera.camera_to_world =
      look_at(vec3(box.max.x * 0.5f, 20.0f, 0.0f), vec3(box.max.x * 0.5f, 0.0f, 0.0f),
              vec3(0.0f, 0.0f, -1.0f));
  check("orthographic");
  std::printf(
      "%zu frames of a 6 x 6 grid (%zu instances): the GPU kept %u to %u, the CPU's count each "
      "time; culled against unculled: %zu pixels differ at most\n",
      frames, grid.instances.size(), fewest, most, worst);
  EXPECT_LT(fewest, grid.instances.size() / 3) << "the paths never cull much";
}

// Shadowed, each shadow view culls its own casters: the picture is the unculled one, from inside
// the grid and from outside, forward and deferred.
TEST_F(CullingTest, ShadowViewsCullTheirOwnCasters) {
  Scene grid = make_grid_scene(make_default_scene(), 4);
  GpuSceneOptions shadowed;
  shadowed.shadows.enabled = true;
  GpuScene gpu_scene(context(), grid, nullptr, shadowed);
  OffscreenRenderer renderer(context(), kSize);
  ViewOptions unculled;
  unculled.culling = false;
  size_t worst = 0;
  for (const bool inside : {true, false}) {
    if (inside)
      view_grid_from_inside(grid, 0.5f);
    else
      view_grid_from_outside(grid);
    for (const LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
      const auto a = renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path);
      ASSERT_FALSE(gpu_scene.shadows().plan().views.empty());
      const auto b =
          renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, unculled);
      size_t differing = 0;
      EXPECT_TRUE(same_pixels(a, b, &differing))
          << (inside ? "inside" : "outside") << ": " << differing << " pixels";
      worst = std::max(worst, differing);
    }
  }
  std::printf("a shadowed 4 x 4 grid, culled against unculled: %zu pixels differ at most\n", worst);
}

TEST_F(CullingTest, WhatTheIndirectDrawsDrawIsThePicture) {
  Scene scene = make_default_scene();
  GpuScene gpu_scene(context(), scene);
  OffscreenRenderer renderer(context(), kSize);
  const auto seen = renderer.render(gpu_scene, scene);
  EXPECT_EQ(kept_by_gpu(context(), gpu_scene), 3u);
  // Looking away: the culling pass keeps nothing, and nothing is drawn.
  scene.camera.camera_to_world = look_at(vec3(0, 1, 60), vec3(0, 1, 100));
  const auto away = renderer.render(gpu_scene, scene);
  EXPECT_EQ(kept_by_gpu(context(), gpu_scene), 0u);
  size_t differing = 0;
  EXPECT_FALSE(same_pixels(seen, away, &differing));
  for (size_t i = 0; i < away.pixels.size(); i += 4)
    ASSERT_EQ(std::memcmp(&away.pixels[i], &away.pixels[0], 4), 0) << "something was drawn";
}

}  // namespace
}  // namespace versor::render
