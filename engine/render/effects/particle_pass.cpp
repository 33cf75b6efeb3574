#include "versor/render/effects/particle_pass.h"

#include "shared/particles.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/forward_pass.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc desc(const gpu::Program& program, VkFormat color_format,
                               bool translucent) {
  // Cards, seen from both sides.
  gpu::GraphicsPipelineDesc d =
      overlay_pipeline_desc(program, "particles.vert", "particles.frag", color_format,
                            translucent ? "translucent particles" : "particles");
  d.depth_write = !translucent;
  d.blend = translucent;
  return d;
}

}  // namespace

ParticlePass::ParticlePass(gpu::Context& context, VkFormat color_format)
    : program_(gpu::Program::graphics(context, VERSOR_GPU_BINDINGS(VERSOR_PARTICLES_DRAW_BINDINGS),
                                      sizeof(shader::GpuParticleDraw),
                                      {"particles.vert", "particles.frag"})),
      opaque_(program_, desc(program_, color_format, false)),
      translucent_(program_, desc(program_, color_format, true)) {}

void ParticlePass::record(VkCommandBuffer cmd, const GpuScene& scene,
                          const SurfaceParticles& particles, const vec3& color, float opacity,
                          VkExtent2D extent) const {
  const uint32_t capacity = particles.settings().capacity;
  if (capacity == 0) return;
  set_viewport(cmd, extent);
  const bool translucent = opacity < 1.0f;
  program_.bind(cmd, (translucent ? translucent_ : opaque_).handle());
  gpu::DescriptorPush push;
  push.buffer(VERSOR_PARTICLES_DRAW_BINDING_PARTICLES, particles.particles().handle())
      .buffer(VERSOR_PARTICLES_DRAW_BINDING_VIEW, scene.view().handle());
  program_.push(cmd, push);
  const shader::GpuParticleDraw constants{vec4(color, glm::clamp(opacity, 0.0f, 1.0f)),
                                          glm::uvec4(capacity, 0u, 0u, 0u)};
  program_.push_constants(cmd, constants);
  vkCmdDraw(cmd, 6, capacity, 0, 0);
}

}  // namespace versor::render
