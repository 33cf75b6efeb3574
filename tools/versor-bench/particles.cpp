#include "particles.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "measurements.h"
#include "versor/gpu/commands.h"
#include "versor/render/passes/skinning_pass.h"
#include "versor/render/effects/surface_bake.h"
#include "versor/render/effects/surface_particles.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"

namespace versor::bench {

namespace {

// How many of the slots hold a live particle (read back from the device).
uint32_t live_particles(gpu::Context& context, const render::SurfaceParticles& particles) {
  const gpu::Buffer& buffer = particles.particles();
  const gpu::Buffer readback(context, buffer.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             gpu::MemoryUsage::readback, "particles read back");
  gpu::submit_and_wait(context, "reading the particles back", [&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, buffer.size()};
    vkCmdCopyBuffer(cmd, buffer.handle(), readback.handle(), 1, &region);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  const auto* p = static_cast<const vec4*>(readback.mapped());
  uint32_t live = 0;
  for (uint32_t i = 0; i < particles.settings().capacity; ++i) live += p[4 * i].w < p[4 * i + 1].w;
  return live;
}

}  // namespace

int run_particles(Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size,
                  int frames, bool short_run) {
  gpu::Context& context = renderer.context();
  GpuTimer timer(context);
  std::printf(
      "particles on the default scene's torus, %ux%u on %s, median GPU time of %d steps and "
      "frames each, two seconds in (the rate refills the capacity every lifetime)\n\n"
      "| capacity | live | step (ms) | particles stepped per ms | frame without (ms) | frame "
      "with (ms) | particles drawn per ms |\n|---|---|---|---|---|---|---|\n",
      size.width, size.height, context.device_description().c_str(), frames);
  const std::vector<uint32_t> capacities =
      short_run ? std::vector<uint32_t>{4096} : std::vector<uint32_t>{65536, 262144, 1048576};
  choose(renderer, render::TangentPath::quat, render::LightingPath::forward);
  for (const uint32_t capacity : capacities) {
    ParticleSettings s;
    s.capacity = capacity;
    s.lifetime = 2.0f;
    s.lifetime_jitter = 0.0f;
    s.rate = float(capacity) / s.lifetime;     // as many emitted per lifetime as there are slots
    renderer.set_scene(make_default_scene());  // without the last capacity's emitter
    renderer.add_particles(1, s);
    // Two seconds in: every slot alive.
    renderer.advance_particles(2.0f);
    renderer.render_image(size);
    // Frames without the particles, then a step and a frame with them, in turn: the step is
    // timed on its own before the frame it is drawn in (Renderer::kSurfaceStepsSpan).
    std::vector<double> step, with, without;
    float time = 2.0f;
    for (int f = -1; f < frames; ++f) {
      renderer.options().surface_effects = false;
      const double a = frame_ms(renderer, size);
      time += s.time_step;
      renderer.advance_particles(time);
      renderer.options().surface_effects = true;
      const double b = frame_ms(renderer, size);
      const double st = span_ms(renderer.last_frame_timing(), Renderer::kSurfaceStepsSpan);
      if (f < 0) continue;
      step.push_back(st);
      without.push_back(a);
      with.push_back(b);
    }
    const double st = median(step), w = median(with), wo = median(without);
    const uint32_t live = live_particles(context, renderer.particles(0));
    std::printf("| %u | %u | %.2f | %.0f | %.2f | %.2f | %.0f |\n", capacity, live, st,
                double(live) / st, wo, w, double(live) / std::max(w - wo, 1e-3));
  }
  // The bake a skinned emitter repeats every frame: its morph and skinning dispatches and the
  // bake itself, on CesiumMan (walking) and the built-in tube, against the skinning alone (the
  // compute dispatches timed alone, outside a frame).
  std::printf(
      "\nre-baking a skinned emitter every frame (skinning, then the bake, 512x512), median GPU "
      "time of %d frames\n\n| mesh | vertices | skinning (ms) | skinning + bake (ms) | bake "
      "(ms) |\n|---|---|---|---|---|\n",
      frames);
  struct Skinned {
    const char* name;
    Scene scene;
  };
  std::vector<Skinned> skinned;
  skinned.push_back({"skinned tube (built in)", make_skinned_tube_scene(63, 32, 8)});
  if (!short_run && std::filesystem::exists(assets / "CesiumMan/CesiumMan.glb")) {
    ImportOptions options;
    options.decode_images = false;
    skinned.push_back({"CesiumMan", import_gltf(assets / "CesiumMan/CesiumMan.glb", options)});
  }
  for (Skinned& model : skinned) {
    Scene& sc = model.scene;
    if (!sc.animations.empty()) pose_scene(sc, 0, 0.5f);
    render::GpuScene gpu(context, sc);
    gpu.update_frame(sc, size);
    uint32_t instance = 0;
    while (instance < gpu.draws().size() && gpu.draws()[instance].skinned < 0) ++instance;
    if (instance == gpu.draws().size()) continue;
    ParticleSettings s;
    s.capacity = 1024;
    render::SurfaceParticles emitter(context, gpu, sc, instance, s);
    const render::SkinningPass skinning(context);
    const render::SurfaceBaker baker(context);
    std::vector<double> skin_only, rebake;
    for (int f = -1; f < frames; ++f) {
      const double a = timer.measure_ms("skinning", [&](VkCommandBuffer cmd) {
        skinning.record(cmd, gpu, render::TangentPath::quat);
      });
      const double b = timer.measure_ms("skinning and the bake", [&](VkCommandBuffer cmd) {
        skinning.record(cmd, gpu, render::TangentPath::quat);
        baker.record(cmd, gpu, instance, emitter.baked());
      });
      if (f < 0) continue;
      skin_only.push_back(a);
      rebake.push_back(b);
    }
    const double a = median(skin_only), b = median(rebake);
    std::printf("| %s | %zu | %.2f | %.2f | %.2f |\n", model.name,
                sc.meshes[sc.instances[instance].mesh].vertex_count(), a, b, b - a);
  }
  return 0;
}

}  // namespace versor::bench
