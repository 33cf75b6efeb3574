#include "versor/render/effects/surface_fur.h"

#include <cmath>
#include <string>

#include "shared/fur.h"
#include "versor/error.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;

// The settings' problem, or empty when they can be grown and stepped.
std::string settings_problem(const FurSettings& s) {
  const auto finite = [](float v) { return std::isfinite(v); };
  if (s.strands == 0) return "no strands";
  if (s.segments == 0 || s.segments > 64) return "segments must be 1 to 64";
  if (!(s.length > 0.0f) || !finite(s.length)) return "the length must be a positive number";
  if (!(s.length_jitter >= 0.0f && s.length_jitter < 1.0f))
    return "the length jitter must be 0 to under 1";
  if (!(s.stiffness >= 0.0f && s.stiffness <= 1.0f)) return "the stiffness must be 0 to 1";
  if (!(s.clumping >= 0.0f && s.clumping <= 1.0f)) return "the clumping must be 0 to 1";
  if (!(s.time_step > 0.0f) || !finite(s.time_step))
    return "the time step must be a positive number";
  if (!finite(s.curl) || !finite(s.curl_turns) || !finite(s.lean) || !finite(s.damping) ||
      !finite(s.gravity.x) || !finite(s.gravity.y) || !finite(s.gravity.z))
    return "a setting is not a finite number";
  return {};
}

std::vector<shader::GpuStrand> gpu_strands(const std::vector<Strand>& strands) {
  std::vector<shader::GpuStrand> out(strands.size());
  for (size_t i = 0; i < strands.size(); ++i)
    out[i] = {glm::uvec4(strands[i].texel, strands[i].leader, 0u, 0u),
              vec4(strands[i].length, strands[i].curl_phase, strands[i].segment_length, 0.0f)};
  return out;
}

}  // namespace

SurfaceFur::SurfaceFur(gpu::Context& context, GpuScene& scene, const Scene& source,
                       uint32_t instance, const FurSettings& settings, VkExtent2D bake_extent)
    : context_(context),
      settings_(settings),
      surface_(context, scene, source, instance, "fur", bake_extent),
      strands_([&] {
        if (const std::string problem = settings_problem(settings); !problem.empty())
          throw Error(surface_.name() + ": " + problem);
        const BakedTexels texels = surface_.read_back();
        return grow_strands(
            settings, BakedSurfaceView{texels.position, texels.orientation, texels.extent.width,
                                       &surface_.distribution()});
      }()),
      strand_buffer_(gpu::create_buffer_with_data(
          context, std::span<const shader::GpuStrand>(gpu_strands(strands_)),
          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, surface_.name() + " strands")),
      points_(
          context,
          VkDeviceSize(settings.strands) * (settings.segments + 1) * sizeof(shader::GpuStrandPoint),
          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
          gpu::MemoryUsage::device_local, surface_.name() + " points"),
      shader_(context, "fur_step.comp"),
      layout_(context, VERSOR_GPU_BINDINGS(VERSOR_FUR_STEP_BINDINGS), sizeof(shader::GpuFurStep),
              kCompute),
      pipeline_(context, layout_, shader_, "fur simulation") {
  scene.reach_casters(instance, settings.length * (1.0f + settings.length_jitter));
  gpu::submit_and_wait(context, "growing " + surface_.name(), [&](VkCommandBuffer cmd) {
    record_step(cmd, VERSOR_FUR_GROW);
    gpu::memory_barrier(
        cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
        VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
  });
}

void SurfaceFur::record_step(VkCommandBuffer cmd, uint32_t mode) const {
  const FurSettings& s = settings_;
  gpu::DescriptorPush push;
  surface_.push_sampling(push)
      .buffer(VERSOR_FUR_BINDING_STRANDS, strand_buffer_.handle())
      .buffer(VERSOR_FUR_BINDING_POINTS, points_.handle());
  const shader::GpuFurStep constants{glm::uvec4(s.strands, s.segments, mode, baked().extent.width),
                                     vec4(s.curl, s.curl_turns, s.lean, s.clumping),
                                     vec4(s.gravity, s.damping),
                                     vec4(s.time_step, s.stiffness, 0.0f, 0.0f)};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
  push.push(context_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
  vkCmdPushConstants(cmd, layout_.handle(), kCompute, 0, sizeof(constants), &constants);
  vkCmdDispatch(cmd, (s.strands + VERSOR_FUR_GROUP - 1) / VERSOR_FUR_GROUP, 1, 1);
}

void SurfaceFur::record_until(VkCommandBuffer cmd, float time) {
  // (A time a hair under a whole number of steps counts that step, as for particles.)
  const uint64_t target = uint64_t(std::floor(double(time) / double(settings_.time_step) + 1e-3));
  if (target <= steps_) return;
  surface_.record_pose(cmd);  // a deforming instance: the surface of this frame's pose
  for (; steps_ < target; ++steps_) {
    record_step(cmd, VERSOR_FUR_MOVE);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT);
  }
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace versor::render
