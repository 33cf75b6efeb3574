// The one frame path: what a replaced scene or target size used is kept until the frames that
// used it have run (no wait for an idle queue, validation silent), the application's layers are
// drawn over Versor's and timed by name, an environment file relights the scene, and surface
// frames drawn through the Renderer are what the lower-level passes draw.
#include <gtest/gtest.h>

#include <deque>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "app_image.h"
#include "gpu_test.h"
#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/readback.h"
#include "versor/gpu/retire_queue.h"
#include "versor/gpu/vk_check.h"
#include "versor/render/effects/surface_bake.h"
#include "versor/render/effects/surface_frames_pass.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/renderer.h"
#include "versor/scene/default_scene.h"

namespace versor {
namespace {

using FramePathTest = test::GpuTest;

// An object that says when it goes.
struct Noted {
  std::vector<int>* gone;
  int id;
  ~Noted() { gone->push_back(id); }
};

TEST(RetireQueueTest, KeepsEachObjectUntilItsLastFrameHasFinished) {
  std::vector<int> gone;
  {
    gpu::RetireQueue queue;
    queue.retire(std::make_unique<Noted>(&gone, 1), 3);
    queue.retire(std::make_unique<Noted>(&gone, 2), 3);
    queue.retire(std::make_shared<const Noted>(&gone, 3), 5);
    queue.release_finished(2);
    EXPECT_TRUE(gone.empty());
    queue.release_finished(3);
    EXPECT_EQ(gone, (std::vector<int>{1, 2}));
    EXPECT_EQ(queue.size(), 1u);
    queue.release_finished(4);
    EXPECT_EQ(gone.size(), 2u);
    queue.retire(std::make_unique<Noted>(&gone, 4), 9);
  }
  // The queue's destruction releases what is left, oldest first.
  EXPECT_EQ(gone, (std::vector<int>{1, 2, 3, 4}));
}

// Command buffers of the test's own, recorded now and submitted later (as an application's),
// each drawing into an application image of its own.
struct AppFrames {
  gpu::Context& context;
  VkCommandPool pool = VK_NULL_HANDLE;
  std::vector<VkCommandBuffer> commands;
  std::vector<VkFence> fences;
  std::deque<test::AppImage> images;  // frame i's
  // One frame for each of `sizes`, drawing into an image of that size.
  AppFrames(gpu::Context& c, std::initializer_list<VkExtent2D> sizes)
      : context(c), commands(sizes.size()), fences(sizes.size()) {
    const uint32_t count = uint32_t(sizes.size());
    for (const VkExtent2D size : sizes) images.emplace_back(context, size);
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;  // begun again per frame
    pool_info.queueFamilyIndex = context.queue_family();
    VK_CHECK(vkCreateCommandPool(context.device(), &pool_info, nullptr, &pool), "a test pool");
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = count;
    VK_CHECK(vkAllocateCommandBuffers(context.device(), &alloc, commands.data()), "test commands");
    const VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    for (VkFence& f : fences)
      VK_CHECK(vkCreateFence(context.device(), &fence_info, nullptr, &f), "a test fence");
  }
  ~AppFrames() {
    for (VkFence f : fences) vkDestroyFence(context.device(), f, nullptr);
    vkDestroyCommandPool(context.device(), pool, nullptr);
  }
  VkCommandBuffer begin(uint32_t i) {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    VK_CHECK(vkBeginCommandBuffer(commands[i], &begin), "beginning a test frame");
    return commands[i];
  }
  // Begins command buffer i and records `renderer`'s frame into frame i's image, with its
  // read-back.
  void record(uint32_t i, Renderer& renderer, const render::Overlay& layers = {}) {
    VkCommandBuffer cmd = begin(i);
    renderer.record(cmd, images[i].target(), layers);
    images[i].record_readback(cmd);
  }
  void submit(uint32_t i) {
    VK_CHECK(vkEndCommandBuffer(commands[i]), "ending a test frame");
    VkCommandBufferSubmitInfo cmd{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd.commandBuffer = commands[i];
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd;
    context.submit(submit, fences[i], "a test frame");
  }
  void wait(uint32_t i) {
    VK_CHECK(vkWaitForFences(context.device(), 1, &fences[i], VK_TRUE, UINT64_MAX),
             "waiting for a test frame");
  }
  // Frames 0 and 1 in flight together: records and submits frame 0, then, while it may still
  // run, calls `meanwhile` and records and submits frame 1; waits for both.
  void two_in_flight(
      Renderer& renderer, const std::function<void()>& meanwhile = [] {}) {
    record(0, renderer);
    submit(0);
    meanwhile();
    record(1, renderer);
    submit(1);
    wait(0);
    wait(1);
  }
  // What frame i drew, once it has run.
  gpu::RgbaImage pixels(uint32_t i) const { return images[i].pixels(); }
};

Scene small_scene() {
  Scene scene = make_default_scene();
  scene.instances.resize(1);  // the ground alone: another picture than the default scene's
  scene.name = "ground alone";
  return scene;
}

TEST_F(FramePathTest, ASceneReplacedAfterAFrameWasRecordedStaysUntilThatFrameHasRun) {
  Renderer renderer(adopted_device());
  const gpu::RgbaImage default_scene = renderer.render_image({160, 120});
  AppFrames frames(context(), {{160, 120}});
  frames.record(0, renderer);
  // The frame is recorded but not submitted: its scene must outlive the replacement.
  renderer.set_scene(small_scene());
  frames.submit(0);
  frames.wait(0);
  EXPECT_TRUE(frames.pixels(0).pixels == default_scene.pixels)
      << "the recorded frame no longer drew the scene it was recorded with";
  const gpu::RgbaImage replaced = renderer.render_image({160, 120});
  EXPECT_FALSE(replaced.pixels == default_scene.pixels) << "set_scene drew the old scene";
  // (The fixture fails the test on any validation message: a destroyed buffer in use, say.)
}

TEST_F(FramePathTest, TargetsOfAnotherSizeReplaceTheOldOnesWithoutWaitingForThem) {
  RendererOptions options;
  options.lighting = render::LightingPath::deferred;  // the G-buffer is in the targets too
  Renderer renderer(adopted_device(), options);
  const gpu::RgbaImage large = renderer.render_image({160, 120});
  const gpu::RgbaImage small = renderer.render_image({80, 60});
  AppFrames frames(context(), {{160, 120}, {80, 60}});
  frames.two_in_flight(
      renderer);  // the first in flight while the next, of another size, is recorded
  EXPECT_TRUE(frames.pixels(0).pixels == large.pixels);
  EXPECT_TRUE(frames.pixels(1).pixels == small.pixels);
}

TEST_F(FramePathTest, TheReferenceStreamsAddedWhileAFrameIsInFlightReplaceNothingItReads) {
  Renderer renderer(adopted_device());
  const gpu::RgbaImage quat = renderer.render_image({160, 120});
  renderer.options().tangents = render::TangentPath::tbn;
  const gpu::RgbaImage tbn_alone = renderer.render_image({160, 120});
  // Again, on a Renderer whose meshes have no reference streams yet.
  Renderer fresh(adopted_device());
  AppFrames frames(context(), {{160, 120}, {160, 120}});
  // The first in flight, reading the compact streams the next frame's upload replaces.
  frames.two_in_flight(fresh, [&] { fresh.options().tangents = render::TangentPath::tbn; });
  EXPECT_TRUE(frames.pixels(0).pixels == quat.pixels);
  EXPECT_TRUE(frames.pixels(1).pixels == tbn_alone.pixels);
}

// A layer that clears a square to pure green: the application's own drawing.
render::Overlay green_square_layer() {
  render::Overlay layer;
  layer.add("green square", [](VkCommandBuffer cmd, VkExtent2D) {
    VkClearAttachment clear{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
    clear.clearValue.color = {{0.0f, 1.0f, 0.0f, 1.0f}};
    const VkClearRect rect{{{10, 10}, {20, 20}}, 0, 1};
    vkCmdClearAttachments(cmd, 1, &clear, 1, &rect);
  });
  return layer;
}

TEST_F(FramePathTest, TheApplicationsLayersAreDrawnOverTheFrameAndTimedByName) {
  Renderer renderer(adopted_device());
  const gpu::RgbaImage plain = renderer.render_image({160, 120});
  AppFrames frames(context(), {{160, 120}});
  const render::Overlay layer = green_square_layer();
  // Timings are read when the frame's set of buffers comes round again: a few frames.
  for (uint32_t frame = 0; frame < 3; ++frame) {
    frames.record(0, renderer, layer);
    frames.submit(0);
    frames.wait(0);
    VK_CHECK(vkResetFences(context().device(), 1, &frames.fences[0]), "resetting a fence");
  }
  const gpu::RgbaImage drawn = frames.pixels(0);
  for (uint32_t y = 0; y < 120; ++y) {
    for (uint32_t x = 0; x < 160; ++x) {
      const size_t i = (size_t(y) * 160 + x) * 4;
      const bool inside = x >= 10 && x < 30 && y >= 10 && y < 30;
      if (inside) {
        ASSERT_EQ(drawn.pixels[i + 0], 0) << x << ", " << y;
        ASSERT_EQ(drawn.pixels[i + 1], 255) << x << ", " << y;
        ASSERT_EQ(drawn.pixels[i + 2], 0) << x << ", " << y;
      } else {
        for (int c = 0; c < 4; ++c)
          ASSERT_EQ(drawn.pixels[i + size_t(c)], plain.pixels[i + size_t(c)]) << x << ", " << y;
      }
    }
  }
  bool timed = false;
  for (const gpu::TimedSpan& span : renderer.last_frame_timing().passes)
    timed = timed || span.name == "green square";
  EXPECT_TRUE(timed) << "the layer's time is not among the passes'";
}

// A 4 x 2 Radiance HDR image of one colour (flat RGBE scanlines).
std::filesystem::path write_flat_hdr(const std::string& name, const uint8_t rgbe[4]) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream out(file, std::ios::binary);
  out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
  for (int i = 0; i < 8; ++i) out.write(reinterpret_cast<const char*>(rgbe), 4);
  return file;
}

TEST_F(FramePathTest, AnEnvironmentFileRelightsTheSceneAndABadOneChangesNothing) {
  const uint8_t warm[4] = {0xc0, 0x60, 0x20, 0x81};
  const std::filesystem::path file = write_flat_hdr("versor-frame-path-warm.hdr", warm);
  Scene scene = make_default_scene();
  scene.shading = ShadingModel::pbr;  // the environment lights metallic-roughness materials
  Renderer renderer(adopted_device());
  renderer.set_scene(scene);
  const gpu::RgbaImage sky = renderer.render_image({160, 120});
  renderer.set_environment(file);
  const gpu::RgbaImage relit = renderer.render_image({160, 120});
  EXPECT_FALSE(relit.pixels == sky.pixels) << "the environment file changed nothing";
  // The same as a Renderer lit by the file from the start.
  RendererOptions options;
  options.environment = file;
  Renderer from_start(adopted_device(), options);
  from_start.set_scene(scene);
  EXPECT_TRUE(from_start.render_image({160, 120}).pixels == relit.pixels);
  const std::filesystem::path missing = "/nonexistent/versor-no-such-sky.hdr";
  try {
    renderer.set_environment(missing);
    ADD_FAILURE() << "a missing environment file was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(renderer.render_image({160, 120}).pixels == relit.pixels);
  renderer.set_environment({});  // the built-in sky again
  EXPECT_TRUE(renderer.render_image({160, 120}).pixels == sky.pixels);
  std::filesystem::remove(file);
}

TEST_F(FramePathTest, SurfaceFramesDrawnThroughTheRendererAreWhatThePassesDraw) {
  const Scene scene = make_default_scene();
  const uint32_t torus = 1;
  const SurfaceFramesLook look{128, 16, 0.12f};
  // By hand, with the lower-level pieces.
  gpu::RgbaImage by_hand;
  {
    render::GpuScene gpu_scene(context(), scene);
    const render::SurfaceBaker baker(context());
    const render::BakedSurface baked =
        baker.bake(gpu_scene, torus, {look.bake_size, look.bake_size},
                   render::uv_bounds(scene.meshes[scene.instances[torus].mesh]));
    render::OffscreenRenderer offscreen(context(), {200, 150});
    const render::SurfaceFramesPass pass(context(), render::OffscreenRenderer::kColorFormat);
    by_hand = offscreen.render(
        gpu_scene, scene, nullptr, render::TangentPath::quat, render::LightingPath::forward,
        render::Overlay([&](VkCommandBuffer cmd, VkExtent2D extent) {
          pass.record(cmd, gpu_scene, baked, look.texel_step, look.length, extent);
        }));
  }
  Renderer renderer(adopted_device());
  const gpu::RgbaImage without = renderer.render_image({200, 150});
  EXPECT_EQ(renderer.add_surface_frames(torus, look), 0u);
  const gpu::RgbaImage with = renderer.render_image({200, 150});
  EXPECT_FALSE(with.pixels == without.pixels) << "the surface frames are not drawn";
  EXPECT_TRUE(with.pixels == by_hand.pixels);
  try {
    renderer.add_surface_frames(99, look);
    ADD_FAILURE() << "an instance out of range was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("there is no instance 99"), std::string::npos) << e.what();
  }
  // They go with the scene.
  renderer.set_scene(make_default_scene());
  EXPECT_TRUE(renderer.render_image({200, 150}).pixels == without.pixels);
}

}  // namespace
}  // namespace versor
