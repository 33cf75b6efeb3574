// The deferred pipeline's targets for one frame size: the G-buffer both variants write (the
// quaternion one: one 32-bit orientation target; the reference one: a normal and a tangent target)
// with the shared base-colour, surface and layers targets, and the lit image, into which the G-buffer
// pass writes emissive light and the lighting pass adds the rest. Depth comes from
// the frame's depth target, which must have been made with kDepthUsage. Also the per-tile light
// lists the culling pass writes for this size.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "versor/gpu/buffer.h"
#include "versor/gpu/image.h"
#include "versor/render/frame/render_paths.h"

namespace versor::render {

class GBuffer {
 public:
  static constexpr VkFormat kOrientationFormat = VK_FORMAT_R32_UINT;  // pack_frame_32
  static constexpr VkFormat kBaseColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
  static constexpr VkFormat kSurfaceFormat = VK_FORMAT_R8G8B8A8_UNORM;
  static constexpr VkFormat kTbnVectorFormat = VK_FORMAT_A2B10G10R10_UNORM_PACK32;
  static constexpr VkFormat kLitFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  // The material extensions' layers (shaders/gbuffer_layers.glsl).
  static constexpr VkFormat kLayersFormat = VK_FORMAT_R32G32B32A32_UINT;
  // What a frame's depth target needs for the deferred path (the lighting pass samples it).
  static constexpr VkImageUsageFlags kDepthUsage =
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  // What a frame's colour target needs for the deferred path (the lit image is blitted to it).
  static constexpr VkImageUsageFlags kColorUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;

  // Throws versor::Error when the device cannot make these targets.
  GBuffer(gpu::Context& context, VkExtent2D extent);

  VkExtent2D extent() const { return extent_; }
  const gpu::Image& orientation() const { return orientation_; }
  const gpu::Image& base_color() const { return base_color_; }
  const gpu::Image& surface() const { return surface_; }
  const gpu::Image& layers() const { return layers_; }
  const gpu::Image& tbn_normal() const { return tbn_normal_; }
  const gpu::Image& tbn_tangent() const { return tbn_tangent_; }
  const gpu::Image& lit() const { return lit_; }
  const gpu::Buffer& tile_lights() const { return tile_lights_; }
  VkExtent2D tile_count() const;

  // The colour targets the G-buffer pass of `tangents` writes, in fragment-output order (the lit
  // target among them, see shared/deferred.h).
  std::vector<const gpu::Image*> targets(TangentPath tangents) const;
  static std::vector<VkFormat> target_formats(TangentPath tangents);

  // What the G-buffer of `tangents` stores per pixel for the lighting pass, depth first: a name and
  // a format per target (the lit target, the lighting's output, is not among them).
  struct StoredTarget {
    const char* name;
    VkFormat format;
    uint32_t bytes;
  };
  static std::vector<StoredTarget> stored_targets(TangentPath tangents);
  // "depth 4, orientation 4, ...": stored_targets as text.
  static std::string describe(TangentPath tangents);

  // Bytes per pixel of the G-buffer of `tangents`, depth included: what the lighting pass reads
  // (the lit target, which holds the emissive light before it, is its output and not counted).
  static uint32_t bytes_per_pixel(TangentPath tangents);

 private:
  VkExtent2D extent_;
  gpu::Image orientation_;
  gpu::Image base_color_;
  gpu::Image surface_;
  gpu::Image layers_;
  gpu::Image tbn_normal_;
  gpu::Image tbn_tangent_;
  gpu::Image lit_;
  gpu::Buffer tile_lights_;
};

}  // namespace versor::render
