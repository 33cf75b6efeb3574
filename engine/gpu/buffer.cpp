#include "versor/gpu/buffer.h"
#include "versor/error.h"

#include <cassert>
#include <cstring>
#include <utility>

#include "versor/gpu/commands.h"
#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
               std::string name)
    : size_(size), name_(std::move(name)) {
  if (size == 0)
    throw Error("buffer " + name_ + " would have no bytes (Vulkan needs at least one)");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(context.device(), &info, nullptr, &buffer), "creating buffer " + name_);
  buffer_ = {context.device(), buffer};
  // A throw from here on leaves the members to destroy what was made.
  memory_ = DeviceMemory::bound_to(context.allocator(), context.device(), buffer, memory,
                                   "buffer " + name_);
}

Buffer create_buffer_with_data(Context& context, std::span<const std::byte> bytes,
                               VkBufferUsageFlags usage, const std::string& name) {
  if (bytes.empty())
    throw Error("buffer " + name + " would have no bytes (Vulkan needs at least one)");
  Buffer buffer(context, bytes.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                MemoryUsage::device_local, name);
  if (buffer.mapped()) {
    std::memcpy(buffer.mapped(), bytes.data(), bytes.size());
    return buffer;
  }
  Buffer staging(context, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::upload,
                 name + " (staging)");
  std::memcpy(staging.mapped(), bytes.data(), bytes.size());
  submit_and_wait(context, "uploading " + name, [&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, bytes.size()};
    vkCmdCopyBuffer(cmd, staging.handle(), buffer.handle(), 1, &region);
    // The fence wait makes the copy available to the host only; later submissions that read the
    // buffer as vertex, index, uniform or storage data need it visible to their stages.
    memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,
                   VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT |
                       VK_ACCESS_2_INDEX_READ_BIT);
  });
  return buffer;
}

}  // namespace versor::gpu
