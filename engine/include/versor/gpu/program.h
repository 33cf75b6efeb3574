// A pass's shaders with the pipeline layout they share, used at one bind point (graphics or
// compute), as niagara's Program. The pass makes its pipelines from the program's shaders and
// layout, and records through it: binding a pipeline, pushing descriptors, pushing constants.
// So the bind point and the stages that see the push constants are given once, where the
// program is made, and not again at every command.
#pragma once

#include <vulkan/vulkan.h>

#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "versor/gpu/pipeline.h"
#include "versor/gpu/shader.h"

namespace versor::gpu {

class Program {
 public:
  // Loads `shaders` (names as find_shader takes them, e.g. "morph.comp"). Throws versor::Error
  // when a shader is missing or the device rejects it.
  Program(Context& context, VkPipelineBindPoint bind_point, PipelineLayout layout,
          std::initializer_list<std::string> shaders);
  // A compute program whose layout has `bindings` and `push_constant_size` bytes of push
  // constants (0: none).
  static Program compute(Context& context, const std::vector<DescriptorBinding>& bindings,
                         uint32_t push_constant_size, std::initializer_list<std::string> shaders);
  // A graphics program whose layout has `bindings` and `push_constant_size` bytes of push
  // constants (0: none) seen by `push_constant_stages`.
  static Program graphics(Context& context, const std::vector<DescriptorBinding>& bindings,
                          uint32_t push_constant_size, std::initializer_list<std::string> shaders,
                          VkShaderStageFlags push_constant_stages = VK_SHADER_STAGE_VERTEX_BIT |
                                                                    VK_SHADER_STAGE_FRAGMENT_BIT);

  Context& context() const { return *context_; }
  const PipelineLayout& layout() const { return layout_; }
  // The shader loaded as `name`; precondition: it is one of those the program was made with.
  const ShaderModule& shader(std::string_view name) const;

  void bind(VkCommandBuffer cmd, VkPipeline pipeline) const;
  // Pushes the descriptors as set 0. Precondition: their bindings are the layout's.
  void push(VkCommandBuffer cmd, DescriptorPush& descriptors) const;
  void push(VkCommandBuffer cmd, DescriptorPush&& descriptors) const { push(cmd, descriptors); }
  // Precondition: the layout's push-constant range holds a T.
  template <class T>
  void push_constants(VkCommandBuffer cmd, const T& constants) const {
    static_assert(std::is_trivially_copyable_v<T>, "push constants are copied as bytes");
    layout_.push_constants(cmd, &constants, uint32_t(sizeof(T)));
  }

 private:
  Context* context_;
  VkPipelineBindPoint bind_point_;
  PipelineLayout layout_;
  std::vector<std::pair<std::string, ShaderModule>> shaders_;
};

}  // namespace versor::gpu
