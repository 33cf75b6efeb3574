#include "versor/render/passes/skinning_pass.h"

#include "shared/skinning.h"
#include "versor/error.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"

namespace versor::render {

SkinningPass::SkinningPass(gpu::Context& context)
    : program_(gpu::Program::compute(context, VERSOR_GPU_BINDINGS(VERSOR_SKIN_BINDINGS),
                                     sizeof(shader::GpuSkinConstants),
                                     {"skinning_dq.comp", "skinning_lbs.comp"})),
      dq_(program_, "skinning_dq.comp", "dual-quaternion skinning"),
      lbs_(program_, "skinning_lbs.comp", "linear blend skinning") {}

void SkinningPass::record(VkCommandBuffer cmd, const GpuScene& scene, TangentPath tangents) const {
  if (scene.skinned().empty()) return;
  // The previous frame's draws (and bakes) read the buffers this pass overwrites.
  gpu::memory_barrier(cmd, kInstanceVertexReaders, VK_ACCESS_2_NONE,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE);
  const bool dq = tangents == TangentPath::quat;
  program_.bind(cmd, (dq ? dq_ : lbs_).handle());
  for (const GpuSkinnedInstance& s : scene.skinned()) {
    const GpuMesh& mesh = scene.meshes()[s.mesh];
    if (!dq && !mesh.streams.reference)
      throw Error("scene '" + scene.name() +
                  "': linear-blend skinning before the reference streams are uploaded "
                  "(GpuScene::prepare(TangentPath::tbn) first)");
    const GpuSkinBones& bones = scene.skin_bones()[s.skin];
    // glTF morphs first, then skins: a morphed instance's skinning starts from its morphed
    // vertices.
    const GpuMorphedInstance* m = s.morphed >= 0 ? &scene.morphed()[size_t(s.morphed)] : nullptr;
    // The dual-quaternion pass reads the compact stream and influences where the mesh has them
    // (a morphed instance's bind pose is the morph pass's float output); linear blending reads
    // float. Bindings a pass leaves unread get any valid buffer.
    const bool compact_vertices = dq && !m && mesh.compact.handle() != VK_NULL_HANDLE;
    const bool compact_influences = dq && mesh.compact_weights.handle() != VK_NULL_HANDLE;
    const gpu::Buffer& stand_in = mesh.compact.handle() != VK_NULL_HANDLE
                                      ? mesh.compact
                                      : mesh.buffer(VertexStream::position);
    // The bind pose: the morphed vertices, else the mesh's.
    const gpu::Buffer& bind_positions = m ? m->positions : mesh.buffer(VertexStream::position);
    const gpu::Buffer& bind_frames =
        m ? m->tangent_frames : mesh.buffer(VertexStream::tangent_frame);
    const gpu::Buffer& bind_normals = m ? m->normals : mesh.buffer(VertexStream::reference_normal);
    const gpu::Buffer& bind_tangents =
        m ? m->tangents : mesh.buffer(VertexStream::reference_tangent);
    const auto either = [&](const gpu::Buffer& b) {
      return (b.handle() != VK_NULL_HANDLE ? b : stand_in).handle();
    };
    gpu::DescriptorPush push;
    push.buffer(VERSOR_SKIN_BINDING_BIND_POSITIONS, either(bind_positions))
        .buffer(VERSOR_SKIN_BINDING_BIND_FRAMES, either(dq ? bind_frames : bind_normals))
        .buffer(VERSOR_SKIN_BINDING_BIND_TANGENTS, either(dq && !m ? bind_frames : bind_tangents))
        .buffer(VERSOR_SKIN_BINDING_JOINTS, either(mesh.joints))
        .buffer(VERSOR_SKIN_BINDING_WEIGHTS, either(mesh.weights))
        .buffer(VERSOR_SKIN_BINDING_BONES, (dq ? bones.spatials : bones.matrices).handle())
        .buffer(VERSOR_SKIN_BINDING_OUT_POSITIONS, (dq ? s.positions : s.lbs_positions).handle())
        .buffer(VERSOR_SKIN_BINDING_OUT_FRAMES, (dq ? s.tangent_frames : s.lbs_normals).handle())
        .buffer(VERSOR_SKIN_BINDING_OUT_TANGENTS, s.lbs_tangents.handle())
        .buffer(VERSOR_SKIN_BINDING_COMPACT, either(mesh.compact))
        .buffer(VERSOR_SKIN_BINDING_COMPACT_RANGES, mesh.compact_ranges.handle())
        .buffer(VERSOR_SKIN_BINDING_COMPACT_JOINTS, either(mesh.compact_joints))
        .buffer(VERSOR_SKIN_BINDING_COMPACT_WEIGHTS, either(mesh.compact_weights));
    program_.push(cmd, push);
    // A mesh without JOINTS_1 has zero weights there: not reading them saves a third of the
    // pass's memory reads on lavapipe.
    const uint32_t compact_inputs =
        (compact_vertices ? VERSOR_SKIN_COMPACT_VERTICES : 0u) |
        (compact_influences ? VERSOR_SKIN_COMPACT_INFLUENCES : 0u) |
        (compact_influences && mesh.wide_joints ? VERSOR_SKIN_WIDE_JOINTS : 0u);
    const shader::GpuSkinConstants constants{mesh.vertex_count, mesh.influence_sets, compact_inputs,
                                             0};
    program_.push_constants(cmd, constants);
    vkCmdDispatch(cmd,
                  (mesh.vertex_count + VERSOR_SKIN_WORKGROUP_SIZE - 1) / VERSOR_SKIN_WORKGROUP_SIZE,
                  1, 1);
  }
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kInstanceVertexReaders,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

}  // namespace versor::render
