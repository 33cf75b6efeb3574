#include "versor/gpu/program.h"

#include <cassert>

namespace versor::gpu {

Program::Program(Context& context, VkPipelineBindPoint bind_point, PipelineLayout layout,
                 std::initializer_list<std::string> shaders)
    : context_(&context), bind_point_(bind_point), layout_(std::move(layout)) {
  shaders_.reserve(shaders.size());
  for (const std::string& name : shaders) shaders_.emplace_back(name, ShaderModule(context, name));
}

Program Program::compute(Context& context, const std::vector<DescriptorBinding>& bindings,
                         uint32_t push_constant_size, std::initializer_list<std::string> shaders) {
  return Program(context, VK_PIPELINE_BIND_POINT_COMPUTE,
                 PipelineLayout(context, bindings, push_constant_size, VK_SHADER_STAGE_COMPUTE_BIT),
                 shaders);
}

Program Program::graphics(Context& context, const std::vector<DescriptorBinding>& bindings,
                          uint32_t push_constant_size, std::initializer_list<std::string> shaders,
                          VkShaderStageFlags push_constant_stages) {
  return Program(context, VK_PIPELINE_BIND_POINT_GRAPHICS,
                 PipelineLayout(context, bindings, push_constant_size, push_constant_stages),
                 shaders);
}

const ShaderModule& Program::shader(std::string_view name) const {
  for (const auto& [loaded, module] : shaders_)
    if (loaded == name) return module;
  assert(!"a shader the program was not made with");
  return shaders_.front().second;
}

void Program::bind(VkCommandBuffer cmd, VkPipeline pipeline) const {
  vkCmdBindPipeline(cmd, bind_point_, pipeline);
}

void Program::push(VkCommandBuffer cmd, DescriptorPush& descriptors) const {
  descriptors.push(*context_, cmd, bind_point_, layout_);
}

}  // namespace versor::gpu
