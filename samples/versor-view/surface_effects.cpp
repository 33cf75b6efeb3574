#include "surface_effects.h"

#include <cstdio>

void add_surface_effects(versor::Renderer& renderer, int particles_on, int fur_on,
                         uint32_t fur_strands) {
  if (particles_on >= 0) renderer.add_particles(uint32_t(particles_on), versor::ParticleSettings{});
  if (fur_on >= 0) {
    // (An instance out of range is add_fur's to report.)
    const versor::Scene& scene = renderer.scene();
    const bool exists = uint32_t(fur_on) < scene.instances.size();
    versor::FurSettings settings =
        exists ? versor::fur_for_instance(scene, uint32_t(fur_on)) : versor::fur_for_size(1.0f);
    settings.strands = fur_strands;
    versor::render::FurLook look;
    look.width = settings.length / 16.0f;
    renderer.add_fur(uint32_t(fur_on), settings, look);
  }
}

std::string surface_effects_summary(const versor::Renderer& renderer, float time) {
  char line[256];
  std::string out;
  for (size_t i = 0; i < renderer.particle_emitters(); ++i) {
    std::snprintf(line, sizeof line, "%sparticles: %llu steps to %.3f s", out.empty() ? "" : "; ",
                  (unsigned long long)renderer.particles(i).steps(), double(time));
    out += line;
  }
  for (size_t i = 0; i < renderer.furs(); ++i) {
    const versor::render::SurfaceFur& fur = renderer.fur(i);
    std::snprintf(line, sizeof line, "%sfur: %u strands x %u segments, %llu steps to %.3f s",
                  out.empty() ? "" : "; ", fur.settings().strands, fur.settings().segments,
                  (unsigned long long)fur.steps(), double(time));
    out += line;
  }
  return out;
}
