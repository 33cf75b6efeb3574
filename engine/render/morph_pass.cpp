#include "versor/render/morph_pass.h"

#include "shared/morph.h"
#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkPipelineStageFlags2 kReaders =
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

}  // namespace

MorphPass::MorphPass(gpu::Context& context)
    : context_(context),
      shader_(context, "morph.comp"),
      layout_(context,
              {{VERSOR_MORPH_BINDING_POSITIONS, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_FRAMES, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_NORMALS, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_TANGENTS, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_DELTAS, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_WEIGHTS, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_OUT_POSITIONS, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_OUT_FRAMES, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_OUT_NORMALS, kStorage, kCompute},
               {VERSOR_MORPH_BINDING_OUT_TANGENTS, kStorage, kCompute}},
              sizeof(shader::GpuMorphConstants), kCompute),
      pipeline_(context, layout_, shader_, "morph targets") {}

void MorphPass::record(VkCommandBuffer cmd, const GpuScene& scene) const {
  if (scene.morphed().empty()) return;
  // The previous frame's draws and skinning read the buffers this pass overwrites.
  gpu::memory_barrier(cmd, kReaders, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_NONE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
  for (const GpuMorphedInstance& m : scene.morphed()) {
    const GpuMesh& mesh = scene.meshes()[m.mesh];
    gpu::DescriptorPush push;
    push.buffer(VERSOR_MORPH_BINDING_POSITIONS, kStorage, mesh.positions.handle())
        .buffer(VERSOR_MORPH_BINDING_FRAMES, kStorage, mesh.frames.handle())
        .buffer(VERSOR_MORPH_BINDING_NORMALS, kStorage, mesh.normals.handle())
        .buffer(VERSOR_MORPH_BINDING_TANGENTS, kStorage, mesh.tangents.handle())
        .buffer(VERSOR_MORPH_BINDING_DELTAS, kStorage, mesh.morph_deltas.handle())
        .buffer(VERSOR_MORPH_BINDING_WEIGHTS, kStorage, m.weights.handle())
        .buffer(VERSOR_MORPH_BINDING_OUT_POSITIONS, kStorage, m.positions.handle())
        .buffer(VERSOR_MORPH_BINDING_OUT_FRAMES, kStorage, m.frames.handle())
        .buffer(VERSOR_MORPH_BINDING_OUT_NORMALS, kStorage, m.normals.handle())
        .buffer(VERSOR_MORPH_BINDING_OUT_TANGENTS, kStorage, m.tangents.handle());
    push.push(context_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
    const shader::GpuMorphConstants constants{mesh.vertex_count, mesh.target_count, 0, 0};
    vkCmdPushConstants(cmd, layout_.handle(), kCompute, 0, sizeof(constants), &constants);
    vkCmdDispatch(
        cmd, (mesh.vertex_count + VERSOR_MORPH_WORKGROUP_SIZE - 1) / VERSOR_MORPH_WORKGROUP_SIZE, 1,
        1);
  }
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kReaders,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

}  // namespace versor::render
