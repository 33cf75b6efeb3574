// Descriptor sets written once and bound many times (set 1 and up of a pipeline layout), where a
// pass's per-frame inputs are pushed (set 0, DescriptorPush): what does not change between frames
// and would not fit the push limit, such as each material's textures.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "versor/gpu/pipeline.h"
#include "versor/gpu/unique_handle.h"

namespace versor::gpu {

class Context;

// Move-only. `count` sets of one layout with `bindings` (combined image samplers only), from a pool
// of their own. A set may be bound with any pipeline layout whose set at that index was made from
// the same bindings (PipelineLayout's `further_sets`): Vulkan takes identically defined layouts as
// the same.
class DescriptorSets {
 public:
  // Throws versor::Error (through VK_CHECK) when the device cannot make them.
  DescriptorSets(Context& context, const std::vector<DescriptorBinding>& bindings, uint32_t count,
                 const char* what);

  uint32_t size() const { return uint32_t(sets_.size()); }
  VkDescriptorSet operator[](uint32_t index) const { return sets_[index]; }

  // Writes a combined image sampler (SHADER_READ_ONLY_OPTIMAL) to `binding` of set `index`.
  // Precondition: no command buffer that binds the set is pending.
  void write_image(uint32_t index, uint32_t binding, VkImageView view, VkSampler sampler);

 private:
  Context* context_;
  UniqueHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout> layout_;
  UniqueHandle<VkDescriptorPool, vkDestroyDescriptorPool> pool_;  // frees the sets with it
  std::vector<VkDescriptorSet> sets_;
};

// A set layout (not a push one) with `bindings`, each one descriptor. Throws through VK_CHECK.
VkDescriptorSetLayout create_set_layout(Context& context,
                                        const std::vector<DescriptorBinding>& bindings,
                                        VkDescriptorSetLayoutCreateFlags flags = 0);

}  // namespace versor::gpu
