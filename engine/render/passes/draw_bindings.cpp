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

// Where each path's vertex shader reads a vertex stream: the quaternion path's float streams
// (shared/forward.h; the compact stream and its further UV sets are bound beside them) and the
// reference path's (shared/forward_tbn.h). A draw binds the mesh's buffer of each stream, or its
// instance's posed one (posed_buffer).
struct StreamBinding {
  VertexStream stream;
  uint32_t binding;
};
constexpr StreamBinding kQuatStreamBindings[] = {
    {VertexStream::position, VERSOR_FORWARD_BINDING_POSITIONS},
    {VertexStream::tangent_frame, VERSOR_FORWARD_BINDING_FRAMES},
    {uv_stream(0), VERSOR_FORWARD_BINDING_UVS},
    {uv_stream(1), VERSOR_FORWARD_BINDING_UVS1},
    {uv_stream(2), VERSOR_FORWARD_BINDING_UVS2},
    {uv_stream(3), VERSOR_FORWARD_BINDING_UVS3},
    {VertexStream::color, VERSOR_FORWARD_BINDING_COLORS}};
constexpr StreamBinding kTbnStreamBindings[] = {
    {VertexStream::position, VERSOR_TBN_BINDING_POSITIONS},
    {VertexStream::reference_normal, VERSOR_TBN_BINDING_NORMALS},
    {VertexStream::reference_tangent, VERSOR_TBN_BINDING_TANGENTS},
    {uv_stream(0), VERSOR_TBN_BINDING_UVS},
    {uv_stream(1), VERSOR_TBN_BINDING_UVS1},
    {uv_stream(2), VERSOR_TBN_BINDING_UVS2},
    {uv_stream(3), VERSOR_TBN_BINDING_UVS3},
    {VertexStream::color, VERSOR_TBN_BINDING_COLORS}};
static_assert(kUvSetCount == 4, "a binding per UV set in each path's table");
// TEXCOORD_1 onwards in the compact stream (TEXCOORD_0 is in the compact vertex).
constexpr std::array<uint32_t, kUvSetCount - 1> kCompactUvBindings{
    VERSOR_FORWARD_BINDING_COMPACT_UVS1, VERSOR_FORWARD_BINDING_COMPACT_UVS2,
    VERSOR_FORWARD_BINDING_COMPACT_UVS3};

// The buffer a posed instance's draw reads for `stream` in place of the mesh's, or null where
// the pose leaves the stream as the mesh has it: the skinning pass's outputs (dual quaternion for
// the quaternion path, linear blend for the reference path), else the morph pass's.
const gpu::Buffer* posed_buffer(const GpuSkinnedInstance* skinned,
                                const GpuMorphedInstance* morphed, bool quaternion_path,
                                VertexStream stream) {
  if (skinned) {
    switch (stream) {
      case VertexStream::position:
        return quaternion_path ? &skinned->positions : &skinned->lbs_positions;
      case VertexStream::tangent_frame:
        return &skinned->tangent_frames;
      case VertexStream::reference_normal:
        return &skinned->lbs_normals;
      case VertexStream::reference_tangent:
        return &skinned->lbs_tangents;
      default:
        return nullptr;
    }
  }
  if (morphed) {
    switch (stream) {
      case VertexStream::position:
        return &morphed->positions;
      case VertexStream::tangent_frame:
        return &morphed->tangent_frames;
      case VertexStream::reference_normal:
        return &morphed->normals;
      case VertexStream::reference_tangent:
        return &morphed->tangents;
      default:
        return nullptr;
    }
  }
  return nullptr;
}

// What a draw reads its streams from: the mesh, and its instance's posed outputs where it has
// them; looked up once per draw.
struct DrawSources {
  const GpuMesh& mesh;
  const GpuSkinnedInstance* skinned;
  const GpuMorphedInstance* morphed;
  // The buffer of `stream` on the quaternion path, or on the reference path.
  const gpu::Buffer& stream(bool quaternion_path, VertexStream s) const {
    const gpu::Buffer* posed = posed_buffer(skinned, morphed, quaternion_path, s);
    return posed ? *posed : mesh.buffer(s);
  }
};

