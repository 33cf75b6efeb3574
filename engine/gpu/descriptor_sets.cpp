#include "versor/gpu/descriptor_sets.h"

#include <cassert>

#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

VkDescriptorSetLayout create_set_layout(Context& context,
                                        const std::vector<DescriptorBinding>& bindings,
                                        VkDescriptorSetLayoutCreateFlags flags) {
  std::vector<VkDescriptorSetLayoutBinding> vk_bindings;
  for (const DescriptorBinding& b : bindings)
    vk_bindings.push_back({b.binding, b.type, 1, b.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.flags = flags;
  info.bindingCount = uint32_t(vk_bindings.size());
  info.pBindings = vk_bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout),
           "creating a descriptor set layout");
  return layout;
}

DescriptorSets::DescriptorSets(Context& context, const std::vector<DescriptorBinding>& bindings,
                               uint32_t count, const char* what)
    : context_(&context), layout_(context.device(), create_set_layout(context, bindings)) {
  if (count == 0) return;
  for ([[maybe_unused]] const DescriptorBinding& b : bindings)
    assert(b.type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER && "image samplers only");
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                  uint32_t(bindings.size()) * count};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = count;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(context.device(), &pool_info, nullptr, &pool),
           std::string("creating the descriptor pool of ") + what);
  pool_ = {context.device(), pool};
  const std::vector<VkDescriptorSetLayout> layouts(count, layout_.get());
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = count;
  alloc.pSetLayouts = layouts.data();
  sets_.resize(count);
  VK_CHECK(vkAllocateDescriptorSets(context.device(), &alloc, sets_.data()),
           std::string("allocating the descriptor sets of ") + what);
}

void DescriptorSets::write_image(uint32_t index, uint32_t binding, VkImageView view,
                                 VkSampler sampler) {
  assert(index < sets_.size());
  const VkDescriptorImageInfo image{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = sets_[index];
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &image;
  vkUpdateDescriptorSets(context_->device(), 1, &write, 0, nullptr);
}

}  // namespace versor::gpu
