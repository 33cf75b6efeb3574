// Embedding on an application's device: a Context adopting the application's Vulkan objects
// renders the same picture as one that made its own, refuses incomplete handles with a message,
// and destroying it leaves the application's device working.
#include <gtest/gtest.h>

#include "gpu_test.h"
#include "image_metric.h"
#include "versor/error.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/default_scene.h"

namespace versor::render {
namespace {

using EmbeddingTest = test::GpuTest;  // context(): stands for the application's own device

gpu::RgbaImage render_default(gpu::Context& context) {
  const Scene scene = make_default_scene();
  GpuScene gpu_scene(context, scene);
  OffscreenRenderer renderer(context, {160, 120});
  return renderer.render(gpu_scene, scene, nullptr, TangentPath::quat, LightingPath::deferred);
}

TEST_F(EmbeddingTest, AnAdoptingContextRendersAndDestroysNothingOfTheApplications) {
  gpu::Context& app = context();
  const gpu::RgbaImage own = render_default(app);
  {
    gpu::Context adopted(gpu::ExternalDevice{app.instance(), app.physical_device(), app.device(),
                                             app.queue(), app.queue_family()});
    EXPECT_TRUE(adopted.external());
    const gpu::RgbaImage embedded = render_default(adopted);
    EXPECT_EQ(embedded.pixels, own.pixels);  // same device, same picture, byte for byte
  }
  // The application's device, instance and queue still work after Versor's context is gone.
  EXPECT_EQ(render_default(app).pixels, own.pixels);
}

TEST_F(EmbeddingTest, IncompleteHandlesAreRefusedWithAMessage) {
  gpu::Context& app = context();
  try {
    gpu::Context adopted(
        gpu::ExternalDevice{app.instance(), app.physical_device(), VK_NULL_HANDLE, app.queue(), 0});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("every handle"), std::string::npos) << e.what();
  }
  EXPECT_THROW(gpu::Context(gpu::ExternalDevice{app.instance(), app.physical_device(), app.device(),
                                                app.queue(), 99}),
               Error);
}

}  // namespace
}  // namespace versor::render
