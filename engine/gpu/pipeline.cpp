#include "versor/gpu/pipeline.h"

#include <cassert>

#include "versor/gpu/context.h"
#include "versor/gpu/descriptor_sets.h"
#include "versor/gpu/shader.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

PipelineLayout::PipelineLayout(Context& context, std::initializer_list<DescriptorBinding> bindings,
                               uint32_t push_constant_size, VkShaderStageFlags push_constant_stages)
    : PipelineLayout(context, std::vector<DescriptorBinding>(bindings), push_constant_size,
                     push_constant_stages) {}

PipelineLayout::PipelineLayout(Context& context, const std::vector<DescriptorBinding>& bindings,
                               uint32_t push_constant_size, VkShaderStageFlags push_constant_stages)
    : PipelineLayout(context, bindings, {}, push_constant_size, push_constant_stages) {}

PipelineLayout::PipelineLayout(Context& context, const std::vector<DescriptorBinding>& bindings,
                               const std::vector<std::vector<DescriptorBinding>>& further_sets,
                               uint32_t push_constant_size, VkShaderStageFlags push_constant_stages)
    : bindings_(bindings),
      push_constant_size_(push_constant_size),
      push_constant_stages_(push_constant_stages) {
  std::vector<VkDescriptorSetLayout> handles;
  const auto add = [&](const std::vector<DescriptorBinding>& set, VkDescriptorSetLayoutCreateFlags flags) {
    handles.push_back(create_set_layout(context, set, flags));
    set_layouts_.emplace_back(context.device(), handles.back());
  };
  add(bindings, VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR);
  for (const auto& set : further_sets) add(set, 0);

  const VkPushConstantRange range{push_constant_stages, 0, push_constant_size};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = uint32_t(handles.size());
  info.pSetLayouts = handles.data();
  info.pushConstantRangeCount = push_constant_size > 0 ? 1 : 0;
  info.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  // On failure the set layouts are destroyed with their member.
  VK_CHECK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout),
           "creating a pipeline layout");
  layout_ = {context.device(), layout};
}

VkDescriptorType PipelineLayout::descriptor_type(uint32_t binding) const {
  for (const DescriptorBinding& b : bindings_)
    if (b.binding == binding) return b.type;
  assert(!"a descriptor pushed to a binding its layout does not have");
  return VK_DESCRIPTOR_TYPE_MAX_ENUM;
}

void PipelineLayout::push_constants(VkCommandBuffer cmd, const void* data, uint32_t size) const {
  assert(size > 0 && size <= push_constant_size_ && "push constants the layout has no room for");
  vkCmdPushConstants(cmd, layout_.get(), push_constant_stages_, 0, size, data);
}

namespace {

// Specialization constants 0, 1, ... as 32-bit values (null info when there are none).
class Specialization {
 public:
  explicit Specialization(const std::vector<uint32_t>& constants) : values_(constants) {
    for (uint32_t i = 0; i < values_.size(); ++i)
      entries_.push_back({i, i * uint32_t(sizeof(uint32_t)), sizeof(uint32_t)});
    info_.mapEntryCount = uint32_t(entries_.size());
    info_.pMapEntries = entries_.data();
    info_.dataSize = values_.size() * sizeof(uint32_t);
    info_.pData = values_.data();
  }
  const VkSpecializationInfo* info() const { return values_.empty() ? nullptr : &info_; }

 private:
  std::vector<uint32_t> values_;
  std::vector<VkSpecializationMapEntry> entries_;
  VkSpecializationInfo info_{};
};

}  // namespace

Pipeline::Pipeline(Context& context, const PipelineLayout& layout, const ShaderModule& compute,
                   const std::string& name, const std::vector<uint32_t>& constants) {
  const Specialization specialization(constants);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = compute.handle();
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = specialization.info();
  info.layout = layout.handle();
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(context.device(), context.pipeline_cache(), 1, &info, nullptr,
                                    &pipeline),
           "creating the compute pipeline " + name);
  pipeline_ = {context.device(), pipeline};
}

