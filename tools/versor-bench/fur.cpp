#include "fur.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "measurements.h"
#include "versor/gpu/commands.h"
#include "versor/render/fur_pass.h"
#include "versor/render/offscreen_renderer.h"
#include "versor/render/skinning_pass.h"
#include "versor/render/surface_fur.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"

namespace versor::bench {

namespace {

render::Overlay fur_overlay(const render::GpuScene& scene, const render::SurfaceFur& fur,
                            const render::FurPass& pass, const render::FurLook& look, bool cast) {
  render::Overlay overlay{
      [&](VkCommandBuffer cmd, VkExtent2D extent) { pass.record(cmd, scene, fur, look, extent); }};
  if (cast)
    overlay.cast = [&](VkCommandBuffer cmd, uint32_t view) {
      pass.record_shadow(cmd, scene, fur, look, view);
    };
  return overlay;
}

}  // namespace

int run_fur(gpu::Context& context, const std::filesystem::path& assets, VkExtent2D size, int frames,
            bool short_run) {
  const Scene scene = make_default_scene();
  render::GpuSceneOptions shadowed;
  shadowed.shadows.enabled = true;
  render::GpuScene gpu_scene(context, scene, nullptr, shadowed);
  render::OffscreenRenderer renderer(context, size);
  const render::FurPass pass(context, render::OffscreenRenderer::kColorFormat);
  GpuTimer timer(context);
  std::printf(
      "fur on the default scene's torus (shadowed), %ux%u on %s, median GPU time of %d runs of "
      "ten steps and %d frames, one second in\n\n"
      "| strands | segments | step (ms) | strands x segments stepped per ms | frame without (ms) "
      "| frame with, cast too (ms) | of which the cast (ms) | strands x segments drawn per ms "
      "|\n|---|---|---|---|---|---|---|---|\n",
      size.width, size.height, context.device_description().c_str(), frames, frames);
  struct Size {
    uint32_t strands, segments;
  };
  const std::vector<Size> sizes =
      short_run ? std::vector<Size>{{1000, 4}}
                : std::vector<Size>{{10000, 6}, {40000, 6}, {40000, 12}, {160000, 6}};
  for (const Size& n : sizes) {
    FurSettings s;
    s.strands = n.strands;
    s.segments = n.segments;
    s.length = 0.12f;
    render::SurfaceFur fur(context, gpu_scene, scene, 1, s);
    render::FurLook look;
    look.width = s.length / 16.0f;
    gpu::submit_and_wait(context, "a second of fur",
                         [&](VkCommandBuffer cmd) { fur.record_until(cmd, 1.0f); });
    const render::Overlay drawn = fur_overlay(gpu_scene, fur, pass, look, false);
    const render::Overlay cast = fur_overlay(gpu_scene, fur, pass, look, true);
    std::vector<double> step, without, with_drawn, with_cast;
    float time = 1.0f;
    for (int f = -1; f < frames; ++f) {
      // Ten steps a measurement, so that the timestamps' own cost stays small beside them.
      time += 10.0f * s.time_step;
      const uint64_t before = fur.steps();
      const double ten = timer.measure_ms(
          "ten fur steps", [&](VkCommandBuffer cmd) { fur.record_until(cmd, time); });
      const double st = ten / double(std::max<uint64_t>(fur.steps() - before, 1));
      const double a = frame_ms(renderer, gpu_scene, scene, render::TangentPath::quat,
                                render::LightingPath::forward);
      const double b = frame_ms(renderer, gpu_scene, scene, render::TangentPath::quat,
                                render::LightingPath::forward, drawn);
      const double c = frame_ms(renderer, gpu_scene, scene, render::TangentPath::quat,
                                render::LightingPath::forward, cast);
      if (f < 0) continue;
      step.push_back(st);
      without.push_back(a);
      with_drawn.push_back(b);
      with_cast.push_back(c);
    }
    const double st = median(step), wo = median(without), wd = median(with_drawn),
                 wc = median(with_cast);
    const double work = double(n.strands) * n.segments;
    std::printf("| %u | %u | %.2f | %.0f | %.2f | %.2f | %.2f | %.0f |\n", n.strands, n.segments,
                st, work / st, wo, wc, wc - wd, work / std::max(wd - wo, 1e-3));
  }
  // Fur that follows a skin: each frame's step bakes the pose again (its morph and skinning
  // dispatches, then the 512 x 512 bake) before it moves the strands.
  const std::filesystem::path man = assets / "CesiumMan/CesiumMan.glb";
  if (short_run || !std::filesystem::exists(man)) return 0;
  ImportOptions options;
  options.decode_images = false;
  Scene walking = import_gltf(man, options);
  pose_scene(walking, 0, 0.0f);
  render::GpuScene gpu(context, walking);
  gpu.update_frame(walking, size);
  FurSettings s = fur_for_size(2.0f);
  render::SurfaceFur fur(context, gpu, walking, 0, s);
  const render::SkinningPass skinning(context);
  std::vector<double> skin_only, fur_step;
  for (int f = -1; f < frames; ++f) {
    const float t = float(f + 2) / 30.0f;
    pose_scene(walking, 0, t);
    gpu.update_frame(walking, size);
    const double a = timer.measure_ms("skinning", [&](VkCommandBuffer cmd) {
      skinning.record(cmd, gpu, render::TangentPath::quat);
    });
    const double b = timer.measure_ms("a fur frame on a skin",
                                      [&](VkCommandBuffer cmd) { fur.record_until(cmd, t); });
    if (f < 0) continue;
    skin_only.push_back(a);
    fur_step.push_back(b);
  }
  std::printf(
      "\nfur following CesiumMan's skin (%u strands x %u segments), 1/30 s a frame (two steps), "
      "median of %d frames: the frame's fur work (skinning, the 512x512 re-bake, the steps) "
      "%.2f ms against the skinning alone %.2f ms\n",
      s.strands, s.segments, frames, median(fur_step), median(skin_only));
  return 0;
}

}  // namespace versor::bench
