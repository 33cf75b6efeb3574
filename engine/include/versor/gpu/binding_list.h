// A pass's descriptor-set layout from the binding list its shaders/shared header declares.
//
// Each pass's header in shaders/shared/ names its bindings once, next to the binding indices, as a
// list macro that calls X(binding, type, stages, ...) once per binding:
//
//   #define VERSOR_CULL_BINDINGS(X) (backslash-continued)
//     X(VERSOR_CULL_BINDING_NODES, storage_buffer, compute, readonly, Nodes, GpuSpatial nodes[])
//     X(VERSOR_CULL_BINDING_PYRAMID, sampled_image, compute, , sampler2D, pyramid)
//
// `type` is one of the names in versor::gpu::binding_type, `stages` one of those in
// versor::gpu::binding_stages. What follows them is the binding's GLSL declaration, which the
// shaders expand from the same list (shaders/bindings.glsl) and C++ ignores. C++ expands the list
// with VERSOR_GPU_BINDINGS into the bindings of a PipelineLayout, which then also gives each pushed
// buffer its descriptor type (DescriptorPush::buffer), so that a binding's type and stages are
// written in one place.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "versor/gpu/pipeline.h"

namespace versor::gpu {

namespace binding_type {
inline constexpr VkDescriptorType storage_buffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
inline constexpr VkDescriptorType uniform_buffer = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
inline constexpr VkDescriptorType sampled_image = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
inline constexpr VkDescriptorType storage_image = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
}  // namespace binding_type

namespace binding_stages {
inline constexpr VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
inline constexpr VkShaderStageFlags vertex = VK_SHADER_STAGE_VERTEX_BIT;
inline constexpr VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
inline constexpr VkShaderStageFlags vertex_fragment =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
}  // namespace binding_stages

}  // namespace versor::gpu

// One entry of a binding list as a DescriptorBinding (with a trailing comma, for a braced list).
#define VERSOR_GPU_DESCRIPTOR_BINDING(binding, type, stages, ...)                        \
  ::versor::gpu::DescriptorBinding{uint32_t(binding), ::versor::gpu::binding_type::type, \
                                   ::versor::gpu::binding_stages::stages},

// The bindings of a list macro LIST (shaders/shared/*.h), in the list's order.
#define VERSOR_GPU_BINDINGS(LIST) \
  (std::vector<::versor::gpu::DescriptorBinding>{LIST(VERSOR_GPU_DESCRIPTOR_BINDING)})
