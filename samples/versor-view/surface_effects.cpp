#include "surface_effects.h"

#include <cstdio>

#include "versor/geometry/mesh.h"

namespace {

constexpr versor::vec3 kParticleColor{1.0f, 0.55f, 0.2f};

}  // namespace

SurfaceEffects::SurfaceEffects(versor::gpu::Context& context, versor::render::GpuScene& gpu_scene,
                               const versor::Scene& scene, int particles_on, int fur_on,
                               uint32_t fur_strands, VkFormat color_format)
    : gpu_scene_(gpu_scene) {
  if (particles_on >= 0) {
    particles_ = std::make_unique<versor::render::SurfaceParticles>(
        context, gpu_scene, scene, uint32_t(particles_on), versor::ParticleSettings{});
    particle_pass_ = std::make_unique<versor::render::ParticlePass>(context, color_format);
  }
  if (fur_on >= 0) {
    // (An instance out of range is SurfaceFur's to report.)
    const bool exists = uint32_t(fur_on) < scene.instances.size();
    versor::FurSettings settings =
        exists ? versor::fur_for_instance(scene, uint32_t(fur_on)) : versor::fur_for_size(1.0f);
    settings.strands = fur_strands;
    look_.width = settings.length / 16.0f;
    fur_ = std::make_unique<versor::render::SurfaceFur>(context, gpu_scene, scene, uint32_t(fur_on),
                                                        settings);
    fur_pass_ = std::make_unique<versor::render::FurPass>(context, color_format);
  }
}

void SurfaceEffects::record_until(VkCommandBuffer cmd, float time) {
  if (particles_) particles_->record_until(cmd, time);
  if (fur_) fur_->record_until(cmd, time);
}

versor::render::Overlay SurfaceEffects::overlay() const {
  versor::render::Overlay overlay;
  if (!particles_ && !fur_) return overlay;
  overlay.draw = [this](VkCommandBuffer cmd, VkExtent2D extent) {
    if (fur_) fur_pass_->record(cmd, gpu_scene_, *fur_, look_, extent);
    if (particles_)
      particle_pass_->record(cmd, gpu_scene_, *particles_, kParticleColor, 1.0f, extent);
  };
  if (fur_)
    overlay.cast = [this](VkCommandBuffer cmd, uint32_t view) {
      fur_pass_->record_shadow(cmd, gpu_scene_, *fur_, look_, view);
    };
  return overlay;
}

std::string SurfaceEffects::summary(float time) const {
  char line[256];
  std::string out;
  if (particles_) {
    std::snprintf(line, sizeof line, "particles: %llu steps to %.3f s",
                  (unsigned long long)particles_->steps(), double(time));
    out += line;
  }
  if (fur_) {
    std::snprintf(line, sizeof line, "%sfur: %u strands x %u segments, %llu steps to %.3f s",
                  out.empty() ? "" : "; ", fur_->settings().strands, fur_->settings().segments,
                  (unsigned long long)fur_->steps(), double(time));
    out += line;
  }
  return out;
}
