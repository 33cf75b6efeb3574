#include "versor/render/forward_tbn_pass.h"

#include "shared/forward_tbn.h"
#include "versor/gpu/context.h"
#include "versor/render/draw_loop.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

gpu::GraphicsPipelineDesc desc_for(const gpu::ShaderModule& vertex,
                                   const gpu::ShaderModule& fragment, VkFormat color,
                                   VkFormat depth, bool double_sided) {
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = &vertex;
  desc.fragment = &fragment;
  desc.color_format = color;
  desc.depth_format = depth;
  desc.cull_mode = double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
  desc.front_face =
      VK_FRONT_FACE_COUNTER_CLOCKWISE;  // the projection flips y, as in the quaternion path
  desc.depth_compare = VK_COMPARE_OP_GREATER;
  desc.name = double_sided ? "forward reference (double-sided)" : "forward reference";
  return desc;
}

}  // namespace

ForwardTbnPass::ForwardTbnPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format)
    : context_(context),
      vertex_(context, "forward_tbn.vert"),
      fragment_(context, "forward_tbn.frag"),
      layout_(context,
              {{VERSOR_TBN_BINDING_POSITIONS, kStorage, kVertex},
               {VERSOR_TBN_BINDING_NORMALS, kStorage, kVertex},
               {VERSOR_TBN_BINDING_TANGENTS, kStorage, kVertex},
               {VERSOR_TBN_BINDING_UVS, kStorage, kVertex},
               {VERSOR_TBN_BINDING_UVS1, kStorage, kVertex},
               {VERSOR_TBN_BINDING_NODES, kStorage, kVertex},
               {VERSOR_TBN_BINDING_MATERIALS, kStorage, kFragment},
               {VERSOR_TBN_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kVertex | kFragment},
               {VERSOR_TBN_BINDING_BASE_COLOR, kSampled, kFragment},
               {VERSOR_TBN_BINDING_NORMAL_MAP, kSampled, kFragment}},
              sizeof(shader::GpuDrawConstants), kVertex | kFragment),
      culled_(context, layout_, desc_for(vertex_, fragment_, color_format, depth_format, false)),
      double_sided_(context, layout_,
                    desc_for(vertex_, fragment_, color_format, depth_format, true)) {}

void ForwardTbnPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const {
  record_draws(
      context_, cmd, scene, extent, layout_, culled_.handle(), double_sided_.handle(),
      [&](const GpuDraw&, const GpuMesh& mesh, const GpuMaterialTextures& textures) {
        gpu::DescriptorPush push;
        push.buffer(VERSOR_TBN_BINDING_POSITIONS, kStorage, mesh.positions.handle())
            .buffer(VERSOR_TBN_BINDING_NORMALS, kStorage, mesh.normals.handle())
            .buffer(VERSOR_TBN_BINDING_TANGENTS, kStorage, mesh.tangents.handle())
            .buffer(VERSOR_TBN_BINDING_UVS, kStorage, mesh.uvs.handle())
            .buffer(VERSOR_TBN_BINDING_UVS1, kStorage, mesh.uvs1.handle())
            .buffer(VERSOR_TBN_BINDING_NODES, kStorage, scene.node_matrices().handle())
            .buffer(VERSOR_TBN_BINDING_MATERIALS, kStorage, scene.materials().handle())
            .buffer(VERSOR_TBN_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                    scene.tbn_frame().handle())
            .image(VERSOR_TBN_BINDING_BASE_COLOR, textures.base_color, textures.base_color_sampler)
            .image(VERSOR_TBN_BINDING_NORMAL_MAP, textures.normal, textures.normal_sampler);
        return push;
      });
}

}  // namespace versor::render
