#include "versor/render/passes/draw_bindings.h"

#include <array>
#include <span>

#include "shared/compact_vertex.h"
#include "shared/environment.h"
#include "shared/forward.h"
#include "shared/forward_tbn.h"
#include "shared/shadow.h"
#include "versor/error.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/forward_pass.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;

// TEXCOORD_n's binding by set number n: the quaternion path's float stream (shared/forward.h),
// its compact stream (TEXCOORD_1 onwards, TEXCOORD_0 being in the compact vertex) and the
// reference pipeline's (shared/forward_tbn.h).
constexpr std::array<uint32_t, kUvSetCount> kQuatUvBindings{
    VERSOR_FORWARD_BINDING_UVS, VERSOR_FORWARD_BINDING_UVS1, VERSOR_FORWARD_BINDING_UVS2,
    VERSOR_FORWARD_BINDING_UVS3};
constexpr std::array<uint32_t, kUvSetCount - 1> kCompactUvBindings{
    VERSOR_FORWARD_BINDING_COMPACT_UVS1, VERSOR_FORWARD_BINDING_COMPACT_UVS2,
    VERSOR_FORWARD_BINDING_COMPACT_UVS3};
constexpr std::array<uint32_t, kUvSetCount> kTbnUvBindings{
    VERSOR_TBN_BINDING_UVS, VERSOR_TBN_BINDING_UVS1, VERSOR_TBN_BINDING_UVS2,
    VERSOR_TBN_BINDING_UVS3};

}  // namespace

namespace {

void push_draw_inputs(gpu::DescriptorPush& push, const GpuScene& scene,
                      const GpuMaterialTextures& textures, bool shadow_pass) {
  push.buffer(VERSOR_DRAW_BINDING_VIEW, scene.view().handle())
      .buffer(VERSOR_DRAW_BINDING_MATERIALS, scene.materials().handle())
      .buffer(VERSOR_DRAW_BINDING_LIGHTS, scene.lights().handle());
  for (uint32_t t = 0; t < VERSOR_TEXTURE_COUNT; ++t)
    push.image(VERSOR_DRAW_BINDING_TEXTURES + t, textures[t].view, textures[t].sampler);
  push_environment(push, scene.environment());
  push_shadows(push, scene.shadows(), shadow_pass);
}

}  // namespace