Pipeline::Pipeline(Context& context, const PipelineLayout& layout,
                   const GraphicsPipelineDesc& desc) {
  const Specialization specialization(desc.constants);
  VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = desc.vertex->handle();
  stages[0].pName = "main";
  stages[0].pSpecializationInfo = specialization.info();
  if (desc.fragment) {
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = desc.fragment->handle();
    stages[1].pName = "main";
    stages[1].pSpecializationInfo = specialization.info();
  }

  // Vertices are pulled from storage buffers in the vertex shader: no vertex input state.
  VkPipelineVertexInputStateCreateInfo vertex_input{
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = desc.topology;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cull_mode;
  raster.frontFace = desc.front_face;
  raster.lineWidth = 1.0f;
  raster.depthBiasEnable = desc.depth_bias_constant != 0.0f || desc.depth_bias_slope != 0.0f;
  raster.depthBiasConstantFactor = desc.depth_bias_constant;
  raster.depthBiasSlopeFactor = desc.depth_bias_slope;
  VkPipelineMultisampleStateCreateInfo multisample{
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = desc.samples;
  VkPipelineDepthStencilStateCreateInfo depth{
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = desc.depth_format != VK_FORMAT_UNDEFINED;
  depth.depthWriteEnable = depth.depthTestEnable && desc.depth_write;
  depth.depthCompareOp = desc.depth_compare;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                    VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  if (desc.blend) {
    // colour = src * a + dst * (1 - a); the target's alpha stays opaque where it was.
    blend_attachment.blendEnable = VK_TRUE;
    blend_attachment.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend_attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend_attachment.colorBlendOp = VK_BLEND_OP_ADD;
    blend_attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    blend_attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend_attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  const std::vector<VkPipelineColorBlendAttachmentState> blend_attachments(
      desc.color_formats.size(), blend_attachment);
  VkPipelineColorBlendStateCreateInfo blend{
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = uint32_t(blend_attachments.size());
  blend.pAttachments = blend_attachments.data();
  const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamic_states;

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = uint32_t(desc.color_formats.size());
  rendering.pColorAttachmentFormats = desc.color_formats.data();
  rendering.depthAttachmentFormat = desc.depth_format;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = desc.fragment ? 2 : 1;  // depth-only passes may have no fragment stage
  info.pStages = stages;
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout.handle();
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(context.device(), context.pipeline_cache(), 1, &info, nullptr,
                                     &pipeline),
           "creating the graphics pipeline " + desc.name);
  pipeline_ = {context.device(), pipeline};
}

DescriptorPush& DescriptorPush::buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                       VkDeviceSize range) {
  buffers_.push_back({buffer, offset, range});
  // The layout's storage or uniform type, at push().
  return add_write(binding, VK_DESCRIPTOR_TYPE_MAX_ENUM, int(buffers_.size() - 1));
}

DescriptorPush& DescriptorPush::image(uint32_t binding, VkImageView view, VkSampler sampler,
                                      VkImageLayout layout) {
  images_.push_back({sampler, view, layout});
  return add_write(binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                   -1 - int(images_.size() - 1));
}

DescriptorPush& DescriptorPush::storage_image(uint32_t binding, VkImageView view) {
  images_.push_back({VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL});
  return add_write(binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, -1 - int(images_.size() - 1));
}

DescriptorPush& DescriptorPush::bound_set(uint32_t index, VkDescriptorSet set) {
  assert(index > 0 && "set 0 is the pushed one");
  bound_sets_.emplace_back(index, set);
  return *this;
}

DescriptorPush& DescriptorPush::add_write(uint32_t binding, VkDescriptorType type, int info_index) {
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  writes_.push_back(write);
  info_index_.push_back(info_index);
  return *this;
}

void DescriptorPush::push(Context& context, VkCommandBuffer cmd, VkPipelineBindPoint bind_point,
                          const PipelineLayout& layout) {
  // The infos are pointed at only now, when the vectors have stopped growing.
  for (size_t i = 0; i < writes_.size(); ++i) {
    const VkDescriptorType type = layout.descriptor_type(writes_[i].dstBinding);
    if (info_index_[i] >= 0) {
      assert((type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER ||
              type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER) &&
             "a buffer pushed to an image binding");
      writes_[i].descriptorType = type;
      writes_[i].pBufferInfo = &buffers_[size_t(info_index_[i])];
    } else {
      assert(writes_[i].descriptorType == type && "an image pushed to another kind of binding");
      writes_[i].pImageInfo = &images_[size_t(-1 - info_index_[i])];
    }
  }
  context.cmd_push_descriptor_set(cmd, bind_point, layout.handle(), 0,
                                  static_cast<uint32_t>(writes_.size()), writes_.data());
  for (const auto& [index, set] : bound_sets_)
    vkCmdBindDescriptorSets(cmd, bind_point, layout.handle(), index, 1, &set, 0, nullptr);
}

}  // namespace versor::gpu