DrawSources draw_sources(const GpuScene& scene, const GpuDraw& draw) {
  return DrawSources{scene.meshes()[draw.mesh],
                     draw.skinned >= 0 ? &scene.skinned()[size_t(draw.skinned)] : nullptr,
                     draw.morphed >= 0 ? &scene.morphed()[size_t(draw.morphed)] : nullptr};
}

}  // namespace

namespace {

void push_draw_inputs(gpu::DescriptorPush& push, const GpuScene& scene,
                      VkDescriptorSet textures, bool shadow_pass,
                      const TransmissionSource* transmission) {
  push.buffer(VERSOR_DRAW_BINDING_VIEW, scene.view().handle())
      .buffer(VERSOR_DRAW_BINDING_MATERIALS, scene.materials().handle())
      .buffer(VERSOR_DRAW_BINDING_LIGHTS, scene.lights().handle());
  const TextureStandIn stand_in = scene.texture_stand_in();
  push.image(VERSOR_DRAW_BINDING_TRANSMISSION, transmission ? transmission->view() : stand_in.view,
             transmission ? transmission->sampler() : stand_in.sampler);
  push.bound_set(VERSOR_MATERIAL_SET, textures);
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
                             {VERSOR_GPU_BINDINGS(VERSOR_MATERIAL_TEXTURE_BINDINGS)},
                             push_constant_size, kVertex | kFragment);
}

gpu::PipelineLayout make_tbn_draw_layout(gpu::Context& context) {
  return gpu::PipelineLayout(context, VERSOR_GPU_BINDINGS(VERSOR_TBN_BINDINGS),
                             {VERSOR_GPU_BINDINGS(VERSOR_MATERIAL_TEXTURE_BINDINGS)},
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
                                          VkDescriptorSet textures, bool shadow_pass,
                                          const TransmissionSource* transmission) {
  const GpuMesh& mesh = scene.meshes()[draw.mesh];
  // Every binding needs a buffer; those the draw's streams leave unread get a stand-in.
  const gpu::Buffer& stand_in =
      mesh.compact.handle() != VK_NULL_HANDLE ? mesh.compact : mesh.buffer(VertexStream::position);
  const auto or_compact = [&](const gpu::Buffer& b) {
    return (b.handle() != VK_NULL_HANDLE ? b : stand_in).handle();
  };
  gpu::DescriptorPush push;
  push_draw_inputs(push, scene, textures, shadow_pass, transmission);
  const DrawSources sources = draw_sources(scene, draw);
  for (const StreamBinding& b : kQuatStreamBindings)
    push.buffer(b.binding, or_compact(sources.stream(true, b.stream)));
  push.buffer(VERSOR_FORWARD_BINDING_NODES, scene.nodes().handle())
      .buffer(VERSOR_FORWARD_BINDING_COMPACT, or_compact(mesh.compact))
      .buffer(VERSOR_FORWARD_BINDING_COMPACT_RANGES, mesh.compact_ranges.handle());
  for (size_t set = 1; set < kUvSetCount; ++set)
    push.buffer(kCompactUvBindings[set - 1], or_compact(mesh.compact_uvs[set - 1]));
  return push;
}

gpu::DescriptorPush tbn_draw_descriptors(const GpuScene& scene, const GpuDraw& draw,
                                         VkDescriptorSet textures, bool shadow_pass,
                                         const TransmissionSource* transmission) {
  const GpuMesh& mesh = scene.meshes()[draw.mesh];
  if (!mesh.streams.float_vertices || !mesh.streams.reference)
    throw Error("scene '" + scene.name() +
                "': the reference pipeline draws before its streams are uploaded "
                "(GpuScene::prepare(TangentPath::tbn) first)");
  gpu::DescriptorPush push;
  push_draw_inputs(push, scene, textures, shadow_pass, transmission);
  const DrawSources sources = draw_sources(scene, draw);
  for (const StreamBinding& b : kTbnStreamBindings)
    push.buffer(b.binding, sources.stream(false, b.stream).handle());
  push.buffer(VERSOR_TBN_BINDING_NODES, scene.node_matrices().handle());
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
