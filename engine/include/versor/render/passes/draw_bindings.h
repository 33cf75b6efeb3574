// The descriptor layouts of the two vertex paths, each shared by the passes that draw meshes with
// it: the quaternion path (forward and G-buffer passes, shared/forward.h) and the reference
// NORMAL/TANGENT + matrices path (forward_tbn and G-buffer TBN passes, shared/forward_tbn.h).
#pragma once

#include <vulkan/vulkan.h>

#include <initializer_list>
#include <string>
#include <string_view>

#include "versor/gpu/pipeline.h"
#include "versor/gpu/program.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/resources/transmission_source.h"

namespace versor::render {

// The pipeline layout (one push-descriptor set, push constants of `push_constant_size` bytes,
// GpuDrawConstants first).
gpu::PipelineLayout make_quat_draw_layout(gpu::Context& context, uint32_t push_constant_size = 16);
gpu::PipelineLayout make_tbn_draw_layout(gpu::Context& context);
// A graphics program of `shaders` with the quaternion path's layout (make_quat_draw_layout's
// GpuDrawConstants), or with the reference path's.
gpu::Program quat_draw_program(gpu::Context& context, std::initializer_list<std::string> shaders);
gpu::Program tbn_draw_program(gpu::Context& context, std::initializer_list<std::string> shaders);

// The descriptors of one draw with its material's textures (their set, SceneTextures): the mesh's bind-pose vertices, or a
// skinned instance's skinning-pass outputs (dual quaternion for the quaternion path, linear blend
// for the reference path).
// shadow_pass: the draw renders the shadow atlas, so the atlas's own binding gets the stand-in.
// transmission: the opaque scene's copy transmissive materials read (null: a stand-in; only the
// blend pass draws transmissive materials).
gpu::DescriptorPush quat_draw_descriptors(const GpuScene& scene, const GpuDraw& draw,
                                          VkDescriptorSet textures, bool shadow_pass = false,
                                          const TransmissionSource* transmission = nullptr);
gpu::DescriptorPush tbn_draw_descriptors(const GpuScene& scene, const GpuDraw& draw,
                                         VkDescriptorSet textures, bool shadow_pass = false,
                                         const TransmissionSource* transmission = nullptr);

// Viewport and scissor covering a target of `extent` (depth 0 to 1), as every pass draws.
void set_viewport(VkCommandBuffer cmd, VkExtent2D extent);

// The environment's three bindings (shared/environment.h), the same in every layout that has them.
void push_environment(gpu::DescriptorPush& push, const Environment& environment);
// The shadow atlas (the scene's lookup view, or its stand-in) and views (shared/shadow.h), the
// same in every lit layout.
void push_shadows(gpu::DescriptorPush& push, const ShadowMaps& shadows, bool stand_in = false);

// A graphics pipeline description for drawing scene meshes: reverse-Z depth test, counter-
// clockwise front faces (project_view() flips y, which keeps them counter-clockwise on
// screen), back faces culled unless double-sided.
gpu::GraphicsPipelineDesc mesh_pipeline_desc(const gpu::ShaderModule& vertex,
                                             const gpu::ShaderModule& fragment,
                                             std::vector<VkFormat> color_formats,
                                             VkFormat depth_format, bool double_sided,
                                             const std::string& name);

// A graphics pipeline description for an overlay of the frame (Overlay::draw: particles, fur,
// surface frames) drawn with `program`'s shaders `vertex` and `fragment`: one colour target of
// `color_format`, the scene's depth target (ForwardPass::kDepthFormat) tested reverse-Z with
// GREATER_OR_EQUAL and written, both faces drawn.
gpu::GraphicsPipelineDesc overlay_pipeline_desc(const gpu::Program& program,
                                                std::string_view vertex, std::string_view fragment,
                                                VkFormat color_format, const std::string& name);

}  // namespace versor::render
