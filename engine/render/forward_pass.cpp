#include "versor/render/forward_pass.h"

#include "versor/gpu/context.h"
#include "versor/render/draw_loop.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

gpu::GraphicsPipelineDesc pipeline_desc(const gpu::ShaderModule& vertex,
                                        const gpu::ShaderModule& fragment, VkFormat color_format,
                                        bool double_sided) {
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = &vertex;
  desc.fragment = &fragment;
  desc.color_format = color_format;
  desc.depth_format = ForwardPass::kDepthFormat;
  desc.cull_mode = double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
  // project_perspective() flips y for Vulkan's clip space, which keeps counter-clockwise
  // triangles counter-clockwise on screen.
  desc.front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  desc.depth_compare = VK_COMPARE_OP_GREATER;  // reverse-Z
  desc.name = double_sided ? "forward (double-sided)" : "forward";
  return desc;
}

}  // namespace

ForwardPass::ForwardPass(gpu::Context& context, VkFormat color_format)
    : context_(context),
      vertex_(context, "forward.vert"),
      fragment_(context, "forward.frag"),
      vertex_1light_(context, "forward_1light.vert"),
      fragment_1light_(context, "forward_1light.frag"),
      layout_(
          context,
          {{VERSOR_FORWARD_BINDING_POSITIONS, kStorage, kVertex},
           {VERSOR_FORWARD_BINDING_FRAMES, kStorage, kVertex},
           {VERSOR_FORWARD_BINDING_UVS, kStorage, kVertex},
           {VERSOR_FORWARD_BINDING_NODES, kStorage, kVertex},
           {VERSOR_FORWARD_BINDING_MATERIALS, kStorage, kFragment},
           {VERSOR_FORWARD_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kVertex | kFragment},
           {VERSOR_FORWARD_BINDING_BASE_COLOR, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
            kFragment},
           {VERSOR_FORWARD_BINDING_NORMAL_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
            kFragment},
           {VERSOR_FORWARD_BINDING_UVS1, kStorage, kVertex}},
          sizeof(shader::GpuDrawConstants), kVertex | kFragment),
      culled_(context, layout_, pipeline_desc(vertex_, fragment_, color_format, false)),
      double_sided_(context, layout_, pipeline_desc(vertex_, fragment_, color_format, true)),
      culled_1light_(context, layout_,
                     pipeline_desc(vertex_1light_, fragment_1light_, color_format, false)),
      double_sided_1light_(context, layout_,
                           pipeline_desc(vertex_1light_, fragment_1light_, color_format, true)) {}

void ForwardPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const {
  const bool one_light = scene.light_count() <= 1;
  record_draws(
      context_, cmd, scene, extent, layout_, (one_light ? culled_1light_ : culled_).handle(),
      (one_light ? double_sided_1light_ : double_sided_).handle(),
      [&](const GpuDraw&, const GpuMesh& mesh, const GpuMaterialTextures& textures) {
        gpu::DescriptorPush push;
        push.buffer(VERSOR_FORWARD_BINDING_POSITIONS, kStorage, mesh.positions.handle())
            .buffer(VERSOR_FORWARD_BINDING_FRAMES, kStorage, mesh.frames.handle())
            .buffer(VERSOR_FORWARD_BINDING_UVS, kStorage, mesh.uvs.handle())
            .buffer(VERSOR_FORWARD_BINDING_UVS1, kStorage, mesh.uvs1.handle())
            .buffer(VERSOR_FORWARD_BINDING_NODES, kStorage, scene.nodes().handle())
            .buffer(VERSOR_FORWARD_BINDING_MATERIALS, kStorage, scene.materials().handle())
            .buffer(VERSOR_FORWARD_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                    scene.frame().handle())
            .image(VERSOR_FORWARD_BINDING_BASE_COLOR, textures.base_color,
                   textures.base_color_sampler)
            .image(VERSOR_FORWARD_BINDING_NORMAL_MAP, textures.normal, textures.normal_sampler);
        return push;
      });
}

}  // namespace versor::render
