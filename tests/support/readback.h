// Reading a device buffer of vec4s back to the host, for the tests that hold GPU compute passes
// (skinning, morphing) to their CPU twins.
#pragma once

#include <cstring>
#include <vector>

#include "versor/gpu/buffer.h"
#include "versor/gpu/commands.h"
#include "versor/math/quaternion.h"

namespace versor::test {

inline std::vector<vec4> read_vec4s(gpu::Context& context, const gpu::Buffer& buffer,
                                    size_t count) {
  gpu::Buffer readback(context, count * sizeof(vec4), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       gpu::MemoryUsage::readback, "test readback");
  gpu::submit_and_wait(context, "reading back a vertex buffer", [&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, count * sizeof(vec4)};
    vkCmdCopyBuffer(cmd, buffer.handle(), readback.handle(), 1, &region);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  std::vector<vec4> out(count);
  std::memcpy(out.data(), readback.mapped(), count * sizeof(vec4));
  return out;
}

}  // namespace versor::test
