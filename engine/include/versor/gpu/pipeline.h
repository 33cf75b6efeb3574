// Pipeline layouts with a push-descriptor set (and sets written ahead after it), and compute and graphics pipelines
// (dynamic rendering: no render pass objects).
#pragma once

#include <vulkan/vulkan.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "versor/gpu/unique_handle.h"

namespace versor::gpu {

class Context;
class ShaderModule;

struct DescriptorBinding {
  uint32_t binding;
  VkDescriptorType type;
  VkShaderStageFlags stages;
};

// Move-only.
class PipelineLayout {
 public:
  // Set 0 is a push-descriptor set with `bindings`; one push-constant range of
  // `push_constant_size` bytes (0: none) visible to `push_constant_stages`.
  PipelineLayout(Context& context, std::initializer_list<DescriptorBinding> bindings,
                 uint32_t push_constant_size, VkShaderStageFlags push_constant_stages);
  PipelineLayout(Context& context, const std::vector<DescriptorBinding>& bindings,
                 uint32_t push_constant_size, VkShaderStageFlags push_constant_stages);
  // The same with sets 1, 2, ... of `further_sets`' bindings, bound from sets written ahead
  // (versor/gpu/descriptor_sets.h).
  PipelineLayout(Context& context, const std::vector<DescriptorBinding>& bindings,
                 const std::vector<std::vector<DescriptorBinding>>& further_sets,
                 uint32_t push_constant_size, VkShaderStageFlags push_constant_stages);

  VkPipelineLayout handle() const { return layout_.get(); }
  // The descriptor type of `binding`, which the layout must have.
  VkDescriptorType descriptor_type(uint32_t binding) const;

  // Records `size` bytes of push constants from offset 0, for the stages the range was made
  // visible to. Precondition: 0 < size <= the layout's push_constant_size.
  void push_constants(VkCommandBuffer cmd, const void* data, uint32_t size) const;

 private:
  std::vector<DescriptorBinding> bindings_;
  uint32_t push_constant_size_;
  VkShaderStageFlags push_constant_stages_;
  // Declared in this order so that the pipeline layout goes before the set layouts it uses.
  std::vector<UniqueHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>> set_layouts_;
  UniqueHandle<VkPipelineLayout, vkDestroyPipelineLayout> layout_;
};

struct GraphicsPipelineDesc {
  const ShaderModule* vertex = nullptr;
  const ShaderModule* fragment = nullptr;  // null: no fragment stage (depth only)
  std::vector<VkFormat> color_formats;     // one per colour attachment, in location order
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  VkCullModeFlags cull_mode = VK_CULL_MODE_BACK_BIT;
  VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  VkCompareOp depth_compare = VK_COMPARE_OP_GREATER;  // reverse-Z
  bool depth_write = true;                            // with a depth format
  bool blend = false;  // src * alpha + dst * (1 - alpha) on colour; alpha kept
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  // Depth bias (both 0: off), in the rasterizer's units: constant and per unit of depth slope.
  float depth_bias_constant = 0.0f;
  float depth_bias_slope = 0.0f;
  // Specialization constants of both stages: constant_id i takes constants[i].
  std::vector<uint32_t> constants;
  std::string name;
};

// Move-only.
class Pipeline {
 public:
  Pipeline(Context& context, const PipelineLayout& layout, const ShaderModule& compute,
           const std::string& name, const std::vector<uint32_t>& constants = {});
  Pipeline(Context& context, const PipelineLayout& layout, const GraphicsPipelineDesc& desc);

  VkPipeline handle() const { return pipeline_.get(); }

 private:
  UniqueHandle<VkPipeline, vkDestroyPipeline> pipeline_;
};

// Collects descriptor writes and pushes them with vkCmdPushDescriptorSetKHR. Every write's binding
// must be in the layout it is pushed with, whose binding list (versor/gpu/binding_list.h) gives a
// buffer its descriptor type (storage or uniform).
class DescriptorPush {
 public:
  DescriptorPush& buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0,
                         VkDeviceSize range = VK_WHOLE_SIZE);
  // A combined image sampler, in SHADER_READ_ONLY_OPTIMAL layout unless `layout` says otherwise.
  DescriptorPush& image(uint32_t binding, VkImageView view, VkSampler sampler,
                        VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  // A storage image in GENERAL layout.
  DescriptorPush& storage_image(uint32_t binding, VkImageView view);
  // A set written ahead, bound as set `index` (> 0) with the push.
  DescriptorPush& bound_set(uint32_t index, VkDescriptorSet set);
  void push(Context& context, VkCommandBuffer cmd, VkPipelineBindPoint bind_point,
            const PipelineLayout& layout);

 private:
  // One descriptor's write, its info at `info_index` (as info_index_ holds them).
  DescriptorPush& add_write(uint32_t binding, VkDescriptorType type, int info_index);

  std::vector<VkDescriptorBufferInfo> buffers_;
  std::vector<VkDescriptorImageInfo> images_;
  std::vector<VkWriteDescriptorSet> writes_;
  std::vector<int> info_index_;  // per write: index into buffers_ (>= 0) or -1 - index into images_
  std::vector<std::pair<uint32_t, VkDescriptorSet>> bound_sets_;
};

}  // namespace versor::gpu
