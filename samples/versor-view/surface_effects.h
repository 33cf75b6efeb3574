// What versor-view grows on a surface (--particles, --fur; docs/particles-and-fur.md): particles
// streaming off an instance's baked surface and fur on it, stepped to the viewer's clock and drawn
// over the frame, the fur casting into the shadow maps. One object for the window and the headless
// frame, so that both show the same thing.
#pragma once

#include <memory>
#include <string>

#include "versor/render/fur_pass.h"
#include "versor/render/particle_pass.h"
#include "versor/render/scene_passes.h"
#include "versor/render/surface_fur.h"
#include "versor/render/surface_particles.h"

// Particles and fur of a fixed seed and fixed time steps, so that a time gives the same picture
// every run. The fur's length and width follow the instance's size.
class SurfaceEffects {
 public:
  // `particles_on` / `fur_on`: the instance each grows from, or -1 for none; the fur with
  // `fur_strands` strands. Precondition: the
  // scene's update_frame wrote the pose (a skinned or morphed instance is baked from it).
  // Throws versor::Error for an instance without TEXCOORD_0 or out of range.
  SurfaceEffects(versor::gpu::Context& context, versor::render::GpuScene& gpu_scene,
                 const versor::Scene& scene, int particles_on, int fur_on, uint32_t fur_strands,
                 VkFormat color_format);

  // Records the steps up to `time` seconds (none when there already).
  void record_until(VkCommandBuffer cmd, float time);
  // The draws over the frame and the fur's shadow casters; empty when there is nothing.
  versor::render::Overlay overlay() const;
  // "particles: N steps to T s; fur: S strands x K segments, N steps" for the log.
  std::string summary(float time) const;

 private:
  const versor::render::GpuScene& gpu_scene_;
  std::unique_ptr<versor::render::SurfaceParticles> particles_;
  std::unique_ptr<versor::render::ParticlePass> particle_pass_;
  std::unique_ptr<versor::render::SurfaceFur> fur_;
  std::unique_ptr<versor::render::FurPass> fur_pass_;
  versor::render::FurLook look_;
};
