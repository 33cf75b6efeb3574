// Culling on the GPU against drawing everything, and against the CPU's frustum test: along camera
// paths inside a grid of copies (turning all the way round, so that copies cross every side plane
// of the view, and moving past copies close to the near plane) the culled picture is the
// unculled one pixel for pixel, forward and deferred, perspective and orthographic; the number of
// copies the GPU keeps is the CPU's count (sphere_in_view); the picture changes when culling keeps
// nothing (so the indirect draws are what is drawn). Occlusion: copies behind a wall, along a
// camera path that moves them in and out of its shadow, are culled and the picture stays the
// unculled one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>

#include "gpu_test.h"
#include "versor/geometry/bounding_sphere.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/gpu/commands.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/grid_scene.h"
#include "versor/scene/view_culling.h"

namespace versor::render {
namespace {

using CullingTest = test::GpuTest;

constexpr VkExtent2D kSize{256, 160};

// The copies the culling pass kept in view `view`'s region in the last frame.
uint32_t kept_by_gpu(gpu::Context& context, const GpuScene& scene,
                     uint32_t view = DrawBatches::kCameraView) {
  const std::vector<uint32_t> counts = scene.batches().read_counts(context, view);
  return std::accumulate(counts.begin(), counts.end(), 0u);
}

// What the camera drew in both occlusion phases.
uint32_t drawn_by_camera(gpu::Context& context, const GpuScene& scene) {
  return kept_by_gpu(context, scene, DrawBatches::kCameraView) +
         kept_by_gpu(context, scene, DrawBatches::kCameraLateView);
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
  culled.occlusion = false;  // the frustum alone, whose count the CPU knows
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
      // Each view keeps the casters in it whose shadow can fall in the camera's view: the CPU's
      // count (sphere_in_view, shadow_reaches_view), fewer than in the view from inside.
      const vec4 camera =
          grid.camera.projection_parameters(float(kSize.width) / float(kSize.height));
      const auto& views = gpu_scene.shadows().plan().views;
      size_t in_views = 0, reaching = 0;
      for (uint32_t v = 0; v < views.size(); ++v) {
        size_t expected = 0;
        for (const Instance& instance : grid.instances) {
          const Sphere mesh_sphere = bounding_sphere(grid.meshes[instance.mesh]);
          for (size_t k = 0; k < instance.copy_count(); ++k) {
            const Sphere s = moved(instance.copy_to_world(k), mesh_sphere);
            if (!sphere_in_view(views[v].light_to_world, views[v].projection, s)) continue;
            ++in_views;
            if (!shadow_reaches_view(views[v].light_to_world, views[v].projection,
                                     grid.camera.camera_to_world, camera, s))
              continue;
            ++expected;
          }
        }
        reaching += expected;
        EXPECT_EQ(kept_by_gpu(context(), gpu_scene, DrawBatches::shadow_view(v)), expected)
            << (inside ? "inside" : "outside") << ", shadow view " << v;
      }
      if (inside) {
        EXPECT_LT(reaching, in_views) << "no caster was too far from the camera's view";
      }
      std::printf("%s, %s: %zu casters in the shadow views, %zu of them reaching the view\n",
                  inside ? "inside" : "outside", to_string(path).c_str(), in_views, reaching);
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
  EXPECT_EQ(drawn_by_camera(context(), gpu_scene), 3u);
  // Looking away: the culling pass keeps nothing, and nothing is drawn.
  scene.camera.camera_to_world = look_at(vec3(0, 1, 60), vec3(0, 1, 100));
  const auto away = renderer.render(gpu_scene, scene);
  EXPECT_EQ(drawn_by_camera(context(), gpu_scene), 0u);
  size_t differing = 0;
  EXPECT_FALSE(same_pixels(seen, away, &differing));
  for (size_t i = 0; i < away.pixels.size(); i += 4)
    ASSERT_EQ(std::memcmp(&away.pixels[i], &away.pixels[0], 4), 0) << "something was drawn";
}

// The grid with a wall standing between it and the camera: a double-sided square as wide as half
// the grid and as tall as its copies, just in front of the grid's near edge.
Scene walled_grid() {
  Scene grid = make_grid_scene(make_default_scene(), 6);
  const Bounds box = world_bounds(grid);
  const float width = 0.5f * (box.max.x - box.min.x), height = box.max.y - box.min.y;
  Material wall_material = grid.materials.front();
  wall_material.double_sided = true;
  grid.materials.push_back(wall_material);
  grid.meshes.push_back(ground_plane(1.0f, 1.0f));
  Instance wall;
  wall.name = "wall";
  wall.mesh = uint32_t(grid.meshes.size() - 1);
  wall.material = uint32_t(grid.materials.size() - 1);
  // The plane faces +y: stood up to face +z, scaled to `width`, its foot on the ground.
  wall.node_to_world.rotation = glm::angleAxis(1.5707963f, vec3(1.0f, 0.0f, 0.0f));
  wall.node_to_world.scale = std::max(width, height * 1.2f);
  wall.node_to_world.position =
      vec3(0.5f * (box.min.x + box.max.x), box.min.y + 0.5f * wall.node_to_world.scale,
           box.max.z + 0.05f * (box.max.z - box.min.z));
  grid.instances.push_back(wall);
  return grid;
}

TEST_F(CullingTest, CopiesBehindAWallAreCulledAndThePictureStaysTheUnculledOne) {
  Scene grid = walled_grid();
  const Bounds box = world_bounds(grid);
  const Instance& wall = grid.instances.back();
  GpuScene gpu_scene(context(), grid);
  OffscreenRenderer renderer(context(), kSize);
  ViewOptions occluding, frustum_only, unculled;
  occluding.occlusion_min_copies = 0;  // this grid has fewer copies than occlusion waits for
  frustum_only.occlusion = false;
  unculled.culling = false;
  size_t frames = 0, worst = 0, hidden_total = 0, hidden_most = 0;
  // The camera walks sideways in front of the wall, so that copies pass into and out of its
  // shadow from frame to frame (what was visible last frame is hidden now and the other way
  // round), then looks through it with an orthographic camera.
  const auto check = [&](const char* where, LightingPath path) {
    const auto with_occlusion =
        renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, occluding);
    const uint32_t drawn = drawn_by_camera(context(), gpu_scene);
    renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, frustum_only);
    const uint32_t in_view = kept_by_gpu(context(), gpu_scene);
    const auto all =
        renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, unculled);
    size_t differing = 0;
    EXPECT_TRUE(same_pixels(with_occlusion, all, &differing))
        << where << " (" << to_string(path) << "): " << differing << " pixels";
    EXPECT_LE(drawn, in_view) << where;
    worst = std::max(worst, differing);
    hidden_total += in_view - drawn;
    hidden_most = std::max<size_t>(hidden_most, in_view - drawn);
    ++frames;
  };
  const float depth = box.max.z - box.min.z;
  for (int k = 0; k < 8; ++k) {
    const float x = box.min.x + (box.max.x - box.min.x) * (0.15f + 0.1f * float(k));
    const vec3 eye(x, wall.node_to_world.position.y * 0.6f, box.max.z + 0.35f * depth);
    grid.camera.camera_to_world = look_at(eye, vec3(x * 0.5f, eye.y * 0.5f, box.min.z));
    grid.camera.near_plane = 0.01f * depth;
    check("walking past the wall", k % 2 == 0 ? LightingPath::forward : LightingPath::deferred);
  }
  grid.camera.orthographic = true;
  grid.camera.half_height = wall.node_to_world.scale;
  grid.camera.near_plane = 0.1f;
  grid.camera.far_plane = 4.0f * depth;
  const vec3 eye(wall.node_to_world.position.x, wall.node_to_world.position.y,
                 box.max.z + 0.5f * depth);
  grid.camera.camera_to_world = look_at(eye, eye - vec3(0.0f, 0.0f, 1.0f));
  for (int k = 0; k < 2; ++k) check("orthographic, through the wall", LightingPath::forward);
  std::printf(
      "%zu frames in front of a wall: occlusion culled %zu copies in view (%zu at most in a "
      "frame); against drawing everything, %zu pixels differ at most\n",
      frames, hidden_total, hidden_most, worst);
  EXPECT_GT(hidden_most, grid.instances.size() / 4) << "the wall hides little";
}

