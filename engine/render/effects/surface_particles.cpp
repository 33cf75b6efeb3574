#include "versor/render/effects/surface_particles.h"

#include <cmath>
#include <string>

#include "shared/particles.h"
#include "versor/error.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;

}  // namespace

SurfaceParticles::SurfaceParticles(gpu::Context& context, const GpuScene& scene,
                                   const Scene& source, uint32_t instance,
                                   const ParticleSettings& settings, VkExtent2D bake_extent)
    : context_(context),
      settings_(settings),
      surface_(context, scene, source, instance, "particles", bake_extent),
      particles_(context,
                 VkDeviceSize(std::max(settings.capacity, 1u)) * sizeof(shader::GpuParticle),
                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                 gpu::MemoryUsage::device_local, surface_.name()),
      emit_shader_(context, "particles_emit.comp"),
      step_shader_(context, "particles_step.comp"),
      layout_(context, VERSOR_GPU_BINDINGS(VERSOR_PARTICLES_STEP_BINDINGS),
              sizeof(shader::GpuParticleStep), kCompute),
      emit_(context, layout_, emit_shader_, "particle emission"),
      step_(context, layout_, step_shader_, "particle motion") {
  if (settings.capacity == 0) throw Error(surface_.name() + ": a capacity of 0");
  if (!(settings.time_step > 0.0f) || !std::isfinite(settings.time_step))
    throw Error(surface_.name() + ": the time step must be a positive number");
  // Every slot starts unused: age 0 and lifetime 0 read as dead.
  gpu::submit_and_wait(context, "clearing " + surface_.name(), [&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, particles_.handle(), 0, VK_WHOLE_SIZE, 0u);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT);
  });
}

void SurfaceParticles::record_until(VkCommandBuffer cmd, float time) {
  // (A time a hair under a whole number of steps, as 0.5 / float(1 / 60.0) is, counts that step.)
  const uint64_t target = uint64_t(std::floor(double(time) / double(settings_.time_step) + 1e-3));
  if (target <= steps_) return;
  surface_.record_pose(cmd);  // a deforming instance: the surface of this frame's pose
  gpu::DescriptorPush push;
  surface_.push_sampling(push).buffer(VERSOR_PARTICLES_BINDING_PARTICLES, particles_.handle());
  const auto barrier = [&] {
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT);
  };
  const ParticleSettings& s = settings_;
  for (; steps_ < target; ++steps_) {
    const EmissionRange emissions = emissions_of_step(s, steps_);
    const uint32_t launch =
        s.launch == ParticleLaunch::tangent ? VERSOR_LAUNCH_TANGENT : VERSOR_LAUNCH_NORMAL;
    const shader::GpuParticleStep constants{
        glm::uvec4(s.capacity, uint32_t(emissions.first), emissions.count, s.seed),
        glm::uvec4(surface_.tables().covered, baked().extent.width, launch, 0u),
        vec4(s.speed, s.cone, s.lifetime, s.lifetime_jitter),
        vec4(s.gravity, s.drag),
        s.ground,
        vec4(s.time_step, s.restitution, s.size, s.spin)};
    if (emissions.count > 0) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, emit_.handle());
      push.push(context_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
      vkCmdPushConstants(cmd, layout_.handle(), kCompute, 0, sizeof(constants), &constants);
      vkCmdDispatch(cmd, (emissions.count + VERSOR_PARTICLES_GROUP - 1) / VERSOR_PARTICLES_GROUP, 1,
                    1);
      barrier();
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, step_.handle());
    push.push(context_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
    vkCmdPushConstants(cmd, layout_.handle(), kCompute, 0, sizeof(constants), &constants);
    vkCmdDispatch(cmd, (s.capacity + VERSOR_PARTICLES_GROUP - 1) / VERSOR_PARTICLES_GROUP, 1, 1);
    barrier();
  }
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace versor::render
