#include "versor/render/effects/particle_pass.h"

#include "shared/particles.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/forward_pass.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

gpu::GraphicsPipelineDesc desc(const gpu::ShaderModule& vertex, const gpu::ShaderModule& fragment,
                               VkFormat color_format, bool translucent) {
  // Cards, seen from both sides.
  gpu::GraphicsPipelineDesc d = overlay_pipeline_desc(
      vertex, fragment, color_format, translucent ? "translucent particles" : "particles");
  d.depth_write = !translucent;
  d.blend = translucent;
  return d;
}

}  // namespace

ParticlePass::ParticlePass(gpu::Context& context, VkFormat color_format)
    : context_(context),
      vertex_(context, "particles.vert"),
      fragment_(context, "particles.frag"),
      layout_(context, VERSOR_GPU_BINDINGS(VERSOR_PARTICLES_DRAW_BINDINGS),
              sizeof(shader::GpuParticleDraw), kStages),
      opaque_(context, layout_, desc(vertex_, fragment_, color_format, false)),
      translucent_(context, layout_, desc(vertex_, fragment_, color_format, true)) {}

void ParticlePass::record(VkCommandBuffer cmd, const GpuScene& scene,
                          const SurfaceParticles& particles, const vec3& color, float opacity,
                          VkExtent2D extent) const {
  const uint32_t capacity = particles.settings().capacity;
  if (capacity == 0) return;
  set_viewport(cmd, extent);
  const bool translucent = opacity < 1.0f;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                    (translucent ? translucent_ : opaque_).handle());
  gpu::DescriptorPush push;
  push.buffer(VERSOR_PARTICLES_DRAW_BINDING_PARTICLES, particles.particles().handle())
      .buffer(VERSOR_PARTICLES_DRAW_BINDING_VIEW, scene.view().handle());
  push.push(context_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
  const shader::GpuParticleDraw constants{vec4(color, glm::clamp(opacity, 0.0f, 1.0f)),
                                          glm::uvec4(capacity, 0u, 0u, 0u)};
  vkCmdPushConstants(cmd, layout_.handle(), kStages, 0, sizeof(constants), &constants);
  vkCmdDraw(cmd, 6, capacity, 0, 0);
}

}  // namespace versor::render
