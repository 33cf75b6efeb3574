#include "versor/gpu/commands.h"

#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

void submit_and_wait(Context& context, const std::string& what,
                     const std::function<void(VkCommandBuffer)>& record,
                     std::chrono::milliseconds timeout) {
  VkDevice device = context.device();
  VkCommandPool pool = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  // Destroys the pool and fence on every path out, including exceptions from `record`.
  struct Cleanup {
    VkDevice device;
    VkCommandPool& pool;
    VkFence& fence;
    ~Cleanup() {
      if (fence) vkDestroyFence(device, fence, nullptr);
      if (pool) vkDestroyCommandPool(device, pool, nullptr);
    }
  } cleanup{device, pool, fence};

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool_info.queueFamilyIndex = context.queue_family();
  VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &pool),
           "creating a command pool for " + what);

  VkCommandBufferAllocateInfo alloc_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc_info.commandPool = pool;
  alloc_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc_info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device, &alloc_info, &cmd),
           "allocating a command buffer for " + what);

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin), "beginning commands for " + what);
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd), "recording commands for " + what);

  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &fence), "creating a fence for " + what);
  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  context.submit(submit, fence, what);

  const auto timeout_ns = static_cast<uint64_t>(std::chrono::nanoseconds(timeout).count());
  const VkResult wait = vkWaitForFences(device, 1, &fence, VK_TRUE, timeout_ns);
  if (wait == VK_TIMEOUT) {
    // The GPU still owns the command buffer, and waiting for a hung GPU would never end: the
    // pool and fence are left alive (a deliberate leak) and the error is reported.
    pool = VK_NULL_HANDLE;
    fence = VK_NULL_HANDLE;
    // A GPU that hangs is as good as lost: whoever owns the device must stop using it.
    throw DeviceLost(
        "the GPU did not finish " + what + " within " +
        std::to_string(std::chrono::duration_cast<std::chrono::seconds>(timeout).count()) + " s");
  }
  VK_CHECK(wait, "waiting for " + what);
}

void transition_image(VkCommandBuffer cmd, const ImageTransition& t) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = t.src_stage;
  barrier.srcAccessMask = t.src_access;
  barrier.dstStageMask = t.dst_stage;
  barrier.dstAccessMask = t.dst_access;
  barrier.oldLayout = t.old_layout;
  barrier.newLayout = t.new_layout;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = t.image;
  barrier.subresourceRange = {t.aspect, t.base_mip, t.mip_count, 0, VK_REMAINING_ARRAY_LAYERS};
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dependency);
}

void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = src_stage;
  barrier.srcAccessMask = src_access;
  barrier.dstStageMask = dst_stage;
  barrier.dstAccessMask = dst_access;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dependency);
}

}  // namespace versor::gpu