void set_viewport(VkCommandBuffer cmd, VkExtent2D extent) {
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void push_shadows(gpu::DescriptorPush& push, const ShadowMaps& shadows, bool stand_in) {
  push.image(VERSOR_SHADOW_BINDING_ATLAS,
             stand_in ? shadows.stand_in().view() : shadows.lookup_view(), shadows.sampler())
      .buffer(VERSOR_SHADOW_BINDING_VIEWS, shadows.views().handle());
}

void push_environment(gpu::DescriptorPush& push, const Environment& environment) {
  push.buffer(VERSOR_ENVIRONMENT_BINDING_IRRADIANCE, environment.irradiance().handle())
      .image(VERSOR_ENVIRONMENT_BINDING_SPECULAR, environment.specular().view(),
             environment.specular_sampler())
      .image(VERSOR_ENVIRONMENT_BINDING_BRDF, environment.brdf_table().view(),
             environment.table_sampler());
}

gpu::PipelineLayout make_quat_draw_layout(gpu::Context& context, uint32_t push_constant_size) {
  return gpu::PipelineLayout(context, VERSOR_GPU_BINDINGS(VERSOR_FORWARD_BINDINGS),
                             push_constant_size, kVertex | kFragment);
}

gpu::PipelineLayout make_tbn_draw_layout(gpu::Context& context) {
  return gpu::PipelineLayout(context, VERSOR_GPU_BINDINGS(VERSOR_TBN_BINDINGS),
                             sizeof(shader::GpuDrawConstants), kVertex | kFragment);
}

gpu::Program quat_draw_program(gpu::Context& context, std::initializer_list<std::string> shaders) {
  return gpu::Program(context, VK_PIPELINE_BIND_POINT_GRAPHICS, make_quat_draw_layout(context),
                      shaders);
}

gpu::Program tbn_draw_program(gpu::Context& context, std::initializer_list<std::string> shaders) {
  return gpu::Program(context, VK_PIPELINE_BIND_POINT_GRAPHICS, make_tbn_draw_layout(context),
                      shaders);
}

gpu::DescriptorPush quat_draw_descriptors(const GpuScene& scene, const GpuDraw& draw,
                                          const GpuMaterialTextures& textures, bool shadow_pass) {
  const GpuMesh& mesh = scene.meshes()[draw.mesh];
  const GpuSkinnedInstance* skinned =
      draw.skinned >= 0 ? &scene.skinned()[size_t(draw.skinned)] : nullptr;
  const GpuMorphedInstance* morphed =
      draw.morphed >= 0 ? &scene.morphed()[size_t(draw.morphed)] : nullptr;
  // Every binding needs a buffer; those the draw's streams leave unread get a stand-in.
  const gpu::Buffer& stand_in =
      mesh.compact.handle() != VK_NULL_HANDLE ? mesh.compact : mesh.positions;
  const auto or_compact = [&](const gpu::Buffer& b) {
    return (b.handle() != VK_NULL_HANDLE ? b : stand_in).handle();
  };
  gpu::DescriptorPush push;
  push_draw_inputs(push, scene, textures, shadow_pass);
  push.buffer(VERSOR_FORWARD_BINDING_POSITIONS, or_compact(skinned   ? skinned->positions
                                                           : morphed ? morphed->positions
                                                                     : mesh.positions))
      .buffer(VERSOR_FORWARD_BINDING_FRAMES, or_compact(skinned   ? skinned->tangent_frames
                                                        : morphed ? morphed->tangent_frames
                                                                  : mesh.tangent_frames))
      .buffer(VERSOR_FORWARD_BINDING_NODES, scene.nodes().handle())
      .buffer(VERSOR_FORWARD_BINDING_COLORS, or_compact(mesh.colors))
      .buffer(VERSOR_FORWARD_BINDING_COMPACT, or_compact(mesh.compact))
      .buffer(VERSOR_FORWARD_BINDING_COMPACT_RANGES, mesh.compact_ranges.handle());
  for (size_t set = 0; set < kUvSetCount; ++set)
    push.buffer(kQuatUvBindings[set], or_compact(mesh.uv_sets[set]));
  for (size_t set = 1; set < kUvSetCount; ++set)
    push.buffer(kCompactUvBindings[set - 1], or_compact(mesh.compact_uvs[set - 1]));
  return push;
}

gpu::DescriptorPush tbn_draw_descriptors(const GpuScene& scene, const GpuDraw& draw,
                                         const GpuMaterialTextures& textures, bool shadow_pass) {
  const GpuMesh& mesh = scene.meshes()[draw.mesh];
  if (!mesh.streams.float_vertices || !mesh.streams.reference)
    throw Error("scene '" + scene.name() +
                "': the reference pipeline draws before its streams are uploaded "
                "(GpuScene::prepare(TangentPath::tbn) first)");
  const GpuSkinnedInstance* skinned =
      draw.skinned >= 0 ? &scene.skinned()[size_t(draw.skinned)] : nullptr;
  const GpuMorphedInstance* morphed =
      draw.morphed >= 0 ? &scene.morphed()[size_t(draw.morphed)] : nullptr;
  gpu::DescriptorPush push;
  push_draw_inputs(push, scene, textures, shadow_pass);
  push.buffer(VERSOR_TBN_BINDING_POSITIONS, (skinned   ? skinned->lbs_positions
                                             : morphed ? morphed->positions
                                                       : mesh.positions)
                                                .handle())
      .buffer(VERSOR_TBN_BINDING_NORMALS, (skinned   ? skinned->lbs_normals
                                           : morphed ? morphed->normals
                                                     : mesh.normals)
                                              .handle())
      .buffer(VERSOR_TBN_BINDING_TANGENTS, (skinned   ? skinned->lbs_tangents
                                            : morphed ? morphed->tangents
                                                      : mesh.tangents)
                                               .handle())
      .buffer(VERSOR_TBN_BINDING_NODES, scene.node_matrices().handle())
      .buffer(VERSOR_TBN_BINDING_COLORS, mesh.colors.handle());
  for (size_t set = 0; set < kUvSetCount; ++set)
    push.buffer(kTbnUvBindings[set], mesh.uv_sets[set].handle());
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

gpu::GraphicsPipelineDesc overlay_pipeline_desc(const gpu::Program& program,
                                                std::string_view vertex, std::string_view fragment,
                                                VkFormat color_format, const std::string& name) {
  gpu::GraphicsPipelineDesc d;
  d.vertex = &program.shader(vertex);
  d.fragment = &program.shader(fragment);
  d.color_formats = {color_format};
  d.depth_format = ForwardPass::kDepthFormat;
  d.cull_mode = VK_CULL_MODE_NONE;
  d.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reverse-Z
  d.name = name;
  return d;
}

}  // namespace versor::render
