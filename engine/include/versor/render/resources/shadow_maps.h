// The shadow atlas of a GpuScene and the views that fill it this frame: one depth image shared by
// every shadowed light (shared/shadow.h), its comparison sampler, the storage buffer of views the
// lit passes read, and the plan behind it (scene/shadow_views.h). update() plans and writes the
// views and marks each shadowed light in the light list; the shadow pass renders the atlas.
#pragma once

#include <span>
#include <vector>

#include "shared/shadow.h"
#include "shared/view.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/image.h"
#include "versor/gpu/texture.h"
#include "versor/scene/shadow_views.h"

namespace versor::render {

class ShadowMaps {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_D32_SFLOAT;

  // Throws versor::Error when the device cannot render and filter-compare a depth image of
  // kFormat at settings.atlas_size, or the settings are out of range. `frames`: sets of views,
  // one per frame in flight.
  ShadowMaps(gpu::Context& context, const ShadowSettings& settings, const std::string& name,
             uint32_t frames = 1);

  // Plans this frame's views for `lights` (the light list, as uploaded) and writes them into set
  // `frame` (then the one views() gives); sets each shadowed light's cone.z and cone.w in
  // `gpu_lights`. enabled: the frame's switch.
  void update(uint32_t frame, std::span<const PunctualLight> lights, shader::GpuLight* gpu_lights,
              const Camera& camera, float aspect, const Bounds& casters, bool enabled);

  // The settings, `enabled` decided (ShadowSettings::enabled).
  const ShadowSettings& settings() const { return settings_; }
  const ShadowPlan& plan() const { return plan_; }
  const gpu::Image& atlas() const { return atlas_; }
  // What the lit passes bind: the atlas when this frame has views (the shadow pass renders it
  // first), else a stand-in cleared to "far"; with the comparison sampler, and the views.
  VkImageView lookup_view() const;
  VkSampler sampler() const { return sampler_.handle(); }
  const gpu::Buffer& views() const { return views_[frame_]; }
  // A 1x1 depth image cleared to "far", for passes that must bind something at the atlas's
  // binding while the atlas is being rendered.
  const gpu::Image& stand_in() const { return stand_in_; }
  VkDeviceSize atlas_bytes() const;

 private:
  ShadowSettings settings_;
  gpu::Image atlas_, stand_in_;
  gpu::Sampler sampler_;
  std::vector<gpu::Buffer> views_;  // one per frame in flight
  uint32_t frame_ = 0;
  ShadowPlan plan_;
};

}  // namespace versor::render
