#include "versor/render/resources/draw_batches.h"

#include <cstring>
#include <map>
#include <tuple>

#include "shared/culling.h"
#include "versor/geometry/bounding_sphere.h"
#include "versor/gpu/commands.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

DrawBatches::DrawBatches(gpu::Context& context, const Scene& scene,
                         const std::vector<GpuDraw>& draws, const std::vector<GpuMesh>& meshes,
                         const std::string& name) {
  // Batches in the order their first draw comes, so that drawing keeps the scene's order.
  std::map<std::tuple<uint32_t, uint32_t, bool>, uint32_t> batch_of;
  std::vector<std::vector<uint32_t>> members;
  for (uint32_t d = 0; d < draws.size(); ++d) {
    const GpuDraw& draw = draws[d];
    if (draw.after_opaque) continue;  // the blend pass draws them, back to front
    const bool deforming = draw.skinned >= 0 || draw.morphed >= 0;
    const auto key = std::make_tuple(draw.mesh, draw.constants.material_index, draw.double_sided);
    auto found = deforming ? batch_of.end() : batch_of.find(key);
    if (found == batch_of.end()) {
      const uint32_t b = uint32_t(batches_.size());
      batches_.push_back({d, 0, 0});
      members.emplace_back();
      if (!deforming) found = batch_of.emplace(key, b).first;
      members[b].push_back(d);
    } else {
      members[found->second].push_back(d);
    }
  }
  std::vector<Sphere> spheres;
  for (const Mesh& mesh : scene.meshes) spheres.push_back(bounding_sphere(mesh));
  std::vector<shader::GpuCullCandidate> candidates;
  std::vector<shader::GpuCullBatch> table;
  std::vector<DrawBatch> grouped;  // each batch followed by its levels' batches
  for (uint32_t g = 0; g < batches_.size(); ++g) {
    const uint32_t b = uint32_t(grouped.size());
    DrawBatch batch = batches_[g];
    batch.mesh = draws[batch.draw].mesh;
    const uint32_t first_candidate = uint32_t(candidates.size());
    for (const uint32_t d : members[g]) {
      const GpuDraw& draw = draws[d];
      const bool deforming = draw.skinned >= 0 || draw.morphed >= 0;
      const Sphere& s = spheres[draw.mesh];
      for (uint32_t k = 0; k < draw.instance_count; ++k)
        candidates.push_back({vec4(s.centre, deforming ? -1.0f : s.radius),
                              glm::uvec4(draw.constants.node_index + k, b, 0u, 0u)});
    }
    batch.candidates = uint32_t(candidates.size()) - first_candidate;
    const bool deforming = draws[batch.draw].skinned >= 0 || draws[batch.draw].morphed >= 0;
    static const std::vector<MeshLevel> kNone;
    const std::vector<MeshLevel>& levels = !deforming && batch.mesh < scene.levels_of_detail.size()
                                               ? scene.levels_of_detail[batch.mesh]
                                               : kNone;
    // The batch, then one per coarser level, each able to hold every copy.
    for (size_t k = 0; k <= levels.size(); ++k) {
      DrawBatch level = batch;
      if (k > 0) level.mesh = levels[k - 1].mesh;
      level.first_command = command_capacity_;
      command_capacity_ += level.candidates;
      const uint32_t next = k < levels.size() ? b + uint32_t(k) + 1 : VERSOR_CULL_NO_LEVEL;
      table.push_back(
          {glm::uvec4(meshes[level.mesh].index_count, level.first_command, level.candidates, next),
           vec4(k > 0 ? levels[k - 1].error : 0.0f, 0.0f, 0.0f, 0.0f)});
      grouped.push_back(level);
    }
  }
  batches_ = std::move(grouped);
  candidate_count_ = uint32_t(candidates.size());
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  if (candidates.empty()) return;
  candidates_ =
      gpu::create_buffer_with_data(context, std::span<const shader::GpuCullCandidate>(candidates),
                                   storage, name + " culling candidates");
  batch_table_ = gpu::create_buffer_with_data(context, std::span<const shader::GpuCullBatch>(table),
                                              storage, name + " culling batches");
  commands_ =
      gpu::Buffer(context, VkDeviceSize(kViews) * command_capacity_ * VERSOR_CULL_COMMAND_WORDS * 4,
                  storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, gpu::MemoryUsage::device_local,
                  name + " indirect draws");
  // Zero to start with: a view not culled yet keeps nothing.
  counts_ = gpu::create_buffer_with_data(
      context, std::span<const uint32_t>(std::vector<uint32_t>(kViews * batches_.size(), 0u)),
      storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
          VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
      name + " indirect draw counts");
  // Nothing seen before the first frame: its late phase tests every candidate.
  visibility_ = gpu::create_buffer_with_data(
      context, std::span<const uint32_t>(std::vector<uint32_t>(candidate_count_, 0u)),
      storage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, name + " culling visibility");
}

std::vector<uint32_t> DrawBatches::read_counts(gpu::Context& context, uint32_t view) const {
  const uint32_t n = uint32_t(batches_.size());
  std::vector<uint32_t> counts(n, 0u);
  if (n == 0 || candidate_count_ == 0) return counts;
  gpu::Buffer readback(context, VkDeviceSize(n) * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       gpu::MemoryUsage::readback, "culling counts read back");
  gpu::submit_and_wait(context, "reading the culling counts", [&](VkCommandBuffer cmd) {
    const VkBufferCopy region{VkDeviceSize(first_count(view)) * 4, 0, VkDeviceSize(n) * 4};
    vkCmdCopyBuffer(cmd, counts_.handle(), readback.handle(), 1, &region);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  std::memcpy(counts.data(), readback.mapped(), size_t(n) * 4);
  return counts;
}

GpuDraw DrawBatches::draw_of(const std::vector<GpuDraw>& draws, uint32_t b) const {
  GpuDraw draw = draws[batches_[b].draw];
  draw.mesh = batches_[b].mesh;
  return draw;
}

}  // namespace versor::render
