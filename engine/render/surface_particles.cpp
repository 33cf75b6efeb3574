#include "versor/render/surface_particles.h"

#include <cmath>
#include <string>

#include "shared/particles.h"
#include "versor/error.h"
#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

std::string describe(const Scene& scene, uint32_t instance) {
  return "particles on instance " + std::to_string(instance) + " of scene '" + scene.name + "'";
}

}  // namespace

BakedSurface SurfaceParticles::first_bake(const Scene& source, VkExtent2D extent) const {
  if (instance_ >= source.instances.size() || instance_ >= scene_.draws().size())
    throw Error(describe(source, instance_) + ": the scene has " +
                std::to_string(source.instances.size()) + " instances");
  const Mesh& mesh = source.meshes[source.instances[instance_].mesh];
  if (mesh.uvs.empty())
    throw Error(describe(source, instance_) + ": mesh '" + mesh.name +
                "' has no TEXCOORD_0, so it has no surface bake to emit from");
  BakedSurface baked = baker_.bake(scene_, instance_, extent, uv_bounds(mesh));
  if (deforming_) {
    gpu::submit_and_wait(context_, "baking the pose of " + describe(source, instance_),
                         [&](VkCommandBuffer cmd) {
                           morph_.record(cmd, scene_);
                           skinning_.record(cmd, scene_, TangentPath::quat);
                           baker_.record(cmd, scene_, instance_, baked);
                         });
  }
  return baked;
}

SurfaceParticles::SurfaceParticles(gpu::Context& context, const GpuScene& scene,
                                   const Scene& source, uint32_t instance,
                                   const ParticleSettings& settings, VkExtent2D bake_extent)
    : context_(context),
      scene_(scene),
      instance_(instance),
      deforming_(instance < scene.draws().size() &&
                 (scene.draws()[instance].skinned >= 0 || scene.draws()[instance].morphed >= 0)),
      settings_(settings),
      baker_(context),
      morph_(context),
      skinning_(context),
      baked_(first_bake(source, bake_extent)),
      distribution_(area_distribution(baker_.read_back(baked_).area)),
      tables_(upload_surface_distribution(context, distribution_, describe(source, instance))),
      particles_(context,
                 VkDeviceSize(std::max(settings.capacity, 1u)) * sizeof(shader::GpuParticle),
                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                 gpu::MemoryUsage::device_local, describe(source, instance)),
      emit_shader_(context, "particles_emit.comp"),
      step_shader_(context, "particles_step.comp"),
      layout_(context, surface_sampling_bindings(VERSOR_PARTICLES_BINDING_PARTICLES),
              sizeof(shader::GpuParticleStep), kCompute),
      emit_(context, layout_, emit_shader_, "particle emission"),
      step_(context, layout_, step_shader_, "particle motion"),
      texel_sampler_(context, gpu::texel_sampler_desc()) {
  if (settings.capacity == 0) throw Error(describe(source, instance) + ": a capacity of 0");
  if (!(settings.time_step > 0.0f) || !std::isfinite(settings.time_step))
    throw Error(describe(source, instance) + ": the time step must be a positive number");
  // Every slot starts unused: age 0 and lifetime 0 read as dead.
  gpu::submit_and_wait(context, "clearing " + describe(source, instance), [&](VkCommandBuffer cmd) {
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
  if (deforming_) {
    // The pose of this frame: its morph and skinning outputs, then the surface baked from them.
    morph_.record(cmd, scene_);
    skinning_.record(cmd, scene_, TangentPath::quat);
    baker_.record(cmd, scene_, instance_, baked_);
  }
  gpu::DescriptorPush push;
  push_surface_sampling(push, baked_, tables_, texel_sampler_.handle())
      .buffer(VERSOR_PARTICLES_BINDING_PARTICLES, kStorage, particles_.handle());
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
        glm::uvec4(tables_.covered, baked_.extent.width, launch, 0u),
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
