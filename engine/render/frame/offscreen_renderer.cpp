#include "versor/render/frame/offscreen_renderer.h"

#include <chrono>
#include <vector>

#include "versor/gpu/commands.h"
#include "versor/gpu/context.h"
#include "versor/gpu/readback.h"
#include "versor/gpu/vk_check.h"

namespace versor::render {

namespace {

gpu::ImageDesc color_desc(VkExtent2D extent) {
  return gpu::ImageDesc{
      extent,
      OffscreenRenderer::kColorFormat,
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | GBuffer::kColorUsage,
      VK_IMAGE_ASPECT_COLOR_BIT,
      VK_SAMPLE_COUNT_1_BIT,
      "offscreen colour"};
}

}  // namespace

OffscreenRenderer::Targets::Targets(gpu::Context& context, VkExtent2D size)
    : extent(size),
      color(context, color_desc(size)),
      frame(context, size),
      readback(gpu::create_readback_buffer(context, color)) {}

OffscreenRenderer::OffscreenRenderer(gpu::Context& context, VkExtent2D extent)
    : context_(context),
      targets_(std::make_unique<Targets>(context, extent)),
      passes_(context, kColorFormat),
      timestamps_(context, 1) {}

void OffscreenRenderer::resize(VkExtent2D extent) {
  if (extent.width == targets_->extent.width && extent.height == targets_->extent.height) return;
  auto fresh = std::make_unique<Targets>(context_, extent);  // before the old ones go
  targets_ = std::move(fresh);
}

OffscreenRenderer::~OffscreenRenderer() = default;

gpu::RgbaImage OffscreenRenderer::render(GpuScene& gpu_scene, const Scene& scene,
                                         FrameTiming* timing, TangentPath tangents, LightingPath path,
                                         const Overlay& overlay, const ViewOptions& view) {
  // Synchronous frames: no frame of this renderer is in flight to read the replaced streams.
  (void)gpu_scene.prepare(context_, scene, tangents);
  Targets& t = *targets_;
  gpu_scene.update_frame(scene, t.extent, view);
  const auto start = std::chrono::steady_clock::now();
  double record_ms = 0.0;
  gpu::submit_and_wait(context_, "rendering scene '" + scene.name + "'", [&](VkCommandBuffer cmd) {
    timestamps_.begin(cmd, 0);
    const auto recording = std::chrono::steady_clock::now();
    passes_.record(
        cmd, gpu_scene,
        t.frame.frame(t.color.handle(), t.color.view(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      gpu_scene.has_transmission()),
        tangents,
        path, overlay, &timestamps_);
    record_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - recording)
            .count();
    gpu::record_readback(cmd, t.color, t.readback);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  timestamps_.read(0);
  const auto end = std::chrono::steady_clock::now();
  if (timing) {
    timing->cpu_ms = std::chrono::duration<double, std::milli>(end - start).count();
    timing->record_ms = record_ms;
    timing->gpu_ms = timestamps_.last_total_ms();
    timing->passes = timestamps_.last();
  }
  return gpu::rgba_image_from_readback(t.readback, t.extent);
}

}  // namespace versor::render
