#include "shadows.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "measurements.h"
#include "shared/shadow.h"
#include "versor/scene/default_scene.h"

namespace versor::bench {

namespace {

using render::LightingPath;

double frame_ms(Renderer& renderer, VkExtent2D size, LightingPath path, bool shadows) {
  render::ViewOptions view;
  view.shadows = shadows;
  return bench::frame_ms(renderer, size, render::TangentPath::quat, path, view);
}

// Sets `scene` in `renderer` with shadows on in its GPU data (the atlas and the plan), so that
// each frame can switch them (ViewOptions::shadows).
void set_shadowed_scene(Renderer& renderer, Scene scene) {
  renderer.options().shadows = ShadowSettings{};
  renderer.options().shadows.enabled = true;
  renderer.set_scene(std::move(scene));
}

// Median frame times of the four variants, frames alternating, after two warm-up rounds.
struct OnOff {
  double forward_off = 0, forward_on = 0, deferred_off = 0, deferred_on = 0;
  size_t views = 0;
  uint32_t over_budget = 0;
};

OnOff measure(Renderer& renderer, VkExtent2D size, Scene scene, int frames) {
  set_shadowed_scene(renderer, std::move(scene));
  std::vector<double> a, b, c, d;
  for (int f = -2; f < frames; ++f) {
    const double fo = frame_ms(renderer, size, LightingPath::forward, false);
    const double fn = frame_ms(renderer, size, LightingPath::forward, true);
    const double df = frame_ms(renderer, size, LightingPath::deferred, false);
    const double dn = frame_ms(renderer, size, LightingPath::deferred, true);
    if (f < 0) continue;
    a.push_back(fo), b.push_back(fn), c.push_back(df), d.push_back(dn);
  }
  // The last frame rendered had shadows: its plan is the shadowed one.
  const ShadowPlan& plan = renderer.gpu_scene().shadows().plan();
  return {median(a), median(b), median(c), median(d), plan.views.size(), plan.lights_over_budget};
}

// Each pass's median GPU time over `frames` frames of `scene` with shadows off and on, forward
// and deferred (the timestamps ScenePasses marks): where a shadowed frame's time goes.
void print_passes(Renderer& renderer, VkExtent2D size, Scene scene, int frames) {
  set_shadowed_scene(renderer, std::move(scene));
  std::printf(
      "\nwhere the time goes: the default scene, median GPU time per pass of %d frames\n\n"
      "| pass | forward, off (ms) | forward, on (ms) | deferred, off (ms) | deferred, on (ms) "
      "|\n|---|---|---|---|---|\n",
      frames);
  std::vector<std::string> names;  // in the order of the passes
  std::map<std::string, std::vector<double>> times[4];
  for (int f = -1; f < frames; ++f) {
    int column = 0;
    for (LightingPath path : {LightingPath::forward, LightingPath::deferred}) {
      for (bool shadows : {false, true}) {
        render::ViewOptions view;
        view.shadows = shadows;
        choose(renderer, render::TangentPath::quat, path, view);
        renderer.render_image(size);
        const render::FrameTiming& t = renderer.last_frame_timing();
        if (f >= 0) {
          for (const gpu::TimedSpan& span : t.passes) {
            if (std::find(names.begin(), names.end(), span.name) == names.end())
              names.push_back(span.name);
            times[column][span.name].push_back(span.ms);
          }
          times[column]["frame"].push_back(t.gpu_ms);
        }
        ++column;
      }
    }
  }
  names.push_back("frame");
  for (const std::string& name : names) {
    std::printf("| %s |", name.c_str());
    for (auto& column : times) {
      const auto found = column.find(name);
      if (found == column.end())
        std::printf(" - |");
      else
        std::printf(" %.2f |", median(found->second));
    }
    std::printf("\n");
  }
}

// The default scene lit by one light of `type` instead of its rig, aimed at the middle.
Scene lit_by(LightType type) {
  Scene scene = make_default_scene();
  if (type == LightType::directional) return scene;  // the rig's light: cascades
  PunctualLight light;
  light.name = type == LightType::spot ? "spot" : "point";
  light.type = type;
  light.position = vec3(1.5f, 3.5f, 2.0f);
  light.direction = glm::normalize(vec3(0.0f) - light.position);
  light.outer_cone = 0.8f;
  light.inner_cone = 0.6f;
  light.intensity = 18.0f;
  scene.lights = {light};
  return scene;
}

}  // namespace

int run_shadows(Renderer& renderer, VkExtent2D size, int frames) {
  const ShadowSettings settings;
  std::printf(
      "shadows on against off, default scene at %ux%u on %s, quaternion tangents, median GPU time "
      "of %d frames each (the four alternating); atlas %u texels, %u-texel tiles, %u cascades, "
      "%ux%u PCF taps\n\n",
      size.width, size.height, renderer.context().device_description().c_str(), frames,
      settings.atlas_size, settings.tile_size, settings.cascades, settings.pcf_taps,
      settings.pcf_taps);
  std::printf(
      "| light | views | forward off (ms) | forward on (ms) | on / off | deferred off (ms) | "
      "deferred on (ms) | on / off |\n|---|---|---|---|---|---|---|---|\n");
  const std::pair<const char*, LightType> kinds[] = {
      {"directional (cascades)", LightType::directional},
      {"spot", LightType::spot},
      {"point (cube)", LightType::point}};
  for (const auto& [name, type] : kinds) {
    const OnOff t = measure(renderer, size, lit_by(type), frames);
    std::printf("| %s | %zu | %.2f | %.2f | %.3f | %.2f | %.2f | %.3f |\n", name, t.views,
                t.forward_off, t.forward_on, t.forward_on / t.forward_off, t.deferred_off,
                t.deferred_on, t.deferred_on / t.deferred_off);
  }

  print_passes(renderer, size, make_default_scene(), frames);

  {
    // The default scene, shadowed, is the one print_passes left in the renderer.
    const render::GpuScene& gpu = renderer.gpu_scene();
    const uint32_t tiles =
        (settings.atlas_size / settings.tile_size) * (settings.atlas_size / settings.tile_size);
    std::printf(
        "\nshadow memory: atlas %.1f MiB (%ux%u, 32-bit depth, %u tiles of %u), views %zu bytes "
        "(at most %d views); with shadows off, a 1x1 stand-in\n",
        double(gpu.shadows().atlas_bytes()) / (1024.0 * 1024.0), settings.atlas_size,
        settings.atlas_size, tiles, settings.tile_size, sizeof(shader::GpuShadowViews),
        VERSOR_MAX_SHADOW_VIEWS);
  }

  // The many-lights scene: shadows from its sun alone, then from more and more of its lights.
  std::printf(
      "\nmany-lights scene (64 lights), shadows cast by the first N of its lights (its sun first, "
      "3 cascades; a point light takes 6 views, a spot light 1; a light whose views do not fit is "
      "lit unshadowed), median GPU time of %d frames\n\n"
      "| casting lights | views | over budget | forward (ms) | per shadowed light | against none "
      "| deferred (ms) | per shadowed light | against none "
      "|\n|---|---|---|---|---|---|---|---|---|\n",
      frames);
  const Scene grid = make_light_grid_scene(64);
  double forward_none = 0, deferred_none = 0;
  for (const uint32_t casting : {0u, 1u, 2u, 4u, 8u}) {
    Scene scene = grid;
    for (size_t i = 0; i < scene.lights.size(); ++i) scene.lights[i].casts_shadows = i < casting;
    const OnOff t = measure(renderer, size, std::move(scene), frames);
    if (casting == 0) {
      forward_none = t.forward_on, deferred_none = t.deferred_on;
      std::printf("| 0 | 0 | 0 | %.2f | - | 1 | %.2f | - | 1 |\n", t.forward_on, t.deferred_on);
      continue;
    }
    // Lights over the budget are lit unshadowed: the cost is shared by those that got views.
    const double shadowed = double(casting - t.over_budget);
    std::printf("| %u | %zu | %u | %.2f | %+.2f ms | %.3f | %.2f | %+.2f ms | %.3f |\n", casting,
                t.views, t.over_budget, t.forward_on, (t.forward_on - forward_none) / shadowed,
                t.forward_on / forward_none, t.deferred_on,
                (t.deferred_on - deferred_none) / shadowed, t.deferred_on / deferred_none);
  }
  return 0;
}

}  // namespace versor::bench
