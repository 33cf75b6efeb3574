#include "versor/render/draw_bindings.h"

#include "shared/forward.h"
#include "shared/forward_tbn.h"

namespace versor::render {

static_assert(sizeof(shader::GpuDrawConstants) == 16);

namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

}  // namespace

gpu::PipelineLayout make_quat_draw_layout(gpu::Context& context, uint32_t push_constant_size) {
  return gpu::PipelineLayout(context,
                             {{VERSOR_FORWARD_BINDING_POSITIONS, kStorage, kVertex},
                              {VERSOR_FORWARD_BINDING_FRAMES, kStorage, kVertex},
                              {VERSOR_FORWARD_BINDING_UVS, kStorage, kVertex},
                              {VERSOR_FORWARD_BINDING_UVS1, kStorage, kVertex},
                              {VERSOR_FORWARD_BINDING_NODES, kStorage, kVertex},
                              {VERSOR_FORWARD_BINDING_MATERIALS, kStorage, kFragment},
                              {VERSOR_FORWARD_BINDING_FRAME, kUniform, kVertex | kFragment},
                              {VERSOR_FORWARD_BINDING_BASE_COLOR, kSampled, kFragment},
                              {VERSOR_FORWARD_BINDING_NORMAL_MAP, kSampled, kFragment},
                              {VERSOR_FORWARD_BINDING_LIGHTS, kUniform, kFragment}},
                             push_constant_size, kVertex | kFragment);
}

gpu::PipelineLayout make_tbn_draw_layout(gpu::Context& context) {
  return gpu::PipelineLayout(context,
                             {{VERSOR_TBN_BINDING_POSITIONS, kStorage, kVertex},
                              {VERSOR_TBN_BINDING_NORMALS, kStorage, kVertex},
                              {VERSOR_TBN_BINDING_TANGENTS, kStorage, kVertex},
                              {VERSOR_TBN_BINDING_UVS, kStorage, kVertex},
                              {VERSOR_TBN_BINDING_UVS1, kStorage, kVertex},
                              {VERSOR_TBN_BINDING_NODES, kStorage, kVertex},
                              {VERSOR_TBN_BINDING_MATERIALS, kStorage, kFragment},
                              {VERSOR_TBN_BINDING_FRAME, kUniform, kVertex | kFragment},
                              {VERSOR_TBN_BINDING_BASE_COLOR, kSampled, kFragment},
                              {VERSOR_TBN_BINDING_NORMAL_MAP, kSampled, kFragment},
                              {VERSOR_TBN_BINDING_LIGHTS, kUniform, kFragment}},
                             sizeof(shader::GpuDrawConstants), kVertex | kFragment);
}

gpu::DescriptorPush quat_draw_descriptors(const GpuScene& scene, const GpuDraw& draw,
                                          const GpuMaterialTextures& textures) {
  const GpuMesh& mesh = scene.meshes()[draw.mesh];
  const GpuSkinnedInstance* skinned =
      draw.skinned >= 0 ? &scene.skinned()[size_t(draw.skinned)] : nullptr;
  gpu::DescriptorPush push;
  push.buffer(VERSOR_FORWARD_BINDING_POSITIONS, kStorage,
              (skinned ? skinned->positions : mesh.positions).handle())
      .buffer(VERSOR_FORWARD_BINDING_FRAMES, kStorage,
              (skinned ? skinned->frames : mesh.frames).handle())
      .buffer(VERSOR_FORWARD_BINDING_UVS, kStorage, mesh.uvs.handle())
      .buffer(VERSOR_FORWARD_BINDING_UVS1, kStorage, mesh.uvs1.handle())
      .buffer(VERSOR_FORWARD_BINDING_NODES, kStorage, scene.nodes().handle())
      .buffer(VERSOR_FORWARD_BINDING_MATERIALS, kStorage, scene.materials().handle())
      .buffer(VERSOR_FORWARD_BINDING_FRAME, kUniform, scene.frame().handle())
      .image(VERSOR_FORWARD_BINDING_BASE_COLOR, textures.base_color, textures.base_color_sampler)
      .image(VERSOR_FORWARD_BINDING_NORMAL_MAP, textures.normal, textures.normal_sampler)
      .buffer(VERSOR_FORWARD_BINDING_LIGHTS, kUniform, scene.lights().handle());
  return push;
}

gpu::DescriptorPush tbn_draw_descriptors(const GpuScene& scene, const GpuDraw& draw,
                                         const GpuMaterialTextures& textures) {
  const GpuMesh& mesh = scene.meshes()[draw.mesh];
  const GpuSkinnedInstance* skinned =
      draw.skinned >= 0 ? &scene.skinned()[size_t(draw.skinned)] : nullptr;
  gpu::DescriptorPush push;
  push.buffer(VERSOR_TBN_BINDING_POSITIONS, kStorage,
              (skinned ? skinned->lbs_positions : mesh.positions).handle())
      .buffer(VERSOR_TBN_BINDING_NORMALS, kStorage,
              (skinned ? skinned->lbs_normals : mesh.normals).handle())
      .buffer(VERSOR_TBN_BINDING_TANGENTS, kStorage,
              (skinned ? skinned->lbs_tangents : mesh.tangents).handle())
      .buffer(VERSOR_TBN_BINDING_UVS, kStorage, mesh.uvs.handle())
      .buffer(VERSOR_TBN_BINDING_UVS1, kStorage, mesh.uvs1.handle())
      .buffer(VERSOR_TBN_BINDING_NODES, kStorage, scene.node_matrices().handle())
      .buffer(VERSOR_TBN_BINDING_MATERIALS, kStorage, scene.materials().handle())
      .buffer(VERSOR_TBN_BINDING_FRAME, kUniform, scene.tbn_frame().handle())
      .image(VERSOR_TBN_BINDING_BASE_COLOR, textures.base_color, textures.base_color_sampler)
      .image(VERSOR_TBN_BINDING_NORMAL_MAP, textures.normal, textures.normal_sampler)
      .buffer(VERSOR_TBN_BINDING_LIGHTS, kUniform, scene.lights().handle());
  return push;
}

gpu::GraphicsPipelineDesc mesh_pipeline_desc(const gpu::ShaderModule& vertex,
                                             const gpu::ShaderModule& fragment,
                                             std::vector<VkFormat> color_formats,
                                             VkFormat depth_format, bool double_sided,
                                             const std::string& name) {
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = &vertex;
  desc.fragment = &fragment;
  desc.color_formats = std::move(color_formats);
  desc.depth_format = depth_format;
  desc.cull_mode = double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
  desc.front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  desc.depth_compare = VK_COMPARE_OP_GREATER;  // reverse-Z
  desc.name = double_sided ? name + " (double-sided)" : name;
  return desc;
}

}  // namespace versor::render
