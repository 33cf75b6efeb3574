// Recording one frame of a scene into a colour target and a depth target: the clear, the chosen
// pipeline (quaternion or reference) and the layout transitions around it. Used by the offscreen
// renderer and by windows alike.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/render/forward_pass.h"
#include "versor/render/forward_tbn_pass.h"
#include "versor/render/gpu_scene.h"

namespace versor::render {

// Which tangent-frame pipeline draws: the quaternion one, or the NORMAL/TANGENT + matrices
// reference.
enum class FrameKind { quat, tbn };

struct FrameTargets {
  VkImage color_image;
  VkImageView color;
  VkImageLayout color_final_layout;  // e.g. TRANSFER_SRC_OPTIMAL or PRESENT_SRC_KHR
  VkImage depth_image;
  VkImageView depth;
  VkExtent2D extent;
};

class ScenePasses {
 public:
  static constexpr VkFormat kDepthFormat = ForwardPass::kDepthFormat;

  ScenePasses(gpu::Context& context, VkFormat color_format);

  // Records the frame. The colour target's previous contents are discarded; it ends in
  // targets.color_final_layout, its writes made available to the transfer and present stages.
  void record(VkCommandBuffer cmd, const GpuScene& scene, const FrameTargets& targets,
              FrameKind kind) const;

 private:
  ForwardPass forward_;
  ForwardTbnPass reference_;
};

}  // namespace versor::render
