// Recording one frame of a scene into a colour target and a depth target: the clear, the chosen
// pipeline (quaternion or reference; forward or deferred) and the layout transitions and barriers
// around it. Used by the offscreen renderer and by windows alike.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <string>
#include <vector>

#include "versor/gpu/timestamps.h"

#include "versor/render/passes/background_pass.h"
#include "versor/render/passes/blend_pass.h"
#include "versor/render/passes/culling_pass.h"
#include "versor/render/passes/deferred_lighting_pass.h"
#include "versor/render/passes/depth_pyramid_pass.h"
#include "versor/render/passes/forward_pass.h"
#include "versor/render/passes/forward_tbn_pass.h"
#include "versor/render/resources/gbuffer.h"
#include "versor/render/passes/gbuffer_pass.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/passes/morph_pass.h"
#include "versor/render/passes/points_lines_pass.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/passes/shadow_pass.h"
#include "versor/render/passes/skinning_pass.h"

namespace versor::render {

class TransmissionSource;

struct FrameTargets {
  VkImage color_image;
  VkImageView color;
  VkImageLayout color_final_layout;  // e.g. TRANSFER_SRC_OPTIMAL or PRESENT_SRC_KHR
  VkImage depth_image;
  VkImageView depth;
  VkExtent2D extent;
  // The deferred path's targets, of the same extent; the colour target then needs
  // GBuffer::kColorUsage and the depth target GBuffer::kDepthUsage. Null: forward only.
  const GBuffer* gbuffer = nullptr;
  // The depth pyramid for occlusion culling, of the same extent (the depth target then needs
  // GBuffer::kDepthUsage). Null: the camera culls against its frustum only.
  const DepthPyramid* pyramid = nullptr;
  // The copy of the opaque scene transmissive materials read, of the same extent (the colour
  // target then needs TransmissionSource::kColorUsage). Null: the scene draws none, and record()
  // refuses one that has them.
  const TransmissionSource* transmission = nullptr;
};

// Extra draws of a frame (for example SurfaceFramesPass, particles, fur, or an application's own
// geometry or panel). Each layer's `draw` is recorded after the scene, in order, depth-tested
// against it, inside dynamic rendering on the colour target and the scene's depth target
// (ScenePasses::kDepthFormat, reverse-Z), and timed under its name. `cast`, when set, is
// recorded inside the shadow pass once for each shadow view of the frame, with that view's tile
// as viewport and scissor, to add shadow casters (ShadowPass::Casters).
struct OverlayLayer {
  std::string name;  // the timestamp's name (FrameTiming::passes)
  std::function<void(VkCommandBuffer cmd, VkExtent2D extent)> draw;
};
struct Overlay {
  Overlay() = default;
  // One layer, timed as "overlay", with the casters given.
  Overlay(std::function<void(VkCommandBuffer, VkExtent2D)> draw, ShadowPass::Casters casters = {})
      : cast(std::move(casters)) {
    add("overlay", std::move(draw));
  }
  std::vector<OverlayLayer> layers;
  ShadowPass::Casters cast;
  explicit operator bool() const { return !layers.empty(); }
  // Adds a layer drawn after the ones before.
  Overlay& add(std::string name, std::function<void(VkCommandBuffer, VkExtent2D)> draw) {
    layers.push_back(OverlayLayer{std::move(name), std::move(draw)});
    return *this;
  }
};

class ScenePasses {
 public:
  static constexpr VkFormat kDepthFormat = ForwardPass::kDepthFormat;

  ScenePasses(gpu::Context& context, VkFormat color_format);

  // Records the frame: skinning (when the scene has skinned instances), then the passes. The
  // colour target's previous contents are discarded; it ends in
  // targets.color_final_layout, its writes made available to the transfer and present stages.
  // A semaphore that guards the colour target must be waited on at COLOR_ATTACHMENT_OUTPUT.
  // Throws versor::Error (before recording anything) when the deferred path is asked for without
  // a G-buffer of the right size, or for a scene it cannot hold. `timestamps` (begun for this
  // frame): each pass's span is marked with its name (morph targets, skinning, shadows, culling,
  // forward or G-buffer, occlusion culling, lighting, transparent, overlay, ...).
  void record(VkCommandBuffer cmd, const GpuScene& scene, const FrameTargets& targets,
              TangentPath tangents, LightingPath path = LightingPath::forward,
              const Overlay& overlay = {}, gpu::Timestamps* timestamps = nullptr) const;

 private:
  void record_forward(VkCommandBuffer cmd, const GpuScene& scene, const FrameTargets& targets,
                      TangentPath tangents, const Overlay& overlay, gpu::Timestamps* timestamps) const;
  void record_deferred(VkCommandBuffer cmd, const GpuScene& scene, const FrameTargets& targets,
                       TangentPath tangents, const Overlay& overlay, gpu::Timestamps* timestamps) const;
  // Whether the scene and target are ones to cull by occlusion (culling on, occlusion asked for,
  // enough copies, a pyramid of the target's size), and whether this frame does: from the
  // second frame on, when there is an earlier frame's view to start from.
  static bool occlusion_wanted(const GpuScene& scene, const FrameTargets& targets);
  static bool occludes(const GpuScene& scene, const FrameTargets& targets);
  // The camera's culling before its draws: against the frustum, or the early occlusion phase.
  void record_camera_culling(VkCommandBuffer cmd, const GpuScene& scene,
                             const FrameTargets& targets) const;
  // The end of both frames' colour pass: the blended draws, the overlay's layers, then the
  // colour target made ready for what reads it next.
  void record_transparent_and_overlay(VkCommandBuffer cmd, const GpuScene& scene,
                                      const FrameTargets& t, TangentPath tangents,
                                      const Overlay& overlay, gpu::Timestamps* timestamps) const;
  // Between the phases, outside rendering: the depth the early draws wrote into the pyramid, and
  // the late culling against it; the depth target is then an attachment again.
  void record_late_culling(VkCommandBuffer cmd, const GpuScene& scene,
                           const FrameTargets& targets) const;

  MorphPass morph_;
  SkinningPass skinning_;
  ShadowPass shadow_;
  ForwardPass forward_;
  ForwardTbnPass reference_;
  BackgroundPass background_;
  BlendPass blend_;
  PointsLinesPass points_lines_;
  GBufferPass gbuffer_;
  DeferredLightingPass lighting_;
  CullingPass culling_;
  DepthPyramidPass pyramid_;
};

}  // namespace versor::render
