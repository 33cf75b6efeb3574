// Renders a scene into an offscreen image and reads it back: the headless path of versor-view and
// of the golden-image tests.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <optional>

#include "versor/gpu/buffer.h"
#include "versor/gpu/image.h"
#include "versor/gpu/image_file.h"
#include "versor/gpu/timestamps.h"
#include "versor/render/resources/depth_pyramid.h"
#include "versor/render/resources/gbuffer.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/resources/render_targets.h"
#include "versor/render/frame/scene_passes.h"

namespace versor::render {

struct FrameTiming {
  double cpu_ms = 0.0;     // record, submit and wait, as seen by the CPU
  double gpu_ms = 0.0;     // the passes' GPU time, summed (0 when the queue has no timestamps)
  double record_ms = 0.0;  // recording the frame's commands alone, on the CPU
  std::vector<gpu::TimedSpan> passes;  // each pass's GPU time (ScenePasses::record's marks)
};

class OffscreenRenderer {
 public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;

  // Throws versor::Error when the device cannot make targets of this size.
  OffscreenRenderer(gpu::Context& context, VkExtent2D extent);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  VkExtent2D extent() const { return targets_->extent; }

  // Makes the targets `extent` large, keeping the passes and their pipelines (a new
  // OffscreenRenderer would build them, and the driver compile their shaders, again). Throws
  // versor::Error when the device cannot make targets of that size; the old ones then stay.
  void resize(VkExtent2D extent);

  // Renders one frame of `scene` (already uploaded as `gpu_scene`) and returns its pixels,
  // sRGB-encoded. Fills `timing` when given.
  gpu::RgbaImage render(GpuScene& gpu_scene, const Scene& scene, FrameTiming* timing = nullptr,
                        TangentPath tangents = TangentPath::quat,
                        LightingPath path = LightingPath::forward, const Overlay& overlay = {},
                        const ViewOptions& view = {});

 private:
  // What depends on the size.
  struct Targets {
    Targets(gpu::Context& context, VkExtent2D extent);
    VkExtent2D extent;
    gpu::Image color;
    RenderTargets frame;
    gpu::Buffer readback;
  };

  gpu::Context& context_;
  std::unique_ptr<Targets> targets_;
  ScenePasses passes_;
  gpu::Timestamps timestamps_;
};

}  // namespace versor::render
