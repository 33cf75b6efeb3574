#include "culling.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "measurements.h"
#include "versor/geometry/bounding_sphere.h"
#include "versor/gpu/commands.h"
#include "versor/render/offscreen_renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/grid_scene.h"
#include "versor/scene/view_culling.h"

namespace versor::bench {

namespace {

struct Times {
  double gpu = 0.0, record = 0.0;
};

// The median of `frames` frames after one to warm up (none when `warm_up` is false).
Times frame_times(render::OffscreenRenderer& renderer, render::GpuScene& gpu, const Scene& scene,
                  const render::ViewOptions& view, int frames, bool warm_up = true) {
  std::vector<double> g, r;
  for (int f = warm_up ? -1 : 0; f < frames; ++f) {
    render::FrameTiming t;
    renderer.render(gpu, scene, &t, render::TangentPath::quat, render::LightingPath::forward, {},
                    view);
    if (f < 0) continue;
    note_frame(t);
    g.push_back(t.gpu_ms > 0 ? t.gpu_ms : t.cpu_ms);
    r.push_back(t.record_ms);
  }
  return {median(g), median(r)};
}

// The copies the camera drew in the last frame, in both occlusion phases (the culling counts).
uint32_t drawn_by_camera(gpu::Context& context, const render::GpuScene& scene) {
  uint32_t total = 0;
  for (const uint32_t view :
       {render::DrawBatches::kCameraView, render::DrawBatches::kCameraLateView})
    for (const uint32_t n : scene.batches().read_counts(context, view)) total += n;
  return total;
}

// The grid with only the copies in its camera's view: what drawing the visible ones alone costs.
Scene visible_only(const Scene& grid, float aspect) {
  Scene out = grid;
  out.instances.clear();
  const vec4 projection = grid.camera.projection_parameters(aspect);
  std::vector<Sphere> spheres;
  for (const Mesh& mesh : grid.meshes) spheres.push_back(bounding_sphere(mesh));
  for (const Instance& instance : grid.instances)
    if (sphere_in_view(grid.camera.camera_to_world, projection,
                       moved(instance.node_to_world, spheres[instance.mesh])))
      out.instances.push_back(instance);
  return out;
}

}  // namespace

// A single frame, as a golden test or a screenshot draws it: the first of a new GpuScene, with
// the default options (occlusion from 256 copies, shadows as asked), of the n x n grid seen from
// inside and of a scene of just the copies in that view; the median of `runs` GPU times each.
void print_first_frames(gpu::Context& context, render::OffscreenRenderer& renderer,
                        const Scene& model, uint32_t n, float aspect, int runs) {
  Scene grid = make_grid_scene(model, n);
  view_grid_from_inside(grid);
  const Scene visible = visible_only(grid, aspect);
  std::printf(
      "\nthe first frame of a %ux%u grid seen from inside (%zu copies, %zu in view) against the "
      "first frame of the copies in view alone, default options, median GPU time of %d runs\n\n"
      "| shadows | grid (ms) | in view only (ms) | grid / in view only |\n|---|---|---|---|\n",
      n, n, grid.instances.size(), visible.instances.size(), runs);
  for (const bool shadows : {false, true}) {
    render::GpuSceneOptions options;
    options.shadows.enabled = shadows;
    render::ViewOptions view;
    view.shadows = shadows;
    std::vector<double> whole, part;
    for (int r = -1; r < runs; ++r) {  // one run first, to make the pipelines
      const Scene* scenes[] = {&grid, &visible};
      for (const Scene* scene : scenes) {
        render::GpuScene gpu(context, *scene, nullptr, options);
        render::FrameTiming t;
        renderer.render(gpu, *scene, &t, render::TangentPath::quat,
                        render::LightingPath::forward, {}, view);
        note_frame(t);
        if (r >= 0) (scene == &grid ? whole : part).push_back(t.gpu_ms > 0 ? t.gpu_ms : t.cpu_ms);
      }
    }
    std::printf("| %s | %.2f | %.2f | %.2f |\n", shadows ? "on" : "off", median(whole),
                median(part), median(whole) / median(part));
  }
}

int run_culling(gpu::Context& context, const std::filesystem::path& assets, VkExtent2D size,
                int frames, bool short_run) {
  const std::filesystem::path avocado = assets / "Avocado/Avocado.gltf";
  Scene model;
  if (std::filesystem::exists(avocado)) {
    model = import_gltf(avocado);
  } else {
    model = make_default_scene();
    model.instances.resize(2);  // the sphere and the torus, without the ground
  }
  const float aspect = float(size.width) / float(size.height);
  std::printf(
      "grids of %s, %ux%u on %s, forward, no shadows, median of %d frames; culling on the GPU "
      "on (frustum and occlusion), frustum only and off; visible only: a scene of just the copies "
      "in view, each drawn; a culled copy's cost: the inside frame over the visible-only one, per "
      "culled copy, against the visible-only frame per drawn copy\n\n"
      "| instances | view | in view | drawn with occlusion | GPU on (ms) | GPU frustum only (ms) | "
      "GPU off (ms) | GPU visible only (ms) | on / visible only | frustum only / visible only | a "
      "culled copy's cost | recording on (ms) | recording off (ms) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      model.name.c_str(), size.width, size.height, context.device_description().c_str(), frames);
  const std::vector<uint32_t> sides =
      short_run ? std::vector<uint32_t>{4} : std::vector<uint32_t>{10, 32, 100, 317};
  render::OffscreenRenderer renderer(context, size);
  render::ViewOptions on, frustum, off;
  on.shadows = frustum.shadows = off.shadows = false;
  on.occlusion_min_copies = 0;  // occlusion at every size, to see what it costs and saves
  frustum.occlusion = false;
  off.culling = false;
  for (const uint32_t n : sides) {
    Scene grid = make_grid_scene(model, n);
    render::GpuScene gpu(context, grid);
    for (const bool inside : {true, false}) {
      if (inside)
        view_grid_from_inside(grid);
      else
        view_grid_from_outside(grid);
      const size_t seen = count_in_view(grid, aspect);
      const Times a = frame_times(renderer, gpu, grid, on, frames);
      const uint32_t drawn = drawn_by_camera(context, gpu);
      const Times f = frame_times(renderer, gpu, grid, frustum, frames);
      // Drawing every instance one by one: lavapipe's command buffer for 10,000 direct draws
      // takes 3 GB, and its queue thread crashed (SIGSEGV) after such frames in two of three
      // runs, so grids beyond 1,024 copies are not drawn that way (docs/culling.md has the
      // 10,000-copy figures of the runs that got through).
      const bool too_large = grid.instances.size() > 2000;
      const Times b = too_large ? Times{} : frame_times(renderer, gpu, grid, off, frames);
      Times c;
      if (inside) {
        const Scene visible = visible_only(grid, aspect);
        render::GpuScene gv(context, visible);
        c = frame_times(renderer, gv, visible, frustum, frames);
      }
      // A culled copy's cost (what the inside frame costs over drawing the visible ones, per
      // culled copy) against a drawn one's (the visible-only frame per copy in it).
      const double culled_share =
          inside && seen > 0 && grid.instances.size() > seen
              ? ((a.gpu - c.gpu) / double(grid.instances.size() - seen)) / (c.gpu / double(seen))
              : 0.0;
      char visible_ms[32] = "-", ratio[32] = "-", frustum_ratio[32] = "-", share[32] = "-";
      if (inside) {
        std::snprintf(visible_ms, sizeof visible_ms, "%.2f", c.gpu);
        std::snprintf(ratio, sizeof ratio, "%.2f", a.gpu / c.gpu);
        std::snprintf(frustum_ratio, sizeof frustum_ratio, "%.2f", f.gpu / c.gpu);
        std::snprintf(share, sizeof share, "%.2f%%", 100.0 * culled_share);
      }
      char off_ms[32] = "not run", off_record[32] = "not run";
      if (!too_large) {
        std::snprintf(off_ms, sizeof off_ms, "%.2f", b.gpu);
        std::snprintf(off_record, sizeof off_record, "%.3f", b.record);
      }
      std::printf("| %zu | %s | %zu | %u | %.2f | %.2f | %s | %s | %s | %s | %s | %.3f | %s |\n",
                  grid.instances.size(), inside ? "inside" : "outside", seen, drawn, a.gpu, f.gpu,
                  off_ms, visible_ms, ratio, frustum_ratio, share, a.record, off_record);
      std::fflush(stdout);  // a long run shows each row as it comes
    }
  }
  print_first_frames(context, renderer, model, short_run ? 4 : 100, aspect, short_run ? 1 : 3);
  return 0;
}

}  // namespace versor::bench
