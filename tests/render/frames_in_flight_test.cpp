// Frames in flight (RendererOptions::frames_in_flight): the CPU writes frame B's data (camera,
// lights, pose, shadow views) before the GPU has run frame A. Here both frames are recorded before
// either runs, one after the other in a single command buffer, so that synchronization validation
// also checks every buffer and target the two frames share (the 1.3.239 layer checks hazards
// inside a command buffer, not between submissions). Each frame must draw its own state: the
// oracle is render_image of that state alone.
#include <gtest/gtest.h>

#include "assets.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/readback.h"
#include "versor/renderer.h"
#include "versor/scene/animation.h"
#include "versor/scene/framing.h"

namespace versor {
namespace {

using FramesInFlightTest = test::GpuTest;

constexpr VkExtent2D kSize{200, 150};
constexpr image_metric::Tolerance kSame{0, 0.0};

// What changes between the two frames: the pose, the camera and the first light.
struct FrameState {
  float time;
  Spatial camera;
  vec3 light_direction;
};

void apply(Renderer& renderer, const FrameState& state) {
  if (!renderer.scene().animations.empty()) renderer.pose(0, state.time);
  renderer.scene().camera.camera_to_world = state.camera;
  renderer.scene().light.direction_to_light = -state.light_direction;
  for (PunctualLight& light : renderer.scene().lights) light.direction = state.light_direction;
}

struct TwoFrames {
  gpu::RgbaImage a, b;              // recorded back to back, then run
  gpu::RgbaImage a_alone, b_alone;  // render_image of each state
};

TwoFrames render_two_frames(gpu::Context& context, const gpu::ExternalDevice& device,
                            const std::filesystem::path& file, uint32_t frames_in_flight,
                            render::LightingPath path) {
  RendererOptions options;
  options.frames_in_flight = frames_in_flight;
  options.lighting = path;
  options.shadows.enabled = true;
  Renderer renderer(device, options);
  if (!file.empty()) renderer.load_scene(file);
  // Frame B's camera: frame A's turned by 0.6 radians about the vertical through the scene.
  const Spatial home = renderer.scene().camera.camera_to_world;
  const Bounds bounds = world_bounds(renderer.scene());
  const vec3 target = 0.5f * (bounds.min + bounds.max);
  const vec3 turned = rotate(glm::angleAxis(0.6f, vec3(0, 1, 0)), home.position - target);
  const FrameState states[2] = {
      {0.2f, home, glm::normalize(vec3(-0.4f, -1.0f, -0.3f))},
      {0.9f, look_at(target + turned, target), glm::normalize(vec3(0.6f, -0.8f, 0.2f))}};
  const auto image_for = [&](const char* name) {
    return gpu::Image(
        context,
        gpu::ImageDesc{kSize, VK_FORMAT_R8G8B8A8_SRGB,
                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT, name});
  };
  gpu::Image images[2] = {image_for("frame A"), image_for("frame B")};
  const gpu::Buffer readbacks[2] = {gpu::create_readback_buffer(context, images[0]),
                                    gpu::create_readback_buffer(context, images[1])};
  gpu::submit_and_wait(context, "two frames recorded before either runs", [&](VkCommandBuffer cmd) {
    for (int f = 0; f < 2; ++f) {
      apply(renderer, states[f]);
      renderer.record(
          cmd, TargetImage{images[f].handle(), images[f].view(), VK_FORMAT_R8G8B8A8_SRGB, kSize,
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL});
      gpu::record_readback(cmd, images[f], readbacks[f]);
    }
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  TwoFrames out;
  out.a = gpu::rgba_image_from_readback(readbacks[0], kSize);
  out.b = gpu::rgba_image_from_readback(readbacks[1], kSize);
  apply(renderer, states[0]);
  out.a_alone = renderer.render_image(kSize);
  apply(renderer, states[1]);
  out.b_alone = renderer.render_image(kSize);
  return out;
}

// The built-in scene (its default light casts shadows) and CesiumMan walking (bones per frame).
TEST_F(FramesInFlightTest, EachOfTwoFramesInFlightDrawsItsOwnState) {
  const std::filesystem::path walking = test::asset_model("CesiumMan/CesiumMan.glb");
  VERSOR_REQUIRE_MODEL(walking);
  for (const std::filesystem::path& file : {std::filesystem::path(), walking}) {
    for (render::LightingPath path :
         {render::LightingPath::forward, render::LightingPath::deferred}) {
      const std::string what = (file.empty() ? "default scene" : file.filename().string()) + ", " +
                               render::to_string(path);
      const TwoFrames two = render_two_frames(context(), adopted_device(), file, 2, path);
      const auto a = image_metric::compare(two.a_alone, two.a, kSame);
      const auto b = image_metric::compare(two.b_alone, two.b, kSame);
      EXPECT_TRUE(a.passed) << what << ", frame A: " << a.summary(kSame);
      EXPECT_TRUE(b.passed) << what << ", frame B: " << b.summary(kSame);
      // The two states draw different pictures, so that frame A showing B's state would show.
      EXPECT_FALSE(image_metric::compare(two.a_alone, two.b_alone, kSame).passed) << what;
    }
  }
}

// With one set of per-frame buffers, frame B's data overwrites frame A's before A runs: A then
// shows B's camera and pose. This is what the sets of buffers are for.
TEST_F(FramesInFlightTest, OneFrameInFlightCannotRecordASecondBeforeTheFirstRuns) {
  const TwoFrames two =
      render_two_frames(context(), adopted_device(), "", 1, render::LightingPath::forward);
  EXPECT_FALSE(image_metric::compare(two.a_alone, two.a, kSame).passed);
  const auto a_shows_b = image_metric::compare(two.b_alone, two.a, kSame);
  EXPECT_TRUE(a_shows_b.passed) << a_shows_b.summary(kSame);
}

TEST_F(FramesInFlightTest, AskingForMoreFramesThanKeptIsRefused) {
  for (uint32_t n : {0u, render::kMaxFramesInFlight + 1}) {
    RendererOptions options;
    options.frames_in_flight = n;
    try {
      Renderer renderer(adopted_device(), options);
      ADD_FAILURE() << n << " frames in flight accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("frames in flight"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace versor
