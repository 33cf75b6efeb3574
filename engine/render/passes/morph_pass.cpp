#include "versor/render/passes/morph_pass.h"

#include "shared/morph.h"
#include "versor/error.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"

namespace versor::render {

MorphPass::MorphPass(gpu::Context& context)
    : program_(gpu::Program::compute(context, VERSOR_GPU_BINDINGS(VERSOR_MORPH_BINDINGS),
                                     sizeof(shader::GpuMorphConstants), {"morph.comp"})),
      pipeline_(program_, "morph.comp", "morph targets") {}

void MorphPass::record(VkCommandBuffer cmd, const GpuScene& scene) const {
  if (scene.morphed().empty()) return;
  // The previous frame's draws and skinning read the buffers this pass overwrites.
  gpu::memory_barrier(cmd, kInstanceVertexReaders, VK_ACCESS_2_NONE,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE);
  program_.bind(cmd, pipeline_.handle());
  for (size_t k = 0; k < scene.morphed().size(); ++k) {
    const GpuMorphedInstance& m = scene.morphed()[k];
    const GpuMesh& mesh = scene.meshes()[m.mesh];
    const bool compact = mesh.compact.handle() != VK_NULL_HANDLE;
    const bool reference = mesh.buffer(VertexStream::reference_normal).handle() != VK_NULL_HANDLE;
    if (reference && m.normals.handle() == VK_NULL_HANDLE)
      throw Error("scene '" + scene.name() + "': a morphed mesh has reference streams but its " +
                  "instance has no morphed ones (GpuScene::prepare makes both)");
    // Bindings the shader leaves alone this time get a buffer that is there: an input the deltas
    // (read anyway), an output this dispatch's own positions (written anyway).
    const auto either = [&](const gpu::Buffer& b) {
      return b.handle() != VK_NULL_HANDLE ? b.handle() : mesh.morph_deltas.handle();
    };
    const auto or_output = [&](const gpu::Buffer& b) {
      return b.handle() != VK_NULL_HANDLE ? b.handle() : m.positions.handle();
    };
    gpu::DescriptorPush push;
    push.buffer(VERSOR_MORPH_BINDING_POSITIONS, either(mesh.buffer(VertexStream::position)))
        .buffer(VERSOR_MORPH_BINDING_FRAMES, either(mesh.buffer(VertexStream::tangent_frame)))
        .buffer(VERSOR_MORPH_BINDING_NORMALS, either(mesh.buffer(VertexStream::reference_normal)))
        .buffer(VERSOR_MORPH_BINDING_TANGENTS, either(mesh.buffer(VertexStream::reference_tangent)))
        .buffer(VERSOR_MORPH_BINDING_DELTAS, mesh.morph_deltas.handle())
        .buffer(VERSOR_MORPH_BINDING_WEIGHTS, scene.morph_weights(k).handle())
        .buffer(VERSOR_MORPH_BINDING_OUT_POSITIONS, m.positions.handle())
        .buffer(VERSOR_MORPH_BINDING_OUT_FRAMES, m.tangent_frames.handle())
        .buffer(VERSOR_MORPH_BINDING_OUT_NORMALS, or_output(m.normals))
        .buffer(VERSOR_MORPH_BINDING_OUT_TANGENTS, or_output(m.tangents))
        .buffer(VERSOR_MORPH_BINDING_COMPACT, either(mesh.compact))
        .buffer(VERSOR_MORPH_BINDING_COMPACT_RANGES, mesh.compact_ranges.handle());
    program_.push(cmd, push);
    const uint32_t inputs =
        (compact ? VERSOR_MORPH_COMPACT_BASE : 0u) | (reference ? VERSOR_MORPH_REFERENCE : 0u);
    const shader::GpuMorphConstants constants{mesh.vertex_count, mesh.target_count, inputs, 0};
    program_.push_constants(cmd, constants);
    vkCmdDispatch(
        cmd, (mesh.vertex_count + VERSOR_MORPH_WORKGROUP_SIZE - 1) / VERSOR_MORPH_WORKGROUP_SIZE, 1,
        1);
  }
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kInstanceVertexReaders,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

}  // namespace versor::render