bool has_pass(const FrameTiming& timing, const char* name) {
  for (const gpu::TimedSpan& span : timing.passes)
    if (span.name == name) return true;
  return false;
}

// A scene's first frame has no earlier depth to test against: it culls against the frustum alone
// (no pyramid, no late phase: what frustum culling costs), and notes what it kept as seen. The
// second frame's early phase draws that, builds the pyramid and notes what it really sees; from
// the third frame on, hidden copies are left out.
TEST_F(CullingTest, TheFirstFrameCullsAgainstTheFrustumAloneAndOcclusionStartsWithTheSecond) {
  Scene grid = walled_grid();
  const Bounds box = world_bounds(grid);
  const float depth = box.max.z - box.min.z;
  const float x = box.min.x + (box.max.x - box.min.x) * 0.45f;
  const vec3 eye(x, grid.instances.back().node_to_world.position.y * 0.6f,
                 box.max.z + 0.35f * depth);
  grid.camera.camera_to_world = look_at(eye, vec3(x * 0.5f, eye.y * 0.5f, box.min.z));
  grid.camera.near_plane = 0.01f * depth;
  for (LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
    SCOPED_TRACE(to_string(path));
    GpuScene gpu_scene(context(), grid);
    OffscreenRenderer renderer(context(), kSize);
    ViewOptions occluding, frustum_only, unculled;
    occluding.occlusion_min_copies = 0;
    frustum_only.occlusion = false;
    unculled.culling = false;
    // Neither of these writes the camera's visibility: the next frame is still the first.
    const auto all =
        renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, unculled);
    renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, frustum_only);
    const uint32_t in_view = kept_by_gpu(context(), gpu_scene);
    FrameTiming first, second;
    const auto first_image =
        renderer.render(gpu_scene, grid, &first, TangentPath::quat, path, {}, occluding);
    const uint32_t first_drawn = drawn_by_camera(context(), gpu_scene);
    const auto second_image =
        renderer.render(gpu_scene, grid, &second, TangentPath::quat, path, {}, occluding);
    const uint32_t second_drawn = drawn_by_camera(context(), gpu_scene);
    const auto third_image =
        renderer.render(gpu_scene, grid, nullptr, TangentPath::quat, path, {}, occluding);
    const uint32_t third_drawn = drawn_by_camera(context(), gpu_scene);
    std::printf("%s: %u in view; the first frame drew %u, the second %u, the third %u\n",
                to_string(path).c_str(), in_view, first_drawn, second_drawn, third_drawn);
    EXPECT_FALSE(has_pass(first, "occlusion culling")) << "the first frame built a pyramid";
    EXPECT_EQ(first_drawn, in_view) << "the first frame is frustum culling";
    EXPECT_TRUE(has_pass(second, "occlusion culling")) << "the second frame did not occlude";
    EXPECT_EQ(second_drawn, in_view) << "the second frame draws what the first saw";
    EXPECT_LT(third_drawn, in_view) << "the wall hid nothing in the third frame";
    size_t differing = 0;
    EXPECT_TRUE(same_pixels(first_image, all, &differing)) << differing << " pixels, first frame";
    EXPECT_TRUE(same_pixels(second_image, all, &differing)) << differing << " pixels, second frame";
    EXPECT_TRUE(same_pixels(third_image, all, &differing)) << differing << " pixels, third frame";
  }
}

}  // namespace
}  // namespace versor::render
