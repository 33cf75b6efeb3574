// Recording and submitting command buffers, and the barriers Versor uses (synchronization2).
#pragma once

#include <vulkan/vulkan.h>

#include <chrono>
#include <functional>
#include <string>

namespace versor::gpu {

class Context;

// Records commands with `record` into a fresh command buffer, submits it to the context's queue
// and waits for it. `what` names the work in errors. A GPU that does not finish within `timeout`
// is reported as an error rather than waited on forever.
void submit_and_wait(Context& context, const std::string& what,
                     const std::function<void(VkCommandBuffer)>& record,
                     std::chrono::milliseconds timeout = std::chrono::seconds(120));

struct ImageTransition {
  VkImage image = VK_NULL_HANDLE;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 src_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
  VkPipelineStageFlags2 dst_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
  uint32_t base_mip = 0;
  uint32_t mip_count = VK_REMAINING_MIP_LEVELS;
};

// One image layout transition with its execution and memory dependency (the given mips, all
// layers).
void transition_image(VkCommandBuffer cmd, const ImageTransition& transition);

// A global memory barrier, e.g. compute writes before vertex-shader reads.
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

}  // namespace versor::gpu
