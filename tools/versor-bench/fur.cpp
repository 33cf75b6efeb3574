#include "fur.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "measurements.h"
#include "versor/scene/default_scene.h"

namespace versor::bench {

namespace {

// Fur that follows a skin: each frame's step bakes the pose again (its morph and skinning
// dispatches, then the 512 x 512 bake) before it moves the strands; against the frame's skinning
// pass.
void print_fur_on_skin(Renderer& renderer, const std::filesystem::path& man, VkExtent2D size,
                       int frames) {
  renderer.options().shadows = ShadowSettings{};
  renderer.load_scene(man);  // posed at the start of its walk
  const FurSettings s = fur_for_size(2.0f);
  renderer.add_fur(0, s);
  std::vector<double> skin_only, fur_step;
  for (int f = -1; f < frames; ++f) {
    const float t = float(f + 2) / 30.0f;
    renderer.pose(0, t);
    renderer.advance_fur(t);
    renderer.render_image(size);
    if (f < 0) continue;
    skin_only.push_back(span_ms(renderer.last_frame_timing(), "skinning"));
    fur_step.push_back(span_ms(renderer.last_frame_timing(), Renderer::kSurfaceStepsSpan));
  }
  std::printf(
      "\nfur following CesiumMan's skin (%u strands x %u segments), 1/30 s a frame (two steps), "
      "median of %d frames: the frame's fur work (skinning, the 512x512 re-bake, the steps) "
      "%.2f ms against the skinning alone %.2f ms\n",
      s.strands, s.segments, frames, median(fur_step), median(skin_only));
}

}  // namespace

int run_fur(Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size, int frames,
            bool short_run) {
  std::printf(
      "fur on the default scene's torus (shadowed), %ux%u on %s, median GPU time of %d runs of "
      "ten steps and %d frames, one second in\n\n"
      "| strands | segments | step (ms) | strands x segments stepped per ms | frame without (ms) "
      "| frame with, cast too (ms) | of which the cast (ms) | strands x segments drawn per ms "
      "|\n|---|---|---|---|---|---|---|---|\n",
      size.width, size.height, renderer.context().device_description().c_str(), frames, frames);
  struct Size {
    uint32_t strands, segments;
  };
  const std::vector<Size> sizes =
      short_run ? std::vector<Size>{{1000, 4}}
                : std::vector<Size>{{10000, 6}, {40000, 6}, {40000, 12}, {160000, 6}};
  choose(renderer, render::TangentPath::quat, render::LightingPath::forward);
  for (const Size& n : sizes) {
    renderer.options().shadows = ShadowSettings{};
    renderer.options().shadows.enabled = true;
    renderer.set_scene(make_default_scene());  // without the last size's fur
    FurSettings s;
    s.strands = n.strands;
    s.segments = n.segments;
    s.length = 0.12f;
    render::FurLook look;
    look.width = s.length / 16.0f;
    renderer.add_fur(1, s, look);
    renderer.advance_fur(1.0f);
    renderer.render_image(size);  // a second of fur
    // A frame without the fur, then ten steps and a frame with it drawn and cast, in turn: the
    // steps are timed on their own before the frame (Renderer::kSurfaceStepsSpan), the cast as
    // what it adds to the shadow pass.
    std::vector<double> step, without, with_cast, cast, drawn;
    float time = 1.0f;
    for (int f = -1; f < frames; ++f) {
      renderer.options().surface_effects = false;
      const double a = frame_ms(renderer, size);
      const double shadows_alone = span_ms(renderer.last_frame_timing(), "shadows");
      // Ten steps a measurement, so that the timestamps' own cost stays small beside them.
      time += 10.0f * s.time_step;
      const uint64_t before = renderer.fur(0).steps();
      renderer.advance_fur(time);
      renderer.options().surface_effects = true;
      const double c = frame_ms(renderer, size);
      const render::FrameTiming& t = renderer.last_frame_timing();
      const double ten = span_ms(t, Renderer::kSurfaceStepsSpan);
      const double st = ten / double(std::max<uint64_t>(renderer.fur(0).steps() - before, 1));
      if (f < 0) continue;
      step.push_back(st);
      without.push_back(a);
      with_cast.push_back(c);
      cast.push_back(span_ms(t, "shadows") - shadows_alone);
      // Drawing it: the frame with it over the frame before without it, less the cast. (The
      // timestamp after its layer, inside the rendering, gave on lavapipe a small share of that.)
      drawn.push_back(c - a - cast.back());
    }
    const double st = median(step), wo = median(without), wc = median(with_cast),
                 wcast = median(cast), wd = median(drawn);
    const double work = double(n.strands) * n.segments;
    std::printf("| %u | %u | %.2f | %.0f | %.2f | %.2f | %.2f | %.0f |\n", n.strands, n.segments,
                st, work / st, wo, wc, wcast, work / std::max(wd, 1e-3));
  }
  const std::filesystem::path man = assets / "CesiumMan/CesiumMan.glb";
  if (!short_run && std::filesystem::exists(man)) print_fur_on_skin(renderer, man, size, frames);
  return 0;
}

}  // namespace versor::bench
